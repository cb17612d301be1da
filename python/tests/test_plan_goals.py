"""varm.plan with every goal kind given as a dict (a joint goal, a pose goal, `goals:`), and with
MoveIt problems: `moveit: {scene, request}` in the dict, and varm.load_moveit's dict."""
import math

import numpy as np
import pytest

import varm
from support import ROOT

PANDA = {"urdf": str(ROOT / "robots" / "panda.urdf"), "tip_link": "panda_hand_tcp",
         "srdf": str(ROOT / "robots" / "panda.srdf")}
READY = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
JOINT_GOAL = [-0.64, -0.0725, 0.2515, -1.9637, 0.0195, 1.8936, 0.39]
# The table and the box of scenarios/panda_table_box.yaml.
TABLE = [{"ground": {"z": 0}},
         {"box": {"center": [0.5, 0.0, 0.1], "size": [0.6, 0.8, 0.2]}},
         {"box": {"center": [0.5, 0.0, 0.25], "size": [0.08, 0.08, 0.1]}}]
# The Panda's URDF puts collision geometry on its base, which the model leaves out (and says so).
pytestmark = pytest.mark.filterwarnings("ignore::varm.VarmWarning")
BOX = ROOT / "scenarios" / "moveit" / "box"


def panda(**goal):
    return {"arm": dict(PANDA), "points": [{"joint": 4}, {"link": 4, "at": 0.5}, {"joint": 6}, {"link": 7, "at": 0.5}],
            "task": ["x", "y", "z"], "start": READY, "obstacles": TABLE, **goal}


@pytest.mark.parametrize("planner", ["local", "hybrid", "global"])
def test_a_joint_goal(planner):
    r = varm.plan(panda(goal={"joints": JOINT_GOAL, "tolerance": 0.001}), planner=planner, time_limit=10)
    assert r["reached"], r["status"]
    assert r["goal_met"] and r["goal_index"] == 0
    assert r["goal"]["kind"] == "joints"
    assert r["joint_error"] <= 0.001
    assert np.max(np.abs(r["path"][-1] - np.array(JOINT_GOAL))) <= 0.001
    np.testing.assert_allclose(r["path"][0], READY)
    # At the goal configuration the tool frame's orientation is the goal's, within the joints' tolerance.
    assert math.isfinite(r["orientation_error"]) and r["orientation_error"] <= 7 * 0.001


@pytest.mark.parametrize("planner", ["local", "hybrid", "global"])
def test_a_pose_goal(planner):
    goal = {"position": [0.5, 0.2, 0.4], "rpy": [math.pi, 0, 0]}
    r = varm.plan(panda(goal=goal), planner=planner, time_limit=10)
    assert r["reached"], r["status"]
    assert r["goal_met"] and r["goal_index"] == 0
    assert r["goal"]["kind"] == "pose"
    # The defaults: 1 mm, 0.01 rad.
    assert r["goal"]["position_tolerance"] == 0.001 and r["goal"]["orientation_tolerance"] == 0.01
    assert r["end_error"] <= 0.001
    assert r["orientation_error"] <= 0.01
    assert r["joint_error"] is None or math.isnan(r["joint_error"])
    # The end point written is the goal's position.
    assert np.linalg.norm(r["end_point"][-1] - np.array(goal["position"])) <= 0.001


def test_goals_reach_one_and_name_it():
    # The first target lies beyond the Panda's reach (about 0.86 m): only the second can be met.
    goals = [[1.5, 0.0, 0.5], {"position": [0.5, 0.2, 0.4], "quaternion": [0, 1, 0, 0]}]
    r = varm.plan(panda(goals=goals), planner="hybrid", time_limit=10)
    assert isinstance(r["goal"], list) and len(r["goal"]) == 2
    assert r["goal"][0]["kind"] == "point" and r["goal"][1]["kind"] == "pose"
    assert r["reached"], r["status"]
    assert r["goal_met"] and r["goal_index"] == 1
    assert r["end_error"] <= 0.001 and r["orientation_error"] <= 0.01


def test_goals_of_the_same_kinds_in_either_order():
    pose = {"position": [0.5, 0.2, 0.4], "rpy": [math.pi, 0, 0]}
    joints = {"joints": JOINT_GOAL}
    for goals in ([pose, joints], [joints, pose]):
        r = varm.plan(panda(goals=goals), planner="global", time_limit=10)
        assert r["reached"], r["status"]
        i = r["goal_index"]
        assert i in (0, 1) and r["goal_met"]
        if "joints" in goals[i]:
            assert r["joint_error"] <= 0.001
        else:
            assert r["end_error"] <= 0.001 and r["orientation_error"] <= 0.01


def test_bad_goals_name_the_field():
    with pytest.raises(varm.InputError, match=r"^goals \(line \d+\): expected a list of at least 1"):
        varm.plan(panda(goals=[]))
    with pytest.raises(varm.InputError, match=r"^goal\.joints\[3\] \(line \d+\): expected a value within joint 3's limits"):
        varm.plan(panda(goal={"joints": [0, 0, 3, -1, 0, 1, 0]}))
    with pytest.raises(varm.InputError, match=r"^goal\.quaternion \(line \d+\): expected a unit quaternion"):
        varm.plan(panda(goal={"position": [0.5, 0.2, 0.4], "quaternion": [0, 0, 0, 0]}))


def test_a_moveit_problem_in_the_dict_and_load_moveit_give_the_same_path():
    scene, request = BOX / "scene0001.yaml", BOX / "request0001.yaml"
    arm = {"urdf": str(ROOT / "robots" / "panda.urdf"), "srdf": str(ROOT / "robots" / "panda.srdf"),
           "group": "panda_arm"}
    given = varm.plan({"arm": arm, "moveit": {"scene": str(scene), "request": str(request)}},
                      planner="hybrid", time_limit=10)
    doc = varm.load_moveit(scene, request, arm=ROOT / "robots" / "panda_moveit.yaml")
    assert doc["goal"]["joints"] == [0.777986, -0.410479, -0.525519, -2.452437, -0.314678, 2.026671, -1.35907]
    loaded = varm.plan(doc, planner="hybrid", time_limit=10)
    assert given["reached"], given["status"]
    assert given["goal_met"] and given["joint_error"] <= 0.001
    np.testing.assert_array_equal(given["path"], loaded["path"])
    assert given["status"] == loaded["status"]
    # The start is the request's start state.
    np.testing.assert_allclose(given["path"][0], doc["start"])
    # And the same from the scenario file of the repository.
    from_file = varm.plan(ROOT / "scenarios" / "moveit_problem.yaml", planner="hybrid", time_limit=10)
    np.testing.assert_array_equal(from_file["path"], given["path"])
