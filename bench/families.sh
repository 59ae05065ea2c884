#!/usr/bin/env bash
# Regenerates bench/results/families/: each family's test split on both backends with
# the default configuration and its three planners; the default without the
# whole-sequence switches ("anticipation-off") and the paper configuration on fewer
# instances (their failing runs spend whole budgets); then one aggregate over all
# records (families.md is docs/families.md's table).
#   bench/families.sh [FAMILY ...]      (default: every family but the chain)
#   INSTANCES=50 SEEDS=2 ABLATION_INSTANCES=20 PAPER_INSTANCES=10 bench/families.sh
set -euo pipefail
cd "$(dirname "$0")/.."
instances=${INSTANCES:-50}
seeds=${SEEDS:-2}
ablation=${ABLATION_INSTANCES:-20}
paper=${PAPER_INSTANCES:-10}
bin=${ANTICIPATE:-build/app/anticipate}
out=bench/results/families
mkdir -p "$out"
families=("$@")
[ ${#families[@]} -gt 0 ] || mapfile -t families < <($bin family list | awk '$1 != "chain" {print $1}')
off="--set model_routes=false --set sequence_subgoals=false --set repeated_failures=false"
for f in "${families[@]}"; do
  echo "== $f" >&2
  $bin bench --family "$f" --split test --instances "$instances" --seeds "$seeds" --backends bullet,analytic \
    --configs default --planners value_iteration,random,dirl --out "$out/$f" > "$out/$f.txt" || true
  $bin bench --family "$f" --split test --instances "$ablation" --seeds 1 --backends bullet,analytic \
    --configs default --planners value_iteration $off --variant anticipation-off --out "$out/$f-anticipation-off" \
    > "$out/$f-anticipation-off.txt" || true
  $bin bench --family "$f" --split test --instances "$paper" --seeds 1 --backends analytic \
    --configs paper --planners value_iteration --out "$out/$f-paper" > "$out/$f-paper.txt" || true
done
# One report over every family's records that are there.
$bin aggregate "$out"/*/runs.jsonl --out "$out" > "$out/aggregate.txt" || true
# Success against TD samples per family, configuration, planner and backend.
python3 bench/learning_curves.py bench/results/learning/curves/families "$out"/*/runs.jsonl
cat "$out/families.md"
