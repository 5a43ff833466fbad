// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include <tiny_gltf.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string_view>
#include <unordered_set>
#include <utility>

#include "enliven/animation/gltf_io.h"
#include "gltf_glb.h"

namespace enliven::animation {
namespace {

// Extensions a file may list in extensionsRequired and still be read correctly. The importer
// reads only nodes, skins and morph-target names, so extensions that change shading, lights or
// accessor encodings it never decodes are harmless. Compression of buffers or images
// (EXT_meshopt_compression, KHR_draco_mesh_compression, KHR_texture_basisu, ...) is refused:
// the file promises nothing readable without it, and geometry import may come later.
bool SupportedRequiredExtension(std::string_view name) {
  constexpr std::string_view kMaterialsPrefix = "KHR_materials_";
  if (name.substr(0, kMaterialsPrefix.size()) == kMaterialsPrefix) return true;
  return name == "KHR_texture_transform" || name == "KHR_lights_punctual" ||
         name == "KHR_mesh_quantization";
}

// Read before tinygltf, which knows nothing of required extensions and may fail first with a
// less helpful message (a meshopt file's fallback buffer has no data, for instance). Returns
// the first unsupported extension, or empty. Unparseable JSON is left for tinygltf to report.
std::string FirstUnsupportedRequiredExtension(std::string_view json_text) {
  const nlohmann::json doc = nlohmann::json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_object()) return {};
  const auto it = doc.find("extensionsRequired");
  if (it == doc.end() || !it->is_array()) return {};
  for (const nlohmann::json& ext : *it) {
    if (!ext.is_string()) continue;
    const std::string& name = ext.get_ref<const std::string&>();
    if (!SupportedRequiredExtension(name)) return name;
  }
  return {};
}

// Images are never needed for a rig; skipping the decode saves time and keeps files whose
// images stb cannot read (webp, ktx2) loadable.
bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

// For memory loads: external URIs are refused instead of being resolved against the current
// directory, so the result depends only on the bytes given.
bool NoFileExists(const std::string&, void*) { return false; }
std::string SamePath(const std::string& path, void*) { return path; }
bool NoReadFile(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  if (err) *err += "external file '" + path + "' cannot be read when loading from memory\n";
  return false;
}
bool NoWriteFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

std::string Trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
    text.pop_back();
  return text;
}

std::vector<std::string> StringArray(const tinygltf::Value& object, const std::string& key) {
  std::vector<std::string> out;
  if (!object.IsObject() || !object.Has(key)) return out;
  const tinygltf::Value& array = object.Get(key);
  if (!array.IsArray()) return out;
  for (size_t i = 0; i < array.ArrayLen(); ++i) {
    const tinygltf::Value& item = array.Get(static_cast<int>(i));
    out.push_back(item.IsString() ? item.Get<std::string>() : std::string());
  }
  return out;
}

Transform NodeRest(const tinygltf::Node& node) {
  Transform t;
  if (node.matrix.size() == 16) {
    const glm::dmat4 m = glm::make_mat4(node.matrix.data());  // glTF matrices are column-major
    glm::dvec3 scale, translation, skew;
    glm::dvec4 perspective;
    glm::dquat rotation;
    if (glm::decompose(m, scale, rotation, translation, skew, perspective)) {
      t.translation = glm::vec3(translation);
      t.rotation = glm::quat(rotation);
      t.scale = glm::vec3(scale);
    } else {
      // Singular (a zero scale hides a node): keep what survives, the translation and the
      // column lengths, rather than refusing the file.
      t.translation = glm::vec3(m[3]);
      t.scale = glm::vec3(glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])),
                          glm::length(glm::dvec3(m[2])));
    }
  } else {
    if (node.translation.size() == 3)
      t.translation = glm::vec3(glm::make_vec3(node.translation.data()));
    if (node.rotation.size() == 4)  // glTF stores x, y, z, w; glm's constructor takes w first
      t.rotation =
          glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                    static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
    if (node.scale.size() == 3) t.scale = glm::vec3(glm::make_vec3(node.scale.data()));
  }
  // Exporters write quaternions rounded to a few digits; Rig::Build wants unit length.
  const float length = glm::length(t.rotation);
  if (std::isfinite(length) && length > 0.0f) t.rotation /= length;
  return t;
}

