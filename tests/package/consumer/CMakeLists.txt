# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# A game's own build, outside the tree, against an installed Enliven (tests/package):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix> [-DENLIVEN_TARGET=Enliven::enliven_static]
cmake_minimum_required(VERSION 3.22)
project(enliven_consumer LANGUAGES C)

set(ENLIVEN_TARGET Enliven::enliven CACHE STRING "The Enliven target to link")
find_package(Enliven 0.1 REQUIRED)

add_executable(consumer main.c)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(consumer PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(consumer PRIVATE ${ENLIVEN_TARGET})
