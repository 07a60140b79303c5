#!/usr/bin/env bash
# Fuzzes the config and scene parsers and the bounded file reader with libFuzzer for FUZZ_SECONDS each (default 30).
# The seed corpus lives in fuzz/corpus/<target>; new inputs go to a scratch copy, not the repo.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/install-deps.sh clang libclang-rt-14-dev
seconds=${FUZZ_SECONDS:-30}
CXX=clang++ cmake -S fuzz -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)"
for target in config scene read; do
  work=$(mktemp -d)
  cp fuzz/corpus/$target/* "$work"/
  echo "fuzzing ${target} for ${seconds} s"
  # The fuzzer's own status decides; its log is kept whole so that a failure shows the input.
  status=0
  build-fuzz/${target}_fuzz -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$work/" "$work" >"$work.log" 2>&1 || status=$?
  grep -E "stat::number_of_executed_units|Done|ERROR|SUMMARY" "$work.log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 40 "$work.log" >&2
    for crash in "$work"/crash-* "$work"/timeout-* "$work"/oom-* "$work"/slow-unit-*; do
      [ -e "$crash" ] && { echo "input $crash (base64):" >&2; base64 -w0 "$crash" >&2; echo >&2; }
    done
    echo "fuzz target ${target} failed (status ${status})" >&2
    rm -rf "$work" "$work.log"
    exit 1
  fi
  rm -rf "$work" "$work.log"
done
