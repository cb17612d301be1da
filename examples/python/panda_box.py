"""The Panda-like arm of robots/panda.urdf reaches around a box: a scenario built as a dict in Python.

A box 30 cm high stands between the arm's ready pose and a goal 15 cm above the ground behind it.
The virtual-arm planner alone (local) gets around the box but ends in a deadlock before the goal
tolerance; the hybrid planner then goes on with goal configurations and OMPL (docs/PLANNER.md).
Run: PYTHONPATH=build/python python3 examples/python/panda_box.py
"""
import pathlib

import numpy as np

import varm

URDF = pathlib.Path(__file__).resolve().parents[2] / "robots" / "panda.urdf"

SCENARIO = {
    "name": "panda-around-a-box",
    "arm": {
        "urdf": str(URDF),  # a dict's relative paths are taken from the working directory: give it whole
        "base_link": "panda_link0",
        "tip_link": "panda_hand_tcp",
        "link_radius": 0.04,                            # every link a 4 cm capsule
        "ignore_self_pairs": [[2, 4], [4, 7], [5, 7]],  # always within 4 cm of each other (scenarios/bench3d)
    },
    # Virtual points along the arm (scenarios/bench3d's); the TCP is added as the last point.
    "points": [{"link": 2, "at": 0.5}, {"joint": 3}, {"link": 3, "at": 0.5}, {"joint": 4},
               {"link": 4, "at": 0.5}, {"joint": 5}, {"link": 6, "at": 0.5}, {"joint": 7},
               {"link": 7, "at": 0.5}],
    "task": ["x", "y", "z"],
    "start": [0, -0.785, 0, -2.356, 0, 1.571, 0.785],  # rad, the ready pose
    "goal": [0.6, 0.0, 0.15],                          # m, in panda_link0's frame, behind the box
    "obstacles": [
        {"ground": {"z": 0}},
        {"box": {"center": [0.45, 0.0, 0.15], "size": [0.08, 0.5, 0.3]}},
    ],
}


def main():
    scenario = varm.load_scenario(SCENARIO)  # validated: a bad key raises varm.InputError naming it
    world = scenario.world()
    print(f"{scenario.name}: {scenario.arms.dof} joints, {scenario.arms.num_points} points, "
          f"start clearance {1000 * world.clearance(scenario.arms, scenario.start):.1f} mm")
    reached = False
    for planner in ("local", "hybrid"):
        result = varm.plan(SCENARIO, planner=planner, time_limit=5, seed=1)
        tcp = result["end_point"][-1]
        print(f"  {planner:6s}: {result['status']}, {result['steps']} steps, "
              f"end error {1000 * result['end_error']:.2f} mm, min clearance {1000 * result['min_clearance']:.2f} mm, "
              f"TCP at {np.round(tcp, 3)}")
        reached = result["reached"]
    return 0 if reached else 1


if __name__ == "__main__":
    raise SystemExit(main())
