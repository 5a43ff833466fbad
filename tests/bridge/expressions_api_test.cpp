// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Channel expressions through the C API, measured from the pose: the classic biceps
// example driven by a forearm the engine poses itself, errors with positions, cycles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "support/character_fixture.h"

namespace enliven::test {
namespace {

constexpr float kPi = 3.14159265f;

enl_expressions BicepsExpressions(enl_context* ctx) {
  enl_expression_desc d{};
  d.output = "leftBiceps.scale";
  d.expression = "leftLowerArm.rotX / 240 + 1";
  d.min = 1.0f;
  d.max = 1.5f;
  d.has_limits = 1;
  enl_expressions set{};
  EXPECT_EQ(enl_expressions_create(ctx, &d, 1, &set, nullptr), ENL_OK) << enl_last_error();
  return set;
}

// Feeds the engine's forearm pose: a bend of `deg` about X, as a full local transform.
void BendForearm(CharacterFixture& f, enl_character c, float deg) {
  const int fa = f.BoneIndex(c, "leftLowerArm");
  enl_bone_pose p = f.Bones(c, ENL_BONE_SPACE_LOCAL)[fa];
  const float half = 0.5f * deg * kPi / 180.0f;
  p.rotation[0] = std::sin(half);
  p.rotation[1] = 0;
  p.rotation[2] = 0;
  p.rotation[3] = std::cos(half);
  ASSERT_EQ(enl_character_set_input_bones(f.context(), c, ENL_BONE_SPACE_LOCAL, &p, 1), ENL_OK)
      << enl_last_error();
}

float BicepsScale(CharacterFixture& f, enl_character c) {
  return f.Bones(c)[f.BoneIndex(c, "leftBiceps")].scale[0];
}

TEST(Expressions, BicepsBulgesAsTheEngineBendsTheForearm) {
  CharacterFixture f;
  const enl_character c = f.Create(1);
  ASSERT_EQ(enl_character_set_expressions(f.context(), c, BicepsExpressions(f.context())), ENL_OK);
  const std::pair<float, float> cases[] = {{0, 1.0f}, {60, 1.25f}, {120, 1.5f}, {150, 1.5f},
                                           {-40, 1.0f}};
  for (auto [deg, scale] : cases) {
    BendForearm(f, c, deg);
    ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / 60.0f), ENL_OK);
    EXPECT_NEAR(BicepsScale(f, c), scale, 1e-4f) << deg << " degrees";
  }
  // All three axes follow a uniform "scale" channel.
  const enl_bone_pose b = f.Bones(c)[f.BoneIndex(c, "leftBiceps")];
  EXPECT_FLOAT_EQ(b.scale[1], b.scale[0]);
  EXPECT_FLOAT_EQ(b.scale[2], b.scale[0]);
}

TEST(Expressions, RemovingTheSetPutsTheBicepsBackToRest) {
  CharacterFixture f;
  const enl_character c = f.Create(1);
  const enl_expressions set = BicepsExpressions(f.context());
  ASSERT_EQ(enl_character_set_expressions(f.context(), c, set), ENL_OK);
  BendForearm(f, c, 120);
  enl_character_update(f.context(), c, 0.016f);
  ASSERT_NEAR(BicepsScale(f, c), 1.5f, 1e-4f);
  ASSERT_EQ(enl_expressions_destroy(f.context(), set), ENL_OK);
  enl_character_update(f.context(), c, 0.016f);
  EXPECT_FLOAT_EQ(BicepsScale(f, c), 1.0f);
  EXPECT_EQ(enl_character_set_expressions(f.context(), c, set), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_expressions_destroy(f.context(), set), ENL_ERROR_INVALID_HANDLE);
}

