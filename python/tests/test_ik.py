"""varm.ik gives the command line's answers (time_ms aside): a dict for `target:`, a list for `targets:`."""
import json

import numpy as np
import pytest

import varm
from support import ROOT, assert_identical, run_cli, without_time

EXAMPLES = [ROOT / "examples" / "ik_panda.yaml", ROOT / "examples" / "ik_planar.yaml"]
PLANAR = {
    "arm": {"planar": {"links": {"count": 3, "length": 0.4}}, "limits": [[-2, 2], [-2, 2], [-2, 2]]},
    "targets": [[0.5, 0.3], [2.0, 0.0]],
    # Counts, not the clock, end the unreachable target's restarts: the same answer on any machine.
    "time_limit": 3600,
    "max_restarts": 50,
}


def cli_lines(path):
    code, out, err = run_cli("ik", path)
    assert code in (0, 1), err
    return code, [varm._arrays(json.loads(line)) for line in out.splitlines()]


@pytest.mark.parametrize("request_file", EXAMPLES, ids=[p.name for p in EXAMPLES])
def test_ik_equals_the_command_line(request_file):
    code, expected = cli_lines(request_file)
    assert code == 0
    got = varm.ik(request_file)
    if "targets:" in request_file.read_text():
        assert isinstance(got, list) and len(got) == len(expected)
    else:
        assert isinstance(got, dict) and len(expected) == 1
        got = [got]
    for g, e in zip(got, expected):
        assert g["status"] == "solved"
        assert isinstance(g["time_ms"], float)
        assert_identical(without_time(g), without_time(e))


def test_dict_input_and_an_unreachable_target(tmp_path):
    path = tmp_path / "request.json"
    path.write_text(json.dumps(PLANAR))
    code, expected = cli_lines(path)
    assert code == 1  # the second target is beyond the 1.2 m arm
    got = varm.ik(PLANAR)
    assert [g["status"] for g in got] == ["solved", "not_solved"]
    assert got[0]["orientation_error"] is None
    for g, e in zip(got, expected):
        assert g["q"].dtype == np.float64 and g["q"].shape == (3,)
        assert np.all(np.abs(g["q"]) <= 2.0)  # within the limits
        assert g["status"] == e["status"]
    # Both bit for bit (the unreachable one ends by its restarts, not by the clock).
    for g, e in zip(got, expected):
        assert_identical(without_time(g), without_time(e))
    assert got[1]["position_error"] > 0.7


def test_bad_input_raises_input_error_naming_the_field():
    bad = dict(PLANAR, targets=[[0.5, 0.3, 0.1]])
    with pytest.raises(varm.InputError) as e:
        varm.ik(bad)
    assert e.value.field == "targets[1]"
    with pytest.raises(varm.InputError) as e:
        varm.ik(dict(PLANAR, tolerance=-1))
    assert e.value.field == "tolerance"


def test_obstacles_make_the_answers_collision_free(tmp_path):
    # The Panda, fingers open, reaching level under a shelf board above a table
    # (tests/io/run/test_ik_request.cpp has the independent check of the same answers).
    level = [0, 1.5707963267948966, 0]
    request = {
        "arm": {"urdf": str(ROOT / "robots" / "panda.urdf"), "tip_link": "panda_hand_tcp",
                "srdf": str(ROOT / "robots" / "panda.srdf"), "joint_values": {"panda_finger_joint1": 0.04}},
        "targets": [{"position": [0.45, 0.15, 0.3], "rpy": level}, {"position": [0.55, -0.15, 0.3], "rpy": level},
                    {"position": [0.55, 0.15, 0.3], "rpy": level}],
        "time_limit": 3600,
        "max_restarts": 60,
        "random_seed": 3,
        "obstacles": [{"ground": {"z": 0}}, {"box": {"center": [0.6, 0, 0.1], "size": [0.6, 0.8, 0.2]}},
                      {"box": {"center": [0.6, 0, 0.43], "size": [0.6, 0.8, 0.02]}}],
    }
    path = tmp_path / "request.json"
    path.write_text(json.dumps(request))
    code, expected = cli_lines(path)
    assert code == 1
    with pytest.warns(varm.VarmWarning, match="panda_link0"):
        got = varm.ik(request)
    assert [g["status"] for g in got] == ["solved", "solved", "not_solved"]
    assert got[1]["collided"] >= 1  # its first solutions met the board
    assert got[2]["reason"].startswith("collides")
    assert got[2]["clearance"] is None and got[0]["clearance"] > 0.004
    for g, e in zip(got, expected):
        assert_identical(without_time(g), without_time(e))
