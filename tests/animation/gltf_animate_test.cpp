// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Baking a recording onto the file a rig came from (WriteAnimatedSourceGlb), on real
// third-party models: the result re-imports as the same rig, carries the recorded motion,
// keeps everything the author wrote, and the Khronos validator finds no new error in it.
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
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "enliven/animation/gltf_io.h"
#include "gltf_glb.h"
#include "support/assets.h"
#include "support/model_variants.h"

#ifndef ENLIVEN_TEST_OUTPUT_DIR
#define ENLIVEN_TEST_OUTPUT_DIR "."
#endif

namespace enliven::animation {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr float kSeconds = 3.0f;
constexpr int kFramesPerSecond = 30;

std::vector<uint8_t> ReadBytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

std::string OutputPath(const std::string& file) {
  return (fs::path(ENLIVEN_TEST_OUTPUT_DIR) / file).string();
}

// The JSON of a .gltf or .glb, and a .glb's BIN chunk.
struct Parsed {
  json doc;
  std::vector<uint8_t> bin;
};

Parsed Parse(const fs::path& path) {
  const std::vector<uint8_t> bytes = ReadBytes(path);
  Parsed p;
  if (!gltf::IsGlb(bytes)) {
    p.doc = json::parse(bytes.begin(), bytes.end());
    return p;
  }
  const auto text = gltf::GlbJsonChunk(bytes);
  if (!text) return p;
  p.doc = json::parse(*text);
  const size_t bin_at = gltf::kGlbHeaderSize + gltf::kGlbChunkHeaderSize + text->size();
  if (bin_at + gltf::kGlbChunkHeaderSize <= bytes.size() &&
      gltf::ReadU32(bytes, bin_at + 4) == gltf::kGlbChunkBin) {
    const size_t length = gltf::ReadU32(bytes, bin_at);
    const auto first = bytes.begin() + static_cast<std::ptrdiff_t>(bin_at + 8);
    p.bin.assign(first, first + static_cast<std::ptrdiff_t>(length));
  }
  return p;
}

size_t Count(const json& doc, const char* key) {
  return doc.contains(key) && doc[key].is_array() ? doc[key].size() : 0;
}

// Element `i`, component `c` of a tightly packed float accessor in buffer 0 (the BIN chunk),
// which is where the baker puts its data.
float AccessorFloat(const Parsed& p, size_t accessor, size_t i, size_t c) {
  const json& a = p.doc["accessors"][accessor];
  const json& view = p.doc["bufferViews"][a["bufferView"].get<size_t>()];
  EXPECT_EQ(view["buffer"], 0);
  const std::string type = a["type"];
  const size_t width = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : 4;
  const size_t at = view.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0}) +
                    (i * width + c) * sizeof(float);
  float v = 0.0f;
  if (at + sizeof(float) <= p.bin.size()) std::memcpy(&v, p.bin.data() + at, sizeof(float));
  return v;
}

// ---------------------------------------------------------------------------------------
// The validator, as a set of error codes.

struct ValidatorReport {
  bool ran = false;
  std::set<std::string> codes;
  int errors = 0;
};

// The shared validator runner (tests/support/model_variants.h), with the error codes.
ValidatorReport Validate(const std::string& path) {
  const test::ValidatorReport r = test::RunGltfValidator(path);
  ValidatorReport report;
  report.ran = r.ran;
  report.errors = r.num_errors;
  report.codes = test::ErrorCodes(r);
  return report;
}

std::string Joined(const std::set<std::string>& codes) {
  std::string s;
  for (const std::string& c : codes) s += (s.empty() ? "" : ", ") + c;
  return s.empty() ? "none" : s;
}

// ---------------------------------------------------------------------------------------

Rig LoadRig(const fs::path& path) {
  RigDesc desc;
  std::string error;
  EXPECT_TRUE(LoadRigDescFromGltfFile(path.string(), &desc, &error)) << error;
  Rig rig;
  EXPECT_TRUE(Rig::Build(std::move(desc), &rig, &error)) << error;
  return rig;
}

