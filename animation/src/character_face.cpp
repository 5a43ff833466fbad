// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Face parts of the built-in character: head, eyes, lids, brows, lips, tongue, ears.
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <numbers>

#include "character_parts.h"

namespace enliven::animation::character {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Resolution. The head grid is denser in front (see AddHead) so that the eyes, brows
// and mouth have ~2 mm between vertices for the facial targets.
constexpr int kHeadColumns = 128;
constexpr int kHeadRows = 100;
constexpr int kEyeSegments = 36;
constexpr int kLidColumns = 28;
constexpr int kLidShellRows = 12;
constexpr float kLidHalfSpanDeg = 100.0f;  // Wraps past the corners into the head.
constexpr int kBrowRows = 22;
constexpr int kLipColumns = 72;
constexpr int kLipRows = 12;

const glm::vec4 kScleraColor{0.85f, 0.84f, 0.80f, 1.0f};
const glm::vec4 kIrisColor{0.20f, 0.09f, 0.03f, 1.0f};
const glm::vec4 kIrisRimColor{0.07f, 0.03f, 0.01f, 1.0f};
const glm::vec4 kPupilColor{0.005f, 0.005f, 0.005f, 1.0f};
const glm::vec4 kLashColor{0.04f, 0.025f, 0.015f, 1.0f};
const glm::vec4 kBrowColor{0.06f, 0.03f, 0.015f, 1.0f};
const glm::vec4 kLipColor{0.50f, 0.12f, 0.11f, 1.0f};
const glm::vec4 kMouthColor{0.10f, 0.015f, 0.015f, 1.0f};
const glm::vec4 kTongueColor{0.55f, 0.14f, 0.14f, 1.0f};

// Superellipse cross-sections for the flat parts (brows).
float SignedPow(float v, float p) { return std::copysign(std::pow(std::fabs(v), p), v); }

// Share of the lower face that follows the jaw: below the line from the mouth to the
// hinge, sharp at the lips (so they part cleanly) and soft towards the cheeks.
float SkinJawWeight(const glm::vec3& p) {
  const float h = 0.0015f + 0.25f * std::max(0.0f, std::fabs(p.x) - 0.018f);
  const float line = kJawHingeY + (kMouthY - kJawHingeY) * Smoothstep(0.0f, 0.07f, p.z);
  return Smoothstep(line + h, line - h, p.y) * Smoothstep(-0.02f, 0.025f, p.z);
}

void AddHead(CharacterGeometry& g) {
  GridShape shape;
  shape.columns = kHeadColumns;
  shape.rows = kHeadRows;
  shape.pole_first = shape.pole_last = true;
  const VertexRange range = g.mesh.AddGrid(shape, [](int c, int r) {
    // Warped angles put ~half the spacing at the front (azimuth 0) and between the
    // brows and the chin: d(phi)/dt = 1 - 0.45 cos t, d(theta)/ds = 1 - k cos 2(s - s0),
    // with the polar angle still running from 0 (crown) to pi.
    constexpr float kK = 0.5f, kS0 = 0.5f * kPi + 0.3f;
    const float t = 2.0f * kPi * static_cast<float>(c) / kHeadColumns - kPi;
    const float phi = t - 0.45f * std::sin(t);
    const float s = kPi * static_cast<float>(r) / kHeadRows;
    const float theta = s - 0.5f * kK * (std::sin(2.0f * (s - kS0)) + std::sin(2.0f * kS0));
    return HeadPoint(
        {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)});
  });
  g.Resize();
  const glm::vec3 centre = HeadCentre();
  for (uint32_t v = range.first; v < range.end; ++v) {
    const glm::vec3 p = g.mesh.positions()[v];
    const glm::vec3 d = glm::normalize(p - centre);
    // Hairline: high on the forehead, down to the ears at the sides and the nape behind.
    const float hair_y = 1.60f + 0.112f * Smoothstep(-0.3f, 0.75f, d.z);
    const float hair = Smoothstep(hair_y - 0.003f, hair_y + 0.003f, p.y);
    // The skin inside the lip ring is the mouth's inside: seen when the lips part.
    // Tall enough that the rows either side of the mouth line are dark: the triangles
    // the jaw stretches open between them then read as an open mouth.
    const float mx = p.x / 0.024f, my = (p.y - kMouthY) / 0.0055f;
    const float mouth = (1.0f - Smoothstep(0.8f, 1.0f, std::sqrt(mx * mx + my * my))) *
                        Smoothstep(0.04f, 0.06f, p.z - centre.z);
    g.colors[v] = glm::mix(glm::mix(kSkinColor, kHairColor, hair), kMouthColor, mouth);
    const float jaw = SkinJawWeight(p);
    const float neck = 0.5f * Smoothstep(1.575f, 1.535f, p.y) * (1.0f - jaw);
    g.SetSkin(
        v, {{BoneRole::kHead, 1.0f - jaw - neck}, {BoneRole::kJaw, jaw}, {BoneRole::kNeck, neck}});
    VertexTag& tag = g.tags[v];
    tag.part = Part::kSkin;
    tag.jaw = jaw;
    tag.upper = Smoothstep(kMouthY - 0.0012f, kMouthY + 0.0012f, p.y);
  }
}

