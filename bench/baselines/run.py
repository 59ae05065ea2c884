#!/usr/bin/env python3
"""The flat-baseline bench (docs/baselines.md): PPO and SAC on each family's test
instances, the hierarchical learners on the same instances, the tables and the plots.

    run.py train   --out DIR [--families ...] [--budget B] [--ppo-instances N] [--sac-instances N]
    run.py hier    --out DIR [--families ...] [--instances N] [--anticipate PATH]
    run.py report  --out DIR [--families ...] [--budget B]

`train` runs bench/baselines/train.py once per (algorithm, instance) in a subprocess,
skipping runs whose record is already in DIR/raw/runs.jsonl (so an interrupted sweep
resumes); `hier` runs `anticipate bench` (--config paper and default, and default with
--set model_prior=false --set model_refit=false: learning only); `report` writes
DIR/baselines.md (the tables), DIR/runs.csv, DIR/curves.jsonl, and DIR/plots/*.png
(gnuplot) from the raw records alone.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)

from flat import wilson  # noqa: E402

# family -> backend it runs on. physics2dof differs from the paper task only in its
# Bullet world (on the analytic backend every instance is the paper's task), so it
# runs on Bullet; the others on the analytic plant.
DEFAULT_FAMILIES = "relocate2dof:analytic,carriage1dof:analytic,physics2dof:bullet"
HIER = [("paper", ["--configs", "paper"]),
        ("learning-only", ["--configs", "default", "--set", "model_prior=false", "--set", "model_refit=false"]),
        ("default", ["--configs", "default"])]
LEARNERS = ["ppo", "sac"] + [h for h, _ in HIER]
LABEL = {"ppo": "PPO (flat)", "sac": "SAC (flat)", "paper": "hierarchy, --config paper",
         "learning-only": "hierarchy, learning only", "default": "hierarchy, default"}


def families_of(text):
    out = []
    for item in text.split(","):
        family, _, backend = item.partition(":")
        out.append((family, backend or "analytic"))
    return out


def read_jsonl(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def run_key(r):
    return (r["algo"], r["id"], r["backend"], int(r["seed"]), int(r["budget"]))


def cmd_train(a):
    raw = os.path.join(a.out, "raw")
    os.makedirs(os.path.join(raw, "curves"), exist_ok=True)
    runs_path = os.path.join(raw, "runs.jsonl")
    done = {run_key(r) for r in read_jsonl(runs_path)}
    counts = {"ppo": a.ppo_instances, "sac": a.sac_instances}
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    for family, backend in families_of(a.families):
        for algo in ("ppo", "sac"):
            for k in range(counts[algo]):
                env_id = f"{family}:test:{k}"
                key = (algo, env_id, backend, a.seed, a.budget)
                if key in done:
                    continue
                curve = os.path.join(raw, "curves", f"{algo}_{family}_test_{k}_{backend}_seed{a.seed}.jsonl")
                if os.path.exists(curve):
                    os.remove(curve)
                print(f"== {algo} {env_id} {backend}", file=sys.stderr, flush=True)
                subprocess.run([sys.executable, os.path.join(HERE, "train.py"), algo, env_id, "--backend", backend,
                                "--seed", str(a.seed), "--budget", str(a.budget), "--eval-every", str(a.eval_every),
                                "--curve", curve, "--result", runs_path], check=True, env=env)


def cmd_hier(a):
    raw = os.path.join(a.out, "raw", "hier")
    os.makedirs(raw, exist_ok=True)
    for family, backend in families_of(a.families):
        for name, args in HIER:
            out = os.path.join(raw, f"{family}-{name}")
            print(f"== hierarchy {name} {family} {backend}", file=sys.stderr, flush=True)
            code = subprocess.run([a.anticipate, "bench", "--family", family, "--split", "test", "--instances",
                                   str(a.instances), "--seeds", "1", "--backends", backend, "--planners",
                                   "value_iteration", "--no-scaling", "--threads", "1", "--out", out] + args,
                                  stdout=open(out + ".txt", "w")).returncode
            if code not in (0, 4):
                sys.exit(f"run.py hier: anticipate bench exited {code} (see {out}.txt)")


def hier_rows(a, family, name):
    rows = []
    for r in read_jsonl(os.path.join(a.out, "raw", "hier", f"{family}-{name}", "runs.jsonl")):
        if "error" in r and not r.get("status"):
            continue
        rows.append({"learner": name, "id": r["spec"]["scene"], "backend": r["spec"]["backend"],
                     "seed": r["spec"]["seed"], "solved": bool(r["solved"]),
                     # the hierarchy stops when solved: its samples are the samples to success
                     "first_success_samples": r["td_samples"] if r["solved"] else None,
                     "first_success_all_samples": r["steps"] if r["solved"] else None,
                     "samples": r["td_samples"], "all_samples": r["steps"],
                     "wall_seconds": r["wall_seconds"], "cpu_seconds": None, "status": r.get("status", "")})
    return rows


def base_rows(a, family, backend, algo):
    rows = []
    for r in read_jsonl(os.path.join(a.out, "raw", "runs.jsonl")):
        if r["algo"] != algo or r["family"] != family or r["backend"] != backend or r["budget"] != a.budget:
            continue
        rows.append({"learner": algo, "id": r["id"], "backend": r["backend"], "seed": r["seed"],
                     "solved": r["solved"], "first_success_samples": r["first_success_samples"],
                     "first_success_all_samples": r.get("first_success_all_samples"),
                     "samples": r["samples"], "all_samples": r["samples"] + r["eval_samples"],
                     "wall_seconds": r["wall_seconds"], "cpu_seconds": r["cpu_seconds"],
                     "status": "solved" if r["solved"] else "budget spent",
                     "train_episodes": r["train_episodes"], "train_successes": r["train_successes"],
                     "first_train_success_samples": r["first_train_success_samples"]})
    return rows


def fmt_k(v):
    if v is None:
        return "-"
    if v >= 1e6:
        return f"{v / 1e6:.2f}M"
    if v >= 1e3:
        return f"{v / 1e3:.0f}k" if v >= 1e4 else f"{v / 1e3:.1f}k"
    return f"{v:.0f}"


def med(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def summary_line(rows, budget):
    n = len(rows)
    k = sum(r["solved"] for r in rows)
    lo, hi = wilson(k, n)
    solved = [r for r in rows if r["solved"]]
    within = sum(1 for r in solved if r["first_success_all_samples"] is not None
                 and r["first_success_all_samples"] <= budget)
    first = [r["first_success_all_samples"] for r in solved]
    first_td = [r["first_success_samples"] for r in solved]
    cpu = [r["cpu_seconds"] for r in rows if r["cpu_seconds"] is not None]
    return {"n": n, "solved": k, "rate": k / n if n else 0.0, "lo": lo, "hi": hi, "within": within,
            "first_median": med(first), "first_min": min(first) if first else None,
            "first_max": max(first) if first else None, "first_td_median": med(first_td),
            "spent_median": med([r["all_samples"] for r in rows]),
            "wall_median": med([r["wall_seconds"] for r in rows]), "wall_total": sum(r["wall_seconds"] for r in rows),
            "cpu_total": sum(cpu) if cpu else None}


def cmd_report(a):
    out = a.out
    plots = os.path.join(out, "plots")
    data_dir = os.path.join(out, "plots", "data")
    os.makedirs(data_dir, exist_ok=True)
    all_rows = []
    md = ["# Flat RL baselines beside the hierarchy (test split)", "",
          f"Generated by `bench/baselines/run.sh` (`run.py report`); budget {fmt_k(a.budget)} env samples per "
          "baseline run; docs/baselines.md says what every column means.", ""]
    curves_out = open(os.path.join(out, "curves.jsonl"), "w")
    for family, backend in families_of(a.families):
        rows = {algo: base_rows(a, family, backend, algo) for algo in ("ppo", "sac")}
        for name, _ in HIER:
            rows[name] = hier_rows(a, family, name)
        md += [f"## {family} ({backend})", "",
               "| learner | runs | success (Wilson 95%) | solved within the baselines' budget | env samples to first "
               "success, median (min-max) | TD / training samples to first success, median | env samples per run, "
               "median | wall per run, median | wall, all runs |",
               "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for learner in LEARNERS:
            rs = rows[learner]
            all_rows += [dict(r, family=family) for r in rs]
            if not rs:
                md.append(f"| {LABEL[learner]} | 0 | not run | - | - | - | - | - | - |")
                continue
            s = summary_line(rs, a.budget)
            rng = "-" if s["first_median"] is None else (
                f"{fmt_k(s['first_median'])} ({fmt_k(s['first_min'])}-{fmt_k(s['first_max'])})")
            md.append(f"| {LABEL[learner]} | {s['n']} | {s['solved']}/{s['n']} = {100 * s['rate']:.0f}% "
                      f"[{100 * s['lo']:.0f}%, {100 * s['hi']:.0f}%] | {s['within']}/{s['n']} | {rng} | "
                      f"{fmt_k(s['first_td_median'])} | {fmt_k(s['spent_median'])} | {s['wall_median']:.2f} s | "
                      f"{s['wall_total']:.1f} s |")
            # success-vs-samples: the fraction of this learner's runs solved by then
            firsts = sorted(r["first_success_all_samples"] for r in rs if r["solved"])
            with open(os.path.join(data_dir, f"{family}_{learner}.dat"), "w") as f:
                f.write("# env samples, fraction of runs solved\n")
                f.write(f"100 0\n")
                for i, v in enumerate(firsts):
                    f.write(f"{max(v, 100)} {(i + 1) / len(rs)}\n")
                f.write(f"{3e6} {len(firsts) / len(rs)}\n")
        md.append("")
        ppo_sac = [r for algo in ("ppo", "sac") for r in rows[algo]]
        if ppo_sac:
            tr = [f"{LABEL[algo]}: {sum(r['train_successes'] for r in rows[algo])} successful training episodes "
                  f"of {sum(r['train_episodes'] for r in rows[algo])}" for algo in ("ppo", "sac") if rows[algo]]
            md += ["Training episodes (stochastic policy): " + "; ".join(tr) + ".", ""]
        # learning curves of the baselines: mean evaluation return and solved fraction over runs
        for algo in ("ppo", "sac"):
            curves = {}
            for r in rows[algo]:
                path = os.path.join(out, "raw", "curves",
                                    f"{algo}_{family}_test_{r['id'].split(':')[-1]}_{backend}_seed{r['seed']}.jsonl")
                for c in read_jsonl(path):
                    curves_out.write(json.dumps(c) + "\n")
                    curves.setdefault(c["samples"] // a.eval_every, []).append(c)
            with open(os.path.join(data_dir, f"{family}_{algo}_return.dat"), "w") as f:
                f.write("# env samples (training), mean eval return, fraction of evaluations that succeed, runs\n")
                for b in sorted(curves):
                    cs = curves[b]
                    f.write(f"{statistics.mean(c['samples'] for c in cs):.0f} "
                            f"{statistics.mean(c['eval_return'] for c in cs):.4f} "
                            f"{sum(c['eval_success'] for c in cs) / len(cs):.4f} {len(cs)}\n")
        plot(family, backend, data_dir, plots, a.budget)
    curves_out.close()
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        cols = ["family", "learner", "id", "backend", "seed", "solved", "first_success_samples",
                "first_success_all_samples", "samples", "all_samples", "wall_seconds", "cpu_seconds", "status"]
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in all_rows:
            w.writerow(r)
    with open(os.path.join(out, "baselines.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


def plot(family, backend, data_dir, plots, budget):
    styles = {"ppo": "lw 2 lc rgb '#d62728'", "sac": "lw 2 lc rgb '#ff7f0e'", "paper": "lw 2 lc rgb '#7f7f7f'",
              "learning-only": "lw 2 lc rgb '#1f77b4'", "default": "lw 2 lc rgb '#2ca02c'"}
    lines = [f"'{os.path.join(data_dir, f'{family}_{l}.dat')}' using 1:2 with steps {styles[l]} title '{LABEL[l]}'"
             for l in LEARNERS if os.path.exists(os.path.join(data_dir, f"{family}_{l}.dat"))]
    script = f"""set terminal pngcairo size 900,540 font 'sans,11'
