// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT

// Merges several characters' animated .glb files into one scene .glb. Edited as JSON
// (nlohmann::ordered_json), as gltf_animate.cpp does and for the same reason: tinygltf
// would rewrite what it does not model. Each file's arrays are appended and every index
// into them shifted (glTF 2.0 spec, 5.x: the references below are all the core schema has,
// plus the extensions the supported models use: texture infos inside material extensions,
// KHR_texture_basisu-style texture sources, EXT_meshopt_compression buffers).
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <new>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "enliven/animation/gltf_io.h"
#include "gltf_glb.h"

namespace enliven::animation {
namespace {

using Json = nlohmann::ordered_json;

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Part {
  Json doc;
  std::vector<uint8_t> bin;
  bool has_bin = false;
};

Part ParseGlb(std::span<const uint8_t> bytes) {
  Part p;
  const auto json_chunk = gltf::GlbJsonChunk(bytes);
  if (!json_chunk || gltf::ReadU32(bytes, 4) != gltf::kGlbVersion)
    throw SceneError("not a version 2 binary glTF");
  std::string_view text = *json_chunk;
  while (!text.empty() && (text.back() == '\0' || text.back() == ' ')) text.remove_suffix(1);
  p.doc = Json::parse(text);
  if (!p.doc.is_object()) throw SceneError("the glTF JSON is not an object");
  const size_t at = gltf::kGlbHeaderSize + gltf::kGlbChunkHeaderSize + json_chunk->size();
  if (at + gltf::kGlbChunkHeaderSize <= bytes.size() &&
      gltf::ReadU32(bytes, at + 4) == gltf::kGlbChunkBin) {
    const size_t length = gltf::ReadU32(bytes, at);
    const size_t begin = at + gltf::kGlbChunkHeaderSize;
    if (length > bytes.size() - begin) throw SceneError("the BIN chunk runs past the end");
    p.bin.assign(bytes.begin() + static_cast<std::ptrdiff_t>(begin),
                 bytes.begin() + static_cast<std::ptrdiff_t>(begin + length));
    p.has_bin = true;
  }
  return p;
}

size_t Count(const Json& doc, const char* key) {
  const auto it = doc.find(key);
  return it != doc.end() && it->is_array() ? it->size() : 0;
}

Json& ArrayOf(Json& doc, const char* key) {
  if (!doc.contains(key)) doc[key] = Json::array();
  return doc[key];
}

// Adds `by` to doc[key] when it is an index.
void Shift(Json& object, const char* key, size_t by) {
  if (!object.is_object()) return;
  const auto it = object.find(key);
  if (it != object.end() && it->is_number_unsigned()) *it = it->get<size_t>() + by;
}

// Where one file's indices land in the merged document.
struct Offsets {
  size_t nodes = 0, meshes = 0, materials = 0, textures = 0, images = 0, samplers = 0, skins = 0,
         cameras = 0;
  std::vector<size_t> view;         // old buffer view index -> new (shared ones repeat)
  std::vector<size_t> accessor;     // old accessor index -> new (shared ones repeat)
  std::vector<size_t> buffer;       // old buffer index -> new
  std::vector<size_t> buffer_base;  // bytes added to offsets into it (the BIN-chunk one)
};

// Texture references: every textureInfo is an object named "...Texture" with an "index"
// (core materials, and material extensions such as KHR_materials_* and VRMC_materials_mtoon).
void ShiftTextureInfos(Json& value, size_t by) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& key = it.key();
      if (key.size() >= 7 && key.compare(key.size() - 7, 7, "Texture") == 0 && it->is_object())
        Shift(*it, "index", by);
      ShiftTextureInfos(*it, by);
    }
  } else if (value.is_array()) {
    for (Json& v : value) ShiftTextureInfos(v, by);
  }
}

void RepointBuffer(Json& ref, const Offsets& o) {
  const auto it = ref.find("buffer");
  if (it == ref.end() || !it->is_number_unsigned() || it->get<size_t>() >= o.buffer.size()) return;
  const size_t old = it->get<size_t>();
  *it = o.buffer[old];
  if (o.buffer_base[old] != 0)
    ref["byteOffset"] = ref.value("byteOffset", size_t{0}) + o.buffer_base[old];
}

// Points a bufferView reference at the view's place in the merged document.
void MapView(Json& object, const Offsets& o) {
  if (!object.is_object()) return;
  const auto it = object.find("bufferView");
  if (it != object.end() && it->is_number_unsigned() && it->get<size_t>() < o.view.size())
    *it = o.view[it->get<size_t>()];
}

