// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/blink.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace enliven::animation {
namespace {

// Ages past this are "long ago" (a float of the age must stay finite and exact enough).
constexpr double kIdle = 1e6;

float Clamp01(float x) { return std::min(std::max(x, 0.0f), 1.0f); }

// 3c^2 - 2c^3: the lid accelerates out of rest and stops at closure.
float CloseShape(float c) { return c * c * (3.0f - 2.0f * c); }

// Inverse of CloseShape on [0, 1]: the close progress that gives lid closure w.
float InverseCloseShape(float w) {
  return 0.5f - std::sin(std::asin(1.0f - 2.0f * Clamp01(w)) / 3.0f);
}

// BlinkCurve, inlined into the job (4 calls per character per frame). Past the end of the
// reopening, `since_hold >= reopen_s` makes the quotient below >= 1 exactly (division
// rounds monotonically), so the curve is exactly 0 there: the early return, taken by most
// eyes on most frames, gives the same bits and skips both divisions.
inline float Curve(float t, float close_s, float hold_s, float reopen_s) {
  const float since_hold = t - close_s - hold_s;
  if (since_hold >= reopen_s) return 0.0f;
  const float c = Clamp01(t / close_s);
  const float o = Clamp01(since_hold / reopen_s);
  // (1 - o)^2: the reopening starts fast and decelerates into rest.
  const float r = 1.0f - o;
  return CloseShape(c) * r * r;
}

void DrawBlink(BlinkState& s, const BlinkParams& p, float reopen_scale, bool full,
               float long_share) {
  s.close_s = s.rng.Uniform(p.close_min_s, p.close_max_s);
  s.hold_s = s.rng.Uniform(p.hold_min_s, p.hold_max_s);
  // Drawn only when asked for, so characters without drowsiness keep their sequences.
  if (long_share > 0.0f && s.rng.Uniform() < long_share) {
    s.hold_s = s.rng.Uniform(p.long_hold_min_s, p.long_hold_max_s);
    full = true;
  }
  s.reopen_s = s.close_s * s.rng.Uniform(p.reopen_ratio_min, p.reopen_ratio_max) * reopen_scale;
  const bool partial = s.rng.Uniform() < p.partial_share;
  const float partial_peak = s.rng.Uniform(p.partial_min, p.partial_max);
  s.amplitude = partial && !full ? partial_peak : 1.0f;
  const float offset = s.rng.Uniform(p.eye_offset_min_s, p.eye_offset_max_s);
  const bool right_lags = s.rng.Uniform() < 0.5f;
  s.offset_s[0] = right_lags ? 0.0f : offset;
  s.offset_s[1] = right_lags ? offset : 0.0f;
  s.blink_count += 1;
}

double BlinkDuration(const BlinkState& s) {
  return s.close_s + s.hold_s + s.reopen_s + std::max(s.offset_s[0], s.offset_s[1]);
}

double PerSecond(float rate_per_min) { return rate_per_min * (1.0 / 60.0); }

// Schedules the next spontaneous onset: `until_next` mean intervals after `at`, at
// `rate_per_min` (never, at rate 0, until a rate comes back).
void ScheduleFrom(BlinkState& s, double at, float rate_per_min) {
  s.rate_per_min = rate_per_min;
  const double rate = PerSecond(rate_per_min);
  s.next_at = s.until_next <= 0.0f ? at
              : rate > 0.0         ? at + s.until_next / rate
                                  : std::numeric_limits<double>::infinity();
}

// A new rate at `at`: what is left of the wait, counted at the old rate, runs at the new
// one from here on (as a countdown of mean intervals would; a rate of 0 stops it).
void Reschedule(BlinkState& s, double at, float rate_per_min) {
  if (s.rate_per_min > 0.0f)
    s.until_next = static_cast<float>((s.next_at - at) * PerSecond(s.rate_per_min));
  ScheduleFrom(s, at, rate_per_min);
}

// A wink is a deliberate closure: it takes the mean close and reopen times rather than
// drawing them, so that the same request always looks the same.
float WinkCloseSeconds(const BlinkParams& p) { return 0.5f * (p.close_min_s + p.close_max_s); }
float WinkReopenSeconds(const BlinkParams& p) {
  return WinkCloseSeconds(p) * 0.5f * (p.reopen_ratio_min + p.reopen_ratio_max);
}

}  // namespace

float BlinkCurve(float t, float close_s, float hold_s, float reopen_s) {
  return Curve(t, close_s, hold_s, reopen_s);
}

