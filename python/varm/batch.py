"""Many problems: varm.plan, varm.simulate, varm.ik and varm.react over a list of problems, serially, in
local processes or on a Dask cluster (docs/BATCH.md).

    for r in varm.batch.plan(problems, client=None, jobs=None, out=None, seed=1, **plan_options):
        ...

yields each problem's result (the dict varm.plan gives) with "index" (its position in the
list), "problem" (its path, or its index for a dict) and "seed" (seed + index) added, as the
problems finish. A problem that fails yields {"index", "problem", "seed", "status": "error",
"error": message, "error_type"} and the batch goes on. With `out`, every result is one JSON
line of that file, flushed whole as it comes, after a first line that names the batch; a rerun
with the same `out` runs only the problems it does not hold yet, and an `out` of another batch
is refused (ValueError naming what differs).
"""
import hashlib
import itertools
import json
import multiprocessing
import multiprocessing.connection
import os
import signal

import varm

__all__ = ["plan", "simulate", "ik", "react", "BATCH_FORMAT"]

BATCH_FORMAT = 1  # the header's "varm_batch": the version of this file layout
MAX_ATTEMPTS = 3  # a problem whose worker process dies this many times is reported as an error
_SEED_MODULUS = 2 ** 32  # the planners' seeds are unsigned 32-bit


# ---------------------------------------------------------------------------------------------
# One problem (runs in the worker: a local process, a Dask worker, or the caller itself)

def _jsonable(value):
    """A result dict as JSON values: arrays as lists, nan and infinities as null (as the CLI writes)."""
    import numpy as np
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return _jsonable(value.tolist())
    if isinstance(value, np.generic):
        return _jsonable(value.item())
    if isinstance(value, float) and (value != value or value in (float("inf"), float("-inf"))):
        return None
    return value


def _identity(problem, index):
    return os.fspath(problem) if isinstance(problem, (str, os.PathLike)) else index


def _run(kind, problem, index, seed, options):
    """The JSON line (text, with its newline) of one problem: its result, or its error."""
    head = {"index": index, "problem": _identity(problem, index), "seed": seed}
    try:
        if kind == "plan":
            body = varm.plan(problem, seed=seed, **options)
        elif kind == "simulate":
            body = varm.simulate(problem)
        elif kind == "react":
            body = varm.react(problem, **options)
        elif kind == "ik":
            if isinstance(problem, dict) and seed is not None:
                problem = dict(problem, random_seed=seed)
            answers = varm.ik(problem)
            body = {"answers": answers} if isinstance(answers, list) else answers
        else:
            raise ValueError("unknown kind " + repr(kind))
        record = dict(head, **{k: v for k, v in body.items() if k not in head})
    except Exception as e:  # noqa: BLE001 - every failure of a problem is its line, not the batch's end
        record = dict(head, status="error", error=str(e), error_type=type(e).__name__)
    return json.dumps(_jsonable(record), allow_nan=False) + "\n"


def _task_seed(kind, problem, seed, index):
    """The seed of problem `index`: seed + index (mod 2^32); None where the run has none to take
    (simulate and react; ik from a file, which keeps its own random_seed; ik of a dict with random_seed)."""
    if kind in ("simulate", "react") or (kind == "ik" and (not isinstance(problem, dict) or "random_seed" in problem)):
        return None
    return (int(seed) + index) % _SEED_MODULUS


# ---------------------------------------------------------------------------------------------
# The batch's identity

def _problem_digest(problem):
    """sha256 of a problem: a dict's canonical JSON, or a path and its file's bytes."""
    h = hashlib.sha256()
    if isinstance(problem, dict):
        h.update(b"dict\0")
        h.update(json.dumps(_jsonable(problem), sort_keys=True, allow_nan=False).encode())
    elif isinstance(problem, (str, os.PathLike)):
        path = os.fspath(problem)
        h.update(b"path\0" + path.encode() + b"\0")
        try:
            with open(path, "rb") as f:
                for block in iter(lambda: f.read(1 << 20), b""):
                    h.update(block)
        except OSError as e:
            h.update(b"unreadable\0" + str(e.errno).encode())  # its line will say why
    else:
        raise TypeError(f"problems: expected dicts or paths, found {type(problem).__name__}")
    return h.digest()