void AddEyeball(CharacterGeometry& g, float side) {
  // Polar angles from the gaze (+Z), doubled at the colour boundaries so that pupil and
  // iris have crisp edges: pupil to 11 deg (~4.8 mm), iris to 27 deg (~11.4 mm).
  static constexpr std::array<float, 21> kPolarDeg = {
      0, 4, 8, 11, 12.5f, 16, 20, 24, 27, 28.5f, 33, 40, 50, 62, 75, 90, 110, 130, 150, 165, 180};
  const glm::vec3 centre = EyeCentre(side);
  GridShape shape;
  shape.columns = kEyeSegments;
  shape.rows = static_cast<int>(kPolarDeg.size()) - 1;
  shape.pole_first = shape.pole_last = true;
  const VertexRange range = g.mesh.AddGrid(shape, [&](int c, int r) {
    const float theta = glm::radians(kPolarDeg[static_cast<size_t>(r)]);
    const float phi = 2.0f * kPi * static_cast<float>(c) / kEyeSegments;
    return centre + kEyeRadius * glm::vec3(std::sin(theta) * std::cos(phi),
                                           std::sin(theta) * std::sin(phi), std::cos(theta));
  });
  g.Resize();
  for (uint32_t v = range.first; v < range.end; ++v) {
    const glm::vec3 d = (g.mesh.positions()[v] - centre) / kEyeRadius;
    const float polar = glm::degrees(std::acos(glm::clamp(d.z, -1.0f, 1.0f)));
    g.colors[v] = polar < 11.5f   ? kPupilColor
                  : polar < 26.0f ? glm::mix(kIrisColor, kIrisRimColor, (polar - 12.0f) / 14.0f)
                  : polar < 28.0f ? kIrisRimColor
                                  : kScleraColor;
    g.SetSkin(v, {{side > 0.0f ? BoneRole::kLeftEye : BoneRole::kRightEye, 1.0f}});
    g.tags[v].part = Part::kEyeball;
    g.tags[v].side = side;
  }
}

void AddLid(CharacterGeometry& g, float side, bool upper) {
  std::vector<glm::vec3> params;
  GridShape shape;
  shape.columns = kLidColumns;
  shape.rows = kLidShellRows + 1;  // The last row is the rim: the lid margin's thickness.
  shape.wrap_columns = false;
  shape.inside = EyeCentre(side);
  const VertexRange range = g.mesh.AddGrid(shape, [&](int c, int r) {
    const float az =
        -kLidHalfSpanDeg + 2.0f * kLidHalfSpanDeg * static_cast<float>(c) / kLidColumns;
    const bool rim = r > kLidShellRows;
    const float s = rim ? 1.0f : static_cast<float>(r) / kLidShellRows;
    const float radius = rim ? kLidRimRadius : kLidRadius;
    const float edge = upper ? UpperLidEdgeDeg(az) : LowerLidEdgeDeg(az);
    params.push_back({az, s, radius});
    return LidPoint(side, az, LidRowDeg(upper, s, edge), radius);
  });
  g.Resize();
  for (uint32_t v = range.first; v < range.end; ++v) {
    const glm::vec3& param = params[v - range.first];
    const float margin = Smoothstep(0.85f, 1.0f, param.y);
    g.colors[v] = upper ? glm::mix(kSkinColor, kLashColor, margin)
                        : glm::mix(kSkinColor, kSkinColor * 0.7f, margin);
    g.colors[v].a = 1.0f;
    g.SetSkin(v, {{BoneRole::kHead, 1.0f}});
    VertexTag& tag = g.tags[v];
    tag.part = upper ? Part::kUpperLid : Part::kLowerLid;
    tag.side = side;
    tag.param = param;
  }
}

