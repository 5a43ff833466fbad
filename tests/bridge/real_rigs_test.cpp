// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Third-party models (shared/assets) and variants the tests make of them (0.01 and 100
// armature scales, turned to face -Z, gltfpack -cc): what binds, measured from the pose by
// forward kinematics on each model's own skeleton, as an engine would show it.
//  - the head turns toward a target at the model's left, within its 60 deg limit;
//  - with no target the eyes stay within 25 deg of straight (Eyes Alive: 90 % of
//    spontaneous saccades are under 15 deg, HUMAN_DATA 2);
//  - breathing moves a chest or shoulder joint by millimetres, in proportion to the model's
//    size (an adult's shoulders rise a few mm per quiet breath, HUMAN_DATA 4);
//  - fingers curl when a hand exists; blinks and emotions show where targets exist;
//  - a bake onto the model passes the glTF validator with no error the model lacked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "enliven/enliven.h"
#include "support/assets.h"
#include "support/character_fixture.h"
#include "support/model_fk.h"
#include "support/model_variants.h"

namespace enliven::test {
namespace {

namespace fs = std::filesystem;

enum class Variant { kOriginal, kScale001, kScale100, kFacingBack, kGltfpack };
const char* VariantName(Variant v) {
  switch (v) {
    case Variant::kOriginal: return "original";
    case Variant::kScale001: return "scale0_01";
    case Variant::kScale100: return "scale100";
    case Variant::kFacingBack: return "facing_back";
    case Variant::kGltfpack: return "gltfpack_cc";
  }
  return "";
}

struct Model {
  const char* label;
  const char* file;         ///< In the assets folder.
  glm::vec3 facing;         ///< The original's facing, model space (what the file means).
  bool vrm;                 ///< VRM data: gltfpack drops it.
  bool humanoid;            ///< Head, neck, chest/shoulders and hands bind.
  bool head;                ///< A head and neck bind (the Fox: a quadruped's).
  const char* blink_morph;  ///< A morph a blink moves ("" none).
  const char* anger_morph;  ///< A morph anger moves ("" none).
  const char* joy_morph;    ///< A morph joy moves ("" none).
};

// Godette's FaceMesh: the VRM blink group moves blink_left/right; joy (VRM 0.x "joy") and
// angry move its eyebrow and mouth targets (read from the file: tests assert what binds).
const Model kModels[] = {
    {"RobotExpressive", "RobotExpressive/RobotExpressive.glb", {0, 0, 1}, false, true, true, "", "Angry", ""},
    {"Godette", "Godette_vrm/Godette_vrm_v4.vrm", {0, 0, -1}, true, true, true, "blink_left", "", ""},
    {"DebugRobot", "debug_robot_vrm/debug_robot.vrm", {0, 0, 1}, true, true, true, "", "", ""},
    {"Fox", "Fox/Fox.glb", {0, 0, 1}, false, false, true, "", "", ""},
    // Unnamed joints: nothing binds; the character must still run, its report say so.
    {"CesiumMan", "CesiumMan/CesiumMan.glb", {0, 0, 1}, false, false, false, "", "", ""},
};

struct Case {
  const Model* model;
  Variant variant;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.model->label << " " << VariantName(c.variant); }

std::string CaseName(const testing::TestParamInfo<Case>& info) {
  return std::string(info.param.model->label) + "_" + VariantName(info.param.variant);
}

enum class Needs { kNothing, kHead, kHumanoid };

/// Every variant of the models that have what a test needs (so that no case is a skip).
std::vector<Case> Cases(Needs needs) {
  std::vector<Case> out;
  for (const Model& m : kModels) {
    if ((needs == Needs::kHead && !m.head) || (needs == Needs::kHumanoid && !m.humanoid)) continue;
    for (Variant v : {Variant::kOriginal, Variant::kScale001, Variant::kScale100,
                      Variant::kFacingBack, Variant::kGltfpack})
      out.push_back({&m, v});
  }
  return out;
}

double AngleDeg(const glm::vec3& a, const glm::vec3& b) {
  const float c = std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f);
  return std::acos(static_cast<double>(c)) * 57.29577951308232;
}

double RotationDeg(const glm::quat& a, const glm::quat& b) {
  const float d = std::min(std::abs(glm::dot(glm::normalize(a), glm::normalize(b))), 1.0f);
  return 2.0 * std::acos(static_cast<double>(d)) * 57.29577951308232;
}

class RealRig : public testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const std::string setting = AssetsDirSetting();
    if (setting.empty()) GTEST_SKIP() << "third-party models not configured (ENLIVEN_ASSETS_DIR)";
    const Case& c = GetParam();
    const fs::path original = Asset(fs::path(setting), c.model->file);
    ASSERT_TRUE(fs::is_regular_file(original));
    std::string error;
    const std::string name = std::string("real_rig_") + c.model->label;
    facing_ = c.model->facing;
    switch (c.variant) {
      case Variant::kOriginal: path_ = original.string(); break;
      case Variant::kScale001: path_ = MakeScaledVariant(original, 0.01f, name + "_s001.glb", &error); break;
      case Variant::kScale100: path_ = MakeScaledVariant(original, 100.0f, name + "_s100.glb", &error); break;
      case Variant::kFacingBack:
        path_ = MakeFacingBackVariant(original, name + "_back.glb", &error);
        facing_ = glm::vec3(-facing_.x, facing_.y, -facing_.z);
        break;
      case Variant::kGltfpack:
        if (GltfpackExecutable().empty()) GTEST_SKIP() << "gltfpack not found";
        path_ = MakeGltfpackVariant(original, "-cc", name + "_cc.glb", &error);
        break;
    }
    ASSERT_FALSE(path_.empty()) << error;
    ASSERT_TRUE(LoadModelRig(path_, &rig_, &error)) << error;
    ASSERT_EQ(enl_context_create(nullptr, &context_), ENL_OK);
    ASSERT_EQ(enl_rig_create_from_file(context_, path_.c_str(), &rig_handle_), ENL_OK) << enl_last_error();
    // The model's size: the spread of its bones along up (RobotExpressive is about 3 m,
    // Godette 1.4 m, CesiumMan 1.2 m).
    float lo = 1e30f, hi = -1e30f;
    for (const glm::mat4& m : rig_.RestModelMatrices()) {
      lo = std::min(lo, m[3].y);
      hi = std::max(hi, m[3].y);
    }
    height_ = hi - lo;
  }
  void TearDown() override { enl_context_destroy(context_); }

  enl_character NewCharacter(uint64_t seed) {
    enl_character_desc desc{};
    desc.rig = rig_handle_;
    desc.seed = seed;
    enl_character c{};
    EXPECT_EQ(enl_character_create(context_, &desc, &c), ENL_OK) << enl_last_error();
    return c;
  }
  void Run(float seconds) {
    for (int f = 0; f < static_cast<int>(std::lround(seconds * 60.0f)); ++f)
      ASSERT_EQ(enl_context_update(context_, 1.0f / 60.0f), ENL_OK);
  }
  /// The rig bone the report says a role bound to, -1 when unbound.
  int32_t RoleBone(const char* role) const {
    enl_rig_info info{};
    enl_rig_get_info(context_, rig_handle_, &info);
    for (uint32_t i = 0; i < info.binding_count; ++i) {
      enl_binding_entry e{};
      enl_rig_get_binding_entry(context_, rig_handle_, i, &e);
      if (e.kind == ENL_BINDING_BONE && std::strcmp(e.channel, role) == 0)
        return *e.bound_to ? rig_.FindBone(e.bound_to) : -1;
    }
    return -1;
  }
  float Weight(enl_character c, const char* morph) const { return MorphWeight(context_, c, morph); }
  void Report(const std::string& what) const {
    std::printf("[real rig] %s %s: %s\n", GetParam().model->label, VariantName(GetParam().variant),
                what.c_str());
  }

  std::string path_;
  animation::Rig rig_;
  glm::vec3 facing_{0, 0, 1};
  float height_ = 1.0f;
  enl_context* context_ = nullptr;
  enl_rig rig_handle_{};
};

