# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The per-frame runtime: the character pool and its stages (mood, body, gaze, blink, face,
# expressions, retarget), rigs as characters use them, and mapping files. A C++ engine can
# use it without the C API (enliven/runtime/runtime.h); the C API is a checked shim over it.
# It knows nothing of the C API: no file here includes enliven/enliven.h.
file(GLOB ENLIVEN_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The 8-lane passes (AVX2), chosen at run time on CPUs that have it: only on x86-64 with
# GCC or Clang, and never with FMA contraction, so that they give the 4-lane SSE2 passes'
# bits (simd_lanes.h). ENLIVEN_AVX2=OFF builds without them.
option(ENLIVEN_AVX2 "Build the AVX2 passes, chosen at run time" ON)
set(ENLIVEN_RUNTIME_AVX2_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/gaze_pose_pass_avx2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/look_at_batch_avx2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/idle_noise_pass_avx2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/grip_pass_avx2.cpp)
list(REMOVE_ITEM ENLIVEN_RUNTIME_SOURCES ${ENLIVEN_RUNTIME_AVX2_SOURCES})
set(ENLIVEN_RUNTIME_HAS_AVX2 OFF)
if(ENLIVEN_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$"
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(ENLIVEN_RUNTIME_HAS_AVX2 ON)
  list(APPEND ENLIVEN_RUNTIME_SOURCES ${ENLIVEN_RUNTIME_AVX2_SOURCES})
  set_source_files_properties(${ENLIVEN_RUNTIME_AVX2_SOURCES} PROPERTIES
    COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
endif()
add_library(enliven_runtime STATIC ${ENLIVEN_RUNTIME_SOURCES})
add_library(Enliven::runtime ALIAS enliven_runtime)
set_target_properties(enliven_runtime PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(enliven_runtime PUBLIC include)
if(ENLIVEN_RUNTIME_HAS_AVX2)
  target_compile_definitions(enliven_runtime PRIVATE ENLIVEN_GAZE_AVX2=1)
endif()
# nlohmann-json reads mapping files (offline, at rig creation).
target_link_libraries(enliven_runtime PUBLIC enliven_mood enliven_animation
  PRIVATE enliven_warnings enliven_codegen pcg_cpp nlohmann_json::nlohmann_json)