BlinkState MakeBlinkState(uint64_t seed, const BlinkParams& params) {
  BlinkState s;
  // Stream 0xB1 is the blink controller's; other controllers take their own.
  s.rng = Random::Make(seed, 0xB1);
  // The first wait is drawn like any other but uniformly thinned, so that a crowd created
  // on the same frame spreads its first blinks over the first interval.
  s.until_next = s.rng.Uniform() * s.rng.LogNormalMeanCv(1.0f, params.interval_cv);
  return s;
}

void RequestBlink(BlinkState& state) { state.pending = 1; }

void RequestWink(BlinkState& s, const BlinkParams& p, Eye eye, float hold_s) {
  const int e = static_cast<int>(eye);
  const float close_s = WinkCloseSeconds(p);
  const float reopen_s = WinkReopenSeconds(p);
  const float hold = std::max(hold_s, 0.0f);
  const float t = static_cast<float>(std::min(s.clock - s.wink_started[e], kIdle));
  if (t <= close_s + s.wink_hold_s[e]) {
    // Still closing or closed: keep going, and hold for `hold` from now.
    s.wink_hold_s[e] = std::max(t, close_s) - close_s + hold;
    return;
  }
  // Reopening (or open): restart at the point of the close curve with the same closure.
  const float current = BlinkCurve(t, close_s, s.wink_hold_s[e], reopen_s);
  s.wink_started[e] = s.clock - double{InverseCloseShape(current) * close_s};
  s.wink_hold_s[e] = hold;
}

bool BlinkJob::Validate() const {
  const size_t n = states.size();
  return params != nullptr && std::isfinite(dt) && dt >= 0.0f && drives.size() == n &&
         out_left.size() == n && out_right.size() == n;
}

bool BlinkJob::Run() const {
  if (!Validate()) return false;
  const BlinkParams& p = *params;
  const float step = std::min(dt, kBlinkMaxStep);
  const float wink_close_s = WinkCloseSeconds(p);
  const float wink_reopen_s = WinkReopenSeconds(p);
  for (size_t i = 0; i < states.size(); ++i) {
    BlinkState& s = states[i];
    const BlinkDrives& d = drives[i];
    // A NaN rate blinks at rate 0 while it lasts (it must not poison the schedule).
    const float rate_per_min =
        std::isnan(d.rate_per_min) ? 0.0f : std::clamp(d.rate_per_min, 0.0f, 60.0f);
    // The rate of this frame holds over its whole step, as the drives do for every job.
    if (rate_per_min != s.rate_per_min) Reschedule(s, s.clock, rate_per_min);
    s.clock += step;
    bool idle = s.clock - s.started >= BlinkDuration(s);
    const bool due = s.clock >= s.next_at;
    if (idle && (due || s.pending)) {
      idle = false;
      // Start the blink where it really began inside this step, so that onsets (and so
      // the interval statistics) do not depend on the frame rate.
      const double rate = PerSecond(rate_per_min);
      const bool spontaneous = due;
      const double late =
          spontaneous && rate > 0.0 ? std::min(s.clock - s.next_at, double{step}) : 0.0;
      const float long_share =
          spontaneous && rate > 0.0
              ? std::clamp(d.long_closure_per_min / std::max(d.rate_per_min, 1e-6f), 0.0f, 1.0f)
              : 0.0f;
      DrawBlink(s, p, std::clamp(d.reopen_scale, 0.5f, 4.0f), !spontaneous, long_share);
      s.started = s.clock - late;
      s.pending = 0;
      // Intervals run start to start (as Garcia 2011 measured them), from any blink: a
      // requested blink also resets the wait, which runs from the onset.
      s.until_next = s.rng.LogNormalMeanCv(1.0f, p.interval_cv);
      ScheduleFrom(s, s.started, rate_per_min);
    }
    // Between blinks and winks (most frames), the lids are open: nothing to evaluate.
    const double wink_t[2] = {s.clock - s.wink_started[0], s.clock - s.wink_started[1]};
    if (idle && wink_t[0] >= wink_close_s + s.wink_hold_s[0] + wink_reopen_s &&
        wink_t[1] >= wink_close_s + s.wink_hold_s[1] + wink_reopen_s) {
      out_left[i] = 0.0f;
      out_right[i] = 0.0f;
      continue;
    }
    const double t = s.clock - s.started;
    float w[2];
    for (int e = 0; e < 2; ++e) {
      const auto tb = static_cast<float>(t - s.offset_s[e]);
      const float blink = s.amplitude * Curve(tb, s.close_s, s.hold_s, s.reopen_s);
      const float wink = Curve(static_cast<float>(std::min(wink_t[e], kIdle)), wink_close_s,
                               s.wink_hold_s[e], wink_reopen_s);
      w[e] = Clamp01(std::max(blink, wink));
    }
    out_left[i] = w[0];
    out_right[i] = w[1];
  }
  return true;
}

}  // namespace enliven::animation
