// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/gltf_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "enliven/animation/default_character.h"
#include "gltf_glb.h"
#include "gltf_load.h"
#include "support/assets.h"

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

#ifndef ENLIVEN_TEST_OUTPUT_DIR
#define ENLIVEN_TEST_OUTPUT_DIR "."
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

namespace enliven::animation {
namespace {

// An environment variable's value when set and non-empty, else `fallback`.
const char* EnvOr(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

namespace fs = std::filesystem;

// Rest transforms are written as the doubles of the same floats, so they come back exact up
// to the quaternion renormalization on export.
constexpr float kRestTolerance = 1e-5f;

std::span<const uint8_t> Bytes(const std::string& text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

std::string OutputPath(const std::string& file) {
  return (fs::path(ENLIVEN_TEST_OUTPUT_DIR) / file).string();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

Transform MakeTransform(glm::vec3 translation, float angle, glm::vec3 axis, glm::vec3 scale) {
  Transform t;
  t.translation = translation;
  t.rotation = glm::angleAxis(angle, glm::normalize(axis));
  t.scale = scale;
  return t;
}

// A 0.2 x 0.6 x 0.2 m box on a four-bone chain (root > spine > head > jaw) with two morph
// targets: every attribute the exporter writes, on a rig small enough to reason about.
RigDesc MakeBoxRigDesc() {
  RigDesc d;
  d.name = "test_box";
  d.bones = {
      {"root", -1, MakeTransform({0.1f, 0.9f, -0.05f}, 0.3f, {0, 1, 0}, {1, 1, 1})},
      {"spine", 0, MakeTransform({0.0f, 0.25f, 0.02f}, -0.2f, {1, 0, 0.3f}, {1.05f, 1.05f, 1.05f})},
      {"head", 1, MakeTransform({0.0f, 0.3f, 0.0f}, 0.5f, {0.2f, 0.1f, 1}, {1, 1, 1})},
      {"jaw", 2, MakeTransform({0.0f, -0.05f, 0.08f}, 0.25f, {1, 0, 0}, {0.9f, 1.0f, 1.2f})},
  };
  d.morph_names = {"smile", "blink"};

  MeshData mesh;
  const glm::vec3 lo(-0.1f, 0.8f, -0.1f);
  const glm::vec3 hi(0.1f, 1.4f, 0.1f);
  const glm::vec3 center = 0.5f * (lo + hi);
  for (int i = 0; i < 8; ++i) {  // corner bits: 1 = max x, 2 = max y, 4 = max z
    const glm::vec3 p((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    mesh.positions.push_back(p);
    mesh.normals.push_back(glm::normalize(p - center));
    mesh.colors.push_back({(i & 1) ? 1.0f : 0.2f, (i & 2) ? 1.0f : 0.4f, 0.6f, 1.0f});
    if (i & 2) {
      mesh.joints.push_back({2, 3, 0, 0});
      mesh.weights.push_back({0.6f, 0.4f, 0.0f, 0.0f});
    } else {
      mesh.joints.push_back({1, 0, 0, 0});
      mesh.weights.push_back({1.0f, 0.0f, 0.0f, 0.0f});
    }
  }
  const int quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& q : quads) {
    for (const auto& tri : {glm::uvec3(q[0], q[1], q[2]), glm::uvec3(q[0], q[2], q[3])}) {
      const glm::vec3 a = mesh.positions[tri.x], b = mesh.positions[tri.y],
                      c = mesh.positions[tri.z];
      const bool outward = glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f - center) > 0;
      mesh.indices.insert(mesh.indices.end(),
                          {tri.x, outward ? tri.y : tri.z, outward ? tri.z : tri.y});
    }
  }
  MorphTarget smile{"smile", std::vector<glm::vec3>(8), std::vector<glm::vec3>(8)};
  MorphTarget blink{"blink", std::vector<glm::vec3>(8), {}};
  for (int i = 0; i < 8; ++i) {
    if (i & 2) smile.position_deltas[i] = {(i & 1) ? 0.02f : -0.02f, 0.01f, 0.0f};
    if (i & 2) smile.normal_deltas[i] = {0.0f, 0.1f, 0.0f};
    if ((i & 2) && (i & 4)) blink.position_deltas[i] = {0.0f, -0.03f, 0.0f};
  }
  mesh.targets = {smile, blink};
  d.mesh = std::make_shared<const MeshData>(std::move(mesh));
  return d;
}

// Input the validator would refuse if written as is: two root bones (a skin needs a common
// root), a joint listed twice, an unused joint slot pointing at a bone, weights summing to
// 0.6, a normal of length 2 and a colour above 1.
RigDesc MakeTwoRootRigDesc() {
  RigDesc d;
  d.name = "two_roots";
  d.bones = {
      {"body", -1, MakeTransform({0.0f, 1.0f, 0.0f}, 0.1f, {0, 1, 0}, {1, 1, 1})},
      {"prop", -1, MakeTransform({0.5f, 0.0f, 0.0f}, -0.4f, {0, 0, 1}, {1, 1, 1})},
      {"arm", 0, MakeTransform({0.2f, 0.3f, 0.0f}, 0.7f, {1, 0, 0}, {1, 1, 1})},
  };
  d.morph_names = {"pout"};
  MeshData mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 2}, {0, 0, 1}, {0, 0, 1}};
  mesh.colors = {{1.5f, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
  mesh.joints = {{2, 2, 1, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}};
  mesh.weights = {{0.3f, 0.3f, 0, 0}, {1, 0, 0, 0}, {0.5f, 0.2f, 0.2f, 0.1f}};
  mesh.indices = {0, 1, 2};
  mesh.targets = {{"pout", {{0, 0, 0.01f}, {0, 0, 0}, {0, 0, 0}}, {}}};
  d.mesh = std::make_shared<const MeshData>(std::move(mesh));
  return d;
}

// The box with two more targets: "still" moves nothing, "swell" moves every vertex.
RigDesc MakeBoxWithStillAndSwellDesc() {
  RigDesc d = MakeBoxRigDesc();
  auto edited = std::make_shared<MeshData>(*d.mesh);
  MeshData& mesh = *edited;
  const size_t n = mesh.vertex_count();
  MorphTarget still{"still", std::vector<glm::vec3>(n), std::vector<glm::vec3>(n)};
  MorphTarget swell{"swell", {}, std::vector<glm::vec3>(n)};
  for (size_t v = 0; v < n; ++v) {
    swell.position_deltas.push_back(0.05f * mesh.positions[v]);  // no position is the origin
    if (v % 2 == 0) swell.normal_deltas[v] = {0.0f, 0.0f, 0.1f};
  }
  d.morph_names.insert(d.morph_names.end(), {"still", "swell"});
  mesh.targets.insert(mesh.targets.end(), {still, swell});
  d.mesh = std::move(edited);
  return d;
}

// A flat strip of 2 x 32,769 vertices, one more than 16-bit indices can address, on one bone,
// with one target that moves the first vertex and the last two.
RigDesc MakeLongStripRigDesc() {
  constexpr uint32_t kColumns = 32769;
  RigDesc d;
  d.name = "long_strip";
  d.bones = {{"root", -1, Transform{}}};
  d.morph_names = {"curl"};
  MeshData mesh;
  for (uint32_t c = 0; c < kColumns; ++c) {
    for (uint32_t r = 0; r < 2; ++r) {
      mesh.positions.push_back({0.001f * static_cast<float>(c), 0.01f * static_cast<float>(r), 0});
      mesh.normals.push_back({0, 0, 1});
      mesh.joints.push_back({0, 0, 0, 0});
      mesh.weights.push_back({1, 0, 0, 0});
    }
    if (c + 1 < kColumns) {
      const uint32_t v = 2 * c;  // v, v + 1 this column; v + 2, v + 3 the next
      mesh.indices.insert(mesh.indices.end(), {v, v + 2, v + 1, v + 1, v + 2, v + 3});
    }
  }
  const size_t n = mesh.vertex_count();
  MorphTarget curl{"curl", std::vector<glm::vec3>(n), std::vector<glm::vec3>(n)};
  for (size_t v : {size_t{0}, n - 2, n - 1}) {
    curl.position_deltas[v] = {0.0f, 0.0f, 0.02f};
    curl.normal_deltas[v] = {0.0f, -0.1f, 0.0f};
  }
  mesh.targets = {curl};
  d.mesh = std::make_shared<const MeshData>(std::move(mesh));
  return d;
}

Rig BuildRig(RigDesc desc) {
  Rig rig;
  std::string error;
  EXPECT_TRUE(Rig::Build(std::move(desc), &rig, &error)) << error;
  return rig;
}

// One second at 30 frames per second of both morphs and the spine and head bones.
Recording MakeOneSecondRecording(const Rig& rig) {
  Recording r;
  r.morph_count = static_cast<uint32_t>(rig.morph_names().size());
  r.bones = {rig.FindBone("spine"), rig.FindBone("head")};
  const int frames = 31;
  for (int f = 0; f < frames; ++f) {
    const float t = static_cast<float>(f) / static_cast<float>(frames - 1);
    r.times.push_back(t);
    r.weights.push_back(0.5f - 0.5f * std::cos(glm::two_pi<float>() * t));
    r.weights.push_back(t > 0.4f && t < 0.6f ? 1.0f : 0.0f);
    for (int32_t bone : r.bones) {
      Transform pose = rig.bones()[bone].rest;
      pose.rotation =
          glm::normalize(pose.rotation * glm::angleAxis(0.4f * std::sin(glm::two_pi<float>() * t),
                                                        glm::vec3(0.0f, 1.0f, 0.0f)));
      r.transforms.push_back(pose);
    }
  }
  return r;
}

void ExpectNear(const glm::vec3& a, const glm::vec3& b, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], kRestTolerance) << what << "[" << k << "]";
}

void ExpectSameRig(const Rig& expected, const Rig& actual) {
  ASSERT_EQ(actual.bones().size(), expected.bones().size());
  for (const Bone& bone : expected.bones()) {
    const int32_t index = actual.FindBone(bone.name);
    ASSERT_GE(index, 0) << "bone '" << bone.name << "' lost";
    const Bone& got = actual.bones()[index];
    const std::string parent = bone.parent < 0 ? "" : expected.bones()[bone.parent].name;
    const std::string got_parent = got.parent < 0 ? "" : actual.bones()[got.parent].name;
    EXPECT_EQ(got_parent, parent) << bone.name;
    ExpectNear(got.rest.translation, bone.rest.translation, bone.name + " translation");
    ExpectNear(got.rest.scale, bone.rest.scale, bone.name + " scale");
    // q and -q are the same rotation.
    const float sign = glm::dot(got.rest.rotation, bone.rest.rotation) < 0.0f ? -1.0f : 1.0f;
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(sign * got.rest.rotation[k], bone.rest.rotation[k], kRestTolerance)
          << bone.name << " rotation[" << k << "]";
  }
  ASSERT_EQ(actual.morph_names().size(), expected.morph_names().size());
  for (size_t i = 0; i < expected.morph_names().size(); ++i)
    EXPECT_EQ(actual.morph_names()[i], expected.morph_names()[i]);
}

Rig RoundTrip(const Rig& rig, const std::string& file) {
  const std::string path = OutputPath(file);
  std::string error;
  EXPECT_TRUE(WriteGlbFile(rig, nullptr, path, &error)) << error;
  RigDesc desc;
  EXPECT_TRUE(LoadRigDescFromGltfFile(path, &desc, &error)) << error;
  EXPECT_EQ(desc.name, fs::path(file).stem().string());
  EXPECT_EQ(desc.mesh, nullptr) << "geometry is not imported";
  return BuildRig(std::move(desc));
}

nlohmann::json GlbJson(const std::vector<uint8_t>& glb) {
  const auto text = gltf::GlbJsonChunk(glb);
  if (!text) return nullptr;
  return nlohmann::json::parse(*text, nullptr, false);
}

// The BIN chunk of a GLB, which the exporter always writes right after the JSON chunk.
std::span<const uint8_t> GlbBinChunk(const std::vector<uint8_t>& glb) {
  const size_t json_end =
      gltf::kGlbHeaderSize + gltf::kGlbChunkHeaderSize + gltf::ReadU32(glb, gltf::kGlbHeaderSize);
  if (json_end + gltf::kGlbChunkHeaderSize > glb.size() ||
      gltf::ReadU32(glb, json_end + 4) != gltf::kGlbChunkBin)
    return {};
  const size_t begin = json_end + gltf::kGlbChunkHeaderSize;
  const size_t length = gltf::ReadU32(glb, json_end);
  if (length > glb.size() - begin) return {};
  return {glb.data() + begin, length};
}

// A float VEC3 accessor decoded as a glTF loader does (glTF 2.0 spec, 3.6.2.3 "Sparse
// Accessors"): the buffer view's elements, or zeros without one, then the sparse values
// written over them at their indices. Anything out of bounds or out of order fails the test.
std::vector<glm::vec3> DecodeVec3(const nlohmann::json& doc, std::span<const uint8_t> bin,
                                  int accessor_index) {
  const nlohmann::json& accessor = doc["accessors"][accessor_index];
  EXPECT_EQ(accessor["componentType"], 5126);
  EXPECT_EQ(accessor["type"], "VEC3");
  const size_t count = accessor["count"];
  std::vector<glm::vec3> out(count, glm::vec3(0.0f));
  // `size` bytes from the view and offset that `ref` names, or null when they do not fit.
  auto bytes = [&](const nlohmann::json& ref, size_t size) -> const uint8_t* {
    const nlohmann::json& view = doc["bufferViews"][ref["bufferView"].get<size_t>()];
    const size_t offset = ref.value("byteOffset", size_t{0});
    const size_t start = view.value("byteOffset", size_t{0}) + offset;
    if (offset + size > view["byteLength"].get<size_t>() || start + size > bin.size()) {
      ADD_FAILURE() << "accessor " << accessor_index << " reads past its buffer view";
      return nullptr;
    }
    return bin.data() + start;
  };
  if (accessor.contains("bufferView")) {
    if (const uint8_t* data = bytes(accessor, count * sizeof(glm::vec3)))
      std::memcpy(out.data(), data, count * sizeof(glm::vec3));
  }
  if (!accessor.contains("sparse")) return out;
  const nlohmann::json& sparse = accessor["sparse"];
  const size_t sparse_count = sparse["count"];
  const bool short_indices = sparse["indices"]["componentType"] == 5123;
  const size_t index_size = short_indices ? sizeof(uint16_t) : sizeof(uint32_t);
  const uint8_t* indices = bytes(sparse["indices"], sparse_count * index_size);
  const uint8_t* values = bytes(sparse["values"], sparse_count * sizeof(glm::vec3));
  if (!indices || !values) return out;
  uint32_t previous = 0;
  for (size_t i = 0; i < sparse_count; ++i) {
    uint32_t vertex = 0;
    if (short_indices) {
      uint16_t narrow = 0;
      std::memcpy(&narrow, indices + i * index_size, sizeof(narrow));
      vertex = narrow;
    } else {
      std::memcpy(&vertex, indices + i * index_size, sizeof(vertex));
    }
    if (vertex >= count || (i > 0 && vertex <= previous)) {
      ADD_FAILURE() << "accessor " << accessor_index << " sparse index " << i << " is " << vertex
                    << ": out of range or not increasing";
      return out;
    }
    previous = vertex;
    std::memcpy(&out[vertex], values + i * sizeof(glm::vec3), sizeof(glm::vec3));
  }
  return out;
}

// Every morph target attribute of the GLB decodes to the rig's deltas, bit for bit, and every
// sparse accessor keeps to the rules the validator checks.
void ExpectTargetsDecodeToRig(const Rig& rig, const std::vector<uint8_t>& glb) {
  const nlohmann::json doc = GlbJson(glb);
  ASSERT_TRUE(doc.is_object());
  const std::span<const uint8_t> bin = GlbBinChunk(glb);
  ASSERT_FALSE(bin.empty());
  const nlohmann::json& targets = doc["meshes"][0]["primitives"][0]["targets"];
  const MeshData& mesh = *rig.mesh();
  ASSERT_EQ(targets.size(), mesh.targets.size());
  for (size_t t = 0; t < mesh.targets.size(); ++t) {
    const MorphTarget& target = mesh.targets[t];
    for (const char* attribute : {"POSITION", "NORMAL"}) {
      const bool position = std::string(attribute) == "POSITION";
      const std::vector<glm::vec3>& expected =
          position ? target.position_deltas : target.normal_deltas;
      const std::string what = target.name + " " + attribute;
      if (expected.empty()) {
        EXPECT_FALSE(targets[t].contains(attribute)) << what;
        continue;
      }
      ASSERT_TRUE(targets[t].contains(attribute)) << what;
      const int index = targets[t][attribute];
      const std::vector<glm::vec3> decoded = DecodeVec3(doc, bin, index);
      ASSERT_EQ(decoded.size(), expected.size()) << what;
      size_t mismatches = 0;
      for (size_t v = 0; v < expected.size(); ++v)
        if (decoded[v] != expected[v]) ++mismatches;
      EXPECT_EQ(mismatches, 0u) << what;

      const nlohmann::json& accessor = doc["accessors"][index];
      if (position) {  // bounds over every vertex, the implicit zeros included
        glm::vec3 lo = decoded[0], hi = decoded[0];
        for (const glm::vec3& d : decoded) {
          lo = glm::min(lo, d);
          hi = glm::max(hi, d);
        }
        for (int k = 0; k < 3; ++k) {
          EXPECT_EQ(accessor["min"][k], static_cast<double>(lo[k])) << what << " min";
          EXPECT_EQ(accessor["max"][k], static_cast<double>(hi[k])) << what << " max";
        }
      }
      if (!accessor.contains("sparse")) continue;
      EXPECT_FALSE(accessor.contains("bufferView")) << what << ": the base is all zeros";
      const nlohmann::json& sparse = accessor["sparse"];
      EXPECT_GE(sparse["count"], 1) << what;
      EXPECT_LT(sparse["count"], accessor["count"]) << what;
      EXPECT_EQ(sparse["indices"]["componentType"], mesh.vertex_count() <= 65535 ? 5123 : 5125)
          << what;
      for (const nlohmann::json* ref : {&sparse["indices"], &sparse["values"]}) {
        const nlohmann::json& view = doc["bufferViews"][(*ref)["bufferView"].get<size_t>()];
        EXPECT_FALSE(view.contains("target")) << what;
        EXPECT_EQ(view.value("byteOffset", size_t{0}) % 4, 0u) << what;
      }
      // With the decoder's check that indices increase, the deltas matching and the count
      // being the moved count mean the sparse set lists exactly the vertices that move.
      size_t moved = 0;
      for (const glm::vec3& d : expected) moved += d != glm::vec3(0.0f) ? 1 : 0;
      EXPECT_EQ(sparse["count"], moved) << what;
    }
  }
}

// ---------------------------------------------------------------------------------------
// Export, then import.

TEST(GltfIo, RoundTripKeepsBonesAndMorphs) {
  const Rig rig = BuildRig(MakeBoxRigDesc());
  const Rig back = RoundTrip(rig, "gltf_io_box.glb");
  ExpectSameRig(rig, back);
  EXPECT_EQ(back.name(), "gltf_io_box");
}

TEST(GltfIo, RoundTripKeepsSeveralRoots) {
  // The exporter adds a common root above "body" and "prop"; the importer leaves it out.
  const Rig rig = BuildRig(MakeTwoRootRigDesc());
  ExpectSameRig(rig, RoundTrip(rig, "gltf_io_two_roots.glb"));
}

TEST(GltfIo, RoundTripThroughMemory) {
  const Rig rig = BuildRig(MakeBoxRigDesc());
  const Recording recording = MakeOneSecondRecording(rig);
  std::vector<uint8_t> glb;
  std::string error;
  ASSERT_TRUE(WriteGlbMemory(rig, &recording, &glb, &error)) << error;
  RigDesc desc;
  ASSERT_TRUE(LoadRigDescFromGltfMemory(glb, &desc, &error)) << error;
  EXPECT_EQ(desc.name, "gltf");
  ExpectSameRig(rig, BuildRig(std::move(desc)));
}

TEST(GltfIo, WritesGlbContainer) {
  const Rig rig = BuildRig(MakeBoxRigDesc());
  std::vector<uint8_t> glb;
  std::string error;
  ASSERT_TRUE(WriteGlbMemory(rig, nullptr, &glb, &error)) << error;
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(std::string(glb.begin(), glb.begin() + 4), "glTF");
  EXPECT_EQ(gltf::ReadU32(glb, 4), 2u);          // container version
  EXPECT_EQ(gltf::ReadU32(glb, 8), glb.size());  // total length
  EXPECT_EQ(glb.size() % 4, 0u);                 // chunks are 4-byte padded
  const nlohmann::json doc = GlbJson(glb);
  ASSERT_TRUE(doc.is_object());
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  EXPECT_EQ(doc["asset"]["generator"], "Enliven");
  EXPECT_FALSE(doc.contains("animations")) << "no recording, no animation";
}

TEST(GltfIo, WritesSkinnedMeshAtSceneRootWithNamedTargets) {
  const Rig rig = BuildRig(MakeBoxRigDesc());
  const Recording recording = MakeOneSecondRecording(rig);
  std::vector<uint8_t> glb;
  std::string error;
  ASSERT_TRUE(WriteGlbMemory(rig, &recording, &glb, &error)) << error;
  const nlohmann::json doc = GlbJson(glb);
  ASSERT_TRUE(doc.is_object());

  const size_t bone_count = rig.bones().size();
  ASSERT_EQ(doc["nodes"].size(), bone_count + 1);
  const nlohmann::json& mesh_node = doc["nodes"][bone_count];
  EXPECT_EQ(mesh_node["mesh"], 0);
  EXPECT_EQ(mesh_node["skin"], 0);
  EXPECT_EQ(mesh_node["weights"].size(), 2u);
  for (const nlohmann::json& node : doc["nodes"]) {
    if (!node.contains("children")) continue;
    for (const nlohmann::json& child : node["children"]) EXPECT_NE(child, bone_count);
  }
  const nlohmann::json& scene_nodes = doc["scenes"][0]["nodes"];
  EXPECT_NE(std::find(scene_nodes.begin(), scene_nodes.end(), bone_count), scene_nodes.end());

  EXPECT_EQ(doc["skins"][0]["joints"].size(), bone_count);
  EXPECT_EQ(doc["skins"][0]["skeleton"], rig.FindBone("root"));
  EXPECT_EQ(doc["meshes"][0]["extras"]["targetNames"], nlohmann::json({"smile", "blink"}));
  const nlohmann::json& primitive = doc["meshes"][0]["primitives"][0];
  for (const char* attribute : {"POSITION", "NORMAL", "COLOR_0", "JOINTS_0", "WEIGHTS_0"})
    EXPECT_TRUE(primitive["attributes"].contains(attribute)) << attribute;
  ASSERT_EQ(primitive["targets"].size(), 2u);
  EXPECT_TRUE(primitive["targets"][0].contains("NORMAL"));
  EXPECT_FALSE(primitive["targets"][1].contains("NORMAL"));

  ASSERT_EQ(doc["animations"].size(), 1u);
  const nlohmann::json& animation = doc["animations"][0];
  EXPECT_EQ(animation["name"], "enliven");
  // One weights channel, then translation, rotation and scale for each recorded bone.
  ASSERT_EQ(animation["channels"].size(), 1u + 3u * recording.bones.size());
  EXPECT_EQ(animation["channels"][0]["target"]["node"], bone_count);
  EXPECT_EQ(animation["channels"][0]["target"]["path"], "weights");
  const int weights_output = animation["samplers"][0]["output"];
  EXPECT_EQ(doc["accessors"][weights_output]["count"], recording.frame_count() * 2);
  const int input = animation["samplers"][0]["input"];
  EXPECT_EQ(doc["accessors"][input]["min"][0], 0.0);
  EXPECT_EQ(doc["accessors"][input]["max"][0], 1.0);
}

TEST(GltfIo, MorphTargetsAreSparseWhereFewVerticesMove) {
  const Rig rig = BuildRig(MakeBoxWithStillAndSwellDesc());
  std::vector<uint8_t> glb;
  std::string error;
  ASSERT_TRUE(WriteGlbMemory(rig, nullptr, &glb, &error)) << error;
  ExpectTargetsDecodeToRig(rig, glb);

  const nlohmann::json doc = GlbJson(glb);
  const nlohmann::json& targets = doc["meshes"][0]["primitives"][0]["targets"];
  ASSERT_EQ(targets.size(), 4u);
  auto accessor = [&](size_t target, const char* attribute) -> const nlohmann::json& {
    return doc["accessors"][targets[target][attribute].get<size_t>()];
  };
  // "smile" moves the four top vertices, "blink" two of them.
  EXPECT_EQ(accessor(0, "POSITION")["sparse"]["count"], 4);
  EXPECT_EQ(accessor(0, "NORMAL")["sparse"]["count"], 4);
  EXPECT_EQ(accessor(1, "POSITION")["sparse"]["count"], 2);
  // Every moved vertex of "smile" goes up 1 cm; the unmoved ones make the minimum 0.
  EXPECT_EQ(accessor(0, "POSITION")["min"][1], 0.0);
  EXPECT_EQ(accessor(0, "POSITION")["max"][1], static_cast<double>(0.01f));
  // "still" moves nothing: zeros, with no data at all.
  for (const char* attribute : {"POSITION", "NORMAL"}) {
    EXPECT_FALSE(accessor(2, attribute).contains("bufferView")) << attribute;
    EXPECT_FALSE(accessor(2, attribute).contains("sparse")) << attribute;
  }
  EXPECT_EQ(accessor(2, "POSITION")["min"], nlohmann::json({0.0, 0.0, 0.0}));
  // "swell" moves every vertex, where dense is the smaller; its normals move on half.
  EXPECT_TRUE(accessor(3, "POSITION").contains("bufferView"));
  EXPECT_FALSE(accessor(3, "POSITION").contains("sparse"));
  EXPECT_EQ(accessor(3, "NORMAL")["sparse"]["count"], 4);

  // The importer still reads the names.
  RigDesc desc;
  ASSERT_TRUE(LoadRigDescFromGltfMemory(glb, &desc, &error)) << error;
  ExpectSameRig(rig, BuildRig(std::move(desc)));
}

TEST(GltfIo, SparseIndicesAre32BitPast65535Vertices) {
  const Rig rig = BuildRig(MakeLongStripRigDesc());
  std::vector<uint8_t> glb;
  std::string error;
  ASSERT_TRUE(WriteGlbMemory(rig, nullptr, &glb, &error)) << error;
  ExpectTargetsDecodeToRig(rig, glb);
  const nlohmann::json doc = GlbJson(glb);
  const int position = doc["meshes"][0]["primitives"][0]["targets"][0]["POSITION"];
  const nlohmann::json& sparse = doc["accessors"][position]["sparse"];
  EXPECT_EQ(sparse["count"], 3);
  EXPECT_EQ(sparse["indices"]["componentType"], 5125);
}

TEST(GltfIo, DefaultCharacterRoundTrip) {
  RigDesc desc = MakeDefaultCharacterDesc();
  if (desc.bones.empty()) GTEST_SKIP() << "the built-in character has no bones yet";
  ASSERT_NE(desc.mesh, nullptr) << "the built-in character is documented as skinned";
  const Rig rig = BuildRig(std::move(desc));
  ExpectSameRig(rig, RoundTrip(rig, "default_character.glb"));

  std::vector<uint8_t> glb;
  std::string error;
  ASSERT_TRUE(WriteGlbMemory(rig, nullptr, &glb, &error)) << error;
  ExpectTargetsDecodeToRig(rig, glb);
  // Each face target moves a few per cent of the vertices; with dense deltas the file was 34 MB.
  EXPECT_LT(glb.size(), size_t{8} << 20);
}

// ---------------------------------------------------------------------------------------
// Export errors.

TEST(GltfIo, ExportWithoutMeshFails) {
  RigDesc desc = MakeBoxRigDesc();
  desc.mesh.reset();
  const Rig rig = BuildRig(std::move(desc));
  std::vector<uint8_t> glb;
  std::string error;
  EXPECT_FALSE(WriteGlbMemory(rig, nullptr, &glb, &error));
  EXPECT_EQ(error, "rig has no mesh to bake");
  EXPECT_TRUE(glb.empty());
  const std::string path = OutputPath("gltf_io_no_mesh.glb");
  fs::remove(path);
  EXPECT_FALSE(WriteGlbFile(rig, nullptr, path, &error));
  EXPECT_FALSE(fs::exists(path));
}

TEST(GltfIo, ExportRefusesTimesNotIncreasing) {
  const Rig rig = BuildRig(MakeBoxRigDesc());
  Recording recording = MakeOneSecondRecording(rig);
  recording.times[5] = recording.times[4];
  std::vector<uint8_t> glb;
  std::string error;
  EXPECT_FALSE(WriteGlbMemory(rig, &recording, &glb, &error));
  EXPECT_NE(error.find("increasing"), std::string::npos) << error;
}

TEST(GltfIo, ExportRefusesRecordingSizeMismatch) {
  const Rig rig = BuildRig(MakeBoxRigDesc());
  Recording recording = MakeOneSecondRecording(rig);
  recording.weights.pop_back();
  std::vector<uint8_t> glb;
  std::string error;
  EXPECT_FALSE(WriteGlbMemory(rig, &recording, &glb, &error));
  EXPECT_NE(error.find("weights"), std::string::npos) << error;
}

TEST(GltfIo, ExportRefusesRecordingBoneOutOfRange) {
  const Rig rig = BuildRig(MakeBoxRigDesc());
  Recording recording = MakeOneSecondRecording(rig);
  recording.bones[0] = 99;
  std::vector<uint8_t> glb;
  std::string error;
  EXPECT_FALSE(WriteGlbMemory(rig, &recording, &glb, &error));
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
}

// ---------------------------------------------------------------------------------------
// Import of hand-written files.

TEST(GltfIo, ImportMakesNamesUniqueAndDecomposesMatrices) {
  // Node 5 is outside the scene, so not a bone (no skins: the default scene's nodes are).
  const std::string text = R"({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [
      {"name": "a", "children": [1, 2, 3]},
      {"name": "b"},
      {"name": "b"},
      {"matrix": [0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1], "children": [4]},
      {"name": "node_3", "rotation": [0, 0, 0, 2]},
      {"name": "outside"}
    ]})";
  RigDesc desc;
  std::string error;
  ASSERT_TRUE(LoadRigDescFromGltfMemory(Bytes(text), &desc, &error)) << error;
  ASSERT_EQ(desc.bones.size(), 5u);
  const std::vector<std::string> names = {"a", "b", "b_2", "node_3", "node_3_4"};
  const std::vector<int32_t> parents = {-1, 0, 0, 0, 3};
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(desc.bones[i].name, names[i]);
    EXPECT_EQ(desc.bones[i].parent, parents[i]) << names[i];
  }
  // T(1,2,3) * Rz(90 deg) * S(2), column-major.
  const Transform& m = desc.bones[3].rest;
  ExpectNear(m.translation, {1, 2, 3}, "matrix translation");
  ExpectNear(m.scale, {2, 2, 2}, "matrix scale");
  const glm::quat rz = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 0, 1));
  EXPECT_NEAR(std::fabs(glm::dot(m.rotation, rz)), 1.0f, kRestTolerance);
  // An unnormalized file quaternion comes back unit length.
  EXPECT_NEAR(desc.bones[4].rest.rotation.w, 1.0f, kRestTolerance);
  Rig rig;
  EXPECT_TRUE(Rig::Build(std::move(desc), &rig, &error)) << error;
}

