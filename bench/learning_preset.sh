#!/usr/bin/env bash
# Regenerates bench/results/learning/preset/: `--config learning` (TD from zero, no model
# of the plant) against the ablation's learning only under `default` (`--set
# model_prior=false --set model_refit=false`) on the same instances and seed, for the
# families of issue 21's learning-only target, both backends; docs/deviations.md#the-learning-preset
# reads the table. The two modes' records sit side by side per family and backend, so the
# aggregate pairs them run by run.
#   bench/learning_preset.sh [FAMILY ...]   (default: relocate2dof carriage1dof physics2dof)
#   SPLIT=test INSTANCES=20 SEEDS=1 THREADS=2 BACKENDS=analytic,bullet bench/learning_preset.sh
# MODES=learning re-makes only the preset's records (after a change to the preset alone:
# learning only under `default` keeps its records); the aggregate reads both either way.
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/lib.sh
split=${SPLIT:-test}
instances=${INSTANCES:-20}
seeds=${SEEDS:-1}
threads=${THREADS:-2}
backends=${BACKENDS:-analytic,bullet}
modes=${MODES:-learning,learning_only}
bin=${ANTICIPATE:-build/app/anticipate}
out=${OUT:-bench/results/learning/preset}
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(relocate2dof carriage1dof physics2dof)
mkdir -p "$out"
runs=()
for family in "${families[@]}"; do
  for backend in ${backends//,/ }; do
    common=(--family "$family" --split "$split" --instances "$instances" --seeds "$seeds" --planners value_iteration
            --backends "$backend" --threads "$threads" --no-scaling -q)
    if [[ ",$modes," == *,learning,* ]]; then
      echo "== $family $backend: learning" >&2
      bench_records "$out/${family}_${backend}_learning" "$out/${family}_${backend}_learning.txt" -- \
        "${common[@]}" --configs learning
    fi
    if [[ ",$modes," == *,learning_only,* ]]; then
      echo "== $family $backend: default, learning only" >&2
      bench_records "$out/${family}_${backend}_learning_only" "$out/${family}_${backend}_learning_only.txt" -- \
        "${common[@]}" --configs default --set model_prior=false --set model_refit=false
    fi
    runs+=("$out/${family}_${backend}_learning/runs.jsonl" "$out/${family}_${backend}_learning_only/runs.jsonl")
  done
done
aggregate_records "$out" "${runs[@]}"
# Success against TD samples, the preset's curve beside learning only's per family and backend.
python3 bench/learning_curves.py "${CURVES:-bench/results/learning/curves/preset}" "$out"/*_learning/runs.jsonl \
  "$out"/*_learning_only/runs.jsonl
