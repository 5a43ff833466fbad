// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/saccades.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace enliven::animation {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kRadToDeg = 57.29577951308232f;
// Each loop pass in Run() either ends a saccade or starts one; saccades last >= 1 ms and
// fixations >= 10 ms, so a 0.1 s step needs far fewer. The cap only bounds bad params.
constexpr int kMaxEventsPerStep = 64;

float ClampFinite(float x, float lo, float hi, float fallback) {
  return std::isfinite(x) ? std::clamp(x, lo, hi) : fallback;
}

// Minimum-jerk position profile and its derivative (Flash & Hogan 1985).
float MinJerk(float s) { return s * s * s * (10.0f + s * (-15.0f + 6.0f * s)); }
float MinJerkSlope(float s) {
  const float u = s * (1.0f - s);
  return 30.0f * u * u;
}

// Great-circle step of `amplitude` from (yaw, pitch) in direction `theta` (0 = +yaw,
// pi/2 = +pitch in the gaze's tangent plane), back to yaw/pitch.
void Step(float yaw, float pitch, float theta, float amplitude, float& out_yaw, float& out_pitch) {
  const float cy = std::cos(yaw), sy = std::sin(yaw);
  const float cp = std::cos(pitch), sp = std::sin(pitch);
  const float ca = std::cos(amplitude), sa = std::sin(amplitude);
  const float ct = std::cos(theta), st = std::sin(theta);
  // Gaze (cp sy, sp, cp cy); tangent towards +yaw (cy, 0, -sy); towards +pitch
  // (-sp sy, cp, -sp cy).
  const float x = cp * sy * ca + (ct * cy - st * sp * sy) * sa;
  const float y = sp * ca + st * cp * sa;
  const float z = cp * cy * ca + (-ct * sy - st * sp * cy) * sa;
  out_yaw = std::atan2(x, z);
  out_pitch = std::asin(std::clamp(y, -1.0f, 1.0f));
}

// Angle between two gaze directions (haversine form: accurate for small angles).
float GazeAngle(float yaw0, float pitch0, float yaw1, float pitch1) {
  const float sdp = std::sin(0.5f * (pitch1 - pitch0));
  const float sdy = std::sin(0.5f * (yaw1 - yaw0));
  const float h = sdp * sdp + std::cos(pitch0) * std::cos(pitch1) * sdy * sdy;
  return 2.0f * std::asin(std::sqrt(std::clamp(h, 0.0f, 1.0f)));
}

struct Range {
  float yaw, up, down;
};

bool Inside(const Range& r, float yaw, float pitch, bool& yaw_out, bool& pitch_out) {
  yaw_out = std::fabs(yaw) > r.yaw;
  pitch_out = pitch > r.up || pitch < -r.down;
  return !yaw_out && !pitch_out;
}

float DrawDirection(Random& rng, const SaccadeParams& p) {
  float total = 0.0f;
  for (float w : p.direction_share) total += std::max(w, 0.0f);
  int bin = 0;
  if (total > 0.0f) {
    float u = rng.Uniform() * total;
    for (bin = 0; bin < 7; ++bin) {
      u -= std::max(p.direction_share[bin], 0.0f);
      if (u < 0.0f) break;
    }
  } else {
    rng.Uniform();  // same number of draws whatever the shares
  }
  const float jitter = std::clamp(p.direction_jitter, 0.0f, 0.125f * kPi);
  return static_cast<float>(bin) * (0.25f * kPi) + rng.Uniform(-jitter, jitter);
}

// Inverse CDF of exp(-A / decay) truncated to [lo, hi]: the exponential is memoryless, so
// it is lo plus an exponential truncated at hi - lo.
float DrawAmplitude(Random& rng, const SaccadeParams& p) {
  const float decay = std::max(p.amplitude_decay, 1e-4f);
  const float lo = std::max(p.min_amplitude, 0.0f);
  const float span = std::max(p.max_amplitude - lo, 0.0f);
  const float u = rng.Uniform();
  return lo - decay * std::log1p(-u * -std::expm1(-span / decay));
}

