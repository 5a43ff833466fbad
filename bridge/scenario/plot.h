// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Plots of a trace CSV (trace_csv.h) drawn by gnuplot (Debian's gnuplot-nox): one panel per
// group of columns over time, with horizontal lines for limits, as SVG or PNG, so a person
// can look at a run instead of reading numbers.

#include <string>
#include <vector>

#include "trace_csv.h"

namespace enliven::scenario {

struct PlotPanel {
  std::string title;                 ///< e.g. "guard: eyelids".
  std::vector<std::string> columns;  ///< CSV column names drawn in this panel.
  std::vector<double> limits;        ///< Horizontal dashed lines (e.g. +-60 deg).
  std::string y_label;               ///< e.g. "weight", "deg".
};

struct PlotRequest {
  std::string csv_path;              ///< A trace CSV: first column "time_s".
  std::string out_path;              ///< .svg or .png (chosen by the extension).
  std::string title;                 ///< Over all panels.
  std::vector<PlotPanel> panels;     ///< Empty: DefaultPanels() of the CSV's columns.
  int width = 1200;                  ///< Pixels.
  int panel_height = 220;            ///< Pixels per panel.
};

/// Panels for a trace CSV's columns (names as trace_csv.h makes them): per character, its
/// eyelids, breathing, head angles, eye angles, other face weights, bones and AI inputs,
/// each group only when its columns are present; a column's limits (the CSV's "# limits"
/// lines, read by ReadTraceCsv) become the panel's limit lines.
std::vector<PlotPanel> DefaultPanels(const TraceTable& table);

/// Draws `request` with gnuplot. False with `*error` (gnuplot missing, CSV unreadable, a
/// column not in the CSV, gnuplot failed with its message).
bool Plot(const PlotRequest& request, std::string* error);

}  // namespace enliven::scenario
