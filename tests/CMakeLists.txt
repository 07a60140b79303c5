find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary: every tests/*_test.cpp, beside the concept it tests.
file(GLOB AIF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The renderer's tests last: a unity build groups the sources in list order, so the others'
# groups are the same with and without the renderer (the sanitizer stage builds both ways),
# and a clash of two files' private names shows in every unity build.
set(AIF_RENDER_TEST_SOURCES ${AIF_TEST_SOURCES})
list(FILTER AIF_RENDER_TEST_SOURCES INCLUDE REGEX "/render_[a-z_]*_test\\.cpp$")
list(FILTER AIF_TEST_SOURCES EXCLUDE REGEX "/render_[a-z_]*_test\\.cpp$")
if(AIF_BUILD_RENDER)
  list(APPEND AIF_TEST_SOURCES ${AIF_RENDER_TEST_SOURCES})
endif()
# Only the tests of the code that runs threads (the worker pool, the batch, aif eval, the recovery
# study): the sanitizer stage's ThreadSanitizer build compiles and runs these alone.
option(AIF_THREAD_TESTS_ONLY "Build only the tests of the threaded code (for ThreadSanitizer)" OFF)
if(AIF_THREAD_TESTS_ONLY)
  list(FILTER AIF_TEST_SOURCES INCLUDE REGEX
       "/(worker_pool|episode_batch|eval_runner|eval_cli|fit_recovery|policy_selection)_test\\.cpp$")
endif()
add_executable(aif_tests ${AIF_TEST_SOURCES})
# cairo: topdown_test.cpp reads the figures back with it (aif run draws them in every build).
target_link_libraries(aif_tests PRIVATE aiflib GTest::gtest GTest::gtest_main PkgConfig::CAIRO)
# render_*_test.cpp: the renderer, EGL and PNG reading (libpng).
if(AIF_BUILD_RENDER)
  target_link_libraries(aif_tests PRIVATE aifrender)
  # The CLI has `aif view` and `aif render`: their rows of the bad-input table run.
  target_compile_definitions(aif_tests PRIVATE AIF_WITH_RENDER=1)
endif()
target_include_directories(aif_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
# Flags for the test sources alone, after the build's own (the sanitizer stage compiles them at
# -O0: under ASan and UBSan, GoogleTest's assertions take 2.6 times as long to compile at -O1,
# and the time the tests run is spent in the library, still built at -O1).
set(AIF_TEST_CXX_FLAGS "" CACHE STRING "Extra compiler flags for the test sources (e.g. -O0)")
if(AIF_TEST_CXX_FLAGS)
  separate_arguments(aif_test_flags UNIX_COMMAND "${AIF_TEST_CXX_FLAGS}")
  target_compile_options(aif_tests PRIVATE ${aif_test_flags})
endif()
target_include_directories(aif_tests SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
# Tests that run the CLI find it and the repository's data through these.
target_compile_definitions(aif_tests PRIVATE
  AIF_CLI_PATH="$<TARGET_FILE:aif>"
  AIF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(aif_tests aif)
# GTEST_SKIP()ed cases (no display server for the viewer test, say) show as skipped, not passed.
gtest_discover_tests(aif_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# A one-node Slurm cluster on localhost runs a 4-task array sweep and its merge, which must
# equal the unsharded run (skipped, exit 77, where Slurm or munge cannot start).
add_test(NAME slurm_sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:aif>)
set_tests_properties(slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The layers the build enforces: an episode linked against aif_core alone (no io, eval, render).
add_executable(aif_core_only ${CMAKE_CURRENT_SOURCE_DIR}/layers/core_episode.cpp)
target_link_libraries(aif_core_only PRIVATE aif_core)
add_test(NAME Layers.CoreRunsAnEpisodeAlone COMMAND aif_core_only)
# The batch (aif_batch) over the core and threads alone.
add_executable(aif_batch_only ${CMAKE_CURRENT_SOURCE_DIR}/layers/batch_episodes.cpp)
target_link_libraries(aif_batch_only PRIVATE aif_batch)
add_test(NAME Layers.BatchRunsEpisodesAlone COMMAND aif_batch_only)
# ... and as include rules: a layer's sources include no header of a layer above it.
add_test(NAME Layers.IncludeRules COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-layers.sh)
