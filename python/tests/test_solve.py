import json
import subprocess
import threading
import time

import numpy as np
import pytest

import anticipate
from conftest import SOURCE_DIR


def run_cli(cli, out, scene, *args):
    done = subprocess.run([cli, "solve", scene, "-q", "--out", str(out), *args], capture_output=True, text=True)
    assert done.returncode in (0, 3), done.stderr
    return json.loads((out / "summary.json").read_text())


@pytest.mark.parametrize("backend,seed", [("bullet", 2), ("analytic", 3)])
def test_solve_matches_the_cli(cli, tmp_path, backend, seed):
    path = str(SOURCE_DIR / "scenes" / "paper_arm2dof.yaml")
    summary, trajectory = anticipate.solve(anticipate.load_scene(path), seed=seed, backend=backend)
    cli_summary = run_cli(cli, tmp_path, path, "--seed", str(seed), "--backend", backend)
    assert summary["trace_hash"] == cli_summary["trace_hash"]
    for key in ("solved", "status", "sequence", "iterations", "sim_steps", "settings"):
        assert summary[key] == cli_summary[key], key
    rows = [line.split(",") for line in (tmp_path / "trajectory.csv").read_text().splitlines()[1:]]
    names = [z["name"] for z in anticipate.load_scene(path).locations]
    n = len(summary["final_state"])
    assert trajectory["x"].shape == (len(rows), n) and trajectory["u"].shape == (len(rows), 2)
    assert trajectory["x"].dtype == np.float64 and trajectory["location"].dtype == np.int64
    np.testing.assert_array_equal(trajectory["location"], [names.index(r[1]) for r in rows])
    # The CSV holds every number in its shortest exact form: the arrays are the same doubles.
    np.testing.assert_array_equal(trajectory["t"], [float(r[0]) for r in rows])
    np.testing.assert_array_equal(trajectory["x"], [[float(v) for v in r[2:2 + n]] for r in rows])
    np.testing.assert_array_equal(trajectory["u"], [[float(v) for v in r[2 + n:]] for r in rows])


def test_solve_settings_match_the_cli(cli, tmp_path):
    summary, _ = anticipate.solve("paper_arm1dof", seed=4, backend="analytic", set={"model_routes": False, "trials": 12})
    cli_summary = run_cli(cli, tmp_path, str(SOURCE_DIR / "scenes" / "paper_arm1dof.yaml"), "--seed", "4",
                          "--backend", "analytic", "--set", "model_routes=false", "--set", "trials=12")
    assert summary["settings"]["trainer"]["trials"] == 12 and summary["settings"]["upper"]["routes"] == "all"
    assert summary["trace_hash"] == cli_summary["trace_hash"]


def test_solve_takes_the_settings_paths_and_their_flat_aliases_alike():
    # The flat names of the settings before they nested keep working, each the same run.
    by_path, _ = anticipate.solve("paper_arm1dof", seed=2, backend="analytic",
                                  set={"upper.routes": "all", "trainer.trials": 12, "td.eta": 0.05})
    by_alias, _ = anticipate.solve("paper_arm1dof", seed=2, backend="analytic",
                                   set={"model_routes": False, "trials": 12, "eta": 0.05})
    assert by_path["settings"] == by_alias["settings"]
    assert by_path["settings"]["td"]["eta"] == 0.05
    assert by_path["trace_hash"] == by_alias["trace_hash"]
    with pytest.raises(ValueError, match="measured_margins"):
        anticipate.solve("paper_arm1dof", seed=2, backend="analytic",
                         set={"sequence_subgoals": False, "measured_margins": True})


def test_solve_bad_input_raises_value_error(arm2dof):
    with pytest.raises(ValueError, match="no_such_setting"):
        anticipate.solve(arm2dof, set={"no_such_setting": 1})
    with pytest.raises(ValueError, match="trials"):
        anticipate.solve(arm2dof, set={"trials": -3})
    with pytest.raises(ValueError, match="seed"):
        anticipate.solve(arm2dof, seed=-1)
    with pytest.raises(ValueError, match="backend"):
        anticipate.solve(arm2dof, backend="mujoco")


def test_solve_releases_the_gil(arm2dof):
    """Another Python thread runs while solve does: with the GIL held it could not run
    in the middle half of the call at all."""
    window = {}

    def worker():
        window["start"] = time.perf_counter()
        anticipate.solve(arm2dof, seed=1, backend="bullet")
        window["end"] = time.perf_counter()

    thread = threading.Thread(target=worker)
    stamps = []
    thread.start()
    while thread.is_alive():
        stamps.append(time.perf_counter())
    thread.join()
    start, end = window["start"], window["end"]
    quarter = 0.25 * (end - start)
    inside = [t for t in stamps if start + quarter < t < end - quarter]
    print(f"solve took {end - start:.3f} s; the other thread ran {len(inside)} loop iterations in its middle half")
    assert inside


def test_solve_threads_are_a_resource_with_parallel_batches():
    settings = {"parallel_batches": True, "early_stopping": False, "max_iterations": 2}
    one, _ = anticipate.solve("paper_arm1dof", seed=2, backend="bullet", set=settings, threads=1)
    three, _ = anticipate.solve("paper_arm1dof", seed=2, backend="bullet", set=settings, threads=3)
    assert one["trace_hash"] == three["trace_hash"]
    assert one["sim_steps"] == three["sim_steps"] > 0
    for bad in (0, 257, 1.5, True):
        with pytest.raises(ValueError, match="threads"):
            anticipate.solve("paper_arm1dof", backend="analytic", threads=bad)
