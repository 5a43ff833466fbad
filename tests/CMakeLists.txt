# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
include(GoogleTest)

# One GoogleTest binary per module; test files are globbed (*_test.cpp).
function(enliven_test_binary name dir lib)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT _sources)
    return()
  endif()
  add_executable(${name} ${_sources})
  target_link_libraries(${name} PRIVATE ${lib} enliven_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    ENLIVEN_ASSETS_DIR_DEFAULT="${ENLIVEN_ASSETS_DIR}"
    ENLIVEN_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
    ENLIVEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    # Where the glTF validator is, as found at configure time; the environment
    # variables of the same names without _DEFAULT override them.
    ENLIVEN_NODE_DEFAULT="${ENLIVEN_VALIDATOR_NODE}"
    ENLIVEN_GLTF_VALIDATOR_DEFAULT="${ENLIVEN_VALIDATOR_SCRIPT}"
    ENLIVEN_GLTF_VALIDATOR_MODULES_DEFAULT="${ENLIVEN_VALIDATOR_MODULES}"
    # gltfpack (Debian package gltfpack) makes a meshopt-compressed model for the bake
    # test; "" when it is missing, and that test skips.
    ENLIVEN_GLTFPACK_DEFAULT="${ENLIVEN_GLTFPACK}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# The Khronos glTF validator runs under node from <build>/tools (scripts/install-deps.sh
# puts it there). Without node or the validator the tests that need it skip and say so.
find_program(ENLIVEN_NODE_EXECUTABLE node)
set(ENLIVEN_GLTF_VALIDATOR_MODULES "${PROJECT_BINARY_DIR}/tools" CACHE PATH
    "Folder holding node_modules/gltf-validator")
set(ENLIVEN_GLTF_VALIDATOR_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/tools/validate_gltf.mjs")
set(ENLIVEN_HAVE_VALIDATOR OFF)
set(ENLIVEN_VALIDATOR_NODE "")
set(ENLIVEN_VALIDATOR_SCRIPT "")
set(ENLIVEN_VALIDATOR_MODULES "")
if(ENLIVEN_NODE_EXECUTABLE AND EXISTS "${ENLIVEN_GLTF_VALIDATOR_MODULES}/node_modules/gltf-validator")
  set(ENLIVEN_HAVE_VALIDATOR ON)
  set(ENLIVEN_VALIDATOR_NODE "${ENLIVEN_NODE_EXECUTABLE}")
  set(ENLIVEN_VALIDATOR_SCRIPT "${ENLIVEN_GLTF_VALIDATOR_SCRIPT}")
  set(ENLIVEN_VALIDATOR_MODULES "${ENLIVEN_GLTF_VALIDATOR_MODULES}")
else()
  message(STATUS "glTF validator not found: the validator tests will skip")
endif()

# Test support compiled once: derived variants of the third-party models (scaled armature,
# facing -Z, gltfpack-compressed; tests/support/model_variants.h). Without gltfpack the
# compressed variants skip; the environment variable ENLIVEN_GLTFPACK overrides it.
find_program(ENLIVEN_GLTFPACK_EXECUTABLE gltfpack)
set(_gltfpack "")
if(ENLIVEN_GLTFPACK_EXECUTABLE)
  set(_gltfpack "${ENLIVEN_GLTFPACK_EXECUTABLE}")
endif()
add_library(enliven_test_support STATIC support/model_variants.cpp)
target_link_libraries(enliven_test_support PUBLIC glm::glm
  PRIVATE enliven_warnings nlohmann_json::nlohmann_json)
target_include_directories(enliven_test_support PRIVATE ${PROJECT_SOURCE_DIR}/animation/src)
target_compile_definitions(enliven_test_support PRIVATE
  ENLIVEN_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  ENLIVEN_GLTFPACK_DEFAULT="${_gltfpack}"
  ENLIVEN_NODE_DEFAULT="${ENLIVEN_VALIDATOR_NODE}"
  ENLIVEN_GLTF_VALIDATOR_DEFAULT="${ENLIVEN_VALIDATOR_SCRIPT}"
  ENLIVEN_GLTF_VALIDATOR_MODULES_DEFAULT="${ENLIVEN_VALIDATOR_MODULES}")
set(ENLIVEN_GLTFPACK "${_gltfpack}")

enliven_test_binary(animation_tests animation enliven_animation)
# The gltf tests reach the importer/exporter and private helpers of the animation lib.
target_include_directories(animation_tests PRIVATE ${PROJECT_SOURCE_DIR}/animation/src)
# gltfpack (Debian package gltfpack) makes the EXT_meshopt_compression files the importer
# test reads; without it that test skips and says so. ENLIVEN_GLTFPACK in the environment wins.
find_program(ENLIVEN_GLTFPACK_EXECUTABLE gltfpack)
set(_gltfpack "")
if(ENLIVEN_GLTFPACK_EXECUTABLE)
  set(_gltfpack "${ENLIVEN_GLTFPACK_EXECUTABLE}")
else()
  message(STATUS "gltfpack not found: the meshopt import test will skip")
endif()
target_compile_definitions(animation_tests PRIVATE ENLIVEN_GLTFPACK_DEFAULT="${_gltfpack}")
enliven_test_binary(mood_tests mood enliven_mood)
enliven_test_binary(bridge_tests bridge enliven)
# Jobs of the character runtime tested on their own (the face retarget's VRM rules).
target_include_directories(bridge_tests PRIVATE ${PROJECT_SOURCE_DIR}/bridge/src)
foreach(_t animation_tests bridge_tests)
  if(TARGET ${_t})
    target_link_libraries(${_t} PRIVATE enliven_test_support)
  endif()
endforeach()

add_subdirectory(c_api)

if(ENLIVEN_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(benchmarks)
endif()

# The demo is part of the suite: in its no-output mode its summary must be in the human
# range (it exits non-zero otherwise), and its bake must pass the glTF validator.
if(TARGET enliven_demo)
  add_test(NAME demo.summary COMMAND enliven_demo --no-output --seconds 300)
  if(ENLIVEN_HAVE_VALIDATOR)
    set(_demo_out ${CMAKE_CURRENT_BINARY_DIR}/output/demo)
    add_test(NAME demo.bake_passes_gltf_validator
      COMMAND sh -c "\"$<TARGET_FILE:enliven_demo>\" --seconds 20 --out-dir \"${_demo_out}\" && \"${ENLIVEN_NODE_EXECUTABLE}\" \"${ENLIVEN_GLTF_VALIDATOR_SCRIPT}\" --modules \"${ENLIVEN_GLTF_VALIDATOR_MODULES}\" \"${_demo_out}/enliven_demo.glb\"")
  endif()
endif()
