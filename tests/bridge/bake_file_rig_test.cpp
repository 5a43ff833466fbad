// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Baking a character on a rig loaded from a file, through the C API, as a game would: the
// user's own model comes back with the recorded animation added.
#include <gtest/gtest.h>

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

}  // namespace
