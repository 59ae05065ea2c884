#!/usr/bin/env bash
# Regenerates bench/results/baselines/ (docs/baselines.md): the hierarchical learners
# (`anticipate bench`: --config paper, learning only, default) and flat PPO and SAC on
# the same test instances, then the tables (baselines.md), runs.csv, curves.jsonl and
# the gnuplot plots (plots/*.png). Needs the release build (scripts/setup.sh) and
# python3-torch (scripts/test.sh installs it). An interrupted sweep resumes where it
# stopped (finished runs are kept in raw/runs.jsonl); FRESH=1 starts over.
#   bench/baselines/run.sh
#   PPO_INSTANCES=5 SAC_INSTANCES=3 PPO_BUDGET=2400000 SAC_BUDGET=400000 bench/baselines/run.sh
# About 75 minutes of one core with the defaults, as measured (bench/results/baselines/:
# PPO 47k env samples/s on the analytic plant, 9-27k/s on Bullet; SAC 1.3-1.5k/s, one
# gradient step per decision), plus 3 minutes for the hierarchy.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-bench/results/baselines}
py=/usr/bin/python3   # Debian's interpreter: the module is built for it, torch is its package
export PYTHONPATH="$PWD/build/python" OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
args=(--out "$out" --families "${FAMILIES:-relocate2dof:analytic,carriage1dof:analytic,physics2dof:bullet}"
      --ppo-budget "${PPO_BUDGET:-2400000}" --sac-budget "${SAC_BUDGET:-400000}")
[ "${FRESH:-0}" = 1 ] && rm -rf "${out:?}/raw"
mkdir -p "$out"
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "cores: $(getconf _NPROCESSORS_ONLN); load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "torch: $($py -c 'import torch; print(torch.__version__)')"
  echo "anticipate: $(build/app/anticipate --version | head -1)"
} > "$out/machine.txt"
nice -n 10 $py bench/baselines/run.py hier "${args[@]}" --instances "${INSTANCES:-5}"
nice -n 10 $py bench/baselines/run.py train "${args[@]}" --ppo-instances "${PPO_INSTANCES:-5}" \
  --sac-instances "${SAC_INSTANCES:-3}"
echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/machine.txt"
$py bench/baselines/run.py report "${args[@]}"
