"""Bad input: varm.InputError with the command line's message and the field it names; wrong sizes: ValueError."""
import numpy as np
import pytest
import yaml

import varm
from support import ROOT, run_cli

FIG6A = (ROOT / "scenarios" / "fig6a.yaml").read_text()
FIG3C = (ROOT / "examples" / "fig3c.yaml").read_text()
THREE_LINKS = """arm:
  planar:
    links:
      - {length: 0.4}
      - {length: 0.4}
      - {length: 0.4}
points: [{joint: 2}]
start: [0.1, 0.2, 0.3]
goal: [0.3, 0.4]
"""


def changed(text, old, new):
    assert old in text, old
    return text.replace(old, new, 1)


# (name, file content, the field it breaks; None: no field to name). Fields are numbered from 1.
BAD_SCENARIOS = [
    ("negative_link_length", changed(THREE_LINKS, "- {length: 0.4}\npoints", "- {length: -0.4}\npoints"),
     "arm.planar.links[3].length"),
    ("unknown_obstacle_key", changed(FIG6A, "radius: 0.12}}", "radius: 0.12, colour: 1}}"),
     "obstacles[1].circle.colour"),
    ("negative_search_radius", changed(FIG6A, "search_radius: 0.12", "search_radius: -0.12"),
     "planner.search_radius"),
    ("negative_simulation_duration", FIG6A + "simulation: {duration: -1}\n", "simulation.duration"),
    ("start_of_wrong_length", changed(THREE_LINKS, "start: [0.1, 0.2, 0.3]", "start: [0.1, 0.2]"), "start"),
    ("goal_inside_an_obstacle", changed(FIG6A, "goal: [0.3, 1.4]", "goal: [0.6, 1.05]"), "goal"),
    ("a_word_for_a_number", changed(THREE_LINKS, "goal: [0.3, 0.4]", "goal: [0.3, far]"), "goal[2]"),
    ("yaml_syntax_error", "arm: [\n", None),
]


def cli_error(*args):
    """The command line's error message (exit code 2): the text after "varm: error: "."""
    code, _, err = run_cli(*args)
    assert code == 2, f"exit {code}, stderr {err}"
    lines = [l for l in err.splitlines() if l.startswith("varm: error: ")]
    assert len(lines) == 1, err
    return lines[0][len("varm: error: "):]


def test_input_error_is_a_value_error():
    assert issubclass(varm.InputError, ValueError)


@pytest.mark.parametrize("name,text,field", BAD_SCENARIOS, ids=[b[0] for b in BAD_SCENARIOS])
def test_a_bad_scenario_file_raises_the_command_lines_message(tmp_path, name, text, field):
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    message = cli_error("plan", path, "--json", "-")
    # load_scenario reads every section (obstacles:, planner:, simulation:), so plan and simulate refuse
    # each bad one; a goal inside an obstacle is a check of the run (plan, simulate).
    calls = [lambda: varm.plan(path), lambda: varm.simulate(path)]
    if name != "goal_inside_an_obstacle":
        calls.append(lambda: varm.load_scenario(path))
    for call in calls:
        with pytest.raises(varm.InputError) as raised:
            call()
        assert str(raised.value) == message
        if field is not None:
            assert raised.value.field == field
            assert message.startswith(field + " (line ")


@pytest.mark.parametrize("name,text,field", [b for b in BAD_SCENARIOS if b[2] is not None],
                         ids=[b[0] for b in BAD_SCENARIOS if b[2] is not None])
def test_a_bad_scenario_dict_names_the_same_field(name, text, field):
    with pytest.raises(varm.InputError) as raised:
        varm.plan(yaml.safe_load(text))
    assert raised.value.field == field
    assert str(raised.value).startswith(field)


def test_a_missing_file_raises_the_command_lines_message(tmp_path):
    path = tmp_path / "no_such_scenario.yaml"
    message = cli_error("plan", path)
    with pytest.raises(varm.InputError) as raised:
        varm.plan(path)
    assert str(raised.value) == message and str(path) in message


BAD_REQUESTS = [
    ("dx_too_short", changed(FIG3C, "dx: [0.01, 0.0, 0.0, 0.0, 0.01, 0.0]", "dx: [0.01, 0.0, 0.0, 0.0, 0.01]"), "dx"),
    ("zero_weight", changed(FIG3C, "weights: [1, 1, 1, 2, 2, 2]", "weights: [1, 1, 0, 2, 2, 2]"), "weights[3]"),
    ("unknown_decomposition", FIG3C + "solver: {decomposition: cholesky}\n", "solver.decomposition"),
    ("point_beyond_the_arm", changed(FIG3C, "{link: 6, at: 0.5}", "{link: 8, at: 0.5}"), "points[1].link"),
]


@pytest.mark.parametrize("name,text,field", BAD_REQUESTS, ids=[b[0] for b in BAD_REQUESTS])
def test_a_bad_request_file_raises_the_command_lines_message(tmp_path, name, text, field):
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    message = cli_error("solve", path)
    for call in (lambda: varm.solve(path), lambda: varm.load_solve_request(path)):
        with pytest.raises(varm.InputError) as raised:
            call()
        assert str(raised.value) == message
        assert raised.value.field == field


