# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# Rig, pose and the procedural controllers. Knows nothing of AI state.
# Globbed so that a new controller or tool file needs no edit here.
file(GLOB ENLIVEN_ANIMATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(enliven_animation STATIC ${ENLIVEN_ANIMATION_SOURCES})
add_library(Enliven::animation ALIAS enliven_animation)
target_include_directories(enliven_animation PUBLIC include PRIVATE src)
# Its objects also go into libenliven.so (bridge/CMakeLists.txt): hidden by default, so that
# only the C API is exported and calls inside the library need no interposition.
set_target_properties(enliven_animation PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(enliven_animation
  PUBLIC glm::glm pcg_cpp
  PRIVATE enliven_warnings enliven_codegen TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json muparser::muparser
          meshoptimizer::meshoptimizer)
target_compile_definitions(enliven_animation PUBLIC GLM_ENABLE_EXPERIMENTAL)
# The breathing job writes a run's pose on SSE2 lanes, and BreathingWaveform (one phase in
# plain float) must give the same bits: no fused multiply-adds in either, whatever -m flags
# a build adds (as mood/CMakeLists.txt does for the profile).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/breathing.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