TEST(GltfIo, ImportTakesMorphNamesFromExtrasThenAccessors) {
  const std::string text = R"({
    "asset": {"version": "2.0"},
    "accessors": [
      {"componentType": 5126, "count": 1, "type": "VEC3"},
      {"componentType": 5126, "count": 1, "type": "VEC3", "name": "y"},
      {"componentType": 5126, "count": 1, "type": "VEC3", "name": "z"}
    ],
    "meshes": [
      {"primitives": [{"attributes": {"POSITION": 0},
                       "targets": [{"POSITION": 0}, {"POSITION": 0}]}],
       "extras": {"targetNames": ["x", "y"]}},
      {"primitives": [{"attributes": {"POSITION": 0},
                       "targets": [{"POSITION": 1}, {"POSITION": 2}, {"POSITION": 0}]}]}
    ],
    "nodes": [{"name": "face", "mesh": 0}, {"name": "teeth", "mesh": 1}]})";
  RigDesc desc;
  std::string error;
  ASSERT_TRUE(LoadRigDescFromGltfMemory(Bytes(text), &desc, &error)) << error;
  EXPECT_EQ(desc.morph_names, (std::vector<std::string>{"x", "y", "z", "target_2"}));
  EXPECT_EQ(desc.bones.size(), 2u) << "no skin and no scene: every node is a bone";
}

