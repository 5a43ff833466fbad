// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "model_variants.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>
#include <system_error>

#include "gltf_glb.h"

#ifndef ENLIVEN_TEST_OUTPUT_DIR
#define ENLIVEN_TEST_OUTPUT_DIR "."
#endif
#ifndef ENLIVEN_GLTFPACK_DEFAULT
#define ENLIVEN_GLTFPACK_DEFAULT ""
#endif
#ifndef ENLIVEN_NODE_DEFAULT
#define ENLIVEN_NODE_DEFAULT ""
#endif
#ifndef ENLIVEN_GLTF_VALIDATOR_DEFAULT
#define ENLIVEN_GLTF_VALIDATOR_DEFAULT ""
#endif
#ifndef ENLIVEN_GLTF_VALIDATOR_MODULES_DEFAULT
#define ENLIVEN_GLTF_VALIDATOR_MODULES_DEFAULT ""
#endif

namespace enliven::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
namespace glb = animation::gltf;

constexpr int kComponentFloat = 5126;  // glTF accessor.componentType FLOAT

const char* EnvOr(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

bool ReadBytes(const fs::path& path, std::vector<uint8_t>* out, std::string* error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    *error = "cannot open " + path.string();
    return false;
  }
  out->assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  return true;
}

bool WriteBytes(const fs::path& path, std::span<const uint8_t> bytes, std::string* error) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  if (!file) {
    *error = "cannot write " + path.string();
    return false;
  }
  return true;
}

bool DecodeBase64(std::string_view text, std::vector<uint8_t>* out) {
  out->clear();
  uint32_t accumulator = 0;
  int bits = 0;
  for (const char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else if (c == '=')
      break;
    else
      return false;
    accumulator = (accumulator << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out->push_back(static_cast<uint8_t>((accumulator >> bits) & 0xFF));
    }
  }
  return true;
}

bool IsDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

// A glTF file in memory: the JSON and every buffer's bytes, wherever they came from (the
// GLB BIN chunk, a data URI or a file next to it).
struct Document {
  json gltf;
  std::vector<std::vector<uint8_t>> buffers;
  bool glb = false;
  fs::path dir;  // the input's folder, against which relative URIs resolve
};

bool ParseJson(std::string_view text, json* out, const fs::path& path, std::string* error) {
  *out = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (out->is_discarded() || !out->is_object()) {
    *error = path.string() + ": the glTF JSON does not parse";
    return false;
  }
  return true;
}

// The JSON (and, for a GLB, the BIN chunk) of a file.
bool ReadContainer(const fs::path& path, json* gltf, std::vector<uint8_t>* bin, bool* is_glb,
                   std::string* error) {
  std::vector<uint8_t> bytes;
  if (!ReadBytes(path, &bytes, error)) return false;
  *is_glb = glb::IsGlb(bytes);
  if (!*is_glb) {
    return ParseJson(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                     gltf, path, error);
  }
  const auto chunk = glb::GlbJsonChunk(bytes);
  if (!chunk) {
    *error = path.string() + ": malformed GLB";
    return false;
  }
  if (!ParseJson(*chunk, gltf, path, error)) return false;
  size_t offset = glb::kGlbHeaderSize + glb::kGlbChunkHeaderSize + chunk->size();
  if (bin && offset + glb::kGlbChunkHeaderSize <= bytes.size() &&
      glb::ReadU32(bytes, offset + 4) == glb::kGlbChunkBin) {
    const size_t length = glb::ReadU32(bytes, offset);
    offset += glb::kGlbChunkHeaderSize;
    if (length > bytes.size() - offset) {
      *error = path.string() + ": the GLB BIN chunk is truncated";
      return false;
    }
    bin->assign(bytes.begin() + static_cast<std::ptrdiff_t>(offset),
                bytes.begin() + static_cast<std::ptrdiff_t>(offset + length));
  }
  return true;
}

