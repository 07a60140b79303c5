#!/usr/bin/env bash
# Quick start, command 2 (and CI): install, build, run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
# The Python bindings against the build tree, with the system interpreter (python3-pytest).
AIF_CLI="$PWD/build/aif" PYTHONPATH="$PWD/build/python" /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests
