"""varm.react and varm.Controller: the reactive controller from Python, as `varm react` runs it."""
import json
import os
import subprocess

import numpy as np
import pytest

import varm

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CROSSING = os.path.join(ROOT, "scenarios", "panda_react_crossing.yaml")
VARM = os.environ.get("VARM_EXECUTABLE", os.path.join(ROOT, "build", "varm"))


def test_react_is_the_command_lines_json():
    result = varm.react(CROSSING)
    assert result["reached"] == (result["status"] == "goal reached")
    if os.path.exists(VARM):
        out = subprocess.run([VARM, "react", CROSSING, "--json", "-"], capture_output=True, text=True)
        cli = json.loads(out.stdout)
        assert cli["status"] == result["status"]
        assert cli["min_clearance"] == pytest.approx(float(result["min_clearance"]))


def test_react_without_the_damper_comes_closer():
    with_damper = varm.react(CROSSING)
    without = varm.react(CROSSING, damper=False)
    assert float(without["min_clearance"]) < float(with_damper["min_clearance"])


def test_a_controller_step_moves_toward_the_goal_within_the_velocity_limits():
    c = varm.Controller(CROSSING)
    q = np.array(c.start, dtype=float)
    qd = np.zeros_like(q)
    first = None
    for k in range(200):
        c.place_obstacles(k / c.rate)
        cmd = c.step(q, qd, k / c.rate)
        assert np.all(np.abs(cmd["qd"]) <= c.velocity_limits * (1 + 1e-9))
        np.testing.assert_allclose(cmd["dq"], cmd["qd"] / c.rate, rtol=1e-12, atol=1e-15)
        if first is None:
            first = cmd["goal_distance"]
        q = q + cmd["dq"]
        qd = cmd["qd"]
    assert cmd["goal_distance"] < first


def test_bad_input_names_the_field():
    c = varm.Controller(CROSSING)
    with pytest.raises(varm.InputError, match="q"):
        c.step(np.zeros(3), np.zeros(3), 0.0)
    with pytest.raises(varm.InputError, match="obstacle"):
        c.set_obstacle_pose(99, [0, 0, 0])
    with pytest.raises(TypeError):
        c.set_goal()
