// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT

// Bakes a recording onto the file a rig was loaded from. The file is edited as JSON
// (nlohmann::ordered_json, so keys keep their order) rather than loaded into tinygltf and
// written back: tinygltf would drop or rewrite what it does not model (VRM, meshopt, extras
// it reads as strings), and the promise here is that everything but the added animation
// stays as the author wrote it.
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "enliven/animation/gltf_io.h"
#include "gltf_glb.h"

namespace enliven::animation {
namespace {

using Json = nlohmann::ordered_json;

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian; the baker copies floats as they are in memory");

constexpr int kComponentFloat = 5126;  // accessor.componentType FLOAT (the OpenGL value)
constexpr const char* kAnimationName = "Enliven";

// Thrown inside this file only; the public functions turn it into `error`.
struct BakeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<uint8_t> ReadFileBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw BakeError("cannot open '" + path.string() + "'");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                             std::istreambuf_iterator<char>());
  if (file.bad()) throw BakeError("cannot read '" + path.string() + "'");
  return bytes;
}

constexpr char kBase64Alphabet[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string Base64Encode(const std::vector<uint8_t>& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t left = bytes.size() - i;
    const uint32_t chunk = static_cast<uint32_t>(bytes[i]) << 16 |
                           (left > 1 ? static_cast<uint32_t>(bytes[i + 1]) << 8 : 0u) |
                           (left > 2 ? static_cast<uint32_t>(bytes[i + 2]) : 0u);
    out.push_back(kBase64Alphabet[chunk >> 18 & 63]);
    out.push_back(kBase64Alphabet[chunk >> 12 & 63]);
    out.push_back(left > 1 ? kBase64Alphabet[chunk >> 6 & 63] : '=');
    out.push_back(left > 2 ? kBase64Alphabet[chunk & 63] : '=');
  }
  return out;
}

std::vector<uint8_t> Base64Decode(std::string_view text) {
  std::vector<uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  uint32_t chunk = 0;
  int bits = 0;
  for (const char c : text) {
    if (c == '=') break;
    const char* at = std::strchr(kBase64Alphabet, c);
    if (c == '\0' || !at) throw BakeError("a data URI is not valid base64");
    chunk = chunk << 6 | static_cast<uint32_t>(at - kBase64Alphabet);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>(chunk >> bits & 0xFF));
    }
  }
  return out;
}

bool IsDataUri(std::string_view uri) { return uri.substr(0, 5) == "data:"; }

// glTF URIs are RFC 3986 references: "%20" in a file name is a space.
std::string PercentDecoded(std::string_view uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      const std::string hex(uri.substr(i + 1, 2));
      char* end = nullptr;
      const long value = std::strtol(hex.c_str(), &end, 16);
      if (end == hex.c_str() + 2) {
        out.push_back(static_cast<char>(value));
        i += 2;
        continue;
      }
    }
    out.push_back(uri[i]);
  }
  return out;
}

// The bytes a buffer or image URI names: a base64 data URI, or a file relative to the
// source file (glTF 2.0 spec, 3.9.1 "URIs").
std::vector<uint8_t> LoadUri(const std::string& uri, const std::filesystem::path& base_dir) {
  if (IsDataUri(uri)) {
    const size_t comma = uri.find(',');
    if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos)
      throw BakeError("a data URI is not base64 (the only encoding glTF allows)");
    return Base64Decode(std::string_view(uri).substr(comma + 1));
  }
  if (uri.find("://") != std::string::npos)
    throw BakeError("'" + uri + "' is not a local file; it cannot be embedded");
  return ReadFileBytes(base_dir / std::filesystem::path(PercentDecoded(uri)));
}

std::string ImageMimeType(const Json& image, const std::string& uri) {
  if (image.contains("mimeType") && image["mimeType"].is_string())
    return image["mimeType"].get<std::string>();
  std::string ext = std::filesystem::path(PercentDecoded(uri)).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".webp") return "image/webp";
  if (ext == ".ktx2") return "image/ktx2";
  return "image/png";
}

// The source as JSON plus the GLB's BIN chunk, if it had one.
struct Source {
  Json doc;
  bool binary = false;
  bool has_bin_chunk = false;
  std::vector<uint8_t> bin;
};

