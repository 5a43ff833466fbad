# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# Scenarios (docs/scenarios.md): the file format, the runner that drives characters through
# the public C API only, the measures taken from the pose it returns, trace CSVs and plots.
# Used by the `enliven` command line and the scenario tests.
file(GLOB ENLIVEN_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(enliven_scenario STATIC ${ENLIVEN_SCENARIO_SOURCES})
target_include_directories(enliven_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# JsonIndex (mood/json_source.h) gives scenario errors their line and column.
target_link_libraries(enliven_scenario PUBLIC enliven
  PRIVATE enliven_mood enliven_warnings glm::glm nlohmann_json::nlohmann_json)
