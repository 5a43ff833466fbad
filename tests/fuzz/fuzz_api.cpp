// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// C API call sequences: the input is decoded into calls (create/destroy characters, AI
// state, emotions, targets, facing, world transforms, gaze and affect descs, blinks and
// winks, grip, breathing, idle noise, profiles and overrides, expressions, input bones,
// updates, and pose reads with buffers too small), with floats that are often NaN, inf,
// huge or tiny, and handles that are stale or made up. Whatever the calls, nothing may
// crash, and every pose read back must keep the header's promises (weights in [0, 1],
// unit rotations, finite transforms): a violation aborts.
// One context with the built-in rig for all inputs (the rig takes ~0.3 s to build); each
// input destroys what it made and restores the context-wide descs, and every character is
// given an explicit seed, so that no input changes the next one's outcome.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "fuzz_common.h"

namespace {

using enliven::fuzz::Violation;

enl_context* g_context = nullptr;
enl_rig g_rig{};
enl_expressions g_expressions{};

constexpr const char* kProfiles[] = {
    R"({"enliven_profile": 1})",
    R"({"enliven_profile": 1, "outputs": {"mouthSmileLeft": {"base": 0.1, "terms": [
        {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 2]], "combine": "add"}]}}})",
    "{",
};
constexpr const char* kEmotionNames[] = {"joy", "SADNESS", "Anger", "fear", "surprise",
                                         "disgust", "contempt", "relief", "", "bogus"};
constexpr const char* kOverrideNames[] = {"eyelid_baseline", "mouthSmileLeft", "jawOpen",
                                          "blink_override", "", "nope"};