Source ParseSource(const std::vector<uint8_t>& bytes) {
  Source s;
  const std::span<const uint8_t> all(bytes);
  if (gltf::IsGlb(all)) {
    s.binary = true;
    if (bytes.size() < gltf::kGlbHeaderSize || gltf::ReadU32(all, 4) != gltf::kGlbVersion)
      throw BakeError("not a version 2 binary glTF");
    const size_t total = std::min<size_t>(gltf::ReadU32(all, 8), bytes.size());
    const auto json_chunk = gltf::GlbJsonChunk(all);
    if (!json_chunk) throw BakeError("the binary glTF has no readable JSON chunk");
    // Some exporters pad the JSON chunk with NULs rather than the spaces the spec asks for.
    std::string_view text = *json_chunk;
    while (!text.empty() && text.back() == '\0') text.remove_suffix(1);
    s.doc = Json::parse(text);
    // Chunks after JSON: the first BIN is buffer 0; others are to be ignored (spec 4.4.3.1).
    size_t at = gltf::kGlbHeaderSize + gltf::kGlbChunkHeaderSize + json_chunk->size();
    while (at + gltf::kGlbChunkHeaderSize <= total) {
      const size_t length = gltf::ReadU32(all, at);
      const uint32_t type = gltf::ReadU32(all, at + 4);
      const size_t begin = at + gltf::kGlbChunkHeaderSize;
      if (length > total - begin) throw BakeError("a chunk runs past the end of the file");
      if (type == gltf::kGlbChunkBin && !s.has_bin_chunk) {
        s.has_bin_chunk = true;
        s.bin.assign(bytes.begin() + static_cast<std::ptrdiff_t>(begin),
                     bytes.begin() + static_cast<std::ptrdiff_t>(begin + length));
      }
      at = begin + length;
    }
  } else {
    s.doc = Json::parse(bytes.begin(), bytes.end());
  }
  if (!s.doc.is_object()) throw BakeError("the glTF JSON is not an object");
  return s;
}

// Where the animation data goes: buffer 0 as the GLB BIN chunk whenever buffer 0 can be
// that, otherwise a buffer of its own added at the end (embedded as a data URI, since a GLB
// has only one BIN chunk and it belongs to buffer 0).
struct Sink {
  size_t buffer = 0;
  bool is_bin_chunk = true;
  bool created = false;  ///< A buffer added by the baker (nothing referenced it before).
  std::vector<uint8_t> bytes;
};

size_t ArraySize(const Json& doc, const char* key) {
  const auto it = doc.find(key);
  return it != doc.end() && it->is_array() ? it->size() : 0;
}

// Moves the data of every other buffer that has a URI into buffer 0, the BIN chunk: a data
// URI in a GLB is legal but draws a validator warning (DATA_URI_GLB), and one chunk is what
// a .glb is for. Buffer views (and meshopt's compressed views) are re-pointed; buffers
// without a URI (meshopt fallbacks) stay, renumbered.
void MergeBuffersIntoBin(Json& doc, const std::filesystem::path& base_dir, Sink* sink) {
  Json& buffers = doc["buffers"];
  constexpr size_t kNotMerged = static_cast<size_t>(-1);
  std::vector<size_t> new_index(buffers.size(), kNotMerged);
  std::vector<size_t> base(buffers.size(), 0);
  Json kept = Json::array({buffers[0]});
  new_index[0] = 0;
  for (size_t i = 1; i < buffers.size(); ++i) {
    const Json& buffer = buffers[i];
    const auto uri = buffer.find("uri");
    if (uri == buffer.end() || !uri->is_string()) {
      new_index[i] = kept.size();
      kept.push_back(buffer);
      continue;
    }
    std::vector<uint8_t> bytes = LoadUri(uri->get<std::string>(), base_dir);
    // A short buffer stays short to its views: they must not read the next buffer's data.
    const size_t declared = buffer.value("byteLength", size_t{0});
    if (bytes.size() < declared) bytes.resize(declared, 0);
    // 16 keeps every offset's alignment modulo 4, all that glTF asks (its largest component
    // is 4 bytes), with room to spare.
    while (sink->bytes.size() % 16 != 0) sink->bytes.push_back(0);
    new_index[i] = 0;
    base[i] = sink->bytes.size();
    sink->bytes.insert(sink->bytes.end(), bytes.begin(), bytes.end());
  }
  if (kept.size() == buffers.size()) return;
  auto repoint = [&](Json& ref) {
    const auto it = ref.find("buffer");
    if (it == ref.end() || !it->is_number_unsigned() || it->get<size_t>() >= buffers.size()) return;
    const size_t old = it->get<size_t>();
    *it = new_index[old];  // before byteOffset is added, which may move `it`
    if (base[old] != 0) ref["byteOffset"] = ref.value("byteOffset", size_t{0}) + base[old];
  };
  if (ArraySize(doc, "bufferViews") > 0) {
    for (Json& view : doc["bufferViews"]) {
      if (!view.is_object()) continue;
      repoint(view);
      const auto ext = view.find("extensions");
      if (ext != view.end() && ext->is_object()) {
        const auto meshopt = ext->find("EXT_meshopt_compression");
        if (meshopt != ext->end() && meshopt->is_object()) repoint(*meshopt);
      }
    }
  }
  buffers[0]["byteLength"] = sink->bytes.size();
  kept[0] = buffers[0];
  buffers = std::move(kept);
}

