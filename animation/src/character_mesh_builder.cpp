// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "character_mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace enliven::animation::character {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

// Signed power keeps the quadrant while flattening (p < 1) a superellipse.
float SignedPow(float v, float p) { return std::copysign(std::pow(std::fabs(v), p), v); }

glm::vec3 SafeNormalize(const glm::vec3& v) {
  const float length = glm::length(v);
  return length > 1e-20f ? v / length : glm::vec3(0.0f, 1.0f, 0.0f);
}

}  // namespace

float Smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

Frame FrameAlong(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& hint) {
  Frame f;
  f.origin = origin;
  f.y = glm::normalize(direction);
  f.x = glm::normalize(glm::cross(f.y, hint));
  f.z = glm::cross(f.x, f.y);
  return f;
}

VertexRange MeshBuilder::AddGrid(const GridShape& shape, const PointFn& point) {
  const uint32_t first = vertex_count();
  const int per_row = shape.wrap_columns ? shape.columns : shape.columns + 1;
  const int row_count = shape.wrap_rows ? shape.rows : shape.rows + 1;
  auto is_pole = [&](int r) {
    return (r == 0 && shape.pole_first) || (r == row_count - 1 && shape.pole_last);
  };
  std::vector<uint32_t> row_start(static_cast<size_t>(row_count));
  for (int r = 0; r < row_count; ++r) {
    row_start[r] = vertex_count();
    if (is_pole(r)) {
      positions_.push_back(point(0, r));
    } else {
      for (int c = 0; c < per_row; ++c) positions_.push_back(point(c, r));
    }
  }
  auto at = [&](int r, int c) -> uint32_t {
    if (is_pole(r)) return row_start[r];
    return row_start[r] + static_cast<uint32_t>(c % per_row);
  };
  const size_t first_index = indices_.size();
  for (int r = 0; r < shape.rows; ++r) {
    const int r1 = (r + 1) % row_count;
    for (int c = 0; c < shape.columns; ++c) {
      const uint32_t a = at(r, c), b = at(r, c + 1), cc = at(r1, c + 1), d = at(r1, c);
      // A quad next to a pole degenerates to one triangle.
      if (d != cc) indices_.insert(indices_.end(), {a, d, cc});
      if (a != b) indices_.insert(indices_.end(), {a, cc, b});
    }
  }
  OrientOutward(first_index, shape.inside);
  return {first, vertex_count()};
}

void MeshBuilder::OrientOutward(size_t first_index, const std::optional<glm::vec3>& inside) {
  glm::vec3 centre(0.0f);
  if (inside) {
    centre = *inside;
  } else {
    // Signed volume about the primitive's own centroid keeps the sum well conditioned.
    float count = 0.0f;
    for (size_t i = first_index; i < indices_.size(); ++i) {
      centre += positions_[indices_[i]];
      count += 1.0f;
    }
    centre /= std::max(count, 1.0f);
  }
  double sum = 0.0;
  for (size_t i = first_index; i + 2 < indices_.size(); i += 3) {
    const glm::vec3 p0 = positions_[indices_[i]] - centre;
    const glm::vec3 p1 = positions_[indices_[i + 1]] - centre;
    const glm::vec3 p2 = positions_[indices_[i + 2]] - centre;
    const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
    sum += static_cast<double>(glm::dot(n, (p0 + p1 + p2) / 3.0f));
  }
  if (sum < 0.0)
    for (size_t i = first_index; i + 2 < indices_.size(); i += 3)
      std::swap(indices_[i + 1], indices_[i + 2]);
}

VertexRange MeshBuilder::AddLathe(const Frame& frame, std::span<const ProfileRing> rings,
                                  int segments, float squareness) {
  auto is_pole = [](const ProfileRing& r) { return r.radius_x == 0.0f && r.radius_z == 0.0f; };
  GridShape shape;
  shape.columns = segments;
  shape.rows = static_cast<int>(rings.size()) - 1;
  shape.pole_first = is_pole(rings.front());
  shape.pole_last = is_pole(rings.back());
  return AddGrid(shape, [&](int c, int r) {
    const ProfileRing& ring = rings[static_cast<size_t>(r)];
    const float phi = kTwoPi * static_cast<float>(c) / static_cast<float>(segments);
    return frame.origin + frame.y * ring.along +
           frame.x * (ring.radius_x * SignedPow(std::cos(phi), squareness)) +
           frame.z * (ring.radius_z * SignedPow(std::sin(phi), squareness));
  });
}

VertexRange MeshBuilder::AddEllipsoid(const Frame& frame, const glm::vec3& radii, int segments,
                                      int rings) {
  GridShape shape;
  shape.columns = segments;
  shape.rows = rings;
  shape.pole_first = shape.pole_last = true;
  return AddGrid(shape, [&](int c, int r) {
    const float theta =
        std::numbers::pi_v<float> * static_cast<float>(r) / static_cast<float>(rings);
    const float phi = kTwoPi * static_cast<float>(c) / static_cast<float>(segments);
    return frame.origin + frame.y * (radii.y * std::cos(theta)) +
           frame.x * (radii.x * std::sin(theta) * std::cos(phi)) +
           frame.z * (radii.z * std::sin(theta) * std::sin(phi));
  });
}

