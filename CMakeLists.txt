# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.22)
project(Enliven VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Install folders (lib, include, bin, lib/cmake, lib/pkgconfig): bridge/package.
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ENLIVEN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ENLIVEN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ENLIVEN_BUILD_DEMOS "Build the demo programs" ON)
option(ENLIVEN_BUILD_TOOLS "Build the enliven command line" ON)
set(ENLIVEN_ASSETS_DIR "" CACHE PATH
    "Folder of third-party test models (shared/assets); tests that need it skip when empty")
option(ENLIVEN_BUILD_FUZZERS
       "Build the libFuzzer targets (tests/fuzz) and instrument the libraries; Clang only" OFF)

# Every dependency is a Debian package (scripts/install-deps.sh); nothing is vendored
# or downloaded at build time.
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(muparser CONFIG REQUIRED)
# The importer decodes EXT_meshopt_compression buffers (libmeshoptimizer-dev).
find_package(meshoptimizer CONFIG REQUIRED)
# pcg-cpp (libpcg-cpp-dev) is header-only and ships no CMake config.
find_path(PCG_INCLUDE_DIR pcg_random.hpp REQUIRED)
add_library(pcg_cpp INTERFACE)
target_include_directories(pcg_cpp SYSTEM INTERFACE ${PCG_INCLUDE_DIR})

# Sanitizer builds (scripts/sanitize.sh, `make sanitize`): "address,undefined" or "thread",
# applied to every target so that the libraries, tests and demo are instrumented alike. Any
# report stops the program (-fno-sanitize-recover=all), so ctest sees it as a failure.
set(ENLIVEN_SANITIZE "" CACHE STRING
    "Sanitizers for every target: empty, address,undefined or thread (GCC/Clang)")
if(ENLIVEN_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "ENLIVEN_SANITIZE needs GCC or Clang")
  endif()
  add_compile_options(-fsanitize=${ENLIVEN_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ENLIVEN_SANITIZE})
endif()

add_library(enliven_warnings INTERFACE)
target_compile_options(enliven_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)

# Code generation for the libraries: the math functions never report through errno
# (Enliven never reads it), so std::sqrt is one instruction and loops that use it vectorise.
# Results are unchanged: this affects only errno, not rounding.
add_library(enliven_codegen INTERFACE)
target_compile_options(enliven_codegen INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)

if(ENLIVEN_BUILD_DEMOS OR ENLIVEN_BUILD_TOOLS)
  find_package(CLI11 CONFIG REQUIRED)
endif()

# libFuzzer is Clang's: with another compiler the option says so and builds as usual.
set(ENLIVEN_FUZZ OFF)
if(ENLIVEN_BUILD_FUZZERS)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(ENLIVEN_FUZZ ON)
    # Every library (and tinygltf, nlohmann-json and muParser code compiled into them) gets
    # coverage edges for libFuzzer and address/undefined checks; only the fuzz targets link
    # libFuzzer's main. UB aborts so that libFuzzer reports it as a crash.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                        -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
    add_link_options(-fsanitize=address,undefined)
  else()
    message(WARNING "ENLIVEN_BUILD_FUZZERS needs Clang (libFuzzer); the C++ compiler is "
                    "${CMAKE_CXX_COMPILER_ID}: the fuzz targets are skipped")
  endif()
endif()

add_subdirectory(animation)
add_subdirectory(mood)
add_subdirectory(bridge)

if(ENLIVEN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(ENLIVEN_BUILD_DEMOS)
  add_subdirectory(demos)
endif()

if(ENLIVEN_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
  # The Python package's pytest suite over libenliven.so (python/, docs/python.md).
  add_subdirectory(python)
endif()
