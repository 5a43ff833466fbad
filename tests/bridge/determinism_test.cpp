// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Same seed and same calls give bit-identical poses; different seeds differ; one thread
// or several give the same bits (docs/determinism.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>
#include <utility>

#include "enliven/animation/blink_metrics.h"
#include "support/character_fixture.h"

namespace enliven::test {
namespace {

using namespace animation::metrics;  // NOLINT: the measurement vocabulary

std::vector<float> RunAll(CharacterFixture& f, const std::vector<enl_character>& chars,
                          int frames, float dt) {
  std::vector<float> all;
  for (int i = 0; i < frames; ++i) {
    EXPECT_EQ(enl_context_update(f.context(), dt), ENL_OK);
    if (i % 7 == 3) enl_character_request_blink(f.context(), chars[0]);
    for (enl_character c : chars) {
      const auto w = f.Weights(c);
      all.insert(all.end(), w.begin(), w.end());
      for (const enl_bone_pose& b : f.Bones(c)) {
        all.insert(all.end(), b.rotation, b.rotation + 4);
        all.insert(all.end(), b.scale, b.scale + 3);
      }
    }
  }
  return all;
}

TEST(Determinism, SameSeedSameCallsSameBits) {
  CharacterFixture a, b;
  std::vector<enl_character> ca, cb;
  for (uint64_t s = 1; s <= 8; ++s) {
    ca.push_back(a.Create(s * 1000));
    cb.push_back(b.Create(s * 1000));
  }
  const auto wa = RunAll(a, ca, 3000, 1.0f / 60.0f);
  const auto wb = RunAll(b, cb, 3000, 1.0f / 60.0f);
  ASSERT_EQ(wa.size(), wb.size());
  EXPECT_EQ(std::memcmp(wa.data(), wb.data(), wa.size() * sizeof(float)), 0);
}

/// Every bit of a character's pose as the game reads it: the weights, then each driven
/// bone's translation, rotation and scale in LOCAL space.
std::vector<float> PoseBits(const CharacterFixture& f, enl_character c) {
  std::vector<float> all = f.Weights(c);
  for (const enl_bone_pose& b : f.Bones(c, ENL_BONE_SPACE_LOCAL)) {
    all.insert(all.end(), b.translation, b.translation + 3);
    all.insert(all.end(), b.rotation, b.rotation + 4);
    all.insert(all.end(), b.scale, b.scale + 3);
  }
  return all;
}

bool SameBits(const std::vector<float>& x, const std::vector<float>& y) {
  return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0;
}

TEST(Determinism, DefaultSeedsDifferButReplay) {
  // Two runs of the same calls, each with two characters left at seed 0.
  std::vector<float> run[2][2];
  for (auto& r : run) {
    CharacterFixture f;
    const enl_character c[2] = {f.Create(0), f.Create(0)};
    for (int i = 0; i < 1200; ++i) {
      ASSERT_EQ(enl_context_update(f.context(), 1.0f / 60.0f), ENL_OK);
      for (int k = 0; k < 2; ++k) {
        const auto p = PoseBits(f, c[k]);
        r[k].insert(r[k].end(), p.begin(), p.end());
      }
    }
  }
  // The two characters of one run differ: seed 0 is not one shared seed...
  EXPECT_FALSE(SameBits(run[0][0], run[0][1]));
  // ...yet the replay reproduces both of them bit for bit.
  EXPECT_TRUE(SameBits(run[0][0], run[1][0]));
  EXPECT_TRUE(SameBits(run[0][1], run[1][1]));
}

TEST(Determinism, DifferentSeedsBlinkAtDifferentTimes) {
  CharacterFixture f;
  const enl_character c1 = f.Create(1), c2 = f.Create(2);
  const int li = f.MorphIndex(c1, "eyeBlinkLeft");
  EyeTrace t1, t2;
  for (int i = 0; i < 60 * 60; ++i) {
    enl_context_update(f.context(), 1.0f / 60.0f);
    t1.time.push_back(i / 60.0);
    t1.left.push_back(f.Weights(c1)[li]);
    t2.left.push_back(f.Weights(c2)[li]);
  }
  const auto b1 = DetectBlinks(t1.time, t1.left), b2 = DetectBlinks(t1.time, t2.left);
  ASSERT_GT(b1.size(), 5u);
  ASSERT_GT(b2.size(), 5u);
  size_t same = 0;
  for (const EyeBlink& x : b1)
    for (const EyeBlink& y : b2) same += std::fabs(x.onset - y.onset) < 0.05;
  EXPECT_LT(same, b1.size() / 3);
}

// Gives every character a channel expression, so that the threads also evaluate them.
void AddExpressions(CharacterFixture& f, const std::vector<enl_character>& chars) {
  enl_expression_desc d{};
  d.output = "jawOpen";
  d.expression = "0.2 * breath.lung + 0.1 * sin(time)";
  d.min = 0.0f;
  d.max = 1.0f;
  d.has_limits = 1;
  enl_expressions set{};
  ASSERT_EQ(enl_expressions_create(f.context(), &d, 1, &set, nullptr), ENL_OK) << enl_last_error();
  for (enl_character c : chars) ASSERT_EQ(enl_character_set_expressions(f.context(), c, set), ENL_OK);
}

TEST(Determinism, RangesOnTwoThreadsMatchOnePass) {
  CharacterFixture one(256), two(256);
  std::vector<enl_character> c1, c2;
  for (uint64_t s = 1; s <= 200; ++s) {
    c1.push_back(one.Create(s));
    c2.push_back(two.Create(s));
  }
  AddExpressions(one, c1);
  AddExpressions(two, c2);
  // Moods too: every fifth character is angry, every seventh tired, on both contexts.
  for (size_t i = 0; i < c1.size(); ++i) {
    for (auto [f, c] : {std::pair{&one, c1[i]}, std::pair{&two, c2[i]}}) {
      if (i % 5 == 0) {
        ASSERT_EQ(enl_character_set_emotion(f->context(), c, ENL_EMOTION_ANGER, 1.0f), ENL_OK);
      }
      if (i % 7 == 0) {
        ASSERT_EQ(enl_character_set_state(f->context(), c, ENL_STATE_FATIGUE, 1.0f), ENL_OK);
      }
    }
  }
  for (int frame = 0; frame < 600; ++frame) {
    // Every third character tracks a target that moves round it (the rest wander), so the
    // threads also run the look-at, its blinks and the per-eye aim.
    for (size_t i = 0; i < c1.size(); i += 3) {
      const float a = 0.05f * static_cast<float>(frame) + static_cast<float>(i);
      const float p[3] = {2.0f * std::sin(a), 1.7f, 2.0f * std::cos(a)};
      ASSERT_EQ(enl_character_set_attention_target(one.context(), c1[i], p), ENL_OK);
      ASSERT_EQ(enl_character_set_attention_target(two.context(), c2[i], p), ENL_OK);
    }
    ASSERT_EQ(enl_context_update(one.context(), 1.0f / 30.0f), ENL_OK);
    enl_result r1 = ENL_OK, r2 = ENL_OK;
    std::thread a([&] { r1 = enl_context_update_range(two.context(), 0, 77, 1.0f / 30.0f); });
    std::thread b([&] { r2 = enl_context_update_range(two.context(), 77, 123, 1.0f / 30.0f); });
    a.join();
    b.join();
    ASSERT_EQ(r1, ENL_OK);
    ASSERT_EQ(r2, ENL_OK);
  }
  for (size_t i = 0; i < c1.size(); ++i) {
    EXPECT_EQ(one.Weights(c1[i]), two.Weights(c2[i]));
    const auto b1 = one.Bones(c1[i]), b2 = two.Bones(c2[i]);
    ASSERT_EQ(b1.size(), b2.size());
    EXPECT_EQ(std::memcmp(b1.data(), b2.data(), b1.size() * sizeof(enl_bone_pose)), 0);
  }
}

TEST(Determinism, BatchAndSingleUpdatesMatch) {
  // Three contexts with the same characters and calls, updated three ways: one
  // enl_context_update, one enl_character_update per character, and
  // enl_context_update_range over uneven ranges. Weights and every component of every
  // LOCAL bone pose must agree bit for bit.
  constexpr uint32_t kCount = 10;
  CharacterFixture whole, single, ranges;
  std::vector<enl_character> cw, cs, cr;
  for (uint64_t s = 1; s <= kCount; ++s) {
    cw.push_back(whole.Create(s));
    cs.push_back(single.Create(s));
    cr.push_back(ranges.Create(s));
  }
  AddExpressions(whole, cw);
  AddExpressions(single, cs);
  AddExpressions(ranges, cr);
  for (CharacterFixture* f : {&whole, &single, &ranges}) {
    const std::vector<enl_character>& cc = f == &whole ? cw : f == &single ? cs : cr;
    ASSERT_EQ(enl_character_set_emotion(f->context(), cc[2], ENL_EMOTION_JOY, 1.0f), ENL_OK);
    const float p[3] = {1.0f, 1.6f, 2.0f};
    ASSERT_EQ(enl_character_set_attention_target(f->context(), cc[5], p), ENL_OK);
  }
  const float dt = 1.0f / 45.0f;
  for (int frame = 0; frame < 900; ++frame) {
    ASSERT_EQ(enl_context_update(whole.context(), dt), ENL_OK);
    for (enl_character c : cs) ASSERT_EQ(enl_character_update(single.context(), c, dt), ENL_OK);
    ASSERT_EQ(enl_context_update_range(ranges.context(), 0, 3, dt), ENL_OK);
    ASSERT_EQ(enl_context_update_range(ranges.context(), 3, 1, dt), ENL_OK);
    ASSERT_EQ(enl_context_update_range(ranges.context(), 4, kCount - 4, dt), ENL_OK);
  }
  for (size_t i = 0; i < kCount; ++i) {
    const auto w = PoseBits(whole, cw[i]);
    EXPECT_TRUE(SameBits(w, PoseBits(single, cs[i]))) << "character " << i << ": single";
    EXPECT_TRUE(SameBits(w, PoseBits(ranges, cr[i]))) << "character " << i << ": ranges";
  }
}

}  // namespace
}  // namespace enliven::test