bool LoadDocument(const fs::path& path, Document* doc, std::string* error) {
  std::vector<uint8_t> bin;
  if (!ReadContainer(path, &doc->gltf, &bin, &doc->glb, error)) return false;
  doc->dir = path.parent_path();
  const json buffers = doc->gltf.value("buffers", json::array());
  for (size_t i = 0; i < buffers.size(); ++i) {
    std::vector<uint8_t> data;
    const std::string uri = buffers[i].value("uri", std::string());
    if (uri.empty()) {
      // Past the GLB's own buffer, a buffer without uri is a fallback without data
      // (EXT_meshopt_compression); reading a view of it fails in LocateFloats.
      if (doc->glb && i == 0) data = bin;
    } else if (IsDataUri(uri)) {
      const size_t comma = uri.find(',');
      if (comma == std::string::npos || uri.find(";base64", 0) > comma ||
          !DecodeBase64(std::string_view(uri).substr(comma + 1), &data)) {
        *error =
            path.string() + ": buffer " + std::to_string(i) + " has a data URI that is not base64";
        return false;
      }
    } else if (!ReadBytes(doc->dir / uri, &data, error)) {  // percent-escapes are not decoded
      return false;
    }
    doc->buffers.push_back(std::move(data));
  }
  return true;
}

void AppendU32(std::vector<uint8_t>* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<uint8_t>(v >> (8 * i)));
}

// Writes `doc` to `out`: a GLB (buffer 0 in the BIN chunk) when the input was one, else a
// .gltf. Every other buffer goes to "<stem>.buffer<i>.bin" next to `out`, and relative image
// files are copied next to it, so that every URI resolves.
bool SaveDocument(Document doc, const fs::path& out, std::string* error) {
  json& buffers = doc.gltf["buffers"];
  for (size_t i = 0; i < doc.buffers.size(); ++i) {
    if (doc.glb && i == 0 && !buffers[i].contains("uri")) continue;
    const std::string name = out.stem().string() + ".buffer" + std::to_string(i) + ".bin";
    if (!WriteBytes(out.parent_path() / name, doc.buffers[i], error)) return false;
    buffers[i]["uri"] = name;
  }
  if (doc.gltf.contains("images")) {
    for (const json& image : doc.gltf["images"]) {
      const std::string uri = image.value("uri", std::string());
      if (uri.empty() || IsDataUri(uri)) continue;
      const fs::path target = out.parent_path() / uri;
      std::error_code ec;
      fs::create_directories(target.parent_path(), ec);
      if (fs::absolute(doc.dir / uri, ec) == fs::absolute(target, ec)) continue;
      fs::copy_file(doc.dir / uri, target, fs::copy_options::overwrite_existing, ec);
      if (ec) {
        *error = "cannot copy the image " + (doc.dir / uri).string() + ": " + ec.message();
        return false;
      }
    }
  }
  std::string text = doc.gltf.dump();
  if (!doc.glb) {
    return WriteBytes(out, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()),
                      error);
  }
  while (text.size() % 4) text.push_back(' ');  // chunks are 4-byte aligned (spec 4.4.3.1)
  std::vector<uint8_t> bin = doc.buffers.empty() ? std::vector<uint8_t>() : doc.buffers[0];
  while (bin.size() % 4) bin.push_back(0);
  std::vector<uint8_t> bytes;
  const size_t total = glb::kGlbHeaderSize + glb::kGlbChunkHeaderSize + text.size() +
                       (bin.empty() ? 0 : glb::kGlbChunkHeaderSize + bin.size());
  AppendU32(&bytes, glb::kGlbMagic);
  AppendU32(&bytes, glb::kGlbVersion);
  AppendU32(&bytes, static_cast<uint32_t>(total));
  AppendU32(&bytes, static_cast<uint32_t>(text.size()));
  AppendU32(&bytes, glb::kGlbChunkJson);
  bytes.insert(bytes.end(), text.begin(), text.end());
  if (!bin.empty()) {
    AppendU32(&bytes, static_cast<uint32_t>(bin.size()));
    AppendU32(&bytes, glb::kGlbChunkBin);
    bytes.insert(bytes.end(), bin.begin(), bin.end());
  }
  return WriteBytes(out, bytes, error);
}

