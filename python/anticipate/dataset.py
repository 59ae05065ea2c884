"""Rollouts as HDF5 datasets (h5py, Debian's python3-h5py); the schema is in
docs/python.md, "Vector environments and datasets".

    with anticipate.dataset.RolloutWriter("runs.h5", env) as w:   # any policy
        obs, info = env.reset(seed=1)
        w.begin(obs, seed=1)
        while True:
            action = my_policy(obs)
            obs, reward, terminated, truncated, info = env.step(action)
            w.step(action, obs, reward, terminated, truncated, info)  # ends the episode at its end
            if terminated or truncated:
                break
    anticipate.dataset.record(env, policy, "runs.h5", episodes=10, seed=1)   # the same, in a loop
    anticipate.dataset.record_vector(venv, policy, "runs.h5", steps=1000)     # from a VectorEnv
    anticipate.dataset.write_solve("solve.h5", scene, summary, trajectory)   # solve's final execution
    data = anticipate.dataset.read("runs.h5")

File attributes: format ("anticipate-rollouts"), version (1), scene (its reference),
scene_yaml (the scene file text, loadable with load_scene_text), settings_json (the
resolved learner settings of the configuration), env_json (the environment's options:
backend, config, time_step, time_limit, location, transition, target, invariant_exit).
Group episodes/NNNNNN per episode of T steps: observations/x (T+1, n) float64 and
observations/location (T+1,) int64 (the reset observation first), actions (T, a)
float64 (as passed, before clipping), rewards (T,) float64, terminations and
truncations (T,) bool, infos/KEY (T,) per step info key (success, left_invariant,
held, transition, time); attributes seed (-1 unseeded), length T, policy.
Group solve (write_solve): t (N,), location (N,), x (N, n), u (N, m) of the final
execution and attributes seed, backend, config, summary_json.
"""
import json

import numpy as np

FORMAT = "anticipate-rollouts"
VERSION = 1


def _h5py():
    try:
        import h5py
    except ImportError as e:  # pragma: no cover - depends on the machine
        raise ImportError("anticipate.dataset needs h5py (Debian: apt-get install python3-h5py)") from e
    return h5py


def _write_header(f, scene, settings, env_options):
    f.attrs["format"] = FORMAT
    f.attrs["version"] = VERSION
    f.attrs["scene"] = scene.path
    f.attrs["scene_yaml"] = scene.yaml()
    f.attrs["settings_json"] = json.dumps(settings, sort_keys=True)
    f.attrs["env_json"] = json.dumps(env_options, sort_keys=True)


def env_options(env):
    """The options an Env was made with (what env_json stores)."""
    return {"backend": env.backend, "config": env.config, "time_step": env.time_step, "time_limit": env.time_limit,
            "location": env.location, "transition": env.transition, "target": np.asarray(env.target).tolist(),
            "invariant_exit": env.invariant_exit, "id": getattr(env, "spec_id", None)}


class RolloutWriter:
    """Writes episodes of `env` to a new HDF5 file at `path` (overwritten). Call begin()
    after each reset and step() after each env.step(); an episode is written when a
    step ends it (or at end_episode()/close() for an unfinished one)."""

    def __init__(self, path, env, policy=""):
        self._f = _hdf = _h5py().File(path, "w")
        _write_header(_hdf, env.scene, env.scene.settings(env.config), env_options(env))
        self._policy = str(policy)
        self._count = 0
        self._episodes = {}  # slot -> the episode being recorded (a VectorEnv records one per environment)

    def begin(self, observation, seed=None, slot=0):
        if slot in self._episodes:
            self.end_episode(slot)
        self._episodes[slot] = {"seed": -1 if seed is None else int(seed), "x": [np.array(observation["x"], np.float64)],
                         "location": [int(observation["location"])], "actions": [], "rewards": [],
                         "terminations": [], "truncations": [], "infos": {}}

    def step(self, action, observation, reward, terminated, truncated, info, slot=0):
        e = self._episodes.get(slot)
        if e is None:
            raise RuntimeError("RolloutWriter.step before begin(observation)")
        e["actions"].append(np.array(action, np.float64).reshape(-1))
        e["x"].append(np.array(observation["x"], np.float64))
        e["location"].append(int(observation["location"]))
        e["rewards"].append(float(reward))
        e["terminations"].append(bool(terminated))
        e["truncations"].append(bool(truncated))
        for k, v in info.items():
            e["infos"].setdefault(k, []).append(v)
        if terminated or truncated:
            self.end_episode(slot)

    def end_episode(self, slot=0):
        e = self._episodes.pop(slot, None)
        if e is None:
            return
        g = self._f.create_group(f"episodes/{self._count:06d}")
        self._count += 1
        T = len(e["rewards"])
        obs = g.create_group("observations")
        obs.create_dataset("x", data=np.array(e["x"], np.float64).reshape(T + 1, -1))
        obs.create_dataset("location", data=np.array(e["location"], np.int64))
        g.create_dataset("actions", data=np.array(e["actions"], np.float64).reshape(T, -1))
        g.create_dataset("rewards", data=np.array(e["rewards"], np.float64))
        g.create_dataset("terminations", data=np.array(e["terminations"], np.bool_))
        g.create_dataset("truncations", data=np.array(e["truncations"], np.bool_))
        infos = g.create_group("infos")
        for k, v in e["infos"].items():
            infos.create_dataset(k, data=np.asarray(v))
        g.attrs["seed"] = e["seed"]
        g.attrs["length"] = T
        g.attrs["policy"] = self._policy

    @property
    def episodes(self):
        return self._count

    def close(self):
        if self._f is not None:
            for slot in sorted(self._episodes):
                self.end_episode(slot)
            self._f.close()
            self._f = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def record(env, policy, path, episodes=1, seed=0, max_steps=None):
    """Runs `policy(observation) -> action` for `episodes` episodes (episode e reset
    with seed + e) and writes them to `path`; returns the episode lengths."""
    lengths = []
    with RolloutWriter(path, env, getattr(policy, "__name__", type(policy).__name__)) as w:
        for e in range(episodes):
            obs, _ = env.reset(seed=seed + e)
            w.begin(obs, seed=seed + e)
            steps = 0
            while True:
                action = policy(obs)
                obs, reward, terminated, truncated, info = env.step(action)
                steps += 1
                w.step(action, obs, reward, terminated, truncated, info)
                if terminated or truncated or (max_steps is not None and steps >= max_steps):
                    break
            w.end_episode()
            lengths.append(steps)
    return lengths