TEST(GltfIo, ImportNotesUnknownRequiredExtensionAndLoads) {
  // Binding needs only nodes and names, so an extension Enliven cannot decode is noted, not
  // refused; the ones it knows (decoded or not needed) add no note.
  const std::string text = R"({
    "asset": {"version": "2.0"},
    "extensionsUsed": ["KHR_materials_unlit", "KHR_texture_basisu", "EXT_vendor_thing"],
    "extensionsRequired": ["KHR_materials_unlit", "KHR_texture_basisu", "EXT_vendor_thing"],
    "nodes": [{"name": "a"}]})";
  RigDesc desc;
  std::string error;
  ASSERT_TRUE(LoadRigDescFromGltfMemory(Bytes(text), &desc, &error)) << error;
  ASSERT_EQ(desc.source.notes.size(), 1u);
  EXPECT_EQ(desc.source.notes[0],
            "requires extension EXT_vendor_thing, which Enliven does not decode; binding uses "
            "nodes and names only");
  EXPECT_EQ(desc.bones.size(), 1u);
}

TEST(GltfIo, ImportNotesDracoAndReadsNodesWithoutIt) {
  // Draco-compressed primitives have accessors without bufferViews; binding needs none.
  const std::string text = R"({
    "asset": {"version": "2.0"},
    "extensionsUsed": ["KHR_draco_mesh_compression", "KHR_mesh_quantization"],
    "extensionsRequired": ["KHR_draco_mesh_compression", "KHR_mesh_quantization"],
    "accessors": [{"componentType": 5126, "count": 3, "type": "VEC3"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0},
        "extensions": {"KHR_draco_mesh_compression": {"bufferView": 0,
                                                      "attributes": {"POSITION": 0}}}}]}],
    "nodes": [{"name": "body", "mesh": 0}]})";
  RigDesc desc;
  std::string error;
  ASSERT_TRUE(LoadRigDescFromGltfMemory(Bytes(text), &desc, &error)) << error;
  EXPECT_EQ(desc.source.notes,
            (std::vector<std::string>{
                "KHR_draco_mesh_compression: geometry not decoded, not needed to bind"}));
  ASSERT_EQ(desc.bones.size(), 1u);
  EXPECT_EQ(desc.bones[0].name, "body");
}