// Makes the output self-contained: external files would not travel with a .glb, so buffer
// 0 becomes the BIN chunk, other buffers move into it, and images become data URIs. When
// buffer 0 cannot be the BIN chunk (a meshopt fallback), buffers become data URIs instead.
Sink EmbedResources(Source* s, const std::filesystem::path& base_dir) {
  Json& doc = s->doc;
  Sink sink;
  if (ArraySize(doc, "buffers") == 0) {
    sink.created = true;
    doc["buffers"] = Json::array({Json{{"byteLength", 0}}});
    return sink;
  }
  Json& buffers = doc["buffers"];
  for (size_t i = 0; i < buffers.size(); ++i) {
    Json& buffer = buffers[i];
    if (!buffer.is_object()) throw BakeError("buffer " + std::to_string(i) + " is not an object");
    const auto uri = buffer.find("uri");
    const bool has_uri = uri != buffer.end() && uri->is_string();
    if (i == 0) {
      if (has_uri) {
        sink.bytes = LoadUri(uri->get<std::string>(), base_dir);
        buffer.erase("uri");
      } else if (s->binary && s->has_bin_chunk) {
        sink.bytes = std::move(s->bin);
      } else {
        // No data of its own: a meshopt fallback buffer (EXT_meshopt_compression), which
        // must stay empty, so the animation gets a buffer of its own.
        sink.is_bin_chunk = false;
      }
      continue;
    }
    // With buffer 0 as the BIN chunk the other buffers move into it below instead.
    if (!sink.is_bin_chunk && has_uri && !IsDataUri(uri->get_ref<const std::string&>()))
      *uri = "data:application/octet-stream;base64," +
             Base64Encode(LoadUri(uri->get<std::string>(), base_dir));
  }
  if (sink.is_bin_chunk) MergeBuffersIntoBin(doc, base_dir, &sink);
  if (ArraySize(doc, "images") > 0) {
    for (Json& image : doc["images"]) {
      if (!image.is_object()) continue;
      const auto uri = image.find("uri");
      if (uri == image.end() || !uri->is_string() || IsDataUri(uri->get_ref<const std::string&>()))
        continue;
      const std::string name = uri->get<std::string>();
      *uri =
          "data:" + ImageMimeType(image, name) + ";base64," + Base64Encode(LoadUri(name, base_dir));
    }
  }
  if (!sink.is_bin_chunk) {
    sink.buffer = buffers.size();
    sink.created = true;
    buffers.push_back(Json{{"byteLength", 0}});
  }
  return sink;
}

// Appends one tightly packed float accessor (one bufferView each, no target: animation
// data is not a GPU vertex or index buffer).
size_t AddFloatAccessor(Json& doc, Sink& sink, const float* data, size_t count, int components,
                        const char* type, Json min = nullptr, Json max = nullptr) {
  while (sink.bytes.size() % 4 != 0) sink.bytes.push_back(0);
  const size_t offset = sink.bytes.size();
  const size_t size = count * static_cast<size_t>(components) * sizeof(float);
  const auto* first = reinterpret_cast<const uint8_t*>(data);
  sink.bytes.insert(sink.bytes.end(), first, first + size);
  if (!doc.contains("bufferViews")) doc["bufferViews"] = Json::array();
  if (!doc.contains("accessors")) doc["accessors"] = Json::array();
  Json& views = doc["bufferViews"];
  Json& accessors = doc["accessors"];
  if (!views.is_array() || !accessors.is_array())
    throw BakeError("bufferViews or accessors is not an array");
  views.push_back(Json{{"buffer", sink.buffer}, {"byteOffset", offset}, {"byteLength", size}});
  Json accessor{{"bufferView", views.size() - 1},
                {"componentType", kComponentFloat},
                {"count", count},
                {"type", type}};
  if (!min.is_null()) accessor["min"] = std::move(min);
  if (!max.is_null()) accessor["max"] = std::move(max);
  accessors.push_back(std::move(accessor));
  return accessors.size() - 1;
}