// Where each element of a float accessor lives: its buffer and the byte offset of each
// element (byteOffset of view and accessor, byteStride when given).
struct FloatElements {
  std::vector<uint8_t>* buffer = nullptr;
  std::vector<size_t> offsets;
  size_t components = 0;
};

size_t ComponentCount(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

bool LocateFloats(Document* doc, int accessor_index, FloatElements* out, std::string* error) {
  const std::string what = "accessor " + std::to_string(accessor_index);
  const json& accessors = doc->gltf.value("accessors", json::array());
  if (accessor_index < 0 || static_cast<size_t>(accessor_index) >= accessors.size()) {
    *error = what + " does not exist";
    return false;
  }
  const json& accessor = doc->gltf["accessors"][static_cast<size_t>(accessor_index)];
  if (accessor.contains("sparse")) {
    *error = what + " is sparse: rewriting sparse accessors is not implemented";
    return false;
  }
  if (!accessor.contains("bufferView")) {
    *error = what + " has no bufferView (all zeros): nothing to rewrite in place";
    return false;
  }
  if (accessor.value("componentType", 0) != kComponentFloat) {
    *error = what + " is not FLOAT";
    return false;
  }
  out->components = ComponentCount(accessor.value("type", std::string()));
  const size_t view_index = accessor["bufferView"].get<size_t>();
  if (view_index >= doc->gltf.value("bufferViews", json::array()).size()) {
    *error = what + " names a missing bufferView";
    return false;
  }
  const json& view = doc->gltf["bufferViews"][view_index];
  if (view.contains("extensions") && view["extensions"].contains("EXT_meshopt_compression")) {
    *error = what + " is meshopt-compressed: decoding it is not implemented";
    return false;
  }
  const size_t buffer_index = view.value("buffer", size_t{0});
  if (out->components == 0 || buffer_index >= doc->buffers.size()) {
    *error = what + " has an unknown type or buffer";
    return false;
  }
  out->buffer = &doc->buffers[buffer_index];
  const size_t element = out->components * sizeof(float);
  const size_t stride = view.value("byteStride", element);
  const size_t begin =
      view.value("byteOffset", size_t{0}) + accessor.value("byteOffset", size_t{0});
  const size_t count = accessor.value("count", size_t{0});
  const size_t view_end = view.value("byteOffset", size_t{0}) + view.value("byteLength", size_t{0});
  if (count > 0 &&
      (begin + (count - 1) * stride + element > view_end || view_end > out->buffer->size())) {
    *error = what + " runs past its bufferView or buffer";
    return false;
  }
  out->offsets.clear();
  for (size_t i = 0; i < count; ++i) out->offsets.push_back(begin + i * stride);
  return true;
}

// Element `i` as floats (host byte order is little-endian on every platform we build on).
void ReadElement(const FloatElements& e, size_t i, float* values) {
  std::memcpy(values, e.buffer->data() + e.offsets[i], e.components * sizeof(float));
}
void WriteElement(const FloatElements& e, size_t i, const float* values) {
  std::memcpy(e.buffer->data() + e.offsets[i], values, e.components * sizeof(float));
}

// After a rewrite, an accessor's declared min and max (when it has them) must match its data
// again (the validator checks them: ACCESSOR_MIN_MISMATCH).
void RecomputeBounds(Document* doc, int accessor_index, const FloatElements& e) {
  json& accessor = doc->gltf["accessors"][static_cast<size_t>(accessor_index)];
  if (!accessor.contains("min") && !accessor.contains("max")) return;
  std::vector<float> values(e.components), lo(e.components, 0.0f), hi(e.components, 0.0f);
  for (size_t i = 0; i < e.offsets.size(); ++i) {
    ReadElement(e, i, values.data());
    for (size_t c = 0; c < e.components; ++c) {
      lo[c] = i == 0 ? values[c] : std::min(lo[c], values[c]);
      hi[c] = i == 0 ? values[c] : std::max(hi[c], values[c]);
    }
  }
  if (accessor.contains("min")) accessor["min"] = lo;
  if (accessor.contains("max")) accessor["max"] = hi;
}

glm::vec3 Vec3Or(const json& node, const char* key, glm::vec3 fallback) {
  if (!node.contains(key) || node[key].size() != 3) return fallback;
  return {node[key][0].get<float>(), node[key][1].get<float>(), node[key][2].get<float>()};
}

glm::quat RotationOf(const json& node) {
  if (!node.contains("rotation") || node["rotation"].size() != 4) return glm::quat(1, 0, 0, 0);
  const json& r = node["rotation"];  // x, y, z, w in glTF; glm takes w first
  return glm::quat(r[3].get<float>(), r[0].get<float>(), r[1].get<float>(), r[2].get<float>());
}

glm::mat4 LocalMatrix(const json& node) {
  if (node.contains("matrix") && node["matrix"].size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i)  // column-major, as glm
      glm::value_ptr(m)[i] = node["matrix"][static_cast<size_t>(i)].get<float>();
    return m;
  }
  return glm::translate(glm::mat4(1.0f), Vec3Or(node, "translation", glm::vec3(0.0f))) *
         glm::mat4_cast(RotationOf(node)) *
         glm::scale(glm::mat4(1.0f), Vec3Or(node, "scale", glm::vec3(1.0f)));
}

