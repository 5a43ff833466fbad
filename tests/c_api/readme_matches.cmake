# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# Fails unless a page's C example is the example file without its three header lines.
#   cmake -DEXAMPLE=readme_example.c -DREADME=README.md -P readme_matches.cmake
#   cmake -DEXAMPLE=bulk_example.c -DREADME=docs/c_api.md -P readme_matches.cmake
file(READ "${EXAMPLE}" example)
file(READ "${README}" readme)
string(REGEX REPLACE "^/\\*[^\n]*\n[^\n]*\\*/\n/\\*[^\n]*\\*/\n" "" body "${example}")
string(FIND "${readme}" "```c\n${body}```\n" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${README}'s C example differs from ${EXAMPLE}: copy the file's body "
                      "(after its three comment lines) into its ```c block")
endif()
