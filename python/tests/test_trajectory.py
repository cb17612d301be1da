"""varm.plan(..., trajectory=...): the timed path with numpy arrays, the same numbers as
`varm plan ... --trajectory OUT.json`, within the limits; bad options raise InputError."""
import json
import math

import numpy as np
import pytest

import varm
from support import ROOT, run_cli

VELOCITY = [1.0, 1.5, 2.0, 2.0, 2.0]
ACCELERATION = [3.0, 4.0, 5.0, 6.0, 6.0]


def fig6a_with_limits(tmp_path, extra=""):
    path = tmp_path / "fig6a_limits.yaml"
    path.write_text((ROOT / "scenarios" / "fig6a.yaml").read_text() +
                    f"limits: {{velocity: {VELOCITY}, acceleration: {ACCELERATION}}}\n" + extra)
    return path


def test_trajectory_equals_the_command_line(tmp_path):
    scenario = fig6a_with_limits(tmp_path, "trajectory: {rate: 250}\n")
    out = tmp_path / "t.json"
    code, _, err = run_cli("plan", scenario, "--planner", "local", "--trajectory", out, "--json", tmp_path / "p.json")
    assert code == 0, err
    expected = json.loads(out.read_text())
    got = varm.plan(scenario, planner="local", trajectory=True)["trajectory"]
    for key in ("t", "waypoint_times"):
        assert isinstance(got[key], np.ndarray) and got[key].dtype == np.float64
        assert np.array_equal(got[key], np.array(expected[key]))
    for key in ("q", "qd", "qdd"):
        assert got[key].shape == (len(expected["t"]), 5)
        assert np.array_equal(got[key], np.array(expected[key]))
    assert got["duration"] == expected["duration"] == got["t"][-1]
    assert got["rate"] == 250 and got["status"] == "ok"
    assert got["joints"] == ["joint1", "joint2", "joint3", "joint4", "joint5"]


def test_trajectory_options_replace_the_scenarios(tmp_path):
    scenario = fig6a_with_limits(tmp_path, "trajectory: {rate: 250}\n")
    out = tmp_path / "t.json"
    # The same as a scenario whose trajectory: block says so.
    other = fig6a_with_limits(tmp_path, "trajectory: {rate: 100, method: trapezoid}\n")
    code, _, err = run_cli("plan", other, "--planner", "local", "--trajectory", out)
    assert code == 0, err
    expected = json.loads(out.read_text())
    got = varm.plan(scenario, planner="local", trajectory={"rate": 100, "method": "trapezoid"})["trajectory"]
    assert got["method"] == "trapezoid" and got["rate"] == 100
    assert np.array_equal(got["q"], np.array(expected["q"]))
    # Every sample within the limits (scaled), no NaN.
    scaled = varm.plan(scenario, planner="local", trajectory={"max_velocity_scaling_factor": 0.5})["trajectory"]
    assert np.all(np.isfinite(scaled["q"])) and np.all(np.isfinite(scaled["qdd"]))
    assert np.all(np.abs(scaled["qd"]) <= 0.5 * np.array(VELOCITY) * (1 + 1e-9))
    assert np.all(np.abs(scaled["qdd"]) <= np.array(ACCELERATION) * (1 + 1e-9))


def test_no_trajectory_without_the_option():
    result = varm.plan(ROOT / "scenarios" / "fig6a.yaml", planner="local")
    assert "trajectory" not in result


def test_bad_trajectory_input_raises_input_error(tmp_path):
    with pytest.raises(varm.InputError, match=r"^limits\.velocity: expected a velocity limit for every joint"):
        varm.plan(ROOT / "scenarios" / "fig6a.yaml", planner="local", trajectory=True)
    scenario = fig6a_with_limits(tmp_path)
    with pytest.raises(varm.InputError, match=r"^trajectory\.rate \(line 1\): expected a number of samples per second > 0, found 0"):
        varm.plan(scenario, planner="local", trajectory={"rate": 0})
    with pytest.raises(varm.InputError, match=r"^trajectory\.rate \(line 1\): expected a finite number"):
        varm.plan(scenario, planner="local", trajectory={"rate": math.nan})
    with pytest.raises(varm.InputError, match=r"trajectory\.speed \(line 1\): expected one of the keys"):
        varm.plan(scenario, planner="local", trajectory={"speed": 1})
    with pytest.raises(TypeError):
        varm.plan(scenario, planner="local", trajectory=5)
