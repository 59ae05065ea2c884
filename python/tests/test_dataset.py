"""Ids (anticipate.make) and HDF5 rollouts (issue 23 item 3)."""
import json

import numpy as np
import pytest

import anticipate
from conftest import SOURCE_DIR

h5py = pytest.importorskip("h5py")


def test_make_shipped_scenes_and_family_instances():
    shipped = sorted(p.stem for p in (SOURCE_DIR / "scenes").glob("*.yaml"))
    assert sorted(anticipate.registry.SHIPPED_SCENES) == shipped
    for name in shipped:
        env = anticipate.make(name, backend="analytic")
        assert env.scene.name == name and env.spec_id == name
    env = anticipate.make("relocate2dof:test:3", backend="analytic")
    assert env.scene.path == "relocate2dof:test:3"
    assert env.scene.yaml() == anticipate.family("relocate2dof", 3, "test").yaml()
    sub = anticipate.make("paper_arm2dof", backend="analytic", location=0)
    assert sub.action_space.shape == (2,)
    venv = anticipate.make_vec("carriage1dof:train:0", 3, backend="analytic", threads=2)
    assert venv.num_envs == 3 and venv.reset(seed=1)[0]["x"].shape[0] == 3
    assert "relocate2dof:{train,test}:K" in anticipate.env_ids()


@pytest.mark.parametrize("bad, match", [("nosuch", "unknown id"), ("nosuch:test:1", "unknown family"),
                                        ("relocate2dof:dev:1", "split"), ("relocate2dof:test:x", "instance")])
def test_make_bad_ids(bad, match):
    with pytest.raises(ValueError, match=match):
        anticipate.make(bad)


def test_record_and_read_any_policy(tmp_path):
    env = anticipate.make("paper_arm2dof", backend="analytic")
    push = lambda obs: np.array([1.0, 1.0, 0.0])  # noqa: E731 - leaves the invariant at step 85
    path = tmp_path / "push.h5"
    lengths = anticipate.dataset.record(env, push, path, episodes=2, seed=5)
    assert lengths == [85, 85]
    data = anticipate.dataset.read(path)
    attrs = data["attrs"]
    assert attrs["format"] == "anticipate-rollouts" and attrs["version"] == 1
    assert anticipate.load_scene_text(attrs["scene_yaml"]).yaml() == env.scene.yaml()
    assert attrs["settings"] == env.scene.settings("default")
    assert attrs["env"]["backend"] == "analytic" and attrs["env"]["id"] == "paper_arm2dof"
    assert len(data["episodes"]) == 2
    e = data["episodes"][0]
    assert e["seed"] == 5 and e["length"] == 85 and e["policy"] == "<lambda>"
    assert e["observations"]["x"].shape == (86, 4) and e["observations"]["location"].shape == (86,)
    assert e["actions"].shape == (85, 3) and e["rewards"].shape == (85,)
    assert e["terminations"].tolist() == [False] * 84 + [True] and not e["truncations"].any()
    assert e["infos"]["left_invariant"][-1] and e["infos"]["time"].shape == (85,)
    # The file replays: same seed, same actions, same observations and rewards.
    obs, _ = env.reset(seed=5)
    assert np.array_equal(obs["x"], e["observations"]["x"][0])
    for k, a in enumerate(e["actions"]):
        obs, r, _, _, _ = env.step(a)
        assert np.array_equal(obs["x"], e["observations"]["x"][k + 1]) and r == e["rewards"][k]


def test_writer_step_by_step_and_unfinished_episode(tmp_path):
    env = anticipate.make("paper_arm1dof", backend="analytic")
    path = tmp_path / "manual.h5"
    with anticipate.dataset.RolloutWriter(path, env, policy="zeros") as w:
        obs, _ = env.reset(seed=2)
        w.begin(obs, seed=2)
        for _ in range(10):
            a = np.zeros(env.action_space.shape)
            obs, r, te, tr, info = env.step(a)
            w.step(a, obs, r, te, tr, info)
    (e,) = anticipate.dataset.read(path)["episodes"]
    assert e["length"] == 10 and e["policy"] == "zeros" and not e["terminations"].any()
    with pytest.raises(ValueError, match="not an anticipate rollout file"):
        with h5py.File(tmp_path / "other.h5", "w") as f:
            f.attrs["format"] = "x"
        anticipate.dataset.read(tmp_path / "other.h5")


def test_solve_final_execution(tmp_path):
    summary, trajectory = anticipate.solve("paper_arm1dof", seed=1, backend="analytic")
    path = tmp_path / "solve.h5"
    anticipate.dataset.write_solve(path, anticipate.load_scene("paper_arm1dof"), summary, trajectory)
    data = anticipate.dataset.read(path)
    s = data["solve"]
    for k in ("t", "location", "x", "u"):
        assert np.array_equal(s[k], trajectory[k])
    assert s["summary"]["trace_hash"] == summary["trace_hash"] and s["seed"] == 1 and s["backend"] == "analytic"
    assert data["attrs"]["settings"] == summary["settings"]
    assert json.loads(json.dumps(data["attrs"]["env"]))["config"] == "default"
    assert data["episodes"] == []


def test_record_vector_matches_single_envs(tmp_path):
    venv = anticipate.make_vec("paper_arm2dof", 2, backend="analytic", threads=2)
    push = lambda obs: np.tile([1.0, 1.0, 0.0], (obs["x"].shape[0], 1))  # noqa: E731
    path = tmp_path / "vec.h5"
    count = anticipate.dataset.record_vector(venv, push, path, steps=200, seed=3)
    data = anticipate.dataset.read(path)
    # 85 steps to leave, one autoreset step, 85 again: two ended episodes per env, then a partial one.
    assert count == len(data["episodes"]) == 6
    ended = [e for e in data["episodes"] if e["terminations"].any()]
    assert [e["length"] for e in ended] == [85] * 4
    assert sorted(e["seed"] for e in ended) == [-1, -1, 3, 4]
    single = anticipate.dataset.read(_one(tmp_path, seed=3))["episodes"][0]
    first = next(e for e in ended if e["seed"] == 3)
    assert np.array_equal(first["observations"]["x"], single["observations"]["x"])
    assert np.array_equal(first["rewards"], single["rewards"])
    assert data["attrs"]["env"]["id"] == "paper_arm2dof"


def _one(tmp_path, seed):
    env = anticipate.make("paper_arm2dof", backend="analytic")
    path = tmp_path / "one.h5"
    anticipate.dataset.record(env, lambda obs: np.array([1.0, 1.0, 0.0]), path, episodes=1, seed=seed)
    return path
