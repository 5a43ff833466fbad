// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/default_character.h"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <string>
#include <string_view>

#include "character_parts.h"

namespace enliven::animation {
namespace character {

SkeletonLayout MakeSkeletonLayout() {
  using R = BoneRole;
  SkeletonLayout s;
  auto set = [&](R role, int32_t parent, const glm::vec3& p) {
    s.position[Index(role)] = p;
    s.parent[Index(role)] = parent;
  };
  auto idx = [](R role) { return static_cast<int32_t>(Index(role)); };
  set(R::kRoot, -1, {0.0f, 0.0f, 0.0f});
  set(R::kHips, idx(R::kRoot), {0.0f, 1.0f, 0.0f});
  set(R::kSpine, idx(R::kHips), {0.0f, 1.10f, 0.0f});
  set(R::kChest, idx(R::kSpine), {0.0f, 1.26f, 0.0f});
  set(R::kBreastbone, idx(R::kChest), {0.0f, 1.31f, 0.095f});  // Front of the ribcage.
  set(R::kNeck, idx(R::kChest), {0.0f, 1.46f, -0.008f});
  set(R::kHead, idx(R::kNeck), {0.0f, 1.555f, -0.008f});  // Top of the spine, skull base.
  set(R::kJaw, idx(R::kHead), JawHinge());
  set(R::kLeftEye, idx(R::kHead), EyeCentre(1.0f));
  set(R::kRightEye, idx(R::kHead), EyeCentre(-1.0f));

  struct Side {
    float s;
    R shoulder, upper, biceps, lower, hand;
    R thumb[3], index[3], middle[3];
  };
  const Side sides[2] = {
      {1.0f,
       R::kLeftShoulder,
       R::kLeftUpperArm,
       R::kLeftBiceps,
       R::kLeftLowerArm,
       R::kLeftHand,
       {R::kLeftThumbMetacarpal, R::kLeftThumbProximal, R::kLeftThumbDistal},
       {R::kLeftIndexProximal, R::kLeftIndexIntermediate, R::kLeftIndexDistal},
       {R::kLeftMiddleProximal, R::kLeftMiddleIntermediate, R::kLeftMiddleDistal}},
      {-1.0f,
       R::kRightShoulder,
       R::kRightUpperArm,
       R::kRightBiceps,
       R::kRightLowerArm,
       R::kRightHand,
       {R::kRightThumbMetacarpal, R::kRightThumbProximal, R::kRightThumbDistal},
       {R::kRightIndexProximal, R::kRightIndexIntermediate, R::kRightIndexDistal},
       {R::kRightMiddleProximal, R::kRightMiddleIntermediate, R::kRightMiddleDistal}}};
  for (const Side& d : sides) {
    // A-pose: arms 45 degrees down, palms facing down and in, built from translations
    // only so that every rest rotation is the identity.
    const glm::vec3 along = glm::normalize(glm::vec3(d.s, -1.0f, 0.0f));
    const glm::vec3 front(0.0f, 0.0f, 1.0f);
    const glm::vec3 palm = d.s * glm::cross(along, front);
    const glm::vec3 upper(d.s * 0.165f, 1.425f, -0.015f);
    const glm::vec3 lower = upper + along * 0.27f;
    const glm::vec3 hand = lower + along * 0.24f;
    set(d.shoulder, idx(R::kChest), {d.s * 0.03f, 1.43f, -0.015f});
    set(d.upper, idx(d.shoulder), upper);
    set(d.biceps, idx(d.upper), upper + along * 0.12f + front * 0.036f);
    set(d.lower, idx(d.upper), lower);
    set(d.hand, idx(d.lower), hand);
    auto chain = [&](const R(&roles)[3], glm::vec3 base, glm::vec3 dir, float l0, float l1) {
      set(roles[0], idx(d.hand), base);
      set(roles[1], idx(roles[0]), base + dir * l0);
      set(roles[2], idx(roles[1]), base + dir * (l0 + l1));
    };
    const glm::vec3 thumb_dir = glm::normalize(along * 0.55f + front * 0.7f + palm * 0.45f);
    chain(d.thumb, hand + along * 0.015f + front * 0.022f + palm * 0.008f, thumb_dir, 0.035f,
          0.03f);
    chain(d.index, hand + along * 0.085f + front * 0.012f, along, 0.035f, 0.024f);
    chain(d.middle, hand + along * 0.088f - front * 0.009f, along, 0.038f, 0.026f);
  }
  return s;
}

}  // namespace character

namespace {

RigDesc GenerateDefaultCharacterDesc() {
  using namespace character;
  const SkeletonLayout skeleton = MakeSkeletonLayout();
  RigDesc desc;
  desc.name = "enliven_default_character";
  // One bone per role, in BoneRole order, but for the ring and little fingers: the built-in
  // hand has three fingers (docs/built_in_character.md), so those roles stay unbound and
  // cost nothing per frame. The skin refers to roles; bone_of_role maps them.
  std::array<int32_t, kBoneRoleCount> bone_of_role;
  bone_of_role.fill(-1);
  for (int i = 0; i < kBoneRoleCount; ++i) {
    const auto role = static_cast<BoneRole>(i);
    const std::string_view name = BoneRoleName(role);
    if (name.find("Ring") != std::string_view::npos || name.find("Little") != std::string_view::npos)
      continue;
    bone_of_role[static_cast<size_t>(i)] = static_cast<int32_t>(desc.bones.size());
    const int32_t parent = skeleton.parent[Index(role)];
    Bone bone;
    bone.name = std::string(name);
    bone.parent = parent < 0 ? -1 : bone_of_role[static_cast<size_t>(parent)];
    bone.rest.translation =
        skeleton.position[Index(role)] -
        (parent < 0 ? glm::vec3(0.0f) : skeleton.position[static_cast<size_t>(parent)]);
    desc.bones.push_back(std::move(bone));
  }

  CharacterGeometry g;
  AddFace(g);
  AddBody(g, skeleton);
  g.Resize();

  MeshData mesh;
  mesh.positions = g.mesh.positions();
  mesh.indices = g.mesh.indices();
  mesh.normals = VertexNormals(mesh.positions, mesh.indices);
  mesh.colors = std::move(g.colors);
  mesh.joints = std::move(g.joints);
  for (glm::u16vec4& j : mesh.joints)
    for (int k = 0; k < 4; ++k) j[k] = static_cast<uint16_t>(std::max(bone_of_role[j[k]], 0));
  mesh.weights = std::move(g.weights);
  const MorphNormalSolver normals(mesh.positions, mesh.indices);
  std::vector<std::vector<glm::vec3>> deltas = MakeFaceMorphs(g);
  for (int i = 0; i < kMorphChannelCount; ++i) {
    MorphTarget target;
    target.name = std::string(MorphChannelName(static_cast<MorphChannel>(i)));
    target.position_deltas = std::move(deltas[static_cast<size_t>(i)]);
    target.normal_deltas = normals.Deltas(target.position_deltas);
    desc.morph_names.push_back(target.name);
    mesh.targets.push_back(std::move(target));
  }
  desc.mesh = std::make_shared<const MeshData>(std::move(mesh));
  return desc;
}

}  // namespace

RigDesc MakeDefaultCharacterDesc() {
  // Generating the mesh and its 52 morph targets (dense deltas, then their normals) took
  // about 280 ms per call in release, and the result never changes: it is made once per
  // process and copied. A function-local static is initialised once even when several
  // threads call at once, and again on the next call if generation throws (bad_alloc).
  // The copy shares the mesh (RigDesc::mesh), and its bones are already in Rig::Build's
  // order (parents first), so that building a rig from it never copies the ~31 MB mesh to
  // renumber its joints: enl_rig_create_builtin is then a fraction of a millisecond.
  static const RigDesc kDesc = [] {
    RigDesc generated = GenerateDefaultCharacterDesc();
    Rig rig;
    std::string error;
    if (!Rig::Build(generated, &rig, &error)) return generated;  // the rig tests say why
    RigDesc sorted;
    sorted.name = rig.name();
    sorted.bones.assign(rig.bones().begin(), rig.bones().end());
    sorted.morph_names.assign(rig.morph_names().begin(), rig.morph_names().end());
    sorted.mesh = rig.shared_mesh();
    sorted.source = rig.source();
    return sorted;
  }();
  return kDesc;
}

}  // namespace enliven::animation
