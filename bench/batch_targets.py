"""Issue 32's targets (docs/BATCH.md has the run): throughput of 2 processes against 1 on
scenarios/bench3d, the per-task overhead of a local Dask cluster, and 10,000 small planar problems
through varm.batch.plan on a 2-worker cluster with the driver's memory measured along the way.

    PYTHONPATH=build/python /usr/bin/python3 bench/batch_targets.py [--quick]

Timings, so not a test: one run, on whatever else the machine is doing (its load is printed).
"""
import argparse
import json
import os
import pathlib
import resource
import subprocess
import sys
import tempfile
import time

import psutil

import varm

ROOT = pathlib.Path(__file__).resolve().parents[1]
VARM = os.environ.get("VARM_EXECUTABLE", str(ROOT / "build" / "varm"))


def load():
    return "load %.1f %.1f %.1f" % os.getloadavg()


def rss_mb(process=None):
    return (process or psutil.Process()).memory_info().rss / 2 ** 20


def throughput(quick):
    """bench3d: the CLI (--jobs 1 / 2) and varm.batch.plan (serial / jobs=2), problems per second; once
    with one run per scene (50 problems, about a second: the start of the workers and the longest
    problem weigh) and once with `runs` seeds per scene (a batch long enough to measure throughput)."""
    scenes = sorted(str(p) for p in (ROOT / "scenarios" / "bench3d").glob("*.yaml"))
    if quick:
        scenes = scenes[:6]
    for runs in (1, 2 if quick else 8):
        n = len(scenes) * runs
        print(f"bench3d: {len(scenes)} scenes x {runs} seeds = {n} problems, hybrid, time limit 5 s ({load()})")
        rates = {}
        with tempfile.TemporaryDirectory() as tmp:
            for jobs in (1, 2):
                start = time.perf_counter()
                subprocess.run([VARM, "bench-plan", *scenes, "--planners", "hybrid", "--time-limit", "5", "--runs",
                                str(runs), "--jobs", str(jobs), "--jsonl", f"{tmp}/cli{jobs}.jsonl"], check=True,
                               capture_output=True)
                wall = time.perf_counter() - start
                rates[f"cli {jobs}"] = n / wall
                print(f"  varm bench-plan --jobs {jobs}: {wall:.2f} s, {n / wall:.2f} problems/s; largest process so "
                      f"far {resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024:.0f} MB ({load()})")
        for jobs in (None, 2):
            start = time.perf_counter()
            done = sum(1 for _ in varm.batch.plan(scenes * runs, jobs=jobs, planner="hybrid", time_limit=5.0))
            wall = time.perf_counter() - start
            assert done == n
            rates[f"python {jobs or 1}"] = n / wall
            print(f"  varm.batch.plan jobs={jobs}: {wall:.2f} s, {n / wall:.2f} problems/s ({load()})")
        print(f"  speed-up, 2 processes against 1: CLI {rates['cli 2'] / rates['cli 1']:.2f}x, "
              f"Python {rates['python 2'] / rates['python 1']:.2f}x")


def tiny_requests(n):
    base = {"arm": {"planar": {"links": {"count": 3, "length": 0.5}}}}
    return [dict(base, target=[0.5 + 0.2 * ((i % 10) / 10), 0.6]) for i in range(n)]


PLANAR = {"arm": {"planar": {"links": {"count": 5, "length": 0.4}}},
          "points": [{"link": k, "at": 0.5} for k in range(1, 6)],
          "start": [0.3, 0.3, 0.3, 0.3, 0.3],
          "obstacles": [{"circle": {"center": [0.6, 1.05], "radius": 0.12}}]}


def planar_problem(i):
    """Problem i of the 10,000: the paper's five-link arm, one circle, goals on a 10 x 10 grid."""
    return dict(PLANAR, goal=[0.1 + 0.04 * (i % 10), 1.3 + 0.02 * ((i // 10) % 10)])


class ListOf:
    """A sequence that makes its problems when asked (len and indexing): none held."""

    def __init__(self, n, make):
        self.n, self.make = n, make

    def __len__(self):
        return self.n

    def __getitem__(self, i):
        if not 0 <= i < self.n:
            raise IndexError(i)
        return self.make(i)


def dask_runs(quick):
    from distributed import Client, LocalCluster
    n_overhead = 500 if quick else 2000
    n_many = 1000 if quick else 10000
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        requests = tiny_requests(n_overhead)
        list(varm.batch.ik(requests[:50], client=client))  # warm the workers
        start = time.perf_counter()
        serial = sum(1 for _ in varm.batch.ik(requests))
        t_serial = time.perf_counter() - start
        print(f"Dask overhead, {n_overhead} tiny ik problems: serial {1e3 * t_serial / n_overhead:.3f} ms each "
              f"({load()})")
        # Dask's own cost: a task that does nothing, submitted and gathered as varm.batch does.
        from distributed import as_completed
        start = time.perf_counter()
        for future, _ in as_completed([client.submit(int, i, pure=False) for i in range(n_overhead)],
                                      with_results=True):
            future.release()
        t_noop = time.perf_counter() - start
        print(f"  no-op tasks: {1e3 * t_noop / n_overhead:.2f} ms wall each, "
              f"{1e3 * 2 * t_noop / n_overhead:.2f} ms per task per worker ({load()})")
        for chunk in (1, 10, 100):
            start = time.perf_counter()
            on_dask = sum(1 for _ in varm.batch.ik(requests, client=client, chunk=chunk))
            t_dask = time.perf_counter() - start
            assert serial == on_dask == n_overhead
            per_task = (2 * t_dask - t_serial) / (n_overhead / chunk)  # worker time per task beyond its problems'
            print(f"  varm.batch.ik chunk={chunk}: {1e3 * t_dask / n_overhead:.3f} ms wall per problem; overhead "
                  f"{1e3 * per_task:.2f} ms per task per worker, {1e3 * per_task / chunk:.3f} ms per problem ({load()})")

        problems = ListOf(n_many, planar_problem)
        peak = rss_mb()
        before = peak
        start = time.perf_counter()
        statuses = {}
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / "runs.jsonl"
            for k, r in enumerate(varm.batch.plan(problems, client=client, out=out, planner="local", chunk=20)):
                statuses[r["status"]] = statuses.get(r["status"], 0) + 1
                if k % 200 == 0:
                    peak = max(peak, rss_mb())
            wall = time.perf_counter() - start
            peak = max(peak, rss_mb())
            size = out.stat().st_size
        workers = client.run(lambda: psutil.Process().memory_info().rss / 2 ** 20)
        print(f"{n_many} planar problems (local planner, chunk=20) on a 2-worker cluster: {wall:.1f} s, "
              f"{1e3 * wall / n_many:.2f} ms per problem wall; statuses {statuses}; out {size / 2 ** 20:.1f} MB "
              f"({size / n_many / 1024:.1f} KB per line)")
        print(f"  driver RSS {before:.0f} MB before, {peak:.0f} MB at most during the run "
              f"(max RSS of the process {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB); "
              f"workers' RSS {sorted(round(v) for v in workers.values())} MB ({load()})")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="fewer problems (a check that it runs)")
    parser.add_argument("--only", choices=["throughput", "dask"])
    a = parser.parse_args()
    print(f"varm {varm.__version__}, {os.cpu_count()} cores, {load()}")
    if a.only in (None, "throughput"):
        throughput(a.quick)
    if a.only in (None, "dask"):
        dask_runs(a.quick)


if __name__ == "__main__":
    sys.exit(main())