// Every bone recorded; every third one nods (a rotation about its own x axis), and every
// morph ramps from 0 to 1 at its own pace, so that each channel carries a visible signal.
Recording MakeRecording(const Rig& rig) {
  Recording r;
  r.morph_count = static_cast<uint32_t>(rig.morph_names().size());
  for (size_t b = 0; b < rig.bones().size(); ++b) r.bones.push_back(static_cast<int32_t>(b));
  const int frames = static_cast<int>(kSeconds) * kFramesPerSecond + 1;
  for (int f = 0; f < frames; ++f) {
    const float t = static_cast<float>(f) / kFramesPerSecond;
    r.times.push_back(t);
    for (uint32_t m = 0; m < r.morph_count; ++m)
      r.weights.push_back(
          std::min(1.0f, t / kSeconds * (1.0f + 0.25f * static_cast<float>(m % 4))));
    for (int32_t bone : r.bones) {
      Transform pose = rig.bones()[static_cast<size_t>(bone)].rest;
      if (bone % 3 == 0)
        pose.rotation = glm::normalize(
            pose.rotation * glm::angleAxis(0.5f * std::sin(glm::two_pi<float>() * t / kSeconds),
                                           glm::vec3(1.0f, 0.0f, 0.0f)));
      r.transforms.push_back(pose);
    }
  }
  return r;
}

struct Model {
  const char* label;
  const char* file;  // relative to the assets folder
};

// What a bake promises, checked on one model. `reimport` is false for files the importer
// refuses (required meshopt).
void CheckBake(const Rig& rig, const fs::path& input, const std::string& label, bool reimport) {
  const Recording rec = MakeRecording(rig);
  const std::string out = OutputPath("gltf_animate_" + label + ".glb");
  std::string error;
  ASSERT_TRUE(WriteAnimatedSourceGlb(rig, rec, out, &error)) << error;
  const size_t frames = rec.frame_count();

  // (a) The same rig comes back.
  if (reimport) {
    const Rig again = LoadRig(out);
    ASSERT_EQ(again.bones().size(), rig.bones().size());
    for (size_t b = 0; b < rig.bones().size(); ++b) {
      EXPECT_EQ(again.bones()[b].name, rig.bones()[b].name);
      EXPECT_EQ(again.bones()[b].node, rig.bones()[b].node);
    }
    EXPECT_TRUE(std::equal(again.morph_names().begin(), again.morph_names().end(),
                           rig.morph_names().begin(), rig.morph_names().end()));
  }

  // (b) The file: everything the author wrote, plus one animation with the recording.
  const Parsed before = Parse(input);
  const Parsed after = Parse(out);
  ASSERT_TRUE(after.doc.is_object());
  for (const char* key : {"meshes", "materials", "textures", "images", "samplers", "skins",
                          "scenes", "nodes", "cameras"})
    EXPECT_EQ(Count(after.doc, key), Count(before.doc, key)) << key;
  for (const char* key : {"meshes", "materials", "textures", "samplers", "skins", "scenes",
                          "extensions", "extensionsUsed", "extensionsRequired", "extras", "asset"})
    EXPECT_EQ(after.doc.value(key, json()), before.doc.value(key, json())) << key << " changed";
  // One .glb: every buffer's data in the BIN chunk (buffer 0), bar empty meshopt fallbacks.
  for (size_t i = 1; i < Count(after.doc, "buffers"); ++i)
    EXPECT_FALSE(after.doc["buffers"][i].contains("uri")) << "buffer " << i << " not merged";
  const size_t old_animations = Count(before.doc, "animations");
  ASSERT_EQ(Count(after.doc, "animations"), old_animations + 1);
  for (size_t a = 0; a < old_animations; ++a)
    EXPECT_EQ(after.doc["animations"][a], before.doc["animations"][a]) << "animation " << a;
  const json& anim = after.doc["animations"][old_animations];
  EXPECT_EQ(anim["name"], "Enliven");

  // Channels by (node, path), each with its sampler's input and output accessors.
  std::map<std::pair<int, std::string>, std::pair<size_t, size_t>> channels;
  for (const json& c : anim["channels"]) {
    const json& s = anim["samplers"][c["sampler"].get<size_t>()];
    EXPECT_EQ(s["interpolation"], "LINEAR");
    const auto key =
        std::make_pair(c["target"]["node"].get<int>(), c["target"]["path"].get<std::string>());
    EXPECT_TRUE(
        channels.emplace(key, std::make_pair(s["input"].get<size_t>(), s["output"].get<size_t>()))
            .second)
        << "two channels on node " << key.first << " " << key.second;
  }
  size_t expected_channels = 0;
  const size_t probe = frames / 4;  // a frame where the nod and the ramps are under way
  for (size_t slot = 0; slot < rec.bones.size(); ++slot) {
    const Bone& bone = rig.bones()[static_cast<size_t>(rec.bones[slot])];
    if (bone.node < 0) continue;
    expected_channels += 3;
    for (const char* path : {"translation", "rotation", "scale"}) {
      const auto it = channels.find({bone.node, path});
      ASSERT_NE(it, channels.end()) << bone.name << " " << path;
      EXPECT_EQ(after.doc["accessors"][it->second.first]["count"], frames);
      EXPECT_EQ(after.doc["accessors"][it->second.second]["count"], frames);
    }
    EXPECT_FALSE(after.doc["nodes"][static_cast<size_t>(bone.node)].contains("matrix"));
    const size_t rotation = channels[{bone.node, "rotation"}].second;
    const glm::quat want = glm::normalize(rec.transforms[probe * rec.bones.size() + slot].rotation);
    const glm::quat got(
        AccessorFloat(after, rotation, probe, 3), AccessorFloat(after, rotation, probe, 0),
        AccessorFloat(after, rotation, probe, 1), AccessorFloat(after, rotation, probe, 2));
    EXPECT_NEAR(std::abs(glm::dot(want, got)), 1.0f, 1e-6f) << bone.name;
    const size_t times = channels[{bone.node, "rotation"}].first;
    EXPECT_FLOAT_EQ(AccessorFloat(after, times, probe, 0), rec.times[probe]);
  }
  for (const MorphMesh& m : rig.source().morph_meshes) {
    ++expected_channels;
    const auto it = channels.find({m.node_index, "weights"});
    ASSERT_NE(it, channels.end()) << "weights of node " << m.node_index;
    EXPECT_EQ(after.doc["accessors"][it->second.second]["count"], frames * m.targets.size());
    for (size_t k = 0; k < m.targets.size(); ++k) {
      const int32_t morph = rig.FindMorph(m.targets[k]);
      ASSERT_GE(morph, 0);
      EXPECT_FLOAT_EQ(AccessorFloat(after, it->second.second, probe * m.targets.size() + k, 0),
                      rec.weights[probe * rec.morph_count + static_cast<size_t>(morph)])
          << m.targets[k];
    }
  }
  EXPECT_EQ(channels.size(), expected_channels);
  EXPECT_GT(expected_channels, 0u);

  // (c) No error the source did not already have.
  const ValidatorReport in = Validate(input.string());
  if (!in.ran) {
    std::cout << label << ": validator not configured, not run\n";
    return;
  }
  const ValidatorReport got = Validate(out);
  ASSERT_TRUE(got.ran);
  std::cout << label << ": validator errors: input " << in.errors << " (" << Joined(in.codes)
            << "), output " << got.errors << " (" << Joined(got.codes) << ")\n";
  for (const std::string& code : got.codes)
    EXPECT_TRUE(in.codes.count(code)) << label << ": the bake added validator error " << code;
}

