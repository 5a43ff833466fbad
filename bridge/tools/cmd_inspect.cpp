// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// `enliven inspect`: what Enliven binds on a glTF/VRM file (the rig's binding report).
#include <cstdio>

#include "commands.h"
#include "tool_common.h"

namespace enliven::tool {
namespace {

int Inspect(const RigOptions& o) {
  enl_context* context = nullptr;
  enl_rig rig{};
  if (!OpenRig(o, &context, &rig)) return 1;
  const char* text = nullptr;
  enl_rig_get_binding_report(context, rig, &text);
  std::fputs(text, stdout);
  enl_context_destroy(context);
  return 0;
}

}  // namespace

Command AddInspectCommand(CLI::App& app) {
  auto rig = std::make_shared<RigOptions>();
  CLI::App* cmd = app.add_subcommand("inspect", "Print what Enliven binds on a glTF/VRM file");
  cmd->add_option("model", rig->model, "The .gltf, .glb or .vrm file ('builtin' for the built-in character)")
      ->required();
  cmd->add_option("--mapping", rig->mapping, "A mapping file (docs/bring_your_own_character.md)");
  return {cmd, [rig] { return Inspect(*rig); }};
}

}  // namespace enliven::tool
