// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "tool_common.h"

#include <cstdio>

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

}  // namespace enliven::tool
