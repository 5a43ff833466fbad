// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Primitive generation for the built-in character: parametric grids (spheres, lathes,
// tubes, open patches) merged into one triangle list, plus the normal maths shared by the
// base mesh and its morph targets. Knows nothing of faces or bones.

#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <vector>

namespace enliven::animation::character {

/// Half-open range [first, end) of the vertices one primitive added.
struct VertexRange {
  uint32_t first = 0;
  uint32_t end = 0;
};

/// Orthonormal frame a primitive is built in, in model space. `y` is the long axis of a
/// lathe and the pole axis of an ellipsoid; `x` and `z` span its cross-section.
struct Frame {
  glm::vec3 origin{0.0f};
  glm::vec3 x{1.0f, 0.0f, 0.0f};
  glm::vec3 y{0.0f, 1.0f, 0.0f};
  glm::vec3 z{0.0f, 0.0f, 1.0f};
};

/// A frame whose `y` is `direction` (need not be unit) and whose `z` is as close to `hint`
/// as the orthogonality allows.
Frame FrameAlong(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& hint);

/// One ring of a lathe: distance along the frame's `y` and the cross-section radii along
/// its `x` and `z`. A ring with both radii zero at either end closes the lathe (a pole).
struct ProfileRing {
  float along = 0.0f;
  float radius_x = 0.0f;
  float radius_z = 0.0f;
};

/// Topology of a grid surface. Columns run around (or across), rows run along.
struct GridShape {
  int columns = 8;           ///< Quads per row; a wrapped row has as many vertices.
  int rows = 8;              ///< Quad rows; rows + 1 vertex rows unless wrapped.
  bool wrap_columns = true;  ///< Last column joins the first (closed loop).
  bool wrap_rows = false;    ///< Last row joins the first (a torus).
  bool pole_first = false;   ///< Row 0 is one vertex, joined by a triangle fan.
  bool pole_last = false;    ///< The last row is one vertex.
  /// For open surfaces: a point behind the front faces, used to orient the winding.
  /// Closed surfaces leave it empty and are oriented by their signed volume.
  std::optional<glm::vec3> inside;
};

/// Accumulates primitives into one indexed triangle list with counter-clockwise,
/// outward-facing triangles.
class MeshBuilder {
 public:
  /// Called once per vertex, in vertex order (row by row, column by column; a pole row
  /// once, with column 0), so a caller may record per-vertex data alongside.
  using PointFn = std::function<glm::vec3(int column, int row)>;

  VertexRange AddGrid(const GridShape& shape, const PointFn& point);
  /// Surface of revolution around `frame.y` through `rings`; `squareness` < 1 makes the
  /// cross-section a superellipse (boxier), 1 an ellipse.
  VertexRange AddLathe(const Frame& frame, std::span<const ProfileRing> rings, int segments,
                       float squareness = 1.0f);
  /// Ellipsoid with poles on `frame.y`; `radii` are along the frame's x, y, z.
  VertexRange AddEllipsoid(const Frame& frame, const glm::vec3& radii, int segments, int rings);

  const std::vector<glm::vec3>& positions() const { return positions_; }
  const std::vector<uint32_t>& indices() const { return indices_; }
  uint32_t vertex_count() const { return static_cast<uint32_t>(positions_.size()); }

 private:
  void OrientOutward(size_t first_index, const std::optional<glm::vec3>& inside);

  std::vector<glm::vec3> positions_;
  std::vector<uint32_t> indices_;
};

/// Rings of a capsule along +y from 0 to `length`, hemispherical-ish caps included:
/// radii go from (start_x, start_z) to (end_x, end_z); each cap is as long as the smaller
/// of its two radii.
std::vector<ProfileRing> CapsuleProfile(float length, float start_x, float start_z, float end_x,
                                        float end_z, int cap_rings, int body_rings);

/// Resamples key rings into `count` rings along a Catmull-Rom curve through the keys
/// (the first and last keys are kept exactly, so poles stay poles).
std::vector<ProfileRing> SmoothProfile(std::span<const ProfileRing> keys, int count);

/// Area-weighted vertex normals of a triangle list, unit length.
std::vector<glm::vec3> VertexNormals(std::span<const glm::vec3> positions,
                                     std::span<const uint32_t> indices);

/// Normal offsets for morph targets: the vertex normals the morphed mesh would get from
/// VertexNormals, minus the base mesh's. Exact at weight 1 for a base mesh whose
/// normals came from VertexNormals; zero wherever no incident triangle moves.
class MorphNormalSolver {
 public:
  MorphNormalSolver(std::span<const glm::vec3> positions, std::span<const uint32_t> indices);
  std::vector<glm::vec3> Deltas(std::span<const glm::vec3> position_deltas) const;

 private:
  std::span<const glm::vec3> positions_;
  std::span<const uint32_t> indices_;
  std::vector<glm::vec3> face_normals_;  // Area-weighted (unnormalised) per triangle.
  std::vector<glm::vec3> vertex_sums_;   // Sum of incident face normals per vertex.
};

/// Hermite smoothstep that also accepts edge0 > edge1 (a falling edge).
float Smoothstep(float edge0, float edge1, float x);

}  // namespace enliven::animation::character
