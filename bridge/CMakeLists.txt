# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The public C API: a checked shim (src/) over the per-frame runtime (runtime/).
#
# Three products from one compilation (docs/packaging.md):
# - `enliven` (libenliven_bridge.a): the C shim alone, linking enliven_runtime, enliven_mood
#   and enliven_animation. The tree's own programs and tests link it; they reach the shim's
#   internal headers (bridge/src) and the C++ libraries below it.
# - `enliven_static` (libenliven.a) and `enliven_shared` (libenliven.so): the C API as
#   installed, both made of the objects of the three libraries ($<TARGET_OBJECTS>), so no
#   source is compiled twice.
# The installed archive holds mood and animation too, rather than installing them as
# libraries of their own: a game links one file and sees one name, and the C++ libraries
# stay internal (no export set, no installed header, no promise about them). What the archive still
# needs from outside (tinygltf, muParser, meshoptimizer; Debian ships them as shared
# libraries only) is in the CMake package (find_dependency) and in enliven.pc (Libs.private).
option(ENLIVEN_BUILD_SHARED "Build libenliven.so beside libenliven.a" ON)
if(DEFINED ENLIVEN_SHARED)
  message(WARNING "ENLIVEN_SHARED is gone: libenliven.a and libenliven.so are both built "
                  "(ENLIVEN_BUILD_SHARED=OFF skips the shared one); docs/packaging.md")
  unset(ENLIVEN_SHARED CACHE)
endif()

add_subdirectory(runtime)

file(GLOB ENLIVEN_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(enliven STATIC ${ENLIVEN_BRIDGE_SOURCES})
add_library(Enliven::enliven ALIAS enliven)
# libenliven.a is the installed archive (below); this one holds the bridge only.
set_target_properties(enliven PROPERTIES OUTPUT_NAME enliven_bridge
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(enliven PUBLIC include PRIVATE src)
target_link_libraries(enliven PUBLIC enliven_runtime
  PRIVATE enliven_warnings enliven_codegen)
target_compile_definitions(enliven PRIVATE ENL_BUILDING_LIBRARY)

set(_enl_objects $<TARGET_OBJECTS:enliven> $<TARGET_OBJECTS:enliven_runtime>
                 $<TARGET_OBJECTS:enliven_mood>
                 $<TARGET_OBJECTS:enliven_animation>)
# The shared libraries that the animation objects call into (the rest is header-only).
set(_enl_external_libs TinyGLTF::TinyGLTF muparser::muparser meshoptimizer::meshoptimizer)

add_library(enliven_static STATIC ${_enl_objects})
add_library(Enliven::enliven_static ALIAS enliven_static)
set_target_properties(enliven_static PROPERTIES OUTPUT_NAME enliven EXPORT_NAME enliven_static
  LINKER_LANGUAGE CXX)
target_include_directories(enliven_static PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(enliven_static PRIVATE ${_enl_external_libs})
# The archive is C++ inside. CMake links a program with the C++ driver only when the program's
# project enables CXX; a C-only project links with cc, and gets the C++ runtime from here.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  target_link_libraries(enliven_static INTERFACE "$<$<NOT:$<LINK_LANGUAGE:CXX>>:stdc++;m>")
endif()

# Sanitizer and fuzzer builds instrument every object; no test there uses the shared library,
# and an instrumented one would need the sanitizer runtime in every program that loads it.
if(ENLIVEN_BUILD_SHARED AND NOT ENLIVEN_SANITIZE AND NOT ENLIVEN_FUZZ)
  add_library(enliven_shared SHARED ${_enl_objects})
  add_library(Enliven::enliven_shared ALIAS enliven_shared)
  # 0.x: any minor release may change the ABI, so the SONAME carries the minor
  # (libenliven.so.0.1); from 1.0 on, the major alone.
  if(PROJECT_VERSION_MAJOR EQUAL 0)
    set(_enl_soversion ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  else()
    set(_enl_soversion ${PROJECT_VERSION_MAJOR})
  endif()
  set_target_properties(enliven_shared PROPERTIES OUTPUT_NAME enliven EXPORT_NAME enliven_shared
    VERSION ${PROJECT_VERSION} SOVERSION ${_enl_soversion} LINKER_LANGUAGE CXX)
  target_include_directories(enliven_shared PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_definitions(enliven_shared INTERFACE ENL_SHARED)
  target_link_libraries(enliven_shared PRIVATE ${_enl_external_libs})
  # Hidden visibility leaves out Enliven's own C++, but not what other headers mark visible:
  # without the version script 26 more symbols are exported (std::_Hashtable and _Rb_tree
  # instances, mu::ParserError's typeinfo). The script makes all but enl_* local.
  set(_enl_map ${CMAKE_CURRENT_SOURCE_DIR}/package/enliven.map)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_link_options(enliven_shared PRIVATE "LINKER:--version-script=${_enl_map}")
    set_target_properties(enliven_shared PROPERTIES LINK_DEPENDS ${_enl_map})
    # Every symbol resolved at link time: a missing library fails here, not in the game.
    target_link_options(enliven_shared PRIVATE "LINKER:-z,defs")
  endif()
endif()

# The `enliven` command line (CLI11) and its scenario library, over the public C API only.
if(ENLIVEN_BUILD_TOOLS OR ENLIVEN_BUILD_TESTS OR ENLIVEN_BUILD_DEMOS OR ENLIVEN_FUZZ)
  add_subdirectory(scenario)
endif()
if(ENLIVEN_BUILD_TOOLS)
  file(GLOB ENLIVEN_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
  add_executable(enliven_cli ${ENLIVEN_TOOL_SOURCES})
  set_target_properties(enliven_cli PROPERTIES OUTPUT_NAME enliven)
  target_link_libraries(enliven_cli PRIVATE enliven enliven_scenario CLI11::CLI11 enliven_warnings)
endif()

add_subdirectory(package)
