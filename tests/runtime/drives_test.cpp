// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The controllers' drives (blink rate, breathing rate and depth, grip tension, noise and
// wander scales) are recomputed only when what they come from may have changed: a
// re-evaluated profile output, or an input handed out for writing (CharacterPool::ai,
// base, the drive accessors, MoodStage::game). Skipping them must be invisible: a crowd
// fed the same changes must give the same pose, bit for bit, as one whose drives are
// recomputed every frame. (That the grip looks again at its drives when they changed is
// SlowChannels.AClenchIsNotSteppedByTheLowRate's.)
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "enliven/runtime/runtime.h"
#include "runtime/built_in_rig.h"

namespace enliven::test {
namespace {

using runtime::CharacterPool;

constexpr float kDt = 1.0f / 60.0f;
constexpr uint32_t kCharacters = 12;

// One of the inputs the drives depend on, changed to a random value.
void ChangeAnInput(CharacterPool& pool, uint32_t i, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  switch (rng() % 9) {
    case 0: pool.ai(i).mode = static_cast<mood::ConversationMode>(rng() % 3); break;
    case 1: pool.base(i).blink_rate_per_min = 5.0f + 30.0f * u(rng); break;
    case 2: pool.mood().game(i).breathing_rate = 10.0f + 15.0f * u(rng); break;
    case 3: pool.mood().game(i).grip[rng() % 2] = u(rng); break;
    case 4: pool.mood().game(i).noise_amplitude = 2.0f * u(rng); break;
    case 5: pool.mood().game(i).wander_rate = 120.0f * u(rng); break;
    case 6: pool.grip_drives(i).hold[rng() % 2] = u(rng) < 0.5f ? 0.0f : 1.0f; break;
    case 7:  // the profile's output moves (it is re-evaluated while the mood moves)
      pool.mood().targets(i).emotion[rng() % mood::kEmotionCount] = u(rng);
      break;
    default:  // an override of the breathing rate's base (the profile's state terms add to it)
      pool.mood().overrides(i).SetBase(
          mood::ProfileOutputIndex(mood::ProfileDrive::kBreathingRate), 8.0f + 10.0f * u(rng));
      break;
  }
}

bool SamePose(const runtime::PoseBuffers& a, const runtime::PoseBuffers& b) {
  if (a.weights.size() != b.weights.size() || a.bone_count() != b.bone_count()) return false;
  if (std::memcmp(a.weights.data(), b.weights.data(), a.weights.size() * sizeof(float)) != 0)
    return false;
  for (uint32_t k = 0; k < a.bone_count(); ++k) {
    const animation::Transform ta = a.offset(k), tb = b.offset(k);
    if (std::memcmp(&ta, &tb, sizeof(ta)) != 0) return false;
  }
  return true;
}

TEST(Drives, RecomputedOnlyOnChangeTheyGiveThePoseOfEveryFrame) {
  runtime::Hooks hooks;
  auto rig = BuiltInRig(&hooks);
  ASSERT_TRUE(rig);
  CharacterPool lazy(&hooks, kCharacters), eager(&hooks, kCharacters);
  for (uint32_t c = 0; c < kCharacters; ++c) {
    lazy.Create({rig, c + 1});
    eager.Create({rig, c + 1});
  }
  std::mt19937 rng(7);
  long changes = 0, differing_frames = 0;
  for (int f = 0; f < 60 * 120; ++f) {
    // Now and then (every ~4 s per character) an input changes; both crowds get the same
    // change at the same frame.
    for (uint32_t c = 0; c < kCharacters; ++c) {
      if (rng() % 240 != 0) continue;
      std::mt19937 same = rng;
      ChangeAnInput(lazy, c, rng);
      ChangeAnInput(eager, c, same);
      ++changes;
    }
    // The eager crowd's drives are marked for every character on every frame (through an
    // accessor the changes above never use, so that each of theirs must mark on its own).
    for (uint32_t c = 0; c < kCharacters; ++c) eager.breathing_drives(c);
    ASSERT_TRUE(lazy.Update(0, kCharacters, kDt));
    ASSERT_TRUE(eager.Update(0, kCharacters, kDt));
    bool same = true;
    for (uint32_t c = 0; c < kCharacters; ++c) same = same && SamePose(lazy.pose(c), eager.pose(c));
    differing_frames += same ? 0 : 1;
  }
  EXPECT_GT(changes, 300) << "the run changes each kind of input many times";
  EXPECT_EQ(differing_frames, 0) << "of " << 60 * 120 << " frames";
}

}  // namespace
}  // namespace enliven::test
