# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
add_executable(enliven_demo npc_demo.cpp)
# enliven_scenario draws the demo's plot (gnuplot).
target_link_libraries(enliven_demo PRIVATE enliven enliven_scenario CLI11::CLI11 enliven_warnings)
add_subdirectory(viewer)
