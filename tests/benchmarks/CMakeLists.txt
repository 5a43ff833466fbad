# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# Timings live here, never in tests. Built by the test command, run by hand:
#   build/tests/benchmarks/update_benchmark      (docs/performance.md has the figures)
# crowd_benchmark.cpp reaches the pool behind the C API for its per-stage breakdown.
find_package(Threads REQUIRED)
add_executable(update_benchmark update_benchmark.cpp crowd_benchmark.cpp)
target_link_libraries(update_benchmark PRIVATE enliven benchmark::benchmark Threads::Threads)
target_include_directories(update_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/bridge/src)
