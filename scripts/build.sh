#!/usr/bin/env bash
# Configures and builds the Release tree in build/ (the CLI ends up at build/aif).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
