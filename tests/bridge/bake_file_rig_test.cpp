// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Baking a character on a rig loaded from a file, through the C API, as a game would: the
// user's own model comes back with the recorded animation added.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "enliven/enliven.h"
#include "support/assets.h"
#include "support/model_variants.h"

#ifndef ENLIVEN_TEST_OUTPUT_DIR
#define ENLIVEN_TEST_OUTPUT_DIR "."
#endif

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The validator's error codes for `path`; false when the validator is not configured.
bool ErrorCodes(const std::string& path, std::set<std::string>* codes) {
  const enliven::test::ValidatorReport report = enliven::test::RunGltfValidator(path);
  if (!report.ran) return false;
  *codes = enliven::test::ErrorCodes(report);
  return true;
}

json GlbJson(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(file)),
                                std::istreambuf_iterator<char>());
  if (bytes.size() < 20) return json();
  uint32_t length = 0;
  for (int k = 3; k >= 0; --k) length = length << 8 | static_cast<uint8_t>(bytes[12 + k]);
  if (20 + static_cast<size_t>(length) > bytes.size()) return json();
  return json::parse(bytes.begin() + 20, bytes.begin() + 20 + length, nullptr, false);
}

TEST(BakeFileRig, RobotExpressiveThroughTheCApi) {
  ENLIVEN_ASSETS(dir);
  const std::string input =
      enliven::test::Asset(dir, "RobotExpressive/RobotExpressive.glb").string();
  enl_context_desc desc{};
  enl_context* context = nullptr;
  ASSERT_EQ(enl_context_create(&desc, &context), ENL_OK) << enl_last_error();
  enl_rig rig{};
  ASSERT_EQ(enl_rig_create_from_file(context, input.c_str(), &rig), ENL_OK) << enl_last_error();
  enl_character_desc character_desc{};
  character_desc.rig = rig;
  character_desc.seed = 7;
  character_desc.blink_rate_per_min = 30.0f;
  enl_character character{};
  ASSERT_EQ(enl_character_create(context, &character_desc, &character), ENL_OK) << enl_last_error();
  enl_recorder* recorder = nullptr;
  ASSERT_EQ(enl_recorder_create(context, character, &recorder), ENL_OK) << enl_last_error();
  const int frames = 60;  // 2 s at 30 frames a second
  for (int f = 0; f < frames; ++f) {
    ASSERT_EQ(enl_character_update(context, character, 1.0f / 30.0f), ENL_OK) << enl_last_error();
    ASSERT_EQ(enl_recorder_capture(recorder), ENL_OK) << enl_last_error();
  }
  uint32_t captured = 0;
  ASSERT_EQ(enl_recorder_get_frame_count(recorder, &captured), ENL_OK);
  EXPECT_EQ(captured, static_cast<uint32_t>(frames));

  const std::string out = (fs::path(ENLIVEN_TEST_OUTPUT_DIR) / "bake_file_rig_robot.glb").string();
  ASSERT_EQ(enl_recorder_write_glb(recorder, out.c_str()), ENL_OK) << enl_last_error();
  enl_recorder_destroy(recorder);

  // The user's model, with its 14 clips, and one more: the recording.
  const json before = GlbJson(input);
  const json after = GlbJson(out);
  ASSERT_TRUE(after.is_object());
  EXPECT_EQ(after["meshes"], before["meshes"]);
  EXPECT_EQ(after["materials"], before["materials"]);
  EXPECT_EQ(after["skins"], before["skins"]);
  ASSERT_EQ(after["animations"].size(), before["animations"].size() + 1);
  const json& baked = after["animations"].back();
  EXPECT_EQ(baked["name"], "Enliven");
  bool has_weights = false;
  for (const json& c : baked["channels"]) has_weights |= c["target"]["path"] == "weights";
  EXPECT_TRUE(has_weights);
  EXPECT_GT(baked["channels"].size(), 1u);
  for (const json& s : baked["samplers"])
    EXPECT_EQ(after["accessors"][s["input"].get<size_t>()]["count"], frames);

  // It loads again as a rig.
  enl_rig again{};
  EXPECT_EQ(enl_rig_create_from_file(context, out.c_str(), &again), ENL_OK) << enl_last_error();
  enl_context_destroy(context);

  std::set<std::string> input_codes;
  std::set<std::string> output_codes;
  if (!ErrorCodes(input, &input_codes))
    GTEST_SKIP() << "wrote " << out << "; the glTF validator is not configured";
  ASSERT_TRUE(ErrorCodes(out, &output_codes));
  for (const std::string& code : output_codes)
    EXPECT_TRUE(input_codes.count(code)) << "the bake added validator error " << code;
}

