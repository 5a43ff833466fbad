# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The installed package, used from outside as a game's build would (docs/packaging.md):
# package.install stages `cmake --install` in <build>/tests/package/work (a fixture the
# other steps need, so they run after it, in order); package.symbols checks what
# libenliven.so exports; package.cmake_* and package.pkgconfig_* build consumer/ against the
# installed tree and run it. check_package.sh says what each step checks.
# Not in sanitizer builds (an instrumented library needs instrumented programs; they build
# no shared library) nor without the shared library (ENLIVEN_BUILD_SHARED=OFF).
if(NOT TARGET enliven_shared)
  message(STATUS "package tests skipped: no shared library in this build")
  return()
endif()
find_program(ENLIVEN_PKG_CONFIG NAMES pkg-config pkgconf)
if(NOT CMAKE_NM OR NOT CMAKE_READELF)
  message(STATUS "package tests skipped: nm or readelf not found")
  return()
endif()

set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_tool "")
if(TARGET enliven_cli)
  set(_tool 1)
endif()
set(_env
  ENL_WORK=${_work}
  ENL_BUILD_DIR=${PROJECT_BINARY_DIR}
  ENL_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  ENL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
  ENL_VERSION=${PROJECT_VERSION}
  ENL_CMAKE=${CMAKE_COMMAND}
  ENL_GENERATOR=${CMAKE_GENERATOR}
  ENL_CC=${CMAKE_C_COMPILER}
  ENL_NM=${CMAKE_NM}
  ENL_READELF=${CMAKE_READELF}
  ENL_PKG_CONFIG=${ENLIVEN_PKG_CONFIG}
  ENL_EXPECT_TOOL=${_tool})
set(_check sh ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh)

add_test(NAME package.install COMMAND ${CMAKE_COMMAND} -E env ${_env} ${_check} install)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP enliven_package TIMEOUT 300)

set(_steps "symbols" "cmake shared" "cmake static" "cmake use_static")
if(ENLIVEN_PKG_CONFIG)
  list(APPEND _steps "pkgconfig shared" "pkgconfig static")
else()
  message(STATUS "pkg-config not found: the package's pkg-config tests are skipped")
endif()
foreach(_step IN LISTS _steps)
  separate_arguments(_args UNIX_COMMAND "${_step}")
  string(REPLACE " " "_" _name "${_step}")
  add_test(NAME package.${_name} COMMAND ${CMAKE_COMMAND} -E env ${_env} ${_check} ${_args})
  set_tests_properties(package.${_name} PROPERTIES FIXTURES_REQUIRED enliven_package
    # One configure and build of a tiny C program; generous on a loaded machine.
    TIMEOUT 300)
endforeach()
