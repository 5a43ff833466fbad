// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <iterator>
#include <limits>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <unordered_set>
#include <utility>

#include "enliven/animation/gltf_io.h"
#include "gltf_glb.h"
#include "gltf_load.h"
#include "meshopt_decode.h"
#include "vrm_import.h"

namespace enliven::animation {
namespace {

using gltf::Failure;

// ---------------------------------------------------------------------------------------
// Required extensions. Binding reads only nodes, skins and names, so no extension stops it;
// these are the ones whose effect the importer knows (decodes, or knows binding does not
// need). Any other required extension is noted and the file is read anyway.
bool KnownExtension(std::string_view name) {
  constexpr std::string_view kPrefixes[] = {"KHR_materials_", "VRMC_"};
  for (std::string_view prefix : kPrefixes)
    if (name.substr(0, prefix.size()) == prefix) return true;
  constexpr std::string_view kNames[] = {"KHR_mesh_quantization",
                                         "KHR_texture_basisu",
                                         "EXT_texture_webp",
                                         "EXT_texture_avif",
                                         "KHR_texture_transform",
                                         "KHR_lights_punctual",
                                         "EXT_mesh_gpu_instancing",
                                         "KHR_draco_mesh_compression",
                                         "EXT_meshopt_compression",
                                         "KHR_xmp_json_ld",
                                         "VRM"};
  return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

void NoteExtensions(const nlohmann::json& doc, std::vector<std::string>* notes) {
  std::unordered_set<std::string> noted;
  for (const char* list : {"extensionsRequired", "extensionsUsed"}) {
    const auto it = doc.find(list);
    if (it == doc.end() || !it->is_array()) continue;
    const bool required = std::string_view(list) == "extensionsRequired";
    for (const nlohmann::json& ext : *it) {
      if (!ext.is_string()) continue;
      const std::string& name = ext.get_ref<const std::string&>();
      if (!noted.insert(name).second) continue;
      if (name == "KHR_draco_mesh_compression")
        notes->push_back(name + ": geometry not decoded, not needed to bind");
      else if (required && !KnownExtension(name))
        notes->push_back("requires extension " + name +
                         ", which Enliven does not decode; binding uses nodes and names only");
    }
  }
}

// ---------------------------------------------------------------------------------------
// The container (glTF 2.0 spec, 4.4 "GLB File Format Specification").

struct Container {
  std::string_view json;
  bool binary = false;
  bool has_bin = false;
  std::span<const uint8_t> bin;
};

std::optional<Failure> ReadGlb(std::span<const uint8_t> bytes, Container* out) {
  using gltf::kGlbChunkHeaderSize;
  using gltf::kGlbHeaderSize;
  using gltf::ReadU32;
  const auto invalid = [](std::string m) {
    return std::optional<Failure>(Failure{GltfErrorKind::kInvalid, std::move(m)});
  };
  const std::string size = std::to_string(bytes.size());
  if (bytes.size() < kGlbHeaderSize + kGlbChunkHeaderSize)
    return invalid("truncated GLB: " + size + " bytes, shorter than the 20-byte header");
  const uint32_t version = ReadU32(bytes, 4);
  if (version != gltf::kGlbVersion)
    return invalid("GLB container version " + std::to_string(version) + ", not 2");
  const size_t total = ReadU32(bytes, 8);
  if (total > bytes.size())
    return invalid("truncated GLB: the header says " + std::to_string(total) +
                   " bytes, the data has " + size);
  // Bytes past the declared length are not part of the file; chunks must end inside it.
  const std::span<const uint8_t> glb = bytes.first(total);
  size_t offset = kGlbHeaderSize;
  bool first = true;
  while (offset < glb.size()) {
    if (glb.size() - offset < kGlbChunkHeaderSize)
      return invalid("truncated GLB: a chunk header at byte " + std::to_string(offset) +
                     " runs past the end (" + std::to_string(glb.size()) + " bytes)");
    const size_t length = ReadU32(glb, offset);
    const uint32_t type = ReadU32(glb, offset + 4);
    const size_t begin = offset + kGlbChunkHeaderSize;
    if (length > glb.size() - begin)
      return invalid("truncated GLB: the chunk at byte " + std::to_string(offset) + " claims " +
                     std::to_string(length) + " bytes, past the end (" +
                     std::to_string(glb.size()) + " bytes)");
    if (first && type != gltf::kGlbChunkJson) return invalid("GLB whose first chunk is not JSON");
    if (first) {
      out->json = std::string_view(reinterpret_cast<const char*>(glb.data() + begin), length);
    } else if (type == gltf::kGlbChunkBin && !out->has_bin) {
      out->has_bin = true;
      out->bin = glb.subspan(begin, length);
    }  // Other chunk types are to be ignored (spec 4.4.3.1).
    first = false;
    offset = begin + length;
  }
  if (first) return invalid("GLB without a JSON chunk");
  out->binary = true;
  return std::nullopt;
}

// tinygltf's and nlohmann's parsers and tinygltf's Value conversion recurse per nesting
// level, so a file of a million '[' would exhaust the stack. No glTF or VRM member nests
// more than about a dozen levels deep.
constexpr size_t kMaxJsonDepth = 256;

std::optional<size_t> JsonDepthPast(std::string_view text, size_t limit) {
  size_t depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      if (++depth > limit) return i;
    } else if ((c == '}' || c == ']') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

std::optional<Failure> ParseJson(std::string_view text, bool binary, nlohmann::json* doc) {
  const auto invalid = [](std::string m) {
    return std::optional<Failure>(Failure{GltfErrorKind::kInvalid, std::move(m)});
  };
  size_t start = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") start = 3;  // a UTF-8 byte order mark
  while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start]))) ++start;
  if (start == text.size())
    return invalid(binary ? "GLB with an empty JSON chunk" : "only white space, no JSON");
  if (text[start] != '{')
    return invalid(binary ? "GLB whose JSON chunk is not a JSON object"
                          : "not a glTF file: neither the GLB magic 'glTF' nor a JSON object");
  if (const auto at = JsonDepthPast(text, kMaxJsonDepth))
    return invalid("JSON nested more than " + std::to_string(kMaxJsonDepth) +
                   " levels deep (at byte " + std::to_string(*at) + ")");
  try {
    *doc = nlohmann::json::parse(text.substr(start));
  } catch (const nlohmann::json::parse_error& e) {
    return invalid(std::string("not valid JSON: ") + e.what());
  }
  if (!doc->is_object()) return invalid("the JSON is not an object");
  // glTF 2.0 spec 3.2 "Asset": version is "<major>.<minor>"; a reader refuses other majors.
  const auto asset = doc->find("asset");
  if (asset == doc->end() || !asset->is_object())
    return invalid("no asset object, so not a glTF 2.0 file");
  const auto version = asset->find("version");
  if (version == asset->end() || !version->is_string())
    return invalid("asset.version is missing or not a string");
  const std::string& v = version->get_ref<const std::string&>();
  if (v.size() < 3 || v[0] != '2' || v[1] != '.' ||
      !std::all_of(v.begin() + 2, v.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return invalid("asset.version is '" + v + "'; only glTF 2.x files are read");
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------
// tinygltf sees the file as JSON text, always: the GLB's BIN chunk and the buffers that
// EXT_meshopt_compression leaves without data (which tinygltf 2.7 refuses) get synthetic
// URIs that the file-system callbacks below answer, and images get one that is never read
// (binding needs no pixels, and skipping the read keeps big textures off the load).

// The prefix cannot be a relative file name a real file would use by accident: in a URI a
// ':' before any '/' starts a scheme, and the only scheme glTF defines is "data:" (RFC 3986
// section 4.2; glTF 2.0 spec 2.8 "URIs"), which tinygltf decodes without asking us.
constexpr std::string_view kSynthetic = "enliven-synthetic:";
constexpr std::string_view kSyntheticBin = "bin/";      // + byteLength: the BIN chunk
constexpr std::string_view kSyntheticZeros = "zeros/";  // + byteLength: a fallback buffer
constexpr std::string_view kSyntheticImage = "image";   // never read

// A decompressed buffer is bounded by what the compressed bytes can hold; a claim beyond
// this is a malformed or hostile file (the largest game characters decode to ~200 MB).
constexpr uint64_t kMaxFallbackBytes = uint64_t{1} << 30;

struct FsContext {
  const std::string* base_dir = nullptr;  // null for memory loads: no real files are read
  std::span<const uint8_t> bin;
};

std::optional<std::string_view> SyntheticPart(const std::string& path) {
  const size_t at = path.rfind(kSynthetic);
  if (at == std::string::npos) return std::nullopt;
  return std::string_view(path).substr(at + kSynthetic.size());
}

std::optional<size_t> SyntheticLength(std::string_view part, std::string_view kind) {
  if (part.substr(0, kind.size()) != kind) return std::nullopt;
  size_t n = 0;
  const std::string_view digits = part.substr(kind.size());
  if (digits.empty()) return std::nullopt;
  for (char c : digits) {
    if (c < '0' || c > '9' || n > (std::numeric_limits<size_t>::max() - 9) / 10)
      return std::nullopt;
    n = n * 10 + static_cast<size_t>(c - '0');
  }
  return n;
}

bool FsFileExists(const std::string& path, void* user) {
  const auto* context = static_cast<const FsContext*>(user);
  if (const auto part = SyntheticPart(path)) return *part != kSyntheticImage;
  if (!context->base_dir) return false;
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && !ec;
}

std::string FsExpand(const std::string& path, void*) { return path; }

bool FsReadFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                void* user) {
  const auto* context = static_cast<const FsContext*>(user);
  if (const auto part = SyntheticPart(path)) {
    if (const auto n = SyntheticLength(*part, kSyntheticBin)) {
      if (*n > context->bin.size()) {
        if (err)
          *err += "buffer 0 claims " + std::to_string(*n) + " bytes, the GLB BIN chunk has " +
                  std::to_string(context->bin.size());
        return false;
      }
      out->assign(context->bin.begin(), context->bin.begin() + static_cast<std::ptrdiff_t>(*n));
      return true;
    }
    if (const auto n = SyntheticLength(*part, kSyntheticZeros)) {
      out->assign(*n, 0);
      return true;
    }
    return false;
  }
  if (!context->base_dir) {
    if (err) *err += "external file '" + path + "' cannot be read when loading from memory";
    return false;
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    if (err) *err += std::strerror(errno);
    return false;
  }
  out->assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  if (file.bad()) {
    if (err) *err += "read error";
    return false;
  }
  return true;
}

bool FsWriteFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

// Rewrites `doc` as described above. `synthetic_fallback[i]` says buffer i was given zeros to
// be decoded into.
std::optional<Failure> AddSyntheticUris(const Container& container, nlohmann::json* doc,
                                        std::vector<bool>* synthetic_fallback) {
  const auto invalid = [](std::string m) {
    return std::optional<Failure>(Failure{GltfErrorKind::kInvalid, std::move(m)});
  };
  const auto buffers = doc->find("buffers");
  if (buffers != doc->end() && buffers->is_array()) {
    synthetic_fallback->assign(buffers->size(), false);
    for (size_t i = 0; i < buffers->size(); ++i) {
      nlohmann::json& buffer = (*buffers)[i];
      if (!buffer.is_object()) continue;
      // An empty uri is read as none, as tinygltf's GLB path did (some exporters write "").
      const auto uri = buffer.find("uri");
      if (uri != buffer.end() && !(uri->is_string() && uri->get_ref<const std::string&>().empty()))
        continue;
      const auto length = buffer.find("byteLength");
      if (length == buffer.end() || !length->is_number_unsigned())
        return invalid("buffer " + std::to_string(i) + " has no valid byteLength");
      const uint64_t bytes = length->get<uint64_t>();
      const auto ext = buffer.find("extensions");
      bool fallback = false;  // {"EXT_meshopt_compression": {"fallback": true}}
      if (ext != buffer.end() && ext->is_object()) {
        const auto meshopt = ext->find("EXT_meshopt_compression");
        if (meshopt != ext->end() && meshopt->is_object()) {
          const auto flag = meshopt->find("fallback");
          fallback = flag != meshopt->end() && flag->is_boolean() && flag->get<bool>();
        }
      }
      if (fallback) {
        if (bytes > kMaxFallbackBytes)
          return invalid("buffer " + std::to_string(i) +
                         " (EXT_meshopt_compression fallback) "
                         "claims " +
                         std::to_string(bytes) + " bytes, more than the " +
                         std::to_string(kMaxFallbackBytes >> 20) + " MiB limit");
        buffer["uri"] =
            std::string(kSynthetic) + std::string(kSyntheticZeros) + std::to_string(bytes);
        (*synthetic_fallback)[i] = true;
      } else if (container.binary && i == 0) {
        // Only the first buffer may be the BIN chunk (spec 4.4.3.3).
        if (!container.has_bin)
          return invalid("buffer 0 refers to the GLB BIN chunk, which the file lacks");
        if (bytes > container.bin.size())
          return invalid("truncated GLB: buffer 0 claims " + std::to_string(bytes) +
                         " bytes, the BIN chunk has " + std::to_string(container.bin.size()));
        buffer["uri"] =
            std::string(kSynthetic) + std::string(kSyntheticBin) + std::to_string(bytes);
      } else {
        return invalid("buffer " + std::to_string(i) + " has no uri and no data");
      }
    }
  }
  const auto images = doc->find("images");
  if (images != doc->end() && images->is_array())
    for (nlohmann::json& image : *images)
      if (image.is_object() && image.contains("uri"))
        image["uri"] = std::string(kSynthetic) + std::string(kSyntheticImage);
  return std::nullopt;
}

// Images are never needed for a rig (and with the synthetic URIs above only bufferView
// images reach here); skipping the decode keeps files whose images stb cannot read (webp,
// ktx2) loadable.
bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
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
      // Appended, not "_" + to_string: GCC 12 warns a false -Wrestrict on that form here.
      std::string suffix = "_";
      suffix += std::to_string(node);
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
      // A node that is itself a bone (files without skins make every scene node one) moves
      // with that bone.
      int up = static_cast<int>(i);
      for (size_t steps = 0; up >= 0 && bone_of_node[up] < 0 && steps <= n; ++steps)
        up = parent[up];
      if (up >= 0) m.attached_bone = bones[bone_of_node[up]].name;
    }
    out.push_back(std::move(m));
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Index checks. tinygltf 2.7 parses indices but checks none of them, and the readers above
// index arrays with them; a node hierarchy must be a forest (glTF 2.0 spec 3.5.3: "no node
// may be a direct descendant of more than one node", and no cycles).

std::optional<Failure> CheckIndices(const tinygltf::Model& model) {
  const auto invalid = [](std::string m) {
    return std::optional<Failure>(Failure{GltfErrorKind::kInvalid, std::move(m)});
  };
  const auto out_of_range = [](const std::string& what, int index, size_t count,
                               const char* array) {
    return what + " " + std::to_string(index) + ", but the file has " + std::to_string(count) +
           " " + array;
  };
  const size_t n = model.nodes.size();
  const auto in = [](int index, size_t count) {
    return index >= 0 && static_cast<size_t>(index) < count;
  };
  if (model.defaultScene >= 0 && !in(model.defaultScene, model.scenes.size()))
    return invalid(out_of_range("scene is", model.defaultScene, model.scenes.size(), "scenes"));
  for (size_t s = 0; s < model.scenes.size(); ++s)
    for (int node : model.scenes[s].nodes)
      if (!in(node, n))
        return invalid(
            out_of_range("scene " + std::to_string(s) + " lists node", node, n, "nodes"));
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i) {
    const tinygltf::Node& node = model.nodes[i];
    const std::string name = "node " + std::to_string(i);
    for (int child : node.children) {
      if (!in(child, n)) return invalid(out_of_range(name + " lists child", child, n, "nodes"));
      if (static_cast<size_t>(child) == i) return invalid(name + " is its own child");
      if (parent[child] >= 0)
        return invalid("node " + std::to_string(child) + " is a child of both node " +
                       std::to_string(parent[child]) + " and node " + std::to_string(i));
      parent[child] = static_cast<int>(i);
    }
    if (node.mesh != -1 && !in(node.mesh, model.meshes.size()))
      return invalid(out_of_range(name + " has mesh", node.mesh, model.meshes.size(), "meshes"));
    if (node.skin != -1 && !in(node.skin, model.skins.size()))
      return invalid(out_of_range(name + " has skin", node.skin, model.skins.size(), "skins"));
  }
  // With one parent each, a cycle is a parent chain longer than the node count. Walking up
  // from every node with a colour per walk keeps this linear.
  std::vector<size_t> walk(n, 0);
  for (size_t i = 0; i < n; ++i) {
    for (int up = static_cast<int>(i); up >= 0 && walk[up] != i + 1; up = parent[up]) {
      if (walk[up] != 0) break;  // reached a chain already known to end at a root
      walk[up] = i + 1;
      if (parent[up] >= 0 && walk[parent[up]] == i + 1)
        return invalid("the node hierarchy has a cycle through node " + std::to_string(up));
    }
  }
  for (size_t s = 0; s < model.skins.size(); ++s) {
    const tinygltf::Skin& skin = model.skins[s];
    const std::string name = "skin " + std::to_string(s);
    for (int joint : skin.joints)
      if (!in(joint, n)) return invalid(out_of_range(name + " lists joint", joint, n, "nodes"));
    if (skin.skeleton != -1 && !in(skin.skeleton, n))
      return invalid(out_of_range(name + " has skeleton", skin.skeleton, n, "nodes"));
    if (skin.inverseBindMatrices != -1 && !in(skin.inverseBindMatrices, model.accessors.size()))
      return invalid(out_of_range(name + " has inverseBindMatrices", skin.inverseBindMatrices,
                                  model.accessors.size(), "accessors"));
  }
  for (size_t a = 0; a < model.accessors.size(); ++a) {
    const int view = model.accessors[a].bufferView;
    if (view != -1 && !in(view, model.bufferViews.size()))
      return invalid(out_of_range("accessor " + std::to_string(a) + " has bufferView", view,
                                  model.bufferViews.size(), "bufferViews"));
  }
  for (size_t v = 0; v < model.bufferViews.size(); ++v) {
    const int buffer = model.bufferViews[v].buffer;
    if (!in(buffer, model.buffers.size()))
      return invalid(out_of_range("bufferView " + std::to_string(v) + " has buffer", buffer,
                                  model.buffers.size(), "buffers"));
  }
  for (size_t m = 0; m < model.meshes.size(); ++m)
    for (const tinygltf::Primitive& primitive : model.meshes[m].primitives)
      for (const auto& target : primitive.targets)
        for (const auto& [attribute, accessor] : target)
          if (!in(accessor, model.accessors.size()))
            return invalid(out_of_range(
                "mesh " + std::to_string(m) + " has a " + attribute + " morph target with accessor",
                accessor, model.accessors.size(), "accessors"));
  return std::nullopt;
}

}  // namespace