void StartSaccade(SaccadeState& s, const SaccadeParams& p, float amplitude_scale) {
  const bool look_away = s.rng.Uniform() < p.look_away_share;
  const float theta = DrawDirection(s.rng, p);
  const float wander_amplitude = DrawAmplitude(s.rng, p) * amplitude_scale;
  const float away_amplitude = s.rng.Uniform(p.look_away_min_amplitude, p.look_away_max_amplitude);
  const float amplitude = look_away ? away_amplitude : wander_amplitude;
  const Range r = look_away ? Range{p.look_away_yaw_limit, p.look_away_pitch_up_limit,
                                    p.look_away_pitch_down_limit}
                            : Range{p.yaw_limit, p.pitch_up_limit, p.pitch_down_limit};
  const float yaw0 = s.to_yaw, pitch0 = s.to_pitch;
  float yaw = 0.0f, pitch = 0.0f;
  Step(yaw0, pitch0, theta, amplitude, yaw, pitch);
  bool yaw_out = false, pitch_out = false;
  if (!Inside(r, yaw, pitch, yaw_out, pitch_out)) {
    // Mirror the part of the direction that leaves the range (keeps the amplitude and,
    // since bins are symmetric pairs, the horizontal/vertical/diagonal mix).
    float mirrored = theta;
    if (yaw_out && (yaw > 0.0f) == (std::cos(theta) > 0.0f)) mirrored = kPi - mirrored;
    if (pitch_out && (pitch > 0.0f) == (std::sin(theta) > 0.0f)) mirrored = -mirrored;
    Step(yaw0, pitch0, mirrored, amplitude, yaw, pitch);
    // What still lies outside (a step longer than the band, or a gaze left outside by a
    // look-away) is clamped: the next wander saccade brings the eyes back inside.
    yaw = std::clamp(yaw, -r.yaw, r.yaw);
    pitch = std::clamp(pitch, -r.down, r.up);
  }
  s.from_yaw = yaw0;
  s.from_pitch = pitch0;
  s.to_yaw = yaw;
  s.to_pitch = pitch;
  s.amplitude = GazeAngle(yaw0, pitch0, yaw, pitch);
  s.duration_s = SaccadeDuration(p, s.amplitude);
  s.look_away = look_away ? 1 : 0;
  s.in_saccade = 1;
  s.saccade_count += 1;
}

float DrawFixation(Random& rng, const SaccadeParams& p, float mean_s) {
  const float cv = std::clamp(p.fixation_cv, 0.0f, 2.0f);
  const float draw = rng.LogNormalMeanCv(1.0f, cv);
  const float min_units = std::max(p.min_fixation_s, 0.01f) / mean_s;
  return std::max(draw, min_units);
}

constexpr double kNever = std::numeric_limits<double>::infinity();

// The next onset of a fixation that is left `until_next` mean fixations after `at`.
double OnsetAfter(const SaccadeState& s, double at, float mean_fixation_s) {
  return mean_fixation_s > 0.0f ? at + double{std::max(s.until_next, 0.0f)} * mean_fixation_s
                                : kNever;
}

// A new mean fixation (a new rate; 0: the clock stops) from the state's clock on: what is
// left of a fixation under way, counted at the old mean, runs at the new one.
void Reschedule(SaccadeState& s, float mean_fixation_s) {
  if (!s.in_saccade) {
    if (s.mean_fixation_s > 0.0f)
      s.until_next = static_cast<float>((s.next_at - s.clock) / s.mean_fixation_s);
    s.next_at = OnsetAfter(s, s.clock, mean_fixation_s);
  }
  s.mean_fixation_s = mean_fixation_s;
}

}  // namespace

float SaccadeDuration(const SaccadeParams& p, float amplitude) {
  return std::max(p.duration_base_s, 0.001f) +
         std::max(p.duration_per_rad_s, 0.0f) * std::max(amplitude, 0.0f);
}

