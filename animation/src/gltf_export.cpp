// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT

// The exporter writes the glTF JSON itself (nlohmann::json) rather than through tinygltf's
// writer: every field the Khronos validator checks (accessor min/max, buffer-view targets,
// alignment, GLB padding) is then decided here, in one place, and the bytes are deterministic.
#include <bit>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <tuple>
#include <unordered_set>
#include <utility>
#include <vector>

#include "enliven/animation/gltf_io.h"
#include "gltf_glb.h"

namespace enliven::animation {
namespace {

using nlohmann::json;

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian; the exporter copies memory as is");
static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::vec4) == 16 && sizeof(glm::u16vec4) == 8 &&
              sizeof(glm::mat4) == 64);

// glTF 2.0 enums: accessor.componentType and bufferView.target (the OpenGL values).
constexpr int kComponentUnsignedShort = 5123;
constexpr int kComponentUnsignedInt = 5125;
constexpr int kComponentFloat = 5126;
constexpr int kTargetArrayBuffer = 34962;
constexpr int kTargetElementArrayBuffer = 34963;
constexpr int kNoTarget = 0;

// The look of the baked file: a matte white so that vertex colours (COLOR_0 multiplies the
// base colour) show as authored.
constexpr float kRoughness = 0.8f;

// One buffer, one buffer view per accessor (or per sparse indices and values), nothing
// interleaved: the validator then needs no byteStride, and every view starts 4-byte aligned
// because the builder pads after each one.
class BinaryBuilder {
 public:
  int AddAccessor(const void* data, size_t count, size_t element_size, int component_type,
                  const char* type, int target, json min = nullptr, json max = nullptr) {
    json accessor = {{"bufferView", AddView(data, count * element_size, target)},
                     {"componentType", component_type},
                     {"count", count},
                     {"type", type}};
    return PushAccessor(std::move(accessor), std::move(min), std::move(max));
  }

  // An accessor with no bufferView reads as all zeros (glTF 2.0 spec, 3.6.2.3 "Sparse
  // Accessors"); `sparse`, when not null, overrides some of them.
  int AddZeroAccessor(size_t count, int component_type, const char* type, json sparse,
                      json min = nullptr, json max = nullptr) {
    json accessor = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (!sparse.is_null()) accessor["sparse"] = std::move(sparse);
    return PushAccessor(std::move(accessor), std::move(min), std::move(max));
  }

  int AddView(const void* data, size_t size, int target) {
    const size_t offset = bin_.size();
    const auto* first = static_cast<const uint8_t*>(data);
    bin_.insert(bin_.end(), first, first + size);
    while (bin_.size() % 4 != 0) bin_.push_back(0);

    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    // Vertex and index data only: the spec reserves targets for GPU buffers, and the validator
    // flags a target on animation, inverse-bind-matrix or sparse data.
    if (target != kNoTarget) view["target"] = target;
    views_.push_back(std::move(view));
    return static_cast<int>(views_.size() - 1);
  }

  json& views() { return views_; }
  json& accessors() { return accessors_; }
  std::vector<uint8_t>& bin() { return bin_; }

 private:
  int PushAccessor(json accessor, json min, json max) {
    if (!min.is_null()) accessor["min"] = std::move(min);
    if (!max.is_null()) accessor["max"] = std::move(max);
    accessors_.push_back(std::move(accessor));
    return static_cast<int>(accessors_.size() - 1);
  }

  json views_ = json::array();
  json accessors_ = json::array();
  std::vector<uint8_t> bin_;
};

// Floats go into the JSON as the double of the same value, so min/max equal the stored
// float32 data exactly, as the validator requires.
json Vec3Json(const glm::vec3& v) {
  return json::array(
      {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)});
}

std::pair<json, json> Vec3Bounds(const std::vector<glm::vec3>& values) {
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& v : values) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  return {Vec3Json(lo), Vec3Json(hi)};
}

