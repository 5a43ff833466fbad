// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/breathing.h"

#include <algorithm>
#include <cmath>

namespace enliven::animation {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kMinRate = 4.0f;
constexpr float kMaxRate = 40.0f;
constexpr float kMaxDepth = 3.0f;
// Per-breath draws are clamped so that one extreme Box-Muller tail cannot make a breath
// that stops or that passes for a sigh: ordinary breaths stay below 1.6x the mean volume
// (~3 sd at CV 0.15), sighs are >= 2x.
constexpr float kMinPeriodScale = 0.5f;
constexpr float kMaxPeriodScale = 2.0f;
constexpr float kMinDepthScale = 0.4f;
constexpr float kMaxDepthScale = 1.6f;

// A NaN drive falls back to the default rather than poisoning the phase forever.
float ClampFinite(float x, float lo, float hi, float fallback) {
  return std::isfinite(x) ? std::clamp(x, lo, hi) : std::clamp(fallback, lo, hi);
}

// sin^2(pi x / 2), x in [0, 1]: the half-cosine 0.5 - 0.5 cos(pi x) of each half breath.
// Past x = 1/2 it is 1 - sin^2(pi (1 - x) / 2), so sin is only needed up to pi / 4, where
// its Taylor series to a^9 is within 2e-9 (below float rounding), and both ends are exact
// (0 at x = 0, 1 at x = 1). cosf was most of this job.
float HalfCosineRise(float x) {
  const float y = std::min(x, 1.0f - x);
  const float a = (0.5f * kPi) * y;
  const float a2 = a * a;
  const float s =
      a * (1.0f - a2 * (1.0f / 6.0f -
                        a2 * (1.0f / 120.0f - a2 * (1.0f / 5040.0f - a2 * (1.0f / 362880.0f)))));
  const float s2 = s * s;
  return x > 0.5f ? 1.0f - s2 : s2;
}

// BreathingWaveform with the reciprocals of the inspiratory and expiratory fractions
// given. The fall mirrors the rise: 0.5 + 0.5 cos(pi (u - ti) / te) is the rise at
// (1 - u) / te. Below ti the rise's argument is < 1 and the fall's > 1, and above ti the
// other way round, so the smaller one picks the half without a branch (one that the
// phases of a crowd would make unpredictable).
float Waveform(float phase, float inv_ti, float inv_te) {
  const float u = std::clamp(phase, 0.0f, 1.0f);
  return HalfCosineRise(std::min(u * inv_ti, (1.0f - u) * inv_te));
}

// Draws the breath that starts now, at `rate_per_min`.
void DrawBreath(BreathingState& s, const BreathingParams& p, float rate_per_min) {
  // Sighs are a per-breath hazard: probability = sighs per hour / breaths per hour, so the
  // count per hour stays right whatever the rate does.
  const float sighs_per_hour = std::max(p.sighs_per_hour, 0.0f);
  const float p_sigh = std::min(sighs_per_hour / (rate_per_min * 60.0f), 1.0f);
  const float sigh_period = std::max(p.sigh_period_scale, 1.0f);
  // Sighs are longer breaths; shorten every period by the mean excess so that the long-run
  // rate still equals the drive (at the defaults the correction is 0.6 %).
  const float norm = 1.0f / (1.0f + p_sigh * (sigh_period - 1.0f));
  float period = std::clamp(s.rng.LogNormalMeanCv(1.0f, std::max(p.period_cv, 0.0f)),
                            kMinPeriodScale, kMaxPeriodScale);
  float depth = std::clamp(s.rng.LogNormalMeanCv(1.0f, std::max(p.depth_cv, 0.0f)), kMinDepthScale,
                           kMaxDepthScale);
  // Both draws are made every breath so that the stream does not depend on sighs.
  const float u_sigh = s.rng.Uniform();
  const float sigh_depth = s.rng.Uniform(p.sigh_depth_min, p.sigh_depth_max);
  s.sigh = u_sigh < p_sigh ? 1u : 0u;
  if (s.sigh) {
    period *= sigh_period;
    depth = std::max(sigh_depth, 1.0f);
    s.sigh_count += 1;
  }
  s.period_scale = period * norm;
  s.depth_scale = depth;
  s.breath_count += 1;
}

}  // namespace

