// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The idle noise in columns (idle_noise_pass.h) gives animation::IdleNoiseJob's bits on
// every lane width: over long seeded runs with every octave count, drives out of range and
// not finite, steps past the job's clamp, and lanes due at their own times, each lane's
// outputs and state match a character run alone through the job and blended as the pool
// blended it. A block the range cuts leaves the lanes outside untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "enliven/animation/idle_noise.h"
#include "enliven/animation/idle_noise_layout.h"
#include "idle_noise_pass.h"

namespace enliven::test {
namespace {

using animation::IdleNoiseDrives;
using animation::IdleNoiseJob;
using animation::IdleNoiseOutput;
using animation::IdleNoiseParams;
using animation::IdleNoiseState;
using runtime::IdleNoiseBlock;
using runtime::kNoiseBlock;
using runtime::kNoiseRows;
using runtime::NoiseFrame;

constexpr int W = kNoiseBlock;

// One character as the pool ran it before the columns: the job on its own state, then
// `now` blended towards `to` on the frames it is not due.
struct Reference {
  IdleNoiseState state;
  IdleNoiseOutput to, now;
};

float Row(const IdleNoiseOutput& o, int r) {
  float v[kNoiseRows];
  std::memcpy(v, &o, sizeof(v));
  return v[r];
}

bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

IdleNoiseDrives RandomDrives(std::mt19937& rng) {
  std::uniform_real_distribution<float> wide(-1.0f, 7.0f);
  std::uniform_int_distribution<int> pick(0, 19);
  auto value = [&]() {
    switch (pick(rng)) {
      case 0: return std::numeric_limits<float>::quiet_NaN();
      case 1: return std::numeric_limits<float>::infinity();
      default: return wide(rng);
    }
  };
  IdleNoiseDrives d;
  d.amplitude = value();
  d.frequency_scale = value();
  d.face_amplitude = value();
  return d;
}

// Runs `frames` frames of 8 characters through the block on lanes of `width` and through
// the job one character at a time, and compares them after every frame.
void CompareWithJob(int width, const IdleNoiseParams& params, uint32_t seed, int frames) {
  std::mt19937 rng(seed);
  const auto shape = animation::idle_noise_layout::MakeShape(params);
  IdleNoiseBlock block;
  runtime::IdleNoiseRows rows;
  std::vector<Reference> ref(W);
  std::vector<IdleNoiseDrives> drives(W);
  for (int l = 0; l < W; ++l) {
    ref[l].state = animation::MakeIdleNoiseState(seed * 16 + static_cast<uint32_t>(l), params);
    runtime::SetNoiseLane(ref[l].state, block, rows, l);
  }
  std::uniform_real_distribution<float> dt_of(0.0f, 0.15f), share_of(0.0f, 1.0f);
  std::bernoulli_distribution due_of(0.4), new_drives(0.02);
  for (int f = 0; f < frames; ++f) {
    NoiseFrame frame;
    bool any_due = false;
    for (int l = 0; l < W; ++l) {
      if (f == 0 || new_drives(rng)) drives[l] = RandomDrives(rng);
      const bool due = due_of(rng);
      Reference& r = ref[l];
      if (due) {
        const float span = dt_of(rng);  // past kIdleNoiseMaxStep too
        frame.due[l] = 1;
        any_due = true;
        runtime::AdvanceNoiseLane(block, l, shape, drives[l], span);
        r.now = r.to;
        const IdleNoiseJob job{span, &params, {&drives[l], 1}, {&r.state, 1}, {&r.to, 1}};
        ASSERT_TRUE(job.Run());
      } else {
        const float share = f % 7 == 0 ? 0.0f : share_of(rng);
        frame.share[l] = share;
        float a[kNoiseRows], b[kNoiseRows];
        std::memcpy(a, &r.now, sizeof(a));
        std::memcpy(b, &r.to, sizeof(b));
        for (int k = 0; k < kNoiseRows; ++k) a[k] = a[k] + (b[k] - a[k]) * share;
        std::memcpy(&r.now, a, sizeof(a));
      }
    }
    ASSERT_TRUE(runtime::RunNoiseBlockOn(width, block, rows, shape, frame, any_due));
    for (int l = 0; l < W; ++l) {
      for (int k = 0; k < kNoiseRows; ++k) {
        ASSERT_TRUE(SameBits(rows.to[k][l], Row(ref[l].to, k)))
            << "width " << width << " frame " << f << " lane " << l << " row " << k << ": "
            << rows.to[k][l] << " vs " << Row(ref[l].to, k);
        ASSERT_TRUE(SameBits(rows.now[k][l], Row(ref[l].now, k)))
            << "width " << width << " frame " << f << " lane " << l << " row " << k;
      }
      const IdleNoiseState s = runtime::NoiseLane(block, l);
      ASSERT_EQ(std::memcmp(&s.s, &ref[l].state.s, sizeof(double)), 0) << "lane " << l;
      for (int g = 0; g < IdleNoiseBlock::kGroups; ++g) {
        ASSERT_EQ(s.hashes[g].cell, ref[l].state.hashes[g].cell) << "lane " << l << " group " << g;
        for (int k = 0; k < 3; ++k) ASSERT_EQ(s.hashes[g].h[k], ref[l].state.hashes[g].h[k]);
      }
    }
  }
}

TEST(IdleNoisePass, EveryWidthGivesTheJobsBits) {
  int widths = 0;
  for (int width : {1, 4, 8}) {
    IdleNoiseBlock probe;
    runtime::IdleNoiseRows probe_rows;
    if (!runtime::RunNoiseBlockOn(width, probe, probe_rows,
                                  animation::idle_noise_layout::MakeShape({}), NoiseFrame{},
                                  false)) {
      continue;  // not in this build or on this CPU
    }
    ++widths;
    for (uint32_t octaves = 1; octaves <= 5; ++octaves) {  // 5: clamped to 4
      IdleNoiseParams p;
      p.octaves = octaves;
      p.octave_gain = 0.3f + 0.1f * static_cast<float>(octaves);
      p.face_asymmetry = 0.25f * static_cast<float>(octaves - 1);
      // Fast noise crosses many lattice cells: the caches move on and jump.
      p.base_frequency_hz = octaves == 3 ? 9.0f : 0.3f;
      SCOPED_TRACE(octaves);
      CompareWithJob(width, p, 100 + octaves, 3000);
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GE(widths, 2) << "the plain lanes and SSE2 at least";
}

TEST(IdleNoisePass, ACutBlockRunsItsOwnLanesAndLeavesTheOthers) {
  const IdleNoiseParams params;
  const auto shape = animation::idle_noise_layout::MakeShape(params);
  IdleNoiseBlock whole, cut;
  runtime::IdleNoiseRows whole_rows, cut_rows;
  for (int l = 0; l < W; ++l) {
    const IdleNoiseState s = animation::MakeIdleNoiseState(7 + static_cast<uint32_t>(l), params);
    runtime::SetNoiseLane(s, whole, whole_rows, l);
    runtime::SetNoiseLane(s, cut, cut_rows, l);
  }
  const IdleNoiseDrives drives;
  NoiseFrame frame;
  for (int f = 0; f < 300; ++f) {
    for (int l = 0; l < W; ++l) {
      frame.due[l] = (f + l) % 4 == 0 ? 1 : 0;
      frame.share[l] = frame.due[l] ? 0.0f : 0.25f;
    }
    // Both blocks whole for 100 frames (so that every lane has moved), then lanes 2..5 of
    // `cut` only.
    const bool whole_frame = f < 100;
    for (int l = 0; l < W; ++l) {
      if (!frame.due[l]) continue;
      runtime::AdvanceNoiseLane(whole, l, shape, drives, 1.0f / 15.0f);
      if (whole_frame || (l >= 2 && l < 6))
        runtime::AdvanceNoiseLane(cut, l, shape, drives, 1.0f / 15.0f);
    }
    runtime::RunNoiseBlock(whole, whole_rows, shape, frame, true);
    const IdleNoiseBlock before = cut;
    const runtime::IdleNoiseRows before_rows = cut_rows;
    if (whole_frame)
      runtime::RunNoiseBlock(cut, cut_rows, shape, frame, true);
    else
      runtime::RunNoiseLanes(cut, cut_rows, 2, 6, shape, frame);
    for (int l = 0; l < W; ++l) {
      const bool moved = whole_frame || (l >= 2 && l < 6);
      const IdleNoiseBlock& expect = moved ? whole : before;
      const runtime::IdleNoiseRows& expect_rows = moved ? whole_rows : before_rows;
      for (int k = 0; k < kNoiseRows; ++k) {
        ASSERT_TRUE(SameBits(cut_rows.to[k][l], expect_rows.to[k][l]))
            << "frame " << f << " lane " << l;
        ASSERT_TRUE(SameBits(cut_rows.now[k][l], expect_rows.now[k][l]))
            << "frame " << f << " lane " << l;
      }
      ASSERT_EQ(cut.s[l], expect.s[l]);
    }
  }
  // The lanes outside the cut stood still while the others moved on.
  EXPECT_NE(cut_rows.now[runtime::kNoiseHead][0], whole_rows.now[runtime::kNoiseHead][0]);
  EXPECT_NE(cut_rows.now[runtime::kNoiseHead][0], 0.0f);
}

}  // namespace
}  // namespace enliven::test
