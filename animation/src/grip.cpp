// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/grip.h"

#include <algorithm>
#include <cmath>

#include "enliven/animation/grip_layout.h"
#include "enliven/animation/noise.h"
#include "enliven/animation/random.h"

namespace enliven::animation {
namespace {

using namespace grip_layout;  // NOLINT: the job is written in the layout's names

// max(x, 0) and min(x, 1) with no branch: GCC compiles std::max/min of floats to
// branches here, which mispredict on noisy values and keep the lanes from vectorising.
// Both are monotonic (as is the rounding of every step), which the monotonic grip
// needs; PositivePart is exact (x + |x| is 2x or 0), AtMostOne is exact at and above 1.
float PositivePart(float x) { return 0.5f * (x + std::fabs(x)); }
float AtMostOne(float x) { return 1.0f - PositivePart(1.0f - x); }
float Clamp01(float x) { return AtMostOne(PositivePart(x)); }

}  // namespace

GripState MakeGripState(uint64_t seed, const GripParams& params) {
  GripState s;
  // Stream 0x6219 is the grip controller's (blink 0xB1, breathing 0xB4EA7).
  Random rng = Random::Make(seed, 0x6219);
  const uint64_t hi = rng.NextU32();
  s.key = (hi << 32) | rng.NextU32();
  for (int h = 0; h < kGripHandCount; ++h) {
    s.cycle_hz[h] = rng.Uniform(params.cycle_hz_min, params.cycle_hz_max);
    s.cycle_phase[h] = rng.Uniform();
    s.wander_phase[h] = rng.Uniform();
    for (int f = 0; f < kGripFingerCount; ++f) {
      s.finger_phase[h * kGripFingerCount + f] = rng.Uniform();
    }
  }
  return s;
}

bool GripJob::Validate() const {
  const size_t n = states.size();
  return params != nullptr && std::isfinite(dt) && dt >= 0.0f && drives.size() == n &&
         outputs.size() == n;
}

bool GripJob::Run() const {
  if (!Validate()) return false;
  const Shape shape = MakeShape(*params);
  const float step = std::min(dt, kGripMaxStep);
  const float alpha = Alpha(shape, step);
  const float cycle_amp = shape.cycle_amp;
  const float noise_amp = shape.noise_amp;
  const float rest = shape.rest;
  const float influence = shape.influence;
  const float margin = shape.margin;
  const double wander_rate = shape.wander_rate;
  const double finger_rate = shape.finger_rate;
  const float* lane_bias = shape.lane_bias;
  const float* lane_finger_amp = shape.lane_finger_amp;
  const auto& base = shape.base;
  const auto& span = shape.span;

  for (size_t i = 0; i < states.size(); ++i) {
    GripState& s = states[i];
    const GripDrives& d = drives[i];
    for (int h = 0; h < kGripHandCount; ++h) {
      const float tension = ClampFinite(d.tension[h], 0.0f, 1.0f, 0.0f);
      const float hold = ClampFinite(d.hold[h], 0.0f, 1.0f, 0.0f);
      const float hold_tension = ClampFinite(d.hold_tension[h], 0.0f, 1.0f, 0.5f);
      const float a = s.primed ? alpha : 1.0f;
      s.tension[h] += (tension - s.tension[h]) * a;
      s.hold[h] += (hold - s.hold[h]) * a;
      s.hold_tension[h] += (hold_tension - s.hold_tension[h]) * a;
    }
    s.primed = 1;
    s.t += double{step};

    // The noise: each finger's own wander (one vector loop for both hands), each hand's
    // wander and its slow clench-and-release cycle.
    float own[kFingerLanes + kGripLanes - kGripFingerCount] = {};
    AddGradientNoise<kFingerLanes>(s.hashes[0], s.key, kFingerStream, s.t * finger_rate,
                                   s.finger_phase, 1.0f, own);
    float wander[kGripHandCount] = {};
    AddGradientNoise<kGripHandCount>(s.hashes[1], s.key, kWanderStream, s.t * wander_rate,
                                     s.wander_phase, 1.0f, wander);

    GripOutput& o = outputs[i];
    for (int h = 0; h < kGripHandCount; ++h) {
      const float t = s.tension[h];
      const float hold_w = s.hold[h];
      const float free_w = 1.0f - hold_w;
      const float held_at = s.hold_tension[h];
      // Someone tense clenches and releases; someone relaxed mostly rests.
      const float fidget_gain = rest + (1.0f - rest) * t;
      const double cycle_x = s.t * double{s.cycle_hz[h]} * kCellsPerCycle + s.cycle_phase[h];
      const float cycle =
          GradientNoise(s.hashes[2 + h], s.key, kCycleStream + static_cast<uint64_t>(h), cycle_x);
      const float hand_fidget = cycle_amp * cycle + noise_amp * wander[h];
      // Free tension before clamping, and its held counterpart: around the hold pose with
      // a fraction of the free motion, never opening more than `margin` below it. The
      // blend is a weighted sum (not free + (held - free) w) so that, with rounding too,
      // it never decreases as either term grows: hold 1 gives exactly `held`.
      float grip[kGripLanes];
      const float* own_h = own + h * kGripFingerCount;
      if (hold_w == 0.0f) {
        // Not holding (the usual case): bit for bit the result below at hold_w = 0.
        ENLIVEN_NOISE_VECTOR_LOOP
        for (int k = 0; k < kGripLanes; ++k) {
          const float bias = lane_bias[k];
          grip[k] = Clamp01(t + bias + fidget_gain * (hand_fidget + lane_finger_amp[k] * own_h[k]));
        }
      } else {
        ENLIVEN_NOISE_VECTOR_LOOP
        for (int k = 0; k < kGripLanes; ++k) {
          const float bias = lane_bias[k];
          const float u = t + bias + fidget_gain * (hand_fidget + lane_finger_amp[k] * own_h[k]);
          const float pose = held_at + bias;
          const float open_limit = AtMostOne(pose - margin);
          const float squeezed = pose + influence * (u - pose);
          const float held =
              PositivePart(AtMostOne(open_limit + PositivePart(squeezed - open_limit)));
          grip[k] = Clamp01(u) * free_w + held * hold_w;
        }
      }
      o.effective_tension[h] = grip[kEffectiveLane];
      for (int f = 0; f < kGripFingerCount; ++f) {
        for (int j = 0; j < kGripJointCount; ++j) {
          o.curl_rad[h][f][j] = base[f][j] + span[f][j] * grip[f];
        }
      }
    }
  }
  return true;
}

}  // namespace enliven::animation
