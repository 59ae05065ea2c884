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
# --bind-to none: on a shared machine a rank pinned to a busy core runs slower than
# the scheduler would let it.
mpi="mpirun --oversubscribe --bind-to none $root"
# A family sweep (20 runs of a few tenths of a second: one iteration, TD training
# forced) and trivial runs (chain2, one iteration: about a millisecond each) on the
# analytic plant.
sweep="bench --family relocate2dof --split test --instances 10 --seeds 2 --backends analytic --configs default --planners value_iteration --set max_iterations=1 --set early_stopping=false"
trivial="bench --scenes chain2 --backends analytic --configs default --planners value_iteration --no-scaling --set max_iterations=1"

timed() {  # NAME COMMAND...: runs it, keeps runs.jsonl as NAME.jsonl and the process wall in NAME.wall
  local name=$1; shift
  local dir; dir=$(mktemp -d)
  local t0 t1; t0=$(date +%s.%N)
  "$@" --out "$dir" > /dev/null 2>> "$out/measure.log"
  t1=$(date +%s.%N)
  cp "$dir/runs.jsonl" "$out/$name.jsonl"
  awk -v a="$t0" -v b="$t1" "BEGIN { print b - a }" > "$out/$name.wall"
  rm -rf "$dir"
}

rm -f "$out/measure.log"
load_before=$(cut -d" " -f1-3 /proc/loadavg)
for round in 1 2; do  # alternate the layouts so that a drift of the shared machine hits all of them
  timed "sweep_threads1_$round" $bin $sweep --threads 1
  timed "sweep_threads2_$round" $bin $sweep --threads 2
  timed "sweep_np1_$round" $mpi -np 1 $bin $sweep
  timed "sweep_np2_$round" $mpi -np 2 $bin $sweep
done
# Overhead: CPU seconds (user + system, every process of the command) and wall of
# trivial sweeps of 400 and 1600 runs; the difference per extra run, MPI (2 ranks)
# against serial, is the executor's cost per run without the start-up.
cpu() {  # prints "cpu wall" of the command
  /usr/bin/python3 -c 'import resource, subprocess, sys, time
t = time.monotonic()
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print(r.ru_utime + r.ru_stime, time.monotonic() - t)' "$@"
}
: > "$out/trivial.txt"
for round in 1 2 3; do
  for n in 400 1600; do
    echo "serial $n $(cpu $bin $trivial --seeds $n)" >> "$out/trivial.txt"
    echo "np2 $n $(cpu $mpi -np 2 $bin $trivial --seeds $n)" >> "$out/trivial.txt"
  done
done
{
  echo "$(date -u +%FT%TZ), $(nproc) cores, load average before $load_before, after $(cut -d" " -f1-3 /proc/loadavg)"
  /usr/bin/python3 "$out/summary.py" "$out"
} | tee "$out/summary.txt"
