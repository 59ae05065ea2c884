"""Figures from the records measure.sh kept: runs/s per layout (sweep wall = the
latest `finished`, each process's clock starting with its batch; and the whole
process), and the MPI executor's cost per run from trivial sweeps of two sizes."""
import json, pathlib, statistics, sys

out = pathlib.Path(sys.argv[1])

def records(name):
    return [json.loads(l) for l in (out / f"{name}.jsonl").read_text().splitlines() if l]

def wall(name):
    return float((out / f"{name}.wall").read_text())

print("sweep: relocate2dof test, 10 instances x 2 seeds, analytic, value_iteration, 1 iteration, early_stopping off (20 runs)")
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

def layout_free(name):
    keep = lambda r: {k: v for k, v in r.items() if k not in ("wall_seconds", "started", "finished", "peak_rss_mb", "worker", "rank", "host")}
    return [json.dumps(keep(r), sort_keys=True) for r in sorted(records(name), key=lambda r: r["index"])]

names = sorted(p.stem for p in out.glob("sweep_*.jsonl"))
same = all(layout_free(n) == layout_free(names[0]) for n in names)
print(f"records without layout fields identical across all {len(names)} sweeps: {same}")

# trivial.txt: "layout runs cpu_seconds wall_seconds" lines, 3 rounds.
rows = [l.split() for l in (out / "trivial.txt").read_text().splitlines() if l]
med = lambda layout, n, col: statistics.median(float(r[col]) for r in rows if r[0] == layout and int(r[1]) == n)
print()
print("trivial sweep: chain2, 1 iteration (about 1 ms a run); medians of 3, CPU = user + system of all processes")
for layout in ["serial", "np2"]:
    print(f"  {layout:<7} 400 runs: {med(layout, 400, 2):6.2f} s CPU {med(layout, 400, 3):6.2f} s wall;"
          f"  1600 runs: {med(layout, 1600, 2):6.2f} s CPU {med(layout, 1600, 3):6.2f} s wall")
per = lambda layout, col: (med(layout, 1600, col) - med(layout, 400, col)) / 1200
print(f"  per extra run: serial {per('serial', 2) * 1e3:.2f} ms CPU {per('serial', 3) * 1e3:.2f} ms wall;"
      f" mpirun -np 2 {per('np2', 2) * 1e3:.2f} ms CPU {per('np2', 3) * 1e3:.2f} ms wall")
print(f"  MPI executor overhead per run: {(per('np2', 2) - per('serial', 2)) * 1e3:.2f} ms CPU"
      f" (the polling and the waiting of both ranks), start-up"
      f" {(med('np2', 400, 2) - 400 * per('np2', 2)) - (med('serial', 400, 2) - 400 * per('serial', 2)):.2f} s CPU")
