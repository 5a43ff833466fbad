# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The public C API and the character that composes mood and animation.
option(ENLIVEN_SHARED "Build the C API as a shared library" OFF)
if(ENLIVEN_SHARED)
  set(_enl_kind SHARED)
else()
  set(_enl_kind STATIC)
endif()
file(GLOB ENLIVEN_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(enliven ${_enl_kind} ${ENLIVEN_BRIDGE_SOURCES})
add_library(Enliven::enliven ALIAS enliven)
target_include_directories(enliven PUBLIC include PRIVATE src)
# nlohmann-json reads mapping files (offline, at rig creation).
target_link_libraries(enliven PUBLIC enliven_mood
  PRIVATE enliven_warnings enliven_codegen pcg_cpp nlohmann_json::nlohmann_json)
target_compile_definitions(enliven PRIVATE ENL_BUILDING_LIBRARY)
if(ENLIVEN_SHARED)
  target_compile_definitions(enliven PUBLIC ENL_SHARED)
  set_target_properties(enliven PROPERTIES CXX_VISIBILITY_PRESET hidden)
endif()

# The `enliven` command line (CLI11) and its scenario library, over the public C API only.
if(ENLIVEN_BUILD_TOOLS OR ENLIVEN_BUILD_TESTS OR ENLIVEN_FUZZ)
  add_subdirectory(scenario)
endif()
if(ENLIVEN_BUILD_TOOLS)
  file(GLOB ENLIVEN_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
  add_executable(enliven_cli ${ENLIVEN_TOOL_SOURCES})
  set_target_properties(enliven_cli PROPERTIES OUTPUT_NAME enliven)
  target_link_libraries(enliven_cli PRIVATE enliven enliven_scenario CLI11::CLI11 enliven_warnings)
endif()