// Replaces a node's `matrix` by translation, rotation and scale.
bool MatrixToTrs(json* node, std::string* error) {
  if (!node->contains("matrix")) return true;
  const glm::dmat4 m(LocalMatrix(*node));
  glm::dvec3 scale, translation, skew;
  glm::dvec4 perspective;
  glm::dquat rotation;
  if (!glm::decompose(m, scale, rotation, translation, skew, perspective)) {
    *error = "node " + node->value("name", std::string()) + " has a singular matrix";
    return false;
  }
  node->erase("matrix");
  (*node)["translation"] = {translation.x, translation.y, translation.z};
  (*node)["rotation"] = {rotation.x, rotation.y, rotation.z, rotation.w};
  (*node)["scale"] = {scale.x, scale.y, scale.z};
  return true;
}

int DefaultScene(const json& gltf) {
  const int scene = gltf.value("scene", 0);
  const size_t count = gltf.value("scenes", json::array()).size();
  return scene >= 0 && static_cast<size_t>(scene) < count ? scene : -1;
}

// Puts a new node above the default scene's roots; returns its index (appended last, so no
// index in the file, VRM extensions included, moves), or -1.
int InsertRoot(json* gltf, json node, std::string* error) {
  const int scene = DefaultScene(*gltf);
  if (scene < 0) {
    *error = "the file has no default scene";
    return -1;
  }
  const std::string name = node.value("name", std::string());
  for (const json& existing : (*gltf)["nodes"]) {
    if (existing.value("name", std::string()) == name) {
      *error = "the file already has a node named " + name;
      return -1;
    }
  }
  json& roots = (*gltf)["scenes"][static_cast<size_t>(scene)]["nodes"];
  node["children"] = roots;
  const int index = static_cast<int>((*gltf)["nodes"].size());
  (*gltf)["nodes"].push_back(std::move(node));
  roots = json::array({index});
  return index;
}

fs::path OutputPath(const std::string& out_name) { return VariantOutputDir() / out_name; }

// A variant of a .gltf stays a .gltf (text): its name says so whatever `out_name` said.
fs::path OutputPathFor(const Document& doc, const std::string& out_name) {
  fs::path out = OutputPath(out_name);
  if (!doc.glb) out.replace_extension(".gltf");
  return out;
}

}  // namespace

