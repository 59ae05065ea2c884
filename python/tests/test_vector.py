"""VectorEnv (issue 23 item 1) and the one episode definition on both backends (item 2)."""
import sys
import threading
import time

import numpy as np
import pytest

import anticipate


def _random_actions(venv, steps, seed, drift=0.0):
    # Uniform in the action box; `drift` > 0 biases the inputs upwards (episodes end sooner).
    rng = np.random.default_rng(seed)
    low, high = venv.single_action_space.low.copy(), venv.single_action_space.high
    low[:2] += drift * (high[:2] - low[:2])
    actions = [rng.uniform(low, high, size=(venv.num_envs, low.shape[0])) for _ in range(steps)]
    if drift:
        for a in actions:
            a[:, 2] = 0.0  # no transition requests
    return actions


def _run(venv, actions, seed):
    out = [venv.reset(seed=seed)[0]]
    for a in actions:
        obs, rew, term, trunc, info = venv.step(a)
        out.append((obs, rew, term, trunc, info))
    return out


def test_shapes_and_metadata(arm2dof):
    venv = anticipate.VectorEnv(arm2dof, 3, backend="analytic")
    assert venv.metadata["autoreset_mode"] == anticipate.AutoresetMode.NEXT_STEP
    assert venv.action_space.shape == (3, 3) and venv.single_action_space.shape == (3,)
    obs, info = venv.reset(seed=1)
    assert obs["x"].shape == (3, 4) and obs["x"].dtype == np.float64
    assert obs["location"].shape == (3,) and obs["location"].dtype == np.int64
    assert info["target"].shape == (3, 4) and info["_target"].all()
    obs, rew, term, trunc, info = venv.step(np.zeros((3, 3)))
    assert rew.shape == (3,) and rew.dtype == np.float64
    assert term.dtype == np.bool_ and trunc.dtype == np.bool_ and term.shape == (3,)
    for key in ("success", "left_invariant", "held", "transition", "time", "autoreset"):
        assert info[key].shape == (3,) and info["_" + key].all()


@pytest.mark.parametrize("backend", ["bullet", "analytic"])
def test_bit_identical_for_1_and_2_threads(arm2dof, backend):
    # Random actions end episodes at different steps: autoresets happen mid-run.
    one = anticipate.VectorEnv(arm2dof, 4, backend=backend, threads=1, random_start=True)
    two = anticipate.VectorEnv(arm2dof, 4, backend=backend, threads=2, random_start=True)
    assert one.threads == 1 and two.threads == 2
    actions = _random_actions(one, 150, seed=7, drift=0.6)
    a, b = _run(one, actions, 11), _run(two, actions, 11)
    assert np.array_equal(a[0]["x"], b[0]["x"])
    resets = 0
    for sa, sb in zip(a[1:], b[1:]):
        assert np.array_equal(sa[0]["x"], sb[0]["x"]) and np.array_equal(sa[0]["location"], sb[0]["location"])
        for k in (1, 2, 3):
            assert np.array_equal(sa[k], sb[k])
        resets += int(sa[4]["autoreset"].sum())
    assert resets > 0, "no episode ended: the autoreset path was not exercised"


def test_rows_are_single_envs_seeded_seed_plus_i(arm2dof):
    venv = anticipate.VectorEnv(arm2dof, 3, backend="bullet", threads=2, random_start=True)
    actions = _random_actions(venv, 20, seed=3)
    obs0, _ = venv.reset(seed=40)
    singles = [anticipate.Env(arm2dof, backend="bullet", random_start=True) for _ in range(3)]
    for i, env in enumerate(singles):
        o, _ = env.reset(seed=40 + i)
        assert np.array_equal(o["x"], obs0["x"][i])
    alive = [True] * 3
    for a in actions:
        obs, rew, term, trunc, info = venv.step(a)
        for i, env in enumerate(singles):
            if not alive[i]:
                continue
            o, r, te, tr, _ = env.step(a[i])
            assert np.array_equal(o["x"], obs["x"][i]) and r == rew[i] and te == term[i] and tr == trunc[i]
            alive[i] = not (te or tr)