float BreathingWaveform(float phase, float inspiratory_fraction) {
  const float ti = std::clamp(inspiratory_fraction, 0.2f, 0.8f);
  return Waveform(phase, 1.0f / ti, 1.0f / (1.0f - ti));
}

BreathingState MakeBreathingState(uint64_t seed, const BreathingParams& params) {
  BreathingState s;
  // Stream 0xB4EA7 is the breathing controller's (blink has 0xB1).
  s.rng = Random::Make(seed, 0xB4EA7);
  s.phase = double{s.rng.Uniform()};
  DrawBreath(s, params, BreathingDrives{}.rate_per_min);
  // The first breath is an ordinary one whatever it drew: a crowd must not open on sighs.
  if (s.sigh) {
    s.sigh = 0;
    s.sigh_count = 0;
    s.period_scale = 1.0f;
    s.depth_scale = 1.0f;
  }
  s.breath_count = 0;
  s.rate_per_min = BreathingDrives{}.rate_per_min / s.period_scale;
  return s;
}

BreathingCycle CurrentBreathingCycle(const BreathingState& state) {
  return {static_cast<float>(state.phase), state.rate_per_min, state.sigh != 0};
}

bool BreathingJob::Validate() const {
  const size_t n = states.size();
  return params != nullptr && std::isfinite(dt) && dt >= 0.0f && drives.size() == n &&
         outputs.size() == n;
}

bool BreathingJob::Run() const {
  if (!Validate()) return false;
  const BreathingParams& p = *params;
  const float step = std::min(dt, kBreathingMaxStep);
  const float depth_alpha =
      p.depth_response_s > 0.0f ? 1.0f - std::exp(-step / p.depth_response_s) : 1.0f;
  const float ti = std::clamp(p.inspiratory_fraction, 0.2f, 0.8f);
  const float inv_ti = 1.0f / ti;
  const float inv_te = 1.0f / (1.0f - ti);
  for (size_t i = 0; i < states.size(); ++i) {
    BreathingState& s = states[i];
    const BreathingDrives& d = drives[i];
    const float rate = ClampFinite(d.rate_per_min, kMinRate, kMaxRate, 13.2f);
    const float depth = ClampFinite(d.depth, 0.0f, kMaxDepth, 1.0f);
    s.depth = s.depth < 0.0f ? depth : s.depth + (depth - s.depth) * depth_alpha;

    // The rate scales the phase velocity, never the phase: a new rate changes how fast
    // the chest moves from here on, so it cannot jump.
    s.phase += double{step} * (double{rate} / 60.0) / double{s.period_scale};
    // A step is at most 0.1 s and a breath at least 0.75 s, so this runs at most once;
    // the bound only keeps a corrupt state from spinning.
    for (int k = 0; k < 4 && s.phase >= 1.0; ++k) {
      // The part of the step past the end of the breath runs at the new breath's speed.
      const double over = (s.phase - 1.0) * double{s.period_scale};
      DrawBreath(s, p, rate);
      s.phase = over / double{s.period_scale};
    }
    if (!(s.phase >= 0.0 && s.phase < 1.0)) s.phase = 0.0;
    s.rate_per_min = rate / s.period_scale;

    // Rounding to float may not reach 1 (0.99999994f is the largest float below 1).
    const float phase = std::min(static_cast<float>(s.phase), 0.99999994f);
    const float lung = Waveform(phase, inv_ti, inv_te);
    const float a = s.depth * s.depth_scale * lung;
    BreathingOutput& o = outputs[i];
    for (int k = 0; k < 3; ++k) o.breastbone_scale[k] = 1.0f + p.breastbone_scale_gain[k] * a;
    o.chest_pitch_rad = -p.chest_extension_rad * a;
    o.shoulder_lift_m = p.shoulder_lift_m * a;
    o.phase = phase;
    o.rate_per_min = s.rate_per_min;
    o.lung = lung;
  }
  return true;
}

}  // namespace enliven::animation