class GltfAnimate : public testing::TestWithParam<Model> {};

TEST_P(GltfAnimate, BakesOntoTheSourceFile) {
  ENLIVEN_ASSETS(dir);
  const fs::path input = test::Asset(dir, GetParam().file);
  ASSERT_TRUE(fs::is_regular_file(input));
  const Rig rig = LoadRig(input);
  ASSERT_FALSE(rig.bones().empty());
  CheckBake(rig, input, GetParam().label, /*reimport=*/true);
}

INSTANTIATE_TEST_SUITE_P(
    Models, GltfAnimate,
    testing::Values(Model{"RobotExpressive", "RobotExpressive/RobotExpressive.glb"},
                    Model{"Godette", "Godette_vrm/Godette_vrm_v4.vrm"},
                    Model{"debug_robot", "debug_robot_vrm/debug_robot.vrm"},
                    Model{"CesiumMan", "CesiumMan/CesiumMan.glb"}, Model{"Fox", "Fox/Fox.glb"},
                    Model{"SimpleSkin", "SimpleSkin/SimpleSkin.gltf"},
                    Model{"AnimatedMorphSphere", "AnimatedMorphSphere/AnimatedMorphSphere.gltf"},
                    Model{"MorphStressTest", "MorphStressTest/MorphStressTest.gltf"}),
    [](const testing::TestParamInfo<Model>& param) { return std::string(param.param.label); });