TEST(GltfIo, ImportReadsGlbBufferWithEmptyUriAsTheBinChunk) {
  std::vector<uint8_t> glb;
  std::string error;
  ASSERT_TRUE(WriteGlbMemory(BuildRig(MakeBoxRigDesc()), nullptr, &glb, &error)) << error;
  // A new JSON chunk with "uri": "" on buffer 0 (padded to 4 bytes with spaces, spec 4.4.3),
  // followed by the original BIN chunk.
  const std::string_view json = gltf::GlbJsonChunk(glb).value();
  nlohmann::json doc = nlohmann::json::parse(json);
  doc["buffers"][0]["uri"] = "";
  std::string text = doc.dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  const size_t bin_at = gltf::kGlbHeaderSize + gltf::kGlbChunkHeaderSize + json.size();
  std::vector<uint8_t> out(glb.begin(), glb.begin() + gltf::kGlbHeaderSize);
  auto put_u32 = [&out](size_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  };
  put_u32(text.size());
  put_u32(gltf::kGlbChunkJson);
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), glb.begin() + static_cast<std::ptrdiff_t>(bin_at), glb.end());
  const uint32_t total = static_cast<uint32_t>(out.size());
  std::memcpy(out.data() + 8, &total, 4);  // little-endian hosts only, as the GLB is
  glb = std::move(out);
  RigDesc desc;
  ASSERT_TRUE(LoadRigDescFromGltfMemory(glb, &desc, &error)) << error;
  EXPECT_EQ(desc.bones.size(), 4u);
  EXPECT_EQ(desc.morph_names, (std::vector<std::string>{"smile", "blink"}));
}

