// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/look_at.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace enliven::animation {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kHalfPi = 0.5f * kPi;
// |U_guess x F| below this (sin of ~0.06 deg) counts as parallel: the cross product has
// lost too many bits to give a stable side axis.
constexpr float kParallelSin = 1e-3f;
// Horizontal extent / distance below this: the target is straight above or below and its
// yaw is noise (atan2 of the rounding error, +-pi for a -0 forward component).
constexpr float kVerticalRatio = 1e-6f;
// A target weight below this releases the held side (the head is neutral anyway).
constexpr float kSideReleaseWeight = 1e-3f;

bool Finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool Finite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

float SmoothStep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

float StepTowards(float from, float to, float max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

// The (side, up, forward) world basis of a head rotation, for the degenerate result.
void BasisOf(const glm::quat& rotation, const HeadAxes& axes, LookAtOrientation& out) {
  out.forward = rotation * axes.forward;
  out.up = rotation * axes.up;
  out.side = rotation * axes.Side();
  out.basis = glm::mat3(out.side, out.up, out.forward);
}

}  // namespace

bool HeadAxes::Validate() const {
  if (!Finite(forward) || !Finite(up)) return false;
  return std::abs(glm::length(forward) - 1.0f) < 1e-3f &&
         std::abs(glm::length(up) - 1.0f) < 1e-3f && std::abs(glm::dot(forward, up)) < 1e-3f;
}

bool LookAtLimits::Validate() const {
  const bool finite = std::isfinite(yaw_min) && std::isfinite(yaw_max) && std::isfinite(pitch_up) &&
                      std::isfinite(pitch_down);
  return finite && yaw_min >= -kPi && yaw_min <= 0.0f && yaw_max >= 0.0f && yaw_max <= kPi &&
         pitch_up >= 0.0f && pitch_up <= kHalfPi && pitch_down >= 0.0f && pitch_down <= kHalfPi;
}

bool LookAtTrackerParams::Validate() const {
  const auto positive = [](float x) { return std::isfinite(x) && x > 0.0f; };
  return limits.Validate() && positive(max_yaw_speed) && positive(max_pitch_speed) &&
         std::isfinite(fade_margin) && fade_margin >= 0.0f && positive(fade_range) &&
         std::isfinite(behind_weight) && behind_weight >= 0.0f && behind_weight <= 1.0f &&
         std::isfinite(influence_time) && influence_time >= 0.0f;
}

LookAtOrientation SolveLookAtOrientation(const LookAtOrientationInput& in) {
  LookAtOrientation out;
  const glm::quat current = Finite(in.current_rotation) && glm::length(in.current_rotation) > 0.5f
                                ? glm::normalize(in.current_rotation)
                                : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  const HeadAxes axes = in.axes.Validate() ? in.axes : HeadAxes{};
  const glm::vec3 d = in.target - in.head_position;
  const float distance = glm::length(d);
  const bool world_up_ok = Finite(in.world_up) && glm::length(in.world_up) > 1e-6f;
  if (!Finite(d) || !std::isfinite(distance) || !(distance >= std::max(in.min_distance, 0.0f)) ||
      distance <= 0.0f || !world_up_ok) {
    out.rotation = current;
    BasisOf(current, axes, out);
    out.degenerate = true;
    return out;
  }
  const glm::vec3 f = d / distance;
  const glm::vec3 world_up = glm::normalize(in.world_up);

  // U_guess = world up; near the poles the fallbacks documented in the header, each tried
  // until one is far enough from parallel to F.
  const float looking_up = glm::dot(f, world_up) > 0.0f ? 1.0f : -1.0f;
  const glm::vec3 guesses[] = {world_up, -looking_up * (current * axes.forward), current * axes.up,
                               glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(1.0f, 0.0f, 0.0f)};
  glm::vec3 r(0.0f);
  for (size_t i = 0; i < std::size(guesses); ++i) {
    const glm::vec3 c = glm::cross(guesses[i], f);
    const float len = glm::length(c);
    if (len >= kParallelSin) {
      r = c / len;
      out.used_fallback_up = i > 0;
      break;
    }
  }
  const glm::vec3 u = glm::cross(f, r);  // Unit: f and r are unit and perpendicular.

  out.forward = f;
  out.up = u;
  out.side = r;
  out.basis = glm::mat3(r, u, f);
  // The rotation taking the head basis (side, up, forward) onto (R, U, F): world basis
  // times the transpose (= inverse) of the orthonormal head basis.
  const glm::mat3 head_basis(axes.Side(), axes.up, axes.forward);
  out.rotation = glm::normalize(glm::quat_cast(out.basis * glm::transpose(head_basis)));
  return out;
}

