// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The subcommands of `enliven` (docs/cli.md). Each Add*Command registers its options on the
// app and returns the function main() runs when that subcommand was given; it returns the
// process's exit code (0 success, 1 a failure it has printed).

#include <CLI/CLI.hpp>

#include <functional>

namespace enliven::tool {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command AddInspectCommand(CLI::App& app);
Command AddBakeCommand(CLI::App& app);
Command AddScenarioCommand(CLI::App& app);
Command AddTraceCommand(CLI::App& app);
Command AddPlotCommand(CLI::App& app);

}  // namespace enliven::tool