def _header(kind, problems, seed, options):
    h = hashlib.sha256()
    count = 0
    for p in problems:
        h.update(_problem_digest(p))
        count += 1
    return {"varm_batch": BATCH_FORMAT, "kind": kind, "problems": count, "problems_sha256": h.hexdigest(),
            "seed": None if kind in ("simulate", "react") else int(seed), "options": _jsonable(options)}


def _mismatch(theirs, ours):
    """What differs between two headers, in words; None when they are of the same batch."""
    if not isinstance(theirs, dict) or theirs.get("varm_batch") != BATCH_FORMAT:
        return "its first line is not a varm batch header of format %d" % BATCH_FORMAT
    for key, what in (("kind", "kind"), ("problems", "number of problems"), ("seed", "seed")):
        if theirs.get(key) != ours[key]:
            return f"{what}: {theirs.get(key)!r} in the file, {ours[key]!r} in this batch"
    a, b = theirs.get("options") or {}, ours["options"]
    for key in sorted(set(a) | set(b)):
        if a.get(key) != b.get(key):
            return f"option {key}: {a.get(key)!r} in the file, {b.get(key)!r} in this batch"
    if theirs.get("problems_sha256") != ours["problems_sha256"]:
        return (f"the problems: sha256 {theirs.get('problems_sha256')} in the file, {ours['problems_sha256']} "
                "in this batch (a problem or a problem file changed)")
    return None


class _Out:
    """The JSON-lines file: a header, then one whole line per problem, appended and flushed."""

    def __init__(self, path, header):
        self.path = os.fspath(path)
        self.done = bytearray(header["problems"])  # 1 where the file holds the problem's line
        if os.path.exists(self.path) and os.path.getsize(self.path) > 0:
            self._resume(header)
            self.fd = os.open(self.path, os.O_WRONLY | os.O_APPEND)
        else:
            self.fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT | os.O_TRUNC, 0o644)
            self.write(json.dumps(header) + "\n")

    def _resume(self, header):
        good = 0  # bytes of whole, valid lines
        with open(self.path, "rb") as f:
            first = f.readline()
            try:
                theirs = json.loads(first) if first.endswith(b"\n") else None
            except ValueError:
                theirs = None
            why = _mismatch(theirs, header)
            if why:
                raise ValueError(f"out: {self.path} belongs to another batch ({why}); give another out, or remove it")
            good = len(first)
            number = 1
            for line in f:
                number += 1
                try:
                    record = json.loads(line) if line.endswith(b"\n") else None
                except ValueError:
                    record = None
                index = record.get("index") if isinstance(record, dict) else None
                if not isinstance(index, int) or not 0 <= index < len(self.done):
                    if f.read(1):  # not the last line: not a kill's cut, a damaged file
                        raise ValueError(f"out: {self.path} line {number}: not a result line of this batch")
                    break  # the last line cut short by a kill: dropped, its problem runs again
                self.done[index] = 1
                good += len(line)
        if good < os.path.getsize(self.path):
            os.truncate(self.path, good)

    def write(self, text):
        data = memoryview(text.encode())
        while data:  # one write(2) for a line in practice; a short write goes on where it stopped
            data = data[os.write(self.fd, data):]

    def close(self):
        os.close(self.fd)


# ---------------------------------------------------------------------------------------------
# Runners: each takes an iterator of (index, problem, seed) and yields JSON lines as they finish

def _serial(kind, tasks, options):
    for index, problem, seed in tasks:
        yield _run(kind, problem, index, seed, options)


