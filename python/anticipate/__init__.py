"""Anticipate from Python: scenes, Gymnasium-shaped environments and the solver.

    import anticipate
    scene = anticipate.load_scene("paper_arm2dof")        # or a file, or "relocate2dof:test:3"
    env = anticipate.Env(scene, backend="bullet")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    summary, trajectory = anticipate.solve(scene, seed=1)

See docs/python.md.
"""
import json as _json

from . import _anticipate
from ._anticipate import Scene, backends, family_names, load_scene, load_scene_text, write_png
from ._anticipate import _plant_step_rate  # noqa: F401  (bench/python_throughput.py)
from .checker import check_env
from .env import Env, SubtaskEnv
from .vector import AutoresetMode, VectorEnv
from .registry import env_ids, make, make_vec
from . import dataset
from . import spaces

__all__ = ["Scene", "Env", "SubtaskEnv", "VectorEnv", "AutoresetMode", "make", "make_vec", "env_ids", "dataset", "load_scene", "load_scene_text", "family", "family_names", "solve", "backends", "check_env", "spaces",
           "write_png"]


def family(name, instance, split="train"):
    """Instance `instance` (>= 0) of task family `name` in split "train" or "test"
    (the scene NAME:SPLIT:K); family_names() lists the families."""
    if isinstance(instance, bool) or int(instance) != instance or instance < 0:
        raise ValueError(f"family: instance must be an integer >= 0, got {instance!r}")
    if split not in ("train", "test"):
        raise ValueError(f"family: split must be 'train' or 'test', got {split!r}")
    return _anticipate.family(name, int(instance), split)


def _setting_text(name, value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, str)):
        return repr(value) if isinstance(value, float) else str(value)
    raise ValueError(f"solve: setting {name!r} must be a bool, number or string, got {type(value).__name__}")


def solve(scene, seed=1, backend="bullet", set=None, config="default", trace=False, threads=1, progress=None):
    """Runs the hierarchical learner (as `anticipate solve`) and returns (summary,
    trajectory): summary.json as a dict, and the final execution as numpy arrays
    {"t": (N,), "location": (N,), "x": (N, n), "u": (N, m)}. With trace=True a third
    item, trace.jsonl's text. Releases the GIL while it runs. `set`: learner settings
    over the configuration, by path or flat name ({"trainer.trials": 20, "model_prior": False}); bad names or values
    raise ValueError. `threads`: learning trials of a batch run at once where the setting
    parallel_batches is on (as `solve --threads`; the result is the same for any number).
    `progress`: called after every trial and rollout with a dict (iteration, max_iterations,
    subtask, subtasks, edge, trials, steps, sim_seconds); an exception it raises stops the
    run and propagates. Ctrl-C raises KeyboardInterrupt within a control step (or one LP
    of the route check)."""
    if isinstance(scene, str):
        scene = load_scene(scene)
    if int(seed) != seed or seed < 0:
        raise ValueError(f"solve: seed must be an integer >= 0, got {seed!r}")
    if isinstance(threads, bool) or int(threads) != threads or not 1 <= threads <= 256:
        raise ValueError(f"solve: threads must be an integer in 1..256, got {threads!r}")
    overrides = [(str(k), _setting_text(k, v)) for k, v in (set or {}).items()]
    summary, trajectory, trace_text = _anticipate._solve(scene, int(seed), backend, config, overrides, int(threads),
                                                       progress)
    summary = _json.loads(summary)
    return (summary, trajectory, trace_text) if trace else (summary, trajectory)


def sweep(scenes=None, family=None, split="test", instances=50, backends=("bullet", "analytic"),
          configs=("default", "paper"), planners=("value_iteration", "random", "dirl"), set=None, grid=None,
          ablation=None, variant="", seeds=20, threads=1, quick=False, scaling=False, run=True):
    """Runs a sweep as `anticipate bench` does, from the same model (experiment/sweep.h):
    scenes (paths, shipped names, family instances) or family=NAME with `split` and
    `instances`, x backends x configs x planners x every combination of `grid`
    ({"rbf_centres": [5, 8]}) x the `ablation` modes (True: model-only, learning-only,
    both; or a list of model-only, model+refit, model+td, learning-only, both), seeds
    1..N each, `set` ({"trials": 20}) on every run. `scaling`: the scaling groups too
    (off by default, unlike the CLI). Returns a dict: "groups" (each group's label and
    run specs, in sweep order) and, with run=True, "records" (one per run, as in
    runs.jsonl), "rows" (the bench table), "ablation" (its table's rows) and, for a
    family, "families". The same spec gives the same specs and trace hashes as the CLI.
    Bad options raise ValueError; Ctrl-C raises KeyboardInterrupt within a control step."""
    spec = {"backends": list(backends), "configs": list(configs), "planners": list(planners), "seeds": int(seeds),
            "threads": int(threads), "quick": bool(quick), "scaling": bool(scaling),
            "thread_scaling": bool(scaling), "variant": str(variant)}
    if family is not None:
        spec["family"] = {"name": str(family), "split": str(split), "instances": int(instances)}
    if scenes is not None:
        spec["scenes"] = [str(s) for s in ([scenes] if isinstance(scenes, str) else scenes)]
    if set:
        spec["set"] = [[str(k), _setting_text(k, v)] for k, v in dict(set).items()]
    if grid:
        spec["grid"] = [[str(k), ",".join(_setting_text(k, v) for v in (vs if isinstance(vs, (list, tuple)) else [vs]))]
                        for k, vs in dict(grid).items()]
    if ablation:
        spec["ablation"] = True if ablation is True else [str(m) for m in ablation]
    return _json.loads(_anticipate._sweep(_json.dumps(spec), bool(run)))