size_t MappedAccessor(const Json& index, const Offsets& o) {
  const size_t i = index.get<size_t>();
  if (i >= o.accessor.size())
    throw SceneError("accessor " + std::to_string(i) + " is not in the file");
  return o.accessor[i];
}

void MapAccessor(Json& object, const char* key, const Offsets& o) {
  if (!object.is_object()) return;
  const auto it = object.find(key);
  if (it != object.end() && it->is_number_unsigned()) *it = MappedAccessor(*it, o);
}

// Everything but buffer views and accessors, which Merge places itself.
void ShiftReferences(Json& doc, const Offsets& o) {
  if (Count(doc, "images"))
    for (Json& image : doc["images"]) MapView(image, o);
  if (Count(doc, "textures"))
    for (Json& texture : doc["textures"]) {
      Shift(texture, "source", o.images);
      Shift(texture, "sampler", o.samplers);
      if (texture.is_object() && texture.contains("extensions") &&
          texture["extensions"].is_object())
        for (Json& ext : texture["extensions"]) Shift(ext, "source", o.images);
    }
  if (Count(doc, "materials"))
    for (Json& material : doc["materials"]) ShiftTextureInfos(material, o.textures);
  if (Count(doc, "meshes"))
    for (Json& mesh : doc["meshes"]) {
      if (!mesh.is_object() || !Count(mesh, "primitives")) continue;
      for (Json& prim : mesh["primitives"]) {
        if (!prim.is_object()) continue;
        MapAccessor(prim, "indices", o);
        Shift(prim, "material", o.materials);
        if (prim.contains("attributes") && prim["attributes"].is_object())
          for (Json& a : prim["attributes"])
            if (a.is_number_unsigned()) a = MappedAccessor(a, o);
        if (Count(prim, "targets"))
          for (Json& target : prim["targets"])
            if (target.is_object())
              for (Json& a : target)
                if (a.is_number_unsigned()) a = MappedAccessor(a, o);
      }
    }
  if (Count(doc, "nodes"))
    for (Json& node : doc["nodes"]) {
      Shift(node, "mesh", o.meshes);
      Shift(node, "skin", o.skins);
      Shift(node, "camera", o.cameras);
      if (Count(node, "children"))
        for (Json& c : node["children"])
          if (c.is_number_unsigned()) c = c.get<size_t>() + o.nodes;
    }
  if (Count(doc, "skins"))
    for (Json& skin : doc["skins"]) {
      Shift(skin, "skeleton", o.nodes);
      MapAccessor(skin, "inverseBindMatrices", o);
      if (Count(skin, "joints"))
        for (Json& j : skin["joints"])
          if (j.is_number_unsigned()) j = j.get<size_t>() + o.nodes;
    }
  if (Count(doc, "animations"))
    for (Json& animation : doc["animations"]) {
      if (Count(animation, "samplers"))
        for (Json& s : animation["samplers"]) {
          MapAccessor(s, "input", o);
          MapAccessor(s, "output", o);
        }
      if (Count(animation, "channels"))
        for (Json& c : animation["channels"])
          if (c.is_object() && c.contains("target")) Shift(c["target"], "node", o.nodes);
    }
}

// Names of every extension object still in `value`.
void ExtensionsPresent(const Json& value, std::set<std::string>* out) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it.key() == "extensions" && it->is_object())
        for (auto e = it->begin(); e != it->end(); ++e) out->insert(e.key());
      ExtensionsPresent(*it, out);
    }
  } else if (value.is_array()) {
    for (const Json& v : value) ExtensionsPresent(v, out);
  }
}

bool IsIdentity(const glm::mat4& m) { return m == glm::mat4(1.0f); }

