"""Builds homap's Python package for pip: the pure-Python modules from python/homap, and the extension
homap._homap built by the project's CMake (target _homap), so no build backend beyond setuptools is needed.

Environment:
  HOMAP_CMAKE_BUILD_DIR  a CMake build folder to build _homap in (reused as configured, configured if new);
                         default: build-python/temp*/cmake
  CMAKE_ARGS             extra arguments to the CMake configure, e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
"""
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version():
    match = re.search(r"project\(homap VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    if not match:
        sys.exit("setup.py: no project(homap VERSION ...) in CMakeLists.txt")
    return match.group(1)


class CMakeExtension(Extension):
    def __init__(self, name, target):
        super().__init__(name, sources=[])
        self.target = target


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = pathlib.Path(os.environ.get("HOMAP_CMAKE_BUILD_DIR") or pathlib.Path(self.build_temp) / "cmake")
        if not (build_dir / "CMakeCache.txt").exists():
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build_dir), *generator,
                                   "-DCMAKE_BUILD_TYPE=Release", "-DHOMAP_BUILD_TESTS=OFF",
                                   "-DHOMAP_BUILD_BENCH=OFF", "-DHOMAP_BUILD_PYTHON=ON",
                                   f"-DPYTHON_EXECUTABLE={sys.executable}",
                                   *shlex.split(os.environ.get("CMAKE_ARGS", ""))])
        subprocess.check_call(["cmake", "--build", str(build_dir), "--target", ext.target,
                               "--parallel", str(os.cpu_count() or 1)])
        built = sorted((build_dir / "python" / "homap").glob("_homap*.so"))
        if len(built) != 1:
            sys.exit(f"setup.py: expected one _homap*.so in {build_dir}/python/homap, found {built}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


# setuptools' own intermediates (and egg-info): beside the reused CMake build, else out of a CMake build folder
# named build/ (the README's) and out of the source tree.
BUILD_BASE = (os.path.join(os.environ["HOMAP_CMAKE_BUILD_DIR"], "python-setuptools")
              if os.environ.get("HOMAP_CMAKE_BUILD_DIR") else str(ROOT / "build-python"))
os.makedirs(BUILD_BASE, exist_ok=True)

setup(
    version=project_version(),
    packages=["homap"],
    package_dir={"": "python"},
    ext_modules=[CMakeExtension("homap._homap", target="_homap")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": BUILD_BASE}, "egg_info": {"egg_base": BUILD_BASE}},
    zip_safe=False,
)
