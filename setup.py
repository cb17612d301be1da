"""Builds varm._varm with the project's CMake for `pip install .` (pyproject.toml).

The build directory is VARM_BUILD_DIR (default build-python); an existing one
keeps its settings, so `VARM_BUILD_DIR=build pip install .` after
`bash scripts/go test` only links the module. The interpreter running pip is
the one the module is built for.
"""
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.join(ROOT, os.environ.get("VARM_BUILD_DIR", "build-python"))
        configure = ["cmake", "-S", ROOT, "-B", build, "-DVARM_PYTHON=ON", "-DPython_EXECUTABLE=" + sys.executable]
        if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            configure += ["-DCMAKE_BUILD_TYPE=Release", "-DVARM_BUILD_TESTS=OFF", "-DVARM_BUILD_BENCHMARKS=OFF"]
            if shutil.which("ninja"):
                configure += ["-GNinja"]
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", build, "--target", "varm_python", "-j", str(os.cpu_count() or 1)])
        package = os.path.join(build, "python", "varm")
        built = [f for f in os.listdir(package) if f.startswith("_varm") and f.endswith(".so")]
        if len(built) != 1:
            raise RuntimeError("expected one _varm*.so in " + package + ", found " + str(built))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(package, built[0]), target)


setup(ext_modules=[Extension("varm._varm", sources=[])], cmdclass={"build_ext": CMakeBuild})