def _worker_main(connection):
    """A local worker process: tasks in, lines out, until the driver closes the connection."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the driver's to handle
    while True:
        try:
            task = connection.recv()
            connection.send(_run(*task))
        except (EOFError, OSError):  # the driver is gone, or has stopped the batch
            return


def _processes(kind, tasks, options, jobs):
    """`jobs` local processes (forkserver: no fork of a process that has threads); a process that
    dies is replaced and its problem given to the next one, MAX_ATTEMPTS times at most."""
    method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
    context = multiprocessing.get_context(method)
    workers = {}  # connection -> [process, task or None, attempts of that task]
    retry = []  # tasks whose worker died, with their attempts so far

    def start():
        ours, theirs = context.Pipe()
        process = context.Process(target=_worker_main, args=(theirs,), daemon=True)
        process.start()
        theirs.close()
        workers[ours] = [process, None, 0]

    def give(connection):
        slot = workers[connection]
        if retry:
            task, attempts = retry.pop()
        else:
            task = next(tasks, None)
            attempts = 0
            if task is None:
                return False
        slot[1], slot[2] = task, attempts + 1
        try:
            connection.send((kind, task[1], task[0], task[2], options))
        except OSError:  # it died since its last line: the read side sees it, and gives the task again
            pass
        return True

    try:
        for _ in range(jobs):
            start()
        for connection in list(workers):
            give(connection)
        while any(slot[1] is not None for slot in workers.values()):
            ready = multiprocessing.connection.wait(list(workers))
            for connection in ready:
                process, task, attempts = workers[connection]
                try:
                    line = connection.recv()
                except (EOFError, OSError):  # the process died (killed, or crashed on its problem)
                    process.join(5)
                    del workers[connection]
                    connection.close()
                    if task is not None:
                        if attempts >= MAX_ATTEMPTS:
                            index, problem, seed = task
                            yield json.dumps({"index": index, "problem": _identity(problem, index), "seed": seed,
                                              "status": "error", "error_type": "WorkerDied",
                                              "error": f"its worker process died {attempts} times running it "
                                                       f"(last exit code {process.exitcode})"}) + "\n"
                        else:
                            retry.append((task, attempts))
                    start()
                    new = next(c for c, s in workers.items() if s[0].exitcode is None and s[1] is None)
                    give(new)
                    continue
                workers[connection][1] = None
                yield line
                give(connection)
    finally:
        for connection, (process, _, _) in workers.items():
            connection.close()  # the worker's recv sees EOF and returns
        for process, _, _ in workers.values():
            process.join(2)
            if process.exitcode is None:
                process.kill()
                process.join()


def _run_many(kind, tasks, options):
    """The lines of several problems (one Dask task of `chunk` problems)."""
    return [_run(kind, problem, index, seed, options) for index, problem, seed in tasks]


def _as_finished(client, calls):
    """(key, finished, value) for each (key, function, args) of the iterator `calls`, submitted to a
    dask.distributed Client a bounded number at a time (the driver holds no more than that) and
    yielded as they finish; finished False: value is the error (KilledWorker after the
    scheduler's own retries, or a cancel). The scheduler gives the tasks of a lost worker to another."""
    from distributed import as_completed
    in_flight = max(16, 4 * (sum(client.nthreads().values()) or 1))
    running = as_completed(with_results=True, raise_errors=False)
    pending = {}

    def submit():
        call = next(calls, None)
        if call is not None:
            key, function, args = call
            future = client.submit(function, *args, pure=False)
            pending[future] = key
            running.add(future)

    for _ in range(in_flight):
        submit()
    for future, result in running:
        key = pending.pop(future)
        finished = future.status == "finished"
        if not finished:
            result = result[1] if isinstance(result, tuple) else result
        future.release()
        yield key, finished, result
        submit()


def _dask(kind, tasks, options, client, chunk):
    """Tasks of `chunk` problems on a dask.distributed Client (_as_finished)."""
    groups = iter(lambda: list(itertools.islice(tasks, chunk)), [])
    calls = ((group, _run_many, (kind, group, options)) for group in groups)
    for group, finished, result in _as_finished(client, calls):
        if finished:
            yield from result
        else:
            yield from (json.dumps({"index": index, "problem": _identity(problem, index), "seed": seed,
                                    "status": "error", "error_type": type(result).__name__,
                                    "error": str(result) or type(result).__name__}) + "\n"
                        for index, problem, seed in group)


# ---------------------------------------------------------------------------------------------
# The public functions

def _batch(kind, problems, client, jobs, out, seed, options, chunk=1):
    if client is not None and jobs is not None:
        raise ValueError("client and jobs: give one of them (a Dask cluster, or local processes)")
    if isinstance(chunk, bool) or not isinstance(chunk, int) or chunk < 1:
        raise ValueError(f"chunk: expected a whole number >= 1, found {chunk!r}")
    if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1):
        raise ValueError(f"jobs: expected a whole number >= 1, found {jobs!r}")
    if isinstance(problems, (str, os.PathLike, dict)):
        raise TypeError("problems: expected a list of problems (dicts or paths), found one problem")
    # Read twice (its hash, then the run): an iterator is held as a list; a sequence is not copied.
    if not (hasattr(problems, "__len__") and hasattr(problems, "__getitem__")):
        problems = list(problems)
    header = _header(kind, problems, seed, options)
    sink = _Out(out, header) if out is not None else None

    def tasks():
        for index in range(len(problems)):
            if sink is None or not sink.done[index]:
                problem = problems[index]
                yield index, problem, _task_seed(kind, problem, seed, index)

    if client is not None:
        lines = _dask(kind, tasks(), options, client, chunk)
    elif jobs is not None and jobs > 1:
        lines = _processes(kind, tasks(), options, jobs)
    else:
        lines = _serial(kind, tasks(), options)
    return _stream(lines, sink)