TEST_P(RealRig, WhatBindsIsUsableAndDegradesWhereMissing) {
  const Case& c = GetParam();
  enl_rig_info info{};
  ASSERT_EQ(enl_rig_get_info(context_, rig_handle_, &info), ENL_OK);
  int bones = 0;
  for (uint32_t i = 0; i < info.binding_count; ++i) {
    enl_binding_entry e{};
    ASSERT_EQ(enl_rig_get_binding_entry(context_, rig_handle_, i, &e), ENL_OK);
    bones += e.kind == ENL_BINDING_BONE && *e.bound_to;
    // Whatever is missing says what Enliven does instead.
    if (e.kind == ENL_BINDING_BONE && !*e.bound_to &&
        (!std::strcmp(e.channel, "head") || !std::strcmp(e.channel, "leftEye"))) {
      EXPECT_STRNE(e.note, "") << e.channel;
    }
  }
  if (c.model->head) {
    for (const char* role : {"head", "neck"}) EXPECT_GE(RoleBone(role), 0) << role;
  } else {
    EXPECT_EQ(bones, 0);
  }
  if (c.model->humanoid) {
    for (const char* role : {"leftUpperArm", "rightUpperArm", "leftHand", "rightHand"})
      EXPECT_GE(RoleBone(role), 0) << role;
  }
  if (c.model->head) {
    // The facing found is the file's (the -Z variant's is turned).
    EXPECT_NEAR(glm::dot(glm::vec3(info.forward[0], info.forward[1], info.forward[2]), facing_), 1.0f,
                1e-3f);
  }
  const enl_character npc = NewCharacter(5);
  Run(3.0f);
  uint32_t n = 0;
  enl_character_get_morph_count(context_, npc, &n);
  std::vector<float> w(n);
  ASSERT_EQ(enl_character_get_morph_weights(context_, npc, w.data(), n), ENL_OK);
  for (float v : w) EXPECT_TRUE(v >= 0.0f && v <= 1.0f);
  Report(std::to_string(bones) + " roles bound, facing (" + std::to_string(info.forward[0]) + ", " +
         std::to_string(info.forward[2]) + ")");
}