def test_simulate_refuses_massless_links_as_the_command_line_does(tmp_path):
    # The three-link arm has no masses: plan takes it, simulate needs every mass > 0.
    path = tmp_path / "massless.yaml"
    path.write_text(THREE_LINKS)
    message = cli_error("simulate", path)
    assert "mass" in message
    with pytest.raises(varm.InputError) as raised:
        varm.simulate(path)
    assert str(raised.value) == message


def test_bad_planner_options_name_their_key():
    with pytest.raises(varm.InputError) as raised:
        varm.PlannerOptions(k_i=0.5).validate()  # k_i > 1 (eq. 21's k_t)
    assert raised.value.field == "planner.k_i"


def test_a_bad_chain_names_the_link():
    with pytest.raises(varm.InputError) as raised:
        varm.Chain.planar([0.4, 0.4, -0.4])
    assert "links[3]" in raised.value.field


def solver_inputs():
    arms = varm.load_solve_request(ROOT / "examples" / "fig3c.yaml").arms
    kin = varm.Kinematics(arms)
    kin.compute(np.zeros(arms.dof))
    return arms, kin, varm.Solver(arms)


WRONG_SIZES = {
    "J_one_column_short": lambda J, w, dx, u: (J[:, :-1], w, dx, u),
    "J_one_row_short": lambda J, w, dx, u: (J[:-1], w, dx, u),
    "J_transposed": lambda J, w, dx, u: (J.T, w, dx, u),
    "weights_short": lambda J, w, dx, u: (J, w[:-1], dx, u),
    "dx_long": lambda J, w, dx, u: (J, w, np.append(dx, 0.0), u),
    "u_short": lambda J, w, dx, u: (J, w, dx, u[:-1]),
    "dx_a_matrix": lambda J, w, dx, u: (J, w, dx.reshape(2, -1), u),
}


@pytest.mark.parametrize("wrong", sorted(WRONG_SIZES))
def test_solve_with_an_array_of_the_wrong_size_raises_value_error(wrong):
    arms, kin, solver = solver_inputs()
    J, w, dx, u = np.array(kin.jacobian), np.ones(arms.rows), np.full(arms.rows, 0.01), np.zeros(arms.dof)
    solver.solve(J, w, dx, u)  # the right sizes work
    with pytest.raises(ValueError):
        solver.solve(*WRONG_SIZES[wrong](J, w, dx, u))
    J, w, dx, u = WRONG_SIZES[wrong](J, w, dx, u)
    with pytest.raises(ValueError):
        solver.solve_into(J, w, dx, np.zeros(arms.dof), np.zeros(arms.rows), u)


@pytest.mark.parametrize("out", ["dq_short", "dx_short", "dq_read_only", "dq_float32", "dq_a_list"])
def test_solve_in_place_refuses_an_output_it_cannot_write(out):
    arms, kin, solver = solver_inputs()
    dq, dx = np.zeros(arms.dof), np.zeros(arms.rows)
    if out == "dq_short":
        dq = dq[:-1]
    elif out == "dx_short":
        dx = dx[:-1]
    elif out == "dq_read_only":
        dq.flags.writeable = False
    elif out == "dq_float32":
        dq = dq.astype(np.float32)
    else:
        dq = [0.0] * arms.dof
    with pytest.raises((ValueError, TypeError)):
        solver.solve_into(kin.jacobian, np.ones(arms.rows), np.full(arms.rows, 0.01), dq, dx)


def test_kinematics_and_planner_refuse_a_configuration_of_the_wrong_size():
    scenario = varm.load_scenario(ROOT / "scenarios" / "fig6a.yaml")
    kin = varm.Kinematics(scenario.arms)
    with pytest.raises(ValueError):
        kin.compute(np.zeros(scenario.arms.dof + 1))
    with pytest.raises(ValueError):
        kin.joint_forces(np.zeros(scenario.arms.rows - 1))
    planner = varm.Planner(scenario.arms, scenario.world(), scenario.goal[:2], scenario.planner_options())
    with pytest.raises(ValueError):
        planner.step(np.zeros(scenario.arms.dof - 1))


def test_warnings_of_the_command_line_are_python_warnings():
    # A spatial arm's obstacles are checked, not avoided: the command line warns on standard error.
    path = ROOT / "scenarios" / "panda_reach.yaml"
    code, _, err = run_cli("simulate", path, "--json", "/dev/null")
    expected = [l[len("varm: warning: "):] for l in err.splitlines() if l.startswith("varm: warning: ")]
    assert code == 0 and expected
    with pytest.warns(varm.VarmWarning) as caught:
        varm.simulate(path)
    assert [str(w.message) for w in caught if issubclass(w.category, varm.VarmWarning)] == expected


def test_the_collision_model_and_the_links_it_leaves_out_are_in_the_result():
    # panda_reach's capsules (link_radius, 40 mm) do not hold the URDF's geometry of the links
    # (60 mm at link 1) nor the hand, and the fixed base is not checked: named, with why.
    with pytest.warns(varm.VarmWarning):
        result = varm.simulate(ROOT / "scenarios" / "panda_reach.yaml")
    model = result["collision_model"]
    assert model["geometry"] == "link_radius"
    names = [l["link"] for l in model["left_out"]]
    assert "panda_link1" in names and "panda_hand" in names and names[-1] == "panda_link0"
    assert all(l["reason"] for l in model["left_out"])
    assert model["joint_values"] == {"panda_finger_joint1": 0.0, "panda_finger_joint2": 0.0}
