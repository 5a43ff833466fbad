// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// glTF / VRM bytes -> importer -> Rig::Build -> binding and facing -> a rig in a context (the
// path enl_rig_create_from_file takes after reading the file) -> a character, a few updates,
// and its pose read back and checked.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "c_api_rig_internal.h"
#include "enliven/animation/binding.h"
#include "enliven/animation/gltf_io.h"
#include "enliven/animation/rig.h"
#include "fuzz_common.h"

namespace {
enl_context* g_context = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (enl_context_create(nullptr, &g_context) != ENL_OK) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace enliven;
  animation::RigDesc desc;
  std::string error;
  animation::GltfErrorKind kind{};
  if (!animation::LoadRigDescFromGltfMemory(std::span<const uint8_t>(data, size), &desc, &error,
                                            &kind))
    return 0;
  {
    animation::Rig rig;
    if (!animation::Rig::Build(desc, &rig, &error)) return 0;
    const animation::RigBinding binding = animation::BindRig(rig);
    (void)animation::DetectFacing(rig, binding);
  }
  // The rest through the bridge; every rig and character made here is destroyed again so
  // that the context is as it was for the next input.
  enl_rig rig{};
  if (bridge::CreateRigFromDesc(g_context, std::move(desc), nullptr, &rig) != ENL_OK) return 0;
  // Every bone as enl_rig_get_bone gives it: names, parents first, rest transforms finite.
  uint32_t morph_count = 0, bone_count = 0;
  if (enl_rig_get_counts(g_context, rig, &morph_count, &bone_count) != ENL_OK) std::abort();
  for (uint32_t i = 0; i < bone_count; ++i) {
    enl_rig_bone b{};
    if (enl_rig_get_bone(g_context, rig, i, &b) != ENL_OK || !b.name || !b.role ||
        b.parent >= static_cast<int32_t>(i) || b.parent < -1)
      fuzz::Violation("rig bone", i);
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(b.translation[k]) || !std::isfinite(b.scale[k]))
        fuzz::Violation("rig bone rest transform", i);
  }
  enl_character_desc cd{};
  cd.rig = rig;
  cd.seed = 1;
  enl_character c{};
  if (enl_character_create(g_context, &cd, &c) == ENL_OK) {
    enl_character_set_emotion(g_context, c, ENL_EMOTION_JOY, 1.0f);
    const float target[3] = {0.5f, 1.6f, 1.0f};
    enl_character_set_attention_target(g_context, c, target);
    for (float dt : {0.0f, 1.0f / 60.0f, 0.5f, 1.0f / 30.0f}) {
      enl_character_update(g_context, c, dt);
      fuzz::ReadAndCheckPose(g_context, c);
    }
    enl_character_destroy(g_context, c);
  }
  enl_rig_destroy(g_context, rig);
  return 0;
}
