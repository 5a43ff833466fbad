// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// `enliven scenario FILE...`: runs each scenario and prints one line per expectation with
// the measured and the expected values, then "N passed, N failed".
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "expectations.h"
#include "tool_common.h"
#include "trace_columns.h"
#include "trace_csv.h"

namespace enliven::tool {
namespace {

struct ScenarioOptions {
  std::vector<std::string> files;
  std::string assets;
  std::string trace_dir;  // write FOLDER/NAME.csv of each run
  std::vector<std::string> columns;
  bool quiet = false;     // only failures and the summary
  bool list = false;      // print the measures and invariants (docs/scenarios.md's tables)
};

// The measures and invariants as Markdown tables, from the same table the parser uses.
int ListMeasures() {
  const char* kinds[] = {"per frame", "per event", "per window"};
  std::printf("| measure | kind | unit | parameter | how it is computed |\n| --- | --- | --- | --- | --- |\n");
  for (const scenario::MeasureInfo& m : scenario::MeasureNames())
    std::printf("| `%s` | %s | %s | %s | %s |\n", m.name, kinds[static_cast<int>(m.kind)], m.unit, m.needs,
                m.summary);
  std::printf("\n| invariant | what must hold on every frame of the window |\n| --- | --- |\n");
  for (const scenario::InvariantInfo& i : scenario::InvariantNames())
    std::printf("| `%s` | %s |\n", i.name, i.summary);
  return 0;
}

int RunScenarios(const ScenarioOptions& o) {
  if (o.list) return ListMeasures();
  if (o.files.empty()) {
    std::fprintf(stderr, "enliven scenario: give one or more scenario files (or --list-measures)\n");
    return 1;
  }
  const std::string assets = AssetsDir(o.assets);
  int passed = 0, failed = 0, skipped = 0;
  for (const std::string& file : o.files) {
    scenario::Scenario s;
    const Loaded loaded = LoadScenario(file, assets, &s);
    if (loaded != Loaded::kOk) {
      ++(loaded == Loaded::kSkipped ? skipped : failed);
      continue;
    }
    if (!o.quiet) std::printf("%s: %s\n", file.c_str(), s.about.empty() ? s.name.c_str() : s.about.c_str());
    scenario::RunResult run;
    if (!RunWithProgress(s, {}, &run)) {
      ++failed;
      continue;
    }
    for (const scenario::ExpectationResult& r : scenario::CheckExpectations(s, run)) {
      (r.passed ? passed : failed)++;
      if (!o.quiet || !r.passed) std::printf("  %s\n", r.line.c_str());
    }
    if (!o.trace_dir.empty()) {
      scenario::TraceTable table;
      std::string error;
      std::error_code ec;
      std::filesystem::create_directories(o.trace_dir, ec);
      const std::string out = (std::filesystem::path(o.trace_dir) / (s.name + ".csv")).string();
      if (!scenario::BuildTraceTable(run.trace, o.columns, file, &table, &error) ||
          !scenario::WriteTraceCsv(out, table, &error)) {
        std::fprintf(stderr, "enliven: trace of %s: %s\n", file.c_str(), error.c_str());
        ++failed;
      }
    }
  }
  std::printf("%d passed, %d failed", passed, failed);
  if (skipped) std::printf(", %d skipped", skipped);
  std::printf("\n");
  if (failed) return 1;
  return skipped == static_cast<int>(o.files.size()) ? kExitSkipped : 0;
}

}  // namespace

Command AddScenarioCommand(CLI::App& app) {
  auto o = std::make_shared<ScenarioOptions>();
  CLI::App* cmd = app.add_subcommand("scenario", "Run scenario files and check their expectations (docs/scenarios.md)");
  cmd->add_option("files", o->files, "Scenario files (.json)")->check(CLI::ExistingFile);
  cmd->add_flag("--list-measures", o->list, "Print every measure and invariant with how it is computed (Markdown)");
  AddAssetsOption(cmd, &o->assets);
  cmd->add_option("--trace-dir", o->trace_dir, "Write each run's trace as FOLDER/NAME.csv");
  cmd->add_option("--columns", o->columns, "Trace columns, CHARACTER.MEASURE[PARAM] (default: eyelids, breathing, head, eyes, inputs)")
      ->delimiter(',');
  cmd->add_flag("-q,--quiet", o->quiet, "Print only failures and the summary");
  return {cmd, [o] { return RunScenarios(*o); }};
}

}  // namespace enliven::tool
