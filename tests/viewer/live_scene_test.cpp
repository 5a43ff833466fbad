// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The live viewer's scene without its server (demos/viewer): it must show exactly what
// `enliven scenario` records, send each bone's whole transform, and apply a control post
// whole or not at all.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "control.h"
#include "live_scene.h"
#include "runner.h"
#include "scenario.h"

namespace {

using enliven::scenario::Scenario;
using nlohmann::json;

Scenario Load(const std::string& name) {
  Scenario s;
  enliven::scenario::ScenarioError error;
  enliven::scenario::ParseOptions options;
  const std::string path = std::string(ENLIVEN_SOURCE_DIR) + "/tests/scenarios/" + name;
  EXPECT_TRUE(enliven::scenario::LoadScenarioFile(path, options, &s, &error))
      << enliven::scenario::FormatScenarioError(error);
  return s;
}

std::string CacheDir() {
  const auto dir = std::filesystem::path(ENLIVEN_TEST_OUTPUT_DIR) / "viewer" /
                   ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Every frame the viewer computes is the runner's frame of the same index, bit for bit:
// profiles and their reloads, expressions, bone inputs, paths with an awareness radius and
// targets on another character's eyes all play in the viewer as they do in a scenario run.
TEST(LiveScene, PlaysExactlyWhatTheScenarioRunnerRecords) {
  for (const char* file : {"biceps_expression.json", "awareness_radius.json", "two_npcs_talking.json",
                           "profile_hot_reload.json", "player_walks_past.json"}) {
    SCOPED_TRACE(file);
    const Scenario s = Load(file);
    enliven::scenario::RunResult run;
    std::string error;
    ASSERT_TRUE(enliven::scenario::RunScenario(s, {}, &run, &error)) << error;
    viewer::LiveScene scene;
    ASSERT_TRUE(scene.Load(s, CacheDir(), &error)) << error;
    const auto& characters = scene.live().characters();
    ASSERT_EQ(characters.size(), run.trace.characters.size());
    const float dt = static_cast<float>(1.0 / s.fps);
    size_t compared = 0;
    for (size_t f = 0; f < run.trace.characters[0].frames.size(); ++f) {
      if (f > 0) {
        ASSERT_TRUE(scene.Step(dt, &error)) << error;
      }
      for (size_t i = 0; i < characters.size(); ++i) {
        const enliven::scenario::Frame& want = run.trace.characters[i].frames[f];
        std::vector<float> weights(want.weights.size());
        std::vector<enl_bone_pose> bones(want.bones.size());
        enl_context* ctx = scene.live().context();
        if (!weights.empty()) {
          ASSERT_EQ(enl_character_get_morph_weights(ctx, characters[i].handle, weights.data(),
                                                    static_cast<uint32_t>(weights.size())), ENL_OK);
        }
        ASSERT_EQ(enl_character_get_bone_poses(ctx, characters[i].handle, ENL_BONE_SPACE_LOCAL, bones.data(),
                                               static_cast<uint32_t>(bones.size())), ENL_OK);
        ASSERT_EQ(std::memcmp(weights.data(), want.weights.data(), weights.size() * sizeof(float)), 0)
            << "weights of " << run.trace.characters[i].id << " at frame " << f;
        ASSERT_EQ(std::memcmp(bones.data(), want.bones.data(), bones.size() * sizeof(enl_bone_pose)), 0)
            << "bones of " << run.trace.characters[i].id << " at frame " << f;
        ++compared;
      }
    }
    EXPECT_GT(compared, 400u);
    EXPECT_EQ(scene.live().event_failures().size(), run.event_failures.size());
  }
}

// The page poses each driven bone from its rotation, translation and scale: the biceps of
// biceps_expression.json bulges (scale 1.375 with the forearm bent 90 degrees) and the
// shoulders lift with each breath.
TEST(LiveScene, APoseCarriesEachBonesWholeLocalTransform) {
  const Scenario s = Load("biceps_expression.json");
  viewer::LiveScene scene;
  std::string error;
  ASSERT_TRUE(scene.Load(s, CacheDir(), &error)) << error;
  const json info = scene.SceneJson()["characters"][0];
  int biceps = -1, shoulder = -1;
  for (size_t b = 0; b < info["bones"].size(); ++b) {
    if (info["bones"][b]["name"] == "leftBiceps") biceps = static_cast<int>(b);
    if (info["bones"][b]["role"] == "leftShoulder") shoulder = static_cast<int>(b);
  }
  ASSERT_GE(biceps, 0);
  ASSERT_GE(shoulder, 0);
  float lowest = 1e9f, highest = -1e9f;
  for (int f = 0; f < 3 * 60; ++f) {
    ASSERT_TRUE(scene.Step(1.0f / 60.0f, &error)) << error;
    const json bone = scene.PoseJson()["characters"][0]["bones"][shoulder];
    ASSERT_EQ(bone.size(), 10u);
    lowest = std::min(lowest, bone[5].get<float>());
    highest = std::max(highest, bone[5].get<float>());
  }
  const json bone = scene.PoseJson()["characters"][0]["bones"][biceps];
  EXPECT_NEAR(bone[8].get<float>(), 1.375f, 0.002f);  // the expression's scale, Y
  EXPECT_GT(highest - lowest, 0.001f);                // a breath lifts the shoulder (metres)
}

json Post(const char* text) { return json::parse(text); }

// A post with any bad key is refused whole: nothing of it reaches the character, and the
// reason names the key.
TEST(Control, ARefusedPostChangesNothing) {
  const Scenario s = Load("two_npcs_talking.json");
  viewer::LiveScene scene;
  std::string error;
  ASSERT_TRUE(scene.Load(s, "", &error)) << error;  // no models baked...
  EXPECT_TRUE(scene.SceneJson()["characters"][1]["model"].is_null());  // ...and none named
  viewer::ControlRequest q;
  ASSERT_TRUE(viewer::ParseControl(Post(R"({"id": "a", "fatigue": 0.25, "emotions": {"joy": 0.5},
      "conversation": "speaking", "lod": 1, "target": [1, 1.6, 2]})"), &q, &error)) << error;
  ASSERT_TRUE(scene.Control(q, &error)) << error;
  const json before = scene.PoseJson()["characters"][0];
  EXPECT_EQ(before["state"]["fatigue"], 0.25f);
  EXPECT_EQ(before["emotions"]["joy"], 0.5f);
  EXPECT_EQ(before["conversation"], "speaking");
  EXPECT_EQ(before["lod"], 1);
  EXPECT_EQ(before["target"], json({1.0f, 1.6f, 2.0f}));

  const struct {
    const char* post;
    const char* says;
  } bad[] = {
      {R"({"id": "a", "fatigue": 0.9, "emotions": {"joy": 2}})", "emotions.joy"},
      {R"({"id": "a", "pain": 0.5, "emotions": {"glee": 1}})", "glee"},
      {R"({"id": "a", "fatigue": 0.9, "lod": 7})", "lod"},
      {R"({"id": "a", "fatigue": 0.9, "lod": 1.5})", "lod"},
      {R"({"id": "a", "fatigue": 0.9, "target": [1e30, 0, 0]})", "target[0]"},
      {R"({"id": "a", "fatigue": 0.9, "target": [1, 2]})", "target"},
      {R"({"id": "a", "fatigue": 0.9, "conversation": "shouting"})", "conversation"},
      {R"({"id": "a", "fatigue": 0.9, "blink": "yes"})", "blink"},
      {R"({"id": "a", "fatigue": 0.9, "fatigeu": 1})", "fatigeu"},
      {R"({"id": "a", "pleasure": -1.5})", "pleasure"},
      {R"({"fatigue": 0.9})", "id"},
      {R"([1, 2])", "id"},
  };
  for (const auto& b : bad) {
    SCOPED_TRACE(b.post);
    error.clear();
    EXPECT_FALSE(viewer::ParseControl(Post(b.post), &q, &error));
    EXPECT_NE(error.find(b.says), std::string::npos) << error;
  }
  // A well-formed post for a character the scene does not have.
  ASSERT_TRUE(viewer::ParseControl(Post(R"({"id": "nobody", "fatigue": 1})"), &q, &error));
  EXPECT_FALSE(scene.Control(q, &error));
  EXPECT_NE(error.find("nobody"), std::string::npos) << error;
  ASSERT_TRUE(scene.Step(1.0f / 60.0f, &error)) << error;
  const json after = scene.PoseJson()["characters"][0];
  for (const char* key : {"state", "emotions", "conversation", "lod", "target"})
    EXPECT_EQ(after[key], before[key]) << key;
}

// Degrees between where the character looks (the C API's gaze) and `point`.
float GazeErrorDeg(const viewer::LiveScene& scene, size_t i, const float point[3]) {
  enl_gaze_state g{};
  EXPECT_EQ(enl_character_get_gaze(scene.live().context(), scene.live().characters()[i].handle, &g), ENL_OK);
  float to[3], dot = 0, len = 0;
  for (int k = 0; k < 3; ++k) to[k] = point[k] - g.origin[k], len += to[k] * to[k];
  for (int k = 0; k < 3; ++k) dot += g.direction[k] * to[k];
  return std::acos(std::clamp(dot / std::sqrt(len), -1.0f, 1.0f)) * 57.2957795f;
}

// The page's target replaces the timeline's moving one (here: the other character's
// eyes): the gaze leaves the other's eyes for the page's point; null lets go.
TEST(Control, ThePagesTargetReplacesTheTimelines) {
  const Scenario s = Load("two_npcs_talking.json");
  viewer::LiveScene scene;
  std::string error;
  ASSERT_TRUE(scene.Load(s, CacheDir(), &error)) << error;
  for (int f = 0; f < 180; ++f) ASSERT_TRUE(scene.Step(1.0f / 60.0f, &error)) << error;
  const float* b_eyes = scene.live().characters()[1].eyes;
  EXPECT_LT(GazeErrorDeg(scene, 0, b_eyes), 5.0f);  // a looks at b's eyes
  // a stands at the origin turned 30 degrees; b is at +Z. The page's point is 1.5 m away
  // on a's other side, 60 degrees from b.
  const float point[3] = {1.3f, 1.6f, 0.75f};
  viewer::ControlRequest q;
  ASSERT_TRUE(viewer::ParseControl(Post(R"({"id": "a", "target": [1.3, 1.6, 0.75]})"), &q, &error));
  ASSERT_TRUE(scene.Control(q, &error)) << error;
  for (int f = 0; f < 90; ++f) ASSERT_TRUE(scene.Step(1.0f / 60.0f, &error)) << error;
  EXPECT_LT(GazeErrorDeg(scene, 0, point), 5.0f);
  EXPECT_GT(GazeErrorDeg(scene, 0, scene.live().characters()[1].eyes), 40.0f);
  ASSERT_TRUE(viewer::ParseControl(Post(R"({"id": "a", "target": null})"), &q, &error));
  ASSERT_TRUE(scene.Control(q, &error)) << error;
  ASSERT_TRUE(scene.Step(1.0f / 60.0f, &error)) << error;
  enl_gaze_state gaze{};
  ASSERT_EQ(enl_character_get_gaze(scene.live().context(), scene.live().characters()[0].handle, &gaze), ENL_OK);
  EXPECT_FALSE(gaze.has_target);
}

}  // namespace