// The same on the models that have a head (and neck), and on the humanoid ones.
class RealRigWithHead : public RealRig {};
class RealHumanoid : public RealRig {};

TEST_P(RealRigWithHead, HeadTurnsTowardATargetAtItsLeft) {
  const int32_t head = RoleBone("head");
  ASSERT_GE(head, 0);
  const glm::vec3 up(0, 1, 0);
  const glm::vec3 left = glm::cross(up, facing_);
  const glm::vec3 head_rest = glm::vec3(rig_.RestModelMatrices()[static_cast<size_t>(head)][3]);
  const float distance = std::max(2.0f, 1.5f * height_);
  const float yaw = glm::radians(40.0f);
  const glm::vec3 target = head_rest + distance * (std::cos(yaw) * facing_ + std::sin(yaw) * left);
  const enl_character npc = NewCharacter(7);
  const float t[3] = {target.x, target.y, target.z};
  ASSERT_EQ(enl_character_set_attention_target(context_, npc, t), ENL_OK);
  Run(3.0f);
  const ModelFk fk(rig_, context_, npc);
  const std::vector<glm::mat4> m = fk.Solve();
  const double head_yaw = YawAboutDeg(BoneForward(m, rig_, head, facing_), up, facing_);
  // Toward the target (40 deg), the eyes taking their share: the head turns most of the way,
  // never past its 60 deg limit, never away.
  EXPECT_GT(head_yaw, 10.0);
  EXPECT_LT(head_yaw, 60.5);
  enl_gaze_state g{};
  ASSERT_EQ(enl_character_get_gaze(context_, npc, &g), ENL_OK);
  EXPECT_GT(g.time_on_target, 0.5f);
  Report("head yaw toward a target 40 deg left: " + std::to_string(head_yaw) + " deg");
}

