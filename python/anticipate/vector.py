"""VectorEnv: N copies of Env stepped together in C++ (docs/python.md, "Vector
environments and datasets").

Gymnasium's vector shape: observations {"x": (N, n) float64, "location": (N,) int64},
actions (N, m + 1) (SubtaskEnv variant: (N, m)), rewards (N,) float64, terminated and
truncated (N,) bool, infos a dict of arrays over the environments, each key "k" with
its mask "_k" (Gymnasium's convention): time, success, left_invariant, held, transition,
autoreset (this step reset the environment instead of stepping it), and with
SAME_STEP "final_obs" where an episode ended.

The batch steps on a pool of `threads` C++ threads with the GIL released; every
environment owns its plant and start stream, so results are bit-identical for any
number of threads (threads=1: the calling thread alone, the sync fallback).
Environment i is seeded with seed + i (Gymnasium's convention), at construction and at
reset(seed=...).
"""
import enum

import numpy as np

from . import _anticipate
from .env import _scene_of
from .spaces import make_box, make_dict, make_discrete

try:  # the Gymnasium classes where Gymnasium is installed
    from gymnasium.vector import AutoresetMode
    from gymnasium.vector import VectorEnv as _Base
except ImportError:  # pragma: no cover - depends on the machine
    _Base = object

    class AutoresetMode(enum.Enum):
        """Gymnasium 1.x's gymnasium.vector.AutoresetMode (same names and values)."""
        NEXT_STEP = "NextStep"
        SAME_STEP = "SameStep"
        DISABLED = "Disabled"


def _batch_box(space, n, seed):
    return make_box(np.tile(space.low, (n, 1)), np.tile(space.high, (n, 1)), np.float64, seed)


class VectorEnv(_Base):
    """`num_envs` environments of one scene (the arguments of Env, plus num_envs,
    threads and autoreset_mode: AutoresetMode or its name/value, NEXT_STEP by default)."""

    def __init__(self, scene, num_envs, backend="bullet", location=None, *, threads=1, autoreset_mode=None,
                 transition=None, target=None, time_step=0.0, time_limit=0.0, random_start=None, seed=0,
                 config="default", invariant_exit="model"):
        if isinstance(num_envs, bool) or int(num_envs) != num_envs or num_envs < 1:
            raise ValueError(f"VectorEnv: num_envs must be an integer >= 1, got {num_envs!r}")
        if isinstance(threads, bool) or int(threads) != threads or not 1 <= threads <= 256:
            raise ValueError(f"VectorEnv: threads must be an integer in 1..256, got {threads!r}")
        mode = self._mode_of(autoreset_mode)
        if location is None and transition is not None:
            raise ValueError("transition needs a location (the subtask variant)")
        if target is not None:
            target = np.asarray(target, dtype=np.float64)
        self.scene = _scene_of(scene)
        self.backend = backend
        self.config = config
        self.invariant_exit = invariant_exit
        self._core = _anticipate.VectorEnvCore(
            self.scene, backend, -1 if location is None else int(location), -1 if transition is None else int(transition),
            target, float(time_step), float(time_limit), random_start, int(seed), 64, 64, config, int(num_envs),
            int(threads), mode.value, invariant_exit)
        core = self._core
        self.num_envs = int(num_envs)
        self.threads = core.threads
        self.metadata = {"autoreset_mode": mode, "render_modes": []}
        self.render_mode = None
        self.single_action_space = make_box(core.action_low, core.action_high, np.float64, seed)
        self.single_observation_space = make_dict({
            "x": make_box(core.state_low, core.state_high, np.float64, seed),
            "location": make_discrete(core.location_count, seed)}, seed)
        self.action_space = _batch_box(self.single_action_space, self.num_envs, seed)
        self.observation_space = make_dict({
            "x": _batch_box(self.single_observation_space["x"], self.num_envs, seed),
            "location": make_box(np.zeros(self.num_envs), np.full(self.num_envs, core.location_count - 1),
                                 np.int64, seed)}, seed)
        self.location = None if location is None else int(location)
        self.transition = None if core.transition < 0 else core.transition
        self.time_step = core.time_step
        self.time_limit = core.time_limit
        self.target = core.target

    @staticmethod
    def _mode_of(mode):
        if mode is None:
            return AutoresetMode.NEXT_STEP
        if isinstance(mode, AutoresetMode):
            return mode
        for m in AutoresetMode:
            if mode in (m.name, m.value) or getattr(mode, "value", None) == m.value:
                return m
        raise ValueError(f"VectorEnv: autoreset_mode must be one of {[m.name for m in AutoresetMode]}, got {mode!r}")

    def reset(self, *, seed=None, options=None):
        """Resets every environment (environment i with seed + i where seed is given);
        options={"reset_mask": (N,) bool} resets only those (the others keep their state).
        Returns (observations, infos)."""
        options = options or {}
        unknown = set(options) - {"reset_mask"}
        if unknown:
            raise ValueError(f"reset: unknown options {sorted(unknown)} (known: reset_mask)")
        if seed is not None and (isinstance(seed, bool) or int(seed) != seed or seed < 0):
            raise ValueError(f"reset: seed must be an integer >= 0, got {seed!r}")
        mask = options.get("reset_mask")
        if mask is not None:
            mask = np.asarray(mask)
            if mask.dtype != np.bool_ or mask.shape != (self.num_envs,):
                raise ValueError(f"reset: reset_mask must be a bool array of shape ({self.num_envs},), "
                                 f"got {mask.dtype} {mask.shape}")
            mask = [bool(v) for v in mask]
        return self._core.reset(None if seed is None else int(seed), mask)

    def step(self, actions):
        """(observations, rewards, terminated, truncated, infos) for (N, action dim) actions."""
        return self._core.step(actions)

    @property
    def states(self):
        """(N, n): every environment's current continuous state."""
        return self._core.states

    @property
    def unwrapped(self):
        return self

    def close(self, **kwargs):
        self._core = None
