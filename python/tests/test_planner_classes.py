"""The planner, world and simulation classes give what the dict API gives, and stepping gives the plan."""
import numpy as np
import pytest

import varm
from support import ROOT

FIG6A = ROOT / "scenarios" / "fig6a.yaml"


def load(path):
    scenario = varm.load_scenario(path)
    world = scenario.world()
    return scenario, world, scenario.goal[:world.dim]


PLAN_STATUS = {varm.PlanStatus.Reached: "reached", varm.PlanStatus.Deadlock: "deadlock",
               varm.PlanStatus.Stalled: "stalled", varm.PlanStatus.StepBlocked: "step_blocked",
               varm.PlanStatus.MarginBlocked: "margin_blocked"}


@pytest.mark.parametrize("name", ["fig6a", "deadlock", "self_collision"])
@pytest.mark.parametrize("planner", ["local", "null_space"])
def test_plan_functions_give_the_path_of_varm_plan(name, planner):
    path = ROOT / "scenarios" / f"{name}.yaml"
    scenario, world, goal = load(path)
    run = {"local": varm.plan_local, "null_space": varm.plan_null_space}[planner]
    result = run(scenario.arms, world, scenario.start, goal, scenario.planner_options())
    expected = varm.plan(path, planner=planner)
    assert np.array_equal(result.path, expected["path"]) and result.steps == expected["steps"]
    assert result.path.shape == (result.steps + 1, scenario.arms.dof)
    assert result.end_error == expected["end_error"] and result.min_clearance == expected["min_clearance"]
    assert PLAN_STATUS[result.status] == expected["status"] and result.reached == expected["reached"]
    assert result.check.collision_free == expected["path_check"]["collision_free"]


def test_plan_hybrid_gives_the_path_of_varm_plan():
    path = ROOT / "scenarios" / "deadlock_escape.yaml"
    scenario, world, goal = load(path)
    result = varm.plan_hybrid(scenario.arms, world, scenario.start, goal, scenario.planner_options(hybrid=True))
    expected = varm.plan(path, planner="hybrid")
    assert result.used_global == expected["used_global"] and result.used_global  # the local part stalls here
    assert np.array_equal(result.plan.path, expected["path"])
    assert [p.name for p in result.phases] == [p["name"] for p in expected["phases"]]


def test_stepping_the_planner_gives_the_local_plans_path():
    scenario, world, goal = load(FIG6A)
    options = scenario.planner_options()
    planner = varm.Planner(scenario.arms, world, goal, options)
    q = np.array(scenario.start)
    path = [q.copy()]
    for _ in range(options.max_steps):
        step = planner.step(q)
        if step.status != varm.StepStatus.Moved:
            break
        path.append(q.copy())
        assert planner.weights.shape == (scenario.arms.rows,) and np.all(planner.weights > 0)
        assert planner.dx_star.shape == (scenario.arms.rows,)
    assert step.status == varm.StepStatus.AtGoal and step.goal_distance <= options.goal_tolerance
    planned = varm.plan_local(scenario.arms, world, scenario.start, goal, options)
    assert np.array_equal(np.array(path), planned.path)


def test_step_at_the_goal_leaves_the_configuration_alone():
    scenario, world, goal = load(FIG6A)
    q = np.array(varm.plan(FIG6A, planner="local")["path"][-1])
    at_goal = q.copy()
    step = varm.Planner(scenario.arms, world, goal, scenario.planner_options()).step(q)
    assert step.status == varm.StepStatus.AtGoal and np.array_equal(q, at_goal)


def test_world_check_path_and_clearance_agree_with_the_plan():
    scenario, world, goal = load(FIG6A)
    result = varm.plan_local(scenario.arms, world, scenario.start, goal, scenario.planner_options())
    check = world.check_path(scenario.arms, result.path, scenario.planner_options().check_resolution)
    assert check.collision_free and check.min_clearance == result.check.min_clearance
    clearances = [world.clearance(scenario.arms, q) for q in result.path]
    assert check.min_clearance <= min(clearances) + 1e-12  # the check samples between the waypoints too
    assert world.dim == 2 and not world.is_spatial


def test_a_straight_line_through_an_obstacle_fails_the_path_check():
    # The five-link arm stretched along y sweeps through the circle at (0.6, 1.05) on the way to x.
    scenario, world, _ = load(FIG6A)
    up = np.array([np.pi / 2, 0, 0, 0, 0])
    path = np.array([up, np.zeros(5)])
    assert world.clearance(scenario.arms, up) > 0 and world.clearance(scenario.arms, path[1]) > 0
    check = world.check_path(scenario.arms, path)
    assert not check.collision_free and check.first_bad_piece == 0 and check.min_clearance <= 0


def test_planner_options_keep_their_keys_and_reject_bad_values():
    options = varm.PlannerOptions(search_radius=0.2, max_steps=50)
    assert options.search_radius == 0.2 and options.max_steps == 50
    options.validate()
    options.margin = -1.0
    with pytest.raises(varm.InputError) as raised:
        options.validate()
    assert raised.value.field == "planner.margin"


@pytest.mark.filterwarnings("ignore::varm.VarmWarning")
@pytest.mark.parametrize("name", ["fig4a", "panda_reach"])
def test_simulation_class_gives_what_varm_simulate_gives(name):
    path = ROOT / "scenarios" / f"{name}.yaml"
    scenario = varm.load_scenario(path)
    result = scenario.simulation().run(scenario.start)
    expected = varm.simulate(path)
    assert np.array_equal(result.final_q, expected["final_q"]) and result.reached == expected["reached"]
    assert result.periods == expected["periods"] and result.end_error == expected["end_error"]
    samples, m = result.trajectory.q.shape
    assert m == scenario.arms.dof and samples == expected["samples"] == result.trajectory.t.size
    assert result.trajectory.points.shape == (samples, (2 if scenario.arms.chain.is_planar else 3)
                                              * scenario.arms.num_points)
    assert np.array_equal(result.trajectory.q[0], scenario.start) and np.array_equal(result.trajectory.q[-1],
                                                                                      result.final_q)


