"""anticipate.sweep: the CLI's sweep model (experiment/sweep.h) driven from Python."""
import json
import subprocess

import pytest

import anticipate
from conftest import SOURCE_DIR

SCENE = str(SOURCE_DIR / "scenes" / "paper_arm1dof.yaml")


def test_python_and_the_cli_run_the_same_sweep(cli, tmp_path):
    out = tmp_path / "cli"
    subprocess.run([str(cli), "bench", "--scenes", SCENE, "--backends", "analytic", "--configs", "default",
                    "--planners", "value_iteration", "--ablation", "model-only,both", "--grid", "rbf_centres=5,8",
                    "--seeds", "2", "--no-scaling", "-q", "--out", str(out)], check=True, capture_output=True)
    cli_records = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    result = anticipate.sweep(scenes=[SCENE], backends=["analytic"], configs=["default"], planners=["value_iteration"],
                              ablation=["model-only", "both"], grid={"rbf_centres": [5, 8]}, seeds=2)
    assert [g["label"] for g in result["groups"]] == ["paper_arm1dof analytic default value_iteration"] * 4
    assert [r["spec"] for r in result["records"]] == [r["spec"] for r in cli_records]
    assert [r["trace_hash"] for r in result["records"]] == [r["trace_hash"] for r in cli_records]
    assert len(result["records"]) == 8
    # One ablation row per grid point, each with both modes, as the CLI tabulates them.
    assert len(result["ablation"]) == 2
    assert all(row["modes"]["model only"] is not None and row["modes"]["both"] is not None for row in result["ablation"])


def test_specs_without_running_and_bad_options():
    planned = anticipate.sweep(scenes=SCENE, backends=["analytic"], configs=["default"], planners=["value_iteration"],
                               seeds=3, run=False)
    assert "records" not in planned
    assert [s["seed"] for s in planned["groups"][0]["specs"]] == [1, 2, 3]
    with pytest.raises(ValueError, match="unknown mode 'bothh'"):
        anticipate.sweep(scenes=SCENE, ablation=["model-only", "bothh"], run=False)
    with pytest.raises(ValueError, match="unknown planner"):
        anticipate.sweep(scenes=SCENE, planners=["astar"], run=False)
    with pytest.raises(ValueError, match="--ablation sets"):
        anticipate.sweep(scenes=SCENE, ablation=True, set={"model_prior": False}, run=False)
    with pytest.raises(ValueError, match="'scenes' \\(or 'family'\\) is required"):
        anticipate.sweep(run=False)
