"""A dict in place of a file gives the same results as the file."""
import pathlib

import numpy as np
import pytest
import yaml

import varm
from support import DATA, ROOT, assert_identical, without_time


def as_dict(path):
    """The file's content as a dict, its relative URDF path made absolute (a dict's relative
    paths are taken from the working directory, a file's from the file's folder)."""
    path = pathlib.Path(path)
    content = yaml.safe_load(path.read_text())
    arm = content.get("arm", {})
    if "urdf" in arm:
        arm["urdf"] = str((path.parent / arm["urdf"]).resolve())
    return content


SCENARIOS = [ROOT / "scenarios" / n for n in ("fig6a.yaml", "wall_gap.yaml", "self_collision.yaml")] + \
    [ROOT / "scenarios" / "bench3d" / "panda-window-00.yaml"]


@pytest.mark.parametrize("scenario", SCENARIOS, ids=[p.name for p in SCENARIOS])
@pytest.mark.parametrize("planner", ["local", "hybrid"])
def test_plan_of_the_dict_equals_plan_of_the_file(scenario, planner):
    assert_identical(without_time(varm.plan(as_dict(scenario), planner=planner)),
                     without_time(varm.plan(scenario, planner=planner)))


def test_simulate_of_the_dict_equals_simulate_of_the_file():
    scenario = ROOT / "scenarios" / "fig4c.yaml"
    assert_identical(without_time(varm.simulate(as_dict(scenario))), without_time(varm.simulate(scenario)))


@pytest.mark.parametrize("request_file", [ROOT / "examples" / "fig3c.yaml", DATA / "panda_force_request.yaml"],
                         ids=["fig3c", "panda_force"])
def test_solve_of_the_dict_equals_solve_of_the_file(request_file):
    assert_identical(varm.solve(as_dict(request_file)), varm.solve(request_file))


def test_a_scenario_written_in_python_equals_its_file():
    # scenarios/fig6a.yaml written out by hand.
    scenario = {
        "name": "fig6a",
        "arm": {"planar": {"links": {"count": 5, "length": 0.4, "mass": 0.5, "com": 0.2, "inertia": 0.0067}}},
        "points": [p for k in range(1, 6) for p in ([{"joint": k}] if k > 1 else []) + [{"link": k, "at": 0.5}]],
        "task": ["x", "y"],
        "start": [0.3] * 5,
        "goal": [0.3, 1.4],
        "obstacles": [{"circle": {"center": [0.6, 1.05], "radius": 0.12}},
                      {"circle": {"center": [0.55, 1.6], "radius": 0.12}}],
        "planner": {"search_radius": 0.12},
    }
    from_file = varm.load_scenario(ROOT / "scenarios" / "fig6a.yaml")
    from_dict = varm.load_scenario(scenario)
    assert from_dict.name == from_file.name == "fig6a"
    assert from_dict.arms.num_points == from_file.arms.num_points == 10
    assert np.array_equal(from_dict.start, from_file.start) and np.array_equal(from_dict.goal, from_file.goal)
    assert_identical(without_time(varm.plan(scenario, planner="local")),
                     without_time(varm.plan(ROOT / "scenarios" / "fig6a.yaml", planner="local")))


def test_a_path_may_be_a_pathlib_path_or_a_string():
    scenario = ROOT / "scenarios" / "fig6a.yaml"
    assert_identical(without_time(varm.plan(str(scenario), planner="local")),
                     without_time(varm.plan(scenario, planner="local")))


def test_neither_a_dict_nor_a_path_is_a_type_error():
    with pytest.raises(TypeError):
        varm.plan(42)


def test_numpy_values_in_a_dict_are_taken_as_numbers():
    path = ROOT / "scenarios" / "fig6a.yaml"
    content = as_dict(path)
    content["start"] = np.array(content["start"])                   # an array
    content["goal"] = [np.float64(v) for v in content["goal"]]      # numpy scalars
    content["arm"]["planar"]["links"]["count"] = np.int64(5)        # a numpy integer
    content["planner"]["max_steps"] = np.int32(1000)
    assert_identical(without_time(varm.plan(content, planner="local")), without_time(varm.plan(path, planner="local")))


def test_the_hybrid_section_reaches_the_hybrid():
    scenario = as_dict(ROOT / "scenarios" / "bench3d" / "panda-window-00.yaml")
    shortened = varm.plan(scenario)
    assert "shorten" in [p["name"] for p in shortened["phases"]]
    scenario["hybrid"] = {"shorten": False}
    plain = varm.plan(scenario)
    assert plain["status"] == "reached"
    assert "shorten" not in [p["name"] for p in plain["phases"]]
    scenario["hybrid"] = {"goal_count": 0}
    with pytest.raises(varm.InputError, match=r"hybrid\.goal_count"):
        varm.plan(scenario)
