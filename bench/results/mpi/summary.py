"""Figures from the records measure.sh kept: runs/s per layout (sweep wall = the
latest `finished`, each process's clock starting with its batch; and the whole
process), and the MPI executor's cost per run: on the trivial sweep, the median gap
between one worker's consecutive runs (finished -> next started) on rank 1 against
the serial executor's."""
import json, pathlib, statistics, sys

out = pathlib.Path(sys.argv[1])

def records(name):
    return [json.loads(l) for l in (out / f"{name}.jsonl").read_text().splitlines() if l]

def wall(name):
    return float((out / f"{name}.wall").read_text())

def gaps(recs, rank):
    mine = sorted((r["started"], r["finished"]) for r in recs if r.get("rank", 0) == rank and r["worker"] == 0)
    return [b[0] - a[1] for a, b in zip(mine, mine[1:])]

print("sweep: relocate2dof test, 10 instances x 2 seeds, analytic, value_iteration (20 runs)")
print(f"{'layout':<12} {'runs/s (sweep)':>15} {'runs/s (process)':>17} {'ratio to 1 thread':>18}  runs by rank")
base = None
for layout in ["threads1", "threads2", "np1", "np2"]:
    sweep_rate, process_rate, by_rank = [], [], {}
    for name in sorted(p.stem for p in out.glob(f"sweep_{layout}_*.jsonl")):
        recs = records(name)
        sweep_rate.append(len(recs) / max(r["finished"] for r in recs))
        process_rate.append(len(recs) / wall(name))
        for r in recs:
            by_rank[r.get("rank", 0)] = by_rank.get(r.get("rank", 0), 0) + 1
    s, p = statistics.median(sweep_rate), statistics.median(process_rate)
    base = base or s
    print(f"{layout:<12} {s:>15.2f} {p:>17.2f} {s / base:>17.2f}x  {dict(sorted(by_rank.items()))}")

serial, np2 = records("trivial_serial"), records("trivial_np2")
g0 = statistics.median(gaps(serial, 0))
g1 = statistics.median(gaps(np2, 1))
run = statistics.median(r["wall_seconds"] for r in serial)
print()
print(f"trivial: chain2, 1 iteration, 400 runs; median run {run * 1e3:.2f} ms")
print(f"gap between a worker's runs: serial {g0 * 1e6:.0f} us, MPI rank 1 {g1 * 1e6:.0f} us"
      f" -> MPI executor overhead {(g1 - g0) * 1e6:.0f} us per run")
print(f"runs/s: serial {len(serial) / wall('trivial_serial'):.1f}, mpirun -np 2 {len(np2) / wall('trivial_np2'):.1f} (whole process)")
