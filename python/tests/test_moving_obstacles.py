"""Moving obstacles in a scenario dict: `velocity:` and `path:` load through the C++ reader, a bad path
raises InputError naming the field, and plan warns that it takes the obstacles at t = 0."""
import numpy as np
import pytest

import varm


def planar(obstacles):
    return {
        "arm": {"planar": {"links": {"count": 2, "length": 0.4, "mass": 1}}},
        "start": [0.1, 0.2],
        "goal": [0.5, 0.2],
        "obstacles": obstacles,
    }


def test_a_moving_circle_and_polygon_load():
    s = varm.load_scenario(planar([
        {"circle": {"center": [0.6, 0.6], "radius": 0.1, "velocity": [0.2, -0.1]}},
        {"polygon": [[-0.8, 0.5], [-0.6, 0.5], [-0.6, 0.7]], "path": [[0, -0.5, 0.6], [1, -0.5, 0.8]]},
        {"segment": [[-0.5, -0.8], [-0.2, -0.8]]},
    ]))
    kinds = [m["kind"] for m in s.motions]
    assert kinds == ["velocity", "path", "still"]
    np.testing.assert_allclose(s.motions[0]["velocity"], [0.2, -0.1, 0.0])
    assert s.motions[1]["times"] == [0.0, 1.0]
    np.testing.assert_allclose(s.motions[1]["positions"], [[-0.5, 0.6, 0.0], [-0.5, 0.8, 0.0]])


def test_a_moving_sphere_loads_on_a_spatial_arm():
    s = varm.load_scenario({
        "arm": {"urdf": str(varm_root() / "robots" / "panda.urdf"), "base_link": "panda_link0",
                "tip_link": "panda_hand_tcp", "link_radius": 0.04, "ignore_self_pairs": [[2, 4]]},
        "task": ["x", "y", "z"],
        "start": [0, -0.785, 0, -2.356, 0, 1.571, 0.785],
        "goal": [0.5, 0.2, 0.4],
        "obstacles": [{"sphere": {"center": [0.4, -0.5, 0.5], "radius": 0.08, "velocity": [0, 0.3, 0]}},
                      {"ground": {"z": 0}}],
    })
    assert s.spatial
    assert [m["kind"] for m in s.motions] == ["velocity", "still"]


@pytest.mark.parametrize("path,field", [
    ([[0, 0.6, 0.6], [2, 0.6, 0.8], [1, 0.6, 0.9]], "obstacles[1].circle.path[3][1]"),
    ([[0, 0.6, 0.6]], "obstacles[1].circle.path"),
    ([[-1, 0.6, 0.6], [1, 0.6, 0.8]], "obstacles[1].circle.path[1][1]"),
    ([[0, 0.6, 0.6], [1, 0.6]], "obstacles[1].circle.path[2]"),
])
def test_a_bad_path_raises_input_error_naming_the_field(path, field):
    with pytest.raises(varm.InputError) as raised:
        varm.load_scenario(planar([{"circle": {"center": [0.6, 0.6], "radius": 0.1, "path": path}}]))
    assert raised.value.field.startswith(field), raised.value.field
    assert str(raised.value).startswith(field)


def test_a_velocity_that_is_not_finite_is_refused():
    with pytest.raises(varm.InputError) as raised:
        varm.load_scenario(planar([{"circle": {"center": [0.6, 0.6], "radius": 0.1, "velocity": [float("nan"), 0]}}]))
    assert raised.value.field.startswith("obstacles[1].circle.velocity")


def test_plan_warns_that_it_takes_the_obstacles_at_time_zero():
    with pytest.warns(varm.VarmWarning, match=r"obstacles\[1\] moves \(velocity\).*t = 0"):
        varm.plan(planar([{"circle": {"center": [0.6, 0.6], "radius": 0.1, "velocity": [0.2, -0.1]}}]))


def varm_root():
    import pathlib
    return pathlib.Path(__file__).resolve().parents[2]