class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  uint8_t U8() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint32_t U32() {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | U8();
    return v;
  }
  /// Mostly values that matter at the edges of the limits, sometimes raw bits.
  float Float() {
    static constexpr float kInf = std::numeric_limits<float>::infinity();
    static const float kTable[] = {0.0f,   1.0f,  -1.0f,  0.5f,    2.0f,
                                   60.0f,  61.0f, 0.1f,   1e-30f,  1e30f,
                                   -1e30f, kInf,  -kInf,  std::numeric_limits<float>::quiet_NaN(),
                                   std::numeric_limits<float>::denorm_min(), 0.999999f,
                                   240.0f, 4.0f,  40.0f,  -0.0f,   3600.0f,
                                   0.01f,  1.0f / 60.0f,  180.0f,  1.0000001f};
    const uint8_t tag = U8();
    if (tag < 200) return kTable[tag % (sizeof(kTable) / sizeof(kTable[0]))];
    if (tag < 230) return static_cast<float>(U8()) / 255.0f;
    const uint32_t bits = U32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

struct State {
  std::vector<enl_character> made;  // alive or destroyed: stale handles are wanted
  std::vector<enl_profile> profiles;
  enl_character Pick(Reader& r) const {
    const uint8_t k = r.U8();
    if (made.empty() || k == 255) return enl_character{r.U32()};
    if (k == 254) return enl_character{0};
    return made[k % made.size()];
  }
};

void CheckUnit01(float v, const char* what) {
  if (!(v >= 0.0f && v <= 1.0f)) Violation(what, v);
}

void ReadState(enl_character c) {
  enl_gaze_state g{};
  if (enl_character_get_gaze(g_context, c, &g) == ENL_OK) {
    CheckUnit01(g.tracking, "gaze tracking outside [0, 1]");
    const double len = std::sqrt(double(g.direction[0]) * g.direction[0] +
                                 double(g.direction[1]) * g.direction[1] +
                                 double(g.direction[2]) * g.direction[2]);
    if (!(std::fabs(len - 1.0) < 1e-3)) Violation("gaze direction not unit", len);
  }
  enl_eyelid_state lids{};
  if (enl_character_get_eyelids(g_context, c, &lids) == ENL_OK)
    for (int e = 0; e < 2; ++e) {
      CheckUnit01(lids.blink[e], "eyelid blink outside [0, 1]");
      CheckUnit01(lids.gaze_lowering[e], "eyelid gaze lowering outside [0, 1]");
    }
  enl_breathing_state b{};
  if (enl_character_get_breathing(g_context, c, &b) == ENL_OK) {
    CheckUnit01(b.lung, "breathing lung outside [0, 1]");
    if (!(b.phase >= 0.0f && b.phase < 1.0f)) Violation("breathing phase outside [0, 1)", b.phase);
  }
  enl_affect cur{}, tgt{};
  if (enl_character_get_affect(g_context, c, &cur, &tgt) == ENL_OK)
    for (const enl_affect* a : {&cur, &tgt}) {
      CheckUnit01(a->fatigue, "fatigue outside [0, 1]");
      CheckUnit01(a->pain, "pain outside [0, 1]");
      for (float e : a->emotion) CheckUnit01(e, "emotion outside [0, 1]");
    }
}

void ReadPoseTiny(Reader& r, enl_character c) {
  // Buffers of 0..3 entries, or exactly the count; guard entries past the capacity must
  // stay untouched.
  const uint32_t cap = r.U8() % 5;
  uint32_t n = 0;
  const bool exact = cap == 4 && enl_character_get_morph_count(g_context, c, &n) == ENL_OK;
  std::vector<float> w((exact ? n : cap) + 1, -7.0f);
  const uint32_t use = exact ? n : cap;
  if (enl_character_get_morph_weights(g_context, c, use ? w.data() : nullptr, use) == ENL_OK)
    enliven::fuzz::CheckWeights(w.data(), use);
  if (w[use] != -7.0f) Violation("morph read wrote past its capacity", w[use]);

  uint32_t bn = 0;
  const bool bexact = cap == 4 && enl_character_get_bone_count(g_context, c, &bn) == ENL_OK;
  const uint32_t buse = bexact ? bn : cap;
  std::vector<enl_bone_pose> p(buse + 1);
  p[buse].bone_index = 0xdeadbeef;
  const int32_t space = static_cast<int32_t>(r.U8() % 4) - 1;
  if (enl_character_get_bone_poses(g_context, c, space, buse ? p.data() : nullptr, buse) == ENL_OK)
    enliven::fuzz::CheckBonePoses(p.data(), buse);
  if (p[buse].bone_index != 0xdeadbeef) Violation("bone read wrote past its capacity", 0);
}

void Step(Reader& r, State& s) {
  enl_context* ctx = g_context;
  switch (r.U8() % 36) {
    case 0: {
      if (s.made.size() >= 16) break;
      enl_character_desc d{};
      d.rig = (r.U8() & 7) ? g_rig : enl_rig{r.U32()};
      d.seed = (static_cast<uint64_t>(r.U32()) << 1) | 1;
      d.blink_rate_per_min = (r.U8() & 1) ? r.Float() : 0.0f;
      enl_character c{};
      if (enl_character_create(ctx, &d, &c) == ENL_OK) s.made.push_back(c);
      break;
    }
    case 1: enl_character_destroy(ctx, s.Pick(r)); break;
    case 2: {
      const enl_character c = s.Pick(r);
      enl_character_set_state(ctx, c, static_cast<int32_t>(r.U8() % 7) - 1, r.Float());
      break;
    }
    case 3: {
      const enl_character c = s.Pick(r);
      enl_character_set_emotion(ctx, c, static_cast<int32_t>(r.U8() % 10) - 1, r.Float());
      break;
    }
    case 4: {
      const enl_character c = s.Pick(r);
      const char* name = kEmotionNames[r.U8() % (sizeof(kEmotionNames) / sizeof(*kEmotionNames))];
      enl_character_set_emotion_by_name(ctx, c, (r.U8() & 15) ? name : nullptr, r.Float());
      break;
    }
    case 5: {
      const enl_character c = s.Pick(r);
      const float p[3] = {r.Float(), r.Float(), r.Float()};
      enl_character_set_attention_target(ctx, c, p);
      break;
    }
    case 6: enl_character_clear_attention_target(ctx, s.Pick(r)); break;
    case 7: {
      const enl_character c = s.Pick(r);
      float f[3] = {0, 0, 1}, u[3] = {0, 1, 0};
      const uint8_t how = r.U8();
      if (how & 1) f[0] = r.Float(), f[1] = r.Float(), f[2] = r.Float();
      else if (how & 2) f[2] = -1.0f;
      if (how & 4) u[0] = r.Float(), u[1] = r.Float(), u[2] = r.Float();
      enl_character_set_facing(ctx, c, f, u);
      break;
    }
    case 8: {
      const enl_character c = s.Pick(r);
      float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
      const uint8_t how = r.U8();
      if (how & 1) {
        const float k = r.Float();
        m[0] = m[5] = m[10] = k;
      }
      if (how & 2) m[12] = r.Float(), m[13] = r.Float(), m[14] = r.Float();
      if (how & 4) m[r.U8() % 16] = r.Float();
      enl_character_set_world_transform(ctx, c, static_cast<int32_t>(r.U8() % 3), m);
      break;
    }
    case 9: {
      enl_gaze_desc d = ENL_GAZE_DESC_DEFAULT;
      float* f = reinterpret_cast<float*>(&d);
      f[r.U8() % (sizeof d / sizeof(float))] = r.Float();
      enl_context_set_gaze_desc(ctx, (r.U8() & 31) ? &d : nullptr);
      break;
    }
    case 10: {
      enl_affect_desc d = ENL_AFFECT_DESC_DEFAULT;
      float* f = reinterpret_cast<float*>(&d);
      f[r.U8() % (sizeof d / sizeof(float))] = r.Float();
      enl_context_set_affect_desc(ctx, &d);
      break;
    }
    case 11: enl_character_request_blink(ctx, s.Pick(r)); break;
    case 12: {
      const enl_character c = s.Pick(r);
      enl_character_request_wink(ctx, c, static_cast<int32_t>(r.U8() % 4) - 1, r.Float());
      break;
    }
    case 13: {
      const enl_character c = s.Pick(r);
      enl_character_set_blink_rate(ctx, c, r.Float());
      break;
    }
    case 14: {
      const enl_character c = s.Pick(r);
      enl_character_set_grip(ctx, c, static_cast<int32_t>(r.U8() % 4) - 1, r.Float());
      break;
    }
    case 15: {
      const enl_character c = s.Pick(r);
      const int32_t hand = static_cast<int32_t>(r.U8() % 4) - 1;
      const int32_t holding = static_cast<int32_t>(r.U8() % 3);
      enl_character_set_grip_hold(ctx, c, hand, holding, r.Float());
      break;
    }
    case 16: {
      const enl_character c = s.Pick(r);
      const float rate = r.Float();
      enl_character_set_breathing(ctx, c, rate, r.Float());
      break;
    }
    case 17: {
      const enl_character c = s.Pick(r);
      const float a = r.Float();
      enl_character_set_idle_noise(ctx, c, a, r.Float());
      break;
    }
    case 18: {
      const enl_character c = s.Pick(r);
      const char* name =
          kOverrideNames[r.U8() % (sizeof(kOverrideNames) / sizeof(*kOverrideNames))];
      enl_character_set_profile_override(ctx, c, (r.U8() & 15) ? name : nullptr, r.Float());
      break;
    }
    case 19: enl_character_clear_profile_overrides(ctx, s.Pick(r)); break;
    case 20: {
      const enl_character c = s.Pick(r);
      enl_character_set_conversation_mode(ctx, c, static_cast<int32_t>(r.U8() % 5) - 1);
      break;
    }
    case 21: {
      const enl_character c = s.Pick(r);
      enl_character_set_eye_output(ctx, c, static_cast<int32_t>(r.U8() % 6) - 1);
      break;
    }
    case 22: {
      const enl_character c = s.Pick(r);
      const float rate = r.Float();
      enl_character_set_gaze_wander(ctx, c, rate, r.Float());
      break;
    }
    case 23: {
      const enl_character c = s.Pick(r);
      enl_character_update(ctx, c, r.Float());
      break;
    }
    case 24: enl_context_update(ctx, r.Float()); break;
    case 25: {
      const uint32_t first = r.U8() % 20, count = r.U8() % 20;
      enl_context_update_range(ctx, first, count, r.Float());
      break;
    }
    case 26: {
      std::vector<enl_character> list(r.U8() % 5);
      for (auto& c : list) c = s.Pick(r);
      enl_update_characters(ctx, list.empty() ? nullptr : list.data(),
                            static_cast<uint32_t>(list.size()), r.Float());
      break;
    }
    case 27:
    case 28: ReadPoseTiny(r, s.Pick(r)); break;
    case 29: {
      const enl_character c = s.Pick(r);
      ReadState(c);
      double t = 0;
      if (enl_character_get_time(ctx, c, &t) == ENL_OK && !(std::isfinite(t) && t >= 0))
        Violation("character time", t);
      break;
    }
    case 30: {
      const enl_character c = s.Pick(r);
      const char* name = nullptr;
      const uint32_t index = (r.U8() & 1) ? r.U8() : r.U32();
      if (enl_character_get_morph_name(ctx, c, index, &name) == ENL_OK && !name) std::abort();
      if (enl_character_get_bone_name(ctx, c, index, &name) == ENL_OK && !name) std::abort();
      enl_rig_bone bone{};
      if (enl_rig_get_bone(ctx, g_rig, index, &bone) == ENL_OK &&
          (!bone.name || !bone.role || bone.parent >= static_cast<int32_t>(index)))
        Violation("rig bone", index);
      break;
    }
    case 31: {
      const enl_character c = s.Pick(r);
      enl_bone_pose poses[3]{};
      const uint32_t count = r.U8() % 4;
      for (uint32_t i = 0; i < count; ++i) {
        poses[i].bone_index = r.U8();
        poses[i].rotation[3] = 1.0f;
        poses[i].scale[0] = poses[i].scale[1] = poses[i].scale[2] = 1.0f;
        const uint8_t how = r.U8();
        if (how & 1) poses[i].rotation[how % 4] = r.Float();
        if (how & 2) poses[i].translation[how % 3] = r.Float();
        if (how & 4) poses[i].scale[how % 3] = r.Float();
      }
      enl_character_set_input_bones(ctx, c, static_cast<int32_t>(r.U8() % 3) - 1,
                                    count ? poses : nullptr, count);
      break;
    }
    case 32: enl_character_clear_input_bones(ctx, s.Pick(r)); break;
    case 33: {
      if (s.profiles.size() >= 4) break;
      enl_profile p{};
      const char* json = kProfiles[r.U8() % (sizeof(kProfiles) / sizeof(*kProfiles))];
      if (enl_profile_create_from_json(ctx, json, nullptr, &p, nullptr) == ENL_OK)
        s.profiles.push_back(p);
      break;
    }
    case 34: {
      const enl_character c = s.Pick(r);
      const uint8_t k = r.U8();
      enl_profile p{k};
      if (!s.profiles.empty() && k < 200) p = s.profiles[k % s.profiles.size()];
      enl_character_set_profile(ctx, c, p);
      if (k == 7 && !s.profiles.empty()) {  // destroy a profile in use
        enl_profile_destroy(ctx, s.profiles.back());
        s.profiles.pop_back();
      }
      break;
    }
    case 35: {
      const enl_character c = s.Pick(r);
      const uint8_t k = r.U8();
      enl_character_set_expressions(ctx, c, k & 1 ? g_expressions : enl_expressions{k});
      break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const enl_expression_desc exprs[] = {
      {"leftBiceps.scale", "leftLowerArm.rotX / 240 + 1", 1.0f, 1.5f, 1},
      {"jawOpen", "breath.lung * 0.2 + grip.left", 0.0f, 0.0f, 0},
      {"head.rotY", "time * 1000", 0.0f, 0.0f, 0},
  };
  if (enl_context_create(nullptr, &g_context) != ENL_OK ||
      enl_rig_create_builtin(g_context, &g_rig) != ENL_OK ||
      enl_expressions_create(g_context, exprs, 3, &g_expressions, nullptr) != ENL_OK) {
    std::fprintf(stderr, "fuzz_api: setup failed: %s\n", enl_last_error());
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader r(data, size);
  State s;
  for (int steps = 0; !r.empty() && steps < 256; ++steps) Step(r, s);
  // Whatever the calls left, the pose of every live character must still hold.
  enl_context_update(g_context, 1.0f / 60.0f);
  for (enl_character c : s.made) {
    enliven::fuzz::ReadAndCheckPose(g_context, c);
    ReadState(c);
  }
  for (enl_character c : s.made) enl_character_destroy(g_context, c);
  for (enl_profile p : s.profiles) enl_profile_destroy(g_context, p);
  const enl_gaze_desc gaze = ENL_GAZE_DESC_DEFAULT;
  const enl_affect_desc affect = ENL_AFFECT_DESC_DEFAULT;
  if (enl_context_set_gaze_desc(g_context, &gaze) != ENL_OK ||
      enl_context_set_affect_desc(g_context, &affect) != ENL_OK)
    std::abort();
  uint32_t n = 1;
  if (enl_context_get_character_count(g_context, &n) != ENL_OK || n != 0) std::abort();
  return 0;
}