// Which nodes become bones: every skin's joints plus their ancestors (so each bone's parent
// chain is complete) except the root Enliven's exporter adds above several root bones; else
// the nodes of the default scene; else all nodes.
std::vector<bool> SelectBoneNodes(const tinygltf::Model& model, const std::vector<int>& parent) {
  const size_t n = model.nodes.size();
  std::vector<bool> is_bone(n, false);
  if (!model.skins.empty()) {
    std::unordered_set<int> joints;
    for (const tinygltf::Skin& skin : model.skins) {
      for (int joint : skin.joints) {
        joints.insert(joint);
        // The step bound stops a malformed file's parent cycle from looping forever.
        for (size_t steps = 0; joint >= 0 && static_cast<size_t>(joint) < n && steps <= n;
             ++steps) {
          if (is_bone[joint]) break;
          is_bone[joint] = true;
          joint = parent[joint];
        }
      }
    }
    for (size_t i = 0; i < n; ++i)
      if (is_bone[i] && !joints.count(static_cast<int>(i)) && model.nodes[i].extras.IsObject() &&
          model.nodes[i].extras.Has(gltf::kSyntheticRootMarker))
        is_bone[i] = false;
    return is_bone;
  }
  int scene = model.defaultScene;
  if (scene < 0 || static_cast<size_t>(scene) >= model.scenes.size())
    scene = model.scenes.empty() ? -1 : 0;
  if (scene < 0) return std::vector<bool>(n, true);
  std::vector<int> stack(model.scenes[scene].nodes.rbegin(), model.scenes[scene].nodes.rend());
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    if (node < 0 || static_cast<size_t>(node) >= n || is_bone[node]) continue;
    is_bone[node] = true;
    for (auto it = model.nodes[node].children.rbegin(); it != model.nodes[node].children.rend();
         ++it)
      stack.push_back(*it);
  }
  return is_bone;
}

std::vector<Bone> ReadBones(const tinygltf::Model& model) {
  const size_t n = model.nodes.size();
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i)
    for (int child : model.nodes[i].children)
      if (child >= 0 && static_cast<size_t>(child) < n && static_cast<size_t>(child) != i &&
          parent[child] < 0)
        parent[child] = static_cast<int>(i);

  const std::vector<bool> is_bone = SelectBoneNodes(model, parent);
  std::vector<int> node_to_bone(n, -1);
  std::vector<size_t> bone_nodes;
  for (size_t i = 0; i < n; ++i) {
    if (!is_bone[i]) continue;
    node_to_bone[i] = static_cast<int>(bone_nodes.size());
    bone_nodes.push_back(i);
  }

  auto base_name = [&](size_t node) {
    return model.nodes[node].name.empty() ? "node_" + std::to_string(node) : model.nodes[node].name;
  };
  // Rig::Build refuses duplicate names. The first node (in file order) keeps a repeated name;
  // later ones get their node index appended, never colliding with any name in the file.
  std::unordered_set<std::string> file_names;
  for (size_t node : bone_nodes) file_names.insert(base_name(node));
  std::unordered_set<std::string> used;

  std::vector<Bone> bones;
  bones.reserve(bone_nodes.size());
  for (size_t node : bone_nodes) {
    Bone bone;
    bone.name = base_name(node);
    if (used.count(bone.name)) {
      const std::string suffix = "_" + std::to_string(node);
      std::string candidate = bone.name + suffix;
      while (used.count(candidate) || file_names.count(candidate)) candidate += suffix;
      bone.name = std::move(candidate);
    }
    used.insert(bone.name);
    // Nearest ancestor that is a bone: the direct parent, but for the exporter's synthetic
    // root (left out, so its children become roots).
    int up = parent[node];
    for (size_t steps = 0; up >= 0 && node_to_bone[up] < 0 && steps <= n; ++steps) up = parent[up];
    bone.parent = up >= 0 ? node_to_bone[up] : -1;
    bone.rest = NodeRest(model.nodes[node]);
    bone.node = static_cast<int32_t>(node);
    bones.push_back(std::move(bone));
  }
  return bones;
}

// The rig morph name of each target of `mesh`: from mesh.extras.targetNames (Blender,
// three.js), else the first primitive's extras.targetNames (VRM 0.x exporters), else the
// POSITION accessor's name, else "target_<i>".
std::vector<std::string> TargetNames(const tinygltf::Model& model, const tinygltf::Mesh& mesh) {
  std::vector<std::string> out;
  if (mesh.primitives.empty()) return out;
  const tinygltf::Primitive& primitive = mesh.primitives[0];
  std::vector<std::string> target_names = StringArray(mesh.extras, "targetNames");
  if (target_names.empty()) target_names = StringArray(primitive.extras, "targetNames");
  for (size_t i = 0; i < primitive.targets.size(); ++i) {
    std::string name = i < target_names.size() ? target_names[i] : std::string();
    if (name.empty()) {
      const auto position = primitive.targets[i].find("POSITION");
      if (position != primitive.targets[i].end() && position->second >= 0 &&
          static_cast<size_t>(position->second) < model.accessors.size())
        name = model.accessors[position->second].name;
    }
    if (name.empty()) name = "target_" + std::to_string(i);
    out.push_back(std::move(name));
  }
  return out;
}

// One morph per unique name across all meshes (the same target list on several meshes is
// one morph, and its weight drives all of them).
std::vector<std::string> ReadMorphNames(const tinygltf::Model& model) {
  std::vector<std::string> names;
  std::unordered_set<std::string> seen;
  for (const tinygltf::Mesh& mesh : model.meshes)
    for (std::string& name : TargetNames(model, mesh))
      if (seen.insert(name).second) names.push_back(std::move(name));
  return names;
}

