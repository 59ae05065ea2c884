import subprocess
import sys

from conftest import SOURCE_DIR


def run(*args):
    done = subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=300)
    return done


def test_random_policy_writes_frames(tmp_path):
    done = run(str(SOURCE_DIR / "examples" / "random_policy.py"), "relocate2dof:test:3", "--out", str(tmp_path),
               "--steps", "20")
    assert done.returncode == 0, done.stderr
    frames = sorted(tmp_path.glob("frame_*.png"))
    assert len(frames) == 5
    assert frames[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "20 steps" in done.stdout


def test_solve_example(tmp_path):
    done = run(str(SOURCE_DIR / "examples" / "solve.py"), "paper_arm1dof", "--backend", "analytic", "--seed", "2")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "SOLVED" in done.stdout and "trace " in done.stdout
    bad = run(str(SOURCE_DIR / "examples" / "solve.py"), "paper_arm1dof", "--set", "trials")
    assert bad.returncode == 2 and "NAME=VALUE" in bad.stderr
