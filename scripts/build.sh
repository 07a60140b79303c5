#!/usr/bin/env bash
# Configures and builds the Release tree in build/ (the CLI ends up at build/aif).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# A unity build (several sources per compiler run) parses the heavy headers (Bullet, yaml-cpp,
# nlohmann-json, gtest, pybind11) once per batch: a fresh build takes about 3 minutes on two
# cores instead of 10. For an edit-compile loop, configure build/ by hand without it (README).
# The results are the same bits either way (-ffp-contract=off, CMakeLists.txt).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD="${AIF_UNITY_BUILD:-ON}" >/dev/null
cmake --build build -j"$(nproc)"
