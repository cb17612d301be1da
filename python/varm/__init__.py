"""varm: trajectories for redundant manipulators with virtual arms.

The functions solve, ik, plan and simulate mirror the command line: they take the
content of a request or scenario file (a dict, or the file's path) and return
the content of the command's JSON output as a dict, with lists of numbers as
numpy arrays. Bad input raises varm.InputError with the command line's
message. The classes (Chain, VirtualArms, Kinematics, Solver, Planner, ...)
are there for stepping the algorithms yourself.
"""
import json as _json
import os as _os
import warnings as _warnings

import numpy as _np

from ._varm import *  # noqa: F401,F403
from ._varm import InputError, __version__  # noqa: F401
from . import _varm

__all__ = [n for n in dir(_varm) if not n.startswith("_")] + ["load_scenario", "load_solve_request", "solve", "ik", "plan", "simulate", "react", "Controller", "load_moveit", "VarmWarning", "batch"]


def _plain(value):
    """numpy values in a dict as JSON: arrays as lists, numpy scalars as numbers."""
    if isinstance(value, (_np.ndarray, _np.generic)):
        return value.tolist()
    raise TypeError("Object of type " + type(value).__name__ + " is not JSON serializable")


def _document(source):
    """(text, source name) of a dict, or (None, path) of a path."""
    if isinstance(source, dict):
        # JSON is YAML: the C++ reader parses it with the file's checks.
        return _json.dumps(source, allow_nan=True, default=_plain), ""
    if isinstance(source, (str, _os.PathLike)):
        return None, _os.fspath(source)
    raise TypeError("expected a dict or a path, found " + type(source).__name__)


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _arrays(value):
    """JSON content with its lists of numbers (and of equal-length number lists) as float64 arrays.
    A null among numbers (JSON's non-finite number) becomes nan."""
    if isinstance(value, dict):
        return {k: _arrays(v) for k, v in value.items()}
    if isinstance(value, list) and value:
        if all(_is_number(v) or v is None for v in value) and any(_is_number(v) for v in value):
            return _np.array([_np.nan if v is None else v for v in value], dtype=_np.float64)
        items = [_arrays(v) for v in value]
        if all(isinstance(v, _np.ndarray) and v.ndim == 1 for v in items) and len({v.shape for v in items}) == 1:
            return _np.stack(items)
        return items
    return value


def load_moveit(scene, request, arm):
    """The scenario document (a dict) of a MoveIt problem: a moveit_msgs/PlanningScene and a
    moveit_msgs/MotionPlanRequest as YAML files, for `arm` (a dict: the `arm:` section, or a
    document with `arm:` and optionally points, task, planner, simulation; or the path of such a
    file, ARM.yaml of `varm bench-plan --arm`). The dict has arm, start, goal (or goals) and
    obstacles, as docs/FORMAT.md ("MoveIt problems") describes: varm.plan takes it as it is."""
    text, name = _document(arm)
    return _json.loads(_varm._load_moveit_json(text, name, _os.fspath(scene), _os.fspath(request)))


def load_scenario(source):
    """A scenario (a dict, or a file's path), read and validated as the command line reads it."""
    text, name = _document(source)
    return _varm._load_scenario(text, name)


def load_solve_request(source):
    """A `varm solve` request (a dict, or a file's path), read and validated."""
    text, name = _document(source)
    return _varm._load_solve_request(text, name)


def solve(request):
    """One step of the virtual-arm inverse kinematics, as `varm solve REQUEST`."""
    text, name = _document(request)
    return _arrays(_json.loads(_varm._solve_json(text, name)))


def ik(request):
    """Inverse kinematics to a target, as `varm ik REQUEST`: a dict for `target:`,
    a list of dicts (one per target, in order) for `targets:`. With `obstacles:`
    every answer is collision-free or not_solved (with its "reason")."""
    text, name = _document(request)
    lines, batch, warnings = _varm._ik_json(text, name)
    for w in warnings:
        _warnings.warn(w, VarmWarning, stacklevel=2)
    answers = [_arrays(_json.loads(line)) for line in lines.splitlines()]
    return answers if batch else answers[0]


def _result(json_and_warnings):
    """The JSON as a dict; the warnings the command line prints on stderr as Python warnings."""
    text, warnings = json_and_warnings
    for w in warnings:
        _warnings.warn(w, VarmWarning, stacklevel=3)
    return _arrays(_json.loads(text))