// A scene: the built-in character twice and the three real humanoids in one .glb, each
// under a node of its own at its world placement, all their recordings in one animation.
TEST(BakeScene, EveryCharacterInOneFilePlacedAndAnimated) {
  ENLIVEN_ASSETS(dir);
  const std::vector<std::string> models = {
      "builtin", "builtin",
      enliven::test::Asset(dir, "RobotExpressive/RobotExpressive.glb").string(),
      enliven::test::Asset(dir, "Godette_vrm/Godette_vrm_v4.vrm").string(),
      enliven::test::Asset(dir, "debug_robot_vrm/debug_robot.vrm").string()};
  const char* names[] = {"a", "b", "robot", "godette", "debug_robot"};
  const size_t n = models.size();
  enl_context_desc desc{};
  enl_context* context = nullptr;
  ASSERT_EQ(enl_context_create(&desc, &context), ENL_OK) << enl_last_error();
  std::vector<enl_recorder*> recorders;
  std::vector<float> world;
  for (size_t i = 0; i < n; ++i) {
    enl_rig rig{};
    ASSERT_EQ(models[i] == "builtin" ? enl_rig_create_builtin(context, &rig)
                                     : enl_rig_create_from_file(context, models[i].c_str(), &rig),
              ENL_OK)
        << enl_last_error();
    enl_character_desc cd{};
    cd.rig = rig;
    cd.seed = 11 + i;
    enl_character c{};
    ASSERT_EQ(enl_character_create(context, &cd, &c), ENL_OK) << enl_last_error();
    const float m[16] = {1, 0,  0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2.0f * static_cast<float>(i),
                         0, -1, 1};
    world.insert(world.end(), m, m + 16);
    enl_recorder* r = nullptr;
    ASSERT_EQ(enl_recorder_create(context, c, &r), ENL_OK) << enl_last_error();
    recorders.push_back(r);
  }
  for (int f = 0; f < 30; ++f) {
    ASSERT_EQ(enl_context_update(context, 1.0f / 30.0f), ENL_OK) << enl_last_error();
    for (enl_recorder* r : recorders)
      ASSERT_EQ(enl_recorder_capture(r), ENL_OK) << enl_last_error();
  }
  const fs::path out_dir(ENLIVEN_TEST_OUTPUT_DIR);
  const std::string out = (out_dir / "bake_scene.glb").string();
  ASSERT_EQ(enl_recorder_write_scene_glb(recorders.data(), static_cast<uint32_t>(n), names,
                                         world.data(), out.c_str()),
            ENL_OK)
      << enl_last_error();
  // Each alone, to compare with.
  size_t channels_alone = 0, views_alone = 0;
  for (size_t i = 0; i < n; ++i) {
    const std::string one = (out_dir / ("bake_scene_" + std::string(names[i]) + ".glb")).string();
    ASSERT_EQ(enl_recorder_write_glb(recorders[i], one.c_str()), ENL_OK) << enl_last_error();
    const json alone = GlbJson(one);
    channels_alone += alone["animations"].back()["channels"].size();
    views_alone += alone["bufferViews"].size();
  }
  EXPECT_EQ(enl_recorder_write_scene_glb(recorders.data(), 0, names, nullptr, out.c_str()),
            ENL_ERROR_INVALID_ARGUMENT);
  for (enl_recorder* r : recorders) enl_recorder_destroy(r);
  enl_context_destroy(context);

  const json scene = GlbJson(out);
  ASSERT_TRUE(scene.is_object());
  const json& roots = scene["scenes"][0]["nodes"];
  ASSERT_EQ(roots.size(), n);
  std::vector<size_t> parent(scene["nodes"].size(), SIZE_MAX);
  for (size_t k = 0; k < scene["nodes"].size(); ++k)
    for (const json& c : scene["nodes"][k].value("children", json::array()))
      parent[c.get<size_t>()] = k;
  for (size_t i = 0; i < n; ++i) {
    const json& root = scene["nodes"][roots[i].get<size_t>()];
    EXPECT_EQ(root["name"], names[i]);
    EXPECT_FLOAT_EQ(root["matrix"][12].get<float>(), 2.0f * static_cast<float>(i)) << names[i];
  }
  // One animation plays every character: all the recordings' channels, and each
  // character's reach only its own nodes; RobotExpressive's 14 clips are kept beside it.
  const json& animations = scene["animations"];
  ASSERT_EQ(animations.size(), 15u);
  const json& enliven = animations.back();
  EXPECT_EQ(enliven["name"], "Enliven");
  EXPECT_EQ(enliven["channels"].size(), channels_alone);
  std::set<size_t> animated_roots;
  for (const json& c : enliven["channels"]) {
    size_t k = c["target"]["node"].get<size_t>();
    while (parent[k] != SIZE_MAX) k = parent[k];
    animated_roots.insert(k);
  }
  EXPECT_EQ(animated_roots.size(), n) << "every character is animated";
  // The two built-in characters share their mesh's data.
  EXPECT_LT(scene["bufferViews"].size(), views_alone);
  EXPECT_FALSE(scene.contains("extensions")) << "VRM's one-avatar extensions are left out";

  std::set<std::string> allowed, codes;
  for (size_t i = 2; i < n; ++i) {
    std::set<std::string> source;
    if (!ErrorCodes(models[i], &source)) GTEST_SKIP() << "wrote " << out << "; no validator";
    allowed.insert(source.begin(), source.end());
  }
  ASSERT_TRUE(ErrorCodes(out, &codes));
  for (const std::string& code : codes)
    EXPECT_TRUE(allowed.count(code)) << "the scene added validator error " << code;
}

}  // namespace
