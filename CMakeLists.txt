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

file(GLOB_RECURSE AIF_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER AIF_LIB_SOURCES EXCLUDE REGEX "/src/render/")  # its own target, below
add_library(aiflib STATIC ${AIF_LIB_SOURCES})
set_target_properties(aiflib PROPERTIES OUTPUT_NAME aif POSITION_INDEPENDENT_CODE ON)
target_include_directories(aiflib PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_include_directories(aiflib SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(aiflib PUBLIC ${BULLET_LIBRARIES} yaml-cpp nlohmann_json::nlohmann_json)
target_compile_options(aiflib PRIVATE -Wall -Wextra -Wpedantic)

# Figures (topdown.png/svg of `aif run`) are drawn with cairo (libcairo2-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(aiflib PRIVATE PkgConfig::CAIRO)
# `aif eval` runs episodes on worker threads (src/eval/runner.cpp); its plots use cairo too.
find_package(Threads REQUIRED)
target_link_libraries(aiflib PUBLIC Threads::Threads)

if(AIF_BUILD_RENDER)
# The renderer of `aif view` and `aif render`: OpenGL 3.3 core through GLVND (libopengl-dev),
# EGL for offscreen frames (libegl-dev + Mesa), the Dear ImGui panel (libimgui-dev: the library
# with its GLFW and OpenGL3 backends), PNG frames through libpng; the window through GLFW.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB AIF_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/render/*.cpp)
add_library(aifrender STATIC ${AIF_RENDER_SOURCES})
target_include_directories(aifrender PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(aifrender PUBLIC aiflib OpenGL::OpenGL OpenGL::EGL PkgConfig::IMGUI PNG::PNG
                      Threads::Threads ${CMAKE_DL_LIBS})
target_compile_options(aifrender PRIVATE -Wall -Wextra)
endif()

file(GLOB AIF_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/aif/*.cpp)
if(NOT AIF_BUILD_RENDER)
  list(REMOVE_ITEM AIF_APP_SOURCES ${CMAKE_SOURCE_DIR}/apps/aif/cmd_view.cpp
       ${CMAKE_SOURCE_DIR}/apps/aif/cmd_render.cpp)
endif()
add_executable(aif ${AIF_APP_SOURCES})
target_link_libraries(aif PRIVATE aiflib CLI11::CLI11)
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
