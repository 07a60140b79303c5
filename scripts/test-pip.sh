#!/usr/bin/env bash
# The package the way users install it, with build isolation (pip fetches scikit-build-core
# and pybind11 from PyPI): `pip install .` into one fresh venv, `pip wheel .` and that wheel
# into another, and in each the import, Gymnasium's env checker and one episode. Both builds
# share pyproject.toml's build folder (build-pip/), so the second is incremental.
# The venvs see Debian's NumPy (--system-site-packages); Gymnasium comes from PyPI.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}
# The compiler CMake picks for build/ (pip's backend would take Python's x86_64-linux-gnu-g++,
# the same binary under another name, which ccache counts as another compiler).
if [ -z "${CXX:-}" ] && [ -x /usr/bin/c++ ]; then export CXX=/usr/bin/c++; fi
pip_quiet=(-q --disable-pip-version-check --no-cache-dir)

smoke() {  # $1: a venv's python
  (cd "$work" && env -u PYTHONPATH "$1" - <<'PY'
import sys, warnings
import gymnasium, aif, aif.gym
from gymnasium.utils.env_checker import check_env
assert aif.__file__.startswith(sys.prefix), aif.__file__
with warnings.catch_warnings():
    warnings.simplefilter("ignore")  # the explained ones (docs/python.md)
    check_env(gymnasium.make("aif/CollectReturn-v0", max_steps=60).unwrapped, skip_render_check=True)
ep = aif.Episode(aif.Config(), aif.Scene.default(), seed=0)
ep.run()
s = ep.summary()
assert s["steps"] > 0 and s["reason"] in ("success", "step_cap"), s
print(f"aif {aif.BUILD['python_version']} in {sys.prefix}: check_env ok, episode {s['reason']} "
      f"in {s['steps']} steps")
PY
  )
}

seconds() { echo $(( $(date +%s) - $1 )); }

t=$(date +%s)
/usr/bin/python3 -m venv --system-site-packages "$work/install"
"$work/install/bin/python" -m pip install "${pip_quiet[@]}" "$root"
echo "pip install .: $(seconds "$t") s"
smoke "$work/install/bin/python"

t=$(date +%s)
/usr/bin/python3 -m venv --system-site-packages "$work/build-wheel"
"$work/build-wheel/bin/python" -m pip wheel "${pip_quiet[@]}" --no-deps -w "$work/wheels" "$root"
echo "pip wheel .: $(seconds "$t") s"
/usr/bin/python3 -m venv --system-site-packages "$work/wheel"
"$work/wheel/bin/python" -m pip install "${pip_quiet[@]}" "$work"/wheels/aif-*.whl
smoke "$work/wheel/bin/python"
