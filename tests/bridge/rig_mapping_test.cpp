// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Mapping files, the binding report and the face retarget, through the C API (and the
// retarget's VRM rules on their own).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "enliven/enliven.h"
#include "enliven/runtime/face_retarget.h"
#include "enliven/runtime/rig_mapping.h"
#include "support/assets.h"
#include "support/character_fixture.h"

namespace enliven::test {
namespace {

namespace fs = std::filesystem;

class MappedRig {
 public:
  MappedRig() { EXPECT_EQ(enl_context_create(nullptr, &context_), ENL_OK); }
  ~MappedRig() { enl_context_destroy(context_); }
  MappedRig(const MappedRig&) = delete;
  MappedRig& operator=(const MappedRig&) = delete;

  enl_result Load(const fs::path& model, const char* mapping_json, enl_mapping_error* error = nullptr,
                  const char* mapping_path = nullptr) {
    const std::string path = model.string();
    enl_rig_desc desc{};
    desc.path = path.c_str();
    desc.mapping_json = mapping_json;
    desc.mapping_path = mapping_path;
    desc.mapping_name = "test_mapping.json";
    return enl_rig_create(context_, &desc, &rig_, error);
  }

  enl_character Character() {
    enl_character_desc desc{};
    desc.rig = rig_;
    desc.seed = 3;
    enl_character c{};
    EXPECT_EQ(enl_character_create(context_, &desc, &c), ENL_OK) << enl_last_error();
    return c;
  }

  float Weight(enl_character c, const char* morph) const { return MorphWeight(context_, c, morph); }

  /// The report entry of `kind` for `channel`, or an entry with kind -1.
  enl_binding_entry Entry(int32_t kind, const std::string& channel) const {
    enl_rig_info info{};
    enl_rig_get_info(context_, rig_, &info);
    for (uint32_t i = 0; i < info.binding_count; ++i) {
      enl_binding_entry e{};
      enl_rig_get_binding_entry(context_, rig_, i, &e);
      if (e.kind == kind && channel == e.channel) return e;
    }
    enl_binding_entry none{};
    none.kind = -1;
    return none;
  }

  enl_context* context() const { return context_; }
  enl_rig rig() const { return rig_; }

 private:
  enl_context* context_ = nullptr;
  enl_rig rig_{};
};

void Simulate(enl_context* context, float seconds) {
  for (int f = 0; f < static_cast<int>(seconds * 60.0f); ++f) enl_context_update(context, 1.0f / 60.0f);
}

TEST(RigMapping, RobotExpressiveShowsAngerOnItsOwnAngryTargetWithoutAMapping) {
  ENLIVEN_ASSETS(dir);
  MappedRig r;
  ASSERT_EQ(r.Load(Asset(dir, "RobotExpressive/RobotExpressive.glb"), nullptr), ENL_OK) << enl_last_error();
  const enl_character c = r.Character();
  Simulate(r.context(), 1.0f);
  EXPECT_LT(r.Weight(c, "Angry"), 0.01f);
  ASSERT_EQ(enl_character_set_emotion(r.context(), c, ENL_EMOTION_ANGER, 1.0f), ENL_OK);
  Simulate(r.context(), 2.0f);
  EXPECT_GT(r.Weight(c, "Angry"), 0.9f);
  EXPECT_LT(r.Weight(c, "Sad"), 0.01f);
  const enl_binding_entry e = r.Entry(ENL_BINDING_EXPRESSION, "morph Angry");
  ASSERT_EQ(e.kind, ENL_BINDING_EXPRESSION);
  EXPECT_STREQ(e.bound_to, "anger");
  EXPECT_STREQ(e.source, "morph name");
}

TEST(RigMapping, AMappingDrivesARigMorphWithWeightsAndCurves) {
  ENLIVEN_ASSETS(dir);
  MappedRig r;
  const char* mapping = R"({
    // joy shows, halved, on the robot's Sad target; Surprised follows fear through a curve
    "outputs": {
      "Sad": {"from": "joy", "weight": 0.5},
      "Surprised": {"from": [{"input": "fear", "curve": [[0, 0], [0.5, 1]]}]}
    }
  })";
  ASSERT_EQ(r.Load(Asset(dir, "RobotExpressive/RobotExpressive.glb"), mapping), ENL_OK) << enl_last_error();
  const enl_character c = r.Character();
  ASSERT_EQ(enl_character_set_emotion(r.context(), c, ENL_EMOTION_JOY, 1.0f), ENL_OK);
  ASSERT_EQ(enl_character_set_emotion(r.context(), c, ENL_EMOTION_FEAR, 0.5f), ENL_OK);
  Simulate(r.context(), 2.0f);
  EXPECT_NEAR(r.Weight(c, "Sad"), 0.5f, 0.02f);
  EXPECT_GT(r.Weight(c, "Surprised"), 0.95f);
  // Angry is still driven automatically (the mapping did not name it), and stays at 0.
  EXPECT_LT(r.Weight(c, "Angry"), 0.01f);
  EXPECT_STREQ(r.Entry(ENL_BINDING_EXPRESSION, "morph Sad").source, "mapping");
}