struct SweepRow {
  glm::vec3 centre;
  glm::vec3 across;  // Unit, in the skin plane, perpendicular to the path.
  glm::vec3 normal;  // Unit skin normal.
};

void AddBrow(CharacterGeometry& g, float side) {
  auto path = [side](float s) {
    const float arch = (s - 0.4f) / 0.6f;
    return glm::vec2(side * (0.013f + 0.042f * s), 1.677f + 0.005f * (1.0f - arch * arch));
  };
  auto row_at = [&](float s) {
    const glm::vec2 xy = path(s);
    const glm::vec3 n = FaceNormal(xy.x, xy.y);
    const glm::vec2 a = path(s - 0.01f), b = path(s + 0.01f);
    const glm::vec3 tangent = FaceSurface(b.x, b.y) - FaceSurface(a.x, a.y);
    glm::vec3 up = glm::normalize(glm::cross(tangent, n));
    if (up.y < 0.0f) up = -up;
    return SweepRow{FaceSurface(xy.x, xy.y) + n * 0.0005f, up, n};
  };
  std::vector<SweepRow> rows;
  std::vector<float> half_height;
  for (int r = 0; r <= kBrowRows; ++r) {
    // Rows 0 and kBrowRows are the closed ends, just beyond the path's ends.
    const float s = r == 0 ? -0.015f
                    : r == kBrowRows
                        ? 1.015f
                        : static_cast<float>(r - 1) / static_cast<float>(kBrowRows - 2);
    rows.push_back(row_at(s));
    half_height.push_back(0.0032f - 0.0017f * glm::clamp(s, 0.0f, 1.0f));
  }
  GridShape shape;
  shape.columns = 10;
  shape.rows = kBrowRows;
  shape.pole_first = shape.pole_last = true;
  const VertexRange range = g.mesh.AddGrid(shape, [&](int c, int r) {
    const SweepRow& row = rows[static_cast<size_t>(r)];
    const float v = 2.0f * kPi * static_cast<float>(c) / 10.0f;
    return row.centre +
           row.across * (half_height[static_cast<size_t>(r)] * SignedPow(std::cos(v), 0.6f)) +
           row.normal * (0.0011f * SignedPow(std::sin(v), 0.6f));
  });
  g.Resize();
  for (uint32_t v = range.first; v < range.end; ++v) {
    g.colors[v] = kBrowColor;
    g.SetSkin(v, {{BoneRole::kHead, 1.0f}});
    g.tags[v].part = Part::kBrow;
    g.tags[v].side = side;
  }
}

