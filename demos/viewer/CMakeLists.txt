# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The live viewer (docs/watch_it.md): Enliven natively behind Debian's cpp-httplib, a
# three.js page served from this folder's web/ and three.js from <build>/tools.
# Without cpp-httplib (libcpp-httplib-dev) it is left out and says so.
# What the page sees and steers, without the server: the scene played by the scenario
# library and the page's control posts (tests/viewer tests it, tests/fuzz fuzzes it).
add_library(enliven_viewer_scene STATIC live_scene.cpp control.cpp)
target_include_directories(enliven_viewer_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(enliven_viewer_scene PUBLIC enliven enliven_scenario nlohmann_json::nlohmann_json
  PRIVATE enliven_warnings)

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CPP_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
endif()
if(NOT CPP_HTTPLIB_FOUND)
  message(STATUS "cpp-httplib not found: the live viewer is not built (apt-get install libcpp-httplib-dev)")
  return()
endif()
find_package(Threads REQUIRED)
add_executable(enliven_viewer viewer_main.cpp)
target_link_libraries(enliven_viewer PRIVATE enliven_viewer_scene PkgConfig::CPP_HTTPLIB
  CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads enliven_warnings)
# Where the page and the npm modules are by default; --web-dir and --modules-dir override.
target_compile_definitions(enliven_viewer PRIVATE
  ENLIVEN_VIEWER_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web"
  ENLIVEN_VIEWER_MODULES_DIR="${PROJECT_BINARY_DIR}/tools/node_modules")
