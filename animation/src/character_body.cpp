// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Body parts of the built-in character: neck, torso, shoulders, arms, hands, fingers.
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "character_parts.h"

namespace enliven::animation::character {
namespace {

const glm::vec4 kTrousersColor{0.035f, 0.035f, 0.045f, 1.0f};

struct Capsule {
  glm::vec3 start, end;
  float start_x, start_z, end_x, end_z;  // Radii; z is along `hint`.
  glm::vec3 hint{0.0f, 0.0f, 1.0f};
  float squareness = 1.0f;
  int segments = 20;
  int cap_rings = 5;
  int body_rings = 10;
};

// Adds a capsule and returns its range; `t` of a vertex is then its distance along the
// segment as a fraction of the length (0 at start, 1 at end, beyond inside the caps).
VertexRange AddCapsule(CharacterGeometry& g, const Capsule& c) {
  const glm::vec3 axis = c.end - c.start;
  const std::vector<ProfileRing> rings = CapsuleProfile(
      glm::length(axis), c.start_x, c.start_z, c.end_x, c.end_z, c.cap_rings, c.body_rings);
  const VertexRange range =
      g.mesh.AddLathe(FrameAlong(c.start, axis, c.hint), rings, c.segments, c.squareness);
  g.Resize();
  return range;
}

float AlongFraction(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  return glm::dot(p - a, ab) / glm::dot(ab, ab);
}

void Colour(CharacterGeometry& g, const VertexRange& range, const glm::vec4& color) {
  for (uint32_t v = range.first; v < range.end; ++v) g.colors[v] = color;
}

void AddNeck(CharacterGeometry& g) {
  const Capsule neck{
      {0.0f, 1.43f, -0.008f}, {0.0f, 1.60f, -0.008f}, 0.047f, 0.044f, 0.047f, 0.044f};
  const VertexRange range = AddCapsule(g, neck);
  Colour(g, range, kSkinColor);
  for (uint32_t v = range.first; v < range.end; ++v) {
    const float y = g.mesh.positions()[v].y;
    const float chest = Smoothstep(1.49f, 1.45f, y);
    const float head = Smoothstep(1.53f, 1.57f, y);
    g.SetSkin(v, {{BoneRole::kChest, chest},
                  {BoneRole::kHead, head},
                  {BoneRole::kNeck, std::max(0.0f, 1.0f - chest - head)}});
  }
}

void AddTorso(CharacterGeometry& g) {
  // Keys (height, half width, half depth) of a stylized male torso, hips to shoulders.
  static constexpr std::array<ProfileRing, 12> kKeys = {{{0.900f, 0.0f, 0.0f},
                                                         {0.905f, 0.090f, 0.065f},
                                                         {0.930f, 0.145f, 0.095f},
                                                         {0.980f, 0.155f, 0.100f},
                                                         {1.050f, 0.143f, 0.093f},
                                                         {1.150f, 0.150f, 0.100f},
                                                         {1.250f, 0.165f, 0.110f},
                                                         {1.340f, 0.172f, 0.110f},
                                                         {1.410f, 0.168f, 0.098f},
                                                         {1.465f, 0.135f, 0.080f},
                                                         {1.495f, 0.075f, 0.055f},
                                                         {1.505f, 0.0f, 0.0f}}};
  const std::vector<ProfileRing> rings = SmoothProfile(kKeys, 44);
  const VertexRange range = g.mesh.AddLathe(Frame{}, rings, 56, 0.85f);
  g.Resize();
  for (uint32_t v = range.first; v < range.end; ++v) {
    const glm::vec3 p = g.mesh.positions()[v];
    const float ax = std::fabs(p.x);
    g.colors[v] = glm::mix(kShirtColor, kTrousersColor, Smoothstep(1.0f, 0.98f, p.y));
    const float hips = Smoothstep(1.07f, 0.97f, p.y);
    const float chest = Smoothstep(1.13f, 1.25f, p.y);
    const float spine = std::max(0.0f, 1.0f - hips - chest);
    // The breastbone helper carries the front of the ribcage (breathing, chest puff).
    const float front = Smoothstep(0.055f, 0.095f, p.z) * Smoothstep(1.19f, 1.26f, p.y) *
                        Smoothstep(1.44f, 1.37f, p.y) * Smoothstep(0.12f, 0.06f, ax);
    const float shoulder = Smoothstep(0.10f, 0.16f, ax) * Smoothstep(1.33f, 1.43f, p.y);
    const float neck = 0.6f * Smoothstep(1.47f, 1.50f, p.y) * Smoothstep(0.09f, 0.05f, ax);
    const float breastbone = chest * 0.9f * front;
    const float shoulders = chest * 0.7f * shoulder * (1.0f - front);
    const float necks = chest * neck;
    g.SetSkin(v, {{BoneRole::kHips, hips},
                  {BoneRole::kSpine, spine},
                  {BoneRole::kChest, std::max(0.0f, chest - breastbone - shoulders - necks)},
                  {BoneRole::kBreastbone, breastbone},
                  {p.x > 0.0f ? BoneRole::kLeftShoulder : BoneRole::kRightShoulder, shoulders},
                  {BoneRole::kNeck, necks}});
  }
}

struct ArmRoles {
  BoneRole shoulder, upper, biceps, lower, hand;
  std::array<std::array<BoneRole, 3>, 3> fingers;  // Thumb, index, middle; base to tip.
};

ArmRoles Roles(float side) {
  using R = BoneRole;
  if (side > 0.0f)
    return {R::kLeftShoulder,
            R::kLeftUpperArm,
            R::kLeftBiceps,
            R::kLeftLowerArm,
            R::kLeftHand,
            {{{R::kLeftThumbMetacarpal, R::kLeftThumbProximal, R::kLeftThumbDistal},
              {R::kLeftIndexProximal, R::kLeftIndexIntermediate, R::kLeftIndexDistal},
              {R::kLeftMiddleProximal, R::kLeftMiddleIntermediate, R::kLeftMiddleDistal}}}};
  return {R::kRightShoulder,
          R::kRightUpperArm,
          R::kRightBiceps,
          R::kRightLowerArm,
          R::kRightHand,
          {{{R::kRightThumbMetacarpal, R::kRightThumbProximal, R::kRightThumbDistal},
            {R::kRightIndexProximal, R::kRightIndexIntermediate, R::kRightIndexDistal},
            {R::kRightMiddleProximal, R::kRightMiddleIntermediate, R::kRightMiddleDistal}}}};
}

void AddArm(CharacterGeometry& g, const SkeletonLayout& sk, float side) {
  const ArmRoles roles = Roles(side);
  auto at = [&](BoneRole r) { return sk.position[Index(r)]; };
  const glm::vec3 shoulder = at(roles.shoulder), upper = at(roles.upper);
  const glm::vec3 lower = at(roles.lower), hand = at(roles.hand);
  const glm::vec3 front(0.0f, 0.0f, 1.0f);

  // Shoulder: the deltoid mass, mostly inside the torso.
  VertexRange range = AddCapsule(g, {shoulder, upper, 0.045f, 0.05f, 0.047f, 0.047f});
  Colour(g, range, kShirtColor);
  for (uint32_t v = range.first; v < range.end; ++v) {
    const float t = AlongFraction(g.mesh.positions()[v], shoulder, upper);
    const float chest = 0.5f * (1.0f - Smoothstep(0.0f, 0.35f, t));
    const float arm = 0.5f * Smoothstep(0.6f, 1.1f, t);
    g.SetSkin(
        v, {{BoneRole::kChest, chest}, {roles.upper, arm}, {roles.shoulder, 1.0f - chest - arm}});
  }

  // Upper arm, its front (the biceps) on the helper bone.
  range = AddCapsule(g, {upper, lower, 0.045f, 0.045f, 0.036f, 0.036f});
  Colour(g, range, kShirtColor);
  for (uint32_t v = range.first; v < range.end; ++v) {
    const glm::vec3 p = g.mesh.positions()[v];
    const float t = AlongFraction(p, upper, lower);
    const glm::vec3 radial = p - (upper + (lower - upper) * t);
    const float facing = glm::dot(glm::normalize(radial), front);
    const float biceps = 0.75f * Smoothstep(0.3f, 0.8f, facing) * Smoothstep(0.2f, 0.4f, t) *
                         (1.0f - Smoothstep(0.65f, 0.85f, t));
    const float parent = 0.5f * (1.0f - Smoothstep(-0.1f, 0.15f, t));
    const float elbow = 0.5f * Smoothstep(0.85f, 1.1f, t);
    g.SetSkin(v, {{roles.shoulder, parent},
                  {roles.lower, elbow},
                  {roles.biceps, biceps},
                  {roles.upper, std::max(0.0f, 1.0f - parent - elbow - biceps)}});
  }

  // Forearm (sleeve).
  range = AddCapsule(g, {lower, hand, 0.036f, 0.036f, 0.027f, 0.027f});
  Colour(g, range, kShirtColor);
  for (uint32_t v = range.first; v < range.end; ++v) {
    const float t = AlongFraction(g.mesh.positions()[v], lower, hand);
    const float elbow = 0.5f * (1.0f - Smoothstep(-0.1f, 0.15f, t));
    const float wrist = 0.5f * Smoothstep(0.85f, 1.1f, t);
    g.SetSkin(v, {{roles.upper, elbow}, {roles.hand, wrist}, {roles.lower, 1.0f - elbow - wrist}});
  }

  // Palm: a rounded box, flat across the palm normal.
  const glm::vec3 along = glm::normalize(hand - lower);
  const glm::vec3 palm = side * glm::cross(along, front);
  const glm::vec3 knuckles = hand + along * 0.075f;
  Capsule box{hand, knuckles, 0.032f, 0.014f, 0.03f, 0.013f, palm, 0.5f, 24, 4, 6};
  range = AddCapsule(g, box);
  Colour(g, range, kSkinColor);
  for (uint32_t v = range.first; v < range.end; ++v) {
    const float t = AlongFraction(g.mesh.positions()[v], hand, knuckles);
    const float wrist = 0.4f * (1.0f - Smoothstep(-0.02f, 0.3f, t));
    g.SetSkin(v, {{roles.lower, wrist}, {roles.hand, 1.0f - wrist}});
  }

  // Fingers: one small capsule per segment, rigid on its joint.
  static constexpr std::array<float, 3> kRadius = {0.0095f, 0.0085f, 0.0088f};
  static constexpr std::array<float, 3> kTipLength = {0.025f, 0.02f, 0.021f};
  for (size_t f = 0; f < 3; ++f) {
    const auto& chain = roles.fingers[f];
    for (size_t k = 0; k < 3; ++k) {
      const glm::vec3 a = at(chain[k]);
      const glm::vec3 b =
          k < 2 ? at(chain[k + 1]) : a + glm::normalize(a - at(chain[k - 1])) * kTipLength[f];
      const float r0 = kRadius[f] * (1.0f - 0.08f * static_cast<float>(k));
      const float r1 = r0 * 0.92f;
      range = AddCapsule(g, {a, b, r0, r0, r1, r1, palm, 1.0f, 12, 3, 2});
      Colour(g, range, kSkinColor);
      for (uint32_t v = range.first; v < range.end; ++v) g.SetSkin(v, {{chain[k], 1.0f}});
    }
  }
}

}  // namespace

void AddBody(CharacterGeometry& g, const SkeletonLayout& skeleton) {
  AddNeck(g);
  AddTorso(g);
  AddArm(g, skeleton, 1.0f);
  AddArm(g, skeleton, -1.0f);
}

}  // namespace enliven::animation::character
