"""The flat RL baselines (bench/baselines/, docs/baselines.md): a bounded smoke test.

PPO and SAC train for a few hundred env samples on one instance; the losses are
finite, the same seed gives the same actions and rewards twice (another seed does
not), the flat task's reward is the Env's, and run.py's train/hier/report pipeline
writes its files with their schema. About 20 s. scripts/test.sh installs python3-torch;
without torch the test is skipped, saying so.
"""
import csv
import json
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import anticipate

SOURCE_DIR = pathlib.Path(os.environ.get("ANTICIPATE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))

torch = pytest.importorskip("torch", reason="python3-torch is not installed (scripts/test.sh installs it): "
                                            "the flat PPO/SAC baselines need PyTorch")

BASELINES = SOURCE_DIR / "bench" / "baselines"
sys.path.insert(0, str(BASELINES))

from flat import FlatEnv, evaluate, wilson  # noqa: E402
from ppo import PPOConfig, train_ppo  # noqa: E402
from sac import SACConfig, train_sac  # noqa: E402

ID = "carriage1dof:test:0"
SMALL_PPO = PPOConfig(envs=2, horizon=32, epochs=2, minibatch=32)
SMALL_SAC = SACConfig(start_decisions=30, batch=32, hidden=32)
VOLATILE = {"wall_seconds", "cpu_seconds", "host_load"}


def _stable(record):
    return {k: v for k, v in record.items() if k not in VOLATILE}


def test_wilson_interval():
    assert wilson(0, 0) == (0.0, 1.0)
    lo, hi = wilson(0, 10)
    assert lo == 0.0 and hi == pytest.approx(0.2775, abs=1e-4)
    lo, hi = wilson(10, 10)
    assert hi == pytest.approx(1.0) and lo == pytest.approx(0.7225, abs=1e-4)
    lo, hi = wilson(5, 10)
    assert lo == pytest.approx(0.2366, abs=1e-4) and hi == pytest.approx(0.7634, abs=1e-4)


def test_flat_env_is_the_env_reward_and_action_map():
    flat = FlatEnv(ID, "analytic", action_repeat=1)
    env = anticipate.make(ID, backend="analytic")
    assert flat.obs_dim == 3 + 2 and flat.act_dim == 2
    assert flat.gamma == pytest.approx(math.exp(-flat.time_step / flat.tau))
    o = flat.reset(seed=1)
    obs, _ = env.reset(seed=1)
    assert o.dtype == np.float32 and o.shape == (5,)
    assert np.all(o[:3] >= -1) and np.all(o[:3] <= 1) and list(o[3:]) == [1.0, 0.0]
    # a = (0.5, -1): u = 0.5 umax, choice 0 (stay); reward = the Env's reward / time step
    for _ in range(5):
        o, r, term, trunc, info = flat.step(np.array([0.5, -1.0]))
        obs, r_env, *_ = env.step(np.array([0.5 * flat.umax[0], 0.0]))
        assert r == pytest.approx(r_env / flat.time_step, rel=1e-12)
        assert np.allclose(flat.encode(obs), o)
    np.testing.assert_array_equal(flat.env_action(np.array([2.0, 1.0])), [flat.umax[0], flat.transitions])
    # pushing backwards from x = 0 leaves the invariant: the exit reward is added once
    flat.reset(seed=1)
    env.reset(seed=1)
    while True:
        o, r, term, trunc, info = flat.step(np.array([-1.0, -1.0]))
        obs, r_env, term_env, trunc_env, info_env = env.step(np.array([-flat.umax[0], 0.0]))
        if term:
            break
        assert r == pytest.approx(r_env / flat.time_step, rel=1e-12)
    assert term_env and info["left_invariant"] and not info["success"]
    x = np.asarray(obs["x"])
    exit_value = -np.sum((x - flat.target) ** 2) / (1 - flat.gamma)
    assert r == pytest.approx(r_env / flat.time_step + exit_value, rel=1e-12)


def _check_curve(curve, algo):
    assert curve and curve[0]["samples"] == 0
    keys = {"algo", "id", "backend", "seed", "samples", "eval_success", "eval_return", "eval_samples",
            "train_episodes", "train_successes", "wall_seconds", "cpu_seconds"}
    for row in curve:
        assert keys <= set(row) and row["algo"] == algo and row["id"] == ID
        assert math.isfinite(row["eval_return"])
    samples = [row["samples"] for row in curve]
    assert samples == sorted(samples)


def test_ppo_trains_deterministically():
    trace1, trace2, trace3 = [], [], []
    r1, c1 = train_ppo(ID, "analytic", seed=3, budget=600, eval_every=300, cfg=SMALL_PPO, trace=trace1)
    r2, c2 = train_ppo(ID, "analytic", seed=3, budget=600, eval_every=300, cfg=SMALL_PPO, trace=trace2)
    train_ppo(ID, "analytic", seed=4, budget=128, eval_every=300, cfg=SMALL_PPO, trace=trace3)
    assert len(trace1) == 64 and trace1 == trace2 and trace1[:8] != trace3[:8]
    assert _stable(r1) == _stable(r2)
    assert [_stable(c) for c in c1] == [_stable(c) for c in c2]
    assert r1["samples"] >= 600 and r1["train_episodes"] >= 1
    _check_curve(c1, "ppo")
    for key in ("policy_loss", "value_loss", "entropy", "approx_kl"):
        assert math.isfinite(c1[-1][key]), key


def test_sac_trains_deterministically():
    trace1, trace2, trace3 = [], [], []
    r1, c1 = train_sac(ID, "analytic", seed=3, budget=600, eval_every=300, cfg=SMALL_SAC, trace=trace1)
    r2, c2 = train_sac(ID, "analytic", seed=3, budget=600, eval_every=300, cfg=SMALL_SAC, trace=trace2)
    train_sac(ID, "analytic", seed=4, budget=200, eval_every=300, cfg=SMALL_SAC, trace=trace3)
    assert len(trace1) == 64 and trace1 == trace2 and trace1[:8] != trace3[:8]
    assert _stable(r1) == _stable(r2)
    assert [_stable(c) for c in c1] == [_stable(c) for c in c2]
    assert r1["samples"] >= 600
    _check_curve(c1, "sac")
    for key in ("critic_loss", "actor_loss", "alpha", "entropy"):
        assert math.isfinite(c1[-1][key]), key
    assert 0 < c1[-1]["alpha"] < 1.0  # the temperature is learnt: it moved from its start at 1


def test_ppo_is_deterministic_on_bullet():
    traces = [[], []]
    for t in traces:
        train_ppo("physics2dof:test:0", "bullet", seed=2, budget=256, eval_every=10**9,
                  cfg=PPOConfig(envs=2, horizon=32, epochs=1, minibatch=64), trace=t)
    assert len(traces[0]) >= 32 and traces[0] == traces[1]


def test_evaluate_is_deterministic():
    flat = FlatEnv(ID, "analytic")
    policy = lambda o: np.array([0.3, -1.0])  # noqa: E731
    a, b = evaluate(flat, policy, seed=1), evaluate(flat, policy, seed=1)
    assert a == b and a["samples"] > 0 and not a["success"]
    assert a["discounted_return"] >= a["return"] and 0 <= a["min_distance2"] <= np.sum((flat.hi - flat.lo) ** 2)


def test_run_pipeline_writes_its_files(tmp_path, cli):
    env = dict(os.environ, PYTHONPATH=os.environ.get("PYTHONPATH", ""))
    run = [sys.executable, str(BASELINES / "run.py")]
    common = ["--out", str(tmp_path), "--families", "carriage1dof:analytic", "--ppo-budget", "300", "--sac-budget", "300",
              "--ppo-eval-every", "150", "--sac-eval-every", "150"]
    subprocess.run(run + ["train"] + common + ["--ppo-instances", "1", "--sac-instances", "1"], check=True, env=env,
                   capture_output=True)
    runs = [json.loads(line) for line in open(tmp_path / "raw" / "runs.jsonl")]
    assert [r["algo"] for r in runs] == ["ppo", "sac"]
    for r in runs:
        assert {"id", "family", "backend", "seed", "budget", "samples", "solved", "first_success_samples",
                "first_success_all_samples", "wall_seconds", "cpu_seconds", "hyper"} <= set(r)
        assert r["id"] == ID and r["budget"] == 300 and r["samples"] >= 300
    # a second train skips the runs already recorded
    subprocess.run(run + ["train"] + common + ["--ppo-instances", "1", "--sac-instances", "1"], check=True, env=env,
                   capture_output=True)
    assert len(open(tmp_path / "raw" / "runs.jsonl").readlines()) == 2
    subprocess.run(run + ["hier"] + common + ["--instances", "1", "--anticipate", cli], check=True, env=env,
                   capture_output=True)
    report = subprocess.run(run + ["report"] + common, check=True, env=env, capture_output=True, text=True).stdout
    table = (tmp_path / "baselines.md").read_text()
    assert report.strip() == table.strip()
    for label in ("PPO (flat)", "SAC (flat)", "hierarchy, --config paper", "hierarchy, learning only",
                  "hierarchy, default"):
        assert f"| {label} | 1 |" in table, label
    rows = list(csv.DictReader(open(tmp_path / "runs.csv")))
    assert {r["learner"] for r in rows} == {"ppo", "sac", "paper", "learning-only", "default"}
    default = [r for r in rows if r["learner"] == "default"][0]
    assert default["solved"] == "True"  # the default hierarchy solves carriage1dof:test:0
    curves = [json.loads(line) for line in open(tmp_path / "curves.jsonl")]
    assert {c["algo"] for c in curves} == {"ppo", "sac"}
    for name in ("carriage1dof_success.png", "carriage1dof_learning.png"):
        data = (tmp_path / "plots" / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 2000, name
