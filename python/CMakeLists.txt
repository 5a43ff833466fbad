# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The Python package (python/enliven, docs/python.md) and its pytest suite (python/tests),
# run by ctest as python.pytest against this build's libenliven.so and enliven tool.
# Not in builds without the shared library: sanitizer and fuzz builds make none (an
# instrumented library needs the sanitizer runtime in the interpreter), nor does
# ENLIVEN_BUILD_SHARED=OFF.
if(NOT TARGET enliven_shared)
  message(STATUS "python tests skipped: no shared library in this build")
  return()
endif()

# The C compiler's sizes, offsets and macro values, that test_layout.py compares with cffi's.
add_executable(enliven_python_layout_probe tests/layout_probe.c)
target_include_directories(enliven_python_layout_probe PRIVATE
  ${PROJECT_SOURCE_DIR}/bridge/include)
set_target_properties(enliven_python_layout_probe PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)

# Debian's python3-cffi, python3-numpy and python3-pytest (scripts/install-deps.sh) belong to
# Debian's interpreter, /usr/bin/python3; a python3 found earlier on PATH (pyenv, a venv) may
# lack them. The first of ENLIVEN_PYTHON, python3 on PATH and Debian's that imports all
# three runs the suite; with none, run_pytest.py says what is missing and the test skips.
set(ENLIVEN_PYTHON "" CACHE FILEPATH "Python 3 with cffi, numpy and pytest, for python.pytest")
find_program(_enl_path_python python3 NO_CACHE)
find_program(_enl_debian_python python3 PATHS /usr/bin NO_DEFAULT_PATH NO_CACHE)
set(_enl_python "")
foreach(_candidate IN ITEMS ${ENLIVEN_PYTHON} ${_enl_path_python} ${_enl_debian_python})
  execute_process(COMMAND ${_candidate} -c "import cffi, numpy, pytest"
                  RESULT_VARIABLE _enl_imports OUTPUT_QUIET ERROR_QUIET)
  if(_enl_imports EQUAL 0)
    set(_enl_python ${_candidate})
    break()
  endif()
  if(NOT _enl_python_first)
    set(_enl_python_first ${_candidate})
  endif()
endforeach()
if(NOT _enl_python)
  if(NOT _enl_python_first)
    message(STATUS "python tests skipped: no python3")
    return()
  endif()
  set(_enl_python ${_enl_python_first})
  message(STATUS "python tests will skip: ${_enl_python} cannot import cffi, numpy and pytest "
                 "(scripts/install-deps.sh test installs them)")
endif()

set(_tool "")
if(TARGET enliven_cli)
  set(_tool "$<TARGET_FILE:enliven_cli>")
endif()
# No bytecode or pytest cache is written into the source tree.
add_test(NAME python.pytest
  COMMAND ${CMAKE_COMMAND} -E env
    PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}
    PYTHONDONTWRITEBYTECODE=1
    ENLIVEN_LIBRARY=$<TARGET_FILE:enliven_shared>
    ENLIVEN_HEADER=${PROJECT_SOURCE_DIR}/bridge/include/enliven/enliven.h
    ENLIVEN_TOOL=${_tool}
    ENLIVEN_LAYOUT_PROBE=$<TARGET_FILE:enliven_python_layout_probe>
    ENLIVEN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    ENLIVEN_ASSETS_DIR=${ENLIVEN_ASSETS_DIR}
    ENLIVEN_NM=${CMAKE_NM}
    ${_enl_python} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py
      -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest
      ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python.pytest PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
