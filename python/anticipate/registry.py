"""Environments by id (docs/python.md, "Vector environments and datasets").

    env = anticipate.make("paper_arm2dof", backend="analytic")
    env = anticipate.make("relocate2dof:test:3")               # a family instance
    venv = anticipate.make_vec("carriage1dof:train:0", 8, threads=2)

An id is a shipped scene's name (env_ids() lists them) or a family instance
FAMILY:SPLIT:K (SPLIT train or test, K >= 0; family_names() lists the families).
Keyword arguments go to Env (or VectorEnv); "location" makes the subtask variant.
"""
from . import _anticipate
from .env import Env
from .vector import VectorEnv

# The scenes compiled into the library (scenes/*.yaml; a test checks the list).
SHIPPED_SCENES = ("paper_arm2dof", "paper_arm1dof", "two_balls2dof", "arm3dof", "tilted1dof")


def env_ids():
    """The shipped scenes' ids and one pattern per family ("relocate2dof:{train,test}:K")."""
    return list(SHIPPED_SCENES) + [f"{f}:{{train,test}}:K" for f in _anticipate.family_names()]


def scene_of_id(env_id):
    """The compiled scene of an id; ValueError naming the known ids otherwise."""
    if not isinstance(env_id, str):
        raise TypeError(f"make: the id must be a string, got {type(env_id).__name__}")
    if env_id in SHIPPED_SCENES:
        return _anticipate.load_scene(env_id)
    parts = env_id.split(":")
    if len(parts) == 3:
        family, split, k = parts
        if family not in _anticipate.family_names():
            raise ValueError(f"make: unknown family {family!r} in {env_id!r} (families: {_anticipate.family_names()})")
        if split not in ("train", "test"):
            raise ValueError(f"make: split must be train or test in {env_id!r}, got {split!r}")
        if not k.isdigit():
            raise ValueError(f"make: instance must be an integer >= 0 in {env_id!r}, got {k!r}")
        return _anticipate.family(family, int(k), split)
    raise ValueError(f"make: unknown id {env_id!r}; ids are a shipped scene ({', '.join(SHIPPED_SCENES)}) or "
                     f"FAMILY:SPLIT:K with FAMILY one of {_anticipate.family_names()} (scene files: use Env(path))")


def make(env_id, backend="bullet", **kwargs):
    """Env(scene_of_id(env_id), backend, **kwargs); env.spec_id keeps the id."""
    env = Env(scene_of_id(env_id), backend=backend, **kwargs)
    env.spec_id = env_id
    return env


def make_vec(env_id, num_envs, backend="bullet", **kwargs):
    """VectorEnv(scene_of_id(env_id), num_envs, backend, **kwargs)."""
    venv = VectorEnv(scene_of_id(env_id), num_envs, backend=backend, **kwargs)
    venv.spec_id = env_id
    return venv
