#!/usr/bin/env python3
"""The table of bench/preset_ablation.sh: the `learning` preset with one choice undone.

    python3 bench/preset_ablation.py PRESET_DIR ABLATION_DIR [MODEL_DIR]

PRESET_DIR holds the preset's own records (F_B_learning/runs.jsonl, by
bench/learning_preset.sh), ABLATION_DIR the variants' (F_B_VARIANT/runs.jsonl) and
MODEL_DIR (ABLATION_DIR unless given) the model's (F_B_model/runs.jsonl: model only and
model + refit under `default`; their rows are left out where no such folder is there). Each cell
is solved runs of the instances, the median TD samples of the solved ones, and for a
variant the runs it gains and loses against the preset on the same instance and seed.
"""
import functools
import json
import pathlib
import statistics
import sys

FAMILIES = ["relocate2dof", "carriage1dof", "physics2dof"]
BACKENDS = ["analytic", "bullet"]


@functools.lru_cache(maxsize=None)  # the preset's records pair with every row: read each file once
def read_runs(path):
    """Runs keyed by (scene, seed, variant); the bench's extra thread-count rows are left out."""
    runs = {}
    if not path.exists():
        return runs
    for number, line in enumerate(path.read_text().splitlines(), 1):
        try:
            row = json.loads(line)
            spec = row["spec"]
            spec["scene"], spec["seed"], row["solved"], row["td_samples"]
        except (ValueError, KeyError, TypeError) as error:
            sys.exit(f"{path}:{number}: not a run record ({error!r})")
        if str(spec.get("variant", "")).startswith("threads="):
            continue
        runs[(spec["scene"], spec["seed"], spec.get("variant", ""))] = row
    return runs


def by_instance(runs, variant=None):
    return {(scene, seed): row for (scene, seed, v), row in runs.items() if variant is None or v == variant}


def cell(runs, base=None):
    if not runs:
        return "not run"
    solved = [r for r in runs.values() if r["solved"]]
    text = f"{len(solved)}/{len(runs)}"
    samples = [r["td_samples"] for r in solved]
    if samples and statistics.median(samples) > 0:
        text += f", {statistics.median(samples) / 1000:.0f}k"
    if base is not None:
        gained = sum(1 for k, r in runs.items() if k in base and r["solved"] and not base[k]["solved"])
        lost = sum(1 for k, r in runs.items() if k in base and not r["solved"] and base[k]["solved"])
        text += f" (+{gained} -{lost})"
    return text


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit("usage: preset_ablation.py PRESET_DIR ABLATION_DIR [MODEL_DIR]")
    preset_dir, ablation_dir = (pathlib.Path(a) for a in sys.argv[1:3])
    model_dir = pathlib.Path(sys.argv[3]) if len(sys.argv) == 4 else ablation_dir
    for d in (preset_dir, ablation_dir, model_dir):
        if not d.is_dir():
            sys.exit(f"preset_ablation.py: {d}: no such folder of run records")
    variants = []  # in the order they were run
    for path in sorted(ablation_dir.glob("*/runs.jsonl"), key=lambda p: p.stat().st_mtime):
        for row in read_runs(path).values():
            v = row["spec"].get("variant", "")
            if row["spec"]["config"] == "learning" and v and v not in variants:
                variants.append(v)
    columns = [(f, b) for f in FAMILIES for b in BACKENDS]
    print("| variant | " + " | ".join(f"{f} {b}" for f, b in columns) + " | solved, all |")
    print("| --- " * (len(columns) + 2) + "|")

    def row(label, cells_of):
        cells, total, count = [], 0, 0
        for f, b in columns:
            runs, base = cells_of(f, b)
            cells.append(cell(runs, base))
            total += sum(1 for r in runs.values() if r["solved"])
            count += len(runs)
        print(f"| {label} | " + " | ".join(cells) + f" | {total}/{count} |")

    def preset(f, b):
        return by_instance(read_runs(preset_dir / f"{f}_{b}_learning" / "runs.jsonl")), None

    row("`--config learning`", preset)
    for v in variants:
        safe = "".join(c if c.isalnum() or c in "_." else "_" for c in v)

        def variant(f, b, v=v, safe=safe):
            runs = by_instance(read_runs(ablation_dir / f"{f}_{b}_{safe}" / "runs.jsonl"), v)
            return runs, preset(f, b)[0]

        row(f"`{v}`", variant)
    if not any((model_dir / f"{f}_{b}_model").is_dir() for f, b in columns):
        return  # no model runs for these variants
    for mode, label in (("learning=model-only", "model only (`default`)"),
                        ("learning=model+refit", "model + refit (`default`)")):
        def model(f, b, mode=mode):
            runs = by_instance(read_runs(model_dir / f"{f}_{b}_model" / "runs.jsonl"), mode)
            return runs, preset(f, b)[0]

        row(label, model)


if __name__ == "__main__":
    main()
