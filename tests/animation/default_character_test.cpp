// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/default_character.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "enliven/animation/channels.h"
#include "enliven/animation/rig.h"

namespace enliven::animation {
namespace {

// Built once: the character is immutable and deterministic (tested below).
const RigDesc& Desc() {
  static const RigDesc desc = MakeDefaultCharacterDesc();
  return desc;
}
const MeshData& Mesh() { return *Desc().mesh; }

int BoneIndex(BoneRole role) {
  const auto& bones = Desc().bones;
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == BoneRoleName(role)) return static_cast<int>(i);
  return -1;
}

std::string ParentName(BoneRole role) {
  const int i = BoneIndex(role);
  if (i < 0) return "<missing>";
  const int p = Desc().bones[static_cast<size_t>(i)].parent;
  return p < 0 ? "<none>" : Desc().bones[static_cast<size_t>(p)].name;
}

// Model-space rest position: the chain of rest translations (rest rotations are checked
// to be the identity).
glm::vec3 BonePosition(BoneRole role) {
  glm::vec3 p(0.0f);
  for (int i = BoneIndex(role); i >= 0; i = Desc().bones[static_cast<size_t>(i)].parent)
    p += Desc().bones[static_cast<size_t>(i)].rest.translation;
  return p;
}

const MorphTarget& Target(MorphChannel channel) {
  return Mesh().targets[static_cast<size_t>(channel)];
}

constexpr float kMoved = 1e-4f;  // 0.1 mm: a vertex this target visibly moves.

std::vector<size_t> MovedVertices(const MorphTarget& t) {
  std::vector<size_t> moved;
  for (size_t v = 0; v < t.position_deltas.size(); ++v)
    if (glm::length(t.position_deltas[v]) > kMoved) moved.push_back(v);
  return moved;
}

glm::vec3 MeanDelta(const MorphTarget& t, const std::vector<size_t>& vertices) {
  glm::vec3 sum(0.0f);
  for (size_t v : vertices) sum += t.position_deltas[v];
  return vertices.empty() ? sum : sum / static_cast<float>(vertices.size());
}

bool RigidOn(size_t v, BoneRole role) {
  return Mesh().joints[v][0] == BoneIndex(role) && Mesh().weights[v][0] > 0.999f;
}

bool IsPupil(size_t v) { return Mesh().colors[v].r < 0.02f; }

// First triangle a ray from `origin` along `dir` hits (Möller-Trumbore), with the mesh
// morphed by `target` at `weight`.
std::optional<size_t> FirstHit(const glm::vec3& origin, const glm::vec3& dir,
                               const MorphTarget* target, float weight) {
  const MeshData& m = Mesh();
  auto pos = [&](uint32_t i) {
    return target ? m.positions[i] + weight * target->position_deltas[i] : m.positions[i];
  };
  float best = 1e30f;
  std::optional<size_t> hit;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const glm::vec3 a = pos(m.indices[i]), b = pos(m.indices[i + 1]), c = pos(m.indices[i + 2]);
    const glm::vec3 e1 = b - a, e2 = c - a, h = glm::cross(dir, e2);
    const float det = glm::dot(e1, h);
    if (std::fabs(det) < 1e-12f) continue;
    const glm::vec3 s = origin - a;
    const float u = glm::dot(s, h) / det;
    if (u < 0.0f || u > 1.0f) continue;
    const glm::vec3 q = glm::cross(s, e1);
    const float w = glm::dot(dir, q) / det;
    if (w < 0.0f || u + w > 1.0f) continue;
    const float t = glm::dot(e2, q) / det;
    if (t > 0.0f && t < best) {
      best = t;
      hit = i;
    }
  }
  return hit;
}

// The built-in hand has thumb, index and middle fingers only: no bone for the ring and
// little fingers' roles.
bool BuiltInHasRole(BoneRole role) {
  const std::string_view name = BoneRoleName(role);
  return name.find("Ring") == std::string_view::npos && name.find("Little") == std::string_view::npos;
}

