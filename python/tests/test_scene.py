import numpy as np
import pytest

import anticipate
from conftest import SOURCE_DIR


def test_automaton_as_numpy(arm2dof):
    s = arm2dof
    n, m = len(s.variables), len(s.inputs)
    assert (n, m) == (4, 2)
    assert [v["name"] for v in s.variables][0] == "l"
    assert len(s.locations) == 4 and len(s.transitions) == 8
    for z in s.locations:
        assert z["A"].shape == (n, n) and z["B"].shape == (n, m) and z["c"].shape == (n,)
        assert z["A"].dtype == np.float64
        inv = z["invariant"]
        assert inv["lo"].shape == (n,) and np.all(inv["lo"] <= inv["hi"])
    # z1 moves the radius with the first input: xdot_l = u_1.
    assert s.locations[0]["B"][0, 0] != 0
    t = s.transitions[0]
    assert t["label"] == "12" and (t["from"], t["to"]) == (0, 1)
    assert t["guard"]["constraints"], "the grasp guard has the gripper-at-ball constraints"
    assert t["reset"]["map"].shape == (n, n)
    assert ("attach", "ball") in [tuple(a) for a in t["reset"]["actions"]]
    task = s.task
    assert task["initial_location"] == 0 and task["final_location"] == 3
    np.testing.assert_array_equal(task["initial_state"], [0.5, 0.0, 1.1, 0.0])


def test_subgoal_automaton(arm2dof):
    sga = arm2dof.sga
    names = [st["name"] for st in sga["states"]]
    assert names[0] == "s0" and names[-1] == "sF" and len(names) == 10
    assert sga["states"][0]["kind"] == "start" and sga["states"][-1]["kind"] == "final"
    for e in sga["edges"]:
        assert 0 <= e["from"] < len(names) and 0 <= e["to"] < len(names)
    assert {"from": 0, "to": names.index("s12"), "location": 0, "transition": 0} in sga["edges"]


def test_embedded_name_and_text_round_trip(arm2dof):
    by_name = anticipate.load_scene("paper_arm2dof")
    assert by_name.name == arm2dof.name
    again = anticipate.load_scene_text(arm2dof.yaml(), "copy")
    for a, b in zip(again.locations, arm2dof.locations):
        np.testing.assert_array_equal(a["A"], b["A"])
        np.testing.assert_array_equal(a["invariant"]["hi"], b["invariant"]["hi"])
    assert arm2dof.settings()["td"]["nu"] == arm2dof.settings("default")["td"]["nu"]
    assert set(arm2dof.config_names) >= {"default", "paper"}


def test_family_instance():
    s = anticipate.family("relocate2dof", 3, "test")
    assert s.path == "relocate2dof:test:3"
    assert len(s.locations) == 4
    train = anticipate.family("relocate2dof", 3)
    assert train.path == "relocate2dof:train:3"
    assert not np.array_equal(s.task["final_set"]["lo"], train.task["final_set"]["lo"])


def test_bad_references_name_the_problem(tmp_path):
    with pytest.raises(ValueError, match="nosuchfamily"):
        anticipate.family("nosuchfamily", 0)
    with pytest.raises(ValueError, match="split"):
        anticipate.family("relocate2dof", 0, "validation")
    with pytest.raises(ValueError, match="instance"):
        anticipate.family("relocate2dof", -1)
    bad = tmp_path / "bad.yaml"
    bad.write_text((SOURCE_DIR / "scenes" / "paper_arm1dof.yaml").read_text().replace("max: ", "max: -", 1))
    with pytest.raises(RuntimeError, match="bad.yaml"):
        anticipate.load_scene(str(bad))
    with pytest.raises(RuntimeError, match="nothere.yaml"):
        anticipate.load_scene(str(tmp_path / "nothere.yaml"))
