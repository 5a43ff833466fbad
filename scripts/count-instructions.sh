#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# Instructions per character per frame of enl_context_update, in all and per stage, counted
# by Valgrind's callgrind on the benchmark's 100-character crowd (docs/performance.md).
# Unlike times, the counts do not move with the load of a shared machine, so they are what
# an A/B comparison of two builds should use:
#   scripts/count-instructions.sh [BENCHMARK_BINARY] [BENCHMARK_NAME]
# Defaults: build/tests/benchmarks/update_benchmark and BM_ContextUpdate/100 (the other
# crowd benchmarks of that binary take the same form, e.g. BM_ContextUpdateTracking/100).
# The count includes the crowd's 120 warm-up frames; MIN_TIME=0.3 (seconds of benchmark,
# default 0.01) runs enough frames after them for the steady state of a benchmark whose
# frames are slower (tracking, mood changing: at 0.01 they run one frame past warm-up).
set -euo pipefail

bin="${1:-build/tests/benchmarks/update_benchmark}"
name="${2:-BM_ContextUpdate/100}"
characters="${name##*/}"
command -v valgrind >/dev/null || { echo "count-instructions: needs valgrind" >&2; exit 1; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

valgrind --tool=callgrind --callgrind-out-file="$out/cg.out" "$bin" \
  --benchmark_filter="^${name}\$" --benchmark_min_time="${MIN_TIME:-0.01}" >"$out/log" 2>&1
# --threshold=100: every function (by default the listing stops at 99 % of the total,
# which the crowd's creation dominates, and the small per-frame functions fell off it).
callgrind_annotate --threshold=100 --inclusive=yes --tree=caller "$out/cg.out" >"$out/tree" 2>/dev/null
callgrind_annotate --threshold=100 --inclusive=yes "$out/cg.out" >"$out/flat" 2>/dev/null

# "N (p%)  < caller (Kx)" above "N  *  ???:enl_context_update": K frames, N instructions.
read -r total frames < <(awk '
  /< .*BM_/ { n = $1; gsub(",", "", n); c = $0; sub(/.*\(/, "", c); sub(/x\).*/, "", c); gsub(",", "", c) }
  /\*  .*:enl_context_update / { print n, c; exit }' "$out/tree")
[[ -n "${frames:-}" ]] || { echo "count-instructions: no enl_context_update calls found" >&2; exit 1; }
per() { awk -v n="$1" -v d="$((frames * characters))" 'BEGIN { printf "%.0f", n / d }'; }
echo "$name: $frames frames of $characters characters"
echo "enl_context_update: $(per "$total") instructions per character per frame"
# Each stage, inclusive of what it calls.
for f in MoodStage::Run ProfileJob::Run CharacterPool::ApplyProfileDrives \
         CharacterPool::RunBodyStage BreathingJob::Run GripJob::Run IdleNoiseJob::Run \
         ComposeBodyPose GazeStage::Run SaccadeJob::Run GazeJob::Run 'gaze_pass::Lanes<' \
         CharacterPool::RunBlinkStage CharacterPool::RunFaceStage CharacterPool::RunExpressions \
         CharacterPool::RunRetargetStage; do
  pattern="::$f("
  [[ "$f" == *'<' ]] && pattern="::$f"  # a template: any instantiation (the lane width used)
  n="$( (grep -F "$pattern" "$out/flat" || true) | head -1 | awk '{ n = $1; gsub(",", "", n); print n }')"
  if [[ -n "$n" ]]; then printf '  %-32s %6s\n' "$f" "$(per "$n")"; else printf '  %-32s %6s\n' "$f" "- (inlined or absent)"; fi
done