TEST(DefaultCharacter, BuildsAsARig) {
  Rig rig;
  std::string error;
  ASSERT_TRUE(Rig::Build(MakeDefaultCharacterDesc(), &rig, &error)) << error;
  EXPECT_EQ(rig.bones().size(), static_cast<size_t>(kBoneRoleCount - 12));
  EXPECT_EQ(rig.morph_names().size(), static_cast<size_t>(kMorphChannelCount));
  ASSERT_NE(rig.mesh(), nullptr);
  for (int i = 0; i < kBoneRoleCount; ++i)
    EXPECT_EQ(rig.FindBone(BoneRoleName(static_cast<BoneRole>(i))) >= 0,
              BuiltInHasRole(static_cast<BoneRole>(i)))
        << BoneRoleName(static_cast<BoneRole>(i));
}

TEST(DefaultCharacter, HasOneBonePerRoleInASensibleHierarchy) {
  ASSERT_EQ(Desc().bones.size(), static_cast<size_t>(kBoneRoleCount - 12));
  for (int i = 0; i < kBoneRoleCount; ++i)
    EXPECT_EQ(BoneIndex(static_cast<BoneRole>(i)) >= 0, BuiltInHasRole(static_cast<BoneRole>(i)))
        << BoneRoleName(static_cast<BoneRole>(i));
  using R = BoneRole;
  EXPECT_EQ(ParentName(R::kRoot), "<none>");
  EXPECT_EQ(ParentName(R::kHips), "root");
  EXPECT_EQ(ParentName(R::kSpine), "hips");
  EXPECT_EQ(ParentName(R::kChest), "spine");
  EXPECT_EQ(ParentName(R::kBreastbone), "chest");
  EXPECT_EQ(ParentName(R::kNeck), "chest");
  EXPECT_EQ(ParentName(R::kHead), "neck");
  EXPECT_EQ(ParentName(R::kJaw), "head");
  EXPECT_EQ(ParentName(R::kLeftEye), "head");
  EXPECT_EQ(ParentName(R::kRightEye), "head");
  EXPECT_EQ(ParentName(R::kLeftShoulder), "chest");
  EXPECT_EQ(ParentName(R::kLeftUpperArm), "leftShoulder");
  EXPECT_EQ(ParentName(R::kLeftBiceps), "leftUpperArm");
  EXPECT_EQ(ParentName(R::kLeftLowerArm), "leftUpperArm");
  EXPECT_EQ(ParentName(R::kLeftHand), "leftLowerArm");
  EXPECT_EQ(ParentName(R::kRightHand), "rightLowerArm");
  // Three joints per finger, chained from the hand.
  for (const char* side : {"left", "right"}) {
    const std::string s(side), hand = s + "Hand";
    auto parent_of = [&](const std::string& name) {
      for (const Bone& b : Desc().bones)
        if (b.name == name) return b.parent < 0 ? std::string() : Desc().bones[b.parent].name;
      return std::string("<missing>");
    };
    EXPECT_EQ(parent_of(s + "ThumbMetacarpal"), hand);
    EXPECT_EQ(parent_of(s + "ThumbProximal"), s + "ThumbMetacarpal");
    EXPECT_EQ(parent_of(s + "ThumbDistal"), s + "ThumbProximal");
    for (const char* finger : {"Index", "Middle"}) {
      const std::string f = s + finger;
      EXPECT_EQ(parent_of(f + "Proximal"), hand);
      EXPECT_EQ(parent_of(f + "Intermediate"), f + "Proximal");
      EXPECT_EQ(parent_of(f + "Distal"), f + "Intermediate");
    }
  }
  for (const Bone& b : Desc().bones) {
    EXPECT_FLOAT_EQ(b.rest.rotation.w, 1.0f) << b.name;
    EXPECT_EQ(b.rest.scale, glm::vec3(1.0f)) << b.name;
  }
}

