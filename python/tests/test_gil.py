"""The long calls release the GIL: Python code in another thread runs while they run."""
import threading

import numpy as np
import pytest

import varm
from support import ROOT


def python_iterations_during(call):
    """How many times a Python loop in this thread went round while call() ran in another thread.
    A call that holds the GIL lets this loop run only before it starts and after it ends: close to 0."""
    started, result = threading.Event(), []

    def work():
        started.set()
        result.append(call())

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    count = 0
    while worker.is_alive():
        count += 1
    worker.join()
    assert result
    return count


def fig4b():
    scenario = varm.load_scenario(ROOT / "scenarios" / "fig4b.yaml")
    return scenario, scenario.simulation()


def test_simulation_run_releases_the_gil():
    scenario, simulation = fig4b()  # about 0.4 s of simulation
    assert python_iterations_during(lambda: simulation.run(scenario.start)) > 10_000


@pytest.mark.parametrize("name", ["plan_local", "plan_hybrid"])
def test_planning_functions_release_the_gil(name):
    scenario = varm.load_scenario(ROOT / "scenarios" / "arm20.yaml")  # the longest local plan of scenarios/
    world = scenario.world()
    run = getattr(varm, name)
    iterations = python_iterations_during(
        lambda: [run(scenario.arms, world, scenario.start, scenario.goal[:2], scenario.planner_options())
                 for _ in range(3)])
    assert iterations > 10_000


def test_the_dict_functions_release_the_gil():
    path = ROOT / "scenarios" / "arm20.yaml"
    assert python_iterations_during(lambda: [varm.plan(path, planner="local") for _ in range(3)]) > 10_000
    path = ROOT / "scenarios" / "fig4b.yaml"
    assert python_iterations_during(lambda: varm.simulate(path)) > 10_000


def test_results_of_threads_equal_results_in_turn():
    # Two simulations and two plans at once, on one shared Simulation and one shared World, give
    # what each gives alone.
    scenario, simulation = fig4b()
    planned = varm.load_scenario(ROOT / "scenarios" / "arm20.yaml")
    world = planned.world()

    def simulate():
        return simulation.run(scenario.start).final_q

    def plan():
        return varm.plan_local(planned.arms, world, planned.start, planned.goal, planned.planner_options()).path

    alone = [simulate(), plan()]
    results = [None] * 4

    def run(i):
        results[i] = (simulate if i % 2 == 0 else plan)()

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(r, alone[i % 2]) for i, r in enumerate(results))
