// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// What several `enliven` subcommands share: opening a model as a rig.

#include <CLI/CLI.hpp>

#include <string>

#include "enliven/enliven.h"
#include "runner.h"
#include "scenario.h"

namespace enliven::tool {

struct RigOptions {
  std::string model;    ///< A .gltf/.glb/.vrm path, or "builtin".
  std::string mapping;  ///< A mapping file, or "".
};

/// Creates a context and the rig of `o`; prints why and returns false on failure (nothing
/// is left to destroy then).
bool OpenRig(const RigOptions& o, enl_context** context, enl_rig* rig);

/// Adds --assets, the folder a scenario's ${ENLIVEN_ASSETS} stands for.
void AddAssetsOption(CLI::App* cmd, std::string* assets);

/// Where scenarios find ${ENLIVEN_ASSETS}: --assets, else the environment variable
/// ENLIVEN_ASSETS_DIR, else unknown (scenarios that need it are skipped).
std::string AssetsDir(const std::string& option);

enum class Loaded { kOk, kFailed, kSkipped };
/// Loads a scenario. kFailed: its positioned error is printed. kSkipped: it needs
/// ${ENLIVEN_ASSETS} and `assets_dir` is empty; a SKIP line says so.
Loaded LoadScenario(const std::string& path, const std::string& assets_dir,
                    scenario::Scenario* out);

/// Runs a scenario with a progress bar on stderr when it is a terminal and the run is
/// long; prints why and returns false on failure.
bool RunWithProgress(const scenario::Scenario& s, scenario::RunOptions options,
                     scenario::RunResult* out);

/// Exit code for "skipped" (ctest's SKIP_RETURN_CODE): a scenario needs the assets folder
/// and none was given.
inline constexpr int kExitSkipped = 77;

}  // namespace enliven::tool