std::optional<Failure> gltf::LoadModel(std::span<const uint8_t> bytes, const std::string* base_dir,
                                       tinygltf::Model* out, std::vector<std::string>* out_notes) {
  const auto invalid = [](std::string m) {
    return std::optional<Failure>(Failure{GltfErrorKind::kInvalid, std::move(m)});
  };
  if (bytes.empty()) return invalid("empty (0 bytes)");
  if (bytes.size() > std::numeric_limits<uint32_t>::max())
    return invalid("larger than 4 GiB, the most a glTF file can be");

  Container container;
  if (gltf::IsGlb(bytes)) {
    if (auto failure = ReadGlb(bytes, &container)) return failure;
  } else {
    container.json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  nlohmann::json doc;
  if (auto failure = ParseJson(container.json, container.binary, &doc)) return failure;
  std::vector<std::string> notes;
  NoteExtensions(doc, &notes);
  // tinygltf drops an extension whose value is not an object; say so for the VRM ones,
  // which would otherwise vanish without a word.
  if (const auto ext = doc.find("extensions"); ext != doc.end() && ext->is_object())
    for (const char* vrm : {"VRMC_vrm", "VRM"})
      if (const auto it = ext->find(vrm); it != ext->end() && !it->is_object())
        notes.push_back(std::string(vrm) + ": the extension is not an object; nothing read");
  std::vector<bool> synthetic_fallback;
  if (auto failure = AddSyntheticUris(container, &doc, &synthetic_fallback)) return failure;
  // Invalid UTF-8 in a name is replaced rather than thrown on: the names are for people.
  const std::string json_text = doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  doc = nlohmann::json();  // the text is what tinygltf reads; free the tree before it does

  FsContext context;
  context.base_dir = base_dir;
  context.bin = container.bin;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&SkipImage, nullptr);
  loader.SetFsCallbacks({&FsFileExists, &FsExpand, &FsReadFile, &FsWriteFile, &context});
  tinygltf::Model model;
  std::string err;
  std::string warn;
  if (!loader.LoadASCIIFromString(&model, &err, &warn, json_text.data(),
                                  static_cast<unsigned int>(json_text.size()),
                                  base_dir ? *base_dir : std::string())) {
    err = Trimmed(std::move(err));
    return invalid("not a readable glTF 2.0 file" + (err.empty() ? std::string() : ": " + err));
  }
  if (auto failure = CheckIndices(model)) return failure;
  if (std::find(synthetic_fallback.begin(), synthetic_fallback.end(), true) !=
      synthetic_fallback.end()) {
    std::string why;
    size_t decoded = 0;
    if (!gltf::DecodeMeshoptBufferViews(&model, synthetic_fallback, &why, &decoded))
      return invalid(why);
    notes.push_back("EXT_meshopt_compression: decoded (" + std::to_string(decoded) +
                    " bufferViews)");
  }
  *out = std::move(model);
  *out_notes = std::move(notes);
  return std::nullopt;
}

