#!/usr/bin/env bash
# Regenerates bench/results/learning/approximators/: learning only (no model prior, no
# refit: `--set model_prior=false --set model_refit=false` under the default
# configuration) with random Fourier features (value.approximator = random_features,
# docs/deviations.md#approximator) on the families' test splits, both backends, value
# iteration, and one aggregate. The grid of Gaussians' learning-only rows are the
# ablation's (bench/results/learning/ablation); on the 6-D families the grid does not
# run in a useful time (8^6 weights, 7^6 active centres per evaluation).
#   bench/approximators.sh [FAMILY ...]   (default: relocate2dof carriage1dof physics2dof two_balls2dof arm3dof)
#   INSTANCES=10 SEEDS=1 THREADS=2 BACKENDS=bullet,analytic bench/approximators.sh
set -euo pipefail
cd "$(dirname "$0")/.."
instances=${INSTANCES:-10}
seeds=${SEEDS:-1}
threads=${THREADS:-2}
backends=${BACKENDS:-bullet,analytic}
bin=${ANTICIPATE:-build/app/anticipate}
out=bench/results/learning/approximators
mkdir -p "$out"
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(relocate2dof carriage1dof physics2dof two_balls2dof arm3dof)
for f in "${families[@]}"; do
  echo "== $f" >&2
  rm -rf "${out:?}/$f"  # an older sweep's files must not stay beside this one's records
  code=0
  # Exit 4 (some runs unsolved) still leaves whole records.
  $bin bench --family "$f" --split test --instances "$instances" --seeds "$seeds" --configs default \
    --planners value_iteration --backends "$backends" --threads "$threads" --no-scaling -q \
    --set model_prior=false --set model_refit=false --set approximator=random_features \
    --variant random_features --out "$out/$f" > "$out/$f.txt" || code=$?
  if [ "$code" -ne 0 ] && [ "$code" -ne 4 ]; then
    echo "bench/approximators.sh: $f: bench exited $code (see $out/$f.txt)" >&2
    exit "$code"
  fi
done
code=0
$bin aggregate "$out"/*/runs.jsonl --out "$out" > "$out/aggregate.txt" || code=$?
[ "$code" -eq 0 ] || [ "$code" -eq 4 ] || exit "$code"
python3 bench/learning_curves.py bench/results/learning/curves/approximators "$out"/*/runs.jsonl