void CheckRecording(const Rig& rig, const Recording& r) {
  const size_t frames = r.frame_count();
  if (r.weights.size() != frames * r.morph_count)
    throw BakeError("recording weights do not match frames x morph_count");
  if (r.transforms.size() != frames * r.bones.size())
    throw BakeError("recording transforms do not match frames x bones");
  for (const int32_t bone : r.bones)
    if (bone < 0 || static_cast<size_t>(bone) >= rig.bones().size())
      throw BakeError("recording bone index " + std::to_string(bone) + " is out of range");
  for (size_t i = 0; i < frames; ++i) {
    // The validator refuses negative sampler times (ACCESSOR_ANIMATION_INPUT_NEGATIVE) and
    // ones that do not increase (ACCESSOR_ANIMATION_INPUT_NON_INCREASING).
    if (!std::isfinite(r.times[i]) || r.times[i] < 0.0f)
      throw BakeError("recording time " + std::to_string(i) + " is negative or not finite");
    if (i > 0 && !(r.times[i] > r.times[i - 1]))
      throw BakeError("recording times are not strictly increasing at frame " + std::to_string(i));
  }
  for (const float w : r.weights)
    if (!std::isfinite(w)) throw BakeError("recording has a non-finite weight");
  for (const Transform& t : r.transforms) {
    const float values[10] = {t.translation.x, t.translation.y, t.translation.z, t.rotation.x,
                              t.rotation.y,    t.rotation.z,    t.rotation.w,    t.scale.x,
                              t.scale.y,       t.scale.z};
    for (const float v : values)
      if (!std::isfinite(v)) throw BakeError("recording has a non-finite bone transform");
    if (glm::length(t.rotation) == 0.0f) throw BakeError("recording has a zero rotation");
  }
}

Json& NodeAt(Json& doc, int32_t index) {
  if (index < 0 || static_cast<size_t>(index) >= ArraySize(doc, "nodes"))
    throw BakeError("node " + std::to_string(index) +
                    " is not in the file (was it changed after the rig was loaded?)");
  Json& node = doc["nodes"][static_cast<size_t>(index)];
  if (!node.is_object()) throw BakeError("node " + std::to_string(index) + " is not an object");
  return node;
}

// An animated node may not carry a matrix (glTF 2.0 spec, 3.5.3 "Transformations"): the
// matrix becomes the same transform as translation, rotation and scale, decomposed as the
// importer decomposed it for the rig's rest pose.
void MatrixToTrs(Json& node) {
  const auto it = node.find("matrix");
  if (it == node.end()) return;
  if (!it->is_array() || it->size() != 16) throw BakeError("a node matrix is not 16 numbers");
  double values[16];
  for (size_t i = 0; i < 16; ++i) values[i] = (*it)[i].get<double>();
  const glm::dmat4 m = glm::make_mat4(values);  // glTF matrices are column-major
  glm::dvec3 scale, translation, skew;
  glm::dvec4 perspective;
  glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
  if (!glm::decompose(m, scale, rotation, translation, skew, perspective)) {
    translation = glm::dvec3(m[3]);
    scale = glm::dvec3(glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])),
                       glm::length(glm::dvec3(m[2])));
    rotation = glm::dquat(1.0, 0.0, 0.0, 0.0);
  }
  rotation = glm::normalize(rotation);
  node.erase("matrix");
  node["translation"] = Json::array({translation.x, translation.y, translation.z});
  node["rotation"] = Json::array({rotation.x, rotation.y, rotation.z, rotation.w});
  node["scale"] = Json::array({scale.x, scale.y, scale.z});
}

std::string UniqueAnimationName(const Json& doc) {
  std::unordered_set<std::string> taken;
  if (ArraySize(doc, "animations") > 0)
    for (const Json& a : doc["animations"])
      if (a.is_object() && a.contains("name") && a["name"].is_string())
        taken.insert(a["name"].get<std::string>());
  std::string name = kAnimationName;
  for (int n = 2; taken.count(name); ++n)
    name = std::string(kAnimationName) + " " + std::to_string(n);
  return name;
}

