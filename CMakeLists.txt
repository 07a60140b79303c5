cmake_minimum_required(VERSION 3.20)
project(aif VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AIF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AIF_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)

# Bullet from Debian (libbullet-dev). CMake's FindBullet locates the double-free single
# precision build that PyBullet also uses by default.
find_package(Bullet REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB_RECURSE AIF_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(aiflib STATIC ${AIF_LIB_SOURCES})
set_target_properties(aiflib PROPERTIES OUTPUT_NAME aif POSITION_INDEPENDENT_CODE ON)
target_include_directories(aiflib PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_include_directories(aiflib SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(aiflib PUBLIC ${BULLET_LIBRARIES} yaml-cpp nlohmann_json::nlohmann_json)
target_compile_options(aiflib PRIVATE -Wall -Wextra -Wpedantic)

file(GLOB AIF_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/aif/*.cpp)
add_executable(aif ${AIF_APP_SOURCES})
target_link_libraries(aif PRIVATE aiflib CLI11::CLI11)
target_include_directories(aif PRIVATE ${CMAKE_SOURCE_DIR}/apps/aif)
target_compile_options(aif PRIVATE -Wall -Wextra)
# The CLI lives at build/aif, as the README promises.
set_target_properties(aif PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(AIF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AIF_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
