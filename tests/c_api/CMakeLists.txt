# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The public header must compile cleanly as C99 and as C++, and a C program must be able
# to drive a character through it.
set(_strict -Wall -Wextra -pedantic -Werror)

add_library(enliven_header_c99 OBJECT header_c99.c)
target_include_directories(enliven_header_c99 PRIVATE ${PROJECT_SOURCE_DIR}/bridge/include)
set_target_properties(enliven_header_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(enliven_header_c99 PRIVATE ${_strict})

add_library(enliven_header_cpp OBJECT header_cpp.cpp)
target_include_directories(enliven_header_cpp PRIVATE ${PROJECT_SOURCE_DIR}/bridge/include)
target_compile_options(enliven_header_cpp PRIVATE ${_strict})

# The two header objects are linked into c_driver (which calls into both), so a header
# that stops compiling strictly fails the build, and ctest runs the driver.
foreach(_example c_driver readme_example bulk_example)
  add_executable(${_example} ${_example}.c $<TARGET_OBJECTS:enliven_header_c99>)
  set_target_properties(${_example} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
  target_compile_options(${_example} PRIVATE ${_strict})
  target_link_libraries(${_example} PRIVATE enliven)
  add_test(NAME c_api.${_example} COMMAND ${_example})
endforeach()
target_sources(c_driver PRIVATE $<TARGET_OBJECTS:enliven_header_cpp>)

# README.md prints readme_example.c, and docs/c_api.md bulk_example.c (an engine's frame):
# the copies must stay identical to the files.
add_test(NAME c_api.readme_matches_example
         COMMAND ${CMAKE_COMMAND} -DEXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/readme_example.c
                 -DREADME=${PROJECT_SOURCE_DIR}/README.md -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_matches.cmake)
add_test(NAME c_api.docs_match_bulk_example
         COMMAND ${CMAKE_COMMAND} -DEXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/bulk_example.c
                 -DREADME=${PROJECT_SOURCE_DIR}/docs/c_api.md -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_matches.cmake)
