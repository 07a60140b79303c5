#!/usr/bin/env bash
# Quick start, command 2 (and CI): install, build, run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache, when present, lets the pip builds below reuse the objects of this build.
if command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
fi
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
# The Python bindings against the build tree, with Debian's interpreter in a venv that adds
# Gymnasium from PyPI (scripts/python-venv.sh).
python=$(scripts/python-venv.sh)
AIF_CLI="$PWD/build/aif" PYTHONPATH="$PWD/build/python" "$python" -m pytest -q -p no:cacheprovider python/tests
# The training example, a few hundred steps (Debian's CPU PyTorch, python3-torch).
PYTHONPATH="$PWD/build/python" "$python" examples/ppo_collect_return.py --smoke >/dev/null
# `pip install .` and `pip wheel .` with build isolation, each into a fresh venv.
scripts/test-pip.sh
