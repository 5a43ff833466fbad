// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Levels of detail (enl_character_set_lod): each tier leaves out what it says and nothing
// else, and every tier advances the state, so a character brought back looks exactly like
// a twin (same seed, same calls) that stayed at full detail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "support/character_fixture.h"

namespace enliven::test {
namespace {

constexpr float kDt = 1.0f / 60.0f;

bool IsFinger(const std::string& name) {
  for (const char* f : {"Thumb", "Index", "Middle", "Ring", "Little"})
    if (name.find(f) != std::string::npos) return true;
  return false;
}

bool IsBody(const std::string& name) {
  return IsFinger(name) || name == "breastbone" || name == "chest" || name == "leftShoulder" ||
         name == "rightShoulder";
}

std::string BoneName(const CharacterFixture& f, enl_character c, uint32_t b) {
  const char* s = nullptr;
  enl_character_get_bone_name(f.context(), c, b, &s);
  return s ? s : "";
}

bool SamePose(const enl_bone_pose& a, const enl_bone_pose& b) {
  return std::memcmp(a.translation, b.translation, sizeof(a.translation)) == 0 &&
         std::memcmp(a.rotation, b.rotation, sizeof(a.rotation)) == 0 &&
         std::memcmp(a.scale, b.scale, sizeof(a.scale)) == 0;
}

bool AtRest(const enl_bone_pose& p) {
  return p.translation[0] == 0 && p.translation[1] == 0 && p.translation[2] == 0 &&
         p.rotation[0] == 0 && p.rotation[1] == 0 && p.rotation[2] == 0 && p.rotation[3] == 1 &&
         p.scale[0] == 1 && p.scale[1] == 1 && p.scale[2] == 1;
}

// A tense, tired character: fingers curl, lids droop, the chest breathes.
void Animate(CharacterFixture& f, enl_character c) {
  enl_character_set_state(f.context(), c, ENL_STATE_FATIGUE, 0.6f);
  enl_character_set_emotion(f.context(), c, ENL_EMOTION_ANGER, 0.8f);
  enl_character_set_grip(f.context(), c, ENL_HAND_LEFT, 0.8f);
  enl_character_set_grip(f.context(), c, ENL_HAND_RIGHT, 0.8f);
}

void UpdateBoth(CharacterFixture& f, enl_character a, enl_character b, int frames) {
  for (int k = 0; k < frames; ++k) {
    enl_character_update(f.context(), a, kDt);
    enl_character_update(f.context(), b, kDt);
  }
}

TEST(Lod, NoFingersRestsTheFingersAndLeavesEverythingElseAsAtFullDetail) {
  CharacterFixture f;
  const enl_character full = f.Create(7, 15.0f), lod = f.Create(7, 15.0f);
  Animate(f, full);
  Animate(f, lod);
  UpdateBoth(f, full, lod, 60);
  ASSERT_EQ(enl_character_set_lod(f.context(), lod, ENL_LOD_NO_FINGERS), ENL_OK);
  int fingers = 0, curled = 0;
  for (int frame = 0; frame < 300; ++frame) {
    UpdateBoth(f, full, lod, 1);
    const std::vector<enl_bone_pose> a = f.Bones(full), b = f.Bones(lod);
    for (uint32_t k = 0; k < a.size(); ++k) {
      if (IsFinger(BoneName(f, full, k))) {
        ++fingers;
        curled += !AtRest(a[k]);
        EXPECT_TRUE(AtRest(b[k])) << BoneName(f, full, k) << " frame " << frame;
      } else {
        // Wandering, the eyes converge at the idle distance either way.
        EXPECT_TRUE(SamePose(a[k], b[k])) << BoneName(f, full, k) << " frame " << frame;
      }
    }
    EXPECT_EQ(f.Weights(full), f.Weights(lod)) << "frame " << frame;
  }
  EXPECT_EQ(curled, fingers) << "the twin at full detail curls every finger joint";
  EXPECT_GT(fingers, 0);
}

TEST(Lod, FaceOnlyRestsTheBodyAndKeepsTheFaceHeadAndEyes) {
  CharacterFixture f;
  const enl_character full = f.Create(8, 15.0f), lod = f.Create(8, 15.0f);
  Animate(f, full);
  Animate(f, lod);
  UpdateBoth(f, full, lod, 60);
  ASSERT_EQ(enl_character_set_lod(f.context(), lod, ENL_LOD_FACE_ONLY), ENL_OK);
  int body_moving = 0, body = 0;
  for (int frame = 0; frame < 300; ++frame) {
    UpdateBoth(f, full, lod, 1);
    const std::vector<enl_bone_pose> a = f.Bones(full), b = f.Bones(lod);
    for (uint32_t k = 0; k < a.size(); ++k) {
      const std::string name = BoneName(f, full, k);
      if (IsBody(name)) {
        ++body;
        body_moving += !AtRest(a[k]);
        EXPECT_TRUE(AtRest(b[k])) << name << " frame " << frame;
      } else {
        EXPECT_TRUE(SamePose(a[k], b[k])) << name << " frame " << frame;
      }
    }
    EXPECT_EQ(f.Weights(full), f.Weights(lod)) << "frame " << frame;
  }
  EXPECT_EQ(body_moving, body) << "the twin at full detail breathes and curls";
  EXPECT_EQ(body, 300 * 22) << "18 finger joints, breastbone, chest, shoulders";
}

// Off screen nothing is written, yet the blinks, breathing and mood move on: back on
// screen the character is in step with its twin within the eyes' re-aim.
TEST(Lod, OffScreenWritesNothingAndComesBackInStep) {
  CharacterFixture f;
  const enl_character full = f.Create(9, 30.0f), lod = f.Create(9, 30.0f);
  Animate(f, full);
  Animate(f, lod);
  UpdateBoth(f, full, lod, 60);
  ASSERT_EQ(enl_character_set_lod(f.context(), lod, ENL_LOD_OFF_SCREEN), ENL_OK);
  const std::vector<float> frozen = f.Weights(lod);
  const std::vector<enl_bone_pose> frozen_bones = f.Bones(lod);
  int changed = 0;
  for (int frame = 0; frame < 20 * 60; ++frame) {
    UpdateBoth(f, full, lod, 1);
    ASSERT_EQ(f.Weights(lod), frozen) << "frame " << frame;
    changed += f.Weights(full) != frozen;
  }
  const std::vector<enl_bone_pose> b = f.Bones(lod);
  for (uint32_t k = 0; k < b.size(); ++k) EXPECT_TRUE(SamePose(b[k], frozen_bones[k]));
  EXPECT_GT(changed, 19 * 60) << "the twin's face moved meanwhile";
  // The state went on: breathing phase and affect equal the twin's now.
  enl_breathing_state ba{}, bb{};
  ASSERT_EQ(enl_character_get_breathing(f.context(), full, &ba), ENL_OK);
  ASSERT_EQ(enl_character_get_breathing(f.context(), lod, &bb), ENL_OK);
  EXPECT_EQ(ba.phase, bb.phase);
  enl_affect aa{}, ab{};
  enl_character_get_affect(f.context(), full, &aa, nullptr);
  enl_character_get_affect(f.context(), lod, &ab, nullptr);
  EXPECT_EQ(std::memcmp(&aa, &ab, sizeof(aa)), 0);

  ASSERT_EQ(enl_character_set_lod(f.context(), lod, ENL_LOD_FULL), ENL_OK);
  UpdateBoth(f, full, lod, 60);  // the eyes re-aim at their speed limit
  EXPECT_EQ(f.Weights(full), f.Weights(lod));
  const std::vector<enl_bone_pose> a2 = f.Bones(full), b2 = f.Bones(lod);
  for (uint32_t k = 0; k < a2.size(); ++k)
    EXPECT_TRUE(SamePose(a2[k], b2[k])) << BoneName(f, full, k);
}

// A face that changed and settled while off screen is what comes back: the face stage
// rewrites the profile's base only when it changes, so a change it did not see must not
// be lost (here the mood has long settled when the character returns).
TEST(Lod, OffScreenComesBackWithTheMoodThatChangedMeanwhile) {
  CharacterFixture f;
  const enl_character full = f.Create(11, 15.0f), lod = f.Create(11, 15.0f);
  UpdateBoth(f, full, lod, 30);
  ASSERT_EQ(enl_character_set_lod(f.context(), lod, ENL_LOD_OFF_SCREEN), ENL_OK);
  for (enl_character c : {full, lod}) enl_character_set_emotion(f.context(), c, ENL_EMOTION_JOY, 1.0f);
  for (int k = 0; k < 200 * 30; ++k) {
    enl_character_update(f.context(), full, 1.0f / 30.0f);
    enl_character_update(f.context(), lod, 1.0f / 30.0f);
  }
  ASSERT_EQ(enl_character_set_lod(f.context(), lod, ENL_LOD_FULL), ENL_OK);
  UpdateBoth(f, full, lod, 60);
  const int smile = f.MorphIndex(full, "mouthSmileLeft");
  ASSERT_GE(smile, 0);
  EXPECT_GT(f.Weights(full)[static_cast<size_t>(smile)], 0.3f) << "joy shows on the twin";
  EXPECT_EQ(f.Weights(full), f.Weights(lod));
}

// An engine may send every tier every frame: setting the tier a character already has
// changes nothing, so a serial-based reader (enl_read_poses) skips it.
TEST(Lod, SettingTheSameTierAgainIsNotAPoseChange) {
  CharacterFixture f;
  const enl_character c = f.Create(3);
  enl_character_update(f.context(), c, kDt);
  const int32_t morph = 0;
  enl_channel_map_desc md{};
  md.rig = f.rig();
  md.morphs = &morph;
  md.morph_count = 1;
  enl_channel_map map{};
  ASSERT_EQ(enl_channel_map_create(f.context(), &md, &map), ENL_OK) << enl_last_error();
  float weight = 0.0f;
  uint32_t serial = 0;
  uint8_t dirty = 0;
  enl_pose_read read{};
  read.characters = &c;
  read.count = 1;
  read.map = map;
  read.space = ENL_BONE_SPACE_OFFSET;
  read.weights = &weight;
  read.weight_stride = 1;
  read.serials = &serial;
  read.dirty = &dirty;
  ASSERT_EQ(enl_character_set_lod(f.context(), c, ENL_LOD_NO_FINGERS), ENL_OK);
  ASSERT_EQ(enl_read_poses(f.context(), &read), ENL_OK);
  EXPECT_EQ(dirty, 1) << "a new tier is a pose change (the fingers went to rest)";
  ASSERT_EQ(enl_character_set_lod(f.context(), c, ENL_LOD_NO_FINGERS), ENL_OK);
  ASSERT_EQ(enl_read_poses(f.context(), &read), ENL_OK);
  EXPECT_EQ(dirty, 0);
}

TEST(Lod, UnknownTierIsRefused) {
  CharacterFixture f;
  const enl_character c = f.Create(1);
  EXPECT_EQ(enl_character_set_lod(f.context(), c, 4), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_lod(f.context(), c, -1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(enl_last_error()).find("level of detail"), std::string::npos);
  EXPECT_EQ(enl_character_set_lod(f.context(), enl_character{}, ENL_LOD_FULL),
            ENL_ERROR_INVALID_HANDLE);
}

}  // namespace
}  // namespace enliven::test
