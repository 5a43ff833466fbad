// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Rig mapping JSON (what enl_rig_desc.mapping_json takes) -> ParseRigMapping ->
// CompileRigMapping and the binding report, against the built-in character and a small
// in-memory rig with custom names and VRM-like expressions; when the small rig accepts the
// mapping, a rig and a character are made with it and updated, and the pose is checked.
// (enl_rig_create itself needs a model file, which the built-in character has not.)

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "c_api_rig_internal.h"
#include "enliven/animation/default_character.h"
#include "enliven/animation/rig.h"
#include "enliven/runtime/rig_mapping.h"
#include "fuzz_common.h"

namespace {

using enliven::animation::Rig;
using enliven::animation::RigDesc;

enl_context* g_context = nullptr;
Rig* g_builtin = nullptr;
Rig* g_custom = nullptr;
RigDesc* g_custom_desc = nullptr;

// Names from docs/bring_your_own_character.md's examples, so that seeds taken from there
// resolve and the fuzzer reaches the compile stages past the name checks.
RigDesc MakeCustomDesc() {
  RigDesc d;
  d.name = "fuzz_custom";
  const struct {
    const char* name;
    int32_t parent;
    float y;
    float x;
  } bones[] = {{"Hips", -1, 1.0f, 0.0f},     {"Spine03", 0, 0.3f, 0.0f},
               {"Neck01", 1, 0.2f, 0.0f},    {"HeadCtrl", 2, 0.1f, 0.0f},
               {"L_eye", 3, 0.08f, 0.03f},   {"R_eye", 3, 0.08f, -0.03f},
               {"LeftArm", 1, 0.15f, 0.2f},  {"RightArm", 1, 0.15f, -0.2f},
               {"LeftHand", 6, 0.0f, 0.25f}, {"RightHand", 7, 0.0f, -0.25f}};
  for (const auto& b : bones) {
    enliven::animation::Bone bone;
    bone.name = b.name;
    bone.parent = b.parent;
    bone.rest.translation = {b.x, b.y, 0.0f};
    d.bones.push_back(bone);
  }
  d.morph_names = {"Angry", "Surprised", "Fcl_MTH_A", "Blink_Left", "Blink_Right",
                   "MouthOpen", "Brows_Angry", "Fcl_EYE_Close_L", "Smile"};
  enliven::animation::RigExpression happy;
  happy.name = "happy";
  happy.preset = true;
  happy.binds = {{"Smile", 1.0f}};
  enliven::animation::RigExpression scared;
  scared.name = "Scared";
  scared.binds = {{"Surprised", 0.5f}, {"Brows_Angry", 1.0f}};
  enliven::animation::RigExpression blink;
  blink.name = "blink";
  blink.preset = true;
  blink.is_binary = true;
  blink.binds = {{"Blink_Left", 1.0f}, {"Blink_Right", 1.0f}};
  d.source.expressions = {happy, scared, blink};
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  using namespace enliven;
  if (enl_context_create(nullptr, &g_context) != ENL_OK) std::abort();
  std::string error;
  g_builtin = new Rig();
  g_custom = new Rig();
  g_custom_desc = new RigDesc(MakeCustomDesc());
  if (!Rig::Build(animation::MakeDefaultCharacterDesc(), g_builtin, &error) ||
      !Rig::Build(*g_custom_desc, g_custom, &error)) {
    std::fprintf(stderr, "fuzz_mapping: %s\n", error.c_str());
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace enliven::runtime;
  using enliven::bridge::CreateRigFromDesc;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  RigMappingDesc mapping;
  MappingError error;
  if (!ParseRigMapping(text, "fuzz.mapping.json", &mapping, &error)) {
    (void)FormatMappingError(error);
    return 0;
  }
  CompiledRigMapping compiled;
  if (CompileRigMapping(*g_builtin, &mapping, &compiled, &error))
    (void)FormatBindingReport(*g_builtin, compiled.report);
  else
    (void)FormatMappingError(error);
  CompiledRigMapping custom;
  if (!CompileRigMapping(*g_custom, &mapping, &custom, &error)) {
    (void)FormatMappingError(error);
    return 0;
  }
  (void)FormatBindingReport(*g_custom, custom.report);
  // The runtime on the mapping: made and destroyed here, so the next input finds the
  // context as it was.
  enl_rig rig{};
  if (CreateRigFromDesc(g_context, *g_custom_desc, &mapping, &rig) != ENL_OK) std::abort();
  enl_character_desc cd{};
  cd.rig = rig;
  cd.seed = 7;
  enl_character c{};
  if (enl_character_create(g_context, &cd, &c) == ENL_OK) {
    enl_character_set_emotion(g_context, c, ENL_EMOTION_FEAR, 1.0f);
    enl_character_set_emotion(g_context, c, ENL_EMOTION_JOY, 0.7f);
    enl_character_set_state(g_context, c, ENL_STATE_PAIN, 0.5f);
    enl_character_request_blink(g_context, c);
    for (float dt : {0.0f, 0.05f, 0.1f, 0.3f}) {
      enl_character_update(g_context, c, dt);
      enliven::fuzz::ReadAndCheckPose(g_context, c);
    }
    enl_character_destroy(g_context, c);
  }
  enl_rig_destroy(g_context, rig);
  return 0;
}
