"""The paper's Fig. 6(a): plan scenarios/fig6a.yaml and draw the arm at intervals, the obstacles
and the end-point's trace into a PNG.

Run: PYTHONPATH=build/python python3 examples/python/fig6a_plan.py [out.png] [--planner local] [--every 8]
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

import varm  # noqa: E402

SCENARIO = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "fig6a.yaml"


def draw_obstacle(ax, obstacle):
    kind, points = obstacle.kind, obstacle.points
    if kind == varm.ObstacleKind.Circle:
        ax.add_patch(patches.Circle(points[0], obstacle.radius, color="0.6"))
    elif kind == varm.ObstacleKind.Polygon:
        ax.add_patch(patches.Polygon(points, closed=True, color="0.6"))
    else:  # a segment or a polyline: a wall
        ax.plot(points[:, 0], points[:, 1], color="0.4", linewidth=3)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", nargs="?", default="fig6a.png", help="the PNG to write (default fig6a.png)")
    parser.add_argument("--scenario", default=str(SCENARIO))
    parser.add_argument("--planner", default="local", choices=["local", "null_space", "hybrid", "global"])
    parser.add_argument("--every", type=int, default=8, help="draw the arm every this many waypoints")
    args = parser.parse_args()

    result = varm.plan(args.scenario, planner=args.planner)  # the dict of `varm plan --json`
    scenario = varm.load_scenario(args.scenario)               # for the arm and the obstacles
    kin = varm.Kinematics(scenario.arms)
    path = result["path"]

    fig, ax = plt.subplots(figsize=(6, 6))
    for obstacle in scenario.obstacles:
        draw_obstacle(ax, obstacle)
    picked = list(range(0, len(path), max(1, args.every)))
    if picked[-1] != len(path) - 1:
        picked.append(len(path) - 1)
    for i in picked:
        kin.compute_positions(path[i])
        joints = kin.joint_positions  # 3 x (m + 1), a view: plotted before the next compute
        last = i == len(path) - 1
        ax.plot(joints[0], joints[1], "-o", color="C0", alpha=1.0 if last else 0.3,
                markersize=3, linewidth=2 if last else 1)
    kin.compute_positions(path[-1])
    ax.plot(kin.points[0, :-1], kin.points[1, :-1], "x", color="C3", label="virtual end-points (last)")
    trace = result["end_point"]
    ax.plot(trace[:, 0], trace[:, 1], "-", color="C1", label="end-point trace")
    ax.plot(*result["goal"], "*", color="C2", markersize=12, label="goal")
    ax.set_aspect("equal")
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(f"{result['scenario']}: {args.planner}, {result['status']}, {result['steps']} steps, "
                 f"end error {1000 * result['end_error']:.2f} mm", fontsize=9)
    fig.savefig(args.output, dpi=100)
    print(f"{result['scenario']}: {result['status']}, {result['steps']} steps, end error "
          f"{1000 * result['end_error']:.2f} mm, min clearance {1000 * result['min_clearance']:.2f} mm")
    print(f"wrote {args.output}")
    return 0 if result["reached"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
