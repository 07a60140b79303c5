#!/usr/bin/env bash
# Soak benchmark: one million agent steps in one process; fails if resident memory grows by 5%
# or more after the first episode.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
build/aif soak --steps "${SOAK_STEPS:-1000000}" --max-growth 5
