// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The runtime as a C++ engine uses it: this binary links enliven_runtime and not the C
// API, so a runtime file that called back into the shim would fail to link here.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "enliven/animation/default_character.h"
#include "enliven/runtime/runtime.h"
#include "runtime/built_in_rig.h"

namespace enliven::test {
namespace {

using animation::BoneRole;
using animation::MorphChannel;
using runtime::CharacterPool;
using runtime::PoseBuffers;
using runtime::RigEntry;

float Weight(const RigEntry& rig, const PoseBuffers& pose, MorphChannel c) {
  return pose.weights[static_cast<size_t>(rig.face_index[static_cast<int>(c)])];
}

/// Where the head points, as the pose says: neck then head offset applied to the rig's
/// forward. The built-in rig's bones carry no rest rotation, so offsets are rotations in
/// the character's frame (+Z forward, +X its left).
glm::vec3 HeadForward(const RigEntry& rig, const PoseBuffers& pose) {
  glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
  for (BoneRole role : {BoneRole::kNeck, BoneRole::kHead}) {
    const int32_t bone = rig.binding.bone[static_cast<int>(role)];
    for (size_t k = 0; k < rig.driven_bones.size(); ++k)
      if (rig.driven_bones[k] == bone) q = q * pose.rotations[k];
  }
  return q * glm::vec3(0.0f, 0.0f, 1.0f);
}

TEST(Runtime, ACppEngineSeesBlinksWithoutTheCApi) {
  runtime::Hooks hooks;
  auto rig = BuiltInRig(&hooks);
  ASSERT_TRUE(rig);
  constexpr uint32_t kCharacters = 8;
  CharacterPool pool(&hooks, kCharacters);
  for (uint64_t seed = 1; seed <= kCharacters; ++seed) ASSERT_NE(pool.Create({rig, seed}), 0u);
  // A blink, read from the pose: the lid weight rises past 0.5 and falls back below 0.25.
  int blinks = 0;
  bool closed[kCharacters] = {};
  constexpr int kMinutes = 5;
  for (int frame = 0; frame < kMinutes * 60 * 60; ++frame) {
    ASSERT_TRUE(pool.Update(0, pool.size(), 1.0f / 60.0f));
    for (uint32_t i = 0; i < kCharacters; ++i) {
      const float lid = Weight(*rig, pool.pose(i), MorphChannel::kEyeBlinkLeft);
      if (!closed[i] && lid > 0.5f) ++blinks;
      if (lid > 0.5f) closed[i] = true;
      if (lid < 0.25f) closed[i] = false;
    }
  }
  // The default rate is 15 a minute; HUMAN_DATA 1: 8-21 a minute in primary gaze (95 % CI,
  // Doughty 2001). 40 character-minutes hold ~600 blinks, so the mean is within 12-18.
  const double per_minute = static_cast<double>(blinks) / (kCharacters * kMinutes);
  EXPECT_GE(per_minute, 12.0);
  EXPECT_LE(per_minute, 18.0);
}

TEST(Runtime, ACppEngineTurnsTheHeadTowardItsTarget) {
  runtime::Hooks hooks;
  auto rig = BuiltInRig(&hooks);
  ASSERT_TRUE(rig);
  CharacterPool pool(&hooks, 4);
  const uint32_t i = pool.Resolve(pool.Create({rig, 11}));
  const glm::vec3 eyes = HeadForward(*rig, pool.pose(i));  // rest: straight ahead
  EXPECT_NEAR(eyes.z, 1.0f, 1e-3f);
  // A target well to the character's left (+X) at head height, three metres away.
  pool.gaze().input(i).target = glm::vec3(3.0f, 1.6f, 1.0f);
  pool.gaze().input(i).has_target = 1;
  for (int frame = 0; frame < 120; ++frame) ASSERT_TRUE(pool.Update(0, pool.size(), 1.0f / 60.0f));
  const glm::vec3 forward = HeadForward(*rig, pool.pose(i));
  const float yaw_deg = glm::degrees(std::atan2(forward.x, forward.z));
  EXPECT_GT(yaw_deg, 20.0f) << "the head should turn to its left, toward the target";
  EXPECT_LT(yaw_deg, 75.0f) << "the target is 72 degrees off; the eyes take part of it";
}

TEST(Runtime, TheGamesAllocatorSeesTheRuntimesMemory) {
  struct Count {
    int allocs = 0;
  } count;
  runtime::Hooks hooks;
  hooks.allocator.user_data = &count;
  hooks.allocator.alloc = [](size_t n, void* user) {
    ++static_cast<Count*>(user)->allocs;
    return std::malloc(n);
  };
  hooks.allocator.free = [](void* p, void*) { std::free(p); };
  auto rig = BuiltInRig(&hooks);
  ASSERT_TRUE(rig);
  const int after_rig = count.allocs;
  EXPECT_GT(after_rig, 0) << "the rig entry goes through the hooks";
  CharacterPool pool(&hooks, 16);
  pool.Create({rig, 1});
  EXPECT_GT(count.allocs, after_rig) << "the pool and the pose buffers go through the hooks";
  const int before_update = count.allocs;
  for (int frame = 0; frame < 60; ++frame) pool.Update(0, pool.size(), 1.0f / 60.0f);
  EXPECT_EQ(count.allocs, before_update) << "an update allocates nothing";
}

TEST(Runtime, ARefusedMappingSaysWhereAndWhy) {
  runtime::Hooks hooks;
  runtime::RigMappingDesc mapping;
  runtime::MappingError parse_error;
  ASSERT_TRUE(runtime::ParseRigMapping(R"({"bones": {"head": "no_such_bone"}})", "m.json",
                                       &mapping, &parse_error))
      << runtime::FormatMappingError(parse_error);
  runtime::RigEntryError error;
  auto rig = runtime::BuildRigEntry(animation::MakeDefaultCharacterDesc(), &mapping, &hooks,
                                    &error, nullptr);
  EXPECT_FALSE(rig);
  EXPECT_EQ(error.kind, runtime::RigEntryError::Kind::kInvalidMapping);
  EXPECT_NE(error.message.find("no_such_bone"), std::string::npos) << error.message;
}

}  // namespace
}  // namespace enliven::test
