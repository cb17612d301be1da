"""The Dask driver of `varm bench-plan --scheduler ADDRESS` (docs/BATCH.md):

    python3 -m varm._dask_bench bench-plan --scheduler ADDRESS --varm EXE -- ARGS

Task numbers on standard input (all of them first), each task's JSON line on standard output as
it ends. On the workers, each thread keeps one `EXE ARGS` process (`varm bench-plan ...
--worker`: it reads the scenes once) and hands it task numbers.
"""
import json

from varm.batch import _as_finished, connect

_bench_workers = {}


def _bench_task(exe, args, task):
    import subprocess
    import threading
    key = (exe, tuple(args), threading.get_ident())
    for attempt in range(2):  # a worker process that died is started again, once
        child = _bench_workers.get(key)
        if child is None or child.poll() is not None:
            child = subprocess.Popen([exe, *args], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
            _bench_workers[key] = child
        try:
            child.stdin.write(f"{task}\n")
            child.stdin.flush()
            line = child.stdout.readline()
        except (BrokenPipeError, OSError):
            line = ""
        if line.endswith("\n"):
            return line
        child.kill()
        child.wait()
    raise RuntimeError(f"varm bench-plan --worker ended without answering task {task} (exit code {child.returncode})")


def _bench_main(argv):
    import argparse
    import sys
    parser = argparse.ArgumentParser(prog="python3 -m varm._dask_bench bench-plan")
    parser.add_argument("--scheduler", required=True)
    parser.add_argument("--varm", required=True)
    parser.add_argument("args", nargs=argparse.REMAINDER)
    a = parser.parse_args(argv)
    args = a.args[1:] if a.args[:1] == ["--"] else a.args
    tasks = [int(line) for line in sys.stdin if line.strip()]
    try:
        client = connect(a.scheduler)
    except (ValueError, ImportError) as e:
        print(f"varm: error: --scheduler: {e}", file=sys.stderr)
        return 2
    # By reference (run as __main__, the function would be pickled by value, with a fresh cache).
    from varm._dask_bench import _bench_task as task_function
    with client:
        calls = ((task, task_function, (a.varm, args, task)) for task in tasks)
        for task, finished, result in _as_finished(client, calls):
            if finished:
                line = result
            else:  # the task's error line (KilledWorker after the scheduler's retries, ...); the batch goes on
                line = json.dumps({"task": task, "status": "error", "success": False, "check_passed": False,
                                   "error": f"{type(result).__name__}: {result}"}) + "\n"
            sys.stdout.write(line)
            sys.stdout.flush()
    return 0


if __name__ == "__main__":
    import sys
    if sys.argv[1:2] != ["bench-plan"]:
        print("usage: python3 -m varm._dask_bench bench-plan --scheduler ADDRESS --varm EXE -- ARGS", file=sys.stderr)
        sys.exit(2)
    sys.exit(_bench_main(sys.argv[2:]))
