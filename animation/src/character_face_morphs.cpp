// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The 52 ARKit facial targets of the built-in character, as smooth displacement fields
// over the face geometry (character_face.cpp). Amplitudes are stylized, 6-12 mm at the
// centre of a field (about twice a real face's, as a game character's are): at 1 each
// emotion's prototype must read in a still at a few metres (docs/watch_it.md, "The eight
// stills"). A field's weight falls off with smoothstep from its centre, so no target moves
// a lone vertex.
#include <cmath>
#include <functional>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

#include "character_parts.h"

namespace enliven::animation::character {
namespace {

using DeltaFn = std::function<glm::vec3(const glm::vec3& p, const VertexTag& tag)>;

/// 1 at `centre`, falling smoothly to 0 at the ellipsoid of half-axes `radii` around it.
float Field(const glm::vec3& p, const glm::vec3& centre, const glm::vec3& radii) {
  return 1.0f - Smoothstep(0.0f, 1.0f, glm::length((p - centre) / radii));
}

glm::vec3 At(float x, float y) { return FaceSurface(x, y); }

bool IsSkin(const VertexTag& t) { return t.part == Part::kSkin; }
bool IsBrowOrSkin(const VertexTag& t) { return t.part == Part::kSkin || t.part == Part::kBrow; }
bool IsMouth(const VertexTag& t) { return t.part == Part::kSkin || t.part == Part::kLips; }
bool IsJawPart(const VertexTag& t) { return IsMouth(t) || t.part == Part::kTongue; }

std::vector<glm::vec3> Deltas(const CharacterGeometry& g, const DeltaFn& fn) {
  const std::vector<glm::vec3>& positions = g.mesh.positions();
  std::vector<glm::vec3> deltas(positions.size(), glm::vec3(0.0f));
  for (size_t v = 0; v < positions.size(); ++v) {
    const glm::vec3 d = fn(positions[v], g.tags[v]);
    // Exact zeros outside the region keep the targets sparse for the exporter.
    if (glm::length(d) > 1e-6f) deltas[v] = d;
  }
  return deltas;
}

/// Moves a lid vertex so that its lid's margin goes from its rest elevation to
/// `edge_deg`, rows in between following in proportion. The lid swells just enough
/// that the straight path of each vertex (a morph is linear) clears the eyeball.
glm::vec3 LidDelta(const VertexTag& t, float edge_deg) {
  const bool upper = t.part == Part::kUpperLid;
  const float az = t.param.x, s = t.param.y, radius = t.param.z;
  const float rest = LidRowDeg(upper, s, upper ? UpperLidEdgeDeg(az) : LowerLidEdgeDeg(az));
  const float moved = LidRowDeg(upper, s, edge_deg);
  const float half_sweep = 0.5f * glm::radians(std::fabs(moved - rest));
  const float swell = std::max(
      0.0f, 2.0f * (kEyeRadius + kLidClearance) / std::cos(half_sweep) - 2.0f * kLidRadius);
  return LidPoint(t.side, az, moved, radius + swell) - LidPoint(t.side, az, rest, radius);
}

/// Lid motion in degrees at the middle of the lid (less towards the corners).
struct LidMotion {
  float upper_deg = 0.0f;
  float lower_deg = 0.0f;
  bool close = false;  ///< Upper margin goes down past the (raised) lower margin.
};

glm::vec3 MoveLids(const VertexTag& t, float side, const LidMotion& m) {
  if (t.side != side) return glm::vec3(0.0f);
  const bool upper = t.part == Part::kUpperLid;
  if (!upper && t.part != Part::kLowerLid) return glm::vec3(0.0f);
  const float az = t.param.x;
  const float f = LidOpeningFactor(az);
  const float lower_edge = LowerLidEdgeDeg(az) + m.lower_deg * f;
  if (upper) {
    // Closing: 3 deg of overlap, the upper lid (larger radius) over the lower one.
    const float edge = m.close ? lower_edge - 3.0f : UpperLidEdgeDeg(az) + m.upper_deg * f;
    return LidDelta(t, edge);
  }
  return LidDelta(t, lower_edge);
}

glm::vec3 RotateEye(const glm::vec3& p, const VertexTag& t, float side, const glm::vec3& axis,
                    float degrees) {
  if (t.part != Part::kEyeball || t.side != side) return glm::vec3(0.0f);
  const glm::vec3 c = EyeCentre(side);
  return glm::angleAxis(glm::radians(degrees), axis) * (p - c) + c - p;
}

glm::vec3 JawOpenDelta(const glm::vec3& p, const VertexTag& t) {
  if (!IsJawPart(t) || t.jaw <= 0.0f) return glm::vec3(0.0f);
  // Positive rotation about +X swings the chin down and back.
  const glm::quat q = glm::angleAxis(glm::radians(kJawOpenDeg), glm::vec3(1.0f, 0.0f, 0.0f));
  return t.jaw * (q * (p - JawHinge()) + JawHinge() - p);
}

/// Side mask of the mouth: 1 on side `side` (+1 left), fading across the middle.
float MouthSide(const glm::vec3& p, float side) { return Smoothstep(-0.008f, 0.01f, side * p.x); }

std::vector<glm::vec3> Make(const CharacterGeometry& g, MorphChannel ch) {
  using C = MorphChannel;
  const glm::vec3 x_axis(1.0f, 0.0f, 0.0f), y_axis(0.0f, 1.0f, 0.0f);
  const glm::vec3 mouth = At(0.0f, kMouthY);
  auto lids = [&](float s, LidMotion m) {
    return Deltas(g, [=](const glm::vec3&, const VertexTag& t) { return MoveLids(t, s, m); });
  };
  auto eye = [&](float s, const glm::vec3& axis, float deg, LidMotion m) {
    return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
      return RotateEye(p, t, s, axis, deg) + MoveLids(t, s, m);
    });
  };
  // A displacement field over the parts `mask` accepts.
  auto field = [&](bool (*mask)(const VertexTag&), glm::vec3 centre, glm::vec3 radii,
                   glm::vec3 offset) {
    return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
      return mask(t) ? Field(p, centre, radii) * offset : glm::vec3(0.0f);
    });
  };
  const float side = [ch] {
    // Every Left/Right pair is consecutive in the enum with Left first.
    const std::string_view name = MorphChannelName(ch);
    return name.ends_with("Right") ? -1.0f : 1.0f;
  }();
  const float s = side;
  // Anchors on the skin, found once per target (FaceSurface iterates).
  const glm::vec3 corner = At(s * kMouthHalfWidth, kMouthY);

  switch (ch) {
    case C::kEyeBlinkLeft:
    case C::kEyeBlinkRight:
      return lids(s, {0.0f, 10.0f, true});
    case C::kEyeWideLeft:
    case C::kEyeWideRight:
      return lids(s, {14.0f, -3.0f, false});
    case C::kEyeSquintLeft:
    case C::kEyeSquintRight: {
      const glm::vec3 under_eye = At(s * 0.034f, 1.630f);
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        const glm::vec3 cheek =
            IsSkin(t) ? Field(p, under_eye, {0.02f, 0.01f, 0.02f}) * glm::vec3(0.0f, 0.003f, 0.0f)
                      : glm::vec3(0.0f);
        return MoveLids(t, s, {-2.0f, 14.0f, false}) + cheek;
      });
    }
    case C::kEyeLookUpLeft:
    case C::kEyeLookUpRight:
      // The lids follow the gaze a little, as they do in life.
      return eye(s, x_axis, -kEyeLookDeg, {6.0f, 4.0f, false});
    case C::kEyeLookDownLeft:
    case C::kEyeLookDownRight:
      return eye(s, x_axis, kEyeLookDeg, {-14.0f, -4.0f, false});
    case C::kEyeLookInLeft:
    case C::kEyeLookInRight:
      // In is towards the nose: -X for the left eye. Rotation about +Y turns +Z to +X.
      return eye(s, y_axis, -s * kEyeLookDeg, {});
    case C::kEyeLookOutLeft:
    case C::kEyeLookOutRight:
      return eye(s, y_axis, s * kEyeLookDeg, {});
    case C::kBrowDownLeft:
    case C::kBrowDownRight:
    {
      // The whole brow lowers, its inner end most and drawn in (the frown's V).
      const glm::vec3 brow = At(s * 0.028f, 1.681f), inner = At(s * 0.012f, 1.679f);
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsBrowOrSkin(t)) return glm::vec3(0.0f);
        return Field(p, brow, {0.032f, 0.02f, 0.03f}) * glm::vec3(-s * 0.004f, -0.009f, 0.0015f) +
               Field(p, inner, {0.016f, 0.016f, 0.03f}) * glm::vec3(-s * 0.003f, -0.006f, 0.001f);
      });
    }
    case C::kBrowInnerUp: {
      const glm::vec3 left = At(0.016f, 1.679f), right = At(-0.016f, 1.679f);
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsBrowOrSkin(t)) return glm::vec3(0.0f);
        const glm::vec3 radii(0.018f, 0.022f, 0.03f);
        const float w = Field(p, left, radii) + Field(p, right, radii);
        return std::min(w, 1.0f) * glm::vec3(0.0f, 0.009f, 0.0005f);
      });
    }
    case C::kBrowOuterUpLeft:
    case C::kBrowOuterUpRight:
      return field(IsBrowOrSkin, At(s * 0.05f, 1.677f), {0.02f, 0.022f, 0.03f},
                   {0.0f, 0.008f, 0.0f});
    case C::kCheekSquintLeft:
    case C::kCheekSquintRight: {
      const glm::vec3 cheek_centre = At(s * 0.042f, 1.615f);
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        const glm::vec3 cheek = IsSkin(t) ? Field(p, cheek_centre, {0.026f, 0.02f, 0.03f}) *
                                                glm::vec3(0.0f, 0.006f, 0.0025f)
                                          : glm::vec3(0.0f);
        return cheek + MoveLids(t, s, {0.0f, 8.0f, false});
      });
    }
    case C::kCheekPuff: {
      const glm::vec3 centres[2] = {At(0.042f, 1.595f), At(-0.042f, 1.595f)};
      const glm::vec3 normals[2] = {FaceNormal(0.042f, 1.595f), FaceNormal(-0.042f, 1.595f)};
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        glm::vec3 d(0.0f);
        if (!IsSkin(t)) return d;
        for (int k = 0; k < 2; ++k)
          d += Field(p, centres[k], {0.026f, 0.024f, 0.035f}) * 0.005f * normals[k];
        return d;
      });
    }
    case C::kNoseSneerLeft:
    case C::kNoseSneerRight: {
      const glm::vec3 nostril = At(s * 0.011f, 1.609f);
      const glm::vec3 lip = At(s * 0.012f, kMouthY + 0.008f);
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        // The wing of the nose and the upper lip beside it rise, and the side of the nose
        // creases in (a shadow along it).
        const glm::vec3 crease = At(s * 0.013f, 1.625f);
        return Field(p, nostril, {0.014f, 0.018f, 0.02f}) * glm::vec3(s * 0.0015f, 0.008f, 0.0015f) +
               Field(p, lip, {0.016f, 0.01f, 0.02f}) * glm::vec3(0.0f, 0.005f, 0.001f) +
               Field(p, crease, {0.008f, 0.014f, 0.02f}) * glm::vec3(-s * 0.002f, 0.002f, -0.003f);
      });
    }
    case C::kMouthSmileLeft:
    case C::kMouthSmileRight: {
      const glm::vec3 cheek = At(s * 0.042f, 1.612f);
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        return Field(p, corner, {0.026f, 0.022f, 0.03f}) * glm::vec3(s * 0.007f, 0.01f, -0.003f) +
               Field(p, cheek, {0.024f, 0.018f, 0.03f}) * glm::vec3(0.0f, 0.003f, 0.002f);
      });
    }
    case C::kMouthFrownLeft:
    case C::kMouthFrownRight:
      return field(IsMouth, corner, {0.022f, 0.022f, 0.03f}, {s * 0.002f, -0.009f, 0.0f});
    case C::kMouthPressLeft:
    case C::kMouthPressRight:
      // Lips squeezed towards the mouth line and flattened back.
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        const float w =
            MouthSide(p, s) *
            (t.part == Part::kLips ? 1.0f : 0.7f * Field(p, mouth, {0.03f, 0.012f, 0.03f}));
        return w * glm::vec3(0.0f, 0.45f * (kMouthY - p.y), -0.0015f);
      });
    case C::kMouthStretchLeft:
    case C::kMouthStretchRight:
      return field(IsMouth, corner, {0.024f, 0.024f, 0.03f}, {s * 0.007f, -0.005f, -0.002f});
    case C::kMouthUpperUpLeft:
    case C::kMouthUpperUpRight: {
      const glm::vec3 lip = At(s * 0.011f, kMouthY + 0.004f);
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        return t.upper * Field(p, lip, {0.018f, 0.016f, 0.03f}) * glm::vec3(0.0f, 0.0065f, 0.001f);
      });
    }
    case C::kMouthLowerDownLeft:
    case C::kMouthLowerDownRight: {
      const glm::vec3 lip = At(s * 0.011f, kMouthY - 0.005f);
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        return (1.0f - t.upper) * Field(p, lip, {0.016f, 0.018f, 0.03f}) *
               glm::vec3(0.0f, -0.0065f, 0.001f);
      });
    }
    case C::kMouthDimpleLeft:
    case C::kMouthDimpleRight:
      return field(IsMouth, corner, {0.014f, 0.014f, 0.02f}, {s * 0.004f, 0.001f, -0.004f});
    case C::kMouthLeft:
    case C::kMouthRight:
      return field(IsMouth, mouth, {0.042f, 0.026f, 0.035f}, {s * 0.006f, 0.0f, 0.0f});
    case C::kMouthClose:
      // Lips together whatever the jaw does: authored, as ARKit's is, to cancel jawOpen
      // at the lips, so on its own it pushes the lower lip up into the upper.
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        const float w = Field(p, mouth, {0.035f, 0.016f, 0.03f});
        return w * (-0.9f * JawOpenDelta(p, t) + t.upper * glm::vec3(0.0f, -0.0015f, 0.0f));
      });
    case C::kMouthFunnel:
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        const float up = 2.0f * t.upper - 1.0f;
        return Field(p, mouth, {0.05f, 0.02f, 0.03f}) *
               glm::vec3(-0.2f * p.x, 0.0025f * up, 0.004f);
      });
    case C::kMouthPucker:
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        const float up = 2.0f * t.upper - 1.0f;
        return Field(p, mouth, {0.05f, 0.02f, 0.03f}) *
               glm::vec3(-0.35f * p.x, -0.0006f * up, 0.006f);
      });
    case C::kMouthRollUpper:
    case C::kMouthRollLower: {
      // The lip turns in over the teeth: back and towards the mouth line.
      const bool upper_lip = ch == C::kMouthRollUpper;
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        const float mask = upper_lip ? t.upper : 1.0f - t.upper;
        const float w =
            t.part == Part::kLips ? 1.0f : 0.4f * Field(p, mouth, {0.03f, 0.012f, 0.03f});
        return mask * w * glm::vec3(0.0f, upper_lip ? -0.0015f : 0.0015f, -0.0025f);
      });
    }
    case C::kMouthShrugUpper:
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        return t.upper * Field(p, mouth, {0.03f, 0.02f, 0.03f}) * glm::vec3(0.0f, 0.0025f, 0.001f);
      });
    case C::kMouthShrugLower: {
      const glm::vec3 chin = At(0.0f, 1.552f);
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (!IsMouth(t)) return glm::vec3(0.0f);
        const float w = std::min(
            1.0f, Field(p, mouth, {0.03f, 0.02f, 0.03f}) + Field(p, chin, {0.025f, 0.02f, 0.03f}));
        return (1.0f - t.upper) * w * glm::vec3(0.0f, 0.0025f, 0.0015f);
      });
    }
    case C::kJawOpen:
      return Deltas(g, JawOpenDelta);
    case C::kJawForward:
      return Deltas(g, [](const glm::vec3&, const VertexTag& t) {
        return IsJawPart(t) ? t.jaw * glm::vec3(0.0f, 0.0f, 0.005f) : glm::vec3(0.0f);
      });
    case C::kJawLeft:
    case C::kJawRight:
      return Deltas(g, [=](const glm::vec3&, const VertexTag& t) {
        return IsJawPart(t) ? t.jaw * glm::vec3(s * 0.006f, 0.0f, 0.0f) : glm::vec3(0.0f);
      });
    case C::kTongueOut:
      return Deltas(g, [=](const glm::vec3& p, const VertexTag& t) {
        if (t.part == Part::kTongue) return glm::vec3(0.0f, -0.003f, 0.04f);
        if (!IsMouth(t)) return glm::vec3(0.0f);
        // The lower lip makes way for the tongue.
        return (1.0f - t.upper) * Field(p, mouth, {0.03f, 0.015f, 0.03f}) *
               glm::vec3(0.0f, -0.0015f, 0.001f);
      });
    case C::kCount:
      break;
  }
  return std::vector<glm::vec3>(g.mesh.vertex_count(), glm::vec3(0.0f));
}

}  // namespace

std::vector<std::vector<glm::vec3>> MakeFaceMorphs(const CharacterGeometry& g) {
  std::vector<std::vector<glm::vec3>> targets;
  targets.reserve(kMorphChannelCount);
  for (int i = 0; i < kMorphChannelCount; ++i)
    targets.push_back(Make(g, static_cast<MorphChannel>(i)));
  return targets;
}

}  // namespace enliven::animation::character