int AddVec3(BinaryBuilder& b, const std::vector<glm::vec3>& values, int target, bool bounds) {
  if (!bounds)
    return b.AddAccessor(values.data(), values.size(), sizeof(glm::vec3), kComponentFloat, "VEC3",
                         target);
  auto [lo, hi] = Vec3Bounds(values);
  return b.AddAccessor(values.data(), values.size(), sizeof(glm::vec3), kComponentFloat, "VEC3",
                       target, std::move(lo), std::move(hi));
}

// A morph target moves a small part of the mesh (one of the built-in character's 52 targets
// moves 1 to 19 % of its 25,000 vertices), so its deltas go out as a sparse accessor: the
// indices of the vertices that move and their deltas, over an implicit all-zero base. A
// vertex counts as moved when its delta is not exactly zero, so decoding gives back the input.
// Dense stays when it is the smaller (most vertices move).
int AddMorphVec3(BinaryBuilder& b, const std::vector<glm::vec3>& deltas, bool bounds) {
  const size_t n = deltas.size();
  std::vector<uint32_t> moved;
  for (size_t v = 0; v < n; ++v)
    if (deltas[v] != glm::vec3(0.0f)) moved.push_back(static_cast<uint32_t>(v));

  const bool short_indices = n <= std::numeric_limits<uint16_t>::max();
  const size_t index_size = short_indices ? sizeof(uint16_t) : sizeof(uint32_t);
  const size_t sparse_bytes = moved.size() * (index_size + sizeof(glm::vec3));
  const size_t dense_bytes = n * sizeof(glm::vec3);
  if (sparse_bytes >= dense_bytes) return AddVec3(b, deltas, kTargetArrayBuffer, bounds);

  // min/max cover every element, the implicit zeros too; the deltas of unmoved vertices are
  // zeros already, so the dense bounds are the right ones.
  json lo = nullptr, hi = nullptr;
  if (bounds) std::tie(lo, hi) = Vec3Bounds(deltas);
  // sparse.count must be at least 1, so a target that moves nothing is a plain zero accessor.
  if (moved.empty())
    return b.AddZeroAccessor(n, kComponentFloat, "VEC3", nullptr, std::move(lo), std::move(hi));

  std::vector<glm::vec3> values(moved.size());
  for (size_t i = 0; i < moved.size(); ++i) values[i] = deltas[moved[i]];
  int indices_view = 0;
  if (short_indices) {
    const std::vector<uint16_t> narrow(moved.begin(), moved.end());
    indices_view = b.AddView(narrow.data(), narrow.size() * sizeof(uint16_t), kNoTarget);
  } else {
    indices_view = b.AddView(moved.data(), moved.size() * sizeof(uint32_t), kNoTarget);
  }
  // Sparse views take no target: the validator reads one as a second, conflicting use
  // (BUFFER_VIEW_TARGET_OVERRIDE).
  const int values_view = b.AddView(values.data(), values.size() * sizeof(glm::vec3), kNoTarget);
  json sparse = {
      {"count", moved.size()},
      {"indices",
       {{"bufferView", indices_view},
        {"componentType", short_indices ? kComponentUnsignedShort : kComponentUnsignedInt}}},
      {"values", {{"bufferView", values_view}}}};
  return b.AddZeroAccessor(n, kComponentFloat, "VEC3", std::move(sparse), std::move(lo),
                           std::move(hi));
}

bool AllFinite(const float* values, size_t count) {
  for (size_t i = 0; i < count; ++i)
    if (!std::isfinite(values[i])) return false;
  return true;
}

template <typename Vec>
bool AllFinite(const std::vector<Vec>& values) {
  return values.empty() || AllFinite(glm::value_ptr(values[0]), values.size() * Vec::length());
}

