#!/usr/bin/env bash
# Throughput of one sweep on 1 and 2 threads and 1 and 2 MPI processes, and the MPI
# executor's cost per run on trivial runs; writes bench/results/mpi/*.jsonl and
# summary.txt. Run from the repository root after a release build with MPI.
#   bench/results/mpi/measure.sh
set -euo pipefail
bin=${BIN:-build/app/anticipate}
out=bench/results/mpi
root=""
[ "$(id -u)" -eq 0 ] && root="--allow-run-as-root"
mpi="mpirun --oversubscribe $root"
# A family sweep (20 runs of a few tenths of a second) and trivial runs (chain2,
# one iteration: a few ms each) on the analytic plant.
sweep="bench --family relocate2dof --split test --instances 10 --seeds 2 --backends analytic --configs default --planners value_iteration"
trivial="bench --scenes chain2 --backends analytic --configs default --planners value_iteration --seeds 400 --no-scaling --set max_iterations=1"

timed() {  # NAME COMMAND...: runs it, keeps runs.jsonl as NAME.jsonl and the process wall in NAME.wall
  local name=$1; shift
  local dir; dir=$(mktemp -d)
  local t0 t1; t0=$(date +%s.%N)
  "$@" --out "$dir" > /dev/null
  t1=$(date +%s.%N)
  cp "$dir/runs.jsonl" "$out/$name.jsonl"
  echo "$t1 - $t0" | bc -l > "$out/$name.wall"
  rm -rf "$dir"
}

for round in 1 2; do  # alternate the layouts so that a drift of the shared machine hits all of them
  timed "sweep_threads1_$round" $bin $sweep --threads 1
  timed "sweep_threads2_$round" $bin $sweep --threads 2
  timed "sweep_np1_$round" $mpi -np 1 $bin $sweep
  timed "sweep_np2_$round" $mpi -np 2 $bin $sweep
done
timed trivial_serial $bin $trivial
timed trivial_np2 $mpi -np 2 $bin $trivial
/usr/bin/python3 "$out/summary.py" "$out" | tee "$out/summary.txt"