set output '{os.path.join(plots, f'{family}_success.png')}'
set title '{family} ({backend}), test split: runs solved vs env samples'
set logscale x
set xrange [100:3e6]
set yrange [-0.02:1.05]
set xlabel 'env samples (control steps; baselines: training + evaluation, hierarchy: every plant step)'
set ylabel 'fraction of runs solved'
set key bottom right
set grid
set arrow from {budget},-0.02 to {budget},1.05 nohead dt 2 lc rgb '#000000'
set label 'baseline budget' at {budget},1.0 right offset -0.5,0
plot {', '.join(lines)}
"""
    ret = [f"'{os.path.join(data_dir, f'{family}_{l}_return.dat')}' using 1:2 with linespoints {styles[l]} "
           f"title '{LABEL[l]}'" for l in ("ppo", "sac")
           if os.path.getsize(os.path.join(data_dir, f"{family}_{l}_return.dat")) > 90]
    if ret:
        script += f"""unset arrow
unset label
unset logscale x
set output '{os.path.join(plots, f'{family}_return.png')}'
set title '{family} ({backend}): the deterministic policy from the initial state, mean over runs'
set xrange [0:{budget * 1.05}]
set autoscale y
set xlabel 'env samples (training)'
set ylabel 'evaluation return (sum of decision rewards)'
set key bottom right
plot {', '.join(ret)}
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", choices=["train", "hier", "report"])
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results", "baselines"))
    p.add_argument("--families", default=DEFAULT_FAMILIES, help="FAMILY:BACKEND,... (default: %(default)s)")
    p.add_argument("--budget", type=int, default=500_000)
    p.add_argument("--eval-every", type=int, default=25_000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--ppo-instances", type=int, default=5)
    p.add_argument("--sac-instances", type=int, default=3)
    p.add_argument("--instances", type=int, default=5, help="hier: test instances 0..N-1")
    p.add_argument("--anticipate", default=os.path.join(ROOT, "build", "app", "anticipate"))
    a = p.parse_args()
    {"train": cmd_train, "hier": cmd_hier, "report": cmd_report}[a.command](a)


if __name__ == "__main__":
    main()