bool RigidRotation(const glm::mat4& m, glm::mat3& rotation) {
  // Already a rotation to float rounding (an engine's world matrix without scale, the
  // common case, once per tracking character per frame): it is its own polar factor, and
  // Newton's iteration below would only polish its last bits at ~300 instructions.
  const glm::mat3 linear(m);
  if (IsRotation(linear)) {
    rotation = linear;
    return true;
  }
  rotation = glm::mat3(1.0f);
  // Newton's iteration for the polar factor, Q <- (g Q + Q^-T / g) / 2 with Higham's
  // Frobenius-norm scaling g, in double: quadratic convergence, ~6 steps for a scale ratio
  // of 6, and it is exact for a pure rotation (Q^-T = Q).
  glm::dmat3 q(m);
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      if (!std::isfinite(q[c][r])) return false;
    }
  }
  const double det = glm::determinant(q);
  const double norm = std::sqrt(glm::dot(q[0], q[0]) + glm::dot(q[1], q[1]) + glm::dot(q[2], q[2]));
  // Relative singularity: det scales as norm^3.
  if (!(det > 1e-9 * norm * norm * norm)) return false;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const glm::dmat3 inv_t = glm::transpose(glm::inverse(q));
    const double n = glm::dot(q[0], q[0]) + glm::dot(q[1], q[1]) + glm::dot(q[2], q[2]);
    const double ni =
        glm::dot(inv_t[0], inv_t[0]) + glm::dot(inv_t[1], inv_t[1]) + glm::dot(inv_t[2], inv_t[2]);
    const double g = std::sqrt(std::sqrt(ni / n));
    const glm::dmat3 next = 0.5 * (g * q + (1.0 / g) * inv_t);
    const glm::dmat3 delta = next - q;
    q = next;
    const double change =
        glm::dot(delta[0], delta[0]) + glm::dot(delta[1], delta[1]) + glm::dot(delta[2], delta[2]);
    if (change < 1e-24) break;
  }
  rotation = glm::mat3(q);
  return true;
}

glm::quat YawPitchRotation(float yaw, float pitch, const HeadAxes& axes) {
  return glm::normalize(glm::angleAxis(yaw, axes.up) * glm::angleAxis(-pitch, axes.Side()));
}

