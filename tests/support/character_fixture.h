// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// A context with the built-in rig, and a character whose pose the tests read back
// through the C API by morph name, as a game would.

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "enliven/enliven.h"

namespace enliven::test {

/// An out-of-range enum value, as a C caller can pass one.
template <typename E>
E BadEnum(int value) {
  return static_cast<E>(value);
}

/// A character's weight of the morph target `morph` (the rig's own spelling), read
/// through the C API as a game would; fails the test when the rig has no such target.
inline float MorphWeight(const enl_context* context, enl_character c, const char* morph) {
  uint32_t n = 0;
  enl_character_get_morph_count(context, c, &n);
  std::vector<float> w(n);
  enl_character_get_morph_weights(context, c, w.data(), n);
  for (uint32_t i = 0; i < n; ++i) {
    const char* name = nullptr;
    enl_character_get_morph_name(context, c, i, &name);
    if (name && std::strcmp(name, morph) == 0) return w[i];
  }
  ADD_FAILURE() << "no morph " << morph;
  return -1.0f;
}

class CharacterFixture {
 public:
  explicit CharacterFixture(uint32_t max_characters = 1024) {
    enl_context_desc desc{};
    desc.max_characters = max_characters;
    EXPECT_EQ(enl_context_create(&desc, &context_), ENL_OK) << enl_last_error();
    EXPECT_EQ(enl_rig_create_builtin(context_, &rig_), ENL_OK) << enl_last_error();
  }
  ~CharacterFixture() { enl_context_destroy(context_); }
  CharacterFixture(const CharacterFixture&) = delete;
  CharacterFixture& operator=(const CharacterFixture&) = delete;

  enl_context* context() const { return context_; }
  enl_rig rig() const { return rig_; }

  enl_character Create(uint64_t seed, float blink_rate = 0.0f) { return CreateOn(rig_, seed, blink_rate); }

  enl_character CreateOn(enl_rig rig, uint64_t seed, float blink_rate = 0.0f) {
    enl_character_desc desc{};
    desc.rig = rig;
    desc.seed = seed;
    desc.blink_rate_per_min = blink_rate;
    enl_character c{};
    EXPECT_EQ(enl_character_create(context_, &desc, &c), ENL_OK) << enl_last_error();
    return c;
  }

  /// Index of a morph target by name in the character's pose, -1 if absent.
  int MorphIndex(enl_character c, const char* name) const {
    uint32_t n = 0;
    enl_character_get_morph_count(context_, c, &n);
    for (uint32_t i = 0; i < n; ++i) {
      const char* s = nullptr;
      if (enl_character_get_morph_name(context_, c, i, &s) == ENL_OK && std::strcmp(s, name) == 0)
        return static_cast<int>(i);
    }
    return -1;
  }

  /// Index of a driven bone by name in the character's bone poses, -1 if absent.
  int BoneIndex(enl_character c, const char* name) const {
    uint32_t n = 0;
    enl_character_get_bone_count(context_, c, &n);
    for (uint32_t i = 0; i < n; ++i) {
      const char* s = nullptr;
      if (enl_character_get_bone_name(context_, c, i, &s) == ENL_OK && std::strcmp(s, name) == 0)
        return static_cast<int>(i);
    }
    return -1;
  }

  std::vector<enl_bone_pose> Bones(enl_character c, enl_bone_space space = ENL_BONE_SPACE_OFFSET) const {
    uint32_t n = 0;
    enl_character_get_bone_count(context_, c, &n);
    std::vector<enl_bone_pose> poses(n);
    EXPECT_EQ(enl_character_get_bone_poses(context_, c, space, poses.data(), n), ENL_OK);
    return poses;
  }

  std::vector<float> Weights(enl_character c) const {
    uint32_t n = 0;
    enl_character_get_morph_count(context_, c, &n);
    std::vector<float> w(n);
    EXPECT_EQ(enl_character_get_morph_weights(context_, c, w.data(), n), ENL_OK);
    return w;
  }

 private:
  enl_context* context_ = nullptr;
  enl_rig rig_{};
};

}  // namespace enliven::test
