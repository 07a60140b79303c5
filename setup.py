"""`pip install --no-build-isolation .`: builds the compiled part of the Python package aif with
CMake for the interpreter running pip (sys.executable: the active venv's python, say) and puts it
beside the pure-Python files of python/aif.

The CMake build lives in build/pip/<python tag>/ (cpython-311, say), kept between installs so a
second `pip install .` recompiles only what changed (ccache is used when present).
Environment: AIF_BUILD_RENDER=OFF builds without the renderer (no aif.Renderer, no
render_mode="rgb_array"); CMAKE_BUILD_PARALLEL_LEVEL sets the compile jobs (default: all cores);
AIF_CMAKE_ARGS adds CMake arguments (split on spaces). `pip install -v` shows the compiler's
output.
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(aif VERSION ([0-9.]+)", text).group(1)


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if shutil.which("cmake") is None:
            raise RuntimeError("aif: cmake is missing; it builds the module (Debian: cmake)")
        # One build folder per Python version: another venv of the same version reconfigures
        # it (CMake follows the new Python_EXECUTABLE) and recompiles only what differs.
        where = ROOT / "build" / "pip" / sys.implementation.cache_tag
        render = os.environ.get("AIF_BUILD_RENDER", "ON")
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(where),
            f"-DPython_EXECUTABLE={sys.executable}",
            "-DCMAKE_BUILD_TYPE=Release",
            "-DAIF_BUILD_TESTS=OFF", "-DAIF_BUILD_BENCH=OFF", "-DAIF_PYTHON_REQUIRED=ON",
            f"-DAIF_BUILD_RENDER={render}",
        ]
        env = dict(os.environ)
        if shutil.which("ccache") and "CMAKE_CXX_COMPILER_LAUNCHER" not in env:
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
            # Paths relative to the source tree, so the build folder of another interpreter
            # (or a fresh one) hits the cache.
            env.setdefault("CCACHE_BASEDIR", str(ROOT))
        configure += os.environ.get("AIF_CMAKE_ARGS", "").split()
        jobs = env.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        print(f"aif: building the module for {sys.executable} in {where}", flush=True)
        subprocess.run(configure, check=True, env=env)
        subprocess.run(["cmake", "--build", str(where), "--target", "aif_python", "--parallel", jobs],
                       check=True, env=env)

        built = where / "python" / "aif"
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        module = built / f"_aif{suffix}"
        if not module.exists():
            raise RuntimeError(f"aif: CMake built no {module.name} in {built}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(module, target)
        shutil.copyfile(built / "_build_info.py", target.parent / "_build_info.py")


# setuptools' own folders go under build/pip too (not into the CMake build/ of the README).
(ROOT / "build" / "pip").mkdir(parents=True, exist_ok=True)
setup(
    version=project_version(),
    packages=["aif"],
    package_dir={"": "python"},
    ext_modules=[CMakeExtension("aif._aif")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build/pip/setuptools"},
             "egg_info": {"egg_base": "build/pip"}},
    zip_safe=False,
)
