#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets (Clang, ENLIVEN_BUILD_FUZZERS) and runs each for
# FUZZ_SECONDS (default 30) on its corpus; exits non-zero at the first target that finds a
# crash, leak or timeout (the input is left in $BUILD_DIR/tests/fuzz/crashes/).
#   scripts/fuzz-smoke.sh                    # every target, 30 s each (CI)
#   FUZZ_SECONDS=600 scripts/fuzz-smoke.sh fuzz_gltf
# BUILD_DIR (default build-fuzz), ASSETS_DIR (the third-party models that seed fuzz_gltf;
# default ../shared/assets when it exists), JOBS (default nproc).
# FUZZ_RUNS=N runs each target for N inputs with a fixed seed instead of for a time: the
# same inputs on every machine, so CI's smoke stage is reproducible (a finding there can be
# replayed exactly); by time, each run explores new inputs.
set -euo pipefail

cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build-fuzz}"
seconds="${FUZZ_SECONDS:-30}"
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
assets="${ASSETS_DIR:-}"
if [[ -z "$assets" && -d ../shared/assets ]]; then assets="$(cd ../shared/assets && pwd)"; fi
targets=("$@")
((${#targets[@]})) || targets=(fuzz_gltf fuzz_profile fuzz_mapping fuzz_expressions fuzz_api fuzz_scenario fuzz_viewer_control fuzz_look_at)

BUILD_DIR="$build_dir" scripts/install-deps.sh fuzz
CC=clang-14 CXX=clang++-14 cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DENLIVEN_BUILD_FUZZERS=ON -DENLIVEN_BUILD_TESTS=OFF -DENLIVEN_BUILD_BENCHMARKS=OFF \
  -DENLIVEN_BUILD_DEMOS=OFF -DENLIVEN_BUILD_TOOLS=OFF -DENLIVEN_ASSETS_DIR="$assets"
cmake --build "$build_dir" --target fuzzers -j "$jobs"

fuzz_dir="$build_dir/tests/fuzz"
if [[ -n "${FUZZ_RUNS:-}" ]]; then budget_label="$FUZZ_RUNS inputs (seed 1)"; else budget_label="$seconds s"; fi
mkdir -p "$fuzz_dir/crashes"
for t in "${targets[@]}"; do
  echo "fuzz-smoke: $t for $budget_label"
  # -rss_limit_mb: the glTF target holds whole models; 4 GB is libFuzzer's ASan-sized cap.
  rc=0
  if [[ -n "${FUZZ_RUNS:-}" ]]; then
    budget=(-runs="$FUZZ_RUNS" -seed=1)
  else
    budget=(-max_total_time="$seconds")
  fi
  "$fuzz_dir/$t" "${budget[@]}" -print_final_stats=1 -rss_limit_mb=4096 \
    -artifact_prefix="$fuzz_dir/crashes/$t-" "$fuzz_dir/corpus/$t" >"$fuzz_dir/$t.log" 2>&1 || rc=$?
  grep -E "^#[0-9]+[[:space:]]+DONE|^stat::number_of_executed_units|^stat::average_exec_per_sec|ERROR:|SUMMARY:|violated" \
    "$fuzz_dir/$t.log" || true
  if [[ $rc -ne 0 ]]; then
    echo "fuzz-smoke: $t failed (exit $rc); see $fuzz_dir/$t.log and $fuzz_dir/crashes/" >&2
    exit 1
  fi
done
echo "fuzz-smoke: every target ran $budget_label without a finding"