std::vector<ProfileRing> CapsuleProfile(float length, float start_x, float start_z, float end_x,
                                        float end_z, int cap_rings, int body_rings) {
  std::vector<ProfileRing> rings;
  const float half_pi = 0.5f * std::numbers::pi_v<float>;
  const float start_cap = std::min(start_x, start_z);
  const float end_cap = std::min(end_x, end_z);
  for (int k = 0; k < cap_rings; ++k) {
    const float beta = half_pi * static_cast<float>(k) / static_cast<float>(cap_rings);
    rings.push_back(
        {-start_cap * std::cos(beta), start_x * std::sin(beta), start_z * std::sin(beta)});
  }
  for (int k = 0; k <= body_rings; ++k) {
    const float t = static_cast<float>(k) / static_cast<float>(body_rings);
    rings.push_back({length * t, start_x + (end_x - start_x) * t, start_z + (end_z - start_z) * t});
  }
  for (int k = cap_rings - 1; k >= 0; --k) {
    const float beta = half_pi * static_cast<float>(k) / static_cast<float>(cap_rings);
    rings.push_back(
        {length + end_cap * std::cos(beta), end_x * std::sin(beta), end_z * std::sin(beta)});
  }
  return rings;
}

std::vector<ProfileRing> SmoothProfile(std::span<const ProfileRing> keys, int count) {
  const int last = static_cast<int>(keys.size()) - 1;
  auto key = [&](int i) -> const ProfileRing& {
    return keys[static_cast<size_t>(std::clamp(i, 0, last))];
  };
  auto catmull = [](float p0, float p1, float p2, float p3, float t) {
    return 0.5f * (2.0f * p1 + (p2 - p0) * t + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * t * t +
                   (3.0f * p1 - p0 - 3.0f * p2 + p3) * t * t * t);
  };
  std::vector<ProfileRing> rings;
  for (int i = 0; i < count; ++i) {
    const float u =
        static_cast<float>(last) * static_cast<float>(i) / static_cast<float>(count - 1);
    const int k = std::min(static_cast<int>(u), last - 1);
    const float t = u - static_cast<float>(k);
    const ProfileRing &a = key(k - 1), &b = key(k), &c = key(k + 1), &d = key(k + 2);
    ProfileRing ring{catmull(a.along, b.along, c.along, d.along, t),
                     catmull(a.radius_x, b.radius_x, c.radius_x, d.radius_x, t),
                     catmull(a.radius_z, b.radius_z, c.radius_z, d.radius_z, t)};
    const bool end = i == 0 || i == count - 1;
    // Overshoot must not pinch an inner ring to a point.
    if (!end) {
      ring.radius_x = std::max(ring.radius_x, 1e-4f);
      ring.radius_z = std::max(ring.radius_z, 1e-4f);
    }
    rings.push_back(ring);
  }
  return rings;
}

std::vector<glm::vec3> VertexNormals(std::span<const glm::vec3> positions,
                                     std::span<const uint32_t> indices) {
  std::vector<glm::vec3> sums(positions.size(), glm::vec3(0.0f));
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const glm::vec3& p0 = positions[indices[i]];
    const glm::vec3 n = glm::cross(positions[indices[i + 1]] - p0, positions[indices[i + 2]] - p0);
    for (size_t k = 0; k < 3; ++k) sums[indices[i + k]] += n;
  }
  for (glm::vec3& n : sums) n = SafeNormalize(n);
  return sums;
}

MorphNormalSolver::MorphNormalSolver(std::span<const glm::vec3> positions,
                                     std::span<const uint32_t> indices)
    : positions_(positions), indices_(indices), vertex_sums_(positions.size(), glm::vec3(0.0f)) {
  face_normals_.reserve(indices.size() / 3);
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const glm::vec3& p0 = positions[indices[i]];
    const glm::vec3 n = glm::cross(positions[indices[i + 1]] - p0, positions[indices[i + 2]] - p0);
    face_normals_.push_back(n);
    for (size_t k = 0; k < 3; ++k) vertex_sums_[indices[i + k]] += n;
  }
}

std::vector<glm::vec3> MorphNormalSolver::Deltas(std::span<const glm::vec3> position_deltas) const {
  std::vector<glm::vec3> sums;  // Filled lazily: most targets touch a small region.
  std::vector<uint8_t> touched(positions_.size(), 0);
  for (size_t i = 0, f = 0; i + 2 < indices_.size(); i += 3, ++f) {
    const uint32_t a = indices_[i], b = indices_[i + 1], c = indices_[i + 2];
    const glm::vec3 zero(0.0f);
    if (position_deltas[a] == zero && position_deltas[b] == zero && position_deltas[c] == zero)
      continue;
    if (sums.empty()) sums = vertex_sums_;
    const glm::vec3 p0 = positions_[a] + position_deltas[a];
    const glm::vec3 n = glm::cross(positions_[b] + position_deltas[b] - p0,
                                   positions_[c] + position_deltas[c] - p0);
    const glm::vec3 change = n - face_normals_[f];
    for (uint32_t v : {a, b, c}) {
      sums[v] += change;
      touched[v] = 1;
    }
  }
  std::vector<glm::vec3> deltas(positions_.size(), glm::vec3(0.0f));
  for (size_t v = 0; v < deltas.size(); ++v)
    if (touched[v]) deltas[v] = SafeNormalize(sums[v]) - SafeNormalize(vertex_sums_[v]);
  return deltas;
}

}  // namespace enliven::animation::character