TEST(GltfIo, ImportAcceptsSupportedRequiredExtension) {
  const std::string text = R"({
    "asset": {"version": "2.0"},
    "extensionsUsed": ["KHR_materials_unlit"], "extensionsRequired": ["KHR_materials_unlit"],
    "nodes": [{"name": "a"}]})";
  RigDesc desc;
  std::string error;
  EXPECT_TRUE(LoadRigDescFromGltfMemory(Bytes(text), &desc, &error)) << error;
}

TEST(GltfIo, ImportErrorNamesMissingFile) {
  const std::string path = OutputPath("gltf_io_does_not_exist.glb");
  RigDesc desc;
  desc.name = "untouched";
  std::string error;
  EXPECT_FALSE(LoadRigDescFromGltfFile(path, &desc, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_EQ(desc.name, "untouched");
}

TEST(GltfIo, ImportErrorNamesFileWithGarbage) {
  RigDesc desc;
  std::string error;
  const std::string text_path = OutputPath("gltf_io_garbage.gltf");
  WriteText(text_path, "this is not a glTF file");
  EXPECT_FALSE(LoadRigDescFromGltfFile(text_path, &desc, &error));
  EXPECT_NE(error.find(text_path), std::string::npos) << error;

  const std::string glb_path = OutputPath("gltf_io_garbage.glb");
  WriteText(glb_path, std::string("glTF\x02\0\0\0garbage!", 15));
  EXPECT_FALSE(LoadRigDescFromGltfFile(glb_path, &desc, &error));
  EXPECT_NE(error.find(glb_path), std::string::npos) << error;

  EXPECT_FALSE(LoadRigDescFromGltfMemory(Bytes("{ not json"), &desc, &error));
  EXPECT_NE(error.find("memory"), std::string::npos) << error;
  EXPECT_FALSE(LoadRigDescFromGltfMemory({}, &desc, &error));
}

TEST(GltfIo, MemoryImportDoesNotReadExternalFiles) {
  const std::string text = R"({
    "asset": {"version": "2.0"},
    "buffers": [{"uri": "gltf_io_external.bin", "byteLength": 4}],
    "nodes": [{"name": "a"}]})";
  RigDesc desc;
  std::string error;
  EXPECT_FALSE(LoadRigDescFromGltfMemory(Bytes(text), &desc, &error));
  EXPECT_FALSE(error.empty());
}

// ---------------------------------------------------------------------------------------
// Bad input: one test per kind, each asserting the kind and what the message says.

struct LoadResult {
  bool ok = false;
  GltfErrorKind kind = GltfErrorKind::kNone;
  std::string error;
};

LoadResult LoadText(const std::string& text) {
  LoadResult r;
  RigDesc desc;
  r.ok = LoadRigDescFromGltfMemory(Bytes(text), &desc, &r.error, &r.kind);
  return r;
}

LoadResult LoadPath(const std::string& path) {
  LoadResult r;
  RigDesc desc;
  r.ok = LoadRigDescFromGltfFile(path, &desc, &r.error, &r.kind);
  return r;
}

void ExpectRefused(const LoadResult& r, GltfErrorKind kind, const std::string& fragment) {
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(static_cast<int>(r.kind), static_cast<int>(kind)) << r.error;
  EXPECT_NE(r.error.find(fragment), std::string::npos) << r.error;
}

std::vector<uint8_t> BoxGlb() {
  std::vector<uint8_t> glb;
  std::string error;
  EXPECT_TRUE(WriteGlbMemory(BuildRig(MakeBoxRigDesc()), nullptr, &glb, &error)) << error;
  return glb;
}

TEST(GltfIoBadInput, DirectoryIsRefusedAsIo) {
  const LoadResult r = LoadPath(ENLIVEN_TEST_OUTPUT_DIR);
  ExpectRefused(r, GltfErrorKind::kIo, "is a directory, not a glTF file");
  EXPECT_NE(r.error.find(ENLIVEN_TEST_OUTPUT_DIR), std::string::npos) << r.error;
}

TEST(GltfIoBadInput, MissingFileGivesTheOsReason) {
  const std::string path = OutputPath("gltf_io_no_such_file.glb");
  const LoadResult r = LoadPath(path);
  ExpectRefused(r, GltfErrorKind::kIo, "No such file or directory");
  EXPECT_NE(r.error.find(path), std::string::npos) << r.error;
}

TEST(GltfIoBadInput, EmptyFileIsInvalid) {
  const std::string path = OutputPath("gltf_io_empty.glb");
  WriteText(path, "");
  ExpectRefused(LoadPath(path), GltfErrorKind::kInvalid, "empty");
  ExpectRefused(LoadText(""), GltfErrorKind::kInvalid, "empty");
}

TEST(GltfIoBadInput, NeitherGlbNorJsonIsInvalid) {
  ExpectRefused(LoadText("PK\x03\x04 a zip file"), GltfErrorKind::kInvalid,
                "neither the GLB magic 'glTF' nor a JSON object");
  ExpectRefused(LoadText("{ \"asset\": "), GltfErrorKind::kInvalid, "not valid JSON");
  ExpectRefused(LoadText("{}"), GltfErrorKind::kInvalid, "no asset object");
}

TEST(GltfIoBadInput, TruncatedGlbNamesTheChunk) {
  const std::vector<uint8_t> glb = BoxGlb();
  ASSERT_GT(glb.size(), 100u);
  RigDesc desc;
  std::string error;
  GltfErrorKind kind{};
  // Cut in the middle: the header's total length is past the end.
  const std::vector<uint8_t> cut(glb.begin(),
                                 glb.begin() + static_cast<std::ptrdiff_t>(glb.size() / 2));
  EXPECT_FALSE(LoadRigDescFromGltfMemory(cut, &desc, &error, &kind));
  EXPECT_EQ(kind, GltfErrorKind::kInvalid);
  EXPECT_NE(error.find("truncated GLB: the header says"), std::string::npos) << error;
  // Header patched to match, so the JSON chunk's own length runs past the end.
  std::vector<uint8_t> patched = cut;
  const uint32_t size = static_cast<uint32_t>(patched.size());
  std::memcpy(patched.data() + 8, &size, 4);  // GLB header: magic, version, length (LE)
  std::vector<uint8_t> json_only(patched.begin(), patched.begin() + 40);
  const uint32_t json_size = static_cast<uint32_t>(json_only.size());
  std::memcpy(json_only.data() + 8, &json_size, 4);
  EXPECT_FALSE(LoadRigDescFromGltfMemory(json_only, &desc, &error, &kind));
  EXPECT_NE(error.find("truncated GLB: the chunk at byte 12 claims"), std::string::npos) << error;
  // Shorter than a header.
  EXPECT_FALSE(LoadRigDescFromGltfMemory(std::span(glb).first(10), &desc, &error, &kind));
  EXPECT_NE(error.find("shorter than the 20-byte header"), std::string::npos) << error;
}

