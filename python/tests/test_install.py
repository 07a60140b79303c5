"""`import aif` for the interpreter the user has: the one-line ImportError where NumPy is
missing or the module was built for another Python. (`pip install .` and `pip wheel .` into
fresh venvs are scripts/test-pip.sh's, which CI runs after this suite.)"""

import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig

import pytest

import aif

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = pathlib.Path(aif.__file__).resolve().parent


def clean_env(**extra):
    """The environment without the PYTHONPATH that points the tests at the build tree."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env.update(extra)
    return env


def last_line(stderr):
    lines = [line for line in stderr.strip().splitlines() if line.strip()]
    return lines[-1] if lines else ""


def make_venv(path, system_site_packages):
    args = [sys.executable, "-m", "venv", str(path)]
    if system_site_packages:
        args.insert(3, "--system-site-packages")
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"python3 -m venv does not work here (Debian: python3-venv): "
                    f"{last_line(r.stderr or r.stdout)}")
    return path / "bin" / "python"


def test_numpy_missing_is_one_line(tmp_path):
    """The build tree's package, imported where NumPy is not (a venv without system site
    packages): one line naming the interpreter, not a failure at the first array."""
    bare = make_venv(tmp_path / "bare", system_site_packages=False)
    r = subprocess.run([str(bare), "-c", "import aif"], capture_output=True, text=True,
                       cwd=tmp_path, env=clean_env(PYTHONPATH=str(PACKAGE.parent)))
    assert r.returncode == 1
    line = last_line(r.stderr)
    assert line.startswith("ImportError: aif: NumPy is missing for this interpreter, Python "), r.stderr
    assert str(bare) in line and "pip install numpy" in line


def copy_package(dest, extension_name, build_info):
    """The pure-Python files of aif in dest/aif, with a fake compiled module and build info."""
    pkg = dest / "aif"
    pkg.mkdir(parents=True)
    for f in PACKAGE.glob("*.py"):
        if f.name != "_build_info.py":
            shutil.copy(f, pkg / f.name)
    if extension_name:
        (pkg / extension_name).write_bytes(b"")
    if build_info is not None:
        (pkg / "_build_info.py").write_text(build_info)
    return dest


def import_error_line(path):
    r = subprocess.run([sys.executable, "-c", "import aif"], capture_output=True, text=True,
                       cwd=path, env=clean_env(PYTHONPATH=str(path)))
    assert r.returncode == 1
    return last_line(r.stderr)


def test_built_for_another_python_is_one_line(tmp_path):
    """A module built for another Python version: which it was built for, which runs."""
    path = copy_package(tmp_path, "_aif.cpython-399-x86_64-linux-gnu.so",
                        'PYTHON_EXECUTABLE = "/opt/python3.99/bin/python3"\n'
                        'PYTHON_VERSION = "3.99.1"\nSOURCE_DIR = "/src/aif"\n')
    line = import_error_line(path)
    v = sys.version_info
    assert line.startswith("ImportError: aif: the compiled module was built for Python 3.99.1 "
                           "(/opt/python3.99/bin/python3), this is "
                           f"Python {v.major}.{v.minor}.{v.micro} ({sys.executable})"), line
    assert "pip install /src/aif" in line
    # Without the build info, the file name says it.
    path = copy_package(tmp_path / "bare", "_aif.cpython-399-x86_64-linux-gnu.so", None)
    assert "built for another Python (_aif.cpython-399-x86_64-linux-gnu.so)" in import_error_line(path)


def test_module_missing_or_broken_is_one_line(tmp_path):
    line = import_error_line(copy_package(tmp_path / "none", None, None))
    assert line.startswith("ImportError: aif: the compiled module aif._aif is missing from "), line
    # A file of this Python's name that is no library: the loader's reason, on the same line.
    suffix = sysconfig.get_config_var("EXT_SUFFIX")
    line = import_error_line(copy_package(tmp_path / "broken", "_aif" + suffix, None))
    assert line.startswith("ImportError: aif: the compiled module in "), line
    assert "does not load in Python" in line


def test_build_info():
    assert aif.BUILD["python_executable"]
    v = sys.version_info
    assert aif.BUILD["python_version"].startswith(f"{v.major}.{v.minor}.")
