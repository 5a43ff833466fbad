// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Forward kinematics on a model's own skeleton from a character's output through the C API,
// so that real-rig tests measure where a third-party model's head and hands end up, as an
// engine would render them. The bones Enliven does not drive stay at rest.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "enliven/animation/gltf_io.h"
#include "enliven/animation/rig.h"
#include "enliven/enliven.h"

namespace enliven::test {

/// Reads `path` with the importer and builds the rig (the same file the C API rig was made
/// from). Returns false with `*error` on failure.
inline bool LoadModelRig(const std::string& path, animation::Rig* out, std::string* error) {
  animation::RigDesc desc;
  if (!animation::LoadRigDescFromGltfFile(path, &desc, error)) return false;
  return animation::Rig::Build(std::move(desc), out, error);
}

class ModelFk {
 public:
  /// `rig`: the model, loaded with LoadModelRig. `character`: made on an enl_rig from the same
  /// file; its driven bones are matched to rig bones by name (a name the rig lacks fails).
  ModelFk(animation::Rig rig, const enl_context* context, enl_character character)
      : rig_(std::move(rig)), context_(context), character_(character) {
    uint32_t n = 0;
    EXPECT_EQ(enl_character_get_bone_count(context, character, &n), ENL_OK) << enl_last_error();
    for (uint32_t i = 0; i < n; ++i) {
      const char* name = nullptr;
      EXPECT_EQ(enl_character_get_bone_name(context, character, i, &name), ENL_OK);
      const int32_t bone = name ? rig_.FindBone(name) : -1;
      EXPECT_GE(bone, 0) << "driven bone " << (name ? name : "(null)") << " is not in the rig";
      driven_.push_back(bone);
    }
  }

  /// Model-space (or, with `world`, world-space) matrices of every rig bone, in rig order,
  /// from the character's current ENL_BONE_SPACE_LOCAL poses.
  std::vector<glm::mat4> Solve(const glm::mat4& world = glm::mat4(1.0f)) const {
    std::vector<enl_bone_pose> poses(driven_.size());
    if (!poses.empty()) {
      EXPECT_EQ(enl_character_get_bone_poses(context_, character_, ENL_BONE_SPACE_LOCAL,
                                             poses.data(), static_cast<uint32_t>(poses.size())),
                ENL_OK)
          << enl_last_error();
    }
    return Solve(poses, world);
  }

  /// The same from given local poses (one per driven bone, in driven order).
  std::vector<glm::mat4> Solve(const std::vector<enl_bone_pose>& local_poses,
                               const glm::mat4& world = glm::mat4(1.0f)) const {
    const auto bones = rig_.bones();
    std::vector<animation::Transform> local(bones.size());
    for (size_t b = 0; b < bones.size(); ++b) local[b] = bones[b].rest;
    for (size_t k = 0; k < local_poses.size() && k < driven_.size(); ++k) {
      if (driven_[k] < 0) continue;
      const enl_bone_pose& p = local_poses[k];
      animation::Transform& t = local[static_cast<size_t>(driven_[k])];
      t.translation = glm::vec3(p.translation[0], p.translation[1], p.translation[2]);
      t.rotation = glm::quat(p.rotation[3], p.rotation[0], p.rotation[1], p.rotation[2]);
      t.scale = glm::vec3(p.scale[0], p.scale[1], p.scale[2]);
    }
    // Rig::Build orders bones parents first, so one pass suffices.
    std::vector<glm::mat4> m(bones.size());
    for (size_t b = 0; b < bones.size(); ++b) {
      const glm::mat4 l = glm::translate(glm::mat4(1.0f), local[b].translation) *
                          glm::mat4_cast(local[b].rotation) *
                          glm::scale(glm::mat4(1.0f), local[b].scale);
      m[b] = bones[b].parent < 0 ? world * l : m[static_cast<size_t>(bones[b].parent)] * l;
    }
    return m;
  }

  int32_t Bone(std::string_view name) const { return rig_.FindBone(name); }
  const animation::Rig& rig() const { return rig_; }
  /// Rig bone of each driven bone (C API order), -1 where the name did not match.
  const std::vector<int32_t>& driven() const { return driven_; }

 private:
  animation::Rig rig_;
  const enl_context* context_;
  enl_character character_;
  std::vector<int32_t> driven_;
};

/// Origin of bone `bone` in the space the matrices are in.
inline glm::vec3 BonePosition(const std::vector<glm::mat4>& matrices, int32_t bone) {
  return glm::vec3(matrices[static_cast<size_t>(bone)][3]);
}

/// Where bone `bone` faces now, given that at rest it faces `rest_forward` (a model-space
/// direction: the rig's facing, e.g. +Z for glTF and VRM 1.0, -Z for VRM 0.x). The bone's
/// own axes vary between rigs, so the forward is carried through its rest rotation:
/// now * rest^-1 * rest_forward. Unit length.
inline glm::vec3 BoneForward(const std::vector<glm::mat4>& matrices, const animation::Rig& rig,
                             int32_t bone, const glm::vec3& rest_forward) {
  const glm::mat3 rest(rig.RestModelMatrices()[static_cast<size_t>(bone)]);
  const glm::mat3 now(matrices[static_cast<size_t>(bone)]);
  return glm::normalize(now * (glm::inverse(rest) * rest_forward));
}

/// Signed angle of `direction` about `up`, from `forward` (both perpendicular to `up`),
/// degrees in (-180, 180]: positive turns from forward toward cross(up, forward) (with +Y up
/// and +Z forward, toward +X, the character's left; pose_fk.h's YawDeg).
inline double YawAboutDeg(const glm::vec3& direction, const glm::vec3& up,
                          const glm::vec3& forward) {
  const glm::vec3 u = glm::normalize(up);
  const glm::vec3 f = glm::normalize(forward - glm::dot(forward, u) * u);
  const glm::vec3 left = glm::cross(u, f);
  return std::atan2(static_cast<double>(glm::dot(direction, left)),
                    static_cast<double>(glm::dot(direction, f))) *
         57.29577951308232;
}

}  // namespace enliven::test
