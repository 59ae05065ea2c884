#!/usr/bin/env bash
# Regenerates bench/results/learning/gain_actor/: the `learning` preset with the gain
# actor (td.policy = gain_actor: Eq. 7 times a learned gain, learning/gain_actor.h) and
# the worst-corner exit value (td.exit = worst) it learns from, on the test split's
# instances and seed of bench/learning_preset.sh, so each run pairs with the preset's
# own committed record (bench/results/learning/preset/F_B_learning/).
# bench/preset_ablation.py prints the paired table (gain_actor.md), and
# bench/learning_curves.py draws the curves (bench/results/learning/curves/gain_actor/).
#   bench/gain_actor.sh [FAMILY ...]   (default: relocate2dof carriage1dof physics2dof)
#   INSTANCES=20 THREADS=2 bench/gain_actor.sh
# About 6 minutes on a 2-core machine with THREADS=2 for the three families (measured).
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/lib.sh
instances=${INSTANCES:-20}
seeds=${SEEDS:-1}
threads=${THREADS:-2}
backends=${BACKENDS:-analytic,bullet}
bin=${ANTICIPATE:-build/app/anticipate}
out=${OUT:-bench/results/learning/gain_actor}
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(relocate2dof carriage1dof physics2dof)
mkdir -p "$out"
for family in "${families[@]}"; do
  for backend in ${backends//,/ }; do
    echo "== $family $backend: learning, the gain actor" >&2
    bench_records "$out/${family}_${backend}_gain_actor" "$out/${family}_${backend}_gain_actor.txt" -- \
      --family "$family" --split test --instances "$instances" --seeds "$seeds" --planners value_iteration \
      --backends "$backend" --threads "$threads" --no-scaling -q --configs learning \
      --set td_policy=gain_actor --set exit_value=worst --variant gain_actor
  done
done
python3 bench/preset_ablation.py bench/results/learning/preset "$out" | tee "$out/gain_actor.md"
curves=${CURVES:-bench/results/learning/curves/gain_actor}
rm -rf "${curves:?}"
python3 bench/learning_curves.py --overlay "$curves" bench/results/learning/preset/*_learning/runs.jsonl \
  "$out"/*_gain_actor/runs.jsonl