TEST(DefaultCharacter, IsHumanSizedFacingPlusZWithItsLeftOnPlusX) {
  const glm::vec3 head = BonePosition(BoneRole::kHead);
  const glm::vec3 left_eye = BonePosition(BoneRole::kLeftEye);
  const glm::vec3 right_eye = BonePosition(BoneRole::kRightEye);
  const glm::vec3 jaw = BonePosition(BoneRole::kJaw);
  EXPECT_NEAR(BonePosition(BoneRole::kHips).y, 1.0f, 0.05f);
  EXPECT_GT(left_eye.x, 0.02f);
  EXPECT_NEAR(right_eye.x, -left_eye.x, 1e-6f);
  EXPECT_GT(left_eye.z, head.z + 0.05f) << "eyes are at the front (+Z)";
  EXPECT_GT(left_eye.y, jaw.y);
  EXPECT_GT(BonePosition(BoneRole::kLeftHand).x, 0.3f);
  EXPECT_GT(BonePosition(BoneRole::kBreastbone).z, BonePosition(BoneRole::kChest).z + 0.05f);
  float top = -1e9f, chin = 1e9f;
  for (size_t v = 0; v < Mesh().vertex_count(); ++v) {
    const glm::vec3& p = Mesh().positions[v];
    top = std::max(top, p.y);
    const auto bone = Mesh().joints[v][0];
    const bool face = bone == BoneIndex(BoneRole::kHead) || bone == BoneIndex(BoneRole::kJaw);
    if (face && std::fabs(p.x) < 0.005f && p.z > 0.04f) chin = std::min(chin, p.y);
  }
  EXPECT_NEAR(top, 1.755f, 0.03f);
  EXPECT_NEAR(top - chin, 0.22f, 0.03f) << "head height, chin to crown";
}

TEST(DefaultCharacter, EyeBonesSitAtTheEyeballCentres) {
  for (BoneRole eye : {BoneRole::kLeftEye, BoneRole::kRightEye}) {
    glm::vec3 sum(0.0f);
    std::vector<glm::vec3> points;
    for (size_t v = 0; v < Mesh().vertex_count(); ++v)
      if (RigidOn(v, eye)) points.push_back(Mesh().positions[v]);
    ASSERT_GT(points.size(), 200u);
    const glm::vec3 centre = BonePosition(eye);
    float min_r = 1e9f, max_r = 0.0f;
    for (const glm::vec3& p : points) {
      min_r = std::min(min_r, glm::length(p - centre));
      max_r = std::max(max_r, glm::length(p - centre));
    }
    EXPECT_NEAR(min_r, max_r, 1e-4f) << "an eyeball is a sphere around its bone";
    EXPECT_NEAR(max_r, 0.0125f, 0.002f);
  }
}

TEST(DefaultCharacter, HasEveryMorphChannelInOrderAndEachMovesTheFace) {
  const MeshData& m = Mesh();
  ASSERT_EQ(m.targets.size(), static_cast<size_t>(kMorphChannelCount));
  ASSERT_EQ(Desc().morph_names.size(), m.targets.size());
  for (int i = 0; i < kMorphChannelCount; ++i) {
    const std::string name(MorphChannelName(static_cast<MorphChannel>(i)));
    const MorphTarget& t = m.targets[static_cast<size_t>(i)];
    EXPECT_EQ(t.name, name);
    EXPECT_EQ(Desc().morph_names[static_cast<size_t>(i)], name);
    float largest = 0.0f;
    size_t moved = 0;
    for (const glm::vec3& d : t.position_deltas) {
      ASSERT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z)) << name;
      largest = std::max(largest, glm::length(d));
      if (glm::length(d) > kMoved) ++moved;
    }
    EXPECT_GT(largest, 0.002f) << name;
    EXPECT_LT(largest, 0.05f) << name;
    // A smooth falloff moves a neighbourhood, never a lone vertex.
    EXPECT_GT(moved, 20u) << name;
    ASSERT_EQ(t.normal_deltas.size(), m.vertex_count()) << name;
    for (size_t v = 0; v < m.vertex_count(); ++v) {
      if (t.normal_deltas[v] == glm::vec3(0.0f)) continue;
      ASSERT_NEAR(glm::length(m.normals[v] + t.normal_deltas[v]), 1.0f, 1e-3f) << name;
    }
  }
}

