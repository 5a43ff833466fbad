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
// "input.target" (1 while a target is set).
//
// The format as WriteTraceCsv writes and ReadTraceCsv accepts it:
// - Comma-separated, one header line, then one line per row; no quoting (names hold no
//   commas). LF or CRLF line ends; blank lines only at the end.
// - Lines starting with '#' are comments, anywhere. Two are read: "# enliven trace: TITLE"
//   sets the title, and "# limits NAME V1 V2 ..." (space-separated) adds limits to column
//   NAME, which the header must hold (the line may come before it).
// - The header's first field is "time_s"; names are non-empty and unique.
// - Every row has as many fields as the header; each field is a whole number as
//   std::from_chars reads it (spaces around it allowed), "nan" for a value not taken
//   (plots leave a gap there); time_s is finite. Values are written with 6 significant
//   digits, time with 10 (6 would merge frames 1/60 s apart after 1000 s).
// Errors read "PATH:LINE: what is wrong", or carry the OS's reason (strerror).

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
