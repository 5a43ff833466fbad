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
    ENLIVEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
enliven_test_binary(animation_tests animation enliven_animation)
# The gltf tests reach the importer/exporter and private helpers of the animation lib.
target_include_directories(animation_tests PRIVATE ${PROJECT_SOURCE_DIR}/animation/src)
enliven_test_binary(mood_tests mood enliven_mood)
enliven_test_binary(bridge_tests bridge enliven)

add_subdirectory(c_api)

if(ENLIVEN_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(benchmarks)
endif()