LookAtSolution SolveLookAtYawPitch(const LookAtYawPitchInput& in) {
  LookAtSolution out;
  const LookAtLimits limits = in.limits.Validate() ? in.limits : LookAtLimits{};
  const HeadAxes axes = in.axes.Validate() ? in.axes : HeadAxes{};
  const float fallback_yaw = std::isfinite(in.fallback_yaw) ? in.fallback_yaw : 0.0f;

  glm::mat3 parent_rotation;
  const bool parent_ok = RigidRotation(in.parent_world, parent_rotation);
  // Direction to the target in the rigid parent frame: the translation of the rigid
  // inverse cancels between target and pivot, leaving R^T (target - head).
  const glm::vec3 d_world = in.target - in.head_position;
  const glm::vec3 d = glm::transpose(parent_rotation) * d_world;
  const float distance = glm::length(d);
  if (!parent_ok || !Finite(d) || !std::isfinite(distance) ||
      !(distance >= std::max(in.min_distance, 0.0f)) || distance <= 0.0f) {
    out.degenerate = true;
    out.unclamped_yaw = fallback_yaw;
    out.yaw = std::clamp(fallback_yaw, limits.yaw_min, limits.yaw_max);
    out.rotation = YawPitchRotation(out.yaw, 0.0f, axes);
    return out;
  }

  const float x = glm::dot(d, axes.Side());
  const float y = glm::dot(d, axes.up);
  const float z = glm::dot(d, axes.forward);
  const float horizontal = std::sqrt(x * x + z * z);
  out.vertical = horizontal <= kVerticalRatio * distance;
  out.unclamped_yaw = out.vertical ? fallback_yaw : std::atan2(x, z);
  out.unclamped_pitch = std::atan2(y, horizontal);
  // std::clamp returns the bound itself, so a clamped angle equals the limit bit for bit.
  out.yaw = std::clamp(out.unclamped_yaw, limits.yaw_min, limits.yaw_max);
  out.pitch = std::clamp(out.unclamped_pitch, -limits.pitch_down, limits.pitch_up);
  out.reachable = out.yaw == out.unclamped_yaw && out.pitch == out.unclamped_pitch;
  out.rotation = YawPitchRotation(out.yaw, out.pitch, axes);
  return out;
}

bool LookAtTracker::Update(const LookAtSolution& target, float dt,
                           const LookAtTrackerParams& params) {
  if (!params.Validate() || !std::isfinite(dt) || dt < 0.0f) return false;
  const LookAtLimits& lim = params.limits;

  float goal_yaw = yaw;
  float goal_pitch = pitch;
  float weight = influence;
  bool hold_yaw = false;
  const bool usable = !target.degenerate && std::isfinite(target.unclamped_yaw) &&
                      std::isfinite(target.unclamped_pitch);
  if (usable) {
    // Wrap into (-pi, pi] so that a caller's unwrapped yaw measures "behind" the same way.
    float t_yaw = std::remainder(target.unclamped_yaw, 2.0f * kPi);
    const float t_pitch = std::clamp(target.unclamped_pitch, -kHalfPi, kHalfPi);
    const float abs_yaw = std::abs(t_yaw);

    // How far past a limit the target is, on the worse axis.
    float excess = std::max(t_pitch - lim.pitch_up, -lim.pitch_down - t_pitch);
    if (!target.vertical)
      excess = std::max(excess, std::max(t_yaw - lim.yaw_max, lim.yaw_min - t_yaw));
    const float fade =
        SmoothStep(params.fade_margin, params.fade_margin + params.fade_range, excess);
    weight = 1.0f - fade * (1.0f - params.behind_weight);

    if (target.vertical) {
      hold_yaw = true;  // Yaw has no meaning straight above or below.
    } else {
      const int8_t target_side = t_yaw > 0.0f ? int8_t{1} : (t_yaw < 0.0f ? int8_t{-1} : side);
      if (abs_yaw <= kHalfPi || weight <= kSideReleaseWeight || side == 0) side = target_side;
      // Behind, the target is mirrored onto the held side: |yaw| is continuous through
      // the back seam, the sign is not.
      if (abs_yaw > kHalfPi) t_yaw = side >= 0 ? abs_yaw : -abs_yaw;
      goal_yaw = std::clamp(t_yaw, lim.yaw_min, lim.yaw_max);
    }
    goal_pitch = std::clamp(t_pitch, -lim.pitch_down, lim.pitch_up);
  }

  if (params.influence_time > 0.0f) {
    influence = StepTowards(influence, weight, dt / params.influence_time);
  } else {
    influence = weight;
  }
  influence = std::clamp(influence, 0.0f, 1.0f);
  if (!usable) return true;  // Hold the head where it is.

  if (!hold_yaw) yaw = StepTowards(yaw, influence * goal_yaw, params.max_yaw_speed * dt);
  pitch = StepTowards(pitch, influence * goal_pitch, params.max_pitch_speed * dt);
  return true;
}

}  // namespace enliven::animation