// The pose keeps translations and scales only for the bones the body moves, with one
// entry at rest that every other bone reads (pose_buffers.h): a set that moves or scales
// another bone gives the character an entry for every bone, and the others stay as they
// were. Compared bit for bit with a twin on the same seed and no set.
TEST(Expressions, ABoneASetMovesOrScalesMovesAloneAndTheRestStayTheTwinsPose) {
  CharacterFixture f;
  const enl_character with = f.Create(7), twin = f.Create(7);
  enl_expression_desc d[2]{};
  d[0].output = "leftBiceps.scale";
  d[0].expression = "1.2";
  d[1].output = "rightUpperArm.ty";
  d[1].expression = "0.01";
  enl_expressions set{};
  ASSERT_EQ(enl_expressions_create(f.context(), d, 2, &set, nullptr), ENL_OK) << enl_last_error();
  for (int frame = 0; frame < 30; ++frame)
    ASSERT_EQ(enl_context_update(f.context(), 1.0f / 60.0f), ENL_OK);
  ASSERT_EQ(enl_character_set_expressions(f.context(), with, set), ENL_OK) << enl_last_error();
  const int biceps = f.BoneIndex(with, "leftBiceps"), arm = f.BoneIndex(with, "rightUpperArm");
  auto same = [](const enl_bone_pose& a, const enl_bone_pose& b) {
    return std::memcmp(&a, &b, sizeof(a)) == 0;
  };
  for (int frame = 0; frame < 30; ++frame) {
    ASSERT_EQ(enl_context_update(f.context(), 1.0f / 60.0f), ENL_OK);
    const std::vector<enl_bone_pose> a = f.Bones(with), b = f.Bones(twin);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      if (static_cast<int>(k) == biceps) {
        EXPECT_EQ(a[k].scale[0], 1.2f);
        EXPECT_EQ(a[k].scale[2], 1.2f);
        EXPECT_EQ(a[k].translation[1], 0.0f);
      } else if (static_cast<int>(k) == arm) {
        EXPECT_EQ(a[k].translation[1], 0.01f);
        EXPECT_EQ(a[k].scale[1], 1.0f);
      } else {
        EXPECT_TRUE(same(a[k], b[k])) << "bone " << k << ", frame " << frame;
      }
    }
  }
  // Taken away, the set leaves both bones at rest: the twin's pose again.
  ASSERT_EQ(enl_character_set_expressions(f.context(), with, enl_expressions{}), ENL_OK);
  ASSERT_EQ(enl_context_update(f.context(), 1.0f / 60.0f), ENL_OK);
  const std::vector<enl_bone_pose> a = f.Bones(with), b = f.Bones(twin);
  for (size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(same(a[k], b[k])) << "bone " << k;
}

TEST(Expressions, ReadEnlivensOwnPoseWhenTheEngineFeedsNothing) {
  CharacterFixture f;
  const enl_character c = f.Create(5);
  enl_expression_desc d{};
  d.output = "jawOpen";
  d.expression = "clamp(breath.lung, 0, 1) * 0.5";
  enl_expressions set{};
  ASSERT_EQ(enl_expressions_create(f.context(), &d, 1, &set, nullptr), ENL_OK) << enl_last_error();
  ASSERT_EQ(enl_character_set_expressions(f.context(), c, set), ENL_OK);
  const int jaw = f.MorphIndex(c, "jawOpen");
  float hi = 0;
  for (int i = 0; i < 600; ++i) {
    enl_character_update(f.context(), c, 1.0f / 60.0f);
    enl_breathing_state s{};
    enl_character_get_breathing(f.context(), c, &s);
    EXPECT_NEAR(f.Weights(c)[jaw], 0.5f * s.lung, 1e-5f);
    hi = std::max(hi, f.Weights(c)[jaw]);
  }
  EXPECT_GT(hi, 0.3f);
}