namespace {

std::optional<Failure> Load(std::span<const uint8_t> bytes, const std::string* base_dir,
                            std::string rig_name, const std::string& path, RigDesc* out) {
  tinygltf::Model model;
  std::vector<std::string> notes;
  if (auto failure = gltf::LoadModel(bytes, base_dir, &model, &notes)) return failure;

  RigDesc desc;
  desc.name = std::move(rig_name);
  desc.bones = ReadBones(model);
  desc.morph_names = ReadMorphNames(model);
  desc.source.path = path;
  desc.source.format = RigFormat::kGltf;
  desc.source.morph_meshes = ReadMorphMeshes(model, desc.bones);
  desc.source.extensions_used = model.extensionsUsed;
  desc.source.notes = std::move(notes);
  std::vector<std::vector<std::string>> mesh_targets;
  mesh_targets.reserve(model.meshes.size());
  for (const tinygltf::Mesh& mesh : model.meshes) mesh_targets.push_back(TargetNames(model, mesh));
  gltf::ReadVrm(model, desc.bones, mesh_targets, &desc.source);
  *out = std::move(desc);
  return std::nullopt;
}

// Runs `load` and turns every way it can fail, exceptions included, into a message and kind:
// nothing is thrown to the caller (the C API calls this).
template <typename LoadFn>
bool Guarded(const std::string& source, std::string* error, GltfErrorKind* kind, LoadFn&& load) {
  std::optional<Failure> failure;
  try {
    failure = load();
  } catch (const std::bad_alloc&) {
    failure = Failure{GltfErrorKind::kOutOfMemory, "out of memory while reading"};
  } catch (const std::exception& e) {
    failure = Failure{GltfErrorKind::kInvalid, std::string("could not be read: ") + e.what()};
  } catch (...) {
    failure = Failure{GltfErrorKind::kInvalid, "could not be read (unknown error)"};
  }
  if (kind) *kind = failure ? failure->kind : GltfErrorKind::kNone;
  if (failure && error) {
    try {
      *error = source + ": " + failure->message;
    } catch (...) {  // no memory even for the message: leave what the caller had
    }
  }
  return !failure;
}

std::optional<Failure> ReadWholeFile(const std::string& path, std::vector<uint8_t>* bytes) {
  namespace fs = std::filesystem;
  const auto io = [](std::string m) {
    return std::optional<Failure>(Failure{GltfErrorKind::kIo, std::move(m)});
  };
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec) return io("cannot be read: " + ec.message());
  if (fs::is_directory(status)) return io("is a directory, not a glTF file");
  if (!fs::is_regular_file(status)) return io("is not a regular file");
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) return io("cannot be read: " + ec.message());
  if (size > std::numeric_limits<uint32_t>::max())
    return std::optional<Failure>(
        Failure{GltfErrorKind::kInvalid, "larger than 4 GiB, the most a glTF file can be"});
  std::ifstream file(path, std::ios::binary);
  if (!file) return io(std::string("cannot be opened: ") + std::strerror(errno));
  bytes->resize(static_cast<size_t>(size));
  file.read(reinterpret_cast<char*>(bytes->data()), static_cast<std::streamsize>(size));
  if (file.bad() || static_cast<uintmax_t>(file.gcount()) != size)
    return io(std::string("read error: ") + std::strerror(errno));
  return std::nullopt;
}

}  // namespace

