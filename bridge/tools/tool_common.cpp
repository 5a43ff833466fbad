// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "tool_common.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace enliven::tool {

bool OpenRig(const RigOptions& o, enl_context** context, enl_rig* rig) {
  if (enl_context_create(nullptr, context) != ENL_OK) {
    std::fprintf(stderr, "enliven: %s\n", enl_last_error());
    return false;
  }
  enl_rig_desc desc{};
  const bool builtin = o.model == "builtin";
  desc.path = o.model.c_str();
  desc.mapping_path = o.mapping.empty() ? nullptr : o.mapping.c_str();
  const enl_result r = builtin ? enl_rig_create_builtin(*context, rig)
                               : enl_rig_create(*context, &desc, rig, nullptr);
  if (r != ENL_OK) {
    std::fprintf(stderr, "enliven: %s (%s)\n", enl_last_error(), enl_result_string(r));
    enl_context_destroy(*context);
    return false;
  }
  return true;
}

std::string AssetsDir(const std::string& option) {
  if (!option.empty()) return option;
  const char* env = std::getenv("ENLIVEN_ASSETS_DIR");
  return env ? env : "";
}

void AddAssetsOption(CLI::App* cmd, std::string* assets) {
  cmd->add_option("--assets", *assets, "Folder that ${ENLIVEN_ASSETS} stands for (default: $ENLIVEN_ASSETS_DIR)");
}

Loaded LoadScenario(const std::string& path, const std::string& assets_dir, scenario::Scenario* out) {
  scenario::ParseOptions options;
  options.assets_dir = assets_dir;
  scenario::ScenarioError error;
  if (!scenario::LoadScenarioFile(path, options, out, &error)) {
    std::fprintf(stderr, "enliven: %s\n", scenario::FormatScenarioError(error).c_str());
    return Loaded::kFailed;
  }
  if (out->needs_assets && assets_dir.empty()) {
    std::printf("SKIP %s: needs ${ENLIVEN_ASSETS} (give --assets or set ENLIVEN_ASSETS_DIR)\n", path.c_str());
    return Loaded::kSkipped;
  }
  return Loaded::kOk;
}

bool RunWithProgress(const scenario::Scenario& s, scenario::RunOptions options,
                     scenario::RunResult* out) {
  // A bar only where a person watches, and only for runs that take a while to simulate.
  const bool bar = isatty(STDERR_FILENO) && s.duration * static_cast<double>(s.characters.size()) >= 300.0;
  if (bar) {
    const std::string name = s.name;
    options.progress = [name](double done) {
      const int width = 30, filled = static_cast<int>(done * width);
      std::fprintf(stderr, "\r%-24.24s [%.*s%*s] %3d%%", name.c_str(), filled,
                   "##############################", width - filled, "", static_cast<int>(done * 100));
      std::fflush(stderr);
    };
  }
  std::string error;
  const bool ok = scenario::RunScenario(s, options, out, &error);
  if (bar) std::fprintf(stderr, "\r%*s\r", 64, "");
  if (!ok) std::fprintf(stderr, "enliven: %s: %s\n", s.file.c_str(), error.c_str());
  return ok;
}

}  // namespace enliven::tool