TEST_P(RealRig, EyesStayNearStraightWithNoTarget) {
  const enl_character npc = NewCharacter(9);
  const int32_t head = RoleBone("head");
  const int32_t eye = RoleBone("leftEye");
  double worst = 0.0;
  for (int f = 0; f < 600; ++f) {
    ASSERT_EQ(enl_context_update(context_, 1.0f / 60.0f), ENL_OK);
    if (head >= 0 && eye >= 0) {  // measured on the pose: the eye bone against the head
      const ModelFk fk(rig_, context_, npc);
      const std::vector<glm::mat4> m = fk.Solve();
      worst = std::max(worst, AngleDeg(BoneForward(m, rig_, eye, facing_), BoneForward(m, rig_, head, facing_)));
    } else {  // no eye bones: the eye angles Enliven shows through morphs or expressions
      enl_gaze_state g{};
      ASSERT_EQ(enl_character_get_gaze(context_, npc, &g), ENL_OK);
      for (int e = 0; e < 2; ++e)
        worst = std::max({worst, std::abs(static_cast<double>(g.eye_yaw_deg[e])),
                          std::abs(static_cast<double>(g.eye_pitch_deg[e]))});
    }
  }
  EXPECT_LT(worst, 25.0);
  Report("largest eye-in-head angle in 10 s of wander: " + std::to_string(worst) + " deg" +
         (eye >= 0 ? " (eye bones, FK)" : " (no eye bones)"));
}