bool LoadRigDescFromGltfFile(const std::string& path, RigDesc* out, std::string* error,
                             GltfErrorKind* kind) {
  const std::string source = "glTF file '" + path + "'";
  return Guarded(source, error, kind, [&]() -> std::optional<Failure> {
    if (!out) return Failure{GltfErrorKind::kInvalid, "output rig description is null"};
    std::vector<uint8_t> bytes;
    if (auto failure = ReadWholeFile(path, &bytes)) return failure;
    const std::filesystem::path fs_path(path);
    // External buffers (a .gltf's .bin) are found next to the file; "" is the current folder.
    const std::string base_dir = fs_path.parent_path().string();
    std::string rig_name = fs_path.stem().string();
    if (rig_name.empty()) rig_name = "gltf";
    return Load(bytes, &base_dir, std::move(rig_name), path, out);
  });
}

bool LoadRigDescFromGltfMemory(std::span<const uint8_t> bytes, RigDesc* out, std::string* error,
                               GltfErrorKind* kind) {
  return Guarded("glTF data in memory", error, kind, [&]() -> std::optional<Failure> {
    if (!out) return Failure{GltfErrorKind::kInvalid, "output rig description is null"};
    return Load(bytes, nullptr, "gltf", std::string(), out);
  });
}

}  // namespace enliven::animation