// The number of morph targets of a mesh (every primitive has the same count, spec 3.7.2.2).
size_t MeshTargetCount(Json& doc, int32_t mesh_index) {
  if (mesh_index < 0 || static_cast<size_t>(mesh_index) >= ArraySize(doc, "meshes"))
    throw BakeError("mesh " + std::to_string(mesh_index) + " is not in the file");
  const Json& mesh = doc["meshes"][static_cast<size_t>(mesh_index)];
  if (!mesh.is_object() || ArraySize(mesh, "primitives") == 0) return 0;
  const Json& primitive = mesh["primitives"][0];
  return primitive.is_object() ? ArraySize(primitive, "targets") : 0;
}

// Adds the animation; returns false when there is nothing to animate.
bool AddAnimation(const Rig& rig, const Recording& r, Json& doc, Sink& sink) {
  const size_t frames = r.frame_count();
  if (frames == 0) return false;
  const auto bones = rig.bones();
  std::vector<size_t> bone_slots;  // indices into r.bones whose bone came from a node
  std::unordered_set<int32_t> nodes_seen;
  for (size_t i = 0; i < r.bones.size(); ++i) {
    const int32_t node = bones[static_cast<size_t>(r.bones[i])].node;
    if (node < 0) continue;  // made by Enliven, not in the file
    // Two channels on one node and path is a validator error (ANIMATION_DUPLICATE_TARGETS).
    if (!nodes_seen.insert(node).second) continue;
    NodeAt(doc, node);
    bone_slots.push_back(i);
  }
  const auto& morph_meshes = rig.source().morph_meshes;
  for (const MorphMesh& m : morph_meshes) {
    const Json& node = NodeAt(doc, m.node_index);
    if (!node.contains("mesh") || node["mesh"] != m.mesh_index ||
        MeshTargetCount(doc, m.mesh_index) != m.targets.size())
      throw BakeError("node " + std::to_string(m.node_index) +
                      " does not show the mesh the rig recorded (was the file changed after "
                      "the rig was loaded?)");
  }
  if (bone_slots.empty() && morph_meshes.empty()) return false;

  const Json t_min = Json::array({static_cast<double>(r.times.front())});
  const Json t_max = Json::array({static_cast<double>(r.times.back())});
  const size_t input =
      AddFloatAccessor(doc, sink, r.times.data(), frames, 1, "SCALAR", t_min, t_max);
  Json samplers = Json::array();
  Json channels = Json::array();
  auto add_channel = [&](size_t output, int32_t node, const char* path) {
    samplers.push_back(Json{{"input", input}, {"interpolation", "LINEAR"}, {"output", output}});
    channels.push_back(
        Json{{"sampler", samplers.size() - 1}, {"target", Json{{"node", node}, {"path", path}}}});
    MatrixToTrs(NodeAt(doc, node));
  };

  std::vector<float> values;
  for (const size_t slot : bone_slots) {
    const int32_t node = bones[static_cast<size_t>(r.bones[slot])].node;
    const auto at = [&](size_t f) -> const Transform& {
      return r.transforms[f * r.bones.size() + slot];
    };
    values.clear();
    for (size_t f = 0; f < frames; ++f)
      values.insert(values.end(), {at(f).translation.x, at(f).translation.y, at(f).translation.z});
    add_channel(AddFloatAccessor(doc, sink, values.data(), frames, 3, "VEC3"), node, "translation");
    values.clear();
    glm::quat previous(1.0f, 0.0f, 0.0f, 0.0f);
    for (size_t f = 0; f < frames; ++f) {
      glm::quat q = glm::normalize(at(f).rotation);
      // q and -q are one rotation; keeping neighbours in one hemisphere makes the linear
      // (slerp) interpolation between keys take the short way round.
      if (f > 0 && glm::dot(q, previous) < 0.0f) q = -q;
      previous = q;
      values.insert(values.end(), {q.x, q.y, q.z, q.w});  // glTF order is x, y, z, w
    }
    add_channel(AddFloatAccessor(doc, sink, values.data(), frames, 4, "VEC4"), node, "rotation");
    values.clear();
    for (size_t f = 0; f < frames; ++f)
      values.insert(values.end(), {at(f).scale.x, at(f).scale.y, at(f).scale.z});
    add_channel(AddFloatAccessor(doc, sink, values.data(), frames, 3, "VEC3"), node, "scale");
  }

  for (const MorphMesh& m : morph_meshes) {
    // Every target of the mesh, so the channel is complete; one Enliven does not drive
    // keeps the mesh's default weight (spec 3.7.2.2: mesh.weights, else 0).
    const Json& mesh = doc["meshes"][static_cast<size_t>(m.mesh_index)];
    std::vector<int32_t> morph(m.targets.size());
    std::vector<float> defaults(m.targets.size(), 0.0f);
    for (size_t k = 0; k < m.targets.size(); ++k) {
      morph[k] = rig.FindMorph(m.targets[k]);
      if (morph[k] >= 0 && static_cast<uint32_t>(morph[k]) >= r.morph_count) morph[k] = -1;
      if (ArraySize(mesh, "weights") == m.targets.size() && mesh["weights"][k].is_number())
        defaults[k] = mesh["weights"][k].get<float>();
    }
    values.clear();
    for (size_t f = 0; f < frames; ++f)
      for (size_t k = 0; k < m.targets.size(); ++k)
        values.push_back(morph[k] >= 0
                             ? r.weights[f * r.morph_count + static_cast<size_t>(morph[k])]
                             : defaults[k]);
    add_channel(AddFloatAccessor(doc, sink, values.data(), values.size(), 1, "SCALAR"),
                m.node_index, "weights");
  }

  if (!doc.contains("animations")) doc["animations"] = Json::array();
  if (!doc["animations"].is_array()) throw BakeError("animations is not an array");
  Json animation{{"name", UniqueAnimationName(doc)},
                 {"channels", std::move(channels)},
                 {"samplers", std::move(samplers)}};
  doc["animations"].push_back(std::move(animation));
  return true;
}