// gltfpack -cc: buffer 0 is the BIN chunk of compressed data, buffer 1 an empty fallback.
TEST(GltfAnimateMeshopt, BakesOntoAMeshoptFile) {
  ENLIVEN_ASSETS(dir);
  if (test::GltfpackExecutable().empty())
    GTEST_SKIP() << "gltfpack not found at configure time (set ENLIVEN_GLTFPACK)";
  std::string error;
  const std::string packed = test::MakeGltfpackVariant(
      test::Asset(dir, "RobotExpressive/RobotExpressive.glb"), "-cc", "gltf_animate_meshopt_input.glb",
      &error);
  ASSERT_FALSE(packed.empty()) << error;
  const json doc = Parse(packed).doc;
  ASSERT_TRUE(
      doc.value("extensionsRequired", json::array()).dump().find("EXT_meshopt_compression") !=
      std::string::npos);
  // The importer decodes meshopt, so the bake is read back like any other.
  CheckBake(LoadRig(packed), packed, "meshopt", /*reimport=*/true);
}

TEST(GltfAnimateErrors, RefusesWithoutThrowing) {
  std::string error;
  Rig code_rig;
  RigDesc desc;
  desc.bones = {Bone{"root", -1, {}, -1}};
  ASSERT_TRUE(Rig::Build(desc, &code_rig, &error)) << error;
  Recording rec;
  EXPECT_FALSE(WriteAnimatedSourceGlb(code_rig, rec, OutputPath("x.glb"), &error));
  EXPECT_NE(error.find("not loaded from a file"), std::string::npos) << error;

  desc.source.path = OutputPath("gltf_animate_missing_source.glb");
  fs::remove(desc.source.path);  // a previous run writes it below
  Rig missing;
  ASSERT_TRUE(Rig::Build(desc, &missing, &error)) << error;
  EXPECT_FALSE(WriteAnimatedSourceGlb(missing, rec, OutputPath("x.glb"), &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;

  // A file that is not glTF JSON.
  {
    std::ofstream bad(desc.source.path, std::ios::binary);
    bad << "{ not json";
  }
  EXPECT_FALSE(WriteAnimatedSourceGlb(missing, rec, OutputPath("x.glb"), &error));
  EXPECT_NE(error.find("JSON"), std::string::npos) << error;

  // A recording that does not add up.
  rec.times = {0.0f, 0.1f};
  rec.bones = {0};
  rec.transforms = {Transform{}};
  EXPECT_FALSE(WriteAnimatedSourceGlb(missing, rec, OutputPath("x.glb"), &error));
  EXPECT_NE(error.find("transforms"), std::string::npos) << error;
  rec.transforms = {Transform{}, Transform{}};
  rec.times = {0.1f, 0.1f};
  EXPECT_FALSE(WriteAnimatedSourceGlb(missing, rec, OutputPath("x.glb"), &error));
  EXPECT_NE(error.find("increasing"), std::string::npos) << error;

  std::vector<uint8_t> bytes;
  EXPECT_FALSE(WriteAnimatedSourceGlbMemory(missing, rec, nullptr, &error));
}

// A bone's node with a matrix (glTF forbids animating it) gets the same transform as TRS;
// the name "Enliven" already taken gives "Enliven 2".
TEST(GltfAnimateEdits, MatrixNodeAndTakenName) {
  const std::string path = OutputPath("gltf_animate_matrix_source.gltf");
  {
    const json doc = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", {0}}}})},
        {"nodes", json::array({{{"name", "root"},
                                {"children", {1}},
                                {"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1}}},
                               {{"name", "tip"}, {"translation", {0, 1, 0}}}})},
        {"animations", json::array({{{"name", "Enliven"},
                                     {"channels", json::array()},
                                     {"samplers", json::array()},
                                     {"extras", {{"kept", true}}}}})}};
    std::ofstream(path) << doc.dump();
  }
  RigDesc desc;
  std::string error;
  // The importer would refuse the empty animation; the baker does not need it to be valid.
  desc.bones = {Bone{"root", -1, {}, 0}, Bone{"tip", 0, {}, 1}};
  desc.bones[0].rest.translation = {1, 2, 3};
  desc.bones[0].rest.scale = glm::vec3(2.0f);
  desc.source.path = path;
  Rig rig;
  ASSERT_TRUE(Rig::Build(desc, &rig, &error)) << error;
  Recording rec;
  rec.bones = {0};
  rec.times = {0.0f, 0.5f};
  rec.transforms = {rig.bones()[0].rest, rig.bones()[0].rest};
  const std::string out = OutputPath("gltf_animate_matrix.glb");
  ASSERT_TRUE(WriteAnimatedSourceGlb(rig, rec, out, &error)) << error;
  const Parsed p = Parse(out);
  const json& root = p.doc["nodes"][0];
  EXPECT_FALSE(root.contains("matrix"));
  ASSERT_TRUE(root.contains("translation") && root.contains("rotation") && root.contains("scale"))
      << root;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(root["translation"][k].get<double>(), k + 1.0, 1e-9);
    EXPECT_NEAR(root["scale"][k].get<double>(), 2.0, 1e-9);
  }
  EXPECT_NEAR(root["rotation"][3].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(p.doc["nodes"][1], json({{"name", "tip"}, {"translation", {0, 1, 0}}}));
  ASSERT_EQ(Count(p.doc, "animations"), 2u);
  EXPECT_EQ(p.doc["animations"][0]["extras"]["kept"], true);
  EXPECT_EQ(p.doc["animations"][1]["name"], "Enliven 2");
  EXPECT_EQ(p.doc["animations"][1]["channels"].size(), 3u);
  // The animation data became buffer 0, the BIN chunk (the source had no buffer).
  ASSERT_EQ(Count(p.doc, "buffers"), 1u);
  EXPECT_FALSE(p.doc["buffers"][0].contains("uri"));
  EXPECT_EQ(p.doc["buffers"][0]["byteLength"].get<size_t>(), p.bin.size());
}

// A .gltf whose buffer 0 is an empty meshopt fallback (it must stay empty), with an external
// buffer and an external image (a %20 in its URI): the output is one self-contained .glb.
TEST(GltfAnimateEdits, EmbedsExternalFilesAndSparesAFallbackBuffer0) {
  const fs::path dir = fs::path(ENLIVEN_TEST_OUTPUT_DIR) / "gltf_animate_external";
  fs::create_directories(dir);
  std::ofstream(dir / "data.bin", std::ios::binary)
      << std::string("\x01\x02\x03\x04\x05\x06\x07\x08");
  std::ofstream(dir / "my tex.png", std::ios::binary) << "PNGDATA";
  const json fallback = {{"byteLength", 8},
                         {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}};
  const json doc = {{"asset", {{"version", "2.0"}}},
                    {"extensionsUsed", {"EXT_meshopt_compression"}},
                    {"nodes", json::array({{{"name", "root"}}})},
                    {"buffers", json::array({fallback, {{"byteLength", 8}, {"uri", "data.bin"}}})},
                    {"images", json::array({{{"uri", "my%20tex.png"}}})}};
  const fs::path path = dir / "source.gltf";
  std::ofstream(path) << doc.dump();

  RigDesc desc;
  desc.bones = {Bone{"root", -1, {}, 0}};
  desc.source.path = path.string();
  Rig rig;
  std::string error;
  ASSERT_TRUE(Rig::Build(desc, &rig, &error)) << error;
  Recording rec;
  rec.bones = {0};
  rec.times = {0.0f, 1.0f};
  rec.transforms = {Transform{}, Transform{}};
  const std::string out = (dir / "baked.glb").string();
  ASSERT_TRUE(WriteAnimatedSourceGlb(rig, rec, out, &error)) << error;

  const Parsed p = Parse(out);
  EXPECT_TRUE(p.bin.empty()) << "buffer 0 is the fallback; there must be no BIN chunk";
  ASSERT_EQ(Count(p.doc, "buffers"), 3u);
  EXPECT_EQ(p.doc["buffers"][0], fallback);
  EXPECT_EQ(p.doc["buffers"][1]["uri"], "data:application/octet-stream;base64,AQIDBAUGBwg=");
  EXPECT_EQ(p.doc["images"][0]["uri"], "data:image/png;base64,UE5HREFUQQ==");
  const json& animation_buffer = p.doc["buffers"][2];
  EXPECT_EQ(
      animation_buffer["uri"].get<std::string>().rfind("data:application/octet-stream;base64,", 0),
      0u);
  // Times, translations, rotations, scales: (1 + 3 + 4 + 3) floats x 2 frames.
  EXPECT_EQ(animation_buffer["byteLength"], 2 * 11 * sizeof(float));
  for (const json& view : p.doc["bufferViews"]) EXPECT_EQ(view["buffer"], 2);
}

}  // namespace
}  // namespace enliven::animation
