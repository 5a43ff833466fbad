// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// `enliven plot`: a trace CSV drawn as stacked panels over time (gnuplot), SVG or PNG.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "plot.h"

namespace enliven::tool {
namespace {

struct PlotOptions {
  std::string csv;
  std::string out;
  std::string title;
  std::vector<std::string> columns;  // one panel each: "A,B,C"
  int width = 1200;
  int panel_height = 220;
};

int Plot(const PlotOptions& o) {
  scenario::PlotRequest request;
  request.csv_path = o.csv;
  request.out_path = o.out;
  request.title = o.title;
  request.width = o.width;
  request.panel_height = o.panel_height;
  for (const std::string& list : o.columns) {
    scenario::PlotPanel panel;
    for (size_t start = 0; start <= list.size();) {
      const size_t end = std::min(list.find(',', start), list.size());
      if (end > start) panel.columns.push_back(list.substr(start, end - start));
      start = end + 1;
    }
    if (panel.columns.empty()) {
      std::fprintf(stderr, "enliven: --columns '%s' names no column\n", list.c_str());
      return 1;
    }
    request.panels.push_back(std::move(panel));
  }
  std::string error;
  if (!scenario::Plot(request, &error)) {
    std::fprintf(stderr, "enliven: plot: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace

Command AddPlotCommand(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Draw a trace CSV as panels over time, SVG or PNG (needs gnuplot: gnuplot-nox)");
  cmd->add_option("trace", o->csv, "The trace CSV (enliven trace, enliven scenario --trace-dir)")
      ->required();
  cmd->add_option("-o,--out", o->out, "The image to write: .svg or .png")->required();
  // One value per --columns, so that each occurrence stays one panel.
  cmd->add_option("--columns", o->columns,
                  "Columns for one panel, comma-separated; repeat for more panels (default: "
                  "panels by character and family, docs/cli.md)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--title", o->title, "Title over all panels (default: the trace's title)");
  cmd->add_option("--width", o->width, "Image width in pixels")
      ->check(CLI::Range(320, 10000))
      ->capture_default_str();
  cmd->add_option("--panel-height", o->panel_height, "Height of each panel in pixels")
      ->check(CLI::Range(100, 2000))
      ->capture_default_str();
  return {cmd, [o] { return Plot(*o); }};
}

}  // namespace enliven::tool
