# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# libFuzzer targets (ENLIVEN_BUILD_FUZZERS, Clang only; docs/testing.md, "Fuzzing").
# The libraries are already instrumented by the top-level CMakeLists.txt; the targets add
# libFuzzer's main. `fuzzers` builds them all and fills the corpora in
# <build>/tests/fuzz/corpus/<target>/ (scripts/fuzz-smoke.sh runs them).
# tinygltf's parser instrumented like the rest (tinygltf_impl.cpp says why it wins over
# Debian's shared library).
add_library(enliven_fuzz_tinygltf OBJECT tinygltf_impl.cpp)
target_link_libraries(enliven_fuzz_tinygltf PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)

set(ENLIVEN_FUZZ_TARGETS fuzz_gltf fuzz_profile fuzz_mapping fuzz_expressions fuzz_api fuzz_scenario
  fuzz_viewer_control fuzz_look_at)
foreach(_t ${ENLIVEN_FUZZ_TARGETS})
  add_executable(${_t} ${_t}.cpp)
  # The harnesses reach the bridge's internal rig and mapping code (bridge/src).
  target_include_directories(${_t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/bridge/src)
  target_link_libraries(${_t} PRIVATE enliven enliven_warnings enliven_fuzz_tinygltf)
  target_compile_options(${_t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${_t} PRIVATE -fsanitize=fuzzer)
endforeach()

# Scenario files (bridge/scenario) are read by the command line and the scenario tests.
target_link_libraries(fuzz_scenario PRIVATE enliven_scenario)
# The live viewer's control posts: its scene and parser, built here from demos/viewer (the
# fuzz build leaves the demos and the viewer's server out).
target_sources(fuzz_viewer_control PRIVATE ${PROJECT_SOURCE_DIR}/demos/viewer/live_scene.cpp
  ${PROJECT_SOURCE_DIR}/demos/viewer/control.cpp)
target_include_directories(fuzz_viewer_control PRIVATE ${PROJECT_SOURCE_DIR}/demos/viewer)
target_link_libraries(fuzz_viewer_control PRIVATE enliven_scenario nlohmann_json::nlohmann_json)

add_executable(enliven_fuzz_make_seeds make_seeds.cpp)
target_link_libraries(enliven_fuzz_make_seeds PRIVATE enliven enliven_warnings nlohmann_json::nlohmann_json)
set(ENLIVEN_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_custom_target(fuzz_corpora
  COMMAND enliven_fuzz_make_seeds "${ENLIVEN_FUZZ_CORPUS_DIR}"
          "${CMAKE_CURRENT_SOURCE_DIR}/seeds" "${ENLIVEN_ASSETS_DIR}"
  COMMENT "Seeding the fuzz corpora in ${ENLIVEN_FUZZ_CORPUS_DIR}"
  VERBATIM)
add_custom_target(fuzzers ALL DEPENDS ${ENLIVEN_FUZZ_TARGETS} fuzz_corpora)