TEST(GltfIoBadInput, GltfOneIsRefused) {
  // glTF 1.0 shares the JSON shape but not the meaning; it used to load as an empty rig.
  ExpectRefused(LoadText(R"({"asset": {"version": "1.0"}, "nodes": {}})"), GltfErrorKind::kInvalid,
                "asset.version is '1.0'; only glTF 2.x");
  ExpectRefused(LoadText(R"({"asset": {"version": 2}})"), GltfErrorKind::kInvalid,
                "asset.version is missing or not a string");
  EXPECT_TRUE(LoadText(R"({"asset": {"version": "2.1"}, "nodes": [{}]})").ok);
}

TEST(GltfIoBadInput, OutOfRangeIndicesAreNamed) {
  const std::string head = R"({"asset": {"version": "2.0"}, )";
  const std::pair<std::string, std::string> cases[] = {
      {R"("nodes": [{"children": [1, 9]}, {}]})", "node 0 lists child 9, but the file has 2 nodes"},
      {R"("nodes": [{"children": [-1]}]})", "node 0 lists child -1"},
      {R"("nodes": [{}], "skins": [{"joints": [0, 7]}]})", "skin 0 lists joint 7"},
      {R"("nodes": [{"mesh": 3}]})", "node 0 has mesh 3, but the file has 0 meshes"},
      {R"("nodes": [{"skin": 2}]})", "node 0 has skin 2, but the file has 0 skins"},
      {R"("nodes": [{}], "scenes": [{"nodes": [0, 5]}]})", "scene 0 lists node 5"},
      {R"("nodes": [{}], "scene": 4, "scenes": [{"nodes": [0]}]})", "scene is 4"},
  };
  for (const auto& [body, fragment] : cases) {
    SCOPED_TRACE(body);
    ExpectRefused(LoadText(head + body), GltfErrorKind::kInvalid, fragment);
  }
}

TEST(GltfIoBadInput, NodeHierarchyMustBeAForest) {
  ExpectRefused(LoadText(R"({"asset": {"version": "2.0"},
                            "nodes": [{"children": [1]}, {"children": [2]}, {"children": [0]}]})"),
                GltfErrorKind::kInvalid, "cycle");
  ExpectRefused(LoadText(R"({"asset": {"version": "2.0"},
                            "nodes": [{"children": [2]}, {"children": [2]}, {}]})"),
                GltfErrorKind::kInvalid, "node 2 is a child of both node 0 and node 1");
  ExpectRefused(LoadText(R"({"asset": {"version": "2.0"}, "nodes": [{"children": [0]}]})"),
                GltfErrorKind::kInvalid, "node 0 is its own child");
}

TEST(GltfIoBadInput, AbsurdSizesAreRefused) {
  // A meshopt fallback buffer would be allocated at its claimed size.
  ExpectRefused(LoadText(R"({"asset": {"version": "2.0"}, "nodes": [{}],
      "extensionsUsed": ["EXT_meshopt_compression"],
      "buffers": [{"byteLength": 1099511627776,
                   "extensions": {"EXT_meshopt_compression": {"fallback": true}}}]})"),
                GltfErrorKind::kInvalid, "more than the 1024 MiB limit");
  // Nesting deep enough to overflow a recursive parser's stack.
  const std::string deep = R"({"asset": {"version": "2.0"}, "extras": )" +
                           std::string(100000, '[') + std::string(100000, ']') + "}";
  ExpectRefused(LoadText(deep), GltfErrorKind::kInvalid, "nested more than 256 levels");
}

#ifdef __linux__
// In a death-test child: caps the address space at what the process uses plus 256 MiB, loads
// `text` and exits 0 when the load failed as out of memory (2 when the cap cannot be set).
[[noreturn]] void LoadWithCappedAddressSpace(const std::string& text) {
  long pages = 0;
  if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(statm, "%ld", &pages) != 1) pages = 0;
    std::fclose(statm);
  }
  const rlim_t cap =
      static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + (rlim_t{256} << 20);
  const rlimit limit{cap, cap};
  if (pages == 0 || setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(2);
  const LoadResult r = LoadText(text);
  std::fprintf(stderr, "%s\n", r.error.c_str());
  const bool oom = !r.ok && r.kind == GltfErrorKind::kOutOfMemory &&
                   r.error.find("out of memory") != std::string::npos;
  std::_Exit(oom ? 0 : 1);
}

// Out of memory is reported as its own kind, not thrown. The address space of a child
// process is capped a little above what it uses, and a file asks for a 900 MiB fallback
// buffer (under the importer's 1 GiB limit, so only the allocation can refuse it).
TEST(GltfIoBadInput, OutOfMemoryIsItsOwnKind) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::string text = R"({"asset": {"version": "2.0"}, "nodes": [{}],
      "extensionsUsed": ["EXT_meshopt_compression"],
      "buffers": [{"byteLength": 943718400,
                   "extensions": {"EXT_meshopt_compression": {"fallback": true}}}]})";
  EXPECT_EXIT(LoadWithCappedAddressSpace(text), ::testing::ExitedWithCode(0),
              "glTF data in memory: out of memory while reading");
}
#endif

TEST(GltfIoBadInput, MangledGlbNeverThrowsOrCrashes) {
  // Bytes overwritten and files cut at many places: every load returns, ok or with a kind.
  const std::vector<uint8_t> glb = BoxGlb();
  for (size_t cut = 0; cut < glb.size(); cut += 7) {
    RigDesc desc;
    std::string error;
    GltfErrorKind kind{};
    const bool ok = LoadRigDescFromGltfMemory(std::span(glb).first(cut), &desc, &error, &kind);
    EXPECT_EQ(ok, kind == GltfErrorKind::kNone) << cut;
    EXPECT_FALSE(ok) << "cut at " << cut << " of " << glb.size();
  }
  uint32_t seed = 12345;
  for (int round = 0; round < 300; ++round) {
    std::vector<uint8_t> mangled = glb;
    for (int k = 0; k < 4; ++k) {
      seed = seed * 1664525u + 1013904223u;  // Numerical Recipes LCG: portable and enough here
      mangled[(seed >> 8) % mangled.size()] = static_cast<uint8_t>(seed >> 24);
    }
    RigDesc desc;
    std::string error;
    GltfErrorKind kind{};
    const bool ok = LoadRigDescFromGltfMemory(mangled, &desc, &error, &kind);
    EXPECT_EQ(ok, kind == GltfErrorKind::kNone) << round << ": " << error;
    if (!ok) {
      EXPECT_FALSE(error.empty()) << round;
    }
  }
}

TEST(GltfIoBadInput, MalformedMeshoptDataIsInvalid) {
  // A 12-byte fallback view that claims ATTRIBUTES data of 3 x 4 bytes from 4 bytes of garbage.
  const std::string text = R"({"asset": {"version": "2.0"}, "nodes": [{}],
      "extensionsUsed": ["EXT_meshopt_compression"],
      "extensionsRequired": ["EXT_meshopt_compression"],
      "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,AAECAw=="},
                  {"byteLength": 12,
                   "extensions": {"EXT_meshopt_compression": {"fallback": true}}}],
      "bufferViews": [{"buffer": 1, "byteLength": 12,
                       "extensions": {"EXT_meshopt_compression": {
                         "buffer": 0, "byteLength": 4, "byteStride": 4, "count": 3,
                         "mode": "ATTRIBUTES"}}}]})";
  ExpectRefused(LoadText(text), GltfErrorKind::kInvalid, "bufferView 0 (EXT_meshopt_compression)");
}

// ---------------------------------------------------------------------------------------
// Third-party files (shared/assets, see its README.md).

Rig LoadAsset(const fs::path& path) {
  RigDesc desc;
  std::string error;
  EXPECT_TRUE(LoadRigDescFromGltfFile(path.string(), &desc, &error)) << error;
  return BuildRig(std::move(desc));
}

TEST(GltfIoAssets, RobotExpressiveHasHeadNeckAndFaceMorphs) {
  ENLIVEN_ASSETS(dir);
  const Rig rig = LoadAsset(test::Asset(dir, "RobotExpressive/RobotExpressive.glb"));
  EXPECT_EQ(rig.name(), "RobotExpressive");
  const int32_t head = rig.FindBone("Head");
  const int32_t neck = rig.FindBone("Neck");
  ASSERT_GE(head, 0);
  ASSERT_GE(neck, 0);
  EXPECT_EQ(rig.bones()[head].parent, neck);
  // The "Head" mesh node (a rigid child of the Head bone) is no joint, so takes no name.
  EXPECT_EQ(rig.FindBone("Head_" + std::to_string(head)), -1);
  EXPECT_GE(rig.bones().size(), 43u);
  EXPECT_EQ(rig.morph_names().size(), 3u);
  for (const char* morph : {"Angry", "Surprised", "Sad"}) EXPECT_GE(rig.FindMorph(morph), 0);
  // The face mesh is not skinned: it rides on the Head bone.
  ASSERT_EQ(rig.source().morph_meshes.size(), 1u);
  const MorphMesh& face = rig.source().morph_meshes[0];
  EXPECT_EQ(face.node, "Head");
  EXPECT_FALSE(face.skinned);
  EXPECT_EQ(face.attached_bone, "Head");
  EXPECT_EQ(face.targets, (std::vector<std::string>{"Angry", "Surprised", "Sad"}));
  EXPECT_EQ(rig.source().format, RigFormat::kGltf);
}

