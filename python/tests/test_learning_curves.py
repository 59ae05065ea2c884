"""bench/learning_curves.py: success against TD samples from run records."""
import csv
import json
import subprocess
import sys

from conftest import SOURCE_DIR


def record(instance, solved, samples, prior=True, td=True, refit=True, variant="learning=both", feasible=True,
           tree=True, seed=1):
    # Records hold the settings' tree; older ones the flat names (both are read).
    config = ({"value": {"model_prior": {"enabled": prior}}, "trainer": {"td_learning": td, "model_refit": refit}}
              if tree else {"model_prior": prior, "td_learning": td, "model_refit": refit})
    return {"family": {"name": "fam", "feasible": feasible, "instance": instance},
            "spec": {"scene": f"fam:test:{instance}", "seed": seed, "backend": "bullet", "config": "default",
                     "variant": variant},
            "planner": "value_iteration", "solved": solved, "td_samples": samples, "status": "solved" if solved else "x",
            "config": config}


def test_counts_runs_solved_within_each_budget_per_mode(tmp_path):
    runs = tmp_path / "runs.jsonl"
    rows = [record(0, True, 0), record(1, True, 50_000, tree=False), record(2, False, 2_000_000),
            record(3, True, 0, td=False, refit=False, variant="learning=model-only", tree=False),
            record(4, False, 0, td=False, refit=False, variant="learning=model-only"),
            record(5, True, 10, feasible=False)]  # infeasible: left out
    runs.write_text("".join(json.dumps(r) + "\n" for r in rows))
    out = tmp_path / "out"
    subprocess.run([sys.executable, str(SOURCE_DIR / "bench" / "learning_curves.py"), str(out), str(runs)], check=True)
    table = {(r["mode"], int(r["td_samples_budget"])): (int(r["solved"]), int(r["runs"]))
             for r in csv.DictReader(open(out / "curves.csv"))}
    assert table[("both", 0)] == (1, 3)
    assert table[("both", 30_000)] == (1, 3)
    assert table[("both", 100_000)] == (2, 3)
    assert table[("both", 3_000_000)] == (2, 3)  # the unsolved run never counts
    assert table[("model only", 0)] == (1, 2)
    assert "| model only | 1/2 |" in (out / "curves.md").read_text()


def test_a_broken_record_is_named_with_its_line(tmp_path):
    runs = tmp_path / "runs.jsonl"
    runs.write_text(json.dumps(record(0, True, 0)) + "\n{not json\n")
    run = subprocess.run([sys.executable, str(SOURCE_DIR / "bench" / "learning_curves.py"), str(tmp_path / "o"), str(runs)],
                         capture_output=True, text=True)
    assert run.returncode != 0 and f"{runs}:2:" in run.stderr


def test_scene_runs_are_named_by_scene_and_thread_scaling_runs_left_out(tmp_path):
    # A scene file's records carry no family: their curve is named by the scene; bench's
    # thread-scaling group (variant threads=N) is timing, not learning, and is left out.
    def scene_record(solved, samples, variant="-", seed=1):
        r = record(0, solved, samples, prior=False, refit=False, variant=variant, seed=seed)
        del r["family"]
        r["scene_name"] = "paper_arm2dof"
        r["spec"]["config"] = "paper"
        return r

    runs = tmp_path / "runs.jsonl"
    rows = [scene_record(True, 20_000), scene_record(False, 500_000, seed=2), scene_record(True, 0, variant="threads=2")]
    runs.write_text("".join(json.dumps(r) + "\n" for r in rows))
    out = tmp_path / "out"
    subprocess.run([sys.executable, str(SOURCE_DIR / "bench" / "learning_curves.py"), str(out), str(runs)], check=True)
    table = {(r["family"], r["mode"], int(r["td_samples_budget"])): (int(r["solved"]), int(r["runs"]))
             for r in csv.DictReader(open(out / "curves.csv"))}
    assert table[("paper_arm2dof [--config paper]", "learning only", 30_000)] == (1, 2)
    assert not any("threads" in family for family, _, _ in table)


def test_a_run_two_sweeps_both_hold_counts_once(tmp_path):
    # A mode that two sweeps both ran (model only beside learning only in a sweep of its
    # own) is the same run, whatever its index: it counts once.
    a, b = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    model_only = dict(td=False, refit=False, variant="learning=model-only")
    a.write_text("".join(json.dumps(r) + "\n" for r in [record(0, True, 0, **model_only), record(1, False, 0, **model_only)]))
    b.write_text(json.dumps(dict(record(0, True, 0, **model_only), index=7)) + "\n")
    out = tmp_path / "out"
    subprocess.run([sys.executable, str(SOURCE_DIR / "bench" / "learning_curves.py"), str(out), str(a), str(b)], check=True)
    table = {(r["mode"], int(r["td_samples_budget"])): (int(r["solved"]), int(r["runs"]))
             for r in csv.DictReader(open(out / "curves.csv"))}
    assert table[("model only", 0)] == (1, 2)


def test_overlay_puts_a_familys_variants_and_modes_in_one_table_and_plot(tmp_path):
    # Without --overlay each sweep variant is a curve of its own; with it, one family and
    # backend share a table (and a plot), one line per configuration, variant and mode.
    def learning(instance, solved, samples, variant):
        r = record(instance, solved, samples, prior=False, refit=False, variant=variant)
        r["spec"]["config"] = "learning"
        return r

    runs = tmp_path / "runs.jsonl"
    rows = [learning(0, True, 20_000, "-"), learning(1, False, 900_000, "-"),
            learning(0, True, 200_000, "nu=0.01"), learning(1, True, 400_000, "nu=0.01"),
            record(0, True, 0, td=False, refit=False, variant="learning=model-only")]
    runs.write_text("".join(json.dumps(r) + "\n" for r in rows))
    script = str(SOURCE_DIR / "bench" / "learning_curves.py")
    apart, together = tmp_path / "apart", tmp_path / "together"
    subprocess.run([sys.executable, script, str(apart), str(runs)], check=True)
    subprocess.run([sys.executable, script, "--overlay", str(together), str(runs)], check=True)

    def table(out):
        return {(r["family"], r["mode"], int(r["td_samples_budget"])): (int(r["solved"]), int(r["runs"]))
                for r in csv.DictReader(open(out / "curves.csv"))}

    assert {family for family, _, _ in table(apart)} == {"fam", "fam [--config learning]",
                                                        "fam (nu=0.01) [--config learning]"}
    lines = table(together)
    assert {family for family, _, _ in lines} == {"fam"}
    assert lines[("fam", "--config learning, learning only", 100_000)] == (1, 2)
    assert lines[("fam", "--config learning, nu=0.01, learning only", 300_000)] == (1, 2)
    assert lines[("fam", "--config learning, nu=0.01, learning only", 1_000_000)] == (2, 2)
    assert lines[("fam", "model only", 0)] == (1, 1)
    markdown = (together / "curves.md").read_text()
    assert markdown.count("## fam, bullet") == 1
    # The learning modes first, the labelled lines after.
    assert markdown.index("| model only |") < markdown.index("| --config learning, learning only |")
