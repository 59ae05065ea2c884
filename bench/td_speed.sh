#!/usr/bin/env bash
# Regenerates bench/results/learning/td_speed/: why TD from zero needs so many samples,
# one change at a time (issue 21, item 2). Learning only (`--set model_prior=false
# --set model_refit=false` under the default), relocate2dof, value iteration; each
# variant changes one TD setting against the baseline on the same instances and seed,
# so the aggregate's rows pair. docs/deviations.md#td-speed reads the table.
#   bench/td_speed.sh [VARIANT ...]   (default: all below)
#   SPLIT=test INSTANCES=10 SEEDS=1 THREADS=2 BACKENDS=analytic FAMILY=relocate2dof bench/td_speed.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/lib.sh
split=${SPLIT:-test}
instances=${INSTANCES:-10}
seeds=${SEEDS:-1}
threads=${THREADS:-2}
backends=${BACKENDS:-analytic}
family=${FAMILY:-relocate2dof}
bin=${ANTICIPATE:-build/app/anticipate}
out=${OUT:-bench/results/learning/td_speed}/${family}_${backends//,/_}
mkdir -p "$out"
# name: the --set options it adds to learning only.
declare -A variants=(
  [baseline]=""
  [eta_0.005]="eta=0.005"
  [eta_0.1]="eta=0.1"
  [centres_12]="rbf_centres=12"
  [explore_0.5]="exploration_sigma=0.5"
  [trace_0.05]="td_update=trace trace_time_constant=0.05 trace_eta=0.5"
  [trace_0.5]="td_update=trace trace_time_constant=0.5 trace_eta=0.5"
  [target_feature]="target_feature=true"
  [trial_3s]="trial_seconds=3"
  [tolerance_0.005]="reach_tolerance=0.005"
  [stall_0.5s]="stall_seconds=0.5"
  [stall_0.5s_trials_1000]="stall_seconds=0.5 max_trials=1000"
  [stall_0.5s_trials_3000]="stall_seconds=0.5 max_trials=3000"
)
order=(baseline eta_0.005 eta_0.1 centres_12 explore_0.5 trace_0.05 trace_0.5 target_feature trial_3s tolerance_0.005 stall_0.5s stall_0.5s_trials_1000 stall_0.5s_trials_3000)
chosen=("$@")
[ ${#chosen[@]} -gt 0 ] || chosen=("${order[@]}")
for v in "${chosen[@]}"; do
  [ -n "${variants[$v]+set}" ] || { echo "bench/td_speed.sh: unknown variant $v (${order[*]})" >&2; exit 2; }
  echo "== $family $v" >&2
  sets=(--set model_prior=false --set model_refit=false)
  for s in ${variants[$v]}; do sets+=(--set "$s"); done
  bench_records "$out/$v" "$out/$v.txt" -- --family "$family" --split "$split" --instances "$instances" \
    --seeds "$seeds" --configs default --planners value_iteration --backends "$backends" --threads "$threads" \
    --no-scaling -q --variant "$v" "${sets[@]}"
done
aggregate_records "$out" "$out"/*/runs.jsonl
python3 bench/learning_curves.py bench/results/learning/curves/td_speed_${family}_${backends//,/_} "$out"/*/runs.jsonl