TEST(GltfIoAssets, AnimatedMorphSphereNamesTargetsFromAccessors) {
  ENLIVEN_ASSETS(dir);
  const Rig rig = LoadAsset(test::Asset(dir, "AnimatedMorphSphere/AnimatedMorphSphere.gltf"));
  ASSERT_EQ(rig.morph_names().size(), 2u);
  EXPECT_EQ(rig.morph_names()[0], "Ship");
  EXPECT_EQ(rig.morph_names()[1], "Blob");
  // No skin: the mesh's own node is a bone, and the mesh moves with it.
  ASSERT_EQ(rig.source().morph_meshes.size(), 1u);
  EXPECT_EQ(rig.source().morph_meshes[0].targets, (std::vector<std::string>{"Ship", "Blob"}));
  EXPECT_EQ(rig.source().morph_meshes[0].attached_bone, "AnimatedMorphSphere");
}

TEST(GltfIoAssets, CesiumManUnnamedJointsGetUniqueNames) {
  ENLIVEN_ASSETS(dir);
  const Rig rig = LoadAsset(test::Asset(dir, "CesiumMan/CesiumMan.glb"));
  EXPECT_GE(rig.bones().size(), 19u);  // 19 joints plus their ancestors
  for (const Bone& bone : rig.bones()) EXPECT_EQ(bone.name.rfind("node_", 0), 0u) << bone.name;
  // Node 0 carries a matrix (Z-up to Y-up); its decomposition must be a valid rest.
  EXPECT_GE(rig.FindBone("node_0"), 0);
}

TEST(GltfIoAssets, GodetteVrmHasFifteenFaceTargets) {
  ENLIVEN_ASSETS(dir);
  const Rig rig = LoadAsset(test::Asset(dir, "Godette_vrm/Godette_vrm_v4.vrm"));
  ASSERT_EQ(rig.morph_names().size(), 15u);
  for (const char* morph : {"blink_left", "blink_right", "ah", "ih", "uu", "ee", "oh", "look_up",
                            "look_down", "look_left", "look_right", "angled_eyebrows"})
    EXPECT_GE(rig.FindMorph(morph), 0) << morph;
  EXPECT_GE(rig.FindBone("head_Armature"), 0);
  EXPECT_GE(rig.FindBone("neck_Armature"), 0);
  EXPECT_GE(rig.bones().size(), 68u);
}

TEST(GltfIoAssets, MorphStressTestHasKeyNames) {
  ENLIVEN_ASSETS(dir);
  const Rig rig = LoadAsset(test::Asset(dir, "MorphStressTest/MorphStressTest.gltf"));
  ASSERT_EQ(rig.morph_names().size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(rig.morph_names()[i], "Key " + std::to_string(i + 1));
}

TEST(GltfIoAssets, OtherModelsLoadIntoValidRigs) {
  ENLIVEN_ASSETS(dir);
  EXPECT_GE(LoadAsset(test::Asset(dir, "Fox/Fox.glb")).FindBone("b_Head_05"), 0);
  // Two joints under the skinned mesh's own node, which joins as their ancestor.
  const Rig simple = LoadAsset(test::Asset(dir, "SimpleSkin/SimpleSkin.gltf"));
  ASSERT_EQ(simple.bones().size(), 3u);
  EXPECT_EQ(simple.bones()[2].name, "node_2");
  EXPECT_EQ(simple.bones()[2].parent, simple.FindBone("node_1"));
  EXPECT_GT(LoadAsset(test::Asset(dir, "debug_robot_vrm/debug_robot.vrm")).bones().size(), 50u);
}

// ---------------------------------------------------------------------------------------
// EXT_meshopt_compression, as gltfpack writes it (run at test time on a shared model).

#ifndef ENLIVEN_GLTFPACK_DEFAULT
#define ENLIVEN_GLTFPACK_DEFAULT ""
#endif

// Runs gltfpack on `input` with `options` into the test output folder; "" on failure.
std::string Gltfpack(const fs::path& input, const std::string& out_name,
                     const std::string& options) {
  const char* gltfpack = EnvOr("ENLIVEN_GLTFPACK", ENLIVEN_GLTFPACK_DEFAULT);
  const std::string out = OutputPath(out_name);
  const std::string command = "\"" + std::string(gltfpack) + "\" -i \"" + input.string() +
                              "\" -o \"" + out + "\" " + options + " > /dev/null";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  return status == 0 ? out : std::string();
}

// The bytes of every element of `accessor`, packed (byteStride removed).
std::vector<uint8_t> AccessorBytes(const tinygltf::Model& model, const tinygltf::Accessor& a) {
  std::vector<uint8_t> out;
  if (a.bufferView < 0) return out;
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  const size_t element =
      static_cast<size_t>(
          tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType))) *
      static_cast<size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)));
  const size_t stride = view.byteStride ? view.byteStride : element;
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  for (size_t i = 0; i < a.count; ++i) {
    const size_t at = view.byteOffset + a.byteOffset + i * stride;
    if (at + element > data.size()) return {};
    out.insert(out.end(), data.begin() + static_cast<std::ptrdiff_t>(at),
               data.begin() + static_cast<std::ptrdiff_t>(at + element));
  }
  return out;
}

tinygltf::Model LoadModelFile(const std::string& path, std::vector<std::string>* notes) {
  std::ifstream file(path, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                                   std::istreambuf_iterator<char>());
  tinygltf::Model model;
  const std::string dir = fs::path(path).parent_path().string();
  const std::optional<gltf::Failure> failure = gltf::LoadModel(bytes, &dir, &model, notes);
  EXPECT_FALSE(failure) << path << ": " << (failure ? failure->message : "");
  return model;
}

