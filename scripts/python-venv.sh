#!/usr/bin/env bash
# The Python the tests run: a venv in build/venv over Debian's /usr/bin/python3 that sees
# Debian's packages (NumPy, pytest, python3-torch: --system-site-packages) and gets Gymnasium
# from PyPI, since Debian 12 has none and its pip is externally managed (PEP 668). Prints the
# venv's python. Idempotent: an existing venv is only checked.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=build/venv
if [ ! -x "$venv/bin/python" ]; then
  /usr/bin/python3 -m venv --system-site-packages "$venv" >&2
fi
if ! "$venv/bin/python" -c 'import gymnasium, sys; sys.exit(int(gymnasium.__version__.split(".")[0]) < 1)' 2>/dev/null; then
  "$venv/bin/python" -m pip install -q --disable-pip-version-check "gymnasium>=1.0" >&2
fi
echo "$PWD/$venv/bin/python"
