// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/gaze.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace enliven::animation {
namespace {

bool Finite(float x) { return std::isfinite(x); }
// Angles here are finite and small: no overflow to guard against, so no std::hypot (a
// libm call per use, most of this job's time at 240 Hz sub-steps).
float Length(float a, float b) { return std::sqrt(a * a + b * b); }
bool Positive(float x) { return std::isfinite(x) && x > 0.0f; }

struct Axis {
  float pos;
  float speed;
};

// One sub-step of a speed- and acceleration-limited approach to `goal` that brakes so as
// not to overshoot (target speed sqrt(2 a |err|)), then lands exactly and stops. Returns
// whether the position changed.
bool MoveAxis(Axis& ax, float goal, float vmax, float accel, float h, float lo, float hi) {
  const float err = goal - ax.pos;
  if (err == 0.0f && ax.speed == 0.0f) return false;
  const float brake = std::sqrt(2.0f * accel * std::fabs(err));
  const float want = std::copysign(std::min(vmax, brake), err);
  const float dv = std::clamp(want - ax.speed, -accel * h, accel * h);
  ax.speed = std::clamp(ax.speed + dv, -vmax, vmax);
  const float step = ax.speed * h;
  const float before = ax.pos;
  if (err != 0.0f && step * err > 0.0f && std::fabs(step) >= std::fabs(err)) {
    ax.pos = goal;
    ax.speed = 0.0f;
  } else {
    ax.pos += step;
  }
  if (ax.pos < lo || ax.pos > hi) {
    ax.pos = std::clamp(ax.pos, lo, hi);
    ax.speed = 0.0f;
  }
  return ax.pos != before;
}

// Bitwise equality (-0 and +0 differ, as they would in the next sub-step's bits).
bool SameState(const GazeState& a, const GazeState& b) {
  static_assert(offsetof(GazeState, desired_pitch) == 10 * sizeof(float));
  return std::memcmp(&a.eye_yaw, &b.eye_yaw, 11 * sizeof(float)) == 0 && a.engaged == b.engaged;
}

// What a settled state's rest depends on besides itself: the params and the sub-step
// (FNV-1a over their bytes, once per Run; GazeParams is floats only, no padding).
uint32_t SettledKey(const GazeParams& p, float h) {
  static_assert(sizeof(GazeParams) % sizeof(float) == 0 &&
                sizeof(GazeParams) == sizeof(float) * (15 + 4));
  unsigned char bytes[sizeof(GazeParams) + sizeof(float)];
  std::memcpy(bytes, &p, sizeof(GazeParams));
  std::memcpy(bytes + sizeof(GazeParams), &h, sizeof(float));
  uint32_t hash = 2166136261u;
  for (unsigned char b : bytes) hash = (hash ^ b) * 16777619u;
  return hash;
}

}  // namespace

bool GazeParams::Validate() const {
  const bool angles = Positive(eye_yaw_limit) && Positive(eye_pitch_up_limit) &&
                      Positive(eye_pitch_down_limit) && Finite(eyes_only_amplitude) &&
                      eyes_only_amplitude >= 0.0f && Finite(eye_settle_offset) &&
                      eye_settle_offset >= 0.0f && eye_settle_offset <= eyes_only_amplitude;
  const bool speeds = Positive(eye_max_speed) && Positive(head_max_yaw_speed) &&
                      Positive(head_max_pitch_speed) && Positive(head_max_accel);
  const bool latency = Finite(latency_small_amplitude) && Finite(latency_large_amplitude) &&
                       latency_large_amplitude > latency_small_amplitude &&
                       Finite(latency_small_s) && latency_small_s >= 0.0f &&
                       Finite(latency_large_s) && latency_large_s >= 0.0f;
  const bool idle =
      Finite(idle_eye_radius) && idle_eye_radius >= 0.0f && idle_eye_radius <= eyes_only_amplitude;
  const bool share = Finite(neck_share) && neck_share >= 0.0f && neck_share <= 1.0f;
  return angles && speeds && latency && idle && share && chain_limits.Validate();
}

