# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# AI state and its mapping onto animation drives.
file(GLOB ENLIVEN_MOOD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(enliven_mood STATIC ${ENLIVEN_MOOD_SOURCES})
add_library(Enliven::mood ALIAS enliven_mood)
target_include_directories(enliven_mood PUBLIC include PRIVATE src)
# Its objects also go into libenliven.so (bridge/CMakeLists.txt): hidden by default, so that
# only the C API is exported and calls inside the library need no interposition.
set_target_properties(enliven_mood PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(enliven_mood PUBLIC enliven_animation PRIVATE enliven_warnings enliven_codegen nlohmann_json::nlohmann_json)
# The profile evaluates four characters at once with SSE2 intrinsics and one alone in plain
# float, and both must give the same bits: no fused multiply-adds in either, whatever -m
# flags a build adds (GCC fuses intrinsics' multiplies and adds too).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/curve.cpp src/profile.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off")
endif()
