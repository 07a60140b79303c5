#!/usr/bin/env bash
# Quick start, command 1: install, build, and run the default episode headless into out/default.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/aif run --seed "${1:-0}" --out out/default
