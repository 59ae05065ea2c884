#!/usr/bin/env bash
# Regenerates bench/results/model_wrong/: the families whose model is structurally
# wrong (docs/families.md#families-whose-model-is-wrong). Each family's test split
# runs on Bullet, where the physics differs from the model, in every learning mode of
# `bench --ablation` (model only, model + refit, model + TD, learning only, both) with
# the default configuration and value iteration; then one aggregate (its ablation.md
# pairs the modes) and the success-against-TD-samples curves. On the analytic backend
# the plant is the model, so the model alone solves every instance; MODEL_WRONG_ANALYTIC=1
# adds that check (model only and both).
#   bench/model_wrong.sh [FAMILY ...]      (default: every model-wrong family)
#   INSTANCES=50 SEEDS=2 THREADS=2 bench/model_wrong.sh
set -euo pipefail
cd "$(dirname "$0")/.."
instances=${INSTANCES:-50}
seeds=${SEEDS:-2}
threads=${THREADS:-1}
bin=${ANTICIPATE:-build/app/anticipate}
out=bench/results/model_wrong
mkdir -p "$out"
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(friction1dof)
run() {  # DIR BENCH-OPTIONS...
  local dir=$1 code=0
  shift
  rm -rf "${out:?}/$dir"  # an older sweep's files must not stay beside this one's records
  # Exit 4 (some runs unsolved or failed) still leaves whole records.
  $bin bench --split test --instances "$instances" --seeds "$seeds" --configs default --planners value_iteration \
    --threads "$threads" --no-scaling -q --out "$out/$dir" "$@" > "$out/$dir.txt" || code=$?
  if [ "$code" -ne 0 ] && [ "$code" -ne 4 ]; then
    echo "bench/model_wrong.sh: $dir: bench exited $code (see $out/$dir.txt)" >&2
    exit "$code"
  fi
}
for f in "${families[@]}"; do
  echo "== $f" >&2
  run "$f" --family "$f" --backends bullet --ablation model-only,model+refit,model+td,learning-only,both
  [ "${MODEL_WRONG_ANALYTIC:-0}" = 1 ] && run "$f-analytic" --family "$f" --backends analytic --ablation model-only,both
done
code=0
$bin aggregate "$out"/*/runs.jsonl --out "$out" > "$out/aggregate.txt" || code=$?
[ "$code" -eq 0 ] || [ "$code" -eq 4 ] || exit "$code"
python3 bench/learning_curves.py "$out" "$out"/*/runs.jsonl
cat "$out/ablation.md"
