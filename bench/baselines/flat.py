"""The flat task of a scene for the PPO and SAC baselines (docs/baselines.md).

FlatEnv wraps one anticipate.Env (the whole task: no subgoal automaton, no subtasks)
and changes only what a generic continuous-control learner needs:

- observation: the continuous state scaled to [-1, 1] by the union of the invariants
  (Env.observation_space["x"]), then the location one-hot: (n + locations,) float32;
- action: (m + 1,) in [-1, 1]: the m inputs times their bounds, then the transition
  choice mapped linearly onto [0, T] (the Env rounds it: 0 stays, k asks for automaton
  transition k - 1); held for `action_repeat` control steps (a decision);
- reward of a decision: the Env's own reward (Eq. 4 times the time step, towards the
  final set's centre env.target) summed over the decision's control steps and divided
  by action_repeat * time_step, i.e. the mean rate r(x, u) = -|x - x_s|^2 - effort over
  the decision. Nothing is added at success (the episode ends, every later reward is
  0, the best any state can get). Leaving the invariant ends the episode with one more
  reward, -|x_exit - x_s|^2 / (1 - gamma): the discounted value of staying at the exit
  state for ever, so that leaving is never better than stopping where one is;
- gamma = exp(-action_repeat * time_step / tau), the hierarchical learners' own
  continuous-time discount (the scene configuration's tau, 5 s on every family);
- terminated (success or exit): no bootstrap; truncated (Env's time limit): bootstrap.

Every control step is one env sample (the budget counts them; the hierarchical
learners' TD samples are control steps too).
"""
import math

import numpy as np

import anticipate


def wilson(successes, n, z=1.959963984540054):
    """The 95% Wilson score interval of successes / n as (low, high); (0, 1) for n = 0."""
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    d = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, centre - half), min(1.0, centre + half)


class FlatEnv:
    """One Env of `env_id` ("relocate2dof:test:3") as a flat continuous-control task."""

    def __init__(self, env_id, backend="analytic", action_repeat=4, config="default"):
        self.env_id = env_id
        self.backend = backend
        self.env = anticipate.make(env_id, backend=backend, config=config)
        env = self.env
        settings = env.scene.settings(config)
        self.tau = float(settings["td"]["tau"])
        self.time_step = float(env.time_step)
        self.action_repeat = int(action_repeat)
        self.gamma = math.exp(-self.action_repeat * self.time_step / self.tau)
        box = env.observation_space["x"]
        self.lo = np.asarray(box.low, dtype=np.float64)
        self.hi = np.asarray(box.high, dtype=np.float64)
        self.locations = int(env.observation_space["location"].n)
        low = np.asarray(env.action_space.low, dtype=np.float64)
        high = np.asarray(env.action_space.high, dtype=np.float64)
        self.umax = high[:-1].copy()
        self.transitions = float(high[-1])
        assert np.allclose(low[:-1], -self.umax) and low[-1] == 0
        self.target = np.asarray(env.target, dtype=np.float64)
        self.obs_dim = len(self.lo) + self.locations
        self.act_dim = len(self.umax) + 1
        self.time_limit = float(env.time_limit)
        self.samples = 0  # control steps taken by this FlatEnv, over all episodes
        self._x = None

    def encode(self, obs):
        x = np.asarray(obs["x"], dtype=np.float64)
        scaled = 2.0 * (x - self.lo) / (self.hi - self.lo) - 1.0
        onehot = np.zeros(self.locations)
        onehot[int(obs["location"])] = 1.0
        return np.concatenate([scaled, onehot]).astype(np.float32)

    def env_action(self, a):
        """The Env's action for a normalised action a in [-1, 1]^(m+1) (clipped first)."""
        a = np.clip(np.asarray(a, dtype=np.float64), -1.0, 1.0)
        u = a[:-1] * self.umax
        choice = (a[-1] + 1.0) * 0.5 * self.transitions
        return np.concatenate([u, [choice]])

    def reset(self, seed=None):
        obs, _ = self.env.reset(seed=seed)
        self._x = np.asarray(obs["x"], dtype=np.float64)
        return self.encode(obs)

    def step(self, a):
        """One decision: (observation, reward, terminated, truncated, info) with info
        {"success", "left_invariant", "samples" (control steps of this decision)}."""
        action = self.env_action(a)
        total = 0.0
        steps = 0
        terminated = truncated = False
        info = {}
        for _ in range(self.action_repeat):
            obs, r, terminated, truncated, info = self.env.step(action)
            total += r
            steps += 1
            if terminated or truncated:
                break
        self.samples += steps
        reward = total / (self.action_repeat * self.time_step)
        x = np.asarray(obs["x"], dtype=np.float64)
        left = bool(info.get("left_invariant", False))
        if terminated and left:
            reward += -float(np.sum((x - self.target) ** 2)) / (1.0 - self.gamma)
        self._x = x
        return self.encode(obs), reward, bool(terminated), bool(truncated), {
            "success": bool(info.get("success", False)), "left_invariant": left, "samples": steps}


def evaluate(flat, act, seed):
    """One episode of the deterministic policy act(obs) -> action from the task's initial
    state: {"success", "left_invariant", "return" (the sum of decision rewards),
    "discounted_return" (sum gamma^t r_t: the learners' objective), "min_distance2"
    (the least |x - x_s|^2 seen at a decision's end), "decisions", "samples"}."""
    obs = flat.reset(seed=seed)
    before = flat.samples
    ret = disc = 0.0
    weight = 1.0
    closest = float(np.sum((flat._x - flat.target) ** 2))
    decisions = 0
    while True:
        obs, r, term, trunc, info = flat.step(act(obs))
        ret += r
        disc += weight * r
        weight *= flat.gamma
        closest = min(closest, float(np.sum((flat._x - flat.target) ** 2)))
        decisions += 1
        if term or trunc:
            break
    return {"success": info["success"], "left_invariant": info["left_invariant"], "return": ret,
            "discounted_return": disc, "min_distance2": closest, "decisions": decisions,
            "samples": flat.samples - before}
