// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Breathing, grip and idle noise through the C API, measured from the bone poses a game
// reads (docs/breathing.md, docs/grip_and_noise.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gltf_text_rig.h"
#include "support/character_fixture.h"

namespace enliven::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Upward crossings of the midline of the breastbone's forward scale, per minute.
double BreathsPerMinute(CharacterFixture& f, enl_character c, float fps, double seconds) {
  const int bb = f.BoneIndex(c, "breastbone");
  EXPECT_GE(bb, 0);
  std::vector<float> z;
  for (int i = 0; i < static_cast<int>(seconds * fps); ++i) {
    enl_character_update(f.context(), c, 1.0f / fps);
    z.push_back(f.Bones(c)[bb].scale[2]);
  }
  // A threshold a quarter of the way up an ordinary breath: every breath crosses it once
  // going up, sighs included, and noise-free.
  float typical = 0.0f;
  for (float v : z) typical += v - 1.0f;
  const float mid = 1.0f + 0.5f * typical / static_cast<float>(z.size());
  int crossings = 0;
  for (size_t i = 1; i < z.size(); ++i) crossings += z[i - 1] < mid && z[i] >= mid;
  return crossings / (seconds / 60.0);
}

TEST(Breathing, RateMeasuredFromTheBreastboneEqualsTheDrive) {
  for (float fps : {30.0f, 60.0f, 144.0f}) {
    for (float rate : {12.0f, 16.0f, 20.0f}) {
      CharacterFixture f;
      const enl_character c = f.Create(10);
      ASSERT_EQ(enl_character_set_breathing(f.context(), c, rate, 1.0f), ENL_OK);
      EXPECT_NEAR(BreathsPerMinute(f, c, fps, 900.0), rate, 0.5) << "fps " << fps;
    }
  }
}


// enl_character_get_breathing is what a game syncs a breathing sound to, so it must say
// what the pose shows: within each breath the breastbone's forward scale peaks when the
// reported phase is at the end of inhalation (TI/TT = 0.37, docs/breathing.md), and the
// time between two peaks is what the reported rates of those breaths give.
TEST(Breathing, ReportedPhaseAndRateMatchThePose) {
  constexpr float kFps = 120.0f, kInhale = 0.37f;
  CharacterFixture f;
  const enl_character c = f.Create(21);
  ASSERT_EQ(enl_character_set_breathing(f.context(), c, 16.0f, 1.0f), ENL_OK);
  const int bb = f.BoneIndex(c, "breastbone");
  ASSERT_GE(bb, 0);
  std::vector<float> z, phase, rate;
  for (int i = 0; i < static_cast<int>(180 * kFps); ++i) {
    ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / kFps), ENL_OK);
    enl_breathing_state b{};
    ASSERT_EQ(enl_character_get_breathing(f.context(), c, &b), ENL_OK);
    z.push_back(f.Bones(c)[bb].scale[2]);
    phase.push_back(b.phase);
    rate.push_back(b.rate_per_min);
  }
  // Breaths as the API reports them: from one wrap of the phase to the next.
  std::vector<size_t> starts;
  for (size_t i = 1; i < phase.size(); ++i)
    if (phase[i] < phase[i - 1]) starts.push_back(i);
  ASSERT_GT(starts.size(), 30u);
  std::vector<size_t> peaks;
  std::vector<float> periods;  // seconds, from the reported rate of each breath
  for (size_t k = 0; k + 1 < starts.size(); ++k) {
    size_t peak = starts[k];
    for (size_t i = starts[k]; i < starts[k + 1]; ++i)
      if (z[i] > z[peak]) peak = i;
    // One frame advances the phase by rate / 60 / fps.
    const float step = rate[peak] / 60.0f / kFps;
    EXPECT_NEAR(phase[peak], kInhale, 1.5f * step) << "breath " << k;
    peaks.push_back(peak);
    periods.push_back(60.0f / rate[peak]);
  }
  // Peak to peak spans the rest of one breath and the inhalation of the next.
  for (size_t k = 0; k + 1 < peaks.size(); ++k) {
    const float measured = static_cast<float>(peaks[k + 1] - peaks[k]) / kFps;
    const float reported = (1.0f - kInhale) * periods[k] + kInhale * periods[k + 1];
    EXPECT_NEAR(measured, reported, 2.0f / kFps) << "breaths " << k << " and " << k + 1;
  }
}