float GazeHeadLatency(const GazeParams& p, float amplitude) {
  const float s = std::clamp((amplitude - p.latency_small_amplitude) /
                                 (p.latency_large_amplitude - p.latency_small_amplitude),
                             0.0f, 1.0f);
  return p.latency_small_s + s * (p.latency_large_s - p.latency_small_s);
}

bool GazeJob::Validate() const {
  const size_t n = states.size();
  return params != nullptr && params->Validate() && std::isfinite(dt) && dt >= 0.0f &&
         drives.size() == n && outputs.size() == n;
}

bool GazeJob::Run() const {
  if (!Validate()) return false;
  const GazeParams& p = *params;
  const LookAtLimits& lim = p.chain_limits;
  const float step = std::min(dt, kGazeMaxStep);
  // Equal sub-steps no longer than kGazeSubstep: at most 24 per frame.
  const int n_sub = std::max(1, static_cast<int>(std::ceil(step / kGazeSubstep)));
  const float h = step / static_cast<float>(n_sub);
  const uint32_t params_hash = SettledKey(p, h);
  for (size_t i = 0; i < states.size(); ++i) {
    GazeState& s = states[i];
    const GazeDrives& d = drives[i];
    const float old_dy = s.desired_yaw, old_dp = s.desired_pitch;
    if (Finite(d.desired_yaw) && Finite(d.desired_pitch)) {
      s.desired_yaw = d.desired_yaw;
      s.desired_pitch = d.desired_pitch;
    }
    const float dy = s.desired_yaw;
    const float dp = s.desired_pitch;
    // The last frame ended on a sub-step that changed nothing, and nothing it depends on
    // changed since (the desired gaze, the target flag, h and the params): every sub-step
    // of this frame would change nothing too (a gaze at rest between saccades).
    const bool fixed = s.settled && s.settled_key == params_hash &&
                       s.settled_has_target == d.has_target &&
                       std::memcmp(&old_dy, &dy, sizeof(float)) == 0 &&
                       std::memcmp(&old_dp, &dp, sizeof(float)) == 0;
    if (fixed && outputs_kept) {
      // The state stays as it was, and so does the output computed from it last time,
      // but for the head's motion, which stopped.
      if (outputs[i].head_moving) outputs[i].head_moving = 0;
      continue;
    }
    s.settled = 0;
    GazeState before_step = s;
    bool moved = false;
    for (int k = 0; k < n_sub && step > 0.0f && !fixed; ++k) {
      // A sub-step is a function of the state alone (the drives and h are fixed within the
      // frame): once one leaves the state bit for bit as it was, so would the rest, and
      // a settled gaze skips them with the same result.
      if (k > 0 && SameState(s, before_step)) {
        s.settled = 1;
        s.settled_key = params_hash;
        s.settled_has_target = d.has_target;
        break;
      }
      before_step = s;
      // Engage the head when the eyes alone would sit too far off-centre.
      if (!s.engaged) {
        const float need = Length(dy - s.chain_yaw, dp - s.chain_pitch);
        if (need > p.eyes_only_amplitude) {
          const float amplitude =
              Length(dy - (s.chain_yaw + s.eye_yaw), dp - (s.chain_pitch + s.eye_pitch));
          s.engaged = 1;
          s.goal_yaw = s.chain_yaw;
          s.goal_pitch = s.chain_pitch;
          // A head already in motion (returning to neutral) is not delayed again.
          const bool still = s.chain_yaw_speed == 0.0f && s.chain_pitch_speed == 0.0f;
          s.latency_left_s = still ? GazeHeadLatency(p, amplitude) : 0.0f;
        }
      }
      float goal_yaw;
      float goal_pitch;
      if (s.engaged) {
        // Dead band: the goal moves only as far as needed to keep the eyes within
        // eye_settle_offset of centre once the head arrives.
        const float o = p.eye_settle_offset;
        s.goal_yaw = std::clamp(dy - std::clamp(dy - s.goal_yaw, -o, o), lim.yaw_min, lim.yaw_max);
        s.goal_pitch =
            std::clamp(dp - std::clamp(dp - s.goal_pitch, -o, o), -lim.pitch_down, lim.pitch_up);
        goal_yaw = s.goal_yaw;
        goal_pitch = s.goal_pitch;
      } else if (!d.has_target) {
        // No target: the head comes back towards neutral (the eyes compensate), but only
        // as far as leaves the eyes idle_eye_radius off-centre, so that returning never
        // makes the eyes-only shift large enough to engage the head again.
        const float r = Length(dy, dp);
        const float keep = r > p.idle_eye_radius ? p.idle_eye_radius / r : 1.0f;
        goal_yaw = dy - dy * keep;
        goal_pitch = dp - dp * keep;
      } else {
        // Hold: stop where full braking brings the chain (normally it is already still).
        goal_yaw = s.chain_yaw +
                   s.chain_yaw_speed * std::fabs(s.chain_yaw_speed) / (2.0f * p.head_max_accel);
        goal_pitch = s.chain_pitch + s.chain_pitch_speed * std::fabs(s.chain_pitch_speed) /
                                         (2.0f * p.head_max_accel);
        if (s.chain_yaw_speed == 0.0f) goal_yaw = s.chain_yaw;
        if (s.chain_pitch_speed == 0.0f) goal_pitch = s.chain_pitch;
      }
      const bool waiting = s.engaged && s.latency_left_s > 0.0f;
      if (waiting) {
        s.latency_left_s = std::max(s.latency_left_s - h, 0.0f);
      } else {
        Axis yaw{s.chain_yaw, s.chain_yaw_speed};
        Axis pitch{s.chain_pitch, s.chain_pitch_speed};
        moved |= MoveAxis(yaw, goal_yaw, p.head_max_yaw_speed, p.head_max_accel, h, lim.yaw_min,
                          lim.yaw_max);
        moved |= MoveAxis(pitch, goal_pitch, p.head_max_pitch_speed, p.head_max_accel, h,
                          -lim.pitch_down, lim.pitch_up);
        s.chain_yaw = yaw.pos;
        s.chain_yaw_speed = yaw.speed;
        s.chain_pitch = pitch.pos;
        s.chain_pitch_speed = pitch.speed;
        if (s.engaged && s.chain_yaw == s.goal_yaw && s.chain_pitch == s.goal_pitch &&
            s.chain_yaw_speed == 0.0f && s.chain_pitch_speed == 0.0f)
          s.engaged = 0;  // Settled: later small corrections are eyes only.
      }
      // Eyes: aim at the desired gaze minus the chain (VOR gain 1), within their range,
      // at most eye_max_speed along the straight yaw/pitch path.
      const float cmd_yaw = std::clamp(dy - s.chain_yaw, -p.eye_yaw_limit, p.eye_yaw_limit);
      const float cmd_pitch =
          std::clamp(dp - s.chain_pitch, -p.eye_pitch_down_limit, p.eye_pitch_up_limit);
      const float ey = cmd_yaw - s.eye_yaw;
      const float ep = cmd_pitch - s.eye_pitch;
      const float dist = Length(ey, ep);
      const float max_d = p.eye_max_speed * h;
      if (dist <= max_d) {
        s.eye_yaw = cmd_yaw;
        s.eye_pitch = cmd_pitch;
      } else {
        const float f = max_d / dist;
        s.eye_yaw = std::clamp(s.eye_yaw + ey * f, -p.eye_yaw_limit, p.eye_yaw_limit);
        s.eye_pitch =
            std::clamp(s.eye_pitch + ep * f, -p.eye_pitch_down_limit, p.eye_pitch_up_limit);
      }
    }
    if (fixed) s.settled = 1;
    GazeOutput& o = outputs[i];
    o.eye_yaw = s.eye_yaw;
    o.eye_pitch = s.eye_pitch;
    o.neck_yaw = p.neck_share * s.chain_yaw;
    o.neck_pitch = p.neck_share * s.chain_pitch;
    o.head_yaw = s.chain_yaw - o.neck_yaw;
    o.head_pitch = s.chain_pitch - o.neck_pitch;
    o.gaze_yaw = s.chain_yaw + s.eye_yaw;
    o.gaze_pitch = s.chain_pitch + s.eye_pitch;
    o.head_moving = moved ? 1 : 0;
  }
  return true;
}

}  // namespace enliven::animation
