#!/usr/bin/env bash
# Regenerates bench/results/families/: every family's test split on both backends,
# the default configuration with its three planners, the default without the
# whole-sequence switches (anticipation off), and the paper configuration; then one
# aggregate over all records (families.md is the README's table).
#   bench/families.sh [INSTANCES] [SEEDS]     (defaults 50 and 2; minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
instances=${1:-50}
seeds=${2:-2}
bin=build/app/anticipate
out=bench/results/families
mkdir -p "$out"
families=$($bin family list | awk '{print $1}' | grep -v '^chain$')
off="--set model_routes=false --set sequence_subgoals=false --set repeated_failures=false"
files=()
for f in $families; do
  $bin bench --family "$f" --split test --instances "$instances" --seeds "$seeds" --backends bullet,analytic \
    --configs default --planners value_iteration,random,dirl --out "$out/$f" > "$out/$f.txt" || true
  $bin bench --family "$f" --split test --instances "$instances" --seeds "$seeds" --backends bullet,analytic \
    --configs default --planners value_iteration $off --variant anticipation-off --out "$out/$f-anticipation-off" \
    > "$out/$f-anticipation-off.txt" || true
  $bin bench --family "$f" --split test --instances "$instances" --seeds 1 --backends analytic \
    --configs paper --planners value_iteration --out "$out/$f-paper" > "$out/$f-paper.txt" || true
  files+=("$out/$f/runs.jsonl" "$out/$f-anticipation-off/runs.jsonl" "$out/$f-paper/runs.jsonl")
done
$bin aggregate "${files[@]}" --out "$out" > "$out/aggregate.txt"
# runs.jsonl per sweep stays; the per-run records are what every table is computed from.
cat "$out/families.md"