class VarmWarning(UserWarning):
    """Legal but suspicious input (the command line's "varm: warning: ..." lines)."""


def plan(scenario, planner="hybrid", global_planner="varm_rrt_connect", time_limit=5.0, seed=1, trajectory=None):
    """The obstacle-avoidance planner, as `varm plan SCENARIO --planner P --global-planner G
    --time-limit T --seed S --json -`: planner is local, global, hybrid or null_space.

    trajectory: None (no timing), True (time the path with the scenario's `limits:` and
    `trajectory:`) or a dict of `trajectory:` keys (rate, max_deviation, method,
    max_velocity_scaling_factor, max_acceleration_scaling_factor) that replace the scenario's,
    as `varm plan ... --trajectory OUT.json`. When the plan reached its goal, the result's
    "trajectory" holds the content of OUT.json with numpy arrays: t (samples), q, qd, qdd
    (samples x joints), waypoint_times, duration, ...; otherwise it is None."""
    text, name = _document(scenario)
    if trajectory is None or trajectory is False:
        options = None
    elif trajectory is True:
        options = "{}"
    elif isinstance(trajectory, dict):
        options = _json.dumps(trajectory, allow_nan=True, default=_plain)
    else:
        raise TypeError("trajectory: expected None, True or a dict, found " + type(trajectory).__name__)
    plan_text, warnings, timed = _varm._plan_json(text, name, planner, global_planner, float(time_limit), int(seed),
                                                  options)
    result = _result((plan_text, warnings))
    if timed is not None:
        full = _arrays(_json.loads(timed))
        full["status"] = result["trajectory"]["status"]
        result["trajectory"] = full
    return result


def simulate(scenario):
    """The PD-controlled dynamic simulation, as `varm simulate SCENARIO --json -`."""
    text, name = _document(scenario)
    return _result(_varm._simulate_json(text, name))


def react(scenario, damper=None):
    """The reactive controller in closed loop among the moving obstacles, as `varm react SCENARIO --json -`
    (damper=False: without its velocity damper, whatever the scenario's `controller.damper`)."""
    text, name = _document(scenario)
    return _result(_varm._react_json(text, name, damper))


class Controller:
    """The scenario's reactive controller (docs/REACTIVE.md), stepped by the caller once per period:
    step(q, qd, t) returns the command as a dict (status, qd, dq, clearance, closing_speed,
    goal_distance, damped, step_time_us, planner; the dampers per point: distance, approach, bound,
    active, and per link: link_distance, link_approach, link_bound, link_active; self_distance, self_active; damper_met; the step's
    work: reweights, halvings, frozen, remembered, damper_solves, link_pairs). Obstacles are where the scenario builds them until
    place_obstacles(t) (their motions at time t) or set_obstacle_pose(i, position, velocity) moves them;
    set_goal(position) or set_goal(joints=q) changes the goal."""

    def __init__(self, scenario, damper=None):
        text, name = _document(scenario)
        self._c = _varm._Controller(text, name, damper)
        for w in self._c.warnings:
            _warnings.warn(w, VarmWarning, stacklevel=2)

    @property
    def start(self):
        return self._c.start

    @property
    def rate(self):
        return self._c.rate

    @property
    def velocity_limits(self):
        return self._c.velocity_limits

    @property
    def num_obstacles(self):
        return self._c.num_obstacles

    def step(self, q, qd, t):
        return self._c.step(_np.asarray(q, dtype=float), _np.asarray(qd, dtype=float), float(t))

    def place_obstacles(self, t):
        self._c.place_obstacles(float(t))

    def set_obstacle_pose(self, i, position, velocity=(0.0, 0.0, 0.0)):
        self._c.set_obstacle_pose(int(i), _np.asarray(position, dtype=float), _np.asarray(velocity, dtype=float))

    def set_goal(self, position=None, joints=None):
        if (position is None) == (joints is None):
            raise TypeError("set_goal: give either a position or joints")
        if joints is not None:
            self._c.set_goal_joints(_np.asarray(joints, dtype=float))
        else:
            p = _np.zeros(3)
            v = _np.asarray(position, dtype=float)
            p[: len(v)] = v
            self._c.set_goal_point(p)


from . import batch  # noqa: E402 - varm.batch.plan / simulate / ik over many problems (docs/BATCH.md)
