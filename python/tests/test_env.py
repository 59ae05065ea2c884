import math

import numpy as np
import pytest

import anticipate


@pytest.mark.parametrize("backend", ["bullet", "analytic"])
def test_env_checker_task(arm2dof, backend):
    env = anticipate.Env(arm2dof, backend=backend)
    assert env.action_space.shape == (3,) and env.action_space.dtype == np.float64
    np.testing.assert_array_equal(env.action_space.low, [-1, -1, 0])
    np.testing.assert_array_equal(env.action_space.high, [1, 1, 8])
    assert env.observation_space["x"].shape == (4,) and env.observation_space["location"].n == 4
    assert anticipate.check_env(env) > 0


def test_env_checker_subtask_and_family(arm2dof):
    sub = anticipate.SubtaskEnv(arm2dof, location=0)
    assert sub.action_space.shape == (2,)
    assert sub.transition == 0
    assert anticipate.check_env(sub) > 0
    same = anticipate.Env(arm2dof, location=0)  # the keyword form of the same variant
    np.testing.assert_array_equal(same.target, sub.target)
    fam = anticipate.Env(anticipate.family("relocate2dof", 3, "test"), backend="analytic")
    assert anticipate.check_env(fam) > 0


def test_transition_only_where_the_guard_holds(arm2dof):
    env = anticipate.Env(arm2dof, backend="bullet")
    obs, _ = env.reset(seed=1)
    assert obs["location"] == 0
    # Grasp (transition 0, z1 -> z2) from the start: the gripper is not at the ball.
    obs, _, _, _, info = env.step([0.0, 0.0, 1.0])
    assert info["transition"] == -1 and obs["location"] == 0
    # A transition out of another location is refused too.
    obs, _, _, _, info = env.step([0.0, 0.0, 4.0])
    assert info["transition"] == -1 and obs["location"] == 0
    # In the guard (the subtask's target is a point of it) the grasp is taken.
    inside = anticipate.SubtaskEnv(arm2dof, location=0).target
    env.reset(seed=1, options={"state": inside})
    obs, _, _, _, info = env.step([0.0, 0.0, 1.0])
    assert info["transition"] == 0 and obs["location"] == arm2dof.transitions[0]["to"]


def test_terminated_in_final_set_then_step_raises(arm2dof):
    task = arm2dof.task
    centre = 0.5 * (task["final_set"]["lo"] + task["final_set"]["hi"])
    env = anticipate.Env(arm2dof, backend="analytic")
    env.reset(options={"location": task["final_location"], "state": centre})
    obs, reward, terminated, truncated, info = env.step(np.zeros(3))
    assert terminated and not truncated and info["success"]
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(3))
    env.reset()
    _, _, terminated, _, _ = env.step(np.zeros(3))
    assert not terminated


def test_truncated_at_time_limit(arm2dof):
    env = anticipate.Env(arm2dof, backend="analytic", time_limit=0.05)
    env.reset(seed=0)
    expected = math.ceil(0.05 / env.time_step - 1e-9)
    for k in range(expected):
        _, _, terminated, truncated, info = env.step(np.zeros(3))
        assert not terminated
        assert truncated == (k == expected - 1)
    assert info["time"] == pytest.approx(expected * env.time_step)


def test_leaving_the_invariant_terminates(arm2dof):
    env = anticipate.Env(arm2dof, backend="analytic")
    env.reset()  # l = 0.5 m is the invariant's lower bound
    _, _, terminated, _, info = env.step([-1.0, 0.0, 0.0])
    assert terminated and info["left_invariant"] and not info["success"]


def test_reward_is_eq4(arm2dof):
    """r(x, u) = -|x - x_s|^2 - sum_i int_0^u_i nu tan(pi v / (2 umax_i)) dv, times dt."""
    env = anticipate.Env(arm2dof, backend="analytic")
    obs, info = env.reset()
    nu = arm2dof.settings()["td"]["nu"]
    umax = np.array([u["max"] for u in arm2dof.inputs])
    u = np.array([0.6, -0.3])
    x = obs["x"]
    _, reward, _, _, _ = env.step(np.append(u, 0.0))
    a = np.pi / (2 * umax)
    expected = -np.sum((x - info["target"]) ** 2) - np.sum(-nu * np.log(np.cos(a * np.abs(u))) / a)
    assert reward == pytest.approx(expected * env.time_step, rel=1e-12)
    # Out of range is clipped before the reward too: u = 5 costs what u = umax costs (finite).
    env.reset()
    _, r_far, _, _, _ = env.step([5.0, 0.0, 0.0])
    env.reset()
    _, r_edge, _, _, _ = env.step([1.0, 0.0, 0.0])
    assert r_far == r_edge and math.isfinite(r_far)


def test_reset_seed_draws_starts(arm2dof):
    env = anticipate.Env(arm2dof, backend="bullet", random_start=True)
    a, _ = env.reset(seed=5)
    b, _ = env.reset(seed=5)
    c, _ = env.reset(seed=6)
    np.testing.assert_array_equal(a["x"], b["x"])
    assert not np.array_equal(a["x"], c["x"])
    assert env.observation_space["x"].contains(a["x"])


def test_bad_options_raise_value_error(arm2dof):
    env = anticipate.Env(arm2dof, backend="analytic")
    with pytest.raises(ValueError, match="state"):
        env.reset(options={"state": [1.0, 2.0]})
    with pytest.raises(ValueError, match="unknown options"):
        env.reset(options={"speed": 1})
    with pytest.raises(ValueError, match="location"):
        env.reset(options={"location": 9})
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    with pytest.raises(RuntimeError, match="before reset"):
        anticipate.Env(arm2dof, backend="analytic").step(np.zeros(3))
    with pytest.raises(ValueError, match="backend"):
        anticipate.Env(arm2dof, backend="mujoco")
    with pytest.raises(ValueError, match="location 7"):
        anticipate.Env(arm2dof, location=7)
    with pytest.raises(ValueError, match="does not leave"):
        anticipate.SubtaskEnv(arm2dof, location=0, transition=4)
    with pytest.raises(ValueError, match="render_mode"):
        anticipate.Env(arm2dof, render_mode="human")
    with pytest.raises(ValueError, match="time_limit"):
        anticipate.Env(arm2dof, time_limit=-1)


def test_subtask_reaches_its_guard(arm2dof):
    env = anticipate.SubtaskEnv(arm2dof, location=0, backend="analytic")
    env.reset(options={"state": env.target})
    _, _, terminated, _, info = env.step(np.zeros(2))
    assert terminated and info["success"]


@pytest.mark.parametrize("backend", ["bullet", "analytic"])
def test_render_is_an_rgb_image_of_the_state(arm2dof, backend):
    env = anticipate.Env(arm2dof, backend=backend, render_mode="rgb_array", width=160, height=120)
    env.reset()
    first = env.render()
    assert first.shape == (120, 160, 3) and first.dtype == np.uint8
    assert first.std() > 10 and len(np.unique(first.reshape(-1, 3), axis=0)) > 20  # not blank
    inside = anticipate.SubtaskEnv(arm2dof, location=0).target  # the gripper at the ball, elsewhere
    env.reset(options={"state": inside})
    assert not np.array_equal(env.render(), first)
