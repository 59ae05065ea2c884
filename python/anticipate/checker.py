"""An environment checker in the spirit of gymnasium.utils.env_checker, for our rules
(Gymnasium is not a Debian package). check_env raises AssertionError naming the first
rule an environment breaks."""
import numpy as np


def _check_box(space, name):
    for attr in ("low", "high", "shape", "dtype", "sample"):
        assert hasattr(space, attr), f"{name} has no {attr}"
    assert space.low.shape == space.shape and space.high.shape == space.shape, f"{name}: low/high/shape disagree"
    assert space.low.dtype == space.dtype and space.high.dtype == space.dtype, f"{name}: low/high dtype is not {space.dtype}"
    assert np.all(space.low <= space.high), f"{name}: low above high"
    s = space.sample()
    assert isinstance(s, np.ndarray) and s.shape == space.shape and s.dtype == space.dtype, f"{name}.sample() is {s!r}"
    assert space.contains(s), f"{name}.sample() is not in the space"


def _check_obs(env, obs, where):
    assert isinstance(obs, dict) and set(obs) == {"x", "location"}, f"{where}: observation is not {{x, location}}: {obs!r}"
    x = obs["x"]
    assert isinstance(x, np.ndarray) and x.dtype == np.float64, f"{where}: obs['x'] is not a float64 array"
    assert x.shape == env.observation_space["x"].shape, f"{where}: obs['x'] has shape {x.shape}"
    assert isinstance(obs["location"], int) and 0 <= obs["location"] < env.observation_space["location"].n, \
        f"{where}: obs['location'] is {obs['location']!r}"


def _rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [(obs["x"].copy(), obs["location"], 0.0)]
    for a in actions:
        obs, reward, terminated, truncated, _ = env.step(a)
        out.append((obs["x"].copy(), obs["location"], reward))
        if terminated or truncated:
            break
    return out


def check_env(env, seed=7, steps=50):
    """Spaces, dtypes and shapes; reset(seed) twice gives identical trajectories under
    the same actions; bad actions (wrong shape, NaN: ValueError; out of range: clipped);
    step after the episode ended raises RuntimeError. Returns the number of steps taken."""
    _check_box(env.action_space, "action_space")
    _check_box(env.observation_space["x"], "observation_space['x']")
    assert env.observation_space["location"].n >= 1

    obs, info = env.reset(seed=seed)
    assert isinstance(info, dict), "reset must return (observation, info)"
    _check_obs(env, obs, "reset")
    result = env.step(env.action_space.sample())
    assert isinstance(result, tuple) and len(result) == 5, "step must return (obs, reward, terminated, truncated, info)"
    obs, reward, terminated, truncated, info = result
    _check_obs(env, obs, "step")
    assert isinstance(reward, float) and np.isfinite(reward), f"reward is {reward!r}"
    assert isinstance(terminated, bool) and isinstance(truncated, bool) and isinstance(info, dict)

    # Determinism: same seed, same actions, same trajectory, bit for bit.
    rng = np.random.default_rng(seed)
    actions = [rng.uniform(env.action_space.low, env.action_space.high) for _ in range(steps)]
    first, second = _rollout(env, seed, actions), _rollout(env, seed, actions)
    assert len(first) == len(second), "reset(seed) twice: episodes of different lengths"
    for k, (a, b) in enumerate(zip(first, second)):
        assert np.array_equal(a[0], b[0]) and a[1] == b[1] and a[2] == b[2], f"reset(seed) twice: differ at step {k}"

    # Bad actions.
    env.reset(seed=seed)
    n = env.action_space.shape[0]
    for bad in (np.zeros(n + 1), np.zeros((1, n)), np.zeros(0)):
        try:
            env.step(bad)
        except ValueError:
            pass
        else:
            raise AssertionError(f"an action of shape {bad.shape} was accepted")
    nan = np.zeros(n)
    nan[0] = np.nan
    try:
        env.step(nan)
    except ValueError:
        pass
    else:
        raise AssertionError("an action with NaN was accepted")
    # Out of range is clipped: far beyond the bounds steps exactly like the bounds.
    far = np.where(np.arange(n) % 2 == 0, env.action_space.high + 1e3, env.action_space.low - 1e3)
    edge = np.clip(far, env.action_space.low, env.action_space.high)
    env.reset(seed=seed)
    o1 = env.step(far)
    env.reset(seed=seed)
    o2 = env.step(edge)
    assert np.array_equal(o1[0]["x"], o2[0]["x"]) and o1[1] == o2[1], "out-of-range action not clipped to the bounds"

    # Step after the end raises until reset.
    env.reset(seed=seed)
    taken = 0
    while True:
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        taken += 1
        if terminated or truncated:
            break
    try:
        env.step(env.action_space.sample())
    except RuntimeError:
        pass
    else:
        raise AssertionError("step after the episode ended did not raise")
    env.reset(seed=seed)
    env.step(env.action_space.sample())
    return taken
