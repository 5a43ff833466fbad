// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// `enliven trace SCENARIO -o OUT.csv`: runs a scenario and writes the chosen channels and
// measures frame by frame, optionally plotted.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "plot.h"
#include "tool_common.h"
#include "trace_columns.h"
#include "trace_csv.h"

namespace enliven::tool {
namespace {

struct TraceOptions {
  std::string file;
  std::string assets;
  std::string out = "enliven_trace.csv";
  std::vector<std::string> columns;
  std::string plot;  // also draw it here (.svg or .png)
};

int Trace(const TraceOptions& o) {
  const std::string assets = AssetsDir(o.assets);
  scenario::Scenario s;
  switch (LoadScenario(o.file, assets, &s)) {
    case Loaded::kOk: break;
    case Loaded::kFailed: return 1;
    case Loaded::kSkipped: return kExitSkipped;
  }
  scenario::RunResult run;
  if (!RunWithProgress(s, {}, &run)) return 1;
  scenario::TraceTable table;
  std::string error;
  if (!scenario::BuildTraceTable(run.trace, o.columns, o.file, &table, &error) ||
      !scenario::WriteTraceCsv(o.out, table, &error)) {
    std::fprintf(stderr, "enliven: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s: %zu frames, %zu columns\n", o.out.c_str(), table.time.size(), table.columns.size());
  if (!o.plot.empty()) {
    scenario::PlotRequest request;
    request.csv_path = o.out;
    request.out_path = o.plot;
    request.title = s.about.empty() ? s.name : s.about;
    if (!scenario::Plot(request, &error)) {
      std::fprintf(stderr, "enliven: plot: %s\n", error.c_str());
      return 1;
    }
    std::printf("wrote %s\n", o.plot.c_str());
  }
  return 0;
}

}  // namespace

Command AddTraceCommand(CLI::App& app) {
  auto o = std::make_shared<TraceOptions>();
  CLI::App* cmd = app.add_subcommand("trace", "Run a scenario and write chosen channels and measures as CSV");
  cmd->add_option("scenario", o->file, "The scenario file (.json)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", o->out, "The CSV to write")->capture_default_str();
  cmd->add_option("--columns", o->columns,
                  "Columns, CHARACTER.MEASURE[PARAM], e.g. guard.head_yaw_deg,guard.weight[eyeBlinkLeft] "
                  "(default: eyelids, breathing, head, eyes, inputs of every character)")
      ->delimiter(',');
  cmd->add_option("--plot", o->plot, "Also plot the trace to this .svg or .png");
  AddAssetsOption(cmd, &o->assets);
  return {cmd, [o] { return Trace(*o); }};
}

}  // namespace enliven::tool
