# libFuzzer targets for the config and scene parsers and the bounded file reader (clang only: configure this folder on its
# own with CXX=clang++; scripts/fuzz.sh does). They compile just the parsing sources, with
# AddressSanitizer and UndefinedBehaviorSanitizer. Scene validation asks the oracle whether the
# object is reachable, so the oracle is part of parsing; config validation asks the voice
# registry, so the voices are too.
cmake_minimum_required(VERSION 3.20)
project(aif_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(yaml-cpp REQUIRED)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(parsing_sources
  ${root}/src/io/config_io.cpp ${root}/src/io/yaml_read.cpp ${root}/src/io/scene_io.cpp
  ${root}/src/io/scene_validation.cpp ${root}/src/io/files.cpp ${root}/src/io/temp_paths.cpp
  ${root}/src/io/nearest_name.cpp
  ${root}/src/world/scene.cpp ${root}/src/world/oracle.cpp ${root}/src/world/footprint.cpp
  ${root}/src/world/scene_statistics.cpp
  ${root}/src/agent/belief.cpp ${root}/src/agent/observation.cpp)
# validate_config checks planner.voices against the voice registry, which builds the voices.
file(GLOB voice_sources ${root}/src/voices/*.cpp)
list(APPEND parsing_sources ${voice_sources} ${root}/src/agent/distance_field.cpp
     ${root}/src/agent/object_belief.cpp)
# The parsing sources are compiled once, for the three targets: with the fuzzer's coverage
# instrumentation (fuzzer-no-link) and the sanitizers, line tables only (-g1) for the reports.
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
add_library(aif_parsing OBJECT ${parsing_sources})
target_include_directories(aif_parsing PRIVATE ${root}/include ${root}/src)
target_compile_options(aif_parsing PRIVATE -g1 -O1 -fsanitize=fuzzer-no-link ${sanitizers})
foreach(target config_fuzz scene_fuzz read_fuzz)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp $<TARGET_OBJECTS:aif_parsing>)
  target_include_directories(${target} PRIVATE ${root}/include ${root}/src)
  target_compile_options(${target} PRIVATE -g1 -O1 -fsanitize=fuzzer ${sanitizers})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_libraries(${target} PRIVATE yaml-cpp)
endforeach()
