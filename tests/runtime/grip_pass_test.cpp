// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The grip in columns (grip_pass.h) gives animation::GripJob's bits on every lane width,
// and the half-curl sines and cosines the body stage turned them into: over long seeded
// runs with holds coming and going, drives out of range and not finite, steps past the
// job's clamp, an instant response, and lanes due at their own times, each lane matches a
// character run alone through the job. A block the range cuts leaves the other lanes alone.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "enliven/animation/fast_trig.h"
#include "enliven/animation/grip.h"
#include "enliven/animation/grip_layout.h"
#include "grip_pass.h"

namespace enliven::test {
namespace {

using animation::GripDrives;
using animation::GripJob;
using animation::GripOutput;
using animation::GripParams;
using animation::GripState;
using runtime::GripBlock;
using runtime::kGripBlock;
using runtime::kGripCurls;

constexpr int W = kGripBlock;

bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

GripDrives RandomDrives(std::mt19937& rng) {
  std::uniform_real_distribution<float> wide(-0.5f, 1.5f);
  std::uniform_int_distribution<int> pick(0, 11);
  auto value = [&]() {
    switch (pick(rng)) {
      case 0: return std::numeric_limits<float>::quiet_NaN();
      case 1: return -std::numeric_limits<float>::infinity();
      case 2: case 3: case 4: return 0.0f;  // a hold off (the usual case)
      case 5: return 1.0f;
      default: return wide(rng);
    }
  };
  GripDrives d;
  for (int h = 0; h < 2; ++h) {
    d.tension[h] = value();
    d.hold[h] = value();
    d.hold_tension[h] = value();
  }
  return d;
}

// Each lane's outputs in the block against the job's output of its character.
void ExpectLane(const GripBlock& b, int l, const GripOutput& o, const GripState& s, int f) {
  const float* curl = &o.curl_rad[0][0][0];
  for (int k = 0; k < kGripCurls; ++k) {
    float sin_half, cos_half;
    animation::SinCosHalfCurl(0.5f * curl[k], &sin_half, &cos_half);
    ASSERT_TRUE(SameBits(b.sin_half[k][l], sin_half)) << "frame " << f << " lane " << l << " " << k;
    ASSERT_TRUE(SameBits(b.cos_half[k][l], cos_half)) << "frame " << f << " lane " << l << " " << k;
  }
  for (int h = 0; h < 2; ++h) {
    ASSERT_TRUE(SameBits(b.effective_tension[h][l], o.effective_tension[h]))
        << "frame " << f << " lane " << l << " hand " << h;
  }
  const GripState g = runtime::GripLane(b, l);
  ASSERT_EQ(std::memcmp(&g.t, &s.t, sizeof(double)), 0);
  ASSERT_EQ(g.primed, s.primed);
  for (int h = 0; h < 2; ++h) {
    ASSERT_TRUE(SameBits(g.tension[h], s.tension[h]));
    ASSERT_TRUE(SameBits(g.hold[h], s.hold[h]));
    ASSERT_TRUE(SameBits(g.hold_tension[h], s.hold_tension[h]));
  }
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(g.hashes[k].cell, s.hashes[k].cell);
    for (int j = 0; j < 3; ++j) ASSERT_EQ(g.hashes[k].h[j], s.hashes[k].h[j]);
  }
}

void CompareWithJob(int width, const GripParams& params, uint32_t seed, int frames) {
  std::mt19937 rng(seed);
  const auto shape = animation::grip_layout::MakeShape(params);
  GripBlock block;
  std::vector<GripState> state(W);
  std::vector<GripOutput> out(W);
  std::vector<GripDrives> drives(W);
  for (int l = 0; l < W; ++l) {
    state[l] = animation::MakeGripState(seed * 16 + static_cast<uint32_t>(l), params);
    runtime::SetGripLane(state[l], block, l);
  }
  std::uniform_real_distribution<float> dt_of(0.0f, 0.15f);
  std::bernoulli_distribution due_of(0.5), new_drives(0.03);
  long holding = 0;
  for (int f = 0; f < frames; ++f) {
    uint8_t due[W] = {};
    for (int l = 0; l < W; ++l) {
      if (f == 0 || new_drives(rng)) drives[l] = RandomDrives(rng);
      if (!due_of(rng)) continue;
      due[l] = 1;
      const float dt = dt_of(rng);  // past kGripMaxStep too
      runtime::AdvanceGripLane(block, l, shape, drives[l], dt);
      const GripJob job{dt, &params, {&drives[l], 1}, {&state[l], 1}, {&out[l], 1}};
      ASSERT_TRUE(job.Run());
      holding += state[l].hold[0] > 0.0f;
    }
    ASSERT_TRUE(runtime::RunGripBlockOn(width, block, shape, due));
    for (int l = 0; l < W; ++l) {
      ExpectLane(block, l, out[l], state[l], f);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  EXPECT_GT(holding, frames / 10) << "the runs must hold as well as not";
}

TEST(GripPass, EveryWidthGivesTheJobsBits) {
  int widths = 0;
  for (int width : {1, 4, 8}) {
    GripBlock probe;
    const uint8_t none[W] = {};
    if (!runtime::RunGripBlockOn(width, probe, animation::grip_layout::MakeShape({}), none))
      continue;  // not in this build or on this CPU
    ++widths;
    GripParams fast;
    fast.noise_hz = 8.0f;  // many cells: the caches move on and jump
    fast.finger_noise_hz = 6.0f;
    fast.cycle_hz_min = 3.0f;
    fast.cycle_hz_max = 5.0f;
    GripParams instant;
    instant.response_s = 0.0f;  // the drives are taken as they are
    int variant = 0;
    for (const GripParams& p : {GripParams{}, fast, instant}) {
      SCOPED_TRACE(variant);
      CompareWithJob(width, p, 40 + static_cast<uint32_t>(variant++), 3000);
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GE(widths, 2) << "the plain lanes and SSE2 at least";
}

TEST(GripPass, ACutBlockRunsItsOwnLanesAndLeavesTheOthers) {
  const GripParams params;
  const auto shape = animation::grip_layout::MakeShape(params);
  GripBlock whole, cut;
  for (int l = 0; l < W; ++l) {
    const GripState s = animation::MakeGripState(11 + static_cast<uint32_t>(l), params);
    runtime::SetGripLane(s, whole, l);
    runtime::SetGripLane(s, cut, l);
  }
  GripDrives drives;
  drives.tension[0] = 0.7f;
  for (int f = 0; f < 300; ++f) {
    uint8_t due[W];
    for (int l = 0; l < W; ++l) due[l] = (f + l) % 3 == 0 ? 1 : 0;
    // Both blocks whole for 100 frames, then lanes 3..6 of `cut` only.
    const bool whole_frame = f < 100;
    for (int l = 0; l < W; ++l) {
      if (!due[l]) continue;
      runtime::AdvanceGripLane(whole, l, shape, drives, 0.05f);
      if (whole_frame || (l >= 3 && l < 7))
        runtime::AdvanceGripLane(cut, l, shape, drives, 0.05f);
    }
    runtime::RunGripBlock(whole, shape, due);
    const GripBlock before = cut;
    if (whole_frame)
      runtime::RunGripBlock(cut, shape, due);
    else
      runtime::RunGripLanes(cut, 3, 7, shape, due);
    for (int l = 0; l < W; ++l) {
      const GripBlock& expect = whole_frame || (l >= 3 && l < 7) ? whole : before;
      for (int k = 0; k < kGripCurls; ++k) {
        ASSERT_TRUE(SameBits(cut.sin_half[k][l], expect.sin_half[k][l]))
            << "frame " << f << " lane " << l;
      }
      ASSERT_TRUE(SameBits(cut.effective_tension[0][l], expect.effective_tension[0][l]));
      ASSERT_EQ(cut.t[l], expect.t[l]);
    }
  }
  // The lanes outside the cut stood still while the others moved on.
  EXPECT_NE(cut.sin_half[3][0], whole.sin_half[3][0]);
}

}  // namespace
}  // namespace enliven::test
