// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Profile JSON -> enl_profile_create_from_json, then enl_profile_reload_from_json (a
// profile made from the input reloaded with the rest of it; a fixed profile reloaded with
// the input and back), and a character on the result updated with every state at full so
// that each term is evaluated; its pose is checked. One context for all inputs; what an
// input makes it destroys.
// Input: PART1 [NUL PART2]. Without a NUL both parts are the whole input.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"

namespace {
enl_context* g_context = nullptr;
enl_rig g_rig{};
enl_profile g_fixed{};
// The smallest profile there is: every entry has a default.
constexpr const char* kFixedJson = R"({"enliven_profile": 1})";

void Exercise(enl_profile profile) {
  enl_character_desc cd{};
  cd.rig = g_rig;
  cd.seed = 3;
  enl_character c{};
  if (enl_character_create(g_context, &cd, &c) != ENL_OK) std::abort();
  if (enl_character_set_profile(g_context, c, profile) != ENL_OK) std::abort();
  enl_character_set_state(g_context, c, ENL_STATE_FATIGUE, 1.0f);
  enl_character_set_state(g_context, c, ENL_STATE_PAIN, 1.0f);
  enl_character_set_state(g_context, c, ENL_STATE_AROUSAL, -1.0f);
  for (int32_t e = 0; e < ENL_EMOTION_COUNT; ++e)
    enl_character_set_emotion(g_context, c, e, 1.0f);
  enl_character_set_profile_override(g_context, c, "eyelid_baseline", 0.5f);
  for (float dt : {0.0f, 0.25f, 2.0f, 1.0f / 60.0f}) {
    if (enl_character_update(g_context, c, dt) != ENL_OK) std::abort();
    enliven::fuzz::ReadAndCheckPose(g_context, c);
  }
  enl_character_destroy(g_context, c);
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (enl_context_create(nullptr, &g_context) != ENL_OK ||
      enl_rig_create_builtin(g_context, &g_rig) != ENL_OK ||
      enl_profile_create_from_json(g_context, kFixedJson, "fixed", &g_fixed, nullptr) != ENL_OK) {
    std::fprintf(stderr, "fuzz_profile: setup failed: %s\n", enl_last_error());
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const size_t nul = all.find('\0');
  const std::string first = all.substr(0, nul);
  const std::string second = nul == std::string::npos ? all : all.substr(nul + 1);
  enl_profile_error error{};
  enl_profile p{};
  if (enl_profile_create_from_json(g_context, first.c_str(), "fuzz", &p, &error) == ENL_OK) {
    Exercise(p);
    if (enl_profile_reload_from_json(g_context, p, second.c_str(), nullptr, &error) == ENL_OK)
      Exercise(p);
    if (enl_profile_destroy(g_context, p) != ENL_OK) std::abort();
  }
  if (enl_profile_reload_from_json(g_context, g_fixed, second.c_str(), "fuzz", &error) == ENL_OK &&
      enl_profile_reload_from_json(g_context, g_fixed, kFixedJson, "fixed", &error) != ENL_OK)
    std::abort();
  return 0;
}