TEST(DefaultCharacter, EyeBlinkLeftClosesTheLeftUpperLidOverTheEye) {
  const MorphTarget& blink = Target(MorphChannel::kEyeBlinkLeft);
  const std::vector<size_t> moved = MovedVertices(blink);
  ASSERT_FALSE(moved.empty());
  EXPECT_LT(MeanDelta(blink, moved).y, 0.0f);
  const glm::vec3 eye = BonePosition(BoneRole::kLeftEye);
  float lowest_upper = 1e9f;
  for (size_t v : moved) {
    EXPECT_GT(Mesh().positions[v].x, 0.0f) << "only the left (+X) side moves";
    if (Mesh().positions[v].y > eye.y + 0.001f)
      lowest_upper = std::min(lowest_upper, Mesh().positions[v].y + blink.position_deltas[v].y);
  }
  EXPECT_LE(lowest_upper, eye.y) << "the upper lid reaches past the eye centre";

  // Seen from the front, the open eye shows its pupil; the blinked eye shows only lid,
  // across the whole opening.
  const glm::vec3 forward(0.0f, 0.0f, -1.0f);
  const auto open = FirstHit(eye + glm::vec3(0.0f, 0.0f, 0.3f), forward, nullptr, 0.0f);
  ASSERT_TRUE(open.has_value());
  EXPECT_TRUE(IsPupil(Mesh().indices[*open])) << "the pupil faces +Z at rest";
  for (float dx : {-0.006f, 0.0f, 0.006f}) {
    for (float dy : {-0.004f, 0.0f, 0.004f}) {
      const glm::vec3 origin = eye + glm::vec3(dx, dy, 0.3f);
      const auto closed = FirstHit(origin, forward, &blink, 1.0f);
      ASSERT_TRUE(closed.has_value());
      EXPECT_FALSE(RigidOn(Mesh().indices[*closed], BoneRole::kLeftEye))
          << "eyeball visible at dx " << dx << " dy " << dy;
    }
  }
}

TEST(DefaultCharacter, EyeLookMovesThePupilTheNamedWay) {
  auto pupil_mean = [](MorphChannel channel) {
    const MorphTarget& t = Target(channel);
    std::vector<size_t> pupil;
    for (size_t v : MovedVertices(t))
      if (IsPupil(v) && RigidOn(v, BoneRole::kLeftEye)) pupil.push_back(v);
    EXPECT_GT(pupil.size(), 10u) << MorphChannelName(channel);
    return MeanDelta(t, pupil);
  };
  EXPECT_GT(pupil_mean(MorphChannel::kEyeLookUpLeft).y, 0.003f);
  EXPECT_LT(pupil_mean(MorphChannel::kEyeLookDownLeft).y, -0.003f);
  EXPECT_LT(pupil_mean(MorphChannel::kEyeLookInLeft).x, -0.003f) << "in is towards the nose";
  EXPECT_GT(pupil_mean(MorphChannel::kEyeLookOutLeft).x, 0.003f);
  // The rotation keeps the eyeball on its sphere at full weight.
  const MorphTarget& up = Target(MorphChannel::kEyeLookUpLeft);
  const glm::vec3 eye = BonePosition(BoneRole::kLeftEye);
  for (size_t v = 0; v < Mesh().vertex_count(); ++v) {
    if (RigidOn(v, BoneRole::kLeftEye)) {
      ASSERT_NEAR(glm::length(Mesh().positions[v] + up.position_deltas[v] - eye), 0.0125f, 2e-4f);
    }
  }
}

