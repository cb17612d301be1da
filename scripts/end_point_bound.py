#!/usr/bin/env python3
"""Lower bounds on the end-point path length of the benchmark scenes.

For every scenario of a folder (varm's YAML), two bounds on the length of any
collision-free end-point path from the start's end-point to the goal:

  straight  the straight-line distance;
  around    the shortest path of a point around the obstacles (visibility
            graph over the obstacles' vertices; a circle is replaced by its
            inscribed 64-gon, which only shortens paths, so this stays a lower
            bound). The arm's reach and its other links are ignored, which
            also only shortens paths.

With --runs JSONL (varm bench-plan's records) it adds, per scene, the
end-point lengths of the planners and which share of RRTConnect's length a
30% shorter path would be, against the bound.

    scripts/end_point_bound.py scenarios/bench --runs docs/planning_runs.jsonl
"""
import argparse
import glob
import heapq
import json
import math
import os
import statistics

import yaml


def end_point(arm, q):
    planar = arm["planar"]
    links = planar["links"]
    if isinstance(links, dict):
        links = [{"length": links["length"]}] * links["count"]
    x, y = planar.get("base", [0.0, 0.0])
    phi = 0.0
    for link, angle in zip(links, q):
        phi += angle
        x += link["length"] * math.cos(phi)
        y += link["length"] * math.sin(phi)
    return (x, y)


THICK = 1e-4  # m


def thicken(pts, h):
    """A polyline as a thin polygon: offset by h to both sides (mitred), capped."""
    def normal(a, b):
        dx, dy = b[0] - a[0], b[1] - a[1]
        n = math.hypot(dx, dy)
        return (-dy / n, dx / n), (dx / n, dy / n)
    left, right = [], []
    for i, p in enumerate(pts):
        if i == 0:
            (nx, ny), (tx, ty) = normal(pts[0], pts[1])
            p = (p[0] - h * tx, p[1] - h * ty)
        elif i == len(pts) - 1:
            (nx, ny), (tx, ty) = normal(pts[-2], pts[-1])
            p = (p[0] + h * tx, p[1] + h * ty)
        else:
            (ax, ay), _ = normal(pts[i - 1], p)
            (bx, by), _ = normal(p, pts[i + 1])
            mx, my = ax + bx, ay + by
            k = 2 / (mx * mx + my * my)  # miter: h / cos(half the turn)
            nx, ny = mx * k, my * k
        left.append((p[0] + h * nx, p[1] + h * ny))
        right.append((p[0] - h * nx, p[1] - h * ny))
    return left + right[::-1]


def obstacle_edges(scene):
    """Edges (pairs of points) and solid polygons (vertex lists) of the obstacles."""
    edges, solids = [], []
    for o in scene.get("obstacles", []):
        if "circle" in o:
            (cx, cy), r = o["circle"]["center"], o["circle"]["radius"]
            n = 64
            poly = [(cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n)) for i in range(n)]
            solids.append(poly)
            edges += [(poly[i], poly[(i + 1) % n]) for i in range(n)]
        elif "polygon" in o:
            poly = [tuple(p) for p in o["polygon"]]
            solids.append(poly)
            edges += [(poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly))]
        else:
            # Zero thickness: thickened by THICK (the final check needs 2 mm of
            # clearance anyway), so that a path cannot pass through a vertex.
            pts = [tuple(p) for p in (o["segment"] if "segment" in o else o["polyline"])]
            poly = thicken(pts, THICK)
            solids.append(poly)
            edges += [(poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly))]
    return edges, solids


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def segment_distance(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    n = dx * dx + dy * dy
    t = 0.0 if n == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / n))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


def inside(poly, p, tol=1e-8):
    """Inside a simple polygon (even-odd rule) by more than tol: a point on the
    boundary, where a path along a thin polygon's edge runs, is not inside
    (without the tolerance, rounding blocked such paths and the bound came out
    too high on the channels)."""
    c = False
    for i in range(len(poly)):
        u, v = poly[i], poly[i - 1]
        if (u[1] > p[1]) != (v[1] > p[1]):
            x = u[0] + (p[1] - u[1]) * (v[0] - u[0]) / (v[1] - u[1])
            if p[0] < x:
                c = not c
    return c and min(segment_distance(p, poly[i], poly[i - 1]) for i in range(len(poly))) > tol


