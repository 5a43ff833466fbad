# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# Timings live here, never in tests. Built by the test command, run by hand:
#   build/tests/benchmarks/update_benchmark
add_executable(update_benchmark update_benchmark.cpp)
target_link_libraries(update_benchmark PRIVATE enliven benchmark::benchmark)
