#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The sanitizer runs of CI (docs/testing.md, "Sanitizers"):
#   1. every ctest test built with AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/;
#   2. the tests that run several threads built with ThreadSanitizer, in build-tsan/.
# Any report stops the test that made it (-fno-sanitize-recover=all, halt/abort on error), and
# the script exits non-zero when any stage fails. It prints the elapsed time of each stage.
#   scripts/sanitize.sh            # both
#   scripts/sanitize.sh asan|tsan  # one of them
set -euo pipefail
cd "$(dirname "$0")/.."

which="${1:-all}"
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
asan_dir="${ASAN_BUILD_DIR:-build-asan}"
tsan_dir="${TSAN_BUILD_DIR:-build-tsan}"
# The normal build folder holds the glTF validator (npm); the sanitizer builds share it
# rather than installing it twice. Node itself is not instrumented.
main_dir="${BUILD_DIR:-build}"
assets_dir="${ENLIVEN_ASSETS_DIR:-}"
if [[ -z "$assets_dir" && -d ../shared/assets ]]; then
  assets_dir="$(cd ../shared/assets && pwd)"
fi
# The threaded tests (grep the tests for std::thread): the expression evaluators on two
# threads, enl_context_update_range over two ranges of one context on two threads, and the
# short soak (a random game-AI script, ranges split anew every frame on 2 threads).
tsan_filter="${TSAN_FILTER:-OnTwoThreads|^soak[.]short$}"
# -O1: about 3x faster to run than -O0 under ASan, and the reports keep their lines.
sanitize_flags="-O1 -g"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"

BUILD_DIR="$main_dir" scripts/install-deps.sh test

validator_modules="$(mkdir -p "$main_dir/tools" && cd "$main_dir/tools" && pwd)"

failed=0
timings=()

# stage NAME COMMAND...: runs the command, records its time, remembers a failure.
stage() {
  local name="$1"
  shift
  local start=$SECONDS rc=0
  echo "sanitize: == $name"
  "$@" || rc=$?
  local t=$((SECONDS - start))
  local line
  line=$(printf '%-16s %3dm%02ds  %s' "$name" $((t / 60)) $((t % 60)) \
         "$([[ $rc -eq 0 ]] && echo ok || echo "FAILED (exit $rc)")")
  timings+=("$line")
  echo "sanitize: $line"
  [[ $rc -eq 0 ]] || failed=1
  return $rc
}

# configure DIR SANITIZERS: a sanitizer build of the libraries, tests, demo and command line
# (the scenario suite runs through it); no benchmark (no test runs it).
configure() {
  cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="$sanitize_flags" \
    -DCMAKE_C_FLAGS_DEBUG="$sanitize_flags" -DENLIVEN_SANITIZE="$2" \
    -DENLIVEN_BUILD_TESTS=ON -DENLIVEN_BUILD_BENCHMARKS=OFF -DENLIVEN_BUILD_TOOLS=ON \
    -DENLIVEN_BUILD_DEMOS=ON -DENLIVEN_ASSETS_DIR="$assets_dir" \
    -DENLIVEN_GLTF_VALIDATOR_MODULES="$validator_modules"
}

asan_build() {
  configure "$asan_dir" address,undefined && cmake --build "$asan_dir" -j "$jobs"
}

tsan_build() {
  configure "$tsan_dir" thread &&
    cmake --build "$tsan_dir" -j "$jobs" --target animation_tests bridge_tests enliven_soak
}

# GltfIoBadInput.OutOfMemoryIsItsOwnKind caps a child's address space so that the importer's
# 900 MiB allocation fails and must come back as kOutOfMemory. ASan aborts on a failed malloc
# by default; that one test runs with allocator_may_return_null=1, so the malloc returns null
# and the tests' operator new (tests/support/allocation_counter.h) throws std::bad_alloc as
# an unsanitized build does. Every other test keeps the default.
oom_test='GltfIoBadInput\.OutOfMemoryIsItsOwnKind'
# The soak's hour statistics (2.5 simulated hours, twice) take 2 minutes each in Release and
# test statistics, not memory: under ASan the short soak runs the same program and code paths.
long_soaks='^soak[.](hours|fails_on_injected_drift)$'
asan_run() {
  local rc=0
  ctest --test-dir "$asan_dir" --output-on-failure -j "$jobs" --timeout 900 -E "$oom_test|$long_soaks" || rc=1
  ASAN_OPTIONS="$ASAN_OPTIONS:allocator_may_return_null=1" \
    ctest --test-dir "$asan_dir" --output-on-failure --timeout 900 -R "$oom_test" \
    --no-tests=error || rc=1
  return $rc
}

asan() {
  stage "asan build" asan_build || return 0
  stage "asan run" asan_run || true
}

tsan() {
  stage "tsan build" tsan_build || return 0
  stage "tsan run" ctest --test-dir "$tsan_dir" --output-on-failure -j "$jobs" --timeout 900 \
    -R "$tsan_filter" --no-tests=error || true
}

case "$which" in
  all) asan; tsan ;;
  asan) asan ;;
  tsan) tsan ;;
  *) echo "usage: scripts/sanitize.sh [all|asan|tsan]" >&2; exit 2 ;;
esac

echo "sanitize: elapsed"
printf 'sanitize:   %s\n' "${timings[@]}"
exit "$failed"
