# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
add_executable(enliven_demo npc_demo.cpp)
target_link_libraries(enliven_demo PRIVATE enliven CLI11::CLI11 enliven_warnings)
