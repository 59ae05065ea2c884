"""Ctrl-C and progress in anticipate.solve (issue 25)."""
import os
import signal
import subprocess
import sys
import time

import pytest

import anticipate

FORCED = {"early_stopping": False}  # TD trials: many progress calls


def test_progress_sees_the_run_and_changes_nothing():
    seen = []
    with_progress, _ = anticipate.solve("paper_arm2dof", seed=3, backend="analytic", set=FORCED, progress=seen.append)
    without, _ = anticipate.solve("paper_arm2dof", seed=3, backend="analytic", set=FORCED)
    assert with_progress["trace_hash"] == without["trace_hash"]
    assert len(seen) > 10
    assert set(seen[0]) == {"iteration", "max_iterations", "subtask", "subtasks", "edge", "trials", "steps",
                            "sim_seconds"}
    assert seen[-1]["steps"] <= with_progress["sim_steps"]
    steps = with_progress["steps_by_kind"]
    assert steps["learning"] + steps["validation"] + steps["execution"] == with_progress["sim_steps"]


def test_an_exception_from_progress_stops_the_run():
    def stop(p):
        if p["trials"] >= 2:
            raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough"):
        anticipate.solve("paper_arm2dof", seed=1, backend="analytic", set=FORCED, progress=stop)


def test_ctrl_c_raises_keyboard_interrupt_within_a_trial():
    script = (
        "import anticipate, sys, time\n"
        "print('started', flush=True)\n"
        "try:\n"
        "    anticipate.solve('two_balls2dof:test:77', backend='analytic',"
        " set={'model_prior': False, 'model_refit': False})\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted', flush=True)\n"
        "    sys.exit(7)\n")
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=os.environ)
    assert child.stdout.readline().strip() == "started"
    time.sleep(2)  # in the route check (LPs), which stops as learning does
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    assert child.returncode == 7, out
    assert "interrupted" in out
    assert time.monotonic() - sent < 3  # a few control steps or one LP, and the unwinding