TEST_P(RealHumanoid, BreathingMovesTheShouldersByMillimetres) {
  const enl_character npc = NewCharacter(11);
  ASSERT_EQ(enl_character_set_idle_noise(context_, npc, 0.0f, 1.0f), ENL_OK);  // breathing alone
  // The upper arm's origin: it moves with the chest's breathing pitch and the shoulder's lift.
  const int32_t arm = RoleBone("leftUpperArm");
  ASSERT_GE(arm, 0);
  const glm::vec3 up(0, 1, 0);
  float lo = 1e30f, hi = -1e30f;
  for (int f = 0; f < 600; ++f) {
    ASSERT_EQ(enl_context_update(context_, 1.0f / 60.0f), ENL_OK);
    const ModelFk fk(rig_, context_, npc);
    const float h = glm::dot(BonePosition(fk.Solve(), arm), up);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  // Millimetres for an adult of 1.7 m, in proportion to the model's size.
  const float mm = (hi - lo) * 1000.0f * (1.7f / height_);
  EXPECT_GT(mm, 0.5f);
  EXPECT_LT(mm, 30.0f);
  Report("shoulder rise over 10 s of breathing: " + std::to_string((hi - lo) * 1000.0f) +
         " mm (model " + std::to_string(height_) + " tall; " + std::to_string(mm) + " mm at 1.7 m)");
}

TEST_P(RealHumanoid, FingersCurlWhenTheHandsGrip) {
  int32_t finger = RoleBone("leftIndexProximal");
  if (finger < 0) finger = RoleBone("leftMiddleProximal");
  if (finger < 0) {
    // Only a file without finger bones may bind none (gltfpack drops debug_robot's).
    for (const animation::Bone& b : rig_.bones()) {
      std::string lower;
      for (char ch : b.name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      EXPECT_EQ(lower.find("index"), std::string::npos) << "finger bone " << b.name << " did not bind";
    }
    Report("no finger bones in this file; none bound");
    return;
  }
  const enl_character npc = NewCharacter(13);
  ASSERT_EQ(enl_character_set_grip(context_, npc, ENL_HAND_LEFT, 0.0f), ENL_OK);
  Run(1.0f);
  auto local_rotation = [&] {
    const ModelFk fk(rig_, context_, npc);
    const std::vector<glm::mat4> m = fk.Solve();
    const int32_t parent = rig_.bones()[static_cast<size_t>(finger)].parent;
    const glm::mat3 p = parent >= 0 ? glm::mat3(m[static_cast<size_t>(parent)]) : glm::mat3(1.0f);
    const glm::mat3 l = glm::inverse(p) * glm::mat3(m[static_cast<size_t>(finger)]);
    return glm::quat_cast(glm::mat3(glm::normalize(l[0]), glm::normalize(l[1]), glm::normalize(l[2])));
  };
  const glm::quat relaxed = local_rotation();
  ASSERT_EQ(enl_character_set_grip(context_, npc, ENL_HAND_LEFT, 1.0f), ENL_OK);
  Run(1.0f);
  const double curl = RotationDeg(local_rotation(), relaxed);
  // A fist bends the knuckle 80 deg at tension 1 against 12 deg relaxed (grip.h).
  EXPECT_GT(curl, 40.0);
  EXPECT_LT(curl, 100.0);
  Report("index knuckle, relaxed to fist: " + std::to_string(curl) + " deg");
}

TEST_P(RealRig, BlinksAndEmotionsShowWhereTargetsExist) {
  const Model& model = *GetParam().model;
  const bool vrm_kept = GetParam().variant != Variant::kGltfpack;  // gltfpack drops VRM
  const enl_character npc = NewCharacter(15);
  Run(0.5f);
  std::string said;
  if (*model.blink_morph && (vrm_kept || !model.vrm)) {
    ASSERT_EQ(enl_character_request_blink(context_, npc), ENL_OK);
    float peak = 0.0f;
    for (int f = 0; f < 30; ++f) {
      Run(1.0f / 60.0f);
      peak = std::max(peak, Weight(npc, model.blink_morph));
    }
    EXPECT_GT(peak, 0.8f) << model.blink_morph;
    said += "blink peak " + std::to_string(peak) + " on " + model.blink_morph + "; ";
  }
  if (*model.anger_morph) {
    ASSERT_EQ(enl_character_set_emotion(context_, npc, ENL_EMOTION_ANGER, 1.0f), ENL_OK);
    Run(2.0f);
    EXPECT_GT(Weight(npc, model.anger_morph), 0.8f);
    said += "anger " + std::to_string(Weight(npc, model.anger_morph)) + " on " + model.anger_morph;
  }
  // The VRM's own happy expression: its binds move when joy is set.
  if (model.vrm && vrm_kept) {
    for (const animation::RigExpression& e : rig_.source().expressions) {
      if (e.name != "happy" || e.binds.empty()) continue;
      ASSERT_EQ(enl_character_set_emotion(context_, npc, ENL_EMOTION_JOY, 1.0f), ENL_OK);
      Run(2.0f);
      const float w = Weight(npc, e.binds[0].morph.c_str());
      EXPECT_GT(w, 0.5f * e.binds[0].weight) << e.binds[0].morph;
      said += "joy " + std::to_string(w) + " on " + e.binds[0].morph;
    }
  }
  if (said.empty()) said = "no blink or emotion targets (none asserted)";
  Report(said);
}

TEST_P(RealRig, ABakeOntoTheModelAddsNoValidatorError) {
  const enl_character npc = NewCharacter(17);
  ASSERT_EQ(enl_character_set_emotion(context_, npc, ENL_EMOTION_JOY, 1.0f), ENL_OK);
  enl_recorder* rec = nullptr;
  ASSERT_EQ(enl_recorder_create(context_, npc, &rec), ENL_OK);
  for (int f = 0; f < 60; ++f) {
    enl_context_update(context_, 1.0f / 30.0f);
    ASSERT_EQ(enl_recorder_capture(rec), ENL_OK);
  }
  const fs::path out = VariantOutputDir() / (std::string("baked_") + GetParam().model->label + "_" +
                                             VariantName(GetParam().variant) + ".glb");
  ASSERT_EQ(enl_recorder_write_glb(rec, out.string().c_str()), ENL_OK) << enl_last_error();
  enl_recorder_destroy(rec);
  const ValidatorReport before = RunGltfValidator(path_);
  const ValidatorReport after = RunGltfValidator(out);
  if (!before.ran || !after.ran) GTEST_SKIP() << "the glTF validator is not configured";
  for (const std::string& code : ErrorCodes(after))
    EXPECT_TRUE(ErrorCodes(before).count(code)) << "new validator error " << code << "\n" << after.output;
  Report("bake: validator errors " + std::to_string(before.num_errors) + " in the model, " +
         std::to_string(after.num_errors) + " in the bake");
}

INSTANTIATE_TEST_SUITE_P(Assets, RealRig, testing::ValuesIn(Cases(Needs::kNothing)), CaseName);
INSTANTIATE_TEST_SUITE_P(Assets, RealRigWithHead, testing::ValuesIn(Cases(Needs::kHead)), CaseName);
INSTANTIATE_TEST_SUITE_P(Assets, RealHumanoid, testing::ValuesIn(Cases(Needs::kHumanoid)), CaseName);

}  // namespace
}  // namespace enliven::test