TEST(DefaultCharacter, BrowAndMouthTargetsMoveTheNamedWay) {
  const MorphTarget& brow = Target(MorphChannel::kBrowDownLeft);
  EXPECT_LT(MeanDelta(brow, MovedVertices(brow)).y, -0.001f);
  const MorphTarget& inner = Target(MorphChannel::kBrowInnerUp);
  EXPECT_GT(MeanDelta(inner, MovedVertices(inner)).y, 0.001f);
  const MorphTarget& smile = Target(MorphChannel::kMouthSmileLeft);
  const glm::vec3 mean = MeanDelta(smile, MovedVertices(smile));
  EXPECT_GT(mean.y, 0.001f);
  EXPECT_GT(mean.x, 0.0005f) << "the left corner goes out, towards +X";
  const MorphTarget& frown = Target(MorphChannel::kMouthFrownRight);
  EXPECT_LT(MeanDelta(frown, MovedVertices(frown)).y, -0.001f);
  for (size_t v : MovedVertices(frown)) ASSERT_LT(Mesh().positions[v].x, 0.02f);
  const MorphTarget& pucker = Target(MorphChannel::kMouthPucker);
  EXPECT_GT(MeanDelta(pucker, MovedVertices(pucker)).z, 0.001f);
}

TEST(DefaultCharacter, JawOpenOpensTheMouth) {
  const MorphTarget& jaw = Target(MorphChannel::kJawOpen);
  const std::vector<size_t> moved = MovedVertices(jaw);
  EXPECT_LT(MeanDelta(jaw, moved).y, 0.0f);
  float largest_drop = 0.0f;
  for (size_t v : moved) largest_drop = std::max(largest_drop, -jaw.position_deltas[v].y);
  EXPECT_GT(largest_drop, 0.02f) << "the chin drops a couple of centimetres";
  // Looking at the mouth centre: lips at rest, the dark inside of the mouth when open.
  const glm::vec3 eye = BonePosition(BoneRole::kLeftEye);
  const glm::vec3 origin(0.0f, eye.y - 0.065f - 0.004f, 0.5f);
  const glm::vec3 forward(0.0f, 0.0f, -1.0f);
  const auto closed = FirstHit(origin, forward, nullptr, 0.0f);
  const auto open = FirstHit(origin, forward, &jaw, 1.0f);
  ASSERT_TRUE(closed.has_value() && open.has_value());
  const glm::vec4 lip = Mesh().colors[Mesh().indices[*closed]];
  const glm::vec4 inside = Mesh().colors[Mesh().indices[*open]];
  EXPECT_GT(lip.r, 0.3f) << "closed lips at rest";
  EXPECT_LT(inside.r + inside.g + inside.b, 0.3f) << "dark mouth inside when open";
}

TEST(DefaultCharacter, SkinWeightsAreNormalisedAndValid) {
  const MeshData& m = Mesh();
  ASSERT_EQ(m.joints.size(), m.vertex_count());
  ASSERT_EQ(m.weights.size(), m.vertex_count());
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    const glm::vec4 w = m.weights[v];
    ASSERT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-5f) << v;
    for (int k = 0; k < 4; ++k) {
      ASSERT_GE(w[k], 0.0f);
      if (w[k] > 0.0f) {
        ASSERT_LT(m.joints[v][k], Desc().bones.size());
      }
    }
  }
  // The front of the chest rides on the breastbone, the biceps on its helper.
  auto weight_on = [&](BoneRole role) {
    float total = 0.0f;
    for (size_t v = 0; v < m.vertex_count(); ++v)
      for (int k = 0; k < 4; ++k)
        if (m.joints[v][k] == BoneIndex(role)) total += m.weights[v][k];
    return total;
  };
  for (BoneRole role : {BoneRole::kBreastbone, BoneRole::kLeftBiceps, BoneRole::kRightBiceps,
                        BoneRole::kJaw, BoneRole::kLeftIndexDistal, BoneRole::kRightThumbDistal})
    EXPECT_GT(weight_on(role), 20.0f) << BoneRoleName(role);
  // Every vertex lies near a bone it follows: consistent bind pose.
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    const Bone& b = Desc().bones[m.joints[v][0]];
    const float dist = glm::length(m.positions[v] - BonePosition(*FindBoneRole(b.name)));
    ASSERT_LT(dist, 0.35f) << "vertex " << v << " on " << b.name;
  }
}

