# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The per-frame runtime: the character pool and its stages (mood, body, gaze, blink, face,
# expressions, retarget), rigs as characters use them, and mapping files. A C++ engine can
# use it without the C API (enliven/runtime/runtime.h); the C API is a checked shim over it.
# It knows nothing of the C API: no file here includes enliven/enliven.h.
file(GLOB ENLIVEN_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(enliven_runtime STATIC ${ENLIVEN_RUNTIME_SOURCES})
add_library(Enliven::runtime ALIAS enliven_runtime)
set_target_properties(enliven_runtime PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(enliven_runtime PUBLIC include)
# nlohmann-json reads mapping files (offline, at rig creation).
target_link_libraries(enliven_runtime PUBLIC enliven_mood enliven_animation
  PRIVATE enliven_warnings enliven_codegen pcg_cpp nlohmann_json::nlohmann_json)
