"""varm.load_moveit: a MoveIt problem (PlanningScene + MotionPlanRequest YAML) as the scenario dict."""
import pytest

import varm
from support import ROOT

MOVEIT = ROOT / "tests" / "data" / "moveit"


def test_load_moveit_gives_the_scenario_document():
    doc = varm.load_moveit(MOVEIT / "scene_all.yaml", MOVEIT / "request_joints.yaml", arm=MOVEIT / "arm.yaml")
    assert doc["arm"]["group"] == "panda_arm"
    assert doc["start"] == [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
    assert doc["goal"]["joints"] == [0.5, -0.5, 0.1, -2.0, 0.2, 1.8, 0.6]
    assert doc["goal"]["tolerance"] == 0.0005
    kinds = [next(iter(o)) for o in doc["obstacles"]]
    assert kinds == ["box", "sphere", "cylinder", "cone", "mesh"]
    assert doc["arm"]["attached"][0]["name"] == "held_box"
    assert doc["arm"]["ignore_link_pairs"] == [["panda_link5", "panda_link7"]]
    assert doc["arm"]["joint_values"] == {"panda_finger_joint1": 0.03}
    # The arm's paths resolve against ARM.yaml: absolute.
    assert doc["arm"]["urdf"].startswith("/")


def test_load_moveit_takes_the_arm_section_as_a_dict():
    arm = {"urdf": str(ROOT / "robots" / "panda.urdf"), "srdf": str(MOVEIT / "panda_moveit.srdf"),
           "group": "panda_arm", "tip_link": "panda_hand_tcp"}
    doc = varm.load_moveit(MOVEIT / "scene_all.yaml", MOVEIT / "request_pose.yaml", arm=arm)
    assert len(doc["goals"]) == 2
    assert len(doc["goals"][0]["quaternion"]) == 4


def test_load_moveit_errors_name_the_file_role_and_field(tmp_path):
    bad = tmp_path / "scene.yaml"
    bad.write_text("world:\n  collision_objects:\n    - primitives: [{type: 7, dimensions: [1]}]\n"
                   "      primitive_poses: [{}]\n")
    with pytest.raises(varm.InputError, match=r"^moveit\.scene: world\.collision_objects\[1\]\.primitives\[1\]\.type"):
        varm.load_moveit(bad, MOVEIT / "request_joints.yaml", arm=MOVEIT / "arm.yaml")
