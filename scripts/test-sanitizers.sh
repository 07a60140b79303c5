#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer, then the tests of the
# threaded code under ThreadSanitizer. Each build lives in its own folder.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
# Build type "Sanitize" adds no flags of its own: -O1 -g1 below. -O1 compiles faster and still
# runs the suite in a minute and a half; -g1 writes line tables only, enough for the reports to
# name file and line. Unity builds (several sources per compiler run) parse the heavy headers
# (Bullet, yaml-cpp, nlohmann-json, gtest) once per batch: 2.5x faster to build on two cores,
# which is most of this stage's time.
# The tests' own sources at -O0 (AIF_TEST_CXX_FLAGS): their assertions compile 2.6 times faster,
# and the tests spend their time in the library, which stays at -O1.
common=(-DCMAKE_BUILD_TYPE=Sanitize -DAIF_BUILD_BENCH=OFF -DAIF_BUILD_PYTHON=OFF -DCMAKE_UNITY_BUILD=ON
        -DAIF_TEST_CXX_FLAGS=-O0)

echo "== AddressSanitizer + UndefinedBehaviorSanitizer: all tests"
cmake -S . -B build-asan "${common[@]}" \
  -DCMAKE_CXX_FLAGS="-O1 -g1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build-asan -j"$jobs"
# Mesa's software renderer keeps a few allocations for the life of the process; they are not ours.
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-asan --output-on-failure -j"$jobs" -E "^Render"
# The OpenGL tests load Mesa's drivers with dlopen and unload them before LeakSanitizer reports,
# so their allocations carry no module name a suppression could match: for these tests the
# address and undefined-behaviour checks stay on, only the leak report is off.
ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -R "^Render"

echo "== ThreadSanitizer: the tests of the threaded code"
# The worker pool, the batch, aif eval and the recovery study (AIF_THREAD_TESTS_ONLY); the
# renderer has no threads of ours worth checking and is the slowest part to build: left out.
cmake -S . -B build-tsan "${common[@]}" -DAIF_BUILD_RENDER=OFF -DAIF_THREAD_TESTS_ONLY=ON \
  -DCMAKE_CXX_FLAGS="-O1 -g1 -fsanitize=thread -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" >/dev/null
cmake --build build-tsan -j"$jobs"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
ctest --test-dir build-tsan --output-on-failure -j"$jobs" ${TSAN_TESTS:+-R "$TSAN_TESTS"}