float SaccadeMeanAmplitude(const SaccadeParams& p) {
  // Mean of lo + Exp(decay) truncated at span: decay - span e^(-span/decay) / (1 - e^...).
  const double decay = std::max(p.amplitude_decay, 1e-4f);
  const double lo = std::max(p.min_amplitude, 0.0f);
  const double span = std::max(double{p.max_amplitude} - lo, 0.0);
  if (span <= 0.0) return static_cast<float>(lo);
  const double e = std::exp(-span / decay);
  return static_cast<float>(lo + decay - span * e / (1.0 - e));
}

SaccadeState MakeSaccadeState(uint64_t seed, const SaccadeParams& params) {
  SaccadeState s;
  // Stream 0x5ACC is the saccade controller's (blink is 0xB1).
  s.rng = Random::Make(seed, 0x5ACC);
  s.until_next = s.rng.Uniform() * DrawFixation(s.rng, params, 1.0f);
  s.duration_s = SaccadeDuration(params, 0.0f);
  return s;
}

bool SaccadeJob::Validate() const {
  const size_t n = states.size();
  return params != nullptr && std::isfinite(dt) && dt >= 0.0f && drives.size() == n &&
         outputs.size() == n;
}

bool SaccadeJob::Run() const {
  if (!Validate()) return false;
  const SaccadeParams& p = *params;
  const double step = std::min(dt, kSaccadeMaxStep);
  // The rate counts onsets: the fixation is the interval minus the mean saccade.
  const double mean_saccade_s = SaccadeDuration(p, SaccadeMeanAmplitude(p));
  for (size_t i = 0; i < states.size(); ++i) {
    SaccadeState& s = states[i];
    const SaccadeDrives& d = drives[i];
    const double rate = ClampFinite(d.saccades_per_min, 0.0f, 240.0f, 60.0f) / 60.0;
    const float scale = ClampFinite(d.amplitude_scale, 0.0f, 2.0f, 1.0f);
    const bool suppress = ClampFinite(d.suppress, 0.0f, 1.0f, 0.0f) >= 0.5f;
    // The fixation clock stops (mean 0) while suppressed or at rate 0.
    const float mean_fix =
        suppress || !(rate > 0.0)
            ? 0.0f
            : static_cast<float>(std::max(1.0 / rate - mean_saccade_s,
                                          double{std::max(p.min_fixation_s, 0.01f)}));
    if (mean_fix != s.mean_fixation_s) Reschedule(s, mean_fix);
    // The events inside this step, in order: the saccade in flight ends, the fixation
    // after it runs out, the next saccade starts (and may end too, in a long step).
    const double end = s.clock + step;
    for (int e = 0; e < kMaxEventsPerStep && step > 0.0; ++e) {
      if (s.in_saccade) {
        const double done = s.started + double{s.duration_s};
        if (end < done) break;
        s.in_saccade = 0;
        s.from_yaw = s.to_yaw;
        s.from_pitch = s.to_pitch;
        s.next_at = OnsetAfter(s, done, mean_fix);
        continue;
      }
      if (!(s.next_at <= end)) break;  // (never while the clock stops)
      // The onset falls inside this step: the rest of the step runs the saccade, so onsets
      // (and the statistics) do not depend on the frame rate.
      s.started = s.next_at;
      s.next_at = kNever;
      StartSaccade(s, p, scale);
      s.until_next = DrawFixation(s.rng, p, mean_fix);
    }
    s.clock = end;
    SaccadeOutput& o = outputs[i];
    if (s.in_saccade) {
      const float u =
          std::clamp(static_cast<float>((s.clock - s.started) / s.duration_s), 0.0f, 1.0f);
      const float k = MinJerk(u);
      o.yaw_rad = s.from_yaw + (s.to_yaw - s.from_yaw) * k;
      o.pitch_rad = s.from_pitch + (s.to_pitch - s.from_pitch) * k;
      o.velocity_deg_s = s.amplitude * kRadToDeg * MinJerkSlope(u) / s.duration_s;
    } else {
      o.yaw_rad = s.to_yaw;
      o.pitch_rad = s.to_pitch;
      o.velocity_deg_s = 0.0f;
    }
    o.saccade_count = s.saccade_count;
    o.in_saccade = s.in_saccade;
    o.look_away = s.look_away;
  }
  return true;
}

}  // namespace enliven::animation
