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
    budgets = {"ppo": a.ppo_budget, "sac": a.sac_budget}
    evals = {"ppo": a.ppo_eval_every, "sac": a.sac_eval_every}
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    for family, backend in families_of(a.families):
        for algo in ("ppo", "sac"):
            for k in range(counts[algo]):
                env_id = f"{family}:test:{k}"
                key = (algo, env_id, backend, a.seed, budgets[algo])
                if key in done:
                    continue
                curve = os.path.join(raw, "curves", f"{algo}_{family}_test_{k}_{backend}_seed{a.seed}.jsonl")
                if os.path.exists(curve):
                    os.remove(curve)
                print(f"== {algo} {env_id} {backend}", file=sys.stderr, flush=True)
                subprocess.run([sys.executable, os.path.join(HERE, "train.py"), algo, env_id, "--backend", backend,
                                "--seed", str(a.seed), "--budget", str(budgets[algo]), "--eval-every", str(evals[algo]),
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
                     "first_success_env_samples": r["steps"] if r["solved"] else None,
                     "samples": r["td_samples"], "env_samples": r["steps"],
                     "wall_seconds": r["wall_seconds"], "cpu_seconds": None, "status": r.get("status", "")})
    return rows


def base_rows(a, family, backend, algo):
    rows = []
    for r in read_jsonl(os.path.join(a.out, "raw", "runs.jsonl")):
        budget = a.ppo_budget if algo == "ppo" else a.sac_budget
        if r["algo"] != algo or r["family"] != family or r["backend"] != backend or r["budget"] != budget:
            continue
        rows.append({"learner": algo, "id": r["id"], "backend": r["backend"], "seed": r["seed"],
                     "solved": r["solved"], "first_success_samples": r["first_success_samples"],
                     # evaluation episodes measure, they do not feed learning: env samples are training samples
                     "first_success_env_samples": r["first_success_samples"],
                     "first_success_all_samples": r.get("first_success_all_samples"),
                     "samples": r["samples"], "env_samples": r["samples"], "eval_samples": r["eval_samples"],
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
    within = sum(1 for r in solved if r["first_success_env_samples"] <= budget)
    first = [r["first_success_env_samples"] for r in solved]
    first_td = [r["first_success_samples"] for r in solved]
    cpu = [r["cpu_seconds"] for r in rows if r["cpu_seconds"] is not None]
    return {"n": n, "solved": k, "rate": k / n if n else 0.0, "lo": lo, "hi": hi, "within": within,
            "first_median": med(first), "first_min": min(first) if first else None,
            "first_max": max(first) if first else None, "first_td_median": med(first_td),
            "spent_median": med([r["env_samples"] for r in rows]),
            "wall_median": med([r["wall_seconds"] for r in rows]), "wall_total": sum(r["wall_seconds"] for r in rows),
            "cpu_total": sum(cpu) if cpu else None}


def instance_cell(r):
    if r is None:
        return "not run"
    if r["solved"]:
        return fmt_k(r["first_success_env_samples"])
    return f"no ({fmt_k(r['env_samples'])})"


def cmd_report(a):
    out = a.out
    plots = os.path.join(out, "plots")
    data_dir = os.path.join(out, "plots", "data")
    os.makedirs(data_dir, exist_ok=True)
    common = min(a.ppo_budget, a.sac_budget)
    all_rows = []
    md = ["# Flat RL baselines beside the hierarchy (test split)", "",
          f"Generated by `bench/baselines/run.sh` (`run.py report`) from the records in `raw/`. Budgets: PPO "
          f"{fmt_k(a.ppo_budget)} env samples per run, SAC {fmt_k(a.sac_budget)}; the hierarchy's own cap is "
          "`max_sim_seconds` = 20,000 s = 2.4M control steps. Seed 1 everywhere. Env samples to success: "
          "training samples for the baselines (at the first deterministic evaluation from the initial state "
          "that reaches the final set; evaluation episodes are not counted), every plant step for the hierarchy "
          "(TD trials and greedy rollouts). docs/baselines.md says what every column means.", ""]
    curves_out = open(os.path.join(out, "curves.jsonl"), "w")
    for family, backend in families_of(a.families):
        rows = {algo: base_rows(a, family, backend, algo) for algo in ("ppo", "sac")}
        for name, _ in HIER:
            rows[name] = hier_rows(a, family, name)
        md += [f"## {family} ({backend})", "",
               f"| learner | runs | success (Wilson 95%) | solved within {fmt_k(common)} env samples | env samples to "
               "success, median (min-max) | of which TD samples (hierarchy), median | env samples per run, median "
               "| wall per run, median | wall, all runs |",
               "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for learner in LEARNERS:
            rs = rows[learner]
            all_rows += [dict(r, family=family) for r in rs]
            if not rs:
                md.append(f"| {LABEL[learner]} | 0 | not run | - | - | - | - | - | - |")
                continue
            s = summary_line(rs, common)
            rng = "-" if s["first_median"] is None else (
                f"{fmt_k(s['first_median'])} ({fmt_k(s['first_min'])}-{fmt_k(s['first_max'])})")
            td = fmt_k(s["first_td_median"]) if learner not in ("ppo", "sac") else "-"
            md.append(f"| {LABEL[learner]} | {s['n']} | {s['solved']}/{s['n']} = {100 * s['rate']:.0f}% "
                      f"[{100 * s['lo']:.0f}%, {100 * s['hi']:.0f}%] | {s['within']}/{s['n']} | {rng} | {td} | "
                      f"{fmt_k(s['spent_median'])} | {s['wall_median']:.2f} s | {s['wall_total']:.1f} s |")
            firsts = sorted(r["first_success_env_samples"] for r in rs if r["solved"])
            with open(os.path.join(data_dir, f"{family}_{learner}.dat"), "w") as f:
                f.write(f"# {LABEL[learner]}: env samples, fraction of its {len(rs)} runs solved by then\n")
                f.write("100 0\n")
                for i, v in enumerate(firsts):
                    f.write(f"{max(v, 100)} {(i + 1) / len(rs)}\n")
                f.write(f"{3e6:.0f} {len(firsts) / len(rs)}\n")
        md.append("")
        # per instance: env samples to success, or "no (samples spent)"
        ids = sorted({r["id"] for rs in rows.values() for r in rs}, key=lambda i: int(i.split(":")[-1]))
        if ids:
            md += ["Per instance (env samples to success; no (spent) where unsolved):", "",
                   "| instance | " + " | ".join(LABEL[l] for l in LEARNERS) + " |",
                   "| --- | " + " | ".join("---" for _ in LEARNERS) + " |"]
            for i in ids:
                cells = [instance_cell(next((r for r in rows[l] if r["id"] == i), None)) for l in LEARNERS]
                md.append(f"| {i} | " + " | ".join(cells) + " |")
            md.append("")
        tr = []
        for algo in ("ppo", "sac"):
            if not rows[algo]:
                continue
            firsts = [r["first_train_success_samples"] for r in rows[algo] if r["first_train_success_samples"]]
            when = (f" (in {len(firsts)} of {len(rows[algo])} runs, the first after a median "
                    f"{fmt_k(med(firsts))} samples)") if firsts else ""
            tr.append(f"{LABEL[algo]} {sum(r['train_successes'] for r in rows[algo])} of "
                      f"{sum(r['train_episodes'] for r in rows[algo])}{when}")
        if tr:
            md += ["Training episodes (the stochastic policy) that reached the final set: " + "; ".join(tr) + ".",
                   ""]
        for algo in ("ppo", "sac"):
            every = a.ppo_eval_every if algo == "ppo" else a.sac_eval_every
            curves = {}
            for r in rows[algo]:
                path = os.path.join(out, "raw", "curves",
                                    f"{algo}_{family}_test_{r['id'].split(':')[-1]}_{backend}_seed{r['seed']}.jsonl")
                for c in read_jsonl(path):
                    curves_out.write(json.dumps(c) + "\n")
                    curves.setdefault(round(c["samples"] / every), []).append(c)
            with open(os.path.join(data_dir, f"{family}_{algo}_return.dat"), "w") as f:
                f.write("# env samples (training), mean eval return, fraction of evaluations that succeed, runs, "
                        "mean discounted eval return, median closest |x - x_s|^2\n")
                for b in sorted(curves):
                    cs = curves[b]
                    f.write(f"{statistics.mean(c['samples'] for c in cs):.0f} "
                            f"{statistics.mean(c['eval_return'] for c in cs):.4f} "
                            f"{sum(c['eval_success'] for c in cs) / len(cs):.4f} {len(cs)} "
                            f"{statistics.mean(c['eval_discounted_return'] for c in cs):.4f} "
                            f"{statistics.median(c['eval_min_distance2'] for c in cs):.6g}\n")
        plot(family, backend, data_dir, plots, a)
    curves_out.close()
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        cols = ["family", "learner", "id", "backend", "seed", "solved", "first_success_env_samples",
                "first_success_samples", "env_samples", "samples", "eval_samples", "wall_seconds", "cpu_seconds",
                "status"]
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in all_rows:
            w.writerow(r)
    with open(os.path.join(out, "baselines.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


def plot(family, backend, data_dir, plots, a):
    styles = {"ppo": "lw 2 lc rgb '#d62728'", "sac": "lw 2 lc rgb '#ff7f0e'", "paper": "lw 2 lc rgb '#7f7f7f'",
              "learning-only": "lw 2 lc rgb '#1f77b4'", "default": "lw 2 lc rgb '#2ca02c'"}
    # lines that coincide (all at 0, all at 1) are dodged by 0.01 per learner to stay visible
    lines = [f"'{os.path.join(data_dir, f'{family}_{l}.dat')}' using 1:($2+{0.01 * (i - 2):.2f}) with steps "
             f"{styles[l]} title '{LABEL[l]}'"
             for i, l in enumerate(LEARNERS) if os.path.exists(os.path.join(data_dir, f"{family}_{l}.dat"))]
    marks = "".join(f"set arrow from {b},-0.04 to {b},1.06 nohead dt 2 lc rgb '#555555'\n"
                    f"set label '{name} budget' at {b},0.5 rotate by 90 offset -0.8,0 font 'sans,9'\n"
                    for name, b in (("PPO", a.ppo_budget), ("SAC", a.sac_budget)))
    script = f"""set terminal pngcairo size 1100,540 font 'sans,11'
set output '{os.path.join(plots, f'{family}_success.png')}'
set title '{family} ({backend}), test split: fraction of runs solved within N env samples'
set logscale x
set xrange [100:3e6]
set yrange [-0.04:1.06]
set xlabel 'env samples N (baselines: training; hierarchy: every plant step)'
set ylabel 'fraction of runs solved (lines dodged by 0.01)'
set key outside right top
set grid
{marks}plot {', '.join(lines)}
"""
    have = [l for l in ("ppo", "sac") if os.path.getsize(os.path.join(data_dir, f"{family}_{l}_return.dat")) > 200]
    if have:
        def series(col):
            return ", ".join(f"'{os.path.join(data_dir, f'{family}_{l}_return.dat')}' using 1:{col} with linespoints "
                             f"{styles[l]} pt 7 ps 0.5 title '{LABEL[l]}'" for l in have)
        script += f"""unset arrow
unset label
unset logscale x
unset key
unset title
set output '{os.path.join(plots, f'{family}_learning.png')}'
set multiplot layout 2,1 title '{family} ({backend}): the deterministic policy from the initial state, over the runs'
set xrange [0:{max(a.ppo_budget, a.sac_budget) * 1.02}]
set yrange [*:*]
set xlabel ''
set ylabel 'discounted return (mean)'
set key outside right top
plot {series(5)}
set logscale y
set yrange [*:*]
set xlabel 'env samples (training)'
set ylabel 'closest |x - x_s|^2 (median)'
plot {series(6)}
unset multiplot
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", choices=["train", "hier", "report"])
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results", "baselines"))
    p.add_argument("--families", default=DEFAULT_FAMILIES, help="FAMILY:BACKEND,... (default: %(default)s)")
    p.add_argument("--ppo-budget", type=int, default=2_400_000, help="env samples per PPO run")
    p.add_argument("--sac-budget", type=int, default=400_000, help="env samples per SAC run")
    p.add_argument("--ppo-eval-every", type=int, default=50_000)
    p.add_argument("--sac-eval-every", type=int, default=25_000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--ppo-instances", type=int, default=5)
    p.add_argument("--sac-instances", type=int, default=3)
    p.add_argument("--instances", type=int, default=5, help="hier: test instances 0..N-1")
    p.add_argument("--anticipate", default=os.path.join(ROOT, "build", "app", "anticipate"))
    a = p.parse_args()
    {"train": cmd_train, "hier": cmd_hier, "report": cmd_report}[a.command](a)


if __name__ == "__main__":
    main()
