// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Shared pieces of the built-in character (default_character.cpp): its proportions, the
// head surface, the eyelid shape, and the per-vertex data the parts leave for skinning
// and for the facial morph targets. Model space, metres, +Y up, the character faces +Z
// and its left is +X.

#include <array>
#include <cstdint>
#include <glm/gtc/type_precision.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <initializer_list>
#include <vector>

#include "character_mesh_builder.h"
#include "enliven/animation/channels.h"
#include "enliven/animation/mesh.h"

namespace enliven::animation::character {

// Proportions: hips at 1 m and a 0.22 m head topping out near 1.76 m, a stylized adult.
inline constexpr float kHeadCentreY = 1.645f;
inline constexpr float kHeadRadiusX = 0.078f;      ///< Half width at the temples.
inline constexpr float kHeadRadiusY = 0.112f;      ///< Half height, chin to crown.
inline constexpr float kHeadRadiusFront = 0.098f;  ///< Centre to forehead.
inline constexpr float kHeadRadiusBack = 0.104f;   ///< Centre to the back of the skull.

inline constexpr float kEyeX = 0.033f;  ///< Half the distance between the pupils.
inline constexpr float kEyeY = 1.650f;
inline constexpr float kEyeDepth = 0.0065f;      ///< Eye centre behind the skin surface.
inline constexpr float kEyeRadius = 0.0125f;     ///< Adult eyeball, ~24-25 mm across.
inline constexpr float kLidRadius = 0.014f;      ///< Lid shell, 1.5 mm outside the eye.
inline constexpr float kLidRimRadius = 0.0129f;  ///< Inner face of the lid margin.
inline constexpr float kLidClearance = 0.0005f;  ///< Closest a moving lid gets to the eye.
inline constexpr float kLidTopDeg = 78.0f;       ///< Where the lid shells end, deep in the head.

inline constexpr float kMouthY = 1.585f;
inline constexpr float kMouthHalfWidth = 0.022f;
inline constexpr float kUpperLipHalf = 0.0035f;  ///< Upper lip centre above the mouth line.
inline constexpr float kLowerLipHalf = 0.0045f;  ///< Lower lip centre below it.

inline constexpr float kJawHingeY = 1.612f;  ///< Temporomandibular joint, in front of the ear.
inline constexpr float kJawHingeZ = -0.005f;
inline constexpr float kJawOpenDeg = 18.0f;  ///< Mouth opening of the jawOpen target.
inline constexpr float kEyeLookDeg = 28.0f;  ///< Gaze swing of the eyeLook targets.

glm::vec3 HeadCentre();
glm::vec3 JawHinge();
/// Centre of the left (side +1, +X) or right (side -1) eyeball.
glm::vec3 EyeCentre(float side);

/// The head surface along unit `direction` from HeadCentre(): a superellipsoid (boxier
/// in front) with radial bumps for nose, brows, cheeks, muzzle, chin and eye sockets.
glm::vec3 HeadPoint(const glm::vec3& direction);
/// The point of the front of the head with the given model-space x and y.
glm::vec3 FaceSurface(float x, float y);
/// Outward unit normal of the front of the head at FaceSurface(x, y).
glm::vec3 FaceNormal(float x, float y);

/// Eyelid margin elevations in degrees above the eye centre, by azimuth (degrees from
/// +Z, positive towards the character's outside). The margins curve down (upper) and
/// up (lower) towards the corners, where they meet: an almond-shaped opening.
float UpperLidEdgeDeg(float azimuth_deg);
float LowerLidEdgeDeg(float azimuth_deg);
/// 1 at the middle of the lid, 0 at the corners: how much of a lid motion applies there.
float LidOpeningFactor(float azimuth_deg);
/// Point on a lid: `azimuth_deg` towards the outside for eye `side`, `elevation_deg`.
glm::vec3 LidPoint(float side, float azimuth_deg, float elevation_deg, float radius);
/// Elevation of lid row `s` (0 at the buried end, 1 at the margin) when the margin is at
/// `edge_deg`.
float LidRowDeg(bool upper, float s, float edge_deg);

enum class Part : uint8_t {
  kSkin,  ///< Head surface.
  kEyeball,
  kUpperLid,
  kLowerLid,
  kBrow,
  kLips,
  kTongue,
  kEar,
  kBody,  ///< Neck, torso, arms, hands.
};

/// What the facial targets need to know of a vertex besides its position.
struct VertexTag {
  Part part = Part::kBody;
  float side = 0.0f;      ///< Eye or brow: +1 left, -1 right. 0 otherwise.
  glm::vec3 param{0.0f};  ///< Lids: azimuth_deg, row s, radius. Lips: ring angle t.
  float jaw = 0.0f;       ///< How much of the lower face (jaw) this vertex follows.
  float upper = 0.0f;     ///< Mouth region: 1 above the mouth line, 0 below.
};

struct Influence {
  BoneRole bone;
  float weight;
};

/// The character as it is assembled: geometry plus per-vertex colour, skin and tag.
struct CharacterGeometry {
  MeshBuilder mesh;
  std::vector<glm::vec4> colors;
  std::vector<glm::u16vec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<VertexTag> tags;

  /// Sets the skin of vertex `v` from up to any number of influences: merges repeated
  /// bones, keeps the four largest, normalises to a sum of 1.
  void SetSkin(uint32_t v, std::initializer_list<Influence> influences);
  /// Grows the per-vertex arrays to the mesh's vertex count with defaults.
  void Resize();
};

/// Model-space rest positions of the skeleton, indexed by BoneRole.
struct SkeletonLayout {
  std::array<glm::vec3, kBoneRoleCount> position{};
  std::array<int32_t, kBoneRoleCount> parent{};
};
SkeletonLayout MakeSkeletonLayout();

inline size_t Index(BoneRole role) { return static_cast<size_t>(role); }

/// Face parts: head, eyes, lids, brows, lips, tongue, ears.
void AddFace(CharacterGeometry& g);
/// Neck, torso, shoulders, arms, hands and fingers.
void AddBody(CharacterGeometry& g, const SkeletonLayout& skeleton);
/// One position-delta array per MorphChannel, in enum order.
std::vector<std::vector<glm::vec3>> MakeFaceMorphs(const CharacterGeometry& g);

// Linear-space vertex colours.
inline const glm::vec4 kSkinColor{0.80f, 0.50f, 0.36f, 1.0f};
inline const glm::vec4 kHairColor{0.07f, 0.035f, 0.015f, 1.0f};
inline const glm::vec4 kShirtColor{0.06f, 0.20f, 0.42f, 1.0f};

}  // namespace enliven::animation::character
