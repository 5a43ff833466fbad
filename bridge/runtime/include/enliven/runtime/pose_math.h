// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Small rotation helpers shared by the per-frame pose passes (body and gaze): no libm
// calls, exact to float rounding in the ranges the passes use.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "enliven/animation/look_at.h"

namespace enliven::runtime {

/// Rotation for small Euler offsets (radians; X pitch, Y yaw, Z roll). Noise and breathing
/// stay under a few degrees, where the first-order quaternion is exact to 1e-5 after
/// normalising, and it costs no trigonometry per bone per frame. The normalisation is the
/// series 1 / sqrt(1 + e) = 1 - e/2 + 3e^2/8 - 5e^3/16 in e = |v|^2 of the half angles:
/// its first dropped term, 35e^4/128, stays under 1e-8 for rotations under 13 degrees (the
/// head's noise at 5x its default amplitude reaches ~11), so this is normalize() to float
/// rounding, without the square root and the division.
inline glm::quat SmallRotation(float x, float y, float z) {
  const float hx = 0.5f * x, hy = 0.5f * y, hz = 0.5f * z;
  const float e = hx * hx + hy * hy + hz * hz;
  const float inv = 1.0f - e * (0.5f - e * (0.375f - e * 0.3125f));
  return glm::quat(inv, hx * inv, hy * inv, hz * inv);
}

/// `v` scaled to unit length, divided by its largest component first: a huge finite
/// vector's squared length overflows float, and normalising it gave NaN (fuzz_mapping:
/// a facing "up" of [2.2, 0, 1e23]; enl_character_set_facing with forward (1e20, 0, 0)).
/// False for a zero or non-finite vector.
inline bool UnitDirection(const glm::vec3& v, glm::vec3* out) {
  const float m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!std::isfinite(m) || !(m > 0.0f)) return false;
  const glm::vec3 shrunk = v / m;  // largest component +-1: length in [1, sqrt 3]
  *out = shrunk / glm::length(shrunk);
  return true;
}

/// The rotation of a matrix's columns with their scale removed. A zero scale on one axis
/// (glTF files hide nodes so) leaves that column without a direction: it is taken from the
/// other two (x = y cross z, cyclically), else normalising it gave NaN frames (found by
/// fuzz_gltf). With two or three zero columns there is no rotation left: identity.
inline glm::quat RigidRotation(const glm::mat4& m) {
  glm::mat3 r(m);
  int zero = -1, zeros = 0;
  for (int k = 0; k < 3; ++k)
    if (!(glm::length(r[k]) > 0.0f)) zero = k, ++zeros;
  if (zeros > 1) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  if (zeros == 1) r[zero] = glm::cross(r[(zero + 1) % 3], r[(zero + 2) % 3]);
  return glm::normalize(glm::quat_cast(
      glm::mat3(glm::normalize(r[0]), glm::normalize(r[1]), glm::normalize(r[2]))));
}

/// inverse(m) * p for an affine m: by the transpose when m's linear part is a rotation (a
/// world matrix without scale), else by glm's general inverse.
inline glm::vec3 InverseTransformPoint(const glm::mat4& m, const glm::vec3& p) {
  const glm::mat3 r(m);
  if (animation::IsRotation(r)) return glm::transpose(r) * (p - glm::vec3(m[3]));
  return glm::vec3(glm::inverse(m) * glm::vec4(p, 1.0f));
}

/// q's rotation expressed in a frame whose rest rotation is `frame`: conj(frame) q frame.
inline glm::quat InFrame(const glm::quat& frame, const glm::quat& q) {
  return glm::conjugate(frame) * q * frame;
}

}  // namespace enliven::runtime
