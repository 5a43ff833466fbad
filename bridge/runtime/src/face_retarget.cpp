// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/face_retarget.h"

#include <algorithm>
#include <array>

namespace enliven::runtime {
namespace {

constexpr std::array<std::string_view, kSourceCount - kSourceFatigue> kStateNames = {
    "fatigue", "pain",     "pleasure",  "arousal",       "dominance",
    "gazeYaw", "gazePitch", "blink",    "blinkLeftOnly", "blinkRightOnly"};

// VRM 1.0 override values (animation::ExpressionOverride): 1 block, 2 blend.
constexpr uint8_t kBlock = 1;
constexpr uint8_t kBlend = 2;

}  // namespace

std::string_view RetargetSourceName(uint16_t source) {
  if (source < kSourceEmotion)
    return animation::MorphChannelName(static_cast<animation::MorphChannel>(source));
  if (source < kSourceFatigue)
    return mood::EmotionName(static_cast<mood::Emotion>(source - kSourceEmotion));
  if (source < kSourceCount) return kStateNames[source - kSourceFatigue];
  return {};
}

uint16_t FindRetargetSource(std::string_view name) {
  for (uint16_t s = 0; s < kSourceCount; ++s)
    if (RetargetSourceName(s) == name) return s;
  return kSourceCount;
}

void FaceRetarget::Run(const float* sources, float* weights) const {
  for (int32_t m : reset_morphs) weights[m] = 0.0f;
  std::array<float, kMaxRetargetExpressions> ex{};
  for (const Output& o : outputs) {
    float v = 0.0f;
    for (uint16_t k = 0; k < o.term_count; ++k) {
      const Term& t = terms[o.first_term + k];
      const float x = sources[t.source];
      const float y = t.weight * (t.curve >= 0 ? curves[static_cast<size_t>(t.curve)].Evaluate(x) : x);
      v = o.combine_max ? std::max(v, y) : v + y;
    }
    v = std::clamp(v, 0.0f, 1.0f);
    if (o.to_expression)
      ex[static_cast<size_t>(o.target)] = v;
    else
      weights[o.target] = v;
  }
  // isBinary first (VRM 1.0: the weight snaps at 0.5), then the overrides: an active
  // expression that blocks a group silences it, one that blends scales it by 1 - weight.
  const size_t n = expressions.size();
  float keep[4] = {1.0f, 1.0f, 1.0f, 1.0f};  // by ExpressionGroup
  for (size_t e = 0; e < n; ++e) {
    const Expression& x = expressions[e];
    if (x.binary) ex[e] = ex[e] >= 0.5f ? 1.0f : 0.0f;
    if (ex[e] <= 0.0f) continue;
    const uint8_t rules[3] = {x.override_blink, x.override_look_at, x.override_mouth};
    for (int g = 0; g < 3; ++g) {
      if (static_cast<int>(x.group) == g + 1) continue;  // never its own group
      if (rules[g] == kBlock) keep[g + 1] = 0.0f;
      if (rules[g] == kBlend) keep[g + 1] *= 1.0f - ex[e];
    }
  }
  for (size_t e = 0; e < n; ++e) {
    const Expression& x = expressions[e];
    const float w = ex[e] * keep[static_cast<int>(x.group)];
    if (w <= 0.0f) continue;
    for (uint32_t b = 0; b < x.bind_count; ++b) {
      const Bind& bind = binds[x.first_bind + b];
      weights[bind.morph] = std::min(weights[bind.morph] + w * bind.weight, 1.0f);
    }
  }
}

}  // namespace enliven::runtime
