#!/usr/bin/env bash
# Regenerates bench/results/learning/ablation/: what learning adds, family by family.
# Each family's test split runs on the same instances and seeds in the modes of
# `bench --ablation` (model only, learning only, both; on physics2dof also the model
# with each kind of learning alone) with the default configuration and the
# value-iteration planner; then one aggregate (ablation.md is docs/results.md's table).
# About 40 minutes on a 2-core machine with THREADS=1.
#   bench/ablation.sh [FAMILY ...]   (default: every family but the chain)
#   SEEDS=1 THREADS=2 bench/ablation.sh
# Where a family runs how: physics2dof differs from the paper task only in its Bullet
# world, so it runs on Bullet alone; learning alone on the 6-D families
# (two_balls2dof, arm3dof) is the paper's RBF over the whole state, 8^6 = 262,144
# centres, more than 5 minutes for one run, so they compare model only and both;
# relocate2dof's learning-only runs on Bullet take about a minute each, so it and the
# 6-D families run 10 instances, the others 20. physics2dof(motor_gain=G) is the same
# instances with every drive at gain G (10 each): G = 1, the drives the model
# describes exactly, and G = 2, twice as fast as it says.
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${SEEDS:-1}
threads=${THREADS:-1}
bin=${ANTICIPATE:-build/app/anticipate}
out=bench/results/learning/ablation
mkdir -p "$out"
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(carriage1dof physics2dof "physics2dof(motor_gain=1)" "physics2dof(motor_gain=2)" relocate2dof two_balls2dof arm3dof)
for f in "${families[@]}"; do
  echo "== $f" >&2
  backends=bullet,analytic instances=20 modes=model-only,learning-only,both variant=()
  dir="${f//[^A-Za-z0-9_]/_}"  # physics2dof(motor_gain=2) -> physics2dof_motor_gain_2_
  case "$f" in
    physics2dof) backends=bullet modes=model-only,model+refit,model+td,learning-only,both ;;
    physics2dof\(*) backends=bullet instances=10 modes=model-only,model+refit,model+td,both options=${f#*\(} variant=(--variant "${options%)}") ;;
    relocate2dof) instances=10 ;;
    two_balls2dof | arm3dof) instances=10 modes=model-only,both ;;
  esac
  # Exit 4 (some runs failed) still leaves whole records; anything else is a broken
  # sweep whose old records must not be published as new.
  code=0
  rm -rf "${out:?}/$dir"  # files an older sweep wrote and this one does not must not stay beside its records
  $bin bench --family "$f" --split test --instances "$instances" --seeds "$seeds" --backends "$backends" \
    --configs default --planners value_iteration --ablation "$modes" "${variant[@]}" --threads "$threads" \
    --out "$out/$dir" > "$out/$dir.txt" || code=$?
  if [ "$code" -ne 0 ] && [ "$code" -ne 4 ]; then
    echo "bench/ablation.sh: $f: bench exited $code (see $out/$dir.txt)" >&2
    exit "$code"
  fi
done
code=0
$bin aggregate "$out"/*/runs.jsonl --out "$out" > "$out/aggregate.txt" || code=$?
[ "$code" -eq 0 ] || [ "$code" -eq 4 ] || exit "$code"
# Success against TD samples per family and learning mode.
python3 bench/learning_curves.py bench/results/learning/curves/ablation "$out"/*/runs.jsonl
cat "$out/ablation.md"