TEST(GltfIoMeshopt, GltfpackCompressedRobotBindsLikeTheOriginal) {
  ENLIVEN_ASSETS(dir);
  if (!*EnvOr("ENLIVEN_GLTFPACK", ENLIVEN_GLTFPACK_DEFAULT))
    GTEST_SKIP() << "gltfpack not found (scripts/install-deps.sh test installs it)";
  const fs::path robot = test::Asset(dir, "RobotExpressive/RobotExpressive.glb");
  RigDesc original;
  std::string error;
  ASSERT_TRUE(LoadRigDescFromGltfFile(robot.string(), &original, &error)) << error;
  auto parent_name = [](const RigDesc& d, const Bone& b) {
    return b.parent >= 0 ? d.bones[b.parent].name : std::string("(root)");
  };
  // -cc: EXT_meshopt_compression at its higher ratio; -kn: keep named nodes as well.
  for (const std::string options : {"-cc", "-cc -kn"}) {
    SCOPED_TRACE(options);
    const std::string packed =
        Gltfpack(robot, options == "-cc" ? "robot_cc.glb" : "robot_cc_kn.glb", options);
    ASSERT_FALSE(packed.empty());
    RigDesc desc;
    ASSERT_TRUE(LoadRigDescFromGltfFile(packed, &desc, &error)) << error;
    EXPECT_NE(std::find(desc.source.extensions_used.begin(), desc.source.extensions_used.end(),
                        "EXT_meshopt_compression"),
              desc.source.extensions_used.end());
    EXPECT_TRUE(std::any_of(
        desc.source.notes.begin(), desc.source.notes.end(),
        [](const std::string& n) { return n.rfind("EXT_meshopt_compression: decoded", 0) == 0; }));
    // gltfpack keeps every skin joint, so the bones are the original's, with their parents.
    ASSERT_EQ(desc.bones.size(), original.bones.size());
    for (const Bone& bone : original.bones) {
      const auto it = std::find_if(desc.bones.begin(), desc.bones.end(),
                                   [&](const Bone& b) { return b.name == bone.name; });
      ASSERT_NE(it, desc.bones.end()) << bone.name;
      EXPECT_EQ(parent_name(desc, *it), parent_name(original, bone)) << bone.name;
    }
    EXPECT_EQ(desc.morph_names, original.morph_names);
    ASSERT_EQ(desc.source.morph_meshes.size(), 1u);
    EXPECT_EQ(desc.source.morph_meshes[0].attached_bone, "Head");
    BuildRig(std::move(desc));  // fails the test when the rig does not build
  }

  // The decoded bytes are what gltfpack writes without compression (same quantization,
  // same layout): every accessor, the inverse bind matrices and morph targets included.
  const std::string plain = Gltfpack(robot, "robot_plain.glb", "");
  const std::string compressed = Gltfpack(robot, "robot_c.glb", "-c");
  ASSERT_FALSE(plain.empty() || compressed.empty());
  std::vector<std::string> notes;
  const tinygltf::Model a = LoadModelFile(plain, &notes);
  const tinygltf::Model b = LoadModelFile(compressed, &notes);
  ASSERT_EQ(a.accessors.size(), b.accessors.size());
  // The index codec may rotate a triangle's corners (b, c, a for a, b, c: same triangle,
  // same winding), so index accessors are compared with each triangle's smallest index first.
  std::vector<bool> is_index(a.accessors.size(), false);
  for (const tinygltf::Mesh& mesh : a.meshes)
    for (const tinygltf::Primitive& primitive : mesh.primitives)
      if (primitive.indices >= 0) is_index[primitive.indices] = true;
  auto triangles = [](const tinygltf::Model& m, const tinygltf::Accessor& accessor) {
    const std::vector<uint8_t> bytes = AccessorBytes(m, accessor);
    const size_t size = bytes.size() / std::max<size_t>(accessor.count, 1);
    std::vector<uint32_t> indices(accessor.count);
    for (size_t i = 0; i < accessor.count; ++i) {
      uint32_t v = 0;
      std::memcpy(&v, bytes.data() + i * size, size);  // little-endian, 2 or 4 bytes
      indices[i] = v;
    }
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
      uint32_t* tri = indices.data() + t;
      while (tri[0] > tri[1] || tri[0] > tri[2]) std::rotate(tri, tri + 1, tri + 3);
    }
    return indices;
  };
  size_t compared = 0;
  size_t index_accessors = 0;
  for (size_t i = 0; i < a.accessors.size(); ++i) {
    ASSERT_EQ(a.accessors[i].count, b.accessors[i].count) << i;
    const std::vector<uint8_t> bytes_a = AccessorBytes(a, a.accessors[i]);
    ASSERT_FALSE(bytes_a.empty()) << "accessor " << i;
    if (is_index[i]) {
      EXPECT_EQ(triangles(a, a.accessors[i]), triangles(b, b.accessors[i]))
          << "index accessor " << i << " decodes to other triangles";
      ++index_accessors;
    } else {
      EXPECT_TRUE(bytes_a == AccessorBytes(b, b.accessors[i]))
          << "accessor " << i << " decodes differently";
    }
    ++compared;
  }
  EXPECT_GT(compared, 100u);
  EXPECT_GT(index_accessors, 10u);

  // -cc adds the lossy filters (OCTAHEDRAL normals, QUATERNION rotations, EXPONENTIAL
  // floats): their decode must come back to -c's values within the filters' precision.
  const tinygltf::Model more = LoadModelFile(OutputPath("robot_cc.glb"), &notes);
  ASSERT_EQ(more.accessors.size(), b.accessors.size());
  std::vector<bool> filtered(more.bufferViews.size(), false);
  for (size_t v = 0; v < more.bufferViews.size(); ++v) {
    const auto ext = more.bufferViews[v].extensions.find("EXT_meshopt_compression");
    filtered[v] = ext != more.bufferViews[v].extensions.end() && ext->second.Has("filter") &&
                  ext->second.Get("filter").Get<std::string>() != "NONE";
  }
  size_t filtered_compared = 0;
  for (size_t i = 0; i < more.accessors.size(); ++i) {
    const tinygltf::Accessor& x = more.accessors[i];
    const tinygltf::Accessor& y = b.accessors[i];
    if (x.bufferView < 0 || !filtered[x.bufferView]) continue;
    ASSERT_EQ(x.count, y.count) << i;
    ASSERT_EQ(x.type, y.type) << i;
    const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(x.type));
    auto values = [&](const tinygltf::Model& m, const tinygltf::Accessor& acc) {
      const std::vector<uint8_t> bytes = AccessorBytes(m, acc);
      std::vector<float> out;
      for (size_t at = 0; at < bytes.size();) {
        if (acc.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
          float f = 0;
          std::memcpy(&f, bytes.data() + at, 4);
          out.push_back(f);
          at += 4;
        } else if (acc.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) {
          int16_t q = 0;
          std::memcpy(&q, bytes.data() + at, 2);
          out.push_back(std::max(q / 32767.0f, -1.0f));  // glTF normalized int16
          at += 2;
        } else if (acc.componentType == TINYGLTF_COMPONENT_TYPE_BYTE) {
          out.push_back(std::max(static_cast<int8_t>(bytes[at]) / 127.0f, -1.0f));
          at += 1;
        } else {
          return std::vector<float>();
        }
      }
      return out;
    };
    const std::vector<float> vx = values(more, x);
    const std::vector<float> vy = values(b, y);
    ASSERT_FALSE(vx.empty()) << "accessor " << i;
    ASSERT_EQ(vx.size(), vy.size()) << "accessor " << i;
    for (size_t k = 0; k < vx.size(); ++k) {
      // Quaternions may come back negated (the same rotation); compare per element.
      const size_t first = k - k % static_cast<size_t>(components);
      float sign = 1.0f;
      if (components == 4) {
        float dot = 0.0f;
        for (int c = 0; c < 4; ++c) dot += vx[first + c] * vy[first + c];
        sign = dot < 0.0f ? -1.0f : 1.0f;
      }
      // 8-bit octahedral normals are good to ~2/127; the others far better.
      ASSERT_NEAR(sign * vx[k], vy[k], 0.03f * std::max(1.0f, std::fabs(vy[k])))
          << "accessor " << i << " element " << k;
    }
    ++filtered_compared;
  }
  EXPECT_GE(filtered_compared, 3u) << "one accessor per filter at least";
}

// ---------------------------------------------------------------------------------------
// The Khronos glTF Validator, run on a baked file when node and the script are configured.

std::string Quoted(const std::string& s) { return "\"" + s + "\""; }

TEST(GltfIoValidator, BakedFilesHaveNoErrors) {
  std::vector<std::string> paths;
  std::string error;
  {
    const Rig rig = BuildRig(MakeBoxRigDesc());
    const Recording recording = MakeOneSecondRecording(rig);
    paths.push_back(OutputPath("gltf_io_validator_box.glb"));
    ASSERT_TRUE(WriteGlbFile(rig, &recording, paths.back(), &error)) << error;
  }
  {
    const Rig rig = BuildRig(MakeTwoRootRigDesc());
    Recording recording;  // one frame, bones only
    recording.bones = {rig.FindBone("arm")};
    recording.times = {0.25f};
    recording.transforms = {rig.bones()[recording.bones[0]].rest};
    paths.push_back(OutputPath("gltf_io_validator_two_roots.glb"));
    ASSERT_TRUE(WriteGlbFile(rig, &recording, paths.back(), &error)) << error;
  }
  // Morph targets as sparse, all-zero and dense accessors, with 16- and 32-bit indices.
  paths.push_back(OutputPath("gltf_io_validator_still_swell.glb"));
  ASSERT_TRUE(WriteGlbFile(BuildRig(MakeBoxWithStillAndSwellDesc()), nullptr, paths.back(), &error))
      << error;
  paths.push_back(OutputPath("gltf_io_validator_long_strip.glb"));
  ASSERT_TRUE(WriteGlbFile(BuildRig(MakeLongStripRigDesc()), nullptr, paths.back(), &error))
      << error;

  // The environment wins; otherwise what CMake found when it configured the tests.
  const char* node = EnvOr("ENLIVEN_NODE", ENLIVEN_NODE_DEFAULT);
  const char* script = EnvOr("ENLIVEN_GLTF_VALIDATOR", ENLIVEN_GLTF_VALIDATOR_DEFAULT);
  if (!node || !*node || !script || !*script)
    GTEST_SKIP() << "wrote " << paths.size() << " files to " << ENLIVEN_TEST_OUTPUT_DIR
                 << "; set ENLIVEN_NODE (node executable) and ENLIVEN_GLTF_VALIDATOR "
                    "(tests/tools/validate_gltf.mjs), and ENLIVEN_GLTF_VALIDATOR_MODULES or "
                    "NODE_PATH (the folder holding gltf-validator) to validate them";
  const char* modules =
      EnvOr("ENLIVEN_GLTF_VALIDATOR_MODULES", ENLIVEN_GLTF_VALIDATOR_MODULES_DEFAULT);
  for (const std::string& path : paths) {
    std::string command = Quoted(node) + " " + Quoted(script);
    if (modules && *modules) command += " --modules " + Quoted(modules);
    command += " " + Quoted(path);
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
  }
}

}  // namespace
}  // namespace enliven::animation
