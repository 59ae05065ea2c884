#!/usr/bin/env python3
"""Success against TD samples from `bench` run records: learning curves, one per
family or scene (with its sweep's variant) x backend x learning mode (bench --ablation).

    bench/learning_curves.py [--overlay] OUT_DIR RUNS.jsonl [RUNS.jsonl ...]

With --overlay the curves of one family and backend share a table and a plot, one line
per configuration, sweep variant and learning mode (an ablation read at a glance).
A run counts as solved at a budget B when it solved with at most B TD samples (the
control steps of its learning trials; a run the model solves has 0). Writes
OUT_DIR/curves.md (a table per family) and OUT_DIR/curves.csv; with gnuplot on
PATH also OUT_DIR/curves_<family>_<backend>.png. Standard library only.
"""
import collections
import csv
import json
import os
import shutil
import subprocess
import sys

BUDGETS = [0, 1_000, 10_000, 30_000, 100_000, 300_000, 1_000_000, 3_000_000]
ORDER = ["model only", "model + refit", "model + TD", "learning only", "both"]


def _flag(config, path, flat, default):
    """A recorded switch: at its place in the settings' tree, or (records from before
    the settings nested) under its flat name."""
    node = config
    for key in path:
        if not isinstance(node, dict) or key not in node:
            return config.get(flat, default) in (True, "true")
        node = node[key]
    return node in (True, "true")


def mode_of(config):
    prior = _flag(config, ("value", "model_prior", "enabled"), "model_prior", True)
    td = _flag(config, ("trainer", "td_learning"), "td_learning", True)
    refit = _flag(config, ("trainer", "model_refit"), "model_refit", False)
    if not prior:
        return "learning only" if td else "neither"
    if td and refit:
        return "both"
    if td:
        return "model + TD"
    return "model + refit" if refit else "model only"


def mode_order(mode):
    """The learning modes in ORDER first; the overlay's labelled lines after, by name."""
    return (ORDER.index(mode), "") if mode in ORDER else (len(ORDER), mode)


def main(argv):
    overlay = "--overlay" in argv
    argv = [a for a in argv if a != "--overlay"]
    if len(argv) < 3:
        sys.exit(__doc__)
    out = argv[1]
    groups = collections.defaultdict(list)  # (family, backend, mode) -> [(solved, samples)]
    seen = set()  # a run is its spec: one that two sweeps both ran (at any index) counts once
    for path in argv[2:]:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    r = json.loads(line)
                except json.JSONDecodeError as e:
                    sys.exit(f"{path}:{n}: not a JSON record ({e})")
                if r.get("status") == "error" or not r.get("family", {}).get("feasible", True):
                    continue
                if "threads=" in r["spec"].get("variant", ""):  # bench's thread-scaling group: timings
                    continue
                spec = json.dumps(r["spec"], sort_keys=True)
                if spec in seen:
                    continue
                seen.add(spec)
                # The sweep's own label (physics2dof's motor_gain=2), without the ablation's.
                variant = ",".join(p for p in r["spec"].get("variant", "-").split(",")
                                   if p and p != "-" and not p.startswith("learning="))
                # A family's runs by the family, a scene file's by its scene name.
                base = r["family"]["name"] if "family" in r else (r.get("scene_name") or r["spec"].get("scene", "?"))
                config = r["spec"].get("config", "default")
                tags = (f" ({variant})" if variant else "") + (f" [--config {config}]" if config != "default" else "")
                planner = f" [{r['planner']}]" if r.get("planner", "value_iteration") != "value_iteration" else ""
                mode = mode_of(r["config"])
                if overlay:  # the configuration and variant label the line, not the plot
                    label = [f"--config {config}"] if config != "default" else []
                    name, mode = base + planner, ", ".join(label + ([variant] if variant else []) + [mode])
                else:
                    name = base + tags + planner
                key = (name, r["spec"]["backend"], mode)
                groups[key].append((bool(r["solved"]), int(r.get("td_samples", 0))))
    if not groups:
        sys.exit("learning_curves.py: no feasible runs in " + ", ".join(argv[2:]))
    os.makedirs(out, exist_ok=True)
    rows = []
    for (family, backend, mode), runs in groups.items():
        for b in BUDGETS:
            solved = sum(1 for s, n in runs if s and n <= b)
            rows.append((family, backend, mode, b, solved, len(runs)))
    rows.sort(key=lambda r: (r[0], r[1], mode_order(r[2]), r[3]))
    with open(os.path.join(out, "curves.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["family", "backend", "mode", "td_samples_budget", "solved", "runs"])
        w.writerows(rows)
    with open(os.path.join(out, "curves.md"), "w") as f:
        f.write("# Success against TD samples (runs solved with at most that many)\n\n")
        for family, backend in sorted({(r[0], r[1]) for r in rows}):
            f.write(f"## {family}, {backend}\n\n| mode | " + " | ".join(f"<= {b:,}" for b in BUDGETS) + " |\n")
            f.write("| --- |" + " ---: |" * len(BUDGETS) + "\n")
            modes = sorted({r[2] for r in rows if r[0] == family and r[1] == backend}, key=mode_order)
            for m in modes:
                cells = [f"{r[4]}/{r[5]}" for r in rows if r[:3] == (family, backend, m)]
                f.write(f"| {m} | " + " | ".join(cells) + " |\n")
            f.write("\n")
    if shutil.which("gnuplot"):
        for family, backend in sorted({(r[0], r[1]) for r in rows}):
            modes = sorted({r[2] for r in rows if r[0] == family and r[1] == backend}, key=mode_order)
            stem = "".join(ch if ch.isalnum() or ch == "_" else "_" for ch in family).strip("_")
            data = os.path.join(out, f".curves_{stem}_{backend}.dat")
            with open(data, "w") as f:
                for m in modes:
                    f.write(f'"{m}"\n')
                    for r in rows:
                        if r[:3] == (family, backend, m):
                            f.write(f"{max(r[3], 100)} {100.0 * r[4] / r[5]}\n")
                    f.write("\n\n")
            png = os.path.join(out, f"curves_{stem}_{backend}.png")
            # An overlay's many long labels go beside the plot, not over its lines.
            size, key = ("1400,600", "outside right top Left reverse") if overlay else ("800,500", "left top")
            script = (f"set terminal png size {size} noenhanced; set output '{png}'; set logscale x; set key {key};"
                      f"set xlabel 'TD samples (0 plotted at 100)'; set ylabel 'solved (%)'; set yrange [0:105];"
                      f"set title '{family}, {backend}: success against TD samples';"
                      f"plot for [i=0:{len(modes) - 1}] '{data}' index i with linespoints title columnheader(1)")
            subprocess.run(["gnuplot", "-e", script], check=True)
            os.remove(data)
    print(f"wrote {out}/curves.md and curves.csv ({len(groups)} curves)")


if __name__ == "__main__":
    main(sys.argv)
