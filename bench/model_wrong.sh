#!/usr/bin/env bash
# Regenerates bench/results/model_wrong/: the families whose model is structurally
# wrong (docs/families.md#families-whose-model-is-wrong). Each family's test split
# runs on Bullet, where the physics differs from the model, in every learning mode of
# `bench --ablation` (model only, model + refit, model + TD, learning only, both) with
# the default configuration and value iteration; then one aggregate (its ablation.md
# pairs the modes) and the success-against-TD-samples curves. On the analytic backend
# the plant is the model, so the model alone solves every instance; MODEL_WRONG_ANALYTIC=1
# adds that check (model only and both).
# Learning only spends the whole budget on most runs of deadband2dof and tilted1dof
# (30-50 s each); LEARNING_ONLY_INSTANCES and LEARNING_ONLY_SEEDS (default: INSTANCES
# and SEEDS) give that mode a sweep of its own, <family>-learning-only/, which the
# aggregate pairs with the others on the runs both have.
#   bench/model_wrong.sh [FAMILY ...]      (default: every model-wrong family)
#   INSTANCES=50 SEEDS=2 THREADS=2 bench/model_wrong.sh
#   INSTANCES=50 SEEDS=2 LEARNING_ONLY_INSTANCES=12 LEARNING_ONLY_SEEDS=1 bench/model_wrong.sh tilted1dof
set -euo pipefail
cd "$(dirname "$0")/.."
instances=${INSTANCES:-50}
seeds=${SEEDS:-2}
lo_instances=${LEARNING_ONLY_INSTANCES:-$instances}
lo_seeds=${LEARNING_ONLY_SEEDS:-$seeds}
threads=${THREADS:-1}
bin=${ANTICIPATE:-build/app/anticipate}
out=bench/results/model_wrong
mkdir -p "$out"
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(friction1dof deadband2dof tilted1dof)
run() {  # DIR BENCH-OPTIONS...
  local dir=$1 code=0
  shift
  rm -rf "${out:?}/$dir"  # an older sweep's files must not stay beside this one's records
  # Exit 4 (some runs unsolved or failed) still leaves whole records.
  $bin bench --split test --instances "${run_instances:-$instances}" --seeds "${run_seeds:-$seeds}" --configs default --planners value_iteration \
    --threads "$threads" --no-scaling -q --out "$out/$dir" "$@" > "$out/$dir.txt" || code=$?
  if [ "$code" -ne 0 ] && [ "$code" -ne 4 ]; then
    echo "bench/model_wrong.sh: $dir: bench exited $code (see $out/$dir.txt)" >&2
    exit "$code"
  fi
}
for f in "${families[@]}"; do
  echo "== $f" >&2
  if [ "$lo_instances" = "$instances" ] && [ "$lo_seeds" = "$seeds" ]; then
    rm -rf "${out:?}/$f-learning-only" "$out/$f-learning-only.txt"
    run "$f" --family "$f" --backends bullet --ablation model-only,model+refit,model+td,learning-only,both
  else
    run "$f" --family "$f" --backends bullet --ablation model-only,model+refit,model+td,both
    # bench --ablation takes two modes at least; model only trains nothing, and the
    # aggregate counts a run recorded twice once.
    run_instances=$lo_instances run_seeds=$lo_seeds run "$f-learning-only" --family "$f" --backends bullet --ablation model-only,learning-only
  fi
  [ "${MODEL_WRONG_ANALYTIC:-0}" = 1 ] && run "$f-analytic" --family "$f" --backends analytic --ablation model-only,both
done
code=0
$bin aggregate "$out"/*/runs.jsonl --out "$out" > "$out/aggregate.txt" || code=$?
[ "$code" -eq 0 ] || [ "$code" -eq 4 ] || exit "$code"
python3 bench/learning_curves.py "$out" "$out"/*/runs.jsonl
cat "$out/ablation.md"
