#!/usr/bin/env python3
"""Issue 30's targets on the bench3d Panda plans, with the CLI: each scene
planned and timed twice (time-optimal, trapezoid baseline), then followed by
`varm simulate` with gravity (eq. 17 plus feed-forward).

  python3 bench/trajectory_targets.py [--varm build/varm] [--scenes GLOB] [--planner hybrid]

Prints one row per scene and the medians. The Panda's limits are MoveIt's
(robots/panda_joint_limits.yaml); velocity from the URDF."""
import argparse, glob, json, os, statistics, subprocess, sys, tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser()
ap.add_argument("--varm", default=os.path.join(root, "build", "varm"))
ap.add_argument("--scenes", default=os.path.join(root, "scenarios", "bench3d", "panda-*.yaml"))
ap.add_argument("--planner", default="hybrid")
ap.add_argument("--max-deviation", type=float, default=None)
ap.add_argument("--gains", default=None, help="simulation.gains as YAML, e.g. '{k: 40, b: 4}'")
args = ap.parse_args()
limits = os.path.join(root, "robots", "panda_joint_limits.yaml")
work = tempfile.mkdtemp(prefix="varm-trajectory-targets-")


def scenario(path, extra):
    text = open(path).read()
    # The scene's relative paths made absolute (the copy lives in a temporary folder).
    text = text.replace("../../robots/", os.path.join(root, "robots") + "/")
    return text + "\n" + extra + "\n"


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


rows = []
violations = {"qd": 0, "qdd": 0}
peak = {"qd": 0.0, "qdd": 0.0}
for path in sorted(glob.glob(args.scenes)):
    name = os.path.splitext(os.path.basename(path))[0]
    dev = "" if args.max_deviation is None else f", max_deviation: {args.max_deviation}"
    out = {}
    for method in ("time_optimal", "trapezoid"):
        s = os.path.join(work, f"{name}-{method}.yaml")
        open(s, "w").write(scenario(path, f"limits: {{file: {limits}}}\ntrajectory: {{method: {method}{dev}}}"))
        t = os.path.join(work, f"{name}-{method}.json")
        code, _, err = run([args.varm, "plan", s, "--planner", args.planner, "--trajectory", t,
                            "--json", os.path.join(work, f"{name}-{method}-plan.json")])
        if code != 0:
            print(f"{name}: plan ({method}) exit {code}: {err.strip().splitlines()[-1] if err.strip() else ''}")
            break
        plan = json.load(open(os.path.join(work, f"{name}-{method}-plan.json")))
        out[method] = (t, plan["trajectory"]["duration"], len(plan["path"]))
        # Every sample within the limits (1e-9 relative).
        tj = json.load(open(t))
        for key, lim in (("qd", tj["limits"]["velocity"]), ("qdd", tj["limits"]["acceleration"])):
            worst = max(abs(v) / l for row in tj[key] for v, l in zip(row, lim))
            violations[key] += worst > 1 + 1e-9
            peak[key] = max(peak[key], worst)
    if len(out) < 2:
        continue
    gains = f", gains: {args.gains}" if args.gains else ""
    sim = os.path.join(work, f"{name}-follow.yaml")
    open(sim, "w").write(scenario(path, f"simulation: {{follow: {out['time_optimal'][0]}, gravity: true{gains}}}"))
    code, _, err = run([args.varm, "simulate", sim, "--json", os.path.join(work, f"{name}-follow.json")])
    f = json.load(open(os.path.join(work, f"{name}-follow.json")))["follow"] if code in (0, 1) else {}
    effort = [p / e if e else 0.0 for p, e in zip(f.get("peak_torques", []), f.get("effort_limits", []))]
    rows.append(dict(name=name, waypoints=out["time_optimal"][2], optimal=out["time_optimal"][1],
                     trapezoid=out["trapezoid"][1], followed=f.get("followed", False),
                     tool_error=f.get("max_tool_error", float("nan")), effort=max(effort) if effort else float("nan"),
                     status=json.load(open(os.path.join(work, f"{name}-follow.json"))).get("status", f"exit {code}")
                     if code in (0, 1) else f"exit {code}"))

print("| scene | waypoints | time-optimal s | trapezoid s | ratio | followed | max tool error mm | peak torque / effort |")
print("| --- | ---: | ---: | ---: | ---: | --- | ---: | ---: |")
for r in rows:
    print(f"| {r['name']} | {r['waypoints']} | {r['optimal']:.3f} | {r['trapezoid']:.3f} | {r['optimal'] / r['trapezoid']:.3f} | "
          f"{r['status']} | {1000 * r['tool_error']:.2f} | {r['effort']:.2f} |")
if rows:
    ratios = [r["optimal"] / r["trapezoid"] for r in rows]
    print(f"\n{len(rows)} plans: median duration ratio {statistics.median(ratios):.3f} (max {max(ratios):.3f}); "
          f"followed {sum(r['followed'] for r in rows)}/{len(rows)}; median tool error "
          f"{1000 * statistics.median(r['tool_error'] for r in rows):.2f} mm, max {1000 * max(r['tool_error'] for r in rows):.2f} mm; "
          f"max peak torque / effort {max(r['effort'] for r in rows):.2f}")
    print(f"trajectories beyond a limit: velocity {violations['qd']}, acceleration {violations['qdd']} "
          f"(largest |qd| / limit {peak['qd']:.12f}, |qdd| / limit {peak['qdd']:.12f})")