// The nodes that show morph targets, for the binding report and the bake.
std::vector<MorphMesh> ReadMorphMeshes(const tinygltf::Model& model,
                                       const std::vector<Bone>& bones) {
  const size_t n = model.nodes.size();
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i)
    for (int child : model.nodes[i].children)
      if (child >= 0 && static_cast<size_t>(child) < n && parent[child] < 0)
        parent[child] = static_cast<int>(i);
  std::vector<int> bone_of_node(n, -1);
  for (size_t b = 0; b < bones.size(); ++b)
    if (bones[b].node >= 0 && static_cast<size_t>(bones[b].node) < n)
      bone_of_node[bones[b].node] = static_cast<int>(b);
  std::vector<MorphMesh> out;
  for (size_t i = 0; i < n; ++i) {
    const tinygltf::Node& node = model.nodes[i];
    if (node.mesh < 0 || static_cast<size_t>(node.mesh) >= model.meshes.size()) continue;
    MorphMesh m;
    m.targets = TargetNames(model, model.meshes[node.mesh]);
    if (m.targets.empty()) continue;
    m.node = node.name;
    m.node_index = static_cast<int32_t>(i);
    m.mesh_index = node.mesh;
    m.skinned = node.skin >= 0;
    if (!m.skinned) {
      int up = parent[i];
      for (size_t steps = 0; up >= 0 && bone_of_node[up] < 0 && steps <= n; ++steps)
        up = parent[up];
      if (up >= 0) m.attached_bone = bones[bone_of_node[up]].name;
    }
    out.push_back(std::move(m));
  }
  return out;
}

bool LoadFromBytes(std::span<const uint8_t> bytes, const std::string* base_dir,
                   const std::string& source, std::string rig_name, const std::string& path,
                   RigDesc* out,
                   std::string* error, GltfErrorKind* kind) {
  auto fail = [&](const std::string& message, GltfErrorKind what = GltfErrorKind::kInvalid) {
    if (error) *error = source + ": " + message;
    if (kind) *kind = what;
    return false;
  };
  if (kind) *kind = GltfErrorKind::kNone;
  if (!out) return fail("output rig description is null");
  if (bytes.empty()) return fail("no data");
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    return fail("larger than 4 GiB, which tinygltf cannot read");

  const bool binary = gltf::IsGlb(bytes);
  std::string_view json_text;
  if (binary) {
    json_text = gltf::GlbJsonChunk(bytes).value_or(std::string_view());
  } else {
    json_text = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  const std::string unsupported = FirstUnsupportedRequiredExtension(json_text);
  if (!unsupported.empty())
    return fail("requires the glTF extension '" + unsupported +
                    "', which the Enliven importer does not support",
                GltfErrorKind::kUnsupported);

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&SkipImage, nullptr);
  if (!base_dir)
    loader.SetFsCallbacks({&NoFileExists, &SamePath, &NoReadFile, &NoWriteFile, nullptr});
  tinygltf::Model model;
  std::string err;
  std::string warn;
  const unsigned int length = static_cast<unsigned int>(bytes.size());
  const std::string dir = base_dir ? *base_dir : std::string();
  const bool loaded =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), length, dir)
             : loader.LoadASCIIFromString(&model, &err, &warn,
                                          reinterpret_cast<const char*>(bytes.data()), length, dir);
  if (!loaded) {
    err = Trimmed(std::move(err));
    return fail(std::string(binary ? "not a readable binary glTF 2.0 file"
                                   : "not a readable glTF 2.0 file") +
                (err.empty() ? std::string() : ": " + err));
  }

  RigDesc desc;
  desc.name = std::move(rig_name);
  desc.bones = ReadBones(model);
  desc.morph_names = ReadMorphNames(model);
  desc.source.path = path;
  desc.source.format = RigFormat::kGltf;
  if (model.extensions.count("VRMC_vrm")) desc.source.format = RigFormat::kVrm1;
  else if (model.extensions.count("VRM")) desc.source.format = RigFormat::kVrm0;
  desc.source.morph_meshes = ReadMorphMeshes(model, desc.bones);
  desc.source.extensions_used = model.extensionsUsed;
  *out = std::move(desc);
  return true;
}

}  // namespace

bool LoadRigDescFromGltfFile(const std::string& path, RigDesc* out, std::string* error,
                             GltfErrorKind* kind) {
  const std::string source = "glTF file '" + path + "'";
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    if (error) *error = source + ": cannot be opened";
    if (kind) *kind = GltfErrorKind::kIo;
    return false;
  }
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                                   std::istreambuf_iterator<char>());
  if (file.bad()) {
    if (error) *error = source + ": read error";
    if (kind) *kind = GltfErrorKind::kIo;
    return false;
  }
  const std::filesystem::path fs_path(path);
  // External buffers (a .gltf's .bin) are found next to the file; "" means the current folder.
  const std::string base_dir = fs_path.parent_path().string();
  std::string rig_name = fs_path.stem().string();
  if (rig_name.empty()) rig_name = "gltf";
  return LoadFromBytes(bytes, &base_dir, source, std::move(rig_name), path, out, error, kind);
}

bool LoadRigDescFromGltfMemory(std::span<const uint8_t> bytes, RigDesc* out, std::string* error,
                               GltfErrorKind* kind) {
  return LoadFromBytes(bytes, nullptr, "glTF data in memory", "gltf", std::string(), out, error,
                       kind);
}

}  // namespace enliven::animation