def test_a_spatial_world_built_from_classes_equals_the_scenarios_world():
    # The Panda with 4 cm capsules over the ground and a box, once as a scenario dict, once from the classes.
    urdf = str(ROOT / "robots" / "panda.urdf")
    pairs = [[2, 4], [4, 7], [5, 7]]
    scenario = varm.load_scenario({
        "arm": {"urdf": urdf, "base_link": "panda_link0", "tip_link": "panda_hand_tcp", "link_radius": 0.04,
                "ignore_self_pairs": pairs},
        "points": [{"joint": 4}], "task": ["x", "y", "z"],
        "start": [0, -0.785, 0, -2.356, 0, 1.571, 0.785], "goal": [0.5, 0.2, 0.4],
        "obstacles": [{"ground": {"z": 0}}, {"box": {"center": [0.45, 0.0, 0.15], "size": [0.08, 0.5, 0.3]}}]})
    chain = varm.Chain.from_urdf(urdf, "panda_link0", "panda_hand_tcp")
    arms = varm.VirtualArms(chain, [varm.PointSpec.on_joint(4)], varm.Task.spatial_xyz())
    world = varm.World.spatial(arms, [varm.Shape.plane([0, 0, 1], 0.0),
                                      varm.Shape.box([0.45, 0.0, 0.15], [0.08, 0.5, 0.3])],
                               0.04, [tuple(p) for p in pairs])
    assert world.is_spatial and world.dim == 3 and scenario.world().is_spatial
    lower, upper = np.array([l.limits for l in chain.links]).T
    rng = np.random.default_rng(13)
    for q in [scenario.start] + [rng.uniform(lower, upper) for _ in range(20)]:
        assert world.clearance(arms, q) == scenario.world().clearance(scenario.arms, q)


def test_a_stop_by_the_margin_is_margin_blocked_as_varm_plan_says(tmp_path):
    # Issue 26: one link under a disc 2 cm above it, a margin of 5 cm; Steps 1-3 do not see the disc.
    path = tmp_path / "margin.yaml"
    path.write_text("name: margin\narm: {planar: {links: {count: 1, length: 1.0}}}\nstart: [0]\ngoal: [0, 1]\n"
                    "obstacles: [{circle: {center: [0.8, 0.12], radius: 0.1}}]\n"
                    "planner: {margin: 0.05, search_radius: 0.001}\n")
    scenario, world, goal = load(path)
    result = varm.plan_local(scenario.arms, world, scenario.start, goal, scenario.planner_options())
    expected = varm.plan(path, planner="local")
    assert result.status == varm.PlanStatus.MarginBlocked and expected["status"] == "margin_blocked"
    assert result.blocking == {"link": 1, "obstacle": 1, "clearance": expected["blocked_by"]["clearance"]}
    assert result.blocking["clearance"] > 0 and result.min_clearance > 0
    assert result.hint == expected["hint"] and "planner.margin" in result.hint


@pytest.mark.filterwarnings("ignore::varm.VarmWarning")  # the start's "more than one turn"
def test_a_start_that_rounding_moves_past_the_goal_tolerance_is_refused(tmp_path):
    # 0.3 + 2 pi 1e15: doubles there are 1 rad apart.
    far = 0.3 + 2 * np.pi * 1e15
    path = tmp_path / "far.yaml"
    path.write_text(FIG6A.read_text().replace("start: [0.3, 0.3", f"start: [{far!r}, 0.3"))
    for planner in ("local", "global", "hybrid", "null_space"):
        with pytest.raises(varm.InputError, match="start.*1 rad apart"):
            varm.plan(path, planner=planner)
    scenario, world, goal = load(path)
    for run in (varm.plan_local, varm.plan_null_space, varm.plan_hybrid, varm.plan_global):
        with pytest.raises(varm.InputError, match="start.*1 rad apart"):
            run(scenario.arms, world, scenario.start, goal)


def test_hybrid_settings_reach_plan_hybrid_as_the_scenarios_hybrid_section_reaches_varm_plan(tmp_path):
    path = ROOT / "scenarios" / "deadlock_escape.yaml"
    text = path.read_text() + "hybrid:\n  shorten: false\n  goal_count: 2\n"
    tuned = tmp_path / "deadlock_escape.yaml"
    tuned.write_text(text)
    scenario, world, goal = load(tuned)
    settings = scenario.hybrid_settings()
    assert settings.shorten is False and settings.goal_count == 2 and settings.probe_steps == varm.HybridSettings().probe_steps
    result = varm.plan_hybrid(scenario.arms, world, scenario.start, goal, scenario.planner_options(hybrid=True),
                              hybrid=settings)
    expected = varm.plan(tuned, planner="hybrid")
    assert "shorten" not in [p.name for p in result.phases]
    assert [p.name for p in result.phases] == [p["name"] for p in expected["phases"]]
    assert np.array_equal(result.plan.path, expected["path"])


def test_hybrid_settings_keep_their_keys_and_reject_bad_values():
    settings = varm.HybridSettings(shorten=False, spatial_goal_count=1)
    assert settings.shorten is False and settings.spatial_goal_count == 1
    settings.validate()
    with pytest.raises(varm.InputError) as unknown:
        varm.HybridSettings(goal_counts=2)
    assert unknown.value.field == "hybrid.goal_counts"
    settings.goal_count = 0
    with pytest.raises(varm.InputError) as raised:
        settings.validate()
    assert raised.value.field == "hybrid.goal_count"
