# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
include(GoogleTest)

# One GoogleTest binary per module; test files are globbed (*_test.cpp). An optional fourth
# argument prefixes the ctest names (scenario_tests: "scenario.", so -R scenario finds them).
function(enliven_test_binary name dir lib)
  set(_prefix "${ARGV3}")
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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${_prefix}")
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
# The runtime as a C++ engine links it: without the C API (tests/runtime).
enliven_test_binary(runtime_tests runtime enliven_runtime)
# The lane-parallel passes are compared width by width through their private header.
target_include_directories(runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/bridge/runtime/src)
enliven_test_binary(bridge_tests bridge enliven)
# Jobs of the character runtime tested on their own (the face retarget's VRM rules).
target_include_directories(bridge_tests PRIVATE ${PROJECT_SOURCE_DIR}/bridge/src)
# The scenario library: its parser, measures on synthetic and real runs, CSV and plots.
enliven_test_binary(scenario_tests scenario enliven_scenario scenario.)
if(TARGET enliven_viewer_scene)  # demos/viewer, without its server
  enliven_test_binary(viewer_tests viewer enliven_viewer_scene viewer.)
endif()
foreach(_t animation_tests bridge_tests scenario_tests)
  if(TARGET ${_t})
    target_link_libraries(${_t} PRIVATE enliven_test_support)
  endif()
endforeach()

add_subdirectory(c_api)
# The installed package, built against from outside (docs/packaging.md).
add_subdirectory(package)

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

