# SPDX-License-Identifier: MIT
"""Builds the extension vac._vac with the project's CMake build (-DVAC_BUILD_PYTHON=ON), only
the libraries and the module, for the interpreter that runs pip. Extra CMake arguments come
from the CMAKE_ARGS environment variable (e.g. a compiler launcher)."""
import os
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.join(os.path.abspath(self.build_temp), "cmake")
        os.makedirs(build, exist_ok=True)
        args = ["-DCMAKE_BUILD_TYPE=Release", "-DVAC_BUILD_PYTHON=ON", "-DVAC_BUILD_TOOLS=OFF",
                "-DVAC_BUILD_TESTS=OFF", "-DVAC_BUILD_FUZZERS=OFF", "-DVAC_INSTALL=OFF",
                f"-DPython3_EXECUTABLE={sys.executable}"]
        if shutil.which("ninja"):
            args += ["-G", "Ninja"]
        args += shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.check_call(["cmake", "-S", HERE, "-B", build, *args])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.check_call(["cmake", "--build", build, "--target", "vac_python", "-j", jobs])
        built = os.path.join(build, "python", "vac")
        module = next(f for f in os.listdir(built) if f.startswith("_vac.") and f.endswith(".so"))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(built, module), target)


setup(ext_modules=[Extension("vac._vac", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": "build-python"}})
