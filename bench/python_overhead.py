"""What a solver step costs from Python above the same step in C++.

The paper's five-link arm with nine virtual points (scenarios/fig6a.yaml, J of
20 x 5): one Solver.solve_into (in place) from a Python loop against the same call in
a C++ loop (Solver._time_solve_loop), in the same process on the same arrays,
and Solver.solve (new dq, dx each call). CPU time (time.process_time). Medians of 7 rounds.
For reference, numpy's SVD pseudo-inverse of W^1/2 J on the same problem.

  PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--json]
"""
import json
import os
import statistics
import sys
import time

import numpy as np

import varm

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
N = 20000
ROUNDS = 7


def cpu_per_call(fn):
    t0 = time.process_time()
    fn()
    return (time.process_time() - t0) / N


def main():
    scenario = varm.load_scenario(os.path.join(ROOT, "scenarios", "fig6a.yaml"))
    arms = scenario.arms
    kin = varm.Kinematics(arms)
    kin.compute(scenario.start)
    J = kin.jacobian  # Fortran order: solve maps it without a copy
    rng = np.random.default_rng(1)
    w = rng.uniform(0.5, 2.0, arms.rows)
    d = 0.01 * rng.uniform(-1.0, 1.0, arms.rows)
    solver = varm.Solver(arms)
    dq = np.zeros(arms.dof)
    dx = np.zeros(arms.rows)
    solve = solver.solve
    solve_into = solver.solve_into

    def python_in_place():
        for _ in range(N):
            solve_into(J, w, d, dq, dx)

    def python_allocating():
        for _ in range(N):
            solve(J, w, d)

    sw = np.sqrt(w)
    a = sw[:, None] * np.asarray(J)

    def numpy_pinv():
        for _ in range(N):
            np.linalg.pinv(a) @ (sw * d)

    solve_into(J, w, d, dq, dx)  # warm-up
    # Rounds interleave the three, so that a change of the machine's load hits them alike.
    rounds = {"cpp": [], "in_place": [], "alloc": []}
    for _ in range(ROUNDS):
        rounds["cpp"].append(solver._time_solve_loop(J, w, d, dq, dx, N) / N)
        rounds["in_place"].append(cpu_per_call(python_in_place))
        rounds["alloc"].append(cpu_per_call(python_allocating))
    cpp, py_in_place, py_alloc = (statistics.median(rounds[k]) for k in ("cpp", "in_place", "alloc"))
    pinv = cpu_per_call(numpy_pinv)
    result = {
        "problem": f"fig6a: {arms.dof} joints, {arms.num_points} points, J {arms.rows} x {arms.dof}",
        "cpp_ns": cpp * 1e9,
        "python_in_place_ns": py_in_place * 1e9,
        "python_allocating_ns": py_alloc * 1e9,
        "overhead_in_place_ns": (py_in_place - cpp) * 1e9,
        "overhead_allocating_ns": (py_alloc - cpp) * 1e9,
        "numpy_pinv_ns": pinv * 1e9,
    }
    if "--json" in sys.argv:
        print(json.dumps(result, indent=1))
        return
    print(result["problem"])
    for key in ("cpp_ns", "python_in_place_ns", "python_allocating_ns", "overhead_in_place_ns",
                "overhead_allocating_ns", "numpy_pinv_ns"):
        print(f"  {key:24s} {result[key] / 1000:8.3f} us")


if __name__ == "__main__":
    main()
