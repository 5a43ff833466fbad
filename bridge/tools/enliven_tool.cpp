// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// `enliven`: the command line (docs/cli.md). Each subcommand lives in its own cmd_*.cpp and
// uses only the public C API and the scenario library, so what it prints is what a game sees.
#include <CLI/CLI.hpp>

#include <vector>

#include "commands.h"

int main(int argc, char** argv) {
  using namespace enliven::tool;
  CLI::App app{"enliven: bind, inspect, test and bake living characters (docs/cli.md)"};
  app.require_subcommand(1);
  const std::vector<Command> commands = {
      AddInspectCommand(app),
      AddBakeCommand(app),
      AddScenarioCommand(app),
      AddTraceCommand(app),
      AddPlotCommand(app),
  };
  CLI11_PARSE(app, argc, argv);
  for (const Command& c : commands)
    if (c.app->parsed()) return c.run();
  return 1;
}