def visible(p, q, edges, solids, eps=1e-9):
    """Whether segment pq crosses no obstacle edge and enters no solid."""
    ts = [0.0, 1.0]
    d = (q[0] - p[0], q[1] - p[1])
    for a, b in edges:
        d1, d2 = cross(p, q, a), cross(p, q, b)
        d3, d4 = cross(a, b, p), cross(a, b, q)
        if ((d1 > eps and d2 < -eps) or (d1 < -eps and d2 > eps)) and \
           ((d3 > eps and d4 < -eps) or (d3 < -eps and d4 > eps)):
            return False  # a proper crossing
        # Touching points split pq; the pieces' midpoints are tested below.
        den = d[0] * (b[1] - a[1]) - d[1] * (b[0] - a[0])
        if abs(den) > eps:
            t = ((a[0] - p[0]) * (b[1] - a[1]) - (a[1] - p[1]) * (b[0] - a[0])) / den
            if 0 < t < 1:
                ts.append(t)
    ts.sort()
    for t0, t1 in zip(ts, ts[1:]):
        if t1 - t0 < 1e-12:
            continue
        m = (t0 + t1) / 2
        mp = (p[0] + d[0] * m, p[1] + d[1] * m)
        if any(inside(s, mp) for s in solids):
            return False
    return True


def shortest_around(start, goal, edges, solids):
    nodes = [start, goal] + sorted({pt for e in edges for pt in e})
    n = len(nodes)
    dist = [math.inf] * n
    dist[0] = 0.0
    heap = [(0.0, 0)]
    done = [False] * n
    while heap:
        dd, i = heapq.heappop(heap)
        if done[i]:
            continue
        done[i] = True
        if i == 1:
            return dd
        for j in range(n):
            if done[j]:
                continue
            w = math.dist(nodes[i], nodes[j])
            if dd + w < dist[j] and visible(nodes[i], nodes[j], edges, solids):
                dist[j] = dd + w
                heapq.heappush(heap, (dist[j], j))
    return math.inf


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder")
    ap.add_argument("--runs", help="varm bench-plan JSON lines")
    args = ap.parse_args()
    runs = {}
    if args.runs:
        for line in open(args.runs):
            r = json.loads(line)
            runs.setdefault(r["scene"], {})[r["planner"]] = r.get("end_length")
    print("| scene | straight m | around m | local m | rrt_connect m | hybrid m | hybrid / rrt | bound / rrt |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    ratios, bound_ratios, totals = [], [], [0.0, 0.0, 0.0]
    for path in sorted(glob.glob(os.path.join(args.folder, "*.yaml"))):
        scene = yaml.safe_load(open(path))
        name = os.path.splitext(os.path.basename(path))[0]
        s = end_point(scene["arm"], scene["start"])
        g = tuple(scene["goal"])
        edges, solids = obstacle_edges(scene)
        straight = math.dist(s, g)
        around = shortest_around(s, g, edges, solids)
        r = runs.get(name, {})
        fmt = lambda v: "-" if v is None else f"{v:.2f}"
        rrt, hyb = r.get("rrt_connect"), r.get("hybrid")
        ratio = bound = "-"
        if rrt:
            bound = f"{around / rrt:.2f}"
            if hyb:
                ratio = f"{hyb / rrt:.2f}"
                ratios.append(hyb / rrt)
                bound_ratios.append(around / rrt)
                totals[0] += hyb
                totals[1] += rrt
                totals[2] += around
        print(f"| {name} | {straight:.2f} | {around:.2f} | {fmt(r.get('local'))} | {fmt(rrt)} | {fmt(hyb)} | {ratio} | {bound} |")
    if ratios:
        print(f"\nscenes both solved: {len(ratios)}; median hybrid/rrt {statistics.median(ratios):.3f}; "
              f"median bound/rrt {statistics.median(bound_ratios):.3f}; "
              f"scenes where the bound exceeds 0.7 of rrt: {sum(b > 0.7 for b in bound_ratios)}; "
              f"in total: hybrid/rrt {totals[0] / totals[1]:.3f}, bound/rrt {totals[2] / totals[1]:.3f}")


if __name__ == "__main__":
    main()
