"""Helpers shared by the pytest suite of the varm Python module.

Environment (ctest sets both): VARM_SOURCE_DIR, the repository's root (default: two
levels above this folder), and VARM_EXECUTABLE, the command line `varm` (default:
<root>/build/varm). Run with Debian's python3 and the module on PYTHONPATH:
  PYTHONPATH=build/python VARM_EXECUTABLE=build/varm /usr/bin/python3 -m pytest python/tests -q
"""
import json
import math
import os
import pathlib
import subprocess

import numpy as np

import varm

ROOT = pathlib.Path(os.environ.get("VARM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2])).resolve()
EXECUTABLE = pathlib.Path(os.environ.get("VARM_EXECUTABLE", ROOT / "build" / "varm")).resolve()
DATA = pathlib.Path(__file__).resolve().parent / "data"


def run_cli(*args, cwd=None):
    """The command line on args: (exit code, stdout, stderr)."""
    assert EXECUTABLE.is_file(), f"no varm executable at {EXECUTABLE} (set VARM_EXECUTABLE)"
    done = subprocess.run([str(EXECUTABLE), *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, timeout=120)
    return done.returncode, done.stdout, done.stderr


def cli_json(*args):
    """The command line's JSON on stdout, converted as the module converts it (varm._arrays)."""
    code, out, err = run_cli(*args)
    assert code in (0, 1), f"varm {' '.join(map(str, args))}: exit {code}: {err}"
    return varm._arrays(json.loads(out))


def without_time(value):
    """value with every "time_ms" key dropped, at any depth (the only entries that differ between runs)."""
    if isinstance(value, dict):
        return {k: without_time(v) for k, v in value.items() if k != "time_ms"}
    if isinstance(value, list):
        return [without_time(v) for v in value]
    return value


def assert_identical(a, b, where="result"):
    """Bit-for-bit equality of two converted JSON documents: same keys, same types, floats ==,
    arrays of the same shape and dtype with equal elements (a nan, JSON's null, equals a nan)."""
    if isinstance(a, dict):
        assert isinstance(b, dict), f"{where}: dict against {type(b).__name__}"
        assert sorted(a) == sorted(b), f"{where}: keys {sorted(a)} against {sorted(b)}"
        for k in a:
            assert_identical(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray), f"{where}: array against {type(b).__name__}"
        assert a.dtype == b.dtype and a.shape == b.shape, f"{where}: {a.dtype}{a.shape} against {b.dtype}{b.shape}"
        assert np.array_equal(a, b, equal_nan=True), \
            f"{where}: arrays differ, largest difference {np.nanmax(np.abs(a - b))}"
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{where}: list of {len(a)} against {b!r:.80}"
        for i, (x, y) in enumerate(zip(a, b)):
            assert_identical(x, y, f"{where}[{i}]")
    elif isinstance(a, float):
        assert isinstance(b, float), f"{where}: {a!r} against {b!r}"
        assert a == b or (math.isnan(a) and math.isnan(b)), f"{where}: {a!r} != {b!r}"
    else:
        assert type(a) is type(b) and a == b, f"{where}: {a!r} != {b!r}"


def is_planar_scenario(path):
    return "urdf:" not in pathlib.Path(path).read_text()


