// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The head surface, eyelid shape and skin packing of the built-in character.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "character_parts.h"

namespace enliven::animation::character {
namespace {

float Gauss(float dx, float sx, float dy, float sy) {
  const float u = dx / sx, v = dy / sy;
  return std::exp(-(u * u + v * v));
}

// Radial relief of the face in metres, by base-surface x and y.
float FaceRelief(float x, float y) {
  const float ax = std::fabs(x);
  // Nose: a ridge from the bridge (between the eyes) growing to the tip, then tucking
  // back under it to the nostril base.
  constexpr float kBridgeY = 1.662f, kTipY = 1.617f, kBaseY = 1.601f;
  const float along = Smoothstep(kBridgeY, kTipY, y);
  const float nose_height = (0.003f + 0.016f * std::pow(along, 1.5f)) *
                            Smoothstep(kBridgeY + 0.012f, kBridgeY, y) *
                            (1.0f - Smoothstep(kTipY, kBaseY, y));
  const float nose_width = 0.0055f + 0.0065f * along;
  float r = nose_height * std::exp(-(x / nose_width) * (x / nose_width));
  r += 0.004f * Gauss(x, 0.008f, y - 1.618f, 0.007f);               // rounded tip
  r += 0.005f * Gauss(ax - 0.0105f, 0.0055f, y - 1.607f, 0.0055f);  // nostril wings
  r += 0.0025f * Gauss(ax - 0.032f, 0.022f, y - 1.679f, 0.008f);    // brow ridge
  r += 0.004f * Gauss(ax - 0.046f, 0.016f, y - 1.622f, 0.014f);     // cheekbones
  r += 0.005f * Gauss(x, 0.028f, y - 1.590f, 0.018f);               // muzzle
  r += 0.006f * Gauss(x, 0.017f, y - 1.550f, 0.011f);               // chin
  r -= 0.0025f * Gauss(ax - kEyeX, 0.014f, y - kEyeY, 0.011f);      // eye sockets
  // The lips sit in a shallow groove so that they read as a separate shape.
  const float mx = x / kMouthHalfWidth, my = (y - kMouthY) / 0.004f;
  r -= 0.0015f * (1.0f - Smoothstep(0.6f, 1.1f, std::sqrt(mx * mx + my * my)));
  return r;
}

// Where the upper and lower lid margins meet at the eye corners: 24 - 18q = -36 + 24q.
constexpr float kCornerQ = 60.0f / 42.0f;

float CornerQ(float azimuth_deg) {
  const float a = azimuth_deg / 65.0f;
  return std::min(a * a, kCornerQ);
}

}  // namespace

glm::vec3 HeadCentre() { return {0.0f, kHeadCentreY, 0.0f}; }
glm::vec3 JawHinge() { return {0.0f, kJawHingeY, kJawHingeZ}; }

glm::vec3 EyeCentre(float side) {
  auto make = [](float s) {
    const glm::vec3 p = FaceSurface(s * kEyeX, kEyeY);
    return glm::vec3(s * kEyeX, kEyeY, p.z - kEyeDepth);
  };
  static const glm::vec3 kLeft = make(1.0f), kRight = make(-1.0f);
  return side > 0.0f ? kLeft : kRight;
}

glm::vec3 HeadPoint(const glm::vec3& d) {
  // Generalised superellipsoid (Barr 1981): F = h^(1/e1) + |y/b|^(2/e1), with
  // h = (|x/a|^(2/e2) + |z/c|^(2/e2))^e2. F is homogeneous of degree 2/e1, so the
  // surface along d lies at F(d)^(-e1/2). e2 < 1 flattens the face, e1 < 1 below the
  // equator squares the jaw and brings the chin forward.
  const float lower = Smoothstep(0.05f, -0.85f, d.y);
  const float a = kHeadRadiusX * (1.0f - 0.2f * lower);
  const bool front = d.z > 0.0f;
  const float c = front ? kHeadRadiusFront : kHeadRadiusBack;
  const float e2 = front ? 0.75f : 0.95f;
  const float e1 = 1.0f - 0.4f * Smoothstep(0.0f, -0.5f, d.y);
  const float h = std::pow(
      std::pow(std::fabs(d.x) / a, 2.0f / e2) + std::pow(std::fabs(d.z) / c, 2.0f / e2), e2);
  const float f = std::pow(h, 1.0f / e1) + std::pow(std::fabs(d.y) / kHeadRadiusY, 2.0f / e1);
  const float r0 = std::pow(f, -0.5f * e1);
  const glm::vec3 p0 = HeadCentre() + d * r0;
  const float relief = FaceRelief(p0.x, p0.y) * Smoothstep(0.02f, 0.06f, p0.z - HeadCentre().z);
  return HeadCentre() + d * (r0 + relief);
}

glm::vec3 FaceSurface(float x, float y) {
  // Fixed point of z -> HeadPoint(direction to (x, y, z)).z, damped for the steep
  // flanks of the nose; every deformation is radial, so the fixed point has this x, y.
  const glm::vec3 c = HeadCentre();
  float z = c.z + kHeadRadiusFront;
  glm::vec3 p(x, y, z);
  for (int i = 0; i < 60; ++i) {
    p = HeadPoint(glm::normalize(glm::vec3(x, y, z) - c));
    z = 0.5f * (z + p.z);
  }
  return p;
}

glm::vec3 FaceNormal(float x, float y) {
  constexpr float kH = 0.001f;
  const glm::vec3 dx = FaceSurface(x + kH, y) - FaceSurface(x - kH, y);
  const glm::vec3 dy = FaceSurface(x, y + kH) - FaceSurface(x, y - kH);
  return glm::normalize(glm::cross(dx, dy));
}

float UpperLidEdgeDeg(float azimuth_deg) { return 24.0f - 18.0f * CornerQ(azimuth_deg); }
float LowerLidEdgeDeg(float azimuth_deg) { return -36.0f + 24.0f * CornerQ(azimuth_deg); }
float LidOpeningFactor(float azimuth_deg) { return 1.0f - CornerQ(azimuth_deg) / kCornerQ; }

glm::vec3 LidPoint(float side, float azimuth_deg, float elevation_deg, float radius) {
  const float az = glm::radians(azimuth_deg), el = glm::radians(elevation_deg);
  const glm::vec3 dir(side * std::cos(el) * std::sin(az), std::sin(el),
                      std::cos(el) * std::cos(az));
  return EyeCentre(side) + radius * dir;
}

float LidRowDeg(bool upper, float s, float edge_deg) {
  const float top = upper ? kLidTopDeg : -kLidTopDeg;
  return top + s * (edge_deg - top);
}

void CharacterGeometry::Resize() {
  const size_t n = mesh.vertex_count();
  colors.resize(n, kSkinColor);
  joints.resize(n, glm::u16vec4(0));
  weights.resize(n, glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
  tags.resize(n);
}

void CharacterGeometry::SetSkin(uint32_t v, std::initializer_list<Influence> influences) {
  std::array<Influence, 8> merged{};
  size_t count = 0;
  for (const Influence& in : influences) {
    if (!(in.weight > 0.0f)) continue;
    size_t k = 0;
    while (k < count && merged[k].bone != in.bone) ++k;
    if (k == count) {
      if (count == merged.size()) continue;
      merged[count++] = {in.bone, 0.0f};
    }
    merged[k].weight += in.weight;
  }
  // Heaviest first, ties by bone so that the result does not depend on argument order.
  // (Insertion sort: at most eight entries.)
  for (size_t i = 1; i < count; ++i) {
    for (size_t k = i; k > 0; --k) {
      const Influence& a = merged[k - 1];
      const Influence& b = merged[k];
      const bool before = b.weight != a.weight ? b.weight > a.weight : b.bone < a.bone;
      if (!before) break;
      std::swap(merged[k - 1], merged[k]);
    }
  }
  count = std::min<size_t>(count, 4);
  float total = 0.0f;
  for (size_t k = 0; k < count; ++k) total += merged[k].weight;
  glm::u16vec4 j(0);
  glm::vec4 w(0.0f);
  if (count == 0 || total <= 0.0f) {
    w.x = 1.0f;  // Unreachable by construction; the root keeps the vertex valid.
  } else {
    for (size_t k = 0; k < count; ++k) {
      j[static_cast<glm::length_t>(k)] = static_cast<uint16_t>(merged[k].bone);
      w[static_cast<glm::length_t>(k)] = merged[k].weight / total;
    }
  }
  joints[v] = j;
  weights[v] = w;
}

}  // namespace enliven::animation::character
