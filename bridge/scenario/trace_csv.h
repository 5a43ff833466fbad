// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The trace CSV: chosen channels and measures of a run over time, one row per frame.
//
//   # enliven trace: tests/scenarios/tired.json
//   # limits guard.head_yaw_deg -60 60
//   time_s,guard.weight[eyeBlinkLeft],guard.head_yaw_deg,guard.input.fatigue
//   0,0,0,0.9
//
// Column names are CHARACTER.MEASURE, with the measure's parameter in brackets:
// "weight[MORPH]", "bone[ROLE.CHANNEL]", "eye_yaw_deg[left]", "emotion_score[joy]",
// "grip_curl_deg[right]"; the scenario's inputs are "input.fatigue", "input.pain",
// "input.pleasure", "input.arousal", "input.dominance", "input.emotion[joy]",
// "input.target" (1 while a target is set). Comment lines start with '#'.

#include <string>
#include <vector>

namespace enliven::scenario {

struct TraceColumn {
  std::string name;
  std::vector<double> values;  ///< One per row.
  std::vector<double> limits;  ///< Lines a plot draws (e.g. the head's yaw limits).
};

struct TraceTable {
  std::string title;
  std::vector<double> time;          ///< Seconds, one per row.
  std::vector<TraceColumn> columns;  ///< Each as long as `time`.
  /// The column named `name`, or null.
  const TraceColumn* Find(const std::string& name) const;
};

/// Writes `table` as a trace CSV. False with `*error` (the OS's reason) when it cannot.
bool WriteTraceCsv(const std::string& path, const TraceTable& table, std::string* error);

/// Reads a trace CSV written by WriteTraceCsv (or by hand in that format). False with
/// `*error` naming the line when it is not one.
bool ReadTraceCsv(const std::string& path, TraceTable* out, std::string* error);

}  // namespace enliven::scenario
