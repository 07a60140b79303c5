"""aif: the hybrid active-inference robot of "A Hybrid Active Inference Agent in a 3D Physical
World" (C++ on Bullet), driven, inspected and extended from Python.

    import aif
    ep = aif.Episode(aif.Config(), aif.Scene.default(), seed=3)
    ep.run()
    print(ep.summary()["success"], ep.summary()["path_length_m"])

The classes are thin bindings of the C++ library (libaif): the same config checks, the same
episode loop and the same summary as the `aif` command line. Bad input raises ValueError with
the CLI's one-line message. See aif.gym for a Gymnasium environment, aif.vector for many
of them stepped together in C++ (aif.EpisodeBatch), aif.Renderer for frames of the offscreen
renderer.

The compiled part (aif._aif) is built for one interpreter: the one CMake found (Debian's
/usr/bin/python3 by default) or the one that ran `pip install .`. Imported
by another Python version, or where NumPy is missing, `import aif` raises ImportError with one
line saying which (see BUILD below and docs/python.md).
"""

import os as _os
import sys as _sys


def _interpreter():
    v = _sys.version_info
    return f"Python {v.major}.{v.minor}.{v.micro} ({_sys.executable})"


def _load_failure(error):
    """The one line saying why aif._aif did not load: built for another Python, missing, or
    present for this Python but broken (the loader's own message)."""
    import importlib.machinery

    here = _os.path.dirname(_os.path.abspath(__file__))
    suffixes = importlib.machinery.EXTENSION_SUFFIXES
    built = sorted(f for f in _os.listdir(here) if f.startswith("_aif.") and
                   (f.endswith(".so") or f.endswith(".pyd")))
    try:
        from . import _build_info as info
        target = f"Python {info.PYTHON_VERSION} ({info.PYTHON_EXECUTABLE})"
        source = info.SOURCE_DIR
    except (ImportError, AttributeError):
        target, source = None, "<the aif source folder>"
    if not built:
        return (f"aif: the compiled module aif._aif is missing from {here}: build it (cmake "
                f"--build, or pip install <the aif source folder>)")
    if not any(f[len("_aif"):] in suffixes for f in built):  # _aif.cpython-311-x86_64-linux-gnu.so
        names = ", ".join(built)
        target = target or f"another Python ({names})"
        return (f"aif: the compiled module was built for {target}, this is {_interpreter()}: "
                f"rebuild it for this interpreter (pip install {source}, "
                f"or cmake -DPython_EXECUTABLE={_sys.executable}); see docs/python.md")
    message = " ".join(str(error).split())
    return f"aif: the compiled module in {here} does not load in {_interpreter()}: {message}"


try:
    from . import _aif
except ImportError as _error:
    raise ImportError(_load_failure(_error)) from None

# pybind11 imports NumPy only at the first array it makes: check now, not mid-run.
try:
    import numpy as _numpy  # noqa: F401
except ImportError as _error:
    _what = ("is missing" if getattr(_error, "name", None) == "numpy" else
             "does not import (" + " ".join(str(_error).split()) + ")")
    raise ImportError(
        f"aif: NumPy {_what} for this interpreter, {_interpreter()}: install it into it (pip "
        f"install numpy), or use an interpreter that has it (Debian: python3-numpy for "
        f"/usr/bin/python3 and for venvs made with --system-site-packages)") from None

# What the compiled module was built for: {"python_executable": ..., "python_version": ...}.
try:
    from ._build_info import PYTHON_EXECUTABLE as _built_exe, PYTHON_VERSION as _built_ver
    BUILD = {"python_executable": _built_exe, "python_version": _built_ver}
except ImportError:  # an install without _build_info.py
    BUILD = {}

from ._aif import (  # noqa: F401
    MODEL_FIELDS,
    STATE_FIELDS,
    Belief,
    CollectReturnTask,
    Command,
    Config,
    Episode,
    EpisodeBatch,
    Evaluation,
    MotionParams,
    Observation,
    PlanarState,
    Planner,
    PlanningContext,
    Rollout,
    Scene,
    StepRecord,
    Voice,
    next_episode_seed,
)

if hasattr(_aif, "Renderer"):  # built with the renderer (AIF_BUILD_RENDER)
    from ._aif import Renderer  # noqa: F401

__all__ = [
    "BUILD", "Belief", "CollectReturnTask", "Command", "Config", "Episode", "EpisodeBatch", "Evaluation", "MODEL_FIELDS",
    "MotionParams", "Observation", "PlanarState", "Planner", "PlanningContext", "Rollout", "STATE_FIELDS",
    "Scene", "StepRecord", "Voice", "next_episode_seed",
] + (["Renderer"] if hasattr(_aif, "Renderer") else [])
