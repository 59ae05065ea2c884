"""bench/preset_ablation.py: the learning preset's one-at-a-time ablation table."""
import json
import subprocess
import sys

from conftest import SOURCE_DIR

SCRIPT = SOURCE_DIR / "bench" / "preset_ablation.py"


def record(instance, solved, samples, config="learning", variant="-", seed=1):
    return {"spec": {"scene": f"relocate2dof:test:{instance}", "seed": seed, "backend": "bullet", "config": config,
                     "variant": variant},
            "solved": solved, "td_samples": samples}


def write(path, rows):
    path.mkdir(parents=True)
    (path / "runs.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))


def table(tmp_path):
    run = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "preset"), str(tmp_path / "ablation")],
                         capture_output=True, text=True, check=True)
    rows = [[cell.strip() for cell in line.strip().strip("|").split("|")] for line in run.stdout.splitlines()]
    return {cells[0]: cells for cells in rows if cells[0] != "---"}


def test_pairs_each_variant_with_the_presets_run_on_the_same_instance(tmp_path):
    # The preset solves 0 and 1; the variant solves 1 and 2: it gains 2 and loses 0.
    write(tmp_path / "preset" / "relocate2dof_bullet_learning",
          [record(0, True, 100_000), record(1, True, 300_000), record(2, False, 2_000_000),
           record(0, True, 0, variant="threads=2")])  # bench's thread-scaling rows are timing: left out
    write(tmp_path / "ablation" / "relocate2dof_bullet_nu_0.01",
          [record(0, False, 900_000, variant="nu=0.01"), record(1, True, 40_000, variant="nu=0.01"),
           record(2, True, 60_000, variant="nu=0.01")])
    write(tmp_path / "ablation" / "relocate2dof_bullet_model",
          [record(i, True, 0, config="default", variant="learning=model-only") for i in range(3)]
          + [record(i, i == 0, 0, config="default", variant="learning=model+refit") for i in range(3)])
    rows = table(tmp_path)
    columns = rows["variant"]
    bullet = columns.index("relocate2dof bullet")
    assert rows["`--config learning`"][bullet] == "2/3, 200k"
    assert rows["`nu=0.01`"][bullet] == "2/3, 50k (+1 -1)"
    assert rows["model only (`default`)"][bullet] == "3/3 (+1 -0)"
    assert rows["model + refit (`default`)"][bullet] == "1/3 (+0 -1)"
    assert rows["`nu=0.01`"][columns.index("carriage1dof analytic")] == "not run"
    assert rows["`nu=0.01`"][-1] == "2/3"


def test_a_broken_record_is_named_with_its_line(tmp_path):
    write(tmp_path / "preset" / "relocate2dof_bullet_learning", [record(0, True, 1)])
    (tmp_path / "ablation").mkdir()
    with open(tmp_path / "preset" / "relocate2dof_bullet_learning" / "runs.jsonl", "a") as f:
        f.write('{"spec": {}}\n')
    run = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "preset"), str(tmp_path / "ablation")],
                         capture_output=True, text=True)
    assert run.returncode != 0
    assert "relocate2dof_bullet_learning/runs.jsonl:2: not a run record" in run.stderr


def test_a_missing_folder_is_named(tmp_path):
    run = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "nowhere"), str(tmp_path)],
                         capture_output=True, text=True)
    assert run.returncode != 0 and "nowhere: no such folder" in run.stderr


def test_without_model_runs_the_table_has_no_model_rows(tmp_path):
    # bench/gain_actor.sh runs a variant alone: no F_B_model/ folder beside it.
    write(tmp_path / "preset" / "relocate2dof_bullet_learning", [record(0, False, 100_000)])
    write(tmp_path / "ablation" / "relocate2dof_bullet_gain_actor", [record(0, True, 50_000, variant="gain_actor")])
    rows = table(tmp_path)
    bullet = rows["variant"].index("relocate2dof bullet")
    assert rows["`gain_actor`"][bullet] == "1/1, 50k (+1 -0)"
    assert "model only (`default`)" not in rows
    assert "model + refit (`default`)" not in rows


def test_model_runs_are_read_from_a_folder_of_their_own(tmp_path):
    # bench/gain_actor.sh: the variant's runs in one folder, the model's committed runs in another.
    write(tmp_path / "preset" / "relocate2dof_bullet_learning", [record(0, False, 100_000), record(1, True, 1)])
    write(tmp_path / "ablation" / "relocate2dof_bullet_gain_actor",
          [record(0, True, 50_000, variant="gain_actor"), record(1, True, 2, variant="gain_actor")])
    write(tmp_path / "models" / "relocate2dof_bullet_model",
          [record(i, True, 0, config="default", variant="learning=model+refit") for i in range(2)])
    run = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "preset"), str(tmp_path / "ablation"),
                          str(tmp_path / "models")], capture_output=True, text=True, check=True)
    rows = {cells[0]: cells for cells in
            ([c.strip() for c in line.strip().strip("|").split("|")] for line in run.stdout.splitlines())}
    bullet = rows["variant"].index("relocate2dof bullet")
    assert rows["`gain_actor`"][bullet] == "2/2, 25k (+1 -0)"
    assert rows["model + refit (`default`)"][bullet] == "2/2 (+1 -0)"
    missing = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "preset"), str(tmp_path / "ablation"),
                              str(tmp_path / "nowhere")], capture_output=True, text=True)
    assert missing.returncode != 0 and "nowhere: no such folder" in missing.stderr
