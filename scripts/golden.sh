#!/usr/bin/env bash
# Regenerates tests/golden/trace_hashes.tsv through the CLI: the paper scenes x both
# backends x {paper, default} x seeds 1-3, and test instance 0 of every family on both
# backends where it has a world (default, seed 1). Run it only when a change is meant to alter traces, and
# commit the table with the change and the reason.
#   scripts/golden.sh [--binary PATH]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/app/anticipate
[ "${1:-}" = "--binary" ] && bin="$2"
table=tests/golden/trace_hashes.tsv
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT

row() {  # REF BACKEND CONFIG SEED
  local ref=$1 backend=$2 config=$3 seed=$4 path=$1 line status
  case "$ref" in *.yaml) path=scenes/$ref ;; esac
  status=0
  line=$("$bin" solve "$path" --backend "$backend" --config "$config" --seed "$seed" -q) || status=$?
  if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then
    echo "golden: $ref $backend $config seed $seed exited $status" >&2
    exit 1
  fi
  local solved=0 iterations hash
  [ "$status" -eq 0 ] && solved=1
  iterations=$(sed -n 's/.*, \([0-9]*\) iterations\{0,1\}, sequence.*/\1/p' <<<"$line")
  hash=$(sed -n 's/.*trace \([0-9a-f]\{16\}\)$/\1/p' <<<"$line")
  [ -n "$iterations" ] && [ -n "$hash" ] || { echo "golden: cannot read '$line'" >&2; exit 1; }
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$ref" "$backend" "$config" "$seed" "$solved" "$iterations" "$hash" >>"$tmp"
}

{
  echo "# Golden trace hashes (tests/experiment/golden_trace_test.cpp; regenerate with scripts/golden.sh)."
  echo "# ref	backend	config	seed	solved	iterations	trace_hash"
} >"$tmp"
for scene in paper_arm2dof.yaml paper_arm1dof.yaml; do
  for backend in analytic bullet; do
    for config in paper default; do
      for seed in 1 2 3; do row "$scene" "$backend" "$config" "$seed"; done
    done
  done
done
for family in $("$bin" family list | awk 'NR > 0 && $1 ~ /^[a-z][a-z0-9_]*$/ {print $1}'); do
  backends=analytic
  # Bullet needs the instance's world: section (chain has none).
  # (Read whole: grep -q would close the pipe early, and pipefail count that a failure.)
  scene=$("$bin" family generate "$family" --instance 0 --split test)
  grep -q '^world:' <<<"$scene" && backends="analytic bullet"
  for backend in $backends; do row "$family:test:0" "$backend" default 1; done
done
mv "$tmp" "$table"
trap - EXIT
echo "golden: $(grep -vc '^#' "$table") rows in $table"