TEST(RigMapping, BonesAndFacingFromTheMappingWin) {
  ENLIVEN_ASSETS(dir);
  MappedRig r;
  const char* mapping = R"({"bones": {"head": "Neck", "neck": null}, "facing": "-z"})";
  ASSERT_EQ(r.Load(Asset(dir, "RobotExpressive/RobotExpressive.glb"), mapping), ENL_OK) << enl_last_error();
  const enl_binding_entry head = r.Entry(ENL_BINDING_BONE, "head");
  EXPECT_STREQ(head.bound_to, "Neck");
  EXPECT_STREQ(head.source, "mapping");
  EXPECT_STREQ(r.Entry(ENL_BINDING_BONE, "neck").bound_to, "");
  enl_rig_info info{};
  ASSERT_EQ(enl_rig_get_info(r.context(), r.rig(), &info), ENL_OK);
  EXPECT_EQ(info.facing_source, 3);
  EXPECT_FLOAT_EQ(info.forward[2], -1.0f);
  const char* text = nullptr;
  ASSERT_EQ(enl_rig_get_binding_report(r.context(), r.rig(), &text), ENL_OK);
  EXPECT_NE(std::strstr(text, "bone head <- Neck [mapping]"), nullptr) << text;
}

struct BadMapping {
  const char* json;
  int line, column;
  const char* key;
  const char* says;
};

TEST(RigMapping, BadMappingsAreRefusedWithTheirPosition) {
  ENLIVEN_ASSETS(dir);
  const BadMapping cases[] = {
      {"{\n  \"bones\": {\"head\": \"NoSuchBone\"}\n}", 2, 13, "/bones/head", "no bone named"},
      {"{\n  \"bones\": {\"heda\": \"Head\"}\n}", 2, 13, "/bones/heda", "unknown role"},
      {"{\"morphs\": {\"eyeBlinkLeft\": \"Nope\"}}", 1, 13, "/morphs/eyeBlinkLeft", "no morph target"},
      {"{\n\"outputs\": {\n  \"Angry\": {\"from\": \"angr\"}\n}}", 3, 13, "/outputs/Angry/from",
       "unknown input"},
      {"{\"outputs\": {\"Missing\": \"joy\"}}", 1, 14, "/outputs/Missing", "no morph target or expression"},
      {"{\"outputs\": {\"Sad\": {\"from\": \"joy\", \"curve\": [[1, 0], [0, 1]]}}}", 1, 55,
       "/outputs/Sad/curve/1", "bad curve"},
      {"{\"facing\": \"up\"}", 1, 2, "/facing", "facing is"},
      {"{\"bones\": [1, 2]}", 1, 2, "/bones", "expected an object"},
      {"{\"bonez\": {}}", 1, 2, "/bonez", "unknown key"},
      {"{\"bones\": {\"head\": \"Head\",}}", 1, 27, "/bones", "syntax error"},
  };
  for (const BadMapping& c : cases) {
    MappedRig r;
    enl_mapping_error error{};
    EXPECT_EQ(r.Load(Asset(dir, "RobotExpressive/RobotExpressive.glb"), c.json, &error),
              ENL_ERROR_INVALID_DATA)
        << c.json;
    EXPECT_EQ(error.line, c.line) << c.json << "\n" << enl_last_error();
    EXPECT_EQ(error.column, c.column) << c.json << "\n" << enl_last_error();
    EXPECT_STREQ(error.key, c.key) << c.json;
    EXPECT_NE(std::strstr(enl_last_error(), c.says), nullptr) << enl_last_error();
    EXPECT_NE(std::strstr(enl_last_error(), "test_mapping.json"), nullptr) << enl_last_error();
  }
}

// Found by fuzz_mapping (tests/fuzz): a number too large for a double made nlohmann-json
// throw out_of_range, which the parser did not catch. Now refused, with the number's position.
TEST(RigMapping, ANumberPastADoublesRangeIsRefusedWithItsPosition) {
  for (const char* text : {"2299222e442=\"", "{\"facing\": {\"forward\": [1e999, 0, 0]}}"}) {
    runtime::RigMappingDesc mapping;
    runtime::MappingError error;
    bool ok = true;
    EXPECT_NO_THROW(ok = runtime::ParseRigMapping(text, "fuzz.json", &mapping, &error)) << text;
    EXPECT_FALSE(ok) << text;
    EXPECT_NE(error.message.find("number out of range"), std::string::npos) << error.message;
    EXPECT_EQ(error.line, 1) << text;
  }
  runtime::RigMappingDesc mapping;
  runtime::MappingError error;
  EXPECT_FALSE(runtime::ParseRigMapping("{\"facing\": {\"forward\": [1e999, 0, 0]}}", "m", &mapping,
                                       &error));
  EXPECT_EQ(error.column, 25) << runtime::FormatMappingError(error);  // at "1e999"
}

