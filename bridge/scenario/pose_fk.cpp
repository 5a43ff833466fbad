// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "pose_fk.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

namespace enliven::scenario {

Axes MakeAxes(const glm::dvec3& forward, const glm::dvec3& up) {
  Axes a;
  const double fl = glm::length(forward);
  if (!(fl > 0.0)) return a;
  a.forward = forward / fl;
  glm::dvec3 u = up - glm::dot(up, a.forward) * a.forward;
  const double ul = glm::length(u);
  if (!(ul > 0.0)) {
    // Up along forward: any perpendicular will do (a degenerate pose, never a rig's facing).
    u = std::fabs(a.forward.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    u -= glm::dot(u, a.forward) * a.forward;
  }
  a.up = glm::normalize(u);
  a.left = glm::cross(a.up, a.forward);
  return a;
}

void YawPitchDeg(const Axes& axes, const glm::dvec3& direction, double* yaw, double* pitch) {
  const double f = glm::dot(direction, axes.forward);
  const double l = glm::dot(direction, axes.left);
  const double u = glm::dot(direction, axes.up);
  *yaw = std::atan2(l, f) * kRadToDeg;
  *pitch = std::atan2(u, std::sqrt(f * f + l * l)) * kRadToDeg;
}

double AngleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0.0) || !(lb > 0.0)) return 0.0;
  // atan2 of |a x b| and a . b: accurate for the tiny angles of frame-to-frame speeds too.
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * kRadToDeg;
}

glm::dmat4 TrsMatrix(const float translation[3], const float rotation[4], const float scale[3]) {
  const glm::dquat q(rotation[3], rotation[0], rotation[1], rotation[2]);
  return glm::translate(glm::dmat4(1.0), glm::dvec3(translation[0], translation[1], translation[2])) *
         glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), glm::dvec3(scale[0], scale[1], scale[2]));
}

PoseFk::PoseFk(const RigInfo& rig, const std::vector<int32_t>& wanted)
    : rig_(rig),
      forward_(rig.forward[0], rig.forward[1], rig.forward[2]),
      up_(rig.up[0], rig.up[1], rig.up[2]) {
  const size_t n = rig.bones.size();
  rest_local_.resize(n);
  rest_model_inverse_.resize(n);
  needed_.assign(n, 0);
  local_.resize(n);
  std::vector<glm::dmat4> model(n);
  for (size_t b = 0; b < n; ++b) {
    const RigBone& bone = rig.bones[b];
    rest_local_[b] = TrsMatrix(bone.translation, bone.rotation, bone.scale);
    // Parents come first (enl_rig_get_bone); a bad parent is treated as a root.
    const bool has_parent = bone.parent >= 0 && static_cast<size_t>(bone.parent) < b;
    model[b] = has_parent ? model[static_cast<size_t>(bone.parent)] * rest_local_[b] : rest_local_[b];
    const glm::dmat3 linear(model[b]);
    rest_model_inverse_[b] = std::fabs(glm::determinant(linear)) > 1e-300 ? glm::inverse(linear)
                                                                          : glm::dmat3(1.0);
  }
  for (int32_t w : wanted) {
    for (int32_t b = w; b >= 0 && static_cast<size_t>(b) < n && !needed_[static_cast<size_t>(b)];) {
      needed_[static_cast<size_t>(b)] = 1;
      const int32_t p = rig.bones[static_cast<size_t>(b)].parent;
      b = p < b ? p : -1;
    }
  }
}

bool PoseFk::Solve(const Frame& frame, std::vector<glm::dmat4>* world, std::string* error) const {
  const size_t n = rig_.bones.size();
  world->resize(n);
  for (size_t b = 0; b < n; ++b)
    if (needed_[b]) local_[b] = rest_local_[b];
  for (const enl_bone_pose& p : frame.bones) {
    if (p.bone_index >= n) {
      if (error)
        *error = std::string("a frame's bone pose names bone ") + std::to_string(p.bone_index) + " of a rig of " +
                 std::to_string(n) + " bones";
      return false;
    }
    if (needed_[p.bone_index]) local_[p.bone_index] = TrsMatrix(p.translation, p.rotation, p.scale);
  }
  glm::dmat4 root(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) root[c][r] = frame.world[c * 4 + r];
  for (size_t b = 0; b < n; ++b) {
    if (!needed_[b]) continue;
    const int32_t p = rig_.bones[b].parent;
    (*world)[b] = p >= 0 && static_cast<size_t>(p) < b ? (*world)[static_cast<size_t>(p)] * local_[b]
                                                      : root * local_[b];
  }
  return true;
}

Axes PoseFk::BoneAxes(const std::vector<glm::dmat4>& world, int32_t bone) const {
  const auto b = static_cast<size_t>(bone);
  const glm::dmat3 carry = glm::dmat3(world[b]) * rest_model_inverse_[b];
  return MakeAxes(carry * forward_, carry * up_);
}

Axes PoseFk::RootAxes(const Frame& frame) const {
  glm::dmat3 linear(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) linear[c][r] = frame.world[c * 4 + r];
  return MakeAxes(linear * forward_, linear * up_);
}

}  // namespace enliven::scenario
