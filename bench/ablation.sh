#!/usr/bin/env bash
# Regenerates bench/results/learning/ablation/: what learning adds, family by family.
# Each family's test split runs three ways on the same instances and seeds (`bench
# --ablation`: model only, learning only, both) with the default configuration and
# the value-iteration planner; then one aggregate (ablation.md is the README's table).
#   bench/ablation.sh [FAMILY ...]      (default: carriage1dof physics2dof relocate2dof)
#   INSTANCES=20 SEEDS=1 BACKENDS=bullet,analytic bench/ablation.sh
# physics2dof differs from the paper task only in its Bullet world, so it runs on
# Bullet alone. Learning-only runs spend far more wall than the others (minutes per
# family on a 2-core machine).
set -euo pipefail
cd "$(dirname "$0")/.."
instances=${INSTANCES:-20}
seeds=${SEEDS:-1}
backends=${BACKENDS:-bullet,analytic}
bin=${ANTICIPATE:-build/app/anticipate}
out=bench/results/learning/ablation
mkdir -p "$out"
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(carriage1dof physics2dof relocate2dof)
for f in "${families[@]}"; do
  echo "== $f" >&2
  b=$backends
  [ "$f" = physics2dof ] && b=bullet
  $bin bench --family "$f" --split test --instances "$instances" --seeds "$seeds" --backends "$b" \
    --configs default --planners value_iteration --ablation --out "$out/$f" > "$out/$f.txt" || true
done
$bin aggregate "$out"/*/runs.jsonl --out "$out" > "$out/aggregate.txt" || true
cat "$out/ablation.md"