// Found by fuzz_mapping: a facing vector with a huge component (its squared length
// overflows float) normalised to NaN, and every bone rotation of the character was NaN.
// Now it is the unit vector it points along.
TEST(RigMapping, AFacingWithAHugeComponentIsStillAUnitDirection) {
  runtime::RigMappingDesc mapping;
  runtime::MappingError error;
  ASSERT_TRUE(runtime::ParseRigMapping(
      R"({"facing": {"forward": [1, 0, 0], "up": [2.20, 0, 100000000000000000000000]}})", "m",
      &mapping, &error))
      << runtime::FormatMappingError(error);
  ASSERT_TRUE(mapping.facing.has_value());
  EXPECT_FLOAT_EQ(mapping.facing->forward.x, 1.0f);
  EXPECT_FLOAT_EQ(mapping.facing->up.z, 1.0f);
  EXPECT_FLOAT_EQ(glm::length(mapping.facing->up), 1.0f);
  EXPECT_FALSE(runtime::ParseRigMapping(R"({"facing": {"forward": [0, 0, 0]}})", "m", &mapping,
                                       &error));
  EXPECT_NE(error.message.find("must not be zero"), std::string::npos) << error.message;
}

TEST(RigMapping, MappingFilesAreReadAndBadPathsAreIoErrors) {
  ENLIVEN_ASSETS(dir);
  const fs::path out = fs::path(ENLIVEN_TEST_OUTPUT_DIR) / "rig_mapping_test.json";
  std::ofstream(out) << R"({"outputs": {"Sad": "joy"}})";
  MappedRig r;
  ASSERT_EQ(r.Load(Asset(dir, "RobotExpressive/RobotExpressive.glb"), nullptr, nullptr, out.string().c_str()),
            ENL_OK)
      << enl_last_error();
  EXPECT_STREQ(r.Entry(ENL_BINDING_EXPRESSION, "morph Sad").bound_to, "joy");
  MappedRig d;
  EXPECT_EQ(d.Load(Asset(dir, "RobotExpressive/RobotExpressive.glb"), nullptr, nullptr, ENLIVEN_TEST_OUTPUT_DIR),
            ENL_ERROR_IO);
  EXPECT_NE(std::strstr(enl_last_error(), "is a directory"), nullptr) << enl_last_error();
  MappedRig both;
  EXPECT_EQ(both.Load(Asset(dir, "RobotExpressive/RobotExpressive.glb"), "{}", nullptr, out.string().c_str()),
            ENL_ERROR_INVALID_ARGUMENT);
}

TEST(RigMapping, AModelPathThatIsADirectoryIsAnIoError) {
  MappedRig r;
  EXPECT_EQ(r.Load(ENLIVEN_TEST_OUTPUT_DIR, nullptr), ENL_ERROR_IO);
  enl_rig rig{};
  enl_context* context = nullptr;
  ASSERT_EQ(enl_context_create(nullptr, &context), ENL_OK);
  EXPECT_EQ(enl_rig_create_from_file(context, ENLIVEN_TEST_OUTPUT_DIR, &rig), ENL_ERROR_IO);
  enl_context_destroy(context);
}

// Godette has no eyeBlink morphs: its VRM blink presets show the blink. The report names the
// morphs each driven expression moves, so a reader knows which morphs show the lids; and
// those are the morphs that close when the character blinks.
TEST(RigMapping, TheReportNamesTheMorphsADrivenExpressionMoves) {
  ENLIVEN_ASSETS(assets);
  MappedRig r;
  ASSERT_EQ(r.Load(Asset(assets, "Godette_vrm/Godette_vrm_v4.vrm"), nullptr), ENL_OK) << enl_last_error();
  const enl_binding_entry blink = r.Entry(ENL_BINDING_EXPRESSION, "expression blink");
  ASSERT_EQ(blink.kind, ENL_BINDING_EXPRESSION);
  EXPECT_STREQ(blink.bound_to, "blink");
  EXPECT_STREQ(blink.note, "moves blink_left (1), blink_right (1)");
  EXPECT_STREQ(r.Entry(ENL_BINDING_EXPRESSION, "expression blinkLeft").note, "moves blink_left (1)");
  const char* text = nullptr;
  ASSERT_EQ(enl_rig_get_binding_report(r.context(), r.rig(), &text), ENL_OK);
  EXPECT_NE(std::string(text).find("expression blink <- blink [VRM preset]; moves blink_left (1)"),
            std::string::npos)
      << text;
  const enl_character c = r.Character();
  ASSERT_EQ(enl_character_set_blink_rate(r.context(), c, 0.0f), ENL_OK);
  Simulate(r.context(), 0.5f);
  ASSERT_EQ(enl_character_request_blink(r.context(), c), ENL_OK);
  float peak[2] = {0, 0};
  for (int f = 0; f < 30; ++f) {
    enl_context_update(r.context(), 1.0f / 60.0f);
    peak[0] = std::max(peak[0], r.Weight(c, "blink_left"));
    peak[1] = std::max(peak[1], r.Weight(c, "blink_right"));
  }
  EXPECT_GT(peak[0], 0.9f);
  EXPECT_GT(peak[1], 0.9f);
}