std::string CheckInputs(const Rig& rig, const Recording* recording) {
  const MeshData& mesh = *rig.mesh();
  if (!AllFinite(mesh.positions) || !AllFinite(mesh.normals) || !AllFinite(mesh.colors) ||
      !AllFinite(mesh.weights))
    return "mesh has a non-finite value";
  for (const MorphTarget& t : mesh.targets)
    if (!AllFinite(t.position_deltas) || !AllFinite(t.normal_deltas))
      return "morph target '" + t.name + "' has a non-finite value";
  if (!recording || recording->frame_count() == 0) return {};

  const Recording& r = *recording;
  const size_t frames = r.frame_count();
  if (r.morph_count != 0 && r.morph_count != rig.morph_names().size())
    return "recording has " + std::to_string(r.morph_count) + " weights per frame, rig has " +
           std::to_string(rig.morph_names().size()) + " morph targets";
  if (r.weights.size() != frames * r.morph_count)
    return "recording weights do not match frames x morph_count";
  if (r.transforms.size() != frames * r.bones.size())
    return "recording transforms do not match frames x bones";
  std::unordered_set<int32_t> seen;
  for (int32_t bone : r.bones) {
    if (bone < 0 || static_cast<size_t>(bone) >= rig.bones().size())
      return "recording bone index " + std::to_string(bone) + " is out of range";
    // Two channels on one node and path is a validator error (ANIMATION_DUPLICATE_TARGETS).
    if (!seen.insert(bone).second) return "recording lists bone " + std::to_string(bone) + " twice";
  }
  for (size_t i = 0; i < frames; ++i) {
    if (!std::isfinite(r.times[i]) || r.times[i] < 0.0f)
      return "recording time " + std::to_string(i) + " is negative or not finite";
    if (i > 0 && !(r.times[i] > r.times[i - 1]))
      return "recording times are not strictly increasing at frame " + std::to_string(i);
  }
  if (!AllFinite(r.weights.data(), r.weights.size())) return "recording has a non-finite weight";
  for (const Transform& t : r.transforms) {
    const glm::vec4 q(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w);
    if (!AllFinite(glm::value_ptr(t.translation), 3) || !AllFinite(glm::value_ptr(t.scale), 3) ||
        !AllFinite(glm::value_ptr(q), 4) || glm::length(q) == 0.0f)
      return "recording has an invalid bone transform";
  }
  return {};
}

glm::quat Normalized(const glm::quat& q) {
  const float length = glm::length(q);
  return length > 0.0f ? q / length : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

// The skin as the validator wants it: weights >= 0 summing to 1, a joint used at most once
// per vertex, and joint 0 in unused slots (ACCESSOR_JOINTS_INDEX_DUPLICATE is an error,
// ACCESSOR_JOINTS_USED_ZERO_WEIGHT a warning). Rig::Build does not insist on any of this.
void SanitizeSkin(const MeshData& mesh, std::vector<glm::u16vec4>* joints,
                  std::vector<glm::vec4>* weights) {
  const size_t n = mesh.vertex_count();
  joints->resize(n);
  weights->resize(n);
  for (size_t v = 0; v < n; ++v) {
    glm::u16vec4 j(0);
    glm::vec4 w(0.0f);
    int used = 0;
    for (int k = 0; k < 4; ++k) {
      const float weight = mesh.weights[v][k];
      if (!(weight > 0.0f)) continue;
      int slot = 0;
      while (slot < used && j[slot] != mesh.joints[v][k]) ++slot;
      if (slot == used) j[used++] = mesh.joints[v][k];
      w[slot] += weight;
    }
    const float sum = w.x + w.y + w.z + w.w;
    if (sum > 0.0f) {
      w /= sum;
    } else {
      w = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);  // an unweighted vertex follows the first bone
    }
    (*joints)[v] = j;
    (*weights)[v] = w;
  }
}

json NodeJson(const Bone& bone) {
  json node = {{"name", bone.name}};
  const Transform& t = bone.rest;
  if (t.translation != glm::vec3(0.0f)) node["translation"] = Vec3Json(t.translation);
  const glm::quat q = Normalized(t.rotation);
  if (q != glm::quat(1.0f, 0.0f, 0.0f, 0.0f))  // glTF order is x, y, z, w
    node["rotation"] = json::array({static_cast<double>(q.x), static_cast<double>(q.y),
                                    static_cast<double>(q.z), static_cast<double>(q.w)});
  if (t.scale != glm::vec3(1.0f)) node["scale"] = Vec3Json(t.scale);
  return node;
}

