// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The blink job's contract: invalid inputs are refused and touch nothing; the lid curve
// has the documented shape. (Statistics are measured from the pose in bridge_tests.)
#include "enliven/animation/blink.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace enliven::animation {
namespace {

struct Batch {
  BlinkParams params;
  std::vector<BlinkDrives> drives = std::vector<BlinkDrives>(4);
  std::vector<BlinkState> states;
  std::vector<float> left = std::vector<float>(4, -1.0f), right = std::vector<float>(4, -1.0f);
  Batch() {
    for (uint64_t i = 0; i < 4; ++i) states.push_back(MakeBlinkState(i + 1, params));
  }
  BlinkJob Job(float dt) {
    BlinkJob job;
    job.dt = dt;
    job.params = &params;
    job.drives = drives;
    job.states = states;
    job.out_left = left;
    job.out_right = right;
    return job;
  }
};

TEST(BlinkJob, RefusesMissingParams) {
  Batch b;
  BlinkJob job = b.Job(0.016f);
  job.params = nullptr;
  EXPECT_FALSE(job.Validate());
  EXPECT_FALSE(job.Run());
  EXPECT_EQ(b.left[0], -1.0f);  // untouched
}

TEST(BlinkJob, RefusesBadDt) {
  Batch b;
  for (float dt : {-0.1f, std::numeric_limits<float>::quiet_NaN(),
                   std::numeric_limits<float>::infinity()}) {
    EXPECT_FALSE(b.Job(dt).Run());
    EXPECT_EQ(b.left[0], -1.0f);
  }
}

TEST(BlinkJob, RefusesMismatchedSpans) {
  Batch b;
  BlinkJob job = b.Job(0.016f);
  job.out_right = std::span<float>(b.right.data(), 3);
  EXPECT_FALSE(job.Run());
  job = b.Job(0.016f);
  job.drives = std::span<const BlinkDrives>(b.drives.data(), 2);
  EXPECT_FALSE(job.Run());
}

TEST(BlinkJob, WritesEveryOutputInRange) {
  Batch b;
  for (int f = 0; f < 3000; ++f) {
    ASSERT_TRUE(b.Job(1.0f / 60.0f).Run());
    for (size_t i = 0; i < 4; ++i) {
      ASSERT_GE(b.left[i], 0.0f);
      ASSERT_LE(b.left[i], 1.0f);
      ASSERT_GE(b.right[i], 0.0f);
      ASSERT_LE(b.right[i], 1.0f);
    }
  }
}

TEST(BlinkJob, OutOfRangeDrivesAreClamped) {
  Batch b;
  b.drives[0].rate_per_min = std::numeric_limits<float>::infinity();
  b.drives[1].rate_per_min = -5.0f;
  b.drives[2].reopen_scale = 100.0f;
  for (int f = 0; f < 600; ++f) ASSERT_TRUE(b.Job(1.0f / 60.0f).Run());
  for (float w : b.left) EXPECT_TRUE(std::isfinite(w));
}

TEST(BlinkCurve, ClosesThenReopensDecelerating) {
  const float tc = 0.08f, th = 0.01f, to = 0.16f;
  EXPECT_EQ(BlinkCurve(-0.01f, tc, th, to), 0.0f);
  EXPECT_EQ(BlinkCurve(0.0f, tc, th, to), 0.0f);
  EXPECT_FLOAT_EQ(BlinkCurve(tc, tc, th, to), 1.0f);
  EXPECT_FLOAT_EQ(BlinkCurve(tc + th, tc, th, to), 1.0f);
  EXPECT_FLOAT_EQ(BlinkCurve(tc + th + to, tc, th, to), 0.0f);
  // Monotonic rise, monotonic fall.
  float prev = 0.0f;
  for (float t = 0.0f; t <= tc; t += 0.001f) {
    const float w = BlinkCurve(t, tc, th, to);
    EXPECT_GE(w, prev);
    prev = w;
  }
  // Reopening: the first tenth drops the lid more than the last tenth.
  const float t0 = tc + th;
  const float early = BlinkCurve(t0, tc, th, to) - BlinkCurve(t0 + to / 10, tc, th, to);
  const float late = BlinkCurve(t0 + 0.9f * to, tc, th, to) - BlinkCurve(t0 + to, tc, th, to);
  EXPECT_GT(early, 5.0f * late);
}

TEST(BlinkState, SeedsGiveIndependentStreams) {
  const BlinkParams p;
  const BlinkState a = MakeBlinkState(1, p), b = MakeBlinkState(2, p), c = MakeBlinkState(1, p);
  EXPECT_NE(a.until_next, b.until_next);
  EXPECT_EQ(a.until_next, c.until_next);
}

}  // namespace
}  // namespace enliven::animation
