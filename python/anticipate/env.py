"""Gymnasium-shaped environments on a scene's hybrid automaton (docs/python.md).

Observation: {"x": float64 array (n,), the continuous state in state units,
              "location": int, the automaton location index}.
Action (Env): float64 array (m + 1,): the m inputs (input units, clipped to
    [-max, max]), then the transition choice, rounded to the nearest integer and
    clipped to [0, T]: 0 stays, k takes automaton transition k - 1 before the step,
    only where it leaves the current location and its guard holds (resets and
    grasps applied); info["transition"] says which was taken (-1 none).
Action (SubtaskEnv): float64 array (m,), the inputs only.
Reward: the paper's r(x, u) (learning::Reward) times the time step, at the state the
    step starts from; target x_s: the final set's centre (Env) or a point of the
    subtask's guard (SubtaskEnv; env.target).
Episodes end: terminated when the final set (Env) or the guard (SubtaskEnv) is
    reached (info["success"]), or the state leaves the location's invariant
    (info["left_invariant"]); truncated at time_limit seconds. "Leaves" is measured
    the same way on both backends (invariant_exit="model", the default): the observed
    state is outside, or the location's flow from the step's observed start state
    under the step's input leaves it (info["held"]: a Bullet joint limit held the arm
    at the boundary; on the analytic backend this is its own step). invariant_exit=
    "observed" checks the observed state alone (docs/python.md).
reset(options={"state": x}) checks x against the location's invariant (ValueError
    naming the coordinate, its value and the bounds).
"""
import numpy as np

from . import _anticipate
from .spaces import make_box, make_dict, make_discrete

try:  # isinstance(env, gymnasium.Env) where Gymnasium is installed
    from gymnasium import Env as _Base
except ImportError:  # pragma: no cover - depends on the machine
    _Base = object


def _scene_of(scene):
    if isinstance(scene, _anticipate.Scene):
        return scene
    if isinstance(scene, str):
        return _anticipate.load_scene(scene)
    raise TypeError(f"scene must be an anticipate.Scene or a scene reference string, got {type(scene).__name__}")


class Env(_Base):
    """The whole task of a scene as an environment (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, scene, backend="bullet", location=None, render_mode=None, *, transition=None, target=None,
                 time_step=0.0, time_limit=0.0, random_start=None, seed=0, width=640, height=480, config="default",
                 invariant_exit="model"):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if location is None and transition is not None:
            raise ValueError("transition needs a location (the subtask variant: SubtaskEnv)")
        if target is not None:
            target = np.asarray(target, dtype=np.float64)
        self.scene = _scene_of(scene)
        self.render_mode = render_mode
        self.backend = backend
        self._core = _anticipate.EnvCore(
            self.scene, backend, -1 if location is None else int(location), -1 if transition is None else int(transition),
            target, float(time_step), float(time_limit), random_start, int(seed), int(width), int(height), config, invariant_exit)
        core = self._core
        self.action_space = make_box(core.action_low, core.action_high, np.float64, seed)
        self.observation_space = make_dict({
            "x": make_box(core.state_low, core.state_high, np.float64, seed),
            "location": make_discrete(core.location_count, seed)}, seed)
        self.time_step = core.time_step
        self.time_limit = core.time_limit
        self.target = core.target
        self.config = config
        self.invariant_exit = invariant_exit
        self.location = None if location is None else int(location)
        self.transition = None if core.transition < 0 else core.transition

    def reset(self, *, seed=None, options=None):
        """Starts an episode: the task's initial state (or, with random_start, uniform in
        the invariant from the seeded stream). options: {"state": x, "location": z}."""
        options = options or {}
        unknown = set(options) - {"state", "location"}
        if unknown:
            raise ValueError(f"reset: unknown options {sorted(unknown)} (known: state, location)")
        state = options.get("state")
        if state is not None:
            state = np.asarray(state, dtype=np.float64)
            if state.ndim != 1:
                raise ValueError(f"reset: state must be a 1-D array, got shape {state.shape}")
        if seed is not None and (int(seed) != seed or seed < 0):
            raise ValueError(f"reset: seed must be an integer >= 0, got {seed!r}")
        location = options.get("location")
        return self._core.reset(None if seed is None else int(seed), None if location is None else int(location), state)

    def step(self, action):
        """(observation, reward, terminated, truncated, info); raises ValueError for a bad
        action and RuntimeError after the episode ended."""
        return self._core.step(action)

    def render(self):
        """The current state drawn by the OSMesa renderer: (height, width, 3) uint8."""
        return self._core.render()

    @property
    def state(self):
        return self._core.state

    @property
    def plant_steps(self):
        return self._core.plant_steps

    @property
    def unwrapped(self):
        return self

    def close(self):
        self._core = None


class SubtaskEnv(Env):
    """One subtask as an environment: in `location`, reach the guard of `transition`
    (an automaton transition out of it; default its first). Starts uniformly in the
    location's invariant; the action is the inputs alone."""

    def __init__(self, scene, location, transition=None, backend="bullet", render_mode=None, **kwargs):
        super().__init__(scene, backend, location, render_mode, transition=transition, **kwargs)