def _stream(lines, sink):
    """Each line written whole to `sink` (before it is yielded), and yielded as a dict."""
    try:
        for line in lines:
            if sink is not None:
                sink.write(line)
            yield varm._arrays(json.loads(line))
    finally:
        lines.close()
        if sink is not None:
            sink.close()


def plan(problems, client=None, jobs=None, out=None, seed=1, planner="hybrid", global_planner="varm_rrt_connect",
         time_limit=5.0, trajectory=None, chunk=1):
    """varm.plan over `problems` (scenario dicts or paths, any goal), problem i with seed
    seed + i; yields the results as they finish (module docstring). client: a
    dask.distributed.Client; jobs: that many local processes; neither: one after another here.
    out: the JSON-lines file (resumed when it holds this batch's first results). chunk: problems
    per Dask task (more amortize the cost of a task over problems of a few milliseconds)."""
    options = {"planner": planner, "global_planner": global_planner, "time_limit": float(time_limit),
               "trajectory": trajectory}
    return _batch("plan", problems, client, jobs, out, seed, options, chunk)


def simulate(problems, client=None, jobs=None, out=None, chunk=1):
    """varm.simulate over `problems` (scenario dicts or paths); as plan (no seed: a simulation
    draws no random numbers)."""
    return _batch("simulate", problems, client, jobs, out, 0, {}, chunk)


def react(problems, client=None, jobs=None, out=None, damper=None, chunk=1):
    """varm.react over `problems` (scenario dicts or paths with moving obstacles); as simulate (no
    seed: the closed loop draws no random numbers). damper=False: every run without the velocity
    damper, as varm.react(..., damper=False)."""
    return _batch("react", problems, client, jobs, out, 0, {"damper": damper}, chunk)


def ik(problems, client=None, jobs=None, out=None, seed=1, chunk=1):
    """varm.ik over `problems` (request dicts or paths); as plan. Request i as a dict takes
    seed + i as its random_seed unless it gives one; a file keeps its own. A request with
    targets: gives {"answers": [...]}, one per target."""
    return _batch("ik", problems, client, jobs, out, seed, {}, chunk)


# ---------------------------------------------------------------------------------------------
# A cluster

CONNECT_TIMEOUT = 7.0  # s: a scheduler that does not answer within it is an error


def connect(address, timeout=CONNECT_TIMEOUT):
    """A dask.distributed Client of the scheduler at `address`; ValueError naming it when no
    scheduler answers within `timeout` seconds (ImportError when Dask is not installed)."""
    try:
        from distributed import Client
    except ImportError as e:
        raise ImportError("varm.batch: Dask's distributed is not installed (Debian: apt-get install "
                          "python3-distributed)") from e
    try:
        return Client(address, timeout=timeout)
    except (OSError, TimeoutError) as e:
        raise ValueError(f"no Dask scheduler answered at {address} within {timeout:g} s ({e})") from None