fs::path VariantOutputDir() {
  const fs::path dir = fs::path(ENLIVEN_TEST_OUTPUT_DIR) / "variants";
  std::error_code ec;
  fs::create_directories(dir, ec);
  return dir;
}

std::string MakeScaledVariant(const fs::path& in, float s, const std::string& out_name,
                              std::string* error) {
  if (!(s > 0.0f) || !std::isfinite(s)) {
    *error = "the scale must be positive and finite";
    return "";
  }
  Document doc;
  if (!LoadDocument(in, &doc, error)) return "";
  const json armature = {{"name", "Armature"}, {"scale", {s, s, s}}};
  const int root = InsertRoot(&doc.gltf, armature, error);
  if (root < 0) return "";
  json& nodes = doc.gltf["nodes"];
  const size_t n = nodes.size();
  const float inv = 1.0f / s;

  // Walk below the new root. `enters_scaled`: the node's parent's world carries the extra
  // scale (so its translation is divided); `carries`: its own world does (a rigid mesh
  // node takes 1/s and so stops it for its subtree).
  std::vector<bool> enters_scaled(n, false), carries(n, false), rigid(n, false), seen(n, false);
  std::vector<size_t> stack;
  for (const json& child : nodes[static_cast<size_t>(root)]["children"])
    stack.push_back(child.get<size_t>());
  for (size_t c : stack) enters_scaled[c] = true;
  seen[static_cast<size_t>(root)] = true;
  while (!stack.empty()) {
    const size_t i = stack.back();
    stack.pop_back();
    if (i >= n || seen[i]) continue;
    seen[i] = true;
    json& node = nodes[i];
    bool carry = enters_scaled[i];
    if (carry) {
      if (!MatrixToTrs(&node, error)) return "";
      const glm::vec3 t = Vec3Or(node, "translation", glm::vec3(0.0f)) * inv;
      node["translation"] = {t.x, t.y, t.z};
      if (node.contains("mesh") && !node.contains("skin")) {
        rigid[i] = true;
        const glm::vec3 scale = Vec3Or(node, "scale", glm::vec3(1.0f)) * inv;
        node["scale"] = {scale.x, scale.y, scale.z};
        carry = false;
      }
    }
    carries[i] = carry;
    for (const json& child : node.value("children", json::array())) {
      const size_t c = child.get<size_t>();
      if (c < n && !seen[c]) {
        enters_scaled[c] = carry;
        stack.push_back(c);
      }
    }
  }

  // Inverse bind matrices: joint matrix = world' * IBM' = world * S * S^-1 * IBM for every
  // joint whose world now carries S.
  std::map<int, std::vector<int>> decisions;  // accessor -> per element: 1 scale, 0 keep
  const json skins = doc.gltf.value("skins", json::array());
  for (size_t k = 0; k < skins.size(); ++k) {
    if (!skins[k].contains("inverseBindMatrices")) {
      *error = "skin " + std::to_string(k) +
               " has no inverseBindMatrices (identity implied): adding an accessor is not "
               "implemented";
      return "";
    }
    const int accessor = skins[k]["inverseBindMatrices"].get<int>();
    const json& joints = skins[k]["joints"];
    std::vector<int>& decision = decisions[accessor];
    if (decision.empty()) decision.assign(joints.size(), -1);
    for (size_t j = 0; j < joints.size() && j < decision.size(); ++j) {
      const size_t joint = joints[j].get<size_t>();
      const int want = joint < n && carries[joint] ? 1 : 0;
      if (decision[j] >= 0 && decision[j] != want) {
        *error = "skins share inverse bind matrices but their joints need different fixes";
        return "";
      }
      decision[j] = want;
    }
  }
  const glm::mat4 inverse_scale = glm::scale(glm::mat4(1.0f), glm::vec3(inv));
  for (const auto& [accessor, decision] : decisions) {
    FloatElements e;
    if (!LocateFloats(&doc, accessor, &e, error)) {
      *error = "inverse bind matrices: " + *error;
      return "";
    }
    if (e.components != 16) {
      *error = "inverse bind matrices: accessor " + std::to_string(accessor) + " is not MAT4";
      return "";
    }
    for (size_t j = 0; j < e.offsets.size() && j < decision.size(); ++j) {
      if (decision[j] != 1) continue;
      glm::mat4 m;
      ReadElement(e, j, glm::value_ptr(m));
      m = inverse_scale * m;
      WriteElement(e, j, glm::value_ptr(m));
    }
    RecomputeBounds(&doc, accessor, e);
  }

  // Animations: translation samples of nodes below the scale are divided by s, scale
  // samples of the rigid mesh nodes multiplied by 1/s, as their rest values were.
  std::map<int, float> factors;  // sampler output accessor -> factor
  for (const json& animation : doc.gltf.value("animations", json::array())) {
    const json& samplers = animation.value("samplers", json::array());
    for (const json& channel : animation.value("channels", json::array())) {
      const json& target = channel.value("target", json::object());
      if (!target.contains("node")) continue;
      const size_t node = target["node"].get<size_t>();
      const std::string path = target.value("path", std::string());
      if (node >= n || (path != "translation" && path != "scale")) continue;
      const bool scaled = path == "translation" ? enters_scaled[node] && seen[node] : rigid[node];
      const size_t sampler = channel.value("sampler", size_t{0});
      if (sampler >= samplers.size()) continue;
      const int output = samplers[sampler].value("output", -1);
      const float factor = scaled ? inv : 1.0f;
      const auto [it, inserted] = factors.emplace(output, factor);
      if (!inserted && it->second != factor) {
        *error = "animation accessor " + std::to_string(output) +
                 " is shared by channels that need different fixes";
        return "";
      }
    }
  }
  for (const auto& [accessor, factor] : factors) {
    if (factor == 1.0f) continue;
    FloatElements e;
    if (!LocateFloats(&doc, accessor, &e, error)) {
      *error = "animation samples: " + *error;
      return "";
    }
    std::vector<float> values(e.components);
    for (size_t i = 0; i < e.offsets.size(); ++i) {
      ReadElement(e, i, values.data());
      for (float& v : values) v *= factor;
      WriteElement(e, i, values.data());
    }
    RecomputeBounds(&doc, accessor, e);
  }

  const fs::path out = OutputPathFor(doc, out_name);
  if (!SaveDocument(std::move(doc), out, error)) return "";
  return out.string();
}

