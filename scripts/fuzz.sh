#!/usr/bin/env bash
# Fuzzes the config and scene parsers and the bounded file reader with libFuzzer for FUZZ_SECONDS each (default 60).
# The seed corpus lives in fuzz/corpus/<target>; new inputs go to a scratch copy, not the repo.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/install-deps.sh clang libclang-rt-14-dev
seconds=${FUZZ_SECONDS:-60}
CXX=clang++ cmake -S fuzz -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)"
for target in config scene read; do
  work=$(mktemp -d)
  cp fuzz/corpus/$target/* "$work"/
  echo "fuzzing ${target} for ${seconds} s"
  build-fuzz/${target}_fuzz -max_total_time="$seconds" -max_len=4096 -timeout=10 \
    -print_final_stats=1 "$work" 2>&1 | grep -E "stat::number_of_executed_units|Done|ERROR|SUMMARY" || true
  status=${PIPESTATUS[0]}
  rm -rf "$work"
  if [ "$status" -ne 0 ]; then echo "fuzz target ${target} failed" >&2; exit 1; fi
done