void AddLips(CharacterGeometry& g) {
  // A ring around the mouth line; its inner halves overlap by ~1 mm so the mouth is
  // closed at rest, and its thickness falls to ~2 mm at the corners so they can move.
  const glm::vec3 mouth_centre = FaceSurface(0.0f, kMouthY);
  auto path = [](float t) {
    const float b = std::sin(t) >= 0.0f ? kUpperLipHalf : kLowerLipHalf;
    return glm::vec2(kMouthHalfWidth * std::cos(t), kMouthY + b * std::sin(t));
  };
  std::vector<SweepRow> rows;
  std::vector<glm::vec2> radii;  // Half height (across the path), half depth (outwards).
  for (int c = 0; c < kLipColumns; ++c) {
    const float t = 2.0f * kPi * static_cast<float>(c) / kLipColumns;
    const float b = std::sin(t) >= 0.0f ? kUpperLipHalf : kLowerLipHalf;
    const float hh = b * std::pow(std::fabs(std::sin(t)), 0.6f) + 0.0009f;
    const float hd = 0.55f * hh + 0.0006f;
    const glm::vec2 xy = path(t), a = path(t - 0.01f), bb = path(t + 0.01f);
    const glm::vec3 surface = FaceSurface(xy.x, xy.y);
    const glm::vec3 n = FaceNormal(xy.x, xy.y);
    const glm::vec3 tangent = FaceSurface(bb.x, bb.y) - FaceSurface(a.x, a.y);
    glm::vec3 out = glm::normalize(glm::cross(tangent, n));
    if (glm::dot(out, surface - mouth_centre) < 0.0f) out = -out;
    rows.push_back({surface + n * (0.3f * hd), out, n});
    radii.push_back({hh, hd});
  }
  GridShape shape;
  shape.columns = kLipRows;  // Around the cross-section...
  shape.rows = kLipColumns;  // ...and along the ring.
  shape.wrap_rows = true;
  std::vector<glm::vec2> params;
  const VertexRange range = g.mesh.AddGrid(shape, [&](int c, int r) {
    const SweepRow& row = rows[static_cast<size_t>(r)];
    const glm::vec2& rad = radii[static_cast<size_t>(r)];
    const float v = 2.0f * kPi * static_cast<float>(c) / kLipRows;
    params.push_back({2.0f * kPi * static_cast<float>(r) / kLipColumns, v});
    return row.centre + row.across * (rad.x * std::cos(v)) + row.normal * (rad.y * std::sin(v));
  });
  g.Resize();
  for (uint32_t v = range.first; v < range.end; ++v) {
    const glm::vec2 param = params[v - range.first];
    const float inner = Smoothstep(-0.2f, -0.8f, std::cos(param.y));
    g.colors[v] = glm::mix(kLipColor, kMouthColor, 0.4f * inner);
    const float jaw = Smoothstep(0.3f, -0.3f, std::sin(param.x));
    g.SetSkin(v, {{BoneRole::kHead, 1.0f - jaw}, {BoneRole::kJaw, jaw}});
    VertexTag& tag = g.tags[v];
    tag.part = Part::kLips;
    tag.param = glm::vec3(param, 0.0f);
    tag.jaw = jaw;
    tag.upper = 1.0f - jaw;
  }
}

void AddTongue(CharacterGeometry& g) {
  // Hidden inside the closed mouth; tongueOut slides it out between the lips.
  Frame f;
  f.origin = {0.0f, kMouthY - 0.0075f, FaceSurface(0.0f, kMouthY).z - 0.042f};
  f.y = {0.0f, 0.0f, 1.0f};
  f.z = {0.0f, 1.0f, 0.0f};
  const VertexRange range = g.mesh.AddEllipsoid(f, {0.017f, 0.03f, 0.006f}, 24, 16);
  g.Resize();
  for (uint32_t v = range.first; v < range.end; ++v) {
    g.colors[v] = kTongueColor;
    g.SetSkin(v, {{BoneRole::kJaw, 1.0f}});
    g.tags[v].part = Part::kTongue;
    g.tags[v].jaw = 1.0f;
  }
}

void AddEar(CharacterGeometry& g, float side) {
  Frame f;
  f.origin = {side * 0.076f, 1.637f, -0.012f};
  const VertexRange range = g.mesh.AddEllipsoid(f, {0.010f, 0.027f, 0.017f}, 20, 14);
  g.Resize();
  for (uint32_t v = range.first; v < range.end; ++v) {
    g.colors[v] = kSkinColor * glm::vec4(1.0f, 0.92f, 0.92f, 1.0f);
    g.SetSkin(v, {{BoneRole::kHead, 1.0f}});
    g.tags[v].part = Part::kEar;
    g.tags[v].side = side;
  }
}

}  // namespace

void AddFace(CharacterGeometry& g) {
  AddHead(g);
  for (float side : {1.0f, -1.0f}) {
    AddEyeball(g, side);
    AddLid(g, side, true);
    AddLid(g, side, false);
    AddBrow(g, side);
    AddEar(g, side);
  }
  AddLips(g);
  AddTongue(g);
}

}  // namespace enliven::animation::character