TEST(RigMapping, BuiltInRigReportsEveryRoleItBinds) {
  enl_context* context = nullptr;
  ASSERT_EQ(enl_context_create(nullptr, &context), ENL_OK);
  enl_rig rig{};
  ASSERT_EQ(enl_rig_create_builtin(context, &rig), ENL_OK);
  enl_rig_info info{};
  ASSERT_EQ(enl_rig_get_info(context, rig, &info), ENL_OK);
  int faces = 0, bones = 0;
  for (uint32_t i = 0; i < info.binding_count; ++i) {
    enl_binding_entry e{};
    ASSERT_EQ(enl_rig_get_binding_entry(context, rig, i, &e), ENL_OK);
    faces += e.kind == ENL_BINDING_FACE && *e.bound_to;
    bones += e.kind == ENL_BINDING_BONE && *e.bound_to;
  }
  EXPECT_EQ(faces, 52);
  EXPECT_GE(bones, 30);
  enl_binding_entry e{};
  EXPECT_EQ(enl_rig_get_binding_entry(context, rig, info.binding_count, &e), ENL_ERROR_INVALID_ARGUMENT);
  enl_context_destroy(context);
}

// ---- The retarget's VRM rules, on a hand-made table --------------------------------------

runtime::FaceRetarget TwoExpressions(uint8_t happy_override_blink, bool blink_binary) {
  using runtime::FaceRetarget;
  FaceRetarget r;
  // Expression 0 "blink" moves morph 0; expression 1 "happy" moves morph 1 and overrides
  // the blink group.
  r.binds = {{0, 1.0f}, {1, 0.8f}};
  FaceRetarget::Expression blink;
  blink.first_bind = 0;
  blink.bind_count = 1;
  blink.binary = blink_binary ? 1 : 0;
  blink.group = runtime::ExpressionGroup::kBlink;
  FaceRetarget::Expression happy;
  happy.first_bind = 1;
  happy.bind_count = 1;
  happy.override_blink = happy_override_blink;
  r.expressions = {blink, happy};
  r.terms = {{runtime::kSourceBlink, -1, 1.0f}, {static_cast<uint16_t>(runtime::kSourceEmotion), -1, 1.0f}};
  FaceRetarget::Output o0;
  o0.target = 0;
  o0.to_expression = 1;
  o0.first_term = 0;
  o0.term_count = 1;
  FaceRetarget::Output o1 = o0;
  o1.target = 1;
  o1.first_term = 1;
  r.outputs = {o0, o1};
  r.reset_morphs = {0, 1};
  return r;
}

TEST(FaceRetarget, ExpressionsMoveTheirBindsAndFollowVrmOverrides) {
  float src[runtime::kSourceCount] = {};
  float w[2] = {0.7f, 0.7f};  // stale values from the last frame are reset
  src[runtime::kSourceBlink] = 0.6f;
  src[runtime::kSourceEmotion] = 0.5f;  // joy
  TwoExpressions(0, false).Run(src, w);
  EXPECT_FLOAT_EQ(w[0], 0.6f);
  EXPECT_FLOAT_EQ(w[1], 0.4f);  // 0.5 x bind weight 0.8
  TwoExpressions(2, false).Run(src, w);  // blend: blink x (1 - 0.5)
  EXPECT_FLOAT_EQ(w[0], 0.3f);
  TwoExpressions(1, false).Run(src, w);  // block
  EXPECT_FLOAT_EQ(w[0], 0.0f);
  TwoExpressions(0, true).Run(src, w);  // isBinary: 0.6 snaps to 1
  EXPECT_FLOAT_EQ(w[0], 1.0f);
  src[runtime::kSourceBlink] = 0.4f;
  TwoExpressions(0, true).Run(src, w);
  EXPECT_FLOAT_EQ(w[0], 0.0f);
  src[runtime::kSourceEmotion] = 0.0f;  // happy inactive: its block does not apply
  src[runtime::kSourceBlink] = 0.6f;
  TwoExpressions(1, false).Run(src, w);
  EXPECT_FLOAT_EQ(w[0], 0.6f);
}

}  // namespace
}  // namespace enliven::test
