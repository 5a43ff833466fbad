// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Forward kinematics of a recorded frame (trace.h), as an engine poses the skeleton from
// the C API: world = frame.world * the chain of local transforms from the root, each bone at
// its rest transform (enl_rig_get_bone) unless the frame's LOCAL pose drives it. In double,
// so that angles and their frame-to-frame speeds keep their precision.
//
// Where a bone faces: the rig's facing carried through the bone's motion since rest,
// now * rest_model^-1 * facing (tests/support/model_fk.h BoneForward): the bones' own axes
// differ between rigs, but at rest every bone "faces" the character's forward. Angles follow
// enl_gaze_state: yaw > 0 towards the character's own left, pitch > 0 up.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "trace.h"

namespace enliven::scenario {

inline constexpr double kRadToDeg = 57.29577951308232;

/// A unit orthogonal frame of directions: forward, up, and left = up x forward (with +Y up
/// and +Z forward, left is +X, the character's own left as in glTF).
struct Axes {
  glm::dvec3 forward{0, 0, 1};
  glm::dvec3 up{0, 1, 0};
  glm::dvec3 left{1, 0, 0};
};

/// Makes an Axes from a forward and an up that need not be unit nor exactly orthogonal (up
/// is made orthogonal to forward).
Axes MakeAxes(const glm::dvec3& forward, const glm::dvec3& up);

/// Yaw (+ left) and pitch (+ up) of `direction` in `axes`, degrees: yaw about up from
/// forward in (-180, 180], then pitch out of the forward-left plane in [-90, 90] (the order
/// of the look-at: yaw about up, then pitch about the turned side axis).
void YawPitchDeg(const Axes& axes, const glm::dvec3& direction, double* yaw, double* pitch);

/// Angle between two directions, degrees (0 when either is zero).
double AngleDeg(const glm::dvec3& a, const glm::dvec3& b);

class PoseFk {
 public:
  /// Poses `wanted` (rig bone indices; -1 entries are ignored) and their ancestors only.
  PoseFk(const RigInfo& rig, const std::vector<int32_t>& wanted);

  /// World matrices of the wanted bones and their ancestors for `frame`, in rig order
  /// (`world` is resized to the bone count; other entries are left as they were). False
  /// with `*error` when a pose of the frame names a bone the rig does not have.
  bool Solve(const Frame& frame, std::vector<glm::dmat4>* world, std::string* error) const;

  /// The facing `bone` carries in `world` (from Solve).
  Axes BoneAxes(const std::vector<glm::dmat4>& world, int32_t bone) const;
  /// The character's facing at its root: frame.world applied to the rig's facing.
  Axes RootAxes(const Frame& frame) const;
  /// Origin of `bone` in `world`.
  static glm::dvec3 Position(const std::vector<glm::dmat4>& world, int32_t bone) {
    return glm::dvec3(world[static_cast<size_t>(bone)][3]);
  }

 private:
  const RigInfo& rig_;
  std::vector<glm::dmat4> rest_local_;
  std::vector<glm::dmat3> rest_model_inverse_;  ///< inverse(linear part of the rest model matrix)
  std::vector<uint8_t> needed_;
  glm::dvec3 forward_, up_;
  mutable std::vector<glm::dmat4> local_;  ///< Scratch: this frame's local matrices.
};

/// Local matrix of a translation, a quaternion (x, y, z, w) and a scale (glTF TRS).
glm::dmat4 TrsMatrix(const float translation[3], const float rotation[4], const float scale[3]);

}  // namespace enliven::scenario