std::string MakeFacingBackVariant(const fs::path& in, const std::string& out_name,
                                  std::string* error) {
  Document doc;
  if (!LoadDocument(in, &doc, error)) return "";
  // 180 degrees about +Y: (x, y, z, w) = (0, sin 90, 0, cos 90).
  const json facing_back = {{"name", "FacingBack"}, {"rotation", {0.0, 1.0, 0.0, 0.0}}};
  if (InsertRoot(&doc.gltf, facing_back, error) < 0) return "";
  const fs::path out = OutputPathFor(doc, out_name);
  if (!SaveDocument(std::move(doc), out, error)) return "";
  return out.string();
}

std::string GltfpackExecutable() { return EnvOr("ENLIVEN_GLTFPACK", ENLIVEN_GLTFPACK_DEFAULT); }

std::string MakeGltfpackVariant(const fs::path& in, const std::string& options,
                                const std::string& out_name, std::string* error) {
  const std::string gltfpack = GltfpackExecutable();
  if (gltfpack.empty()) {
    *error = "gltfpack not found: set ENLIVEN_GLTFPACK or install it and re-run CMake";
    return "";
  }
  const fs::path out = OutputPath(out_name);
  fs::path input = in;
  const std::string extension = in.extension().string();
  if (extension != ".glb" && extension != ".gltf") {  // gltfpack goes by the extension
    input = VariantOutputDir() / (out.stem().string() + ".input.glb");
    std::error_code ec;
    fs::copy_file(in, input, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      *error = "cannot copy " + in.string() + ": " + ec.message();
      return "";
    }
  }
  std::error_code ec;
  fs::remove(out, ec);
  const fs::path log = VariantOutputDir() / (out.stem().string() + ".gltfpack.log");
  const std::string command = Quoted(gltfpack) + " -i " + Quoted(input.string()) + " -o " +
                              Quoted(out.string()) + " " + options + " > " + Quoted(log.string()) +
                              " 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0 || !fs::is_regular_file(out)) {
    std::ifstream file(log);
    std::stringstream text;
    text << file.rdbuf();
    *error =
        "gltfpack failed (status " + std::to_string(status) + "): " + command + "\n" + text.str();
    return "";
  }
  return out.string();
}