def _ending_actions(n):
    a = np.zeros((n, 3))
    a[0, :2] = 1.0  # environment 0 drives out of the invariant (85 steps on both backends)
    return a


def test_next_step_autoreset(arm2dof):
    venv = anticipate.VectorEnv(arm2dof, 2, backend="analytic")
    first, _ = venv.reset(seed=1)
    a = _ending_actions(2)
    for k in range(200):
        obs, rew, term, trunc, info = venv.step(a)
        if term[0]:
            break
    assert k + 1 == 85 and info["left_invariant"][0] and not term[1]
    obs, rew, term, trunc, info = venv.step(a)  # the next step resets env 0, ignoring its action
    assert info["autoreset"][0] and not info["autoreset"][1]
    assert rew[0] == 0.0 and not term[0] and not trunc[0] and info["time"][0] == 0.0
    assert np.array_equal(obs["x"][0], first["x"][0])
    obs, rew, term, trunc, info = venv.step(a)
    assert not info["autoreset"][0] and rew[0] != 0.0


def test_same_step_autoreset(arm2dof):
    venv = anticipate.VectorEnv(arm2dof, 2, backend="analytic", autoreset_mode="SAME_STEP")
    assert venv.metadata["autoreset_mode"] == anticipate.AutoresetMode.SAME_STEP
    first, _ = venv.reset(seed=1)
    a = _ending_actions(2)
    for _ in range(85):
        obs, rew, term, trunc, info = venv.step(a)
        assert ("final_obs" in info) == bool(term[0])
    assert term[0] and info["_final_obs"].tolist() == [True, False]
    assert info["final_obs"]["x"][0][0] > 1.2  # the ended episode's last state, outside
    assert np.array_equal(obs["x"][0], first["x"][0])  # already the next episode's first


def test_disabled_autoreset_and_reset_mask(arm2dof):
    venv = anticipate.VectorEnv(arm2dof, 2, backend="analytic", autoreset_mode=anticipate.AutoresetMode.DISABLED)
    first, _ = venv.reset(seed=1)
    a = _ending_actions(2)
    for _ in range(85):
        obs, _, term, _, _ = venv.step(a)
    assert term[0]
    with pytest.raises(RuntimeError, match="DISABLED"):
        venv.step(a)
    kept = obs["x"][1].copy()
    obs, _ = venv.reset(options={"reset_mask": np.array([True, False])})
    assert np.array_equal(obs["x"][0], first["x"][0]) and np.array_equal(obs["x"][1], kept)
    venv.step(a)
    with pytest.raises(ValueError, match="reset_mask"):
        venv.reset(options={"reset_mask": np.array([True])})


def test_bad_actions(arm2dof):
    venv = anticipate.VectorEnv(arm2dof, 2, backend="analytic")
    with pytest.raises(RuntimeError, match="reset"):
        venv.step(np.zeros((2, 3)))
    obs, _ = venv.reset(seed=1)
    for bad in (np.zeros((3, 3)), np.zeros((2, 2)), np.zeros(6), "x"):
        with pytest.raises(ValueError, match="shape"):
            venv.step(bad)
    nan = np.zeros((2, 3))
    nan[1, 0] = np.nan
    with pytest.raises(ValueError, match=r"actions\[1, 0\]"):
        venv.step(nan)
    assert np.array_equal(venv.states, obs["x"])  # nothing stepped
    with pytest.raises(ValueError):
        anticipate.VectorEnv(arm2dof, 0)
    with pytest.raises(ValueError):
        anticipate.VectorEnv(arm2dof, 2, threads=0)
    with pytest.raises(ValueError, match="autoreset_mode"):
        anticipate.VectorEnv(arm2dof, 2, autoreset_mode="sometimes")