std::vector<uint8_t> Merge(std::span<const SceneCharacter> characters) {
  if (characters.empty()) throw SceneError("no characters");
  Json out{{"asset", {{"version", "2.0"}, {"generator", "Enliven scene"}}}};
  std::vector<uint8_t> bin;
  Json roots = Json::array();
  Json recorded =
      Json{{"name", "Enliven"}, {"channels", Json::array()}, {"samplers", Json::array()}};
  std::set<std::string> used, required;
  std::unordered_map<std::string, size_t> view_by_content;   // bytes|stride|target -> view
  std::unordered_map<std::string, size_t> accessor_by_json;  // its JSON, views mapped -> accessor
  for (size_t c = 0; c < characters.size(); ++c) {
    const SceneCharacter& character = characters[c];
    Part part = ParseGlb(character.glb);
    Json& doc = part.doc;
    if (doc.contains("extensionsUsed") && doc["extensionsUsed"].is_array())
      for (const Json& e : doc["extensionsUsed"]) used.insert(e.get<std::string>());
    if (doc.contains("extensionsRequired") && doc["extensionsRequired"].is_array())
      for (const Json& e : doc["extensionsRequired"]) required.insert(e.get<std::string>());

    Offsets o;
    o.nodes = Count(out, "nodes");
    o.meshes = Count(out, "meshes");
    o.materials = Count(out, "materials");
    o.textures = Count(out, "textures");
    o.images = Count(out, "images");
    o.samplers = Count(out, "samplers");
    o.skins = Count(out, "skins");
    o.cameras = Count(out, "cameras");
    const size_t buffers = Count(doc, "buffers");
    const size_t views = Count(doc, "bufferViews");
    // Buffer 0 with no URI is the file's BIN chunk. Its views are copied one by one into the
    // scene's BIN chunk (merged buffer 0), and a view whose bytes are already there is
    // shared: a crowd of one model stores its mesh once. A file with meshopt views (whose
    // extension points into the chunk by offsets of its own) appends its chunk whole.
    const bool from_bin = buffers > 0 && part.has_bin && !doc["buffers"][0].contains("uri");
    bool per_view = from_bin;
    for (size_t v = 0; v < views; ++v) {
      const Json& view = doc["bufferViews"][v];
      if (!view.is_object())
        throw SceneError("buffer view " + std::to_string(v) + " is not an object");
      if (view.contains("extensions") && view["extensions"].contains("EXT_meshopt_compression"))
        per_view = false;
    }
    // Any other buffer (a data URI, a meshopt fallback) is kept as it is.
    for (size_t b = 0; b < buffers; ++b) {
      const Json& buffer = doc["buffers"][b];
      if (b == 0 && from_bin) {
        o.buffer.push_back(0);
        if (per_view) {
          o.buffer_base.push_back(0);
          continue;
        }
        // 16 keeps every offset's alignment modulo 4, all that glTF asks.
        while (bin.size() % 16 != 0) bin.push_back(0);
        o.buffer_base.push_back(bin.size());
        bin.insert(bin.end(), part.bin.begin(), part.bin.end());
      } else {
        if (Count(out, "buffers") == 0) ArrayOf(out, "buffers").push_back(Json{{"byteLength", 0}});
        o.buffer.push_back(Count(out, "buffers"));
        o.buffer_base.push_back(0);
        out["buffers"].push_back(buffer);
      }
    }
    std::set<size_t> shared_here;  // merged views this file already shares
    for (size_t v = 0; v < views; ++v) {
      Json view = std::move(doc["bufferViews"][v]);
      const bool in_bin = from_bin && view.value("buffer", size_t{1}) == 0;
      if (per_view && in_bin) {
        const size_t offset = view.value("byteOffset", size_t{0});
        const size_t length = view.value("byteLength", size_t{0});
        if (offset > part.bin.size() || length > part.bin.size() - offset)
          throw SceneError("buffer view " + std::to_string(v) + " runs past the BIN chunk");
        std::string key(reinterpret_cast<const char*>(part.bin.data() + offset), length);
        key += '|' + view.value("byteStride", Json(0)).dump() + '|' +
               view.value("target", Json(0)).dump();
        const auto [it, added] =
            view_by_content.try_emplace(std::move(key), Count(out, "bufferViews"));
        // Shared only between files: two views of one file with the same bytes may be read
        // by different accessors, and a view shared by vertex accessors would need a stride.
        if (!added && shared_here.insert(it->second).second) {
          o.view.push_back(it->second);
          continue;
        }
        o.view.push_back(Count(out, "bufferViews"));
        while (bin.size() % 16 != 0) bin.push_back(0);
        view["byteOffset"] = bin.size();
        bin.insert(bin.end(), part.bin.begin() + static_cast<std::ptrdiff_t>(offset),
                   part.bin.begin() + static_cast<std::ptrdiff_t>(offset + length));
      } else {
        o.view.push_back(Count(out, "bufferViews"));
        RepointBuffer(view, o);
        if (view.contains("extensions") && view["extensions"].contains("EXT_meshopt_compression"))
          RepointBuffer(view["extensions"]["EXT_meshopt_compression"], o);
      }
      ArrayOf(out, "bufferViews").push_back(std::move(view));
    }
    // An accessor the same as one already in the scene (on a shared view) is that one.
    for (size_t a = 0; a < Count(doc, "accessors"); ++a) {
      Json accessor = std::move(doc["accessors"][a]);
      MapView(accessor, o);
      if (accessor.is_object() && accessor.contains("sparse")) {
        MapView(accessor["sparse"]["indices"], o);
        MapView(accessor["sparse"]["values"], o);
      }
      const auto [it, added] =
          accessor_by_json.try_emplace(accessor.dump(), Count(out, "accessors"));
      o.accessor.push_back(it->second);
      if (added) ArrayOf(out, "accessors").push_back(std::move(accessor));
    }
    ShiftReferences(doc, o);

    // The character's own root: its world placement, its file's scene under it.
    Json root{{"name", character.name}};
    if (!IsIdentity(character.world)) {
      const float* m = glm::value_ptr(character.world);
      root["matrix"] = Json::array();
      for (int k = 0; k < 16; ++k) root["matrix"].push_back(m[k]);
    }
    Json children = Json::array();
    const size_t scene = doc.value("scene", size_t{0});
    if (scene < Count(doc, "scenes") && Count(doc["scenes"][scene], "nodes")) {
      for (const Json& n : doc["scenes"][scene]["nodes"])
        children.push_back(n.get<size_t>() + o.nodes);
    } else {
      throw SceneError("character '" + character.name + "': its file has no scene to place");
    }
    root["children"] = std::move(children);

    for (const char* key :
         {"nodes", "meshes", "materials", "textures", "images", "samplers", "skins", "cameras"})
      if (Count(doc, key))
        for (Json& item : doc[key]) ArrayOf(out, key).push_back(std::move(item));
    const size_t animations = Count(doc, "animations");
    for (size_t a = 0; a < animations; ++a) {
      Json& animation = doc["animations"][a];
      if (!(character.recorded_animation && a + 1 == animations)) {
        ArrayOf(out, "animations").push_back(std::move(animation));
        continue;
      }
      // The recording joins the scene's one animation, so that every character plays at once.
      const size_t sampler_base = recorded["samplers"].size();
      for (Json& s : animation["samplers"]) recorded["samplers"].push_back(std::move(s));
      for (Json& ch : animation["channels"]) {
        Shift(ch, "sampler", sampler_base);
        recorded["channels"].push_back(std::move(ch));
      }
    }
    ArrayOf(out, "nodes").push_back(std::move(root));
    roots.push_back(Count(out, "nodes") - 1);
  }
  if (!recorded["channels"].empty()) ArrayOf(out, "animations").push_back(std::move(recorded));
  // Buffer 0 is the BIN chunk's; the schema wants it at least a byte long.
  if (bin.empty() && Count(out, "buffers")) bin.assign(4, 0);
  if (!bin.empty()) {
    Json& buffers = ArrayOf(out, "buffers");
    if (buffers.empty()) buffers.push_back(Json::object());
    buffers[0] = Json{{"byteLength", bin.size()}};
  }
  out["scene"] = 0;
  out["scenes"] = Json::array({Json{{"name", "Enliven scene"}, {"nodes", std::move(roots)}}});
  // Document-level extensions (VRM's humanoid, expressions and spring bones) describe one
  // avatar and index its nodes; a scene of several has no place for them, so they are left
  // out, and extensionsUsed keeps only the names still in use.
  std::set<std::string> present;
  ExtensionsPresent(out, &present);
  Json used_list = Json::array(), required_list = Json::array();
  for (const std::string& e : used)
    if (present.count(e)) used_list.push_back(e);
  for (const std::string& e : required)
    if (present.count(e)) required_list.push_back(e);
  if (!used_list.empty()) out["extensionsUsed"] = std::move(used_list);
  if (!required_list.empty()) out["extensionsRequired"] = std::move(required_list);

  const bool write_bin = !bin.empty();
  std::vector<uint8_t> glb = gltf::AssembleGlb(
      out.dump(-1, ' ', false, Json::error_handler_t::replace), std::move(bin), write_bin);
  if (glb.empty()) throw SceneError("the scene would be larger than 4 GiB");
  return glb;
}

}  // namespace

bool WriteSceneGlbMemory(std::span<const SceneCharacter> characters, std::vector<uint8_t>* out,
                         std::string* error) {
  auto fail = [&](const std::string& message) {
    if (error) *error = "scene: " + message;
    return false;
  };
  if (!out) return fail("output is null");
  try {
    *out = Merge(characters);
  } catch (const SceneError& e) {
    return fail(e.what());
  } catch (const nlohmann::json::exception& e) {
    return fail(std::string("a character's glTF JSON cannot be read: ") + e.what());
  } catch (const std::bad_alloc&) {
    return fail("out of memory");
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return true;
}

bool WriteSceneGlbFile(std::span<const SceneCharacter> characters, const std::string& path,
                       std::string* error) {
  std::vector<uint8_t> bytes;
  return WriteSceneGlbMemory(characters, &bytes, error) && gltf::WriteFileBytes(bytes, path, error);
}

}  // namespace enliven::animation
