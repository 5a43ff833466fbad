// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Plots of a trace CSV (trace_csv.h) drawn by gnuplot (Debian's gnuplot-nox): one panel per
// group of columns over time, with horizontal lines for limits, as SVG or PNG, so a person
// can look at a run instead of reading numbers. gnuplot is found on PATH, or is the program
// the environment variable ENLIVEN_GNUPLOT names; it reads the data from the CSV itself.

#include <cstddef>
#include <string>
#include <vector>

#include "trace_csv.h"

namespace enliven::scenario {

struct PlotPanel {
  std::string title;                 ///< e.g. "guard: eyelids".
  std::vector<std::string> columns;  ///< CSV column names drawn in this panel.
  std::vector<std::string> labels;   ///< Legend names, one per column; empty: the names.
  std::vector<double> limits;        ///< Horizontal dashed lines (e.g. +-60 deg), besides
                                     ///< the "# limits" the CSV gives its columns.
  std::string y_label;               ///< e.g. "weight", "deg".
};

/// Pixels above the first panel (the title) and below the last (the time axis' label): the
/// image is width x (kPlotTopPixels + panels x panel_height + kPlotBottomPixels).
inline constexpr int kPlotTopPixels = 40;
inline constexpr int kPlotBottomPixels = 30;
/// DefaultPanels splits a group with more columns than this (gnuplot's 8 distinct colours).
inline constexpr size_t kPlotMaxColumnsPerPanel = 8;

struct PlotRequest {
  std::string csv_path;           ///< A trace CSV: first column "time_s".
  std::string out_path;           ///< .svg or .png (chosen by the extension).
  std::string title;              ///< Over all panels; "": the CSV's title, or its name.
  std::vector<PlotPanel> panels;  ///< Empty: DefaultPanels() of the CSV's columns.
  int width = 1200;               ///< Pixels. [Limit: 320..10000]
  int panel_height = 220;         ///< Pixels per panel. [Limit: 100..2000]
};

/// Panels for a trace CSV's columns (names as trace_csv.h makes them): per character, in
/// the order characters first appear, its
///   eyelids    weight[eyeBlink*], eyelid_closure*
///   breathing  breath*, bone[ROLE.pos*|scale*] of a chest or spine role
///   head       head_*, gaze_*
///   eyes       eye_* (eye_yaw_deg[left], ...)
///   face       the other weight[...], emotion_score*, pspi*
///   bones      the other bone[...]
///   AI state   input.*
///   other      anything else
/// each group only when its columns are present, in CSV order, split into panels of at
/// most kPlotMaxColumnsPerPanel ("guard: face (1 of 3)"). Titles are "CHARACTER: GROUP",
/// legend names the columns without "CHARACTER."; a column's limits (the CSV's "# limits"
/// lines, read by ReadTraceCsv) become the panel's limit lines. Columns "input.*" without
/// a character make a panel "AI state" of their own.
std::vector<PlotPanel> DefaultPanels(const TraceTable& table);

/// Draws `request` with gnuplot: the panels stacked over one time axis (seconds), each with
/// its legend, its columns as lines (gaps at nan) and its limits dashed. Writes a temporary
/// script next to the output and removes it, and removes the output when gnuplot fails.
/// False with `*error`: gnuplot missing (install gnuplot-nox), the CSV unreadable, a column
/// not in the CSV, the output not writable or not .svg/.png, gnuplot failed (its message).
/// Blocks until gnuplot exits; thread safe for different outputs.
bool Plot(const PlotRequest& request, std::string* error);

}  // namespace enliven::scenario