TEST(DefaultCharacter, NormalsAreUnitAndTrianglesWindOutward) {
  const MeshData& m = Mesh();
  ASSERT_EQ(m.normals.size(), m.vertex_count());
  for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
  ASSERT_EQ(m.indices.size() % 3, 0u);
  double volume = 0.0;
  size_t agree = 0;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const glm::vec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]],
                    c = m.positions[m.indices[i + 2]];
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    const glm::vec3 vn =
        m.normals[m.indices[i]] + m.normals[m.indices[i + 1]] + m.normals[m.indices[i + 2]];
    if (glm::dot(glm::cross(b - a, c - a), vn) > 0.0f) ++agree;
  }
  EXPECT_GT(volume, 0.01) << "closed parts enclose positive volume (outward winding)";
  EXPECT_GT(static_cast<double>(agree) / static_cast<double>(m.indices.size() / 3), 0.995)
      << "winding agrees with the normals";
  // Looking at the head from all around (from level with the shoulders up, so that
  // no ray starts inside the torso), a viewer sees only front faces.
  const glm::vec3 head_centre =
      (BonePosition(BoneRole::kLeftEye) + BonePosition(BoneRole::kRightEye)) * 0.5f -
      glm::vec3(0.0f, 0.0f, 0.085f);
  int rays = 0, front_facing = 0;
  for (int i = 0; i < 24; ++i) {
    for (int j = 3; j < 10; ++j) {
      const float az = 6.2831853f * static_cast<float>(i) / 24.0f;
      const float el = 3.1415927f * (static_cast<float>(j) / 10.0f - 0.5f);
      const glm::vec3 dir(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
      const auto hit = FirstHit(head_centre + 0.4f * dir, -dir, nullptr, 0.0f);
      if (!hit) continue;
      ++rays;
      const glm::vec3 a = m.positions[m.indices[*hit]], b = m.positions[m.indices[*hit + 1]],
                      c = m.positions[m.indices[*hit + 2]];
      if (glm::dot(glm::cross(b - a, c - a), dir) > 0.0f) ++front_facing;
    }
  }
  ASSERT_GT(rays, 150);
  EXPECT_EQ(front_facing, rays);
}

TEST(DefaultCharacter, IsDeterministic) {
  const RigDesc a = MakeDefaultCharacterDesc();
  const RigDesc b = MakeDefaultCharacterDesc();
  ASSERT_TRUE(a.mesh && b.mesh);
  EXPECT_EQ(a.mesh->positions, b.mesh->positions);
  EXPECT_EQ(a.mesh->normals, b.mesh->normals);
  EXPECT_EQ(a.mesh->colors, b.mesh->colors);
  EXPECT_EQ(a.mesh->indices, b.mesh->indices);
  EXPECT_EQ(a.mesh->joints, b.mesh->joints);
  EXPECT_EQ(a.mesh->weights, b.mesh->weights);
  ASSERT_EQ(a.mesh->targets.size(), b.mesh->targets.size());
  for (size_t i = 0; i < a.mesh->targets.size(); ++i) {
    EXPECT_EQ(a.mesh->targets[i].position_deltas, b.mesh->targets[i].position_deltas);
    EXPECT_EQ(a.mesh->targets[i].normal_deltas, b.mesh->targets[i].normal_deltas);
  }
  for (size_t i = 0; i < a.bones.size(); ++i)
    EXPECT_EQ(a.bones[i].rest.translation, b.bones[i].rest.translation);
}

}  // namespace
}  // namespace enliven::animation