def _ticks_during(loop):
    # With a 1 s switch interval a thread waiting for the GIL runs only where the
    # holder releases it: a counter yielding at every tick advances during each C++
    # call that releases the GIL, and never in a loop that holds it (~50 ms, under the
    # interval; a GIL-holding call in the same loop gives 0, checked by hand). Not in
    # every call: one may end before the counter wakes.
    stop, ticks = threading.Event(), [0]

    def count():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0)  # hand the GIL back

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1.0)
    t = threading.Thread(target=count)
    try:
        t.start()
        before = ticks[0]
        loop()
        return ticks[0] - before
    finally:
        stop.set()
        t.join()
        sys.setswitchinterval(interval)


def test_env_step_releases_the_gil(arm2dof):
    env = anticipate.Env(arm2dof, backend="bullet")
    env.reset(seed=1)
    during = _ticks_during(lambda: [env.step([0.05, 0.05, 0.0]) for _ in range(1000)])
    assert during >= 10, f"the counter ticked {during} times over 1000 steps: Env.step holds the GIL"


def test_vector_step_releases_the_gil(arm2dof):
    venv = anticipate.VectorEnv(arm2dof, 2, backend="bullet", threads=2)
    venv.reset(seed=1)
    a = np.tile([0.05, 0.05, 0.0], (2, 1))
    during = _ticks_during(lambda: [venv.step(a) for _ in range(500)])
    assert during >= 10, f"the counter ticked {during} times over 500 steps: VectorEnv.step holds the GIL"


# --- item 2: one episode definition on both backends ---------------------------------

@pytest.mark.parametrize("backend", ["bullet", "analytic"])
def test_leaving_the_invariant_ends_the_episode_on_both_backends(arm2dof, backend):
    env = anticipate.Env(arm2dof, backend=backend)
    env.reset(seed=1)
    for k in range(1, 5000):
        obs, _, term, trunc, info = env.step([1.0, 1.0, 0.0])
        if term or trunc:
            break
    assert k == 85 and term and not trunc and info["left_invariant"]
    # Bullet's joint limit holds the arm at the bound (1.2): the model's step leaves.
    assert info["held"] == (backend == "bullet")
    assert (obs["x"][0] > 1.2) == (backend == "analytic")


def test_observed_exit_option_keeps_the_old_rule(arm2dof):
    env = anticipate.Env(arm2dof, backend="bullet", invariant_exit="observed")
    env.reset(seed=1)
    k = 0
    while True:
        _, _, term, trunc, info = env.step([1.0, 1.0, 0.0])
        k += 1
        if term or trunc:
            break
    assert trunc and not term and k == int(round(env.time_limit / env.time_step))
    with pytest.raises(ValueError, match="invariant_exit"):
        anticipate.Env(arm2dof, invariant_exit="sometimes")


def test_reset_state_must_lie_in_the_invariant(arm2dof):
    env = anticipate.Env(arm2dof, backend="analytic")
    with pytest.raises(ValueError, match=r"state\[0\] \(l\) = 1\.5.*z1's invariant \[0\.5.*1\.2"):
        env.reset(options={"state": [1.5, 0.0, 1.0, 0.0]})
    obs, _ = env.reset(options={"state": [1.2, 0.0, 1.0, 0.0]})  # on the boundary: inside
    assert obs["x"][0] == 1.2
    sub = anticipate.SubtaskEnv(arm2dof, location=0, backend="analytic")
    with pytest.raises(ValueError, match=r"state\[2\]"):
        sub.reset(options={"state": [1.0, 0.0, 2.0, 0.0]})


def test_subtask_variant(arm2dof):
    venv = anticipate.VectorEnv(arm2dof, 3, backend="analytic", location=0, threads=2)
    assert venv.single_action_space.shape == (2,) and venv.action_space.shape == (3, 2)
    obs, _ = venv.reset(seed=4)
    sub = anticipate.SubtaskEnv(arm2dof, location=0, backend="analytic")
    o, _ = sub.reset(seed=5)  # environment 1: seed 4 + 1
    assert np.array_equal(o["x"], obs["x"][1]) and (obs["location"] == 0).all()
    np.testing.assert_array_equal(venv.target, sub.target)
    venv.step(np.zeros((3, 2)))
