// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The gaze pose pass gives the same bits on every lane width: one lane at a time (plain
// floats, the scalar code it replaced), 4 (SSE2) and 8 (AVX2, when the CPU has it). A
// frame's results must not depend on which CPU ran it, nor on where in a block of 8 a
// character landed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "gaze_pose_pass.h"

namespace enliven::test {
namespace {

using runtime::GazeEyeBlock;
using runtime::GazePoseBlock;
using runtime::GazePoseConstants;
using runtime::kGazeBlock;

// A block and its eyes.
struct Block {
  GazePoseBlock b{};
  GazeEyeBlock e{};
};

bool RunOn(int width, Block& x, const GazePoseConstants& c) {
  return runtime::RunGazePosePassOn(width, x.b, x.e, c);
}

// A block of plausible characters: some with bone frames (imported rigs), some without
// neck or head bones, some tracking a target, eyes wherever they were.
Block RandomBlock(std::mt19937& rng) {
  std::uniform_real_distribution<float> angle(-1.2f, 1.2f), small(-0.05f, 0.05f),
      unit(-1.0f, 1.0f), pos(-0.2f, 0.2f), dist(0.05f, 4.0f), frac(0.0f, 1.0f);
  auto quat = [&](float* w, float* x, float* y, float* z) {
    float q[4], n = 0.0f;
    for (float& c : q) {
      c = unit(rng);
      n += c * c;
    }
    n = std::sqrt(n);
    *w = q[0] / n, *x = q[1] / n, *y = q[2] / n, *z = q[3] / n;
  };
  Block x;
  GazePoseBlock& b = x.b;
  GazeEyeBlock& eyes = x.e;
  for (int l = 0; l < kGazeBlock; ++l) {
    b.neck_yaw[l] = angle(rng), b.neck_pitch[l] = 0.5f * angle(rng);
    b.head_yaw[l] = angle(rng), b.head_pitch[l] = 0.5f * angle(rng);
    b.gaze_yaw[l] = angle(rng), b.gaze_pitch[l] = 0.5f * angle(rng);
    b.noise_scale[l] = frac(rng);
    for (int c = 0; c < 3; ++c) {
      b.neck_noise[c][l] = small(rng), b.head_noise[c][l] = small(rng);
      b.neck_pivot[c][l] = pos(rng), b.head_pivot[c][l] = pos(rng);
      b.eye[0][c][l] = pos(rng), b.eye[1][c][l] = pos(rng), b.eye_mid[c][l] = pos(rng);
      b.target_p[c][l] = 3.0f * unit(rng);
    }
    quat(&b.parent_rotation[0][l], &b.parent_rotation[1][l], &b.parent_rotation[2][l],
         &b.parent_rotation[3][l]);
    // A facing: +Z forward and +Y up turned by a random small rotation stays orthonormal
    // enough for the pass (it does not need exactness, only the same bits everywhere).
    b.facing_forward[0][l] = small(rng), b.facing_forward[1][l] = small(rng),
    b.facing_forward[2][l] = 1.0f;
    b.facing_up[0][l] = small(rng), b.facing_up[1][l] = 1.0f, b.facing_up[2][l] = small(rng);
    for (int j = 0; j < 4; ++j)
      quat(&b.frame[j][0][l], &b.frame[j][1][l], &b.frame[j][2][l], &b.frame[j][3][l]);
    b.half_ipd[l] = 0.03f + 0.01f * frac(rng);
    b.goal_distance[l] = dist(rng);
    eyes.vergence[l] = 0.3f * frac(rng);
    for (int e = 0; e < 2; ++e)
      eyes.eye_yaw[e][l] = 0.6f * unit(rng), eyes.eye_pitch[e][l] = 0.4f * unit(rng);
    b.neck_bound[l] = rng() % 4 != 0, b.head_bound[l] = rng() % 4 != 0;
    b.eye_bones[l] = rng() % 2, b.plain[l] = rng() % 2, b.can_be_on_target[l] = rng() % 2;
  }
  // A lane with no vergence yet: the fixation falls back on the goal distance.
  eyes.vergence[1] = 0.0f;
  return x;
}

GazePoseConstants Constants() {
  GazePoseConstants c{};
  c.vergence_step = 0.7f / 60.0f;
  c.eye_range_max = 0.96f;
  c.max_eye_step = 0.25f;
  c.lid_follow_down = 0.35f, c.eye_pitch_down_limit = 0.7f;
  c.lid_follow_up = 0.2f, c.eye_pitch_up_limit = 0.5f;
  c.cos_on_target = 0.2f;  // wide, so that random targets are sometimes "on"
  c.any_frames = 1;
  return c;
}

// Every result and state column, compared as bits.
void ExpectSameBits(const Block& a, const Block& b, int width) {
#define ENLIVEN_SAME(field) \
  EXPECT_EQ(std::memcmp(a.field, b.field, sizeof(a.field)), 0) << #field << " at width " << width
  ENLIVEN_SAME(b.rotation);
  ENLIVEN_SAME(e.lid_down);
  ENLIVEN_SAME(e.lid_up);
  ENLIVEN_SAME(e.direction);
  ENLIVEN_SAME(e.eye_mid_now);
  ENLIVEN_SAME(b.on_target);
  ENLIVEN_SAME(e.vergence);
  ENLIVEN_SAME(e.eye_yaw);
  ENLIVEN_SAME(e.eye_pitch);
#undef ENLIVEN_SAME
}

TEST(GazePosePass, EveryLaneWidthGivesTheSameBits) {
  std::mt19937 rng(20261222);
  int widths_run = 0, on_target = 0, limited = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Block input = RandomBlock(rng);
    GazePoseConstants c = Constants();
    c.any_frames = trial % 3 != 0;  // blocks of plain rigs skip the conjugations
    Block one = input;
    ASSERT_TRUE(RunOn(1, one, c));
    for (int l = 0; l < kGazeBlock; ++l) {
      on_target += one.b.on_target[l] != 0.0f;
      for (int e = 0; e < 2; ++e)
        limited += std::fabs(one.e.eye_yaw[e][l] - input.e.eye_yaw[e][l]) > 0.0f &&
                   std::hypot(one.e.eye_yaw[e][l] - input.e.eye_yaw[e][l],
                              one.e.eye_pitch[e][l] - input.e.eye_pitch[e][l]) > 0.2499f;
    }
    for (int width : {4, 8}) {
      Block wide = input;
      if (!RunOn(width, wide, c)) continue;
      ++widths_run;
      ExpectSameBits(one, wide, width);
      if (HasFailure()) return;
    }
  }
  // The comparison covered the wide lanes and both sides of the pass's branches.
  EXPECT_GT(widths_run, 0) << "no lane width beyond 1 in this build";
  EXPECT_GT(on_target, 100);
  EXPECT_GT(limited, 100);
}

TEST(GazePosePass, TheDispatchedPassIsOneOfTheWidths) {
  std::mt19937 rng(7);
  const Block input = RandomBlock(rng);
  const GazePoseConstants c = Constants();
  Block dispatched = input, one = input;
  runtime::RunGazePosePass(dispatched.b, dispatched.e, c);
  ASSERT_TRUE(RunOn(1, one, c));
  ExpectSameBits(one, dispatched, 0);
  // And the pass did something: every lane's neck offset moved off the input's zeros.
  for (int l = 0; l < kGazeBlock; ++l) EXPECT_NE(dispatched.b.rotation[0][0][l], 0.0f) << l;
}

}  // namespace
}  // namespace enliven::test