TEST(Expressions, JsonFileAndChains) {
  const std::string path = std::string(ENLIVEN_TEST_OUTPUT_DIR) + "/biceps.json";
  if (std::FILE* fp = std::fopen(path.c_str(), "wb")) {
    std::fputs(R"({"expressions": [
      {"output": "rightBiceps.scale", "expression": "leftBiceps.scale"},
      {"output": "leftBiceps.scale", "expression": "leftLowerArm.rotX / 240 + 1",
       "min": 1, "max": 1.5}]})",
               fp);
    std::fclose(fp);
  }
  CharacterFixture f;
  const enl_character c = f.Create(2);
  enl_expressions set{};
  ASSERT_EQ(enl_expressions_create_from_file(f.context(), path.c_str(), &set, nullptr), ENL_OK)
      << enl_last_error();
  ASSERT_EQ(enl_character_set_expressions(f.context(), c, set), ENL_OK);
  BendForearm(f, c, 90);
  enl_character_update(f.context(), c, 0.016f);
  const float right = f.Bones(c)[f.BoneIndex(c, "rightBiceps")].scale[0];
  EXPECT_NEAR(right, 1.375f, 1e-4f);  // evaluated after the expression it reads
}

TEST(Expressions, ErrorsNameTheExpressionAndPosition) {
  CharacterFixture f;
  enl_expression_desc d[2] = {};
  d[0].output = "leftBiceps.scale";
  d[0].expression = "leftLowerArm.rotX / ";
  enl_expressions set{};
  enl_expression_error e{};
  EXPECT_EQ(enl_expressions_create(f.context(), d, 1, &set, &e), ENL_ERROR_INVALID_DATA);
  EXPECT_EQ(e.index, 0);
  EXPECT_GE(e.position, 18);
  EXPECT_NE(std::string(enl_last_error()).find("leftLowerArm.rotX /"), std::string::npos);

  d[0].expression = "leftForeArm.rotX / 240";  // misspelt
  EXPECT_EQ(enl_expressions_create(f.context(), d, 1, &set, &e), ENL_ERROR_INVALID_DATA);
  EXPECT_EQ(e.position, 0);
  EXPECT_NE(std::string(enl_last_error()).find("leftForeArm.rotX"), std::string::npos);

  d[0].output = "time";  // read-only
  d[0].expression = "1";
  EXPECT_EQ(enl_expressions_create(f.context(), d, 1, &set, &e), ENL_ERROR_INVALID_DATA);

  // A cycle: nothing is applied.
  d[0].output = "leftBiceps.scale";
  d[0].expression = "rightBiceps.scale";
  d[1].output = "rightBiceps.scale";
  d[1].expression = "leftBiceps.scale + 1";
  EXPECT_EQ(enl_expressions_create(f.context(), d, 2, &set, &e), ENL_ERROR_INVALID_DATA);
  EXPECT_EQ(e.index, -1);
  EXPECT_NE(std::string(enl_last_error()).find("cycle"), std::string::npos);

  EXPECT_EQ(enl_expressions_create_from_json(f.context(), "{\"expressions\": [}", &set, &e),
            ENL_ERROR_INVALID_DATA);
  EXPECT_EQ(enl_expressions_create_from_json(
                f.context(), R"({"expressions": [{"output": "jawOpen", "expresion": "1"}]})", &set,
                &e),
            ENL_ERROR_INVALID_DATA);
  EXPECT_NE(std::string(enl_last_error()).find("expresion"), std::string::npos);
}

