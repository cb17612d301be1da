"""Calls repeated 10,000 times do not grow the process's memory.

RSS (/proc/self/statm) is read after a warm-up (numpy's and pymalloc's first arenas, the module's
first allocations) and after the calls; a slack of 1 MiB is allowed for pages the allocator keeps
and Python's own caches, i.e. about 100 bytes per call: one leaked numpy array (its header and
data take more than 100 bytes) per call would exceed it. Leaked Python objects, which may be
smaller, are caught exactly by tracemalloc, which counts every Python allocation still held."""
import gc
import os
import tracemalloc

import numpy as np

import varm
from support import ROOT

CALLS = 10_000
SLACK = 1 << 20  # bytes
PAGE = os.sysconf("SC_PAGE_SIZE")


def rss():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE


def growth(call, calls=CALLS, warm_up=500):
    """(RSS growth, Python memory still held), in bytes, each over calls calls after warm_up calls.
    Two passes: tracemalloc's own tables would count in the RSS."""
    for _ in range(warm_up):
        call()
    gc.collect()
    before = rss()
    for _ in range(calls):
        call()
    gc.collect()
    rss_growth = rss() - before
    tracemalloc.start()
    for _ in range(calls):
        call()
    gc.collect()
    held = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    return rss_growth, held


def fig6a_planner():
    scenario = varm.load_scenario(ROOT / "scenarios" / "fig6a.yaml")
    world = scenario.world()
    return scenario, varm.Planner(scenario.arms, world, scenario.goal[:world.dim], scenario.planner_options())


def test_planner_step_does_not_grow_memory():
    scenario, planner = fig6a_planner()
    q = np.array(scenario.start)
    moved = [0]

    def step():
        # Steps 1-5 from the start to the goal (73 steps on fig6a), then again from the start.
        if planner.step(q).status == varm.StepStatus.Moved:
            moved[0] += 1
        else:
            q[:] = scenario.start

    rss_growth, python_growth = growth(step)
    assert moved[0] > CALLS // 2  # the calls did move the arm
    assert rss_growth < SLACK, f"RSS grew by {rss_growth} bytes over {CALLS} steps"
    assert python_growth < 16 * 1024, f"{python_growth} bytes of Python objects held after {CALLS} steps"


def solver_case():
    request = varm.load_solve_request(ROOT / "examples" / "fig3c.yaml")
    kin = varm.Kinematics(request.arms)
    kin.compute(request.q)
    return request, kin, varm.Solver(request.arms, request.solver)


def test_solve_in_place_does_not_grow_memory():
    request, kin, solver = solver_case()
    dq, dx = np.empty(request.arms.dof), np.empty(request.arms.rows)
    rss_growth, python_growth = growth(
        lambda: solver.solve_into(kin.jacobian, request.weights, request.dx, dq, dx, request.u))
    assert np.all(np.isfinite(dq)) and np.any(dq != 0)
    assert rss_growth < SLACK, f"RSS grew by {rss_growth} bytes over {CALLS} solves"
    assert python_growth < 16 * 1024, f"{python_growth} bytes of Python objects held after {CALLS} solves"


def test_solve_returning_new_arrays_frees_them():
    request, kin, solver = solver_case()
    rss_growth, python_growth = growth(lambda: solver.solve(kin.jacobian, request.weights, request.dx, request.u))
    assert rss_growth < SLACK, f"RSS grew by {rss_growth} bytes over {CALLS} solves"
    assert python_growth < 16 * 1024, f"{python_growth} bytes of Python objects held after {CALLS} solves"


def test_kinematics_compute_does_not_grow_memory():
    arms = varm.load_scenario(ROOT / "scenarios" / "bench3d" / "panda-box-00.yaml").arms
    kin = varm.Kinematics(arms)
    q = np.linspace(-0.5, 0.5, arms.dof)
    rss_growth, python_growth = growth(lambda: kin.compute(q))
    assert rss_growth < SLACK and python_growth < 16 * 1024


def test_repeated_plans_through_the_dict_api_do_not_grow_memory():
    # Each plan converts a JSON text of about 20 kB to a dict of arrays: a leaked text or dict shows.
    path = ROOT / "scenarios" / "fig6a.yaml"
    rss_growth, python_growth = growth(lambda: varm.plan(path, planner="local"), calls=300, warm_up=20)
    assert rss_growth < SLACK and python_growth < 64 * 1024
