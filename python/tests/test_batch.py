"""varm.batch and `varm bench-plan --jobs/--scheduler/--resume` (docs/BATCH.md): the same results
serially, in processes and on a Dask cluster; a killed worker, Ctrl-C and a failing problem lose
nothing; an out of another batch is refused; duplicates stay distinct."""
import json
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import varm
from support import ROOT, EXECUTABLE, assert_identical, run_cli

distributed = pytest.importorskip("distributed", reason="Dask's distributed (Debian python3-distributed)")

# 2 planar scenes whose hybrid runs end far inside their 5 s limit (about 1 ms locally, and 40 ms
# through the global phase), so that their results cannot depend on the machine's load: the
# first two *-00 scenes took 5 s (channel-00, to its limit) and 0.4-2.2 s (passage-00, whose path
# changed when a loaded machine left the shortening less time).
BENCH = [str(ROOT / "scenarios" / "bench" / name) for name in ("random-00.yaml", "random-01.yaml")]
PLANAR = {  # the paper's five-link arm and one circle (docs/PYTHON.md's example)
    "arm": {"planar": {"links": {"count": 5, "length": 0.4}}},
    "points": [{"link": k, "at": 0.5} for k in range(1, 6)],
    "start": [0.3, 0.3, 0.3, 0.3, 0.3], "goal": [0.3, 1.4],
    "obstacles": [{"circle": {"center": [0.6, 1.05], "radius": 0.12}}],
}
# A two-link arm whose first link cannot turn (test_interrupt.py): the global planner searches
# until its time limit, so each problem takes that long.
BLOCKED = {
    "arm": {"planar": {"links": {"count": 2, "length": 0.5}}}, "points": [], "task": ["x", "y"],
    "start": [0.0, 0.0], "goal": [-0.8, 0.0],
    "obstacles": [{"circle": {"center": [0, 0.3], "radius": 0.2}}, {"circle": {"center": [0, -0.3], "radius": 0.2}}],
}


def problems():
    """Paths and dicts, a duplicate among them."""
    moved = dict(PLANAR, goal=[0.2, 1.45])
    return BENCH + [PLANAR, moved, BENCH[0]]


def without_times(value):
    """value without the entries that measure time (time_ms, goal_ms, ...) at any depth."""
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if not k.endswith("_ms")}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def by_index(results):
    results = list(results)
    indices = [r["index"] for r in results]
    assert sorted(indices) == list(range(len(indices))), f"every problem exactly once: {sorted(indices)}"
    return [without_times(r) for r in sorted(results, key=lambda r: r["index"])]


def read_lines(path):
    text = pathlib.Path(path).read_text()
    assert text.endswith("\n")
    lines = [json.loads(line) for line in text.splitlines()]
    return lines[0], lines[1:]


@pytest.fixture(scope="module")
def cluster():
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        with Client(c) as client:
            yield c, client


def test_serial_processes_and_a_dask_cluster_give_the_same_results(cluster):
    _, client = cluster
    options = dict(planner="hybrid", time_limit=5.0, seed=7)
    serial = by_index(varm.batch.plan(problems(), **options))
    assert_identical(serial, by_index(varm.batch.plan(problems(), jobs=2, **options)), "jobs=2")
    assert_identical(serial, by_index(varm.batch.plan(problems(), client=client, **options)), "dask")
    # The same dict as varm.plan, with index, problem and seed added (seed + index).
    for r, p in zip(serial, problems()):
        assert r["seed"] == 7 + r["index"]
        assert r["problem"] == (p if isinstance(p, str) else r["index"])
        alone = without_times(varm.plan(p, planner="hybrid", time_limit=5.0, seed=r["seed"]))
        assert_identical({k: v for k, v in r.items() if k not in ("index", "problem", "seed")}, alone)


def test_duplicates_are_kept_with_distinct_identities_and_chunks_change_nothing(cluster):
    _, client = cluster
    same = [PLANAR, PLANAR, BENCH[1], BENCH[1], dict(PLANAR, goal=[0.2, 1.45])]
    results = by_index(varm.batch.plan(same, planner="local"))
    assert [r["index"] for r in results] == [0, 1, 2, 3, 4]
    assert [r["problem"] for r in results] == [0, 1, BENCH[1], BENCH[1], 4]
    assert len({r["seed"] for r in results}) == 5
    assert_identical(results, by_index(varm.batch.plan(same, planner="local", client=client, chunk=2)), "chunk=2")


