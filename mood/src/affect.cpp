// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/mood/affect.h"

#include <algorithm>
#include <cmath>

namespace enliven::mood {
namespace {

constexpr const char* kEmotionNames[kEmotionCount] = {"joy",      "sadness", "anger",    "fear",
                                                      "surprise", "disgust", "contempt", "relief"};

constexpr float kMaxTau = 3600.0f;

bool ValidTau(float tau) { return tau >= 0.0f && tau <= kMaxTau; }
bool ValidSpeed(float v) { return v > 0.0f && std::isfinite(v); }

// 1 - exp(-dt / tau): the fraction of the gap a first-order lag closes in dt. tau 0 snaps.
// expm1, because at 144 fps and tau 60 s, 1 - exp() would keep only 3 significant digits
// and the trajectory would then depend on the frame rate by ~1e-3.
float Alpha(float dt, float tau) { return tau > 0.0f ? -std::expm1(-dt / tau) : 1.0f; }

// Per-Run constants for one value, shared by every character of the range.
struct Lag {
  float rise;      // Alpha while below the target.
  float fall;      // Alpha while above it.
  float max_step;  // max_speed * dt.
};

// NaN keeps the current value; anything else (infinities included) is clamped.
float Target(float t, float current, float lo, float hi) {
  return std::isnan(t) ? current : std::clamp(t, lo, hi);
}

void Step(float& x, float target, float lo, float hi, const Lag& lag) {
  if (!std::isfinite(x)) x = 0.0f;
  x = std::clamp(x, lo, hi);
  const float goal = Target(target, x, lo, hi);
  const float gap = goal - x;
  const float step = gap * (gap > 0.0f ? lag.rise : lag.fall);
  float next = x + std::clamp(step, -lag.max_step, lag.max_step);
  // The step rounded away (the lag stalled short of its goal): go the rest of the way.
  if (next == x && step != 0.0f) next = x + std::clamp(gap, -lag.max_step, lag.max_step);
  // The clamp catches a rounding ulp past the range end when alpha is 1.
  x = std::clamp(next, lo, hi);
}

// Step leaves x's bits as they are: x is finite, within its range, at its target, and not
// -0 (which a step turns into +0).
bool StepIsIdle(float x, float target, float lo, float hi) {
  if (!(x >= lo && x <= hi) || (x == 0.0f && std::signbit(x))) return false;
  return Target(target, x, lo, hi) == x;
}

void UpdateEffectivePad(AffectState& s) {
  float pad[3] = {s.pleasure, s.arousal, s.dominance};
  for (int e = 0; e < kEmotionCount; ++e) {
    for (int k = 0; k < 3; ++k) pad[k] += s.emotion[e] * kEmotionPad[e][k];
  }
  s.effective_pleasure = std::clamp(pad[0], -1.0f, 1.0f);
  s.effective_arousal = std::clamp(pad[1], -1.0f, 1.0f);
  s.effective_dominance = std::clamp(pad[2], -1.0f, 1.0f);
}

char Lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

}  // namespace

const char* EmotionName(Emotion emotion) {
  const int i = static_cast<int>(emotion);
  return i >= 0 && i < kEmotionCount ? kEmotionNames[i] : "unknown";
}

bool EmotionFromName(std::string_view name, Emotion* out) {
  for (int i = 0; i < kEmotionCount; ++i) {
    const std::string_view candidate = kEmotionNames[i];
    if (name.size() == candidate.size() &&
        std::equal(name.begin(), name.end(), candidate.begin(),
                   [](char a, char b) { return Lower(a) == b; })) {
      if (out != nullptr) *out = static_cast<Emotion>(i);
      return true;
    }
  }
  return false;
}

bool AffectParams::Validate() const {
  return ValidTau(emotion_rise_s) && ValidTau(emotion_decay_s) && ValidTau(mood_s) &&
         ValidTau(pain_rise_s) && ValidTau(pain_fall_s) && ValidTau(fatigue_rise_s) &&
         ValidTau(fatigue_fall_s) && ValidSpeed(emotion_max_speed) && ValidSpeed(mood_max_speed) &&
         ValidSpeed(pain_max_speed) && ValidSpeed(fatigue_max_speed);
}

AffectState MakeAffectState(const AffectTargets& targets) {
  AffectState s;
  const auto snap = [](float t, float lo, float hi) { return Target(t, 0.0f, lo, hi); };
  s.fatigue = snap(targets.fatigue, 0.0f, 1.0f);
  s.pain = snap(targets.pain, 0.0f, 1.0f);
  s.pleasure = snap(targets.pleasure, -1.0f, 1.0f);
  s.arousal = snap(targets.arousal, -1.0f, 1.0f);
  s.dominance = snap(targets.dominance, -1.0f, 1.0f);
  for (int e = 0; e < kEmotionCount; ++e) s.emotion[e] = snap(targets.emotion[e], 0.0f, 1.0f);
  UpdateEffectivePad(s);
  return s;
}

bool AffectSettled(const AffectTargets& t, const AffectState& s) {
  bool idle = StepIsIdle(s.fatigue, t.fatigue, 0.0f, 1.0f) && StepIsIdle(s.pain, t.pain, 0.0f, 1.0f) &&
              StepIsIdle(s.pleasure, t.pleasure, -1.0f, 1.0f) &&
              StepIsIdle(s.arousal, t.arousal, -1.0f, 1.0f) &&
              StepIsIdle(s.dominance, t.dominance, -1.0f, 1.0f);
  for (int e = 0; e < kEmotionCount && idle; ++e)
    idle = StepIsIdle(s.emotion[e], t.emotion[e], 0.0f, 1.0f);
  return idle;
}

bool AffectJob::Validate() const {
  return params != nullptr && params->Validate() && std::isfinite(dt) && dt >= 0.0f &&
         targets.size() == states.size();
}

bool AffectJob::Run() const {
  if (!Validate()) return false;
  const AffectParams& p = *params;
  const float step = std::min(dt, kAffectMaxStep);
  // The exps depend on dt and params only: computed once for the whole range.
  const Lag emotion{Alpha(step, p.emotion_rise_s), Alpha(step, p.emotion_decay_s),
                    p.emotion_max_speed * step};
  const float mood_alpha = Alpha(step, p.mood_s);
  const Lag mood{mood_alpha, mood_alpha, p.mood_max_speed * step};
  const Lag pain{Alpha(step, p.pain_rise_s), Alpha(step, p.pain_fall_s), p.pain_max_speed * step};
  const Lag fatigue{Alpha(step, p.fatigue_rise_s), Alpha(step, p.fatigue_fall_s),
                    p.fatigue_max_speed * step};
  for (size_t i = 0; i < states.size(); ++i) {
    const AffectTargets& t = targets[i];
    AffectState& s = states[i];
    Step(s.fatigue, t.fatigue, 0.0f, 1.0f, fatigue);
    Step(s.pain, t.pain, 0.0f, 1.0f, pain);
    Step(s.pleasure, t.pleasure, -1.0f, 1.0f, mood);
    Step(s.arousal, t.arousal, -1.0f, 1.0f, mood);
    Step(s.dominance, t.dominance, -1.0f, 1.0f, mood);
    for (int e = 0; e < kEmotionCount; ++e) Step(s.emotion[e], t.emotion[e], 0.0f, 1.0f, emotion);
    UpdateEffectivePad(s);
  }
  return true;
}

}  // namespace enliven::mood
