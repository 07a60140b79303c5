# The Python module `aif` (pybind11): a thin front end on libaif. The compiled part is
# `aif._aif`; the pure-Python package around it (aif/__init__.py, aif/gym.py) is copied next to
# it, so the build tree's python/ folder is importable as is:  PYTHONPATH=build/python python3
#
# Debian's system interpreter is preferred (python3-dev, python3-numpy, pybind11-dev): a
# `python3` earlier on PATH (pyenv, venv) would otherwise be picked up and may lack numpy.
if(NOT DEFINED Python_EXECUTABLE AND NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "aif: pybind11 not found (Debian: pybind11-dev); the Python module is not built")
  return()
endif()
message(STATUS "aif: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")

file(GLOB AIF_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT TARGET aifrender)
  list(REMOVE_ITEM AIF_PY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/render.cpp)
endif()
pybind11_add_module(aif_python MODULE ${AIF_PY_SOURCES})
target_link_libraries(aif_python PRIVATE aif_io)
if(TARGET aifrender)
  # aif.Renderer (render_mode="rgb_array" of aif.gym): the renderer of `aif render`, linked
  # into the module, so its static library is position-independent too.
  set_target_properties(aifrender PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(aif_python PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(aif_python PRIVATE aifrender)
  target_compile_definitions(aif_python PRIVATE AIF_PY_WITH_RENDER=1)
endif()
target_compile_options(aif_python PRIVATE -Wall -Wextra)
set(AIF_PY_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/aif)
set_target_properties(aif_python PROPERTIES
  OUTPUT_NAME _aif
  LIBRARY_OUTPUT_DIRECTORY ${AIF_PY_PACKAGE_DIR})

# The pure-Python files, copied at build time so edits show up after `cmake --build`.
file(GLOB AIF_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aif/*.py)
set(AIF_PY_COPIED)
foreach(f ${AIF_PY_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${AIF_PY_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${AIF_PY_PACKAGE_DIR}/${name}
    DEPENDS ${f} VERBATIM)
  list(APPEND AIF_PY_COPIED ${AIF_PY_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(aif_python_files ALL DEPENDS ${AIF_PY_COPIED})
add_dependencies(aif_python aif_python_files)

# `cmake --install` puts the package where the interpreter looks for it under the install
# prefix (Debian, prefix /usr/local: lib/python3.X/dist-packages). The folder is kept relative
# to the prefix so `cmake --install build --prefix DIR` follows DIR.
if(NOT DEFINED AIF_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c [=[
import os, sys, sysconfig
prefix = os.path.normpath(sys.argv[1])
found = [p for p in sys.path if p.startswith(prefix + os.sep) and
         os.path.basename(os.path.normpath(p)) in ("dist-packages", "site-packages")]
path = found[0] if found else sysconfig.get_path(
    "platlib", "posix_prefix", vars={"base": prefix, "platbase": prefix})
print(os.path.relpath(path, prefix))
]=] ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE AIF_PY_SITE OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE AIF_PY_SITE_RC)
  if(NOT AIF_PY_SITE_RC EQUAL 0 OR AIF_PY_SITE STREQUAL "")
    set(AIF_PY_SITE lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
  endif()
  set(AIF_PYTHON_INSTALL_DIR ${AIF_PY_SITE} CACHE STRING
      "Where `cmake --install` puts the aif Python package (relative to the prefix)")
endif()
install(TARGETS aif_python LIBRARY DESTINATION ${AIF_PYTHON_INSTALL_DIR}/aif)
install(FILES ${AIF_PY_FILES} DESTINATION ${AIF_PYTHON_INSTALL_DIR}/aif)