def test_a_problem_that_errs_is_reported_and_the_batch_goes_on(tmp_path):
    bad = dict(PLANAR, start=[0.3, 0.3])  # 2 values for 5 joints
    out = tmp_path / "runs.jsonl"
    results = by_index(varm.batch.plan([PLANAR, bad, str(tmp_path / "missing.yaml"), PLANAR], planner="local",
                                       jobs=2, out=out))
    assert [r["status"] == "error" for r in results] == [False, True, True, False]
    assert "start" in results[1]["error"] and results[1]["error_type"] == "InputError"
    assert "missing.yaml" in results[2]["error"]
    header, lines = read_lines(out)
    assert sorted(line["index"] for line in lines) == [0, 1, 2, 3]


def test_a_rerun_with_the_same_out_skips_what_is_done_and_drops_a_cut_line(tmp_path):
    out = tmp_path / "runs.jsonl"
    first = by_index(varm.batch.plan(problems(), planner="local", out=out))
    assert list(varm.batch.plan(problems(), planner="local", out=out)) == []  # all done
    header, lines = read_lines(out)
    assert header["varm_batch"] == 1 and header["problems"] == len(problems())
    # A run killed after 3 lines, in the middle of the 4th.
    text = out.read_text().splitlines(keepends=True)
    out.write_text("".join(text[:4]) + text[4][: len(text[4]) // 2])
    again = list(varm.batch.plan(problems(), planner="local", out=out))
    assert sorted(r["index"] for r in again) == list(range(3, len(problems())))
    _, lines = read_lines(out)
    assert_identical(first, by_index(varm._arrays(line) for line in lines), "resumed file")


@pytest.mark.parametrize("change, named", [
    (dict(seed=2), "seed"), (dict(planner="global"), "option planner"),
    (dict(problems=problems()[:-1]), "number of problems"), (dict(problems=problems()[::-1]), "the problems")])
def test_an_out_of_another_batch_is_refused_naming_the_mismatch(tmp_path, change, named):
    out = tmp_path / "runs.jsonl"
    list(varm.batch.plan(problems(), planner="local", out=out))
    before = out.read_bytes()
    args = dict(problems=problems(), planner="local", out=out)
    args.update(change)
    with pytest.raises(ValueError, match=named):
        list(varm.batch.plan(args.pop("problems"), **args))
    assert out.read_bytes() == before


def test_simulate_and_ik_batches():
    sims = by_index(varm.batch.simulate([ROOT / "scenarios/fig4a.yaml"] * 2, jobs=2))
    assert_identical(sims[0], dict(sims[1], index=0), "the same simulation")
    assert sims[0]["seed"] is None and sims[0]["problem"] == str(ROOT / "scenarios/fig4a.yaml")
    request = {"arm": {"planar": {"links": {"count": 3, "length": 0.5}}}, "target": [0.5, 0.6]}
    answers = by_index(varm.batch.ik([request, dict(request, target=[0.1, 0.9])], seed=3))
    assert [a["status"] for a in answers] == ["solved", "solved"] and [a["seed"] for a in answers] == [3, 4]


def test_react_batches_are_the_single_runs_in_processes_and_on_a_cluster(cluster):
    scene = ROOT / "scenarios/panda_moving_sphere.yaml"

    def untimed(r):  # step_time_us measures the machine; the rest is the run's
        return {k: v for k, v in without_times(r).items() if k != "step_time_us"}

    alone = {k: v for k, v in varm.react(scene).items() if k != "step_time_us"}
    serial = [untimed(r) for r in by_index(varm.batch.react([scene, scene]))]
    parallel = [untimed(r) for r in by_index(varm.batch.react([scene, scene], jobs=2))]
    dask = [untimed(r) for r in by_index(varm.batch.react([scene, scene], client=cluster[1]))]
    for runs in (parallel, dask):
        assert_identical(runs, serial, "react in processes and on a cluster against serially")
    assert serial[0]["seed"] is None and serial[0]["status"] == "goal reached"
    assert_identical(dict(serial[1], index=0), serial[0], "a duplicate runs alike")
    assert_identical({k: v for k, v in serial[0].items() if k not in ("index", "problem", "seed")},
                     without_times(alone), "a batch's record is varm.react's result")
    undamped = by_index(varm.batch.react([scene], damper=False))
    assert undamped[0]["status"] == varm.react(scene, damper=False)["status"] != "goal reached"


def _kill_one_after_first(results, pids):
    """The results of a batch, one of `pids()` killed (SIGKILL) once the first result came."""
    out = []
    for r in results:
        out.append(r)
        if len(out) == 1:
            os.kill(pids()[0], signal.SIGKILL)
    return out


def test_a_local_worker_killed_mid_run_loses_nothing():
    import psutil

    def workers():  # the pool's processes: the forkserver's children (not a LocalCluster's)
        return [c.pid for child in psutil.Process().children() if "forkserver" in " ".join(child.cmdline())
                for c in child.children()]
    results = _kill_one_after_first(varm.batch.plan([BLOCKED] * 6, planner="global", time_limit=0.3, jobs=2),
                                    workers)
    by_index(results)  # every problem exactly once
    assert all(r["status"] != "error" for r in results)


def test_a_dask_worker_killed_mid_run_loses_nothing(cluster, tmp_path):
    _, client = cluster
    pids = lambda: sorted(client.run(os.getpid).values())
    out = tmp_path / "runs.jsonl"
    results = _kill_one_after_first(
        varm.batch.plan([BLOCKED] * 8, planner="global", time_limit=0.3, client=client, out=out), pids)
    by_index(results)
    assert all(r["status"] != "error" for r in results)
    _, lines = read_lines(out)
    assert sorted(line["index"] for line in lines) == list(range(8))


CHILD = textwrap.dedent("""
    import json, sys
    import varm
    for r in varm.batch.plan([json.loads(sys.argv[1])] * 12, planner="global", time_limit=1.0,
                             jobs=int(sys.argv[3]) or None, out=sys.argv[2]):
        print(r["index"], flush=True)
""")


@pytest.mark.parametrize("jobs", [0, 2])
def test_ctrl_c_leaves_a_valid_file_that_a_rerun_completes(tmp_path, jobs):
    out = tmp_path / "runs.jsonl"
    child = subprocess.Popen([sys.executable, "-c", CHILD, json.dumps(BLOCKED), str(out), str(jobs)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    for _ in range(3):
        assert child.stdout.readline().strip().isdigit()
    child.send_signal(signal.SIGINT)
    _, err = child.communicate(timeout=120)
    assert child.returncode != 0 and "KeyboardInterrupt" in err
    header, lines = read_lines(out)  # every line whole
    assert 3 <= len(lines) < 12
    done = {line["index"] for line in lines}
    rest = list(varm.batch.plan([BLOCKED] * 12, planner="global", time_limit=1.0, jobs=2, out=out))
    assert {r["index"] for r in rest} == set(range(12)) - done
    _, lines = read_lines(out)
    assert sorted(line["index"] for line in lines) == list(range(12))


def test_a_scheduler_that_does_not_answer_is_a_clear_error():
    with pytest.raises(ValueError, match="no Dask scheduler answered at tcp://127.0.0.1:9"):
        varm.batch.connect("tcp://127.0.0.1:9", timeout=2)


# ---------------------------------------------------------------------------------------------
# varm bench-plan --jobs, --scheduler, --resume

def bench_records(path):
    header, lines = read_lines(path)
    return header, sorted((without_times(line) for line in lines), key=lambda r: r["task"])


def test_bench_plan_jobs_gives_the_serial_records_and_resumes(tmp_path):
    args = ["bench-plan", *BENCH, "--planners", "local,hybrid", "--runs", "2", "--time-limit", "5"]
    code, serial_table, err = run_cli(*args, "--jsonl", tmp_path / "serial.jsonl")
    assert code == 0, err
    serial = [without_times(json.loads(line)) for line in (tmp_path / "serial.jsonl").read_text().splitlines()]
    code, table, err = run_cli(*args, "--jobs", "2", "--jsonl", tmp_path / "jobs.jsonl")
    assert code == 0, err
    header, records = bench_records(tmp_path / "jobs.jsonl")
    assert header["kind"] == "bench-plan" and header["tasks"] == 8
    assert [r["task"] for r in records] == list(range(8))
    assert [{k: v for k, v in r.items() if k not in ("task", "seed")} for r in records] == serial
    assert [r["seed"] for r in records] == [1, 1, 2, 2] * 2
    strip = lambda t: [line for line in t.splitlines() if "|" in line][:2]  # the header rows: same columns
    assert strip(table) == strip(serial_table) and len(table.splitlines()) == len(serial_table.splitlines())
    # Cut after 5 runs, mid-line: --resume runs the other 3 and the file holds every run once.
    text = (tmp_path / "jobs.jsonl").read_text().splitlines(keepends=True)
    (tmp_path / "jobs.jsonl").write_text("".join(text[:6]) + text[6][:20])
    code, _, err = run_cli(*args, "--jobs", "2", "--resume", "--jsonl", tmp_path / "jobs.jsonl")
    assert code == 0, err
    assert bench_records(tmp_path / "jobs.jsonl")[1] == records
    # Another batch's file is refused, naming what differs, and left as it was.
    before = (tmp_path / "jobs.jsonl").read_bytes()
    code, _, err = run_cli(*args[:-1], "2.5", "--resume", "--jsonl", tmp_path / "jobs.jsonl")
    assert code == 2 and "time_limit" in err and "another batch" in err
    assert (tmp_path / "jobs.jsonl").read_bytes() == before


def test_bench_plan_on_a_dask_scheduler(cluster, tmp_path):
    c, _ = cluster
    args = ["bench-plan", *BENCH[:2], "--planners", "local,hybrid", "--time-limit", "5"]
    code, _, err = run_cli(*args, "--jobs", "1", "--jsonl", tmp_path / "local.jsonl")
    assert code == 0, err
    code, _, err = run_cli(*args, "--scheduler", c.scheduler_address, "--jsonl", tmp_path / "dask.jsonl")
    assert code == 0, err
    assert bench_records(tmp_path / "dask.jsonl") == bench_records(tmp_path / "local.jsonl")


def test_bench_plan_with_a_scheduler_that_does_not_answer_exits_two(tmp_path):
    code, _, err = run_cli("bench-plan", BENCH[0], "--planners", "local", "--scheduler", "tcp://127.0.0.1:9",
                           "--jsonl", tmp_path / "runs.jsonl")
    assert code == 2 and "no Dask scheduler answered at tcp://127.0.0.1:9" in err


def _bench_blocked(tmp_path, runs, time_limit="0.3"):
    scene = tmp_path / "blocked.json"
    scene.write_text(json.dumps(BLOCKED))
    return [str(EXECUTABLE), "bench-plan", str(scene), "--planners", "global", "--runs", str(runs),
            "--time-limit", time_limit, "--jobs", "2", "--jsonl", str(tmp_path / "runs.jsonl")]


def _wait_for_lines(path, n, child):
    """Until `path` holds n whole lines (bounded by polls, not by a clock)."""
    for _ in range(6000):
        if path.exists() and path.read_text().count("\n") >= n:
            return
        assert child.poll() is None, "the run ended first"
        time.sleep(0.02)
    raise AssertionError(f"{path} never held {n} lines")


def test_bench_plan_jobs_with_a_worker_killed_loses_nothing(tmp_path):
    import psutil
    child = subprocess.Popen(_bench_blocked(tmp_path, 8), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _wait_for_lines(tmp_path / "runs.jsonl", 2, child)
    workers = psutil.Process(child.pid).children()
    assert len(workers) == 2
    os.kill(workers[0].pid, signal.SIGKILL)
    _, err = child.communicate(timeout=300)
    assert child.returncode == 0, err
    _, records = bench_records(tmp_path / "runs.jsonl")
    assert [r["task"] for r in records] == list(range(8))
    assert all(r["status"] != "error" for r in records)


def test_bench_plan_ctrl_c_leaves_whole_lines_that_resume_completes(tmp_path):
    args = _bench_blocked(tmp_path, 10, "1.0")
    child = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _wait_for_lines(tmp_path / "runs.jsonl", 3, child)
    child.send_signal(signal.SIGINT)
    child.communicate(timeout=300)
    assert child.returncode != 0
    _, records = bench_records(tmp_path / "runs.jsonl")  # whole lines only
    assert 2 <= len(records) < 10
    code, _, err = run_cli(*args[1:], "--resume")
    assert code == 0, err
    _, records = bench_records(tmp_path / "runs.jsonl")
    assert [r["task"] for r in records] == list(range(10))