json BuildAnimation(BinaryBuilder& b, const Recording& r, int mesh_node) {
  const size_t frames = r.frame_count();
  const float t_min = r.times.front();
  const float t_max = r.times.back();
  // Animation data takes no bufferView target; sampler inputs must declare min/max.
  const int input = b.AddAccessor(r.times.data(), frames, sizeof(float), kComponentFloat, "SCALAR",
                                  kNoTarget, json::array({static_cast<double>(t_min)}),
                                  json::array({static_cast<double>(t_max)}));
  json samplers = json::array();
  json channels = json::array();
  auto add_channel = [&](int output, int node, const char* path) {
    samplers.push_back({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
    channels.push_back(
        {{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  };

  if (r.morph_count > 0) {
    const int output = b.AddAccessor(r.weights.data(), r.weights.size(), sizeof(float),
                                     kComponentFloat, "SCALAR", kNoTarget);
    add_channel(output, mesh_node, "weights");
  }
  const size_t bone_count = r.bones.size();
  std::vector<glm::vec3> translations(frames);
  std::vector<glm::quat> rotations(frames);
  std::vector<glm::vec3> scales(frames);
  for (size_t i = 0; i < bone_count; ++i) {
    for (size_t f = 0; f < frames; ++f) {
      const Transform& t = r.transforms[f * bone_count + i];
      translations[f] = t.translation;
      scales[f] = t.scale;
      glm::quat q = Normalized(t.rotation);
      // q and -q are the same rotation; keeping neighbours in one hemisphere stops players that
      // blend componentwise from spinning the long way round.
      if (f > 0 && glm::dot(q, rotations[f - 1]) < 0.0f) q = -q;
      rotations[f] = q;
    }
    const int node = r.bones[i];
    add_channel(AddVec3(b, translations, kNoTarget, false), node, "translation");
    std::vector<glm::vec4> xyzw(frames);  // glTF's component order
    for (size_t f = 0; f < frames; ++f)
      xyzw[f] = glm::vec4(rotations[f].x, rotations[f].y, rotations[f].z, rotations[f].w);
    add_channel(
        b.AddAccessor(xyzw.data(), frames, sizeof(glm::vec4), kComponentFloat, "VEC4", kNoTarget),
        node, "rotation");
    add_channel(AddVec3(b, scales, kNoTarget, false), node, "scale");
  }
  return {
      {"name", "enliven"}, {"samplers", std::move(samplers)}, {"channels", std::move(channels)}};
}

std::vector<uint8_t> Glb(const std::string& json_text, const std::vector<uint8_t>& bin) {
  auto padded = [](size_t size) { return (size + 3) / 4 * 4; };
  const size_t json_size = padded(json_text.size());
  const size_t bin_size = padded(bin.size());
  const size_t total = gltf::kGlbHeaderSize + gltf::kGlbChunkHeaderSize + json_size +
                       (bin.empty() ? 0 : gltf::kGlbChunkHeaderSize + bin_size);
  std::vector<uint8_t> out;
  if (total > std::numeric_limits<uint32_t>::max()) return out;  // GLB lengths are uint32
  out.reserve(total);
  auto put_u32 = [&](size_t value) {
    for (int shift = 0; shift < 32; shift += 8)
      out.push_back(static_cast<uint8_t>((value >> shift) & 0xFF));
  };
  put_u32(gltf::kGlbMagic);
  put_u32(gltf::kGlbVersion);
  put_u32(total);
  put_u32(json_size);
  put_u32(gltf::kGlbChunkJson);
  out.insert(out.end(), json_text.begin(), json_text.end());
  out.resize(out.size() + json_size - json_text.size(), ' ');  // the GLB spec pads JSON with spaces
  if (!bin.empty()) {
    put_u32(bin_size);
    put_u32(gltf::kGlbChunkBin);
    out.insert(out.end(), bin.begin(), bin.end());
    out.resize(out.size() + bin_size - bin.size(), 0);
  }
  return out;
}

}  // namespace

bool WriteGlbMemory(const Rig& rig, const Recording* recording, std::vector<uint8_t>* out,
                    std::string* error) {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!out) return fail("output buffer is null");
  if (!rig.mesh()) return fail("rig has no mesh to bake");
  const std::string why = CheckInputs(rig, recording);
  if (!why.empty()) return fail(why);

  const MeshData& mesh = *rig.mesh();
  const std::span<const Bone> bones = rig.bones();
  const size_t bone_count = bones.size();
  const size_t morph_count = rig.morph_names().size();
  const size_t vertex_count = mesh.vertex_count();
  BinaryBuilder b;

  // Geometry.
  json attributes;
  attributes["POSITION"] = AddVec3(b, mesh.positions, kTargetArrayBuffer, true);
  std::vector<glm::vec3> normals(vertex_count);
  for (size_t v = 0; v < vertex_count; ++v) {
    // The validator requires unit normals (ACCESSOR_VECTOR3_NON_UNIT).
    const float length = glm::length(mesh.normals[v]);
    normals[v] = length > 0.0f ? mesh.normals[v] / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  attributes["NORMAL"] = AddVec3(b, normals, kTargetArrayBuffer, false);
  if (!mesh.colors.empty()) {
    std::vector<glm::vec4> colors(vertex_count);
    for (size_t v = 0; v < vertex_count; ++v)  // glTF colours are normalized, 0..1
      colors[v] = glm::clamp(mesh.colors[v], glm::vec4(0.0f), glm::vec4(1.0f));
    attributes["COLOR_0"] = b.AddAccessor(colors.data(), vertex_count, sizeof(glm::vec4),
                                          kComponentFloat, "VEC4", kTargetArrayBuffer);
  }
  if (bone_count > 0) {
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> weights;
    SanitizeSkin(mesh, &joints, &weights);
    attributes["JOINTS_0"] = b.AddAccessor(joints.data(), vertex_count, sizeof(glm::u16vec4),
                                           kComponentUnsignedShort, "VEC4", kTargetArrayBuffer);
    attributes["WEIGHTS_0"] = b.AddAccessor(weights.data(), vertex_count, sizeof(glm::vec4),
                                            kComponentFloat, "VEC4", kTargetArrayBuffer);
  }
  json primitive = {
      {"attributes", std::move(attributes)},
      {"indices", b.AddAccessor(mesh.indices.data(), mesh.indices.size(), sizeof(uint32_t),
                                kComponentUnsignedInt, "SCALAR", kTargetElementArrayBuffer)},
      {"material", 0},
      {"mode", 4}};  // triangles
  if (morph_count > 0) {
    json targets = json::array();
    for (const MorphTarget& target : mesh.targets) {
      // POSITION min/max is required on morph targets too (glTF 2.0 spec, "Morph Targets").
      json t = {{"POSITION", AddMorphVec3(b, target.position_deltas, true)}};
      if (!target.normal_deltas.empty()) t["NORMAL"] = AddMorphVec3(b, target.normal_deltas, false);
      targets.push_back(std::move(t));
    }
    primitive["targets"] = std::move(targets);
  }

  const std::string mesh_name = rig.name().empty() ? std::string("enliven") : rig.name();
  const json zero_weights = json(std::vector<double>(morph_count, 0.0));
  json mesh_json = {{"name", mesh_name}, {"primitives", json::array({std::move(primitive)})}};
  if (morph_count > 0) {
    // Not in the core spec, but the convention three.js and Blender read target names from.
    mesh_json["extras"] = {
        {"targetNames",
         json(std::vector<std::string>(rig.morph_names().begin(), rig.morph_names().end()))}};
  }

  // Nodes: one per bone, same indices as the rig (so JOINTS_0 values are rig bone indices and
  // recording bone indices are node indices), then the mesh node.
  json nodes = json::array();
  std::vector<std::vector<int>> children(bone_count);
  std::vector<int> roots;
  for (size_t i = 0; i < bone_count; ++i) {
    if (bones[i].parent >= 0)
      children[bones[i].parent].push_back(static_cast<int>(i));
    else
      roots.push_back(static_cast<int>(i));
  }
  for (size_t i = 0; i < bone_count; ++i) {
    json node = NodeJson(bones[i]);
    if (!children[i].empty()) node["children"] = children[i];
    nodes.push_back(std::move(node));
  }
  const int mesh_node = static_cast<int>(bone_count);
  // The skinned mesh node sits at the scene root with no transform: the skin's joints alone
  // place it (glTF 2.0 spec, "Skins"; validator NODE_SKINNED_MESH_NON_ROOT / _LOCAL_TRANSFORM).
  json mesh_node_json = {{"name", mesh_name}, {"mesh", 0}};
  if (bone_count > 0) mesh_node_json["skin"] = 0;
  // Default weights go on the node only: on the mesh too they would be overridden (validator
  // info UNUSED_MESH_WEIGHTS).
  if (morph_count > 0) mesh_node_json["weights"] = zero_weights;
  nodes.push_back(std::move(mesh_node_json));

  // A skin's joints need a common root (validator SKIN_NO_COMMON_ROOT). A rig with several
  // root bones gets an identity node above them, marked so that the importer leaves it out.
  json scene_nodes = json::array();
  int skeleton = roots.empty() ? -1 : roots[0];
  if (roots.size() > 1) {
    skeleton = static_cast<int>(nodes.size());
    nodes.push_back({{"name", mesh_name + "_root"},
                     {"children", roots},
                     {"extras", {{gltf::kSyntheticRootMarker, true}}}});
    scene_nodes.push_back(skeleton);
  } else if (skeleton >= 0) {
    scene_nodes.push_back(skeleton);
  }
  scene_nodes.push_back(mesh_node);

  json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "Enliven"}}},
      {"scene", 0},
      {"scenes", json::array({{{"name", mesh_name}, {"nodes", std::move(scene_nodes)}}})},
      {"nodes", std::move(nodes)},
      {"meshes", json::array({std::move(mesh_json)})},
      {"materials", json::array({{{"name", "enliven_skin"},
                                  {"pbrMetallicRoughness",
                                   {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}},
                                    {"metallicFactor", 0.0},
                                    {"roughnessFactor", static_cast<double>(kRoughness)}}}}})},
  };

  if (bone_count > 0) {
    std::vector<glm::mat4> inverse_bind = rig.RestModelMatrices();
    for (glm::mat4& m : inverse_bind) {
      m = glm::inverse(m);
      // The bottom row of an affine inverse is exactly 0 0 0 1; make it so despite rounding.
      m[0][3] = m[1][3] = m[2][3] = 0.0f;
      m[3][3] = 1.0f;
    }
    json joints = json::array();
    for (size_t i = 0; i < bone_count; ++i) joints.push_back(i);
    json skin = {
        {"joints", std::move(joints)},
        {"inverseBindMatrices", b.AddAccessor(inverse_bind.data(), bone_count, sizeof(glm::mat4),
                                              kComponentFloat, "MAT4", kNoTarget)}};
    skin["skeleton"] = skeleton;
    doc["skins"] = json::array({std::move(skin)});
  }

  if (recording && recording->frame_count() > 0)
    doc["animations"] = json::array({BuildAnimation(b, *recording, mesh_node)});

  doc["buffers"] = json::array({{{"byteLength", b.bin().size()}}});
  doc["bufferViews"] = std::move(b.views());
  doc["accessors"] = std::move(b.accessors());

  // Replace, not throw, on invalid UTF-8 in a bone or morph name.
  const std::string text = doc.dump(-1, ' ', false, json::error_handler_t::replace);
  std::vector<uint8_t> glb = Glb(text, b.bin());
  if (glb.empty()) return fail("mesh and recording are too large for a GLB file (4 GiB)");
  *out = std::move(glb);
  return true;
}

bool WriteGlbFile(const Rig& rig, const Recording* recording, const std::string& path,
                  std::string* error) {
  std::vector<uint8_t> bytes;
  return WriteGlbMemory(rig, recording, &bytes, error) && gltf::WriteFileBytes(bytes, path, error);
}

}  // namespace enliven::animation
