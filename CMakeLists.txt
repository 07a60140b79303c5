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
option(AIF_BUILD_RENDER "Build the renderer (aif view, aif render) and its tests" ON)
option(AIF_BUILD_PYTHON "Build the Python module aif (pybind11; skipped when pybind11 is missing)" ON)

# Bullet from Debian (libbullet-dev). CMake's FindBullet locates the double-free single
# precision build that PyBullet also uses by default.
find_package(Bullet REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The library in layers, each linking only what it needs (docs/architecture.md):
#   aif_core  world (Bullet), agent, planner, voices, routines, controllers, episode: Bullet only;
#   aif_io    config and scene YAML, logs, maps, figures, RecordedEpisode: + yaml-cpp, JSON, cairo;
#   aif_eval  evaluation runner, summaries, reports, plots: + threads and file locking;
#   aifrender (below) the OpenGL renderer, viewer panel and video.
# `aiflib` is all three, for the tools and tests that use everything.
set(AIF_CORE_DIRS world world/families agent planner voices routines controllers episode)
set(AIF_CORE_SOURCES)
foreach(dir ${AIF_CORE_DIRS})
  file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${dir}/*.cpp)
  list(APPEND AIF_CORE_SOURCES ${dir_sources})
endforeach()
file(GLOB AIF_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/io/*.cpp)
file(GLOB AIF_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/eval/*.cpp)

find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)

add_library(aif_core STATIC ${AIF_CORE_SOURCES})
target_include_directories(aif_core PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_SOURCE_DIR}/src)
# Bullet stays behind World's pimpl: its headers are not part of the public interface.
target_include_directories(aif_core SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(aif_core PRIVATE ${BULLET_LIBRARIES})

add_library(aif_io STATIC ${AIF_IO_SOURCES})
target_include_directories(aif_io PRIVATE ${CMAKE_SOURCE_DIR}/src)
# outputs.hpp hands out nlohmann::json; yaml-cpp and cairo stay inside.
target_link_libraries(aif_io PUBLIC aif_core nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp PkgConfig::CAIRO)

add_library(aif_eval STATIC ${AIF_EVAL_SOURCES})
target_include_directories(aif_eval PRIVATE ${CMAKE_SOURCE_DIR}/src)
# `aif eval` runs episodes on worker threads and locks its run folder; its plots use cairo.
target_link_libraries(aif_eval PUBLIC aif_io Threads::Threads PRIVATE PkgConfig::CAIRO)

foreach(layer aif_core aif_io aif_eval)
  set_target_properties(${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${layer} PRIVATE -Wall -Wextra -Wpedantic)
endforeach()

add_library(aiflib INTERFACE)
target_link_libraries(aiflib INTERFACE aif_core aif_io aif_eval)

if(AIF_BUILD_RENDER)
# The renderer of `aif view` and `aif render`: OpenGL 3.3 core through GLVND (libopengl-dev),
# EGL for offscreen frames (libegl-dev + Mesa), the Dear ImGui panel (libimgui-dev: the library
# with its GLFW and OpenGL3 backends), PNG frames through libpng; the window through GLFW.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB AIF_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/render/*.cpp)
add_library(aifrender STATIC ${AIF_RENDER_SOURCES})
target_include_directories(aifrender PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(aifrender PUBLIC aif_io OpenGL::OpenGL OpenGL::EGL PkgConfig::IMGUI PNG::PNG
                      Threads::Threads ${CMAKE_DL_LIBS})
target_compile_options(aifrender PRIVATE -Wall -Wextra)
endif()

file(GLOB AIF_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/aif/*.cpp)
if(NOT AIF_BUILD_RENDER)
  list(REMOVE_ITEM AIF_APP_SOURCES ${CMAKE_SOURCE_DIR}/apps/aif/cmd_view.cpp
       ${CMAKE_SOURCE_DIR}/apps/aif/cmd_render.cpp)
endif()
add_executable(aif ${AIF_APP_SOURCES})
target_link_libraries(aif PRIVATE aif_eval CLI11::CLI11)
if(AIF_BUILD_RENDER)
  target_link_libraries(aif PRIVATE aifrender glfw)
  target_compile_definitions(aif PRIVATE AIF_WITH_RENDER=1)
endif()
target_include_directories(aif PRIVATE ${CMAKE_SOURCE_DIR}/apps/aif)
target_compile_options(aif PRIVATE -Wall -Wextra)
# The CLI lives at build/aif, as the README promises.
set_target_properties(aif PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(AIF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AIF_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(AIF_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
    # bench/render_bench.cpp measures the renderer's frame cost.
    if(TARGET aif_bench AND AIF_BUILD_RENDER)
      target_link_libraries(aif_bench PRIVATE aifrender)
    endif()
  endif()
endif()