TEST(Expressions, ApiRejectsBadInput) {
  CharacterFixture f;
  const enl_character c = f.Create(1);
  enl_expressions set{};
  enl_expression_desc d{};
  EXPECT_EQ(enl_expressions_create(nullptr, &d, 1, &set, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_expressions_create(f.context(), nullptr, 1, &set, nullptr),
            ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_expressions_create(f.context(), &d, 1, nullptr, nullptr),
            ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_expressions_create(f.context(), &d, 1, &set, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_expressions_create_from_json(f.context(), nullptr, &set, nullptr),
            ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_expressions_create_from_file(f.context(), "/nonexistent.json", &set, nullptr),
            ENL_ERROR_IO);
  EXPECT_EQ(enl_expressions_destroy(f.context(), enl_expressions{0}), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_set_expressions(f.context(), c, enl_expressions{77}),
            ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_set_expressions(f.context(), c, enl_expressions{0}), ENL_OK);  // clears
  EXPECT_EQ(enl_character_set_expressions(f.context(), enl_character{0}, enl_expressions{0}),
            ENL_ERROR_INVALID_HANDLE);
}

// After a day of play a time-relative expression still moves by the same amount every
// frame: `time` reaches the expression in double (docs/expressions.md), not as a float
// whose spacing at 86400 s is 7.8 ms.
TEST(Expressions, TimeStaysExactAfterADayOfPlay) {
  CharacterFixture f;
  const enl_character c = f.Create(4);
  constexpr double kT0 = 86400.0;
  enl_expression_desc d{};
  d.output = "jawOpen";
  d.expression = "(time - 86400) / 2";
  d.min = 0.0f;
  d.max = 1.0f;
  d.has_limits = 1;
  enl_expressions set{};
  ASSERT_EQ(enl_expressions_create(f.context(), &d, 1, &set, nullptr), ENL_OK) << enl_last_error();
  ASSERT_EQ(enl_character_set_expressions(f.context(), c, set), ENL_OK);
  for (int i = 0; i < 1440; ++i) ASSERT_EQ(enl_character_update(f.context(), c, 60.0f), ENL_OK);
  const int jaw = f.MorphIndex(c, "jawOpen");
  ASSERT_GE(jaw, 0);
  double t = 0.0;
  float last = -1.0f;
  for (int frame = 0; frame < 60; ++frame) {
    ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / 60.0f), ENL_OK);
    ASSERT_EQ(enl_character_get_time(f.context(), c, &t), ENL_OK);
    const float w = f.Weights(c)[jaw];
    EXPECT_NEAR(w, (t - kT0) / 2.0, 1e-6) << "t = " << t;
    if (last >= 0.0f) {
      EXPECT_NEAR(w - last, 1.0 / 120.0, 1e-5) << "frame " << frame;
    }
    last = w;
  }
  EXPECT_GT(last, 0.45f);
}

// An expression that overrides a face channel and then goes leaves the profile's face
// behind, even when the mood has long settled (the face stage rewrites the profile's
// base only when something changed it).
TEST(ExpressionsApi, RemovingASetBringsBackTheSettledFace) {
  CharacterFixture f;
  const enl_character plain = f.Create(5), with = f.Create(5);
  for (enl_character c : {plain, with}) enl_character_set_emotion(f.context(), c, ENL_EMOTION_JOY, 1.0f);
  enl_expression_desc d{"cheekSquintLeft", "0", 0.0f, 1.0f, 1};
  enl_expressions set{};
  ASSERT_EQ(enl_expressions_create(f.context(), &d, 1, &set, nullptr), ENL_OK) << enl_last_error();
  ASSERT_EQ(enl_character_set_expressions(f.context(), with, set), ENL_OK);
  for (int k = 0; k < 200 * 30; ++k)
    for (enl_character c : {plain, with}) enl_character_update(f.context(), c, 1.0f / 30.0f);
  const int smile = f.MorphIndex(with, "cheekSquintLeft");
  ASSERT_GE(smile, 0);
  EXPECT_EQ(f.Weights(with)[static_cast<size_t>(smile)], 0.0f) << "the expression holds it at 0";
  ASSERT_EQ(enl_character_set_expressions(f.context(), with, enl_expressions{}), ENL_OK);
  for (enl_character c : {plain, with}) enl_character_update(f.context(), c, 1.0f / 30.0f);
  EXPECT_GT(f.Weights(plain)[static_cast<size_t>(smile)], 0.3f);
  EXPECT_EQ(f.Weights(with), f.Weights(plain));
}

}  // namespace
}  // namespace enliven::test