# The command line, as a user runs it: the report of a real model, a clear failure on a
# folder, and a bake onto the model that the validator accepts.
if(TARGET enliven_cli)
  add_test(NAME cli.inspect_builtin COMMAND enliven_cli inspect builtin)
  set_tests_properties(cli.inspect_builtin PROPERTIES
    PASS_REGULAR_EXPRESSION "bones: 38 of 50 roles bound; face: 52 of 52 ARKit channels bound")
  add_test(NAME cli.inspect_a_folder_fails COMMAND enliven_cli inspect ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli.inspect_a_folder_fails PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli.bad_arguments_fail COMMAND enliven_cli bake builtin --seconds -3)
  set_tests_properties(cli.bad_arguments_fail PROPERTIES WILL_FAIL TRUE)
  # `enliven plot` draws a trace CSV with gnuplot (scripts/install-deps.sh installs
  # gnuplot-nox; without it these fail and say so): the default panels of a small trace, and
  # a clear failure on a column the trace does not have.
  set(_trace "${CMAKE_CURRENT_SOURCE_DIR}/scenario/data/small_trace.csv")
  set(_plot "${CMAKE_CURRENT_BINARY_DIR}/output/cli_plot.svg")
  add_test(NAME cli.plot_writes_svg
    COMMAND sh -c "rm -f \"${_plot}\" && \"$<TARGET_FILE:enliven_cli>\" plot \"${_trace}\" -o \"${_plot}\" && grep -c 'gnuplot_plot_' \"${_plot}\" && grep -o '<text>guard: [a-zA-Z ]*</text>' \"${_plot}\" && grep -q '^</svg>' \"${_plot}\" && echo 'svg complete'"
  )
  # 8 columns and 2 limit lines in 6 panels, the last of them the AI state, and a whole SVG.
  set_tests_properties(cli.plot_writes_svg PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote [^\n]*cli_plot.svg\n10\n<text>guard: eyelids</text>.*<text>guard: AI state</text>\nsvg complete")
  add_test(NAME cli.plot_bad_column_fails
    COMMAND enliven_cli plot "${_trace}" -o "${CMAKE_CURRENT_BINARY_DIR}/output/cli_plot_bad.svg"
            --columns guard.head_yaw_deg,guard.nope)
  set_tests_properties(cli.plot_bad_column_fails PROPERTIES WILL_FAIL TRUE)
  if(ENLIVEN_ASSETS_DIR)
    set(_robot "${ENLIVEN_ASSETS_DIR}/RobotExpressive/RobotExpressive.glb")
    add_test(NAME cli.inspect_robot COMMAND enliven_cli inspect "${_robot}")
    set_tests_properties(cli.inspect_robot PROPERTIES
      PASS_REGULAR_EXPRESSION "bone head <- Head \\[name\\].*drive morph Angry <- anger")
    if(ENLIVEN_HAVE_VALIDATOR)
      set(_baked "${CMAKE_CURRENT_BINARY_DIR}/output/cli_robot_bake.glb")
      add_test(NAME cli.bake_robot_passes_the_validator
        COMMAND sh -c "\"$<TARGET_FILE:enliven_cli>\" bake \"${_robot}\" -o \"${_baked}\" --seconds 3 --emotion anger --look 30 && \"${ENLIVEN_NODE_EXECUTABLE}\" \"${ENLIVEN_GLTF_VALIDATOR_SCRIPT}\" --modules \"${ENLIVEN_GLTF_VALIDATOR_MODULES}\" --json \"${_baked}\"")
      # RobotExpressive itself carries ACCESSOR_WEIGHTS_NON_NORMALIZED; the bake adds none.
      set_tests_properties(cli.bake_robot_passes_the_validator PROPERTIES
        PASS_REGULAR_EXPRESSION "\"errorCodes\":\\[(\"ACCESSOR_WEIGHTS_NON_NORMALIZED\")?\\]")
    endif()
  endif()
endif()

# The scenario suite (tests/scenarios, docs/scenarios.md): each file is one ctest test run
# by the command line a game team uses. Scenarios on third-party models skip (exit 77) when
# no assets folder is configured, and fail when it is given but a model is missing.
if(TARGET enliven_cli)
  file(GLOB _scenarios CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.json)
  foreach(_file ${_scenarios})
    get_filename_component(_name ${_file} NAME_WE)
    add_test(NAME scenario.${_name} COMMAND enliven_cli scenario "${_file}" --assets "${ENLIVEN_ASSETS_DIR}")
    set_tests_properties(scenario.${_name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  # The demo scenes (demos/scenes, docs/scenarios.md "Scenes") hold expectations too: what a
  # viewer of each would notice. They are on the real models, so they skip without them.
  file(GLOB _scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/scenes/*.json)
  foreach(_file ${_scenes})
    get_filename_component(_name ${_file} NAME_WE)
    add_test(NAME scene.${_name} COMMAND enliven_cli scenario "${_file}" --assets "${ENLIVEN_ASSETS_DIR}")
    set_tests_properties(scene.${_name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  # Each of the first two scenes bakes into one .glb holding all its characters, which the
  # validator accepts with no error but RobotExpressive's own (ACCESSOR_WEIGHTS_NON_NORMALIZED,
  # in the source model). The crowd's file is 170 MB: validated by hand (docs/scenarios.md).
  if(ENLIVEN_HAVE_VALIDATOR AND ENLIVEN_ASSETS_DIR)
    foreach(_name tavern guard_post)
      set(_glb "${CMAKE_CURRENT_BINARY_DIR}/output/scene_${_name}.glb")
      add_test(NAME scene.${_name}.bake_passes_gltf_validator
        COMMAND sh -c "\"$<TARGET_FILE:enliven_cli>\" bake --scenario \"${PROJECT_SOURCE_DIR}/demos/scenes/${_name}.json\" --assets \"${ENLIVEN_ASSETS_DIR}\" -o \"${_glb}\" && \"${ENLIVEN_NODE_EXECUTABLE}\" \"${ENLIVEN_GLTF_VALIDATOR_SCRIPT}\" --modules \"${ENLIVEN_GLTF_VALIDATOR_MODULES}\" --json \"${_glb}\"")
      set_tests_properties(scene.${_name}.bake_passes_gltf_validator PROPERTIES
        PASS_REGULAR_EXPRESSION "wrote [^\n]*: [0-9]+ characters, [0-9]+ frames\n.*\"errorCodes\":\\[(\"ACCESSOR_WEIGHTS_NON_NORMALIZED\")?\\]")
    endforeach()
  endif()
  # The runner fails what fails: a scenario whose expectations cannot hold exits non-zero
  # and says what it measured.
  set(_impossible "${CMAKE_CURRENT_SOURCE_DIR}/scenario/data/impossible.json")
  add_test(NAME cli.scenario_failure_exits_non_zero COMMAND enliven_cli scenario "${_impossible}")
  set_tests_properties(cli.scenario_failure_exits_non_zero PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli.scenario_failure_says_what_it_measured COMMAND sh -c
    "\"$<TARGET_FILE:enliven_cli>\" scenario \"${_impossible}\"; test $? -eq 1")
  set_tests_properties(cli.scenario_failure_says_what_it_measured PROPERTIES
    PASS_REGULAR_EXPRESSION "FAIL npc blinks_per_minute \\[0, end s\\]: [0-9.]+ \\(expected <= 1\\).*PASS npc no_nan.*1 passed, 2 failed")
  add_test(NAME cli.scenario_bad_file_names_line_and_key COMMAND sh -c
    "\"$<TARGET_FILE:enliven_cli>\" scenario \"${CMAKE_CURRENT_SOURCE_DIR}/scenario/data/bad_key.json\"; test $? -eq 1")
  set_tests_properties(cli.scenario_bad_file_names_line_and_key PROPERTIES
    PASS_REGULAR_EXPRESSION "bad_key.json:7:18: /timeline/0/emotion/joyy: unknown emotion")
  add_test(NAME cli.trace_writes_csv COMMAND enliven_cli trace "${CMAKE_CURRENT_SOURCE_DIR}/scenarios/blink_request.json"
    -o "${CMAKE_CURRENT_BINARY_DIR}/output/blink_request.csv" --columns "npc.eyelid_closure[left],npc.head_yaw_deg")
  set_tests_properties(cli.trace_writes_csv PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*blink_request.csv: 1201 frames, 2 columns")
  add_test(NAME cli.bake_scenario COMMAND enliven_cli bake --scenario "${CMAKE_CURRENT_SOURCE_DIR}/scenarios/two_npcs_talking.json"
    -o "${CMAKE_CURRENT_BINARY_DIR}/output/talking.glb")
  set_tests_properties(cli.bake_scenario PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*talking.glb: 2 characters, [0-9]+ frames")
  add_test(NAME cli.bake_scenario_each COMMAND enliven_cli bake --scenario "${CMAKE_CURRENT_SOURCE_DIR}/scenarios/two_npcs_talking.json"
    -o "${CMAKE_CURRENT_BINARY_DIR}/output/talking.glb" --each)
  set_tests_properties(cli.bake_scenario_each PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*talking_a.glb: a, [0-9]+ frames.*talking_b.glb: b")
endif()

# The live viewer in headless Chromium (tests/viewer/browser_test.mjs, docs/watch_it.md):
# screenshots of the face compared region by region, no console error; it also renders the
# stills of docs/watch_it.md into output/viewer/stills. Skips (77) only when Chromium cannot
# be started; scripts/install-deps.sh test installs it and the npm modules in <build>/tools
# (the folder of the validator, ENLIVEN_GLTF_VALIDATOR_MODULES: the sanitizer builds share
# the main build's).
if(TARGET enliven_viewer AND ENLIVEN_NODE_EXECUTABLE)
  find_program(ENLIVEN_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
  set(_chromium chromium)
  if(ENLIVEN_CHROMIUM_EXECUTABLE)
    set(_chromium "${ENLIVEN_CHROMIUM_EXECUTABLE}")
  endif()
  add_test(NAME viewer.browser COMMAND "${ENLIVEN_NODE_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.mjs"
    --viewer "$<TARGET_FILE:enliven_viewer>" --scenario "${CMAKE_CURRENT_SOURCE_DIR}/viewer/face_closeup.json"
    --modules "${ENLIVEN_GLTF_VALIDATOR_MODULES}" --chromium "${_chromium}"
    --out "${CMAKE_CURRENT_BINARY_DIR}/output/viewer" --stills "${CMAKE_CURRENT_BINARY_DIR}/output/viewer/stills")
  # SwiftShader draws on the CPU: the test takes both cores while it runs.
  set_tests_properties(viewer.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 PROCESSORS 2)
endif()

# The soak (docs/testing.md, "Soak"; issue 12): a seeded random game-AI script through the
# C API on two contexts, one updated on 1 thread and one in ranges on 2, compared bit for
# bit and checked every frame, no channel stuck, the first and the last hour's figures
# equal, a replay bit-identical. `make soak` runs the long one; here a short one (replayed),
# simulated hours for the hours' figures, and the same program made to fail on purpose,
# which must say where.
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 CONFIG REQUIRED)
endif()
find_package(Threads REQUIRED)
add_executable(enliven_soak soak/soak.cpp soak/soak_checks.cpp)
target_link_libraries(enliven_soak PRIVATE enliven CLI11::CLI11 Threads::Threads enliven_warnings)
target_include_directories(enliven_soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(_soak_assets "")
if(ENLIVEN_ASSETS_DIR)
  set(_soak_assets --assets "${ENLIVEN_ASSETS_DIR}")
endif()
add_test(NAME soak.short COMMAND enliven_soak --characters 50 --seconds 60 ${_soak_assets} --replay --quiet)
# The hours' figures need many clusters of each rig: 16 characters on the built-in rig
# alone, 2.5 h at 30 fps (about 30 s on 2 cores).
set(_soak_hours --characters 16 --seconds 9000 --fps 30)
list(JOIN _soak_hours " " _soak_hours_text)
add_test(NAME soak.hours COMMAND enliven_soak ${_soak_hours} --quiet)
# exit code 1 and the report: the frame, the time, the character and the channel.
foreach(_inject dt seed bad-value replay)
  add_test(NAME soak.fails_on_injected_${_inject} COMMAND sh -c
    "\"$<TARGET_FILE:enliven_soak>\" --characters 8 --seconds 20 --inject-at 10 --inject ${_inject} --quiet; echo \"soak exit code $?\"")
endforeach()
add_test(NAME soak.fails_on_injected_stuck COMMAND sh -c
  "\"$<TARGET_FILE:enliven_soak>\" --characters 8 --seconds 60 --stuck-window 20 --inject-at 10 --inject stuck --quiet; echo \"soak exit code $?\"")
add_test(NAME soak.fails_on_injected_drift COMMAND sh -c
  "\"$<TARGET_FILE:enliven_soak>\" ${_soak_hours_text} --inject drift --quiet; echo \"soak exit code $?\"")
set(_soak_report "soak: FAIL at frame [0-9]+, t = 1[0-9][.][0-9]+ s: character [0-9]+ \\(handle")
set_tests_properties(soak.fails_on_injected_dt PROPERTIES PASS_REGULAR_EXPRESSION
  "${_soak_report}[^\n]*\\): (morph weight|bone) [0-9]+ '[^']+' [^\n]*differs: [^\n]* on 2 threads\nsoak exit code 1")
set_tests_properties(soak.fails_on_injected_seed PROPERTIES PASS_REGULAR_EXPRESSION
  "${_soak_report}[^\n]*seeded differently in context B\\): (morph weight|bone) [0-9]+ '[^']+' [^\n]*differs[^\n]*\nsoak exit code 1")
set_tests_properties(soak.fails_on_injected_replay PROPERTIES PASS_REGULAR_EXPRESSION
  "soak: FAIL at frame [0-9]+, t = 1[0-9][.][0-9]+ s: the replay differs from the first run: digest [0-9a-f]+ at frame [0-9]+, the first run's [0-9a-f]+ at frame [0-9]+ [^\n]*\nsoak exit code 1")
set_tests_properties(soak.fails_on_injected_stuck PROPERTIES PASS_REGULAR_EXPRESSION
  "soak: FAIL at frame [0-9]+, t = [0-9.]+ s: character [0-9]+ \\(handle[^\n]*\\): (breathing bone|head rotation|left eye's blink|right eye's blink) \\([^\n]*\\) stuck: it has moved by no more than [^\n]* since t = 1[0-9][.][0-9]+ s, 2[0-9][.][0-9] s \\(window 20 s\\)[^\n]*\nsoak exit code 1")
set_tests_properties(soak.fails_on_injected_drift PROPERTIES PASS_REGULAR_EXPRESSION
  "soak: FAIL at frame [0-9]+, t = 9000[.][0-9]+ s: the pose's figures differ between the first and the last hour: [^\n]*weight builtin 'eyeBlinkLeft' [^\n]*\nsoak exit code 1")
set_tests_properties(soak.fails_on_injected_bad-value PROPERTIES PASS_REGULAR_EXPRESSION
  "${_soak_report}[^\n]*\\): morph weight 0 '[^']+' is nan, outside \\[0, 1\\]\nsoak exit code 1")