TEST(Breathing, BreastboneSwingsModestlyAndRestsAtOne) {
  CharacterFixture f;
  const enl_character c = f.Create(2);
  const int bb = f.BoneIndex(c, "breastbone");
  float lo = 9, hi = 0;
  for (int i = 0; i < 60 * 60; ++i) {
    enl_character_update(f.context(), c, 1.0f / 60.0f);
    const float z = f.Bones(c)[bb].scale[2];
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  // Not the classic formula's 1.0-1.5: a few percent, as the real chest moves millimetres.
  EXPECT_NEAR(lo, 1.0f, 0.005f);
  EXPECT_GT(hi, 1.02f);
  EXPECT_LT(hi, 1.15f);  // sighs included
}

TEST(Breathing, RateChangeMidBreathKeepsTheScaleContinuous) {
  CharacterFixture f;
  const enl_character c = f.Create(3);
  const int bb = f.BoneIndex(c, "breastbone");
  float prev = 1.0f, max_step = 0.0f;
  for (int i = 0; i < 60 * 20; ++i) {
    if (i % 97 == 0)
      enl_character_set_breathing(f.context(), c, (i / 97) % 2 ? 20.0f : 12.0f, 1.0f);
    enl_character_update(f.context(), c, 1.0f / 60.0f);
    const float z = f.Bones(c)[bb].scale[2];
    if (i > 0) max_step = std::max(max_step, std::fabs(z - prev));
    prev = z;
  }
  // At 20/min and full depth the steepest normal step is about 2*pi*0.04/(3*60*0.37).
  EXPECT_LT(max_step, 0.006f);
}

TEST(Breathing, PhaseAndRateAreReadable) {
  CharacterFixture f;
  const enl_character c = f.Create(4);
  ASSERT_EQ(enl_character_set_breathing(f.context(), c, 15.0f, 1.0f), ENL_OK);
  enl_breathing_state s{};
  float last_phase = 0;
  int wraps = 0;
  for (int i = 0; i < 60 * 60; ++i) {
    enl_character_update(f.context(), c, 1.0f / 60.0f);
    ASSERT_EQ(enl_character_get_breathing(f.context(), c, &s), ENL_OK);
    ASSERT_GE(s.phase, 0.0f);
    ASSERT_LT(s.phase, 1.0f);
    wraps += s.phase < last_phase;
    last_phase = s.phase;
  }
  EXPECT_NEAR(wraps, 15, 2);
  EXPECT_NEAR(s.rate_per_min, 15.0f, 15.0f * 0.4f);
}

float CurlDegrees(const enl_bone_pose& p) {
  return static_cast<float>(2.0 * std::acos(std::min(1.0f, std::fabs(p.rotation[3]))) * 180.0 / kPi);
}

TEST(Grip, FingersCurlMoreWithTensionAndStayBounded) {
  float mean_curl[3];
  const float tensions[3] = {0.0f, 0.5f, 1.0f};
  for (int k = 0; k < 3; ++k) {
    CharacterFixture f;
    const enl_character c = f.Create(7);
    ASSERT_EQ(enl_character_set_grip(f.context(), c, ENL_HAND_LEFT, tensions[k]), ENL_OK);
    const int idx = f.BoneIndex(c, "leftIndexProximal");
    double sum = 0;
    int n = 0;
    for (int i = 0; i < 60 * 30; ++i) {
      enl_character_update(f.context(), c, 1.0f / 60.0f);
      if (i < 60) continue;
      const float deg = CurlDegrees(f.Bones(c)[idx]);
      EXPECT_LE(deg, 95.0f);
      sum += deg;
      ++n;
    }
    mean_curl[k] = static_cast<float>(sum / n);
  }
  EXPECT_LT(mean_curl[0], 25.0f);  // a relaxed hand is only slightly curled
  EXPECT_LT(mean_curl[0], mean_curl[1]);
  EXPECT_LT(mean_curl[1], mean_curl[2]);
  EXPECT_GT(mean_curl[2], 60.0f);  // a fist
}

TEST(Grip, CurlingBringsTheFingertipTowardsThePalm) {
  CharacterFixture f;
  const enl_character c = f.Create(7);
  ASSERT_EQ(enl_character_set_grip(f.context(), c, ENL_HAND_LEFT, 1.0f), ENL_OK);
  for (int i = 0; i < 120; ++i) enl_character_update(f.context(), c, 1.0f / 60.0f);
  const enl_bone_pose p = f.Bones(c)[f.BoneIndex(c, "leftIndexProximal")];
  // The built-in left hand hangs down and out with its palm towards the body: the
  // finger direction (0.707, -0.707, 0) must turn towards the palm normal (-0.707, -0.707, 0).
  const float x = p.rotation[0], y = p.rotation[1], z = p.rotation[2], w = p.rotation[3];
  const float d[3] = {0.70710678f, -0.70710678f, 0.0f};
  // Rotate d by the quaternion.
  const float tx = 2 * (y * d[2] - z * d[1]), ty = 2 * (z * d[0] - x * d[2]),
              tz = 2 * (x * d[1] - y * d[0]);
  const float r[3] = {d[0] + w * tx + (y * tz - z * ty), d[1] + w * ty + (z * tx - x * tz),
                      d[2] + w * tz + (x * ty - y * tx)};
  const float towards_palm = -0.70710678f * r[0] - 0.70710678f * r[1];
  EXPECT_GT(towards_palm, 0.5f);
}

TEST(Grip, HoldKeepsTheHeldPose) {
  CharacterFixture f;
  const enl_character c = f.Create(8);
  ASSERT_EQ(enl_character_set_grip(f.context(), c, ENL_HAND_RIGHT, 0.0f), ENL_OK);
  ASSERT_EQ(enl_character_set_grip_hold(f.context(), c, ENL_HAND_RIGHT, 1, 0.7f), ENL_OK);
  const int idx = f.BoneIndex(c, "rightIndexProximal");
  float lo = 1e9f, hi = 0;
  for (int i = 0; i < 60 * 60; ++i) {
    enl_character_update(f.context(), c, 1.0f / 60.0f);
    if (i < 120) continue;
    const float deg = CurlDegrees(f.Bones(c)[idx]);
    lo = std::min(lo, deg);
    hi = std::max(hi, deg);
  }
  EXPECT_GT(lo, 40.0f);       // stays on the object despite tension 0
  EXPECT_LT(hi - lo, 15.0f);  // only modulates around it
}

TEST(IdleNoise, HeadMovesALittleAndNeverFreezes) {
  CharacterFixture f;
  const enl_character c = f.Create(9);
  // Eyes held still: no look-away turns the head, which then moves by its noise alone.
  ASSERT_EQ(enl_character_set_gaze_wander(f.context(), c, 0.0f, 1.0f), ENL_OK);
  const int head = f.BoneIndex(c, "head");
  float max_deg = 0;
  std::vector<float> yaw;
  for (int i = 0; i < 60 * 120; ++i) {
    enl_character_update(f.context(), c, 1.0f / 60.0f);
    const enl_bone_pose p = f.Bones(c)[head];
    max_deg = std::max(max_deg, CurlDegrees(p));
    yaw.push_back(p.rotation[1]);
  }
  EXPECT_LT(max_deg, 3.0f);  // about 1-2 degrees
  EXPECT_GT(max_deg, 0.3f);
  for (size_t s = 0; s + 120 < yaw.size(); s += 120) {
    float lo = 1, hi = -1;
    for (size_t i = s; i < s + 120; ++i) {
      lo = std::min(lo, yaw[i]);
      hi = std::max(hi, yaw[i]);
    }
    EXPECT_GT(hi - lo, 1e-4f) << "frozen at frame " << s;
  }
  ASSERT_EQ(enl_character_set_idle_noise(f.context(), c, 0.0f, 1.0f), ENL_OK);
  for (int i = 0; i < 10; ++i) enl_character_update(f.context(), c, 1.0f / 60.0f);
  EXPECT_FLOAT_EQ(f.Bones(c)[head].rotation[3], 1.0f);
}

TEST(IdleNoise, NoTwoSeedsMoveAlike) {
  CharacterFixture f;
  const enl_character a = f.Create(100), b = f.Create(200);
  const int head = f.BoneIndex(a, "head");
  double sab = 0, saa = 0, sbb = 0;
  for (int i = 0; i < 60 * 120; ++i) {
    enl_context_update(f.context(), 1.0f / 60.0f);
    const double ya = f.Bones(a)[head].rotation[1], yb = f.Bones(b)[head].rotation[1];
    sab += ya * yb;
    saa += ya * ya;
    sbb += yb * yb;
  }
  EXPECT_LT(std::fabs(sab / std::sqrt(saa * sbb)), 0.5);
}

TEST(BodyApi, RejectsBadInput) {
  CharacterFixture f;
  const enl_character c = f.Create(1);
  enl_context* ctx = f.context();
  const enl_character dead{0};
  enl_breathing_state s{};
  EXPECT_EQ(enl_character_set_breathing(nullptr, c, 12, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_breathing(ctx, dead, 12, 1), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_set_breathing(ctx, c, 3, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_breathing(ctx, c, 41, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_breathing(ctx, c, NAN, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_breathing(ctx, c, 12, -1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_get_breathing(ctx, c, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_get_breathing(ctx, dead, &s), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_set_grip(ctx, c, BadEnum<enl_hand>(2), 0.5f),
            ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_grip(ctx, c, ENL_HAND_LEFT, 1.5f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_grip(ctx, dead, ENL_HAND_LEFT, 0.5f), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_set_grip_hold(ctx, c, ENL_HAND_LEFT, 2, 0.5f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_grip_hold(ctx, c, ENL_HAND_LEFT, 1, NAN), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_idle_noise(ctx, c, -1, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_idle_noise(ctx, c, 1, 0), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_idle_noise(ctx, dead, 1, 1), ENL_ERROR_INVALID_HANDLE);
  enl_bone_pose p{};
  p.rotation[3] = 1;
  p.scale[0] = p.scale[1] = p.scale[2] = 1;
  p.bone_index = 100000;
  EXPECT_EQ(enl_character_set_input_bones(ctx, c, ENL_BONE_SPACE_LOCAL, &p, 1),
            ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_input_bones(ctx, c, ENL_BONE_SPACE_LOCAL, nullptr, 1),
            ENL_ERROR_INVALID_ARGUMENT);
  p.bone_index = f.Bones(c)[0].bone_index;
  p.translation[0] = NAN;
  EXPECT_EQ(enl_character_set_input_bones(ctx, c, ENL_BONE_SPACE_LOCAL, &p, 1),
            ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_input_bones(ctx, dead, ENL_BONE_SPACE_LOCAL, &p, 1),
            ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_clear_input_bones(nullptr, c), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_clear_input_bones(ctx, dead), ENL_ERROR_INVALID_HANDLE);
}

// Grip as the pose shows it: each finger joint's flexion (the angle of its OFFSET
// rotation), averaged over 2 s once the hand has settled, rises with the tension set, and
// a fist stays within the active ranges of the hand (fingers MCP / PIP / DIP 90 / 100 /
// 80 deg, thumb MCP / IP 55 / 80 deg; clinical norms, grip.h) while curling past a
// functional grasp's 61 / 60 / 39 deg (Hume 1990).
TEST(Grip, CurlRisesWithTensionAndAFistStaysAnatomical) {
  // The built-in hand's three fingers (it has no ring or little finger bones).
  constexpr int kFingers = 3;
  const char* const fingers[kFingers] = {"Thumb", "Index", "Middle"};
  const char* const finger_joints[3] = {"Proximal", "Intermediate", "Distal"};
  const char* const thumb_joints[3] = {"Metacarpal", "Proximal", "Distal"};
  const float tensions[5] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
  double curl[5][kFingers][3] = {};  // [tension][finger][joint], degrees
  for (int t = 0; t < 5; ++t) {
    CharacterFixture f;
    const enl_character c = f.Create(12);
    ASSERT_EQ(enl_character_set_grip(f.context(), c, ENL_HAND_LEFT, tensions[t]), ENL_OK);
    int bone[kFingers][3];
    for (int fi = 0; fi < kFingers; ++fi)
      for (int j = 0; j < 3; ++j) {
        const std::string name = std::string("left") + fingers[fi] +
                                 (fi == 0 ? thumb_joints[j] : finger_joints[j]);
        bone[fi][j] = f.BoneIndex(c, name.c_str());
        ASSERT_GE(bone[fi][j], 0) << name;
      }
    for (int i = 0; i < 180; ++i) ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / 60.0f), ENL_OK);
    for (int i = 0; i < 120; ++i) {
      ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / 60.0f), ENL_OK);
      const auto pose = f.Bones(c);
      for (int fi = 0; fi < kFingers; ++fi)
        for (int j = 0; j < 3; ++j) {
          const float w = std::fabs(pose[bone[fi][j]].rotation[3]);
          curl[t][fi][j] += 2.0 * std::acos(std::min(w, 1.0f)) * 180.0 / kPi / 120.0;
        }
    }
  }
  for (int fi = 0; fi < kFingers; ++fi)
    for (int j = 0; j < 3; ++j)
      for (int t = 1; t < 5; ++t)
        EXPECT_GT(curl[t][fi][j], curl[t - 1][fi][j] + 1.0)
            << fingers[fi] << " joint " << j << " at tension " << tensions[t];
  const double finger_max[3] = {90.0, 100.0, 80.0}, grasp[3] = {61.0, 60.0, 39.0};
  for (int fi = 1; fi < kFingers; ++fi)
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(curl[4][fi][j], finger_max[j]) << fingers[fi] << " joint " << j;
      EXPECT_GE(curl[4][fi][j], grasp[j]) << fingers[fi] << " joint " << j;
    }
  EXPECT_LE(curl[4][0][1], 55.0);  // thumb MCP
  EXPECT_LE(curl[4][0][2], 80.0);  // thumb IP
}

// Found by fuzz_gltf (tests/fuzz): a root with a zero scale on one axis (how glTF files hide
// a node) made every bone below it singular, and the shoulders' breathing lift, expressed
// through the inverse of the parent's matrix, became NaN translations. The lift now falls
// back to the parent's rotation, and the shoulders still rise with each breath.
TEST(Breathing, AZeroScaledRootKeepsTheShouldersFiniteAndBreathing) {
  const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"name": "Root", "children": [1], "scale": [0, 1, 1]},
           {"name": "Hips", "children": [2], "translation": [0, 1, 0]},
           {"name": "Spine", "children": [3], "translation": [0, 0.2, 0]},
           {"name": "Chest", "children": [4, 5, 6], "translation": [0, 0.2, 0]},
           {"name": "LeftShoulder", "translation": [0.05, 0.2, 0]},
           {"name": "RightShoulder", "translation": [-0.05, 0.2, 0]},
           {"name": "Head", "translation": [0, 0.3, 0]}],
 "extensionsUsed": ["VRMC_vrm"],
 "extensions": {"VRMC_vrm": {"specVersion": "1.0", "humanoid": {"humanBones": {"hips": {"node": 1},
   "spine": {"node": 2}, "chest": {"node": 3}, "leftShoulder": {"node": 4},
   "rightShoulder": {"node": 5}, "head": {"node": 6}}}}}})";
  enl_context* ctx = nullptr;
  ASSERT_EQ(enl_context_create(nullptr, &ctx), ENL_OK);
  const enl_rig rig = RigFromGltfText(ctx, gltf);
  ASSERT_NE(rig.id, 0u);
  enl_character_desc cd{};
  cd.rig = rig;
  cd.seed = 1;
  enl_character c{};
  ASSERT_EQ(enl_character_create(ctx, &cd, &c), ENL_OK);
  uint32_t n = 0;
  ASSERT_EQ(enl_character_get_bone_count(ctx, c, &n), ENL_OK);
  int shoulder = -1;
  for (uint32_t i = 0; i < n; ++i) {
    const char* name = nullptr;
    ASSERT_EQ(enl_character_get_bone_name(ctx, c, i, &name), ENL_OK);
    if (std::string(name) == "LeftShoulder") shoulder = static_cast<int>(i);
  }
  ASSERT_GE(shoulder, 0);
  std::vector<enl_bone_pose> poses(n);
  float lo = 1e9f, hi = -1e9f;
  for (int frame = 0; frame < 60 * 12; ++frame) {  // 12 s: a few breaths
    ASSERT_EQ(enl_character_update(ctx, c, 1.0f / 60.0f), ENL_OK);
    ASSERT_EQ(enl_character_get_bone_poses(ctx, c, ENL_BONE_SPACE_LOCAL, poses.data(), n), ENL_OK);
    for (const enl_bone_pose& p : poses)
      for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(std::isfinite(p.translation[k])) << "bone " << p.bone_index << " frame " << frame;
        ASSERT_TRUE(std::isfinite(p.scale[k])) << "bone " << p.bone_index << " frame " << frame;
      }
    lo = std::min(lo, poses[static_cast<size_t>(shoulder)].translation[1]);
    hi = std::max(hi, poses[static_cast<size_t>(shoulder)].translation[1]);
  }
  // docs/breathing.md: the shoulders rise a few millimetres with each breath.
  EXPECT_GT(hi - lo, 0.001f) << "the shoulder should still rise with the breath";
  EXPECT_LT(hi - lo, 0.05f);
  enl_context_destroy(ctx);
}

}  // namespace
}  // namespace enliven::test