std::vector<uint8_t> Bake(const Rig& rig, const Recording& recording, bool* added_animation) {
  const std::string& path = rig.source().path;
  if (path.empty()) throw BakeError("the rig was not loaded from a file");
  CheckRecording(rig, recording);
  Source source = ParseSource(ReadFileBytes(path));
  Json& doc = source.doc;
  Sink sink = EmbedResources(&source, std::filesystem::path(path).parent_path());
  const size_t size_before = sink.bytes.size();
  const bool animated = AddAnimation(rig, recording, doc, sink);
  if (added_animation) *added_animation = animated;
  Json& buffers = doc["buffers"];
  bool write_bin = sink.is_bin_chunk;
  if (sink.created && !animated) {
    buffers.erase(sink.buffer);  // the schema wants byteLength >= 1
    if (buffers.empty()) doc.erase("buffers");
    write_bin = false;
  } else if (sink.created || sink.bytes.size() != size_before) {
    buffers[sink.buffer]["byteLength"] = sink.bytes.size();
    if (!sink.is_bin_chunk)
      buffers[sink.buffer]["uri"] =
          "data:application/octet-stream;base64," + Base64Encode(sink.bytes);
  }

  std::vector<uint8_t> out = gltf::AssembleGlb(
      doc.dump(-1, ' ', false, Json::error_handler_t::replace), std::move(sink.bytes), write_bin);
  if (out.empty()) throw BakeError("the baked file would be larger than 4 GiB");
  return out;
}

}  // namespace

bool WriteAnimatedSourceGlbMemory(const Rig& rig, const Recording& recording,
                                  std::vector<uint8_t>* out, std::string* error,
                                  bool* added_animation) {
  const std::string what = "bake onto '" + rig.source().path + "'";
  auto fail = [&](const std::string& message) {
    if (error) *error = what + ": " + message;
    return false;
  };
  if (!out) return fail("output is null");
  try {
    *out = Bake(rig, recording, added_animation);
  } catch (const BakeError& e) {
    return fail(e.what());
  } catch (const nlohmann::json::exception& e) {
    return fail(std::string("the glTF JSON cannot be read: ") + e.what());
  } catch (const std::bad_alloc&) {
    return fail("out of memory");
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return true;
}

bool WriteAnimatedSourceGlb(const Rig& rig, const Recording& recording, const std::string& out_path,
                            std::string* error) {
  std::vector<uint8_t> bytes;
  if (!WriteAnimatedSourceGlbMemory(rig, recording, &bytes, error)) return false;
  std::ofstream file(out_path, std::ios::binary | std::ios::trunc);
  if (file)
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  if (!file) {
    if (error) *error = "cannot write '" + out_path + "'";
    return false;
  }
  return true;
}

}  // namespace enliven::animation