bool ReadSceneNodeRests(const fs::path& path, std::vector<NodeRest>* out, std::string* error) {
  json gltf;
  bool is_glb = false;
  if (!ReadContainer(path, &gltf, nullptr, &is_glb, error)) return false;
  const int scene = DefaultScene(gltf);
  if (scene < 0) {
    *error = path.string() + ": no default scene";
    return false;
  }
  const json& nodes = gltf["nodes"];
  std::vector<bool> seen(nodes.size(), false);
  out->clear();
  // (node, index of the parent's entry in `out`)
  std::vector<std::pair<size_t, int>> stack;
  const json& roots = gltf["scenes"][static_cast<size_t>(scene)]["nodes"];
  for (auto it = roots.rbegin(); it != roots.rend(); ++it)
    stack.emplace_back(it->get<size_t>(), -1);
  while (!stack.empty()) {
    const auto [i, parent_entry] = stack.back();
    stack.pop_back();
    if (i >= nodes.size() || seen[i]) continue;
    seen[i] = true;
    NodeRest rest;
    rest.index = static_cast<int>(i);
    rest.name = nodes[i].value("name", std::string());
    rest.rigid_mesh = nodes[i].contains("mesh") && !nodes[i].contains("skin");
    const glm::mat4 local = LocalMatrix(nodes[i]);
    if (parent_entry >= 0) {
      rest.parent = (*out)[static_cast<size_t>(parent_entry)].index;
      rest.world = (*out)[static_cast<size_t>(parent_entry)].world * local;
    } else {
      rest.world = local;
    }
    out->push_back(rest);
    const int entry = static_cast<int>(out->size() - 1);
    const json children = nodes[i].value("children", json::array());
    for (auto it = children.rbegin(); it != children.rend(); ++it)
      stack.emplace_back(it->get<size_t>(), entry);
  }
  return true;
}

bool ReadSkinningMatrices(const fs::path& path, std::vector<std::vector<glm::mat4>>* out,
                          std::string* error) {
  std::vector<NodeRest> rests;
  if (!ReadSceneNodeRests(path, &rests, error)) return false;
  Document doc;
  if (!LoadDocument(path, &doc, error)) return false;
  std::map<size_t, glm::mat4> world;
  for (const NodeRest& r : rests) world[static_cast<size_t>(r.index)] = r.world;
  out->clear();
  for (const json& skin : doc.gltf.value("skins", json::array())) {
    const json& joints = skin["joints"];
    FloatElements e;
    if (skin.contains("inverseBindMatrices")) {
      if (!LocateFloats(&doc, skin["inverseBindMatrices"].get<int>(), &e, error)) return false;
      if (e.components != 16 || e.offsets.size() < joints.size()) {
        *error = path.string() + ": an inverse bind accessor is not MAT4 or is too short";
        return false;
      }
    }
    std::vector<glm::mat4> matrices;
    for (size_t j = 0; j < joints.size(); ++j) {
      glm::mat4 ibm(1.0f);
      if (e.buffer) ReadElement(e, j, glm::value_ptr(ibm));
      const auto it = world.find(joints[j].get<size_t>());
      matrices.push_back((it == world.end() ? glm::mat4(1.0f) : it->second) * ibm);
    }
    out->push_back(std::move(matrices));
  }
  return true;
}

