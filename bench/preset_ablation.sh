#!/usr/bin/env bash
# Regenerates bench/results/learning/preset_ablation/: what each of the `learning`
# preset's choices adds, one at a time. Each variant is `--config learning` with one
# setting put back to `default`'s value (or the switch turned off), on the test split's
# instances and seed of bench/learning_preset.sh, so each run pairs with the preset's
# own committed record (bench/results/learning/preset/F_B_learning/). Beside them, the
# same instances under `default` with the model: model only and model + refit (the
# modes of `bench --ablation`), so the preset's learning is paired with what the model
# alone does. bench/preset_ablation.py prints the table docs/deviations.md reads, and
# bench/learning_curves.py draws the curves (bench/results/learning/curves/preset_ablation/).
#   bench/preset_ablation.sh [FAMILY ...]   (default: relocate2dof carriage1dof physics2dof)
#   VARIANTS="nu=0.01 trials=20" INSTANCES=20 THREADS=2 bench/preset_ablation.sh
# A variant is NAME=VALUE (one --set, labelled by itself) or LABEL:NAME=VALUE,NAME=VALUE
# (several, labelled LABEL). MODEL_RUNS=0 skips the model's runs and reads them from
# MODEL_DIR (default OUT) instead; TABLE names the table's file in OUT.
# About 80 minutes on a 2-core machine with THREADS=2 for the three families (measured).
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/lib.sh
instances=${INSTANCES:-20}
seeds=${SEEDS:-1}
threads=${THREADS:-2}
backends=${BACKENDS:-analytic,bullet}
bin=${ANTICIPATE:-build/app/anticipate}
out=${OUT:-bench/results/learning/preset_ablation}
model_runs=${MODEL_RUNS:-1}
model_dir=${MODEL_DIR:-$out}
table=${TABLE:-preset_ablation.md}
# One setting each, put back to `default`'s value: the preset's own seven choices but
# `approximator` (below six coordinates `auto` is the grid, the same trace), then the
# TD switches it shares with `default`, turned off.
variants=(${VARIANTS:-exploration_sigma=0 random_starts=false train_until_reached=false early_stopping=false
  keep_best=false nu=0.01 trials=20 max_trials=200 stall_seconds=0 rbf_budget=32768 input_hold=0})
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(relocate2dof carriage1dof physics2dof)
mkdir -p "$out"
for family in "${families[@]}"; do
  for backend in ${backends//,/ }; do
    common=(--family "$family" --split test --instances "$instances" --seeds "$seeds" --planners value_iteration
            --backends "$backend" --threads "$threads" --no-scaling -q)
    if [ "$model_runs" != 0 ]; then
      echo "== $family $backend: default, model only and model + refit" >&2
      bench_records "$model_dir/${family}_${backend}_model" "$model_dir/${family}_${backend}_model.txt" -- \
        "${common[@]}" --configs default --ablation model-only,model+refit
    fi
    for v in "${variants[@]}"; do
      label=$v settings=$v
      case "$v" in *:*) label=${v%%:*} settings=${v#*:} ;; esac
      sets=()
      for s in ${settings//,/ }; do sets+=(--set "$s"); done
      echo "== $family $backend: learning, $label" >&2
      bench_records "$out/${family}_${backend}_${label//[^A-Za-z0-9_.]/_}" \
        "$out/${family}_${backend}_${label//[^A-Za-z0-9_.]/_}.txt" -- \
        "${common[@]}" --configs learning "${sets[@]}" --variant "$label"
    done
  done
done
python3 bench/preset_ablation.py bench/results/learning/preset "$out" "$model_dir" | tee "$out/$table"
# Success against TD samples: per family and backend one plot, a line per variant, the
# preset's own runs and the model's.
curves=${CURVES:-bench/results/learning/curves/preset_ablation}
rm -rf "${curves:?}"
model_records=()
[ "$model_dir" = "$out" ] || model_records=("$model_dir"/*_model/runs.jsonl)
python3 bench/learning_curves.py --overlay "$curves" bench/results/learning/preset/*_learning/runs.jsonl \
  "$out"/*_*/runs.jsonl "${model_records[@]}"