def record_vector(venv, policy, path, steps, seed=0):
    """Runs `policy(observations) -> (N, a) actions` on a VectorEnv (NEXT_STEP
    autoreset) for `steps` batched steps from reset(seed=seed) and writes every
    environment's episodes (in the order they end; unfinished ones at the end, by
    environment). Episode attribute seed: seed + i for an environment's first episode,
    -1 for the later ones (the stream went on). Returns the number of episodes."""
    mode = venv.metadata["autoreset_mode"]
    if getattr(mode, "name", mode) != "NEXT_STEP":
        raise ValueError(f"record_vector: needs autoreset_mode NEXT_STEP, got {mode}")
    with RolloutWriter(path, venv, getattr(policy, "__name__", type(policy).__name__)) as w:
        obs, _ = venv.reset(seed=seed)
        row = lambda o, i: {"x": o["x"][i], "location": o["location"][i]}  # noqa: E731
        for i in range(venv.num_envs):
            w.begin(row(obs, i), seed=seed + i, slot=i)
        for _ in range(steps):
            actions = np.asarray(policy(obs), np.float64)
            obs, rewards, terminated, truncated, infos = venv.step(actions)
            for i in range(venv.num_envs):
                if infos["autoreset"][i]:
                    w.begin(row(obs, i), slot=i)
                    continue
                info = {k: v[i] for k, v in infos.items() if not k.startswith("_") and k != "autoreset"}
                w.step(actions[i], row(obs, i), rewards[i], terminated[i], truncated[i], info, slot=i)
        return w.episodes + len(w._episodes)


def write_solve(path, scene, summary, trajectory, seed=None, backend=None, config=None):
    """solve()'s final execution (its trajectory) with the scene and the resolved settings."""
    settings = summary.get("settings") if isinstance(summary.get("settings"), dict) else None
    config = config or summary.get("config") or "default"
    backend = backend or summary.get("backend")
    seed = summary.get("seed") if seed is None else seed
    with _h5py().File(path, "w") as f:
        _write_header(f, scene, settings if settings is not None else scene.settings(config),
                      {"backend": backend, "config": config})
        g = f.create_group("solve")
        for k in ("t", "location", "x", "u"):
            g.create_dataset(k, data=np.asarray(trajectory[k]))
        g.attrs["seed"] = -1 if seed is None else int(seed)
        g.attrs["backend"] = str(backend)
        g.attrs["config"] = str(config)
        g.attrs["summary_json"] = json.dumps(summary, sort_keys=True)


def read(path):
    """The file as plain Python: {"attrs": {...; settings, env, summary parsed},
    "episodes": [{"observations": {"x", "location"}, "actions", "rewards",
    "terminations", "truncations", "infos": {...}, "seed", "length", "policy"}, ...],
    "solve": {...} or None}."""
    with _h5py().File(path, "r") as f:
        if f.attrs.get("format") != FORMAT:
            raise ValueError(f"{path}: not an anticipate rollout file (format {f.attrs.get('format')!r})")
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
        attrs["settings"] = json.loads(attrs["settings_json"])
        attrs["env"] = json.loads(attrs["env_json"])
        episodes = []
        for name in sorted(f.get("episodes", {})):
            g = f["episodes"][name]
            episodes.append({
                "observations": {"x": g["observations/x"][()], "location": g["observations/location"][()]},
                "actions": g["actions"][()], "rewards": g["rewards"][()],
                "terminations": g["terminations"][()], "truncations": g["truncations"][()],
                "infos": {k: g["infos"][k][()] for k in g["infos"]},
                "seed": int(g.attrs["seed"]), "length": int(g.attrs["length"]), "policy": str(g.attrs["policy"])})
        solve = None
        if "solve" in f:
            g = f["solve"]
            solve = {k: g[k][()] for k in ("t", "location", "x", "u")}
            solve.update(seed=int(g.attrs["seed"]), backend=str(g.attrs["backend"]), config=str(g.attrs["config"]),
                         summary=json.loads(g.attrs["summary_json"]))
        return {"attrs": attrs, "episodes": episodes, "solve": solve}
