// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/rig.h"

#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

namespace enliven::animation {
namespace {

bool Finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool ValidTransform(const Transform& t) {
  const glm::quat& q = t.rotation;
  const bool finite_q =
      std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
  return Finite(t.translation) && Finite(t.scale) && finite_q &&
         std::fabs(glm::length(q) - 1.0f) < 1e-3f;
}

glm::mat4 ToMatrix(const Transform& t) {
  return glm::translate(glm::mat4(1.0f), t.translation) * glm::toMat4(t.rotation) *
         glm::scale(glm::mat4(1.0f), t.scale);
}

std::string ValidateMesh(const MeshData& mesh, size_t bone_count, size_t morph_count) {
  const size_t n = mesh.positions.size();
  if (n == 0) return "mesh has no vertices";
  if (mesh.normals.size() != n) return "mesh normals do not match the vertex count";
  if (!mesh.colors.empty() && mesh.colors.size() != n)
    return "mesh colors do not match the vertex count";
  if (mesh.joints.size() != n || mesh.weights.size() != n)
    return "mesh skin joints/weights do not match the vertex count";
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
    return "mesh indices are not a triangle list";
  for (uint32_t i : mesh.indices)
    if (i >= n) return "mesh index out of range";
  for (size_t v = 0; v < n; ++v) {
    for (int k = 0; k < 4; ++k)
      if (mesh.weights[v][k] > 0.0f && mesh.joints[v][k] >= bone_count)
        return "mesh joint index out of range at vertex " + std::to_string(v);
  }
  if (mesh.targets.size() != morph_count)
    return "mesh has " + std::to_string(mesh.targets.size()) + " morph targets, rig names " +
           std::to_string(morph_count);
  for (const MorphTarget& t : mesh.targets) {
    if (t.position_deltas.size() != n) return "morph target '" + t.name + "' size mismatch";
    if (!t.normal_deltas.empty() && t.normal_deltas.size() != n)
      return "morph target '" + t.name + "' normal size mismatch";
  }
  return {};
}

}  // namespace

bool Rig::Build(RigDesc desc, Rig* out, std::string* error) {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  if (!out) return fail("output rig is null");
  const size_t n = desc.bones.size();
  std::unordered_set<std::string> names;
  for (size_t i = 0; i < n; ++i) {
    const Bone& b = desc.bones[i];
    if (b.name.empty()) return fail("bone " + std::to_string(i) + " has no name");
    if (!names.insert(b.name).second) return fail("duplicate bone name '" + b.name + "'");
    if (b.parent < -1 || b.parent >= static_cast<int32_t>(n) ||
        b.parent == static_cast<int32_t>(i))
      return fail("bone '" + b.name + "' has an invalid parent index");
    if (!ValidTransform(b.rest)) return fail("bone '" + b.name + "' has an invalid rest transform");
  }
  // Order parents first (depth-first from each root, keeping the given sibling order),
  // which also proves the hierarchy acyclic: a bone on a cycle is never reached.
  std::vector<std::vector<int32_t>> children(n);
  std::vector<int32_t> roots;
  for (size_t i = 0; i < n; ++i) {
    if (desc.bones[i].parent < 0)
      roots.push_back(static_cast<int32_t>(i));
    else
      children[desc.bones[i].parent].push_back(static_cast<int32_t>(i));
  }
  std::vector<int32_t> order;
  order.reserve(n);
  std::vector<int32_t> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    const int32_t b = stack.back();
    stack.pop_back();
    order.push_back(b);
    for (auto it = children[b].rbegin(); it != children[b].rend(); ++it) stack.push_back(*it);
  }
  if (order.size() != n) return fail("bone hierarchy has a cycle");
  std::vector<int32_t> new_index(n);
  for (size_t i = 0; i < n; ++i) new_index[order[i]] = static_cast<int32_t>(i);

  std::unordered_set<std::string> morphs;
  for (const std::string& m : desc.morph_names) {
    if (m.empty()) return fail("a morph target has no name");
    if (!morphs.insert(m).second) return fail("duplicate morph target name '" + m + "'");
  }
  if (desc.mesh) {
    std::string why = ValidateMesh(*desc.mesh, n, desc.morph_names.size());
    if (!why.empty()) return fail(why);
    // The mesh is shared: it is copied only when sorting the bones renumbers its joints.
    bool renumbered = false;
    for (size_t i = 0; i < n && !renumbered; ++i) renumbered = new_index[i] != static_cast<int32_t>(i);
    if (renumbered) {
      auto copy = std::make_shared<MeshData>(*desc.mesh);
      for (glm::u16vec4& j : copy->joints)
        for (int k = 0; k < 4; ++k)
          if (j[k] < n) j[k] = static_cast<uint16_t>(new_index[j[k]]);
      desc.mesh = std::move(copy);
    }
  }

  Rig rig;
  rig.name_ = std::move(desc.name);
  rig.bones_.reserve(n);
  for (int32_t old : order) {
    Bone b = std::move(desc.bones[old]);
    if (b.parent >= 0) b.parent = new_index[b.parent];
    rig.bones_.push_back(std::move(b));
  }
  rig.morph_names_ = std::move(desc.morph_names);
  rig.mesh_ = std::move(desc.mesh);
  rig.source_ = std::move(desc.source);
  *out = std::move(rig);
  return true;
}

int32_t Rig::FindBone(std::string_view name) const {
  for (size_t i = 0; i < bones_.size(); ++i)
    if (bones_[i].name == name) return static_cast<int32_t>(i);
  return -1;
}

int32_t Rig::FindMorph(std::string_view name) const {
  for (size_t i = 0; i < morph_names_.size(); ++i)
    if (morph_names_[i] == name) return static_cast<int32_t>(i);
  return -1;
}

std::vector<glm::mat4> Rig::RestModelMatrices() const {
  std::vector<glm::mat4> m(bones_.size());
  for (size_t i = 0; i < bones_.size(); ++i) {
    const glm::mat4 local = ToMatrix(bones_[i].rest);
    m[i] = bones_[i].parent < 0 ? local : m[bones_[i].parent] * local;
  }
  return m;
}

}  // namespace enliven::animation