bool ReadSkinJoints(const fs::path& path, std::vector<std::vector<int>>* out, std::string* error) {
  json gltf;
  bool is_glb = false;
  if (!ReadContainer(path, &gltf, nullptr, &is_glb, error)) return false;
  out->clear();
  for (const json& skin : gltf.value("skins", json::array()))
    out->push_back(skin.value("joints", std::vector<int>()));
  return true;
}

bool ReadAnimationChannels(const fs::path& path, std::vector<ChannelSamples>* out,
                           std::string* error) {
  Document doc;
  if (!LoadDocument(path, &doc, error)) return false;
  out->clear();
  const json animations = doc.gltf.value("animations", json::array());
  const json accessors = doc.gltf.value("accessors", json::array());
  for (size_t a = 0; a < animations.size(); ++a) {
    const json samplers = animations[a].value("samplers", json::array());
    for (const json& channel : animations[a].value("channels", json::array())) {
      const json target = channel.value("target", json::object());
      const size_t sampler = channel.value("sampler", size_t{0});
      if (!target.contains("node") || sampler >= samplers.size()) continue;
      const int output = samplers[sampler].value("output", -1);
      if (output < 0 || static_cast<size_t>(output) >= accessors.size() ||
          accessors[static_cast<size_t>(output)].value("componentType", 0) != kComponentFloat)
        continue;
      FloatElements e;
      if (!LocateFloats(&doc, output, &e, error)) return false;
      ChannelSamples c;
      c.animation = static_cast<int>(a);
      c.node = target["node"].get<int>();
      c.path = target.value("path", std::string());
      c.components = e.components;
      c.values.resize(e.components * e.offsets.size());
      for (size_t i = 0; i < e.offsets.size(); ++i) ReadElement(e, i, &c.values[i * e.components]);
      out->push_back(std::move(c));
    }
  }
  return true;
}

ValidatorReport RunGltfValidator(const fs::path& path) {
  ValidatorReport report;
  const std::string node = EnvOr("ENLIVEN_NODE", ENLIVEN_NODE_DEFAULT);
  const std::string script = EnvOr("ENLIVEN_GLTF_VALIDATOR", ENLIVEN_GLTF_VALIDATOR_DEFAULT);
  const std::string modules =
      EnvOr("ENLIVEN_GLTF_VALIDATOR_MODULES", ENLIVEN_GLTF_VALIDATOR_MODULES_DEFAULT);
  if (node.empty() || script.empty()) return report;
  std::string command = Quoted(node) + " " + Quoted(script);
  if (!modules.empty()) command += " --modules " + Quoted(modules);
  command += " " + Quoted(path.string()) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return report;
  char chunk[4096];
  size_t got;
  while ((got = std::fread(chunk, 1, sizeof chunk, pipe)) > 0) report.output.append(chunk, got);
  const int status = pclose(pipe);
  // Exit 0 or 1 is a verdict (no errors, errors); anything else is a failure to run.
  const size_t at = report.output.find("numErrors ");
  if (at == std::string::npos || status == -1) return report;
  report.num_errors = std::atoi(report.output.c_str() + at + std::strlen("numErrors "));
  report.ran = true;
  return report;
}

std::set<std::string> ErrorCodes(const ValidatorReport& report) {
  // validate_gltf.mjs prints one line per error: "  error CODE at POINTER: message".
  std::set<std::string> codes;
  std::istringstream lines(report.output);
  std::string line;
  while (std::getline(lines, line)) {
    constexpr std::string_view kPrefix = "  error ";
    if (line.compare(0, kPrefix.size(), kPrefix) != 0) continue;
    const size_t end = line.find_first_of(" :", kPrefix.size());
    codes.insert(line.substr(kPrefix.size(), end - kPrefix.size()));
  }
  return codes;
}

}  // namespace enliven::test
