"""The Python examples of examples/python run, exit 0 and write what they say."""
import os
import pathlib
import subprocess
import sys

import pytest

import varm
from support import ROOT

EXAMPLES = ROOT / "examples" / "python"


def run_example(name, *args, cwd):
    # The module this suite tests, whatever the working directory (PYTHONPATH may be relative).
    module_dir = str(pathlib.Path(varm.__file__).resolve().parents[1])
    env = dict(os.environ, MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join([module_dir, os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, env=env, timeout=60)
    assert done.returncode == 0, f"{name}: exit {done.returncode}\n{done.stdout}\n{done.stderr}"
    return done.stdout


def test_fig3_cases_prints_the_three_cases(tmp_path):
    out = run_example("fig3_cases.py", cwd=tmp_path)
    cases = [line.split(",")[0].split()[-1] for line in out.splitlines() if line.strip().startswith("case ")]
    assert cases == ["Redundant", "OverConstrained", "Singular"]
    assert out.count("step dq = ") == 3


@pytest.mark.parametrize("output", [None, "plan.png"])
def test_fig6a_plan_writes_a_png(tmp_path, output):
    out = run_example("fig6a_plan.py", *([output] if output else []), cwd=tmp_path)
    png = tmp_path / (output or "fig6a.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert f"wrote {output or 'fig6a.png'}" in out and "fig6a: reached" in out


def test_panda_box_plans_around_the_box(tmp_path):
    out = run_example("panda_box.py", cwd=tmp_path)
    lines = {l.split(":")[0].strip(): l for l in out.splitlines()}
    assert "local" in lines and "hybrid" in lines
    assert "hybrid: reached" in lines["hybrid"] and "min clearance" in lines["hybrid"]
