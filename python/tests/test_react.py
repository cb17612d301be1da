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


def test_a_controller_step_returns_the_dampers_per_point_and_per_link():
    c = varm.Controller(CROSSING)
    q = np.array(c.start, dtype=float)
    qd = np.zeros_like(q)
    m = len(q)
    damped_links = 0
    for k in range(400):
        c.place_obstacles(k / c.rate)
        cmd = c.step(q, qd, k / c.rate)
        n = len(cmd["distance"])
        assert n >= 1 and len(cmd["approach"]) == n and len(cmd["bound"]) == n
        for key in ("link_distance", "link_approach", "link_bound"):
            assert len(cmd[key]) == m
        assert 0 <= cmd["active"] <= n and cmd["link_active"] >= 0 and cmd["self_active"] >= 0
        assert cmd["self_active"] == 0 or np.isfinite(cmd["self_distance"])
        assert isinstance(cmd["damper_met"], bool) and isinstance(cmd["planner"], str)
        assert cmd["damper_solves"] >= 1 and cmd["link_pairs"] >= 0
        assert cmd["reweights"] >= 0 and cmd["halvings"] >= 0 and cmd["frozen"] >= 0
        # A link with no obstacle near has infinite distance and bound, and no approach.
        far = np.isinf(cmd["link_distance"])
        assert np.all(np.isinf(cmd["link_bound"][far])) and np.all(cmd["link_approach"][far] == 0)
        # Where the damper is met, every finite bound holds (up to rounding).
        if cmd["damper_met"]:
            near = ~far
            assert np.all(cmd["link_approach"][near] <= cmd["link_bound"][near] + 1e-6)
            finite = np.isfinite(cmd["bound"])
            assert np.all(cmd["approach"][finite] <= cmd["bound"][finite] + 1e-6)
        damped_links += cmd["link_active"]
        assert cmd["damped"] == (cmd["active"] + cmd["link_active"] + cmd["self_active"] > 0)
        q = q + cmd["dq"]
        qd = cmd["qd"]
    assert np.any(np.isfinite(cmd["link_distance"])) or damped_links > 0
