// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The batched look-at (enliven/runtime/look_at_batch.h) against the scalar solve it
// batches (animation::SolveLookAtYawPitch) on random heads: the same target angles, the
// limits bit for bit, the eye-head split where the gaze settles; the same bits on every
// lane width and wherever a head falls in a batch; refusals that write nothing.
#include "enliven/runtime/look_at_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <random>
#include <vector>

namespace enliven::test {
namespace {

using runtime::LookAtBatch;
using runtime::LookAtBatchSettings;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Columns for n heads, inputs and outputs, and the batch that points at them.
struct Heads {
  std::vector<float> q[4], head[3], target[3], fallback;
  std::vector<float> head_yaw, head_pitch, eye_yaw, eye_pitch, rotation[4];
  std::vector<uint8_t> flags;
  explicit Heads(size_t n)
      : fallback(n),
        head_yaw(n, -9.0f),
        head_pitch(n, -9.0f),
        eye_yaw(n, -9.0f),
        eye_pitch(n, -9.0f),
        flags(n, 0xFF) {
    for (auto& c : q) c.assign(n, 0.0f);
    for (int k = 0; k < 3; ++k) head[k].assign(n, 0.0f), target[k].assign(n, 0.0f);
    for (auto& c : rotation) c.assign(n, -9.0f);
  }
  LookAtBatch Batch() {
    LookAtBatch b;
    b.count = static_cast<uint32_t>(fallback.size());
    for (int k = 0; k < 4; ++k)
      b.parent_rotation[k] = q[k].data(), b.head_rotation[k] = rotation[k].data();
    for (int k = 0; k < 3; ++k) b.head_position[k] = head[k].data(), b.target[k] = target[k].data();
    b.fallback_yaw = fallback.data();
    b.head_yaw = head_yaw.data(), b.head_pitch = head_pitch.data();
    b.eye_yaw = eye_yaw.data(), b.eye_pitch = eye_pitch.data();
    b.flags = flags.data();
    return b;
  }
  glm::quat Parent(size_t i) const { return glm::quat(q[0][i], q[1][i], q[2][i], q[3][i]); }
};

// Random heads: parents turned anywhere, targets all around (behind, above, below, near).
Heads RandomHeads(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), pos(-0.3f, 0.3f), far(0.05f, 6.0f);
  Heads h(n);
  for (size_t i = 0; i < n; ++i) {
    glm::quat p(unit(rng), unit(rng), unit(rng), unit(rng));
    p = glm::normalize(p);
    h.q[0][i] = p.w, h.q[1][i] = p.x, h.q[2][i] = p.y, h.q[3][i] = p.z;
    const glm::vec3 pivot(pos(rng), 1.6f + pos(rng), pos(rng));
    const glm::vec3 dir = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f);
    const glm::vec3 t = pivot + far(rng) * dir;
    for (int k = 0; k < 3; ++k) h.head[k][i] = pivot[k], h.target[k][i] = t[k];
    h.fallback[i] = 0.5f * unit(rng);
  }
  return h;
}

animation::LookAtSolution Scalar(const Heads& h, size_t i, const LookAtBatchSettings& s) {
  animation::LookAtYawPitchInput in;
  in.parent_world = glm::mat4_cast(h.Parent(i));
  in.head_position = glm::vec3(h.head[0][i], h.head[1][i], h.head[2][i]);
  in.target = glm::vec3(h.target[0][i], h.target[1][i], h.target[2][i]);
  in.axes = s.axes;
  in.limits = s.limits;
  in.fallback_yaw = h.fallback[i];
  in.min_distance = s.min_distance;
  return animation::SolveLookAtYawPitch(in);
}

TEST(LookAtBatch, SolvesAsTheScalarLookAtAndSplitsWhereTheGazeSettles) {
  LookAtBatchSettings s;
  Heads h = RandomHeads(3000, 7);
  ASSERT_TRUE(runtime::SolveLookAtBatch(s, h.Batch()));
  const animation::GazeParams& g = s.gaze;
  int eyes_only = 0, clamped = 0, on_target = 0;
  for (size_t i = 0; i < h.fallback.size(); ++i) {
    const animation::LookAtSolution want = Scalar(h, i, s);
    ASSERT_FALSE(want.degenerate);
    const float uy = want.unclamped_yaw, up = want.unclamped_pitch;
    // The split, from the scalar's target angles: eyes alone within eyes_only_amplitude,
    // else the head all but eye_settle_offset per axis, within its limits.
    float hy = 0.0f, hp = 0.0f;
    if (std::hypot(uy, up) > g.eyes_only_amplitude + 1e-4f) {
      hy = std::clamp(uy - std::clamp(uy, -g.eye_settle_offset, g.eye_settle_offset),
                      s.limits.yaw_min, s.limits.yaw_max);
      hp = std::clamp(up - std::clamp(up, -g.eye_settle_offset, g.eye_settle_offset),
                      -s.limits.pitch_down, s.limits.pitch_up);
    } else if (std::hypot(uy, up) < g.eyes_only_amplitude - 1e-4f) {
      ++eyes_only;
    } else {
      continue;  // at the threshold, either side is right
    }
    const bool head_clamped = hy == s.limits.yaw_min || hy == s.limits.yaw_max;
    clamped += head_clamped;
    EXPECT_NEAR(h.head_yaw[i], hy, 3e-5f) << i;
    EXPECT_NEAR(h.head_pitch[i], hp, 3e-5f) << i;
    // A clamped head sits on its limit exactly.
    if (head_clamped && std::fabs(uy) > std::fabs(hy) + g.eye_settle_offset + 1e-3f) {
      EXPECT_EQ(h.head_yaw[i], hy) << i;
    }
    const float ey = std::clamp(uy - hy, -g.eye_yaw_limit, g.eye_yaw_limit);
    const float ep = std::clamp(up - hp, -g.eye_pitch_down_limit, g.eye_pitch_up_limit);
    EXPECT_NEAR(h.eye_yaw[i], ey, 6e-5f) << i;
    EXPECT_NEAR(h.eye_pitch[i], ep, 6e-5f) << i;
    // The flags: the scalar's reachable, and whether head and eyes reach the target (away
    // from the edges, where 1e-5 rad decides).
    const bool near_edge =
        std::fabs(std::fabs(uy - hy) - g.eye_yaw_limit) < 1e-4f ||
        std::fabs(uy - s.limits.yaw_max) < 1e-4f || std::fabs(uy - s.limits.yaw_min) < 1e-4f ||
        std::fabs(up - s.limits.pitch_up) < 1e-4f || std::fabs(up + s.limits.pitch_down) < 1e-4f ||
        std::fabs((up - hp) - g.eye_pitch_up_limit) < 1e-4f ||
        std::fabs((up - hp) + g.eye_pitch_down_limit) < 1e-4f;
    if (!near_edge) {
      EXPECT_EQ((h.flags[i] & runtime::kLookAtReachable) != 0, want.reachable) << i;
      const bool reached = ey == uy - hy && ep == up - hp;
      EXPECT_EQ((h.flags[i] & runtime::kLookAtOnTarget) != 0, reached) << i;
      on_target += reached;
    }
    EXPECT_EQ(h.flags[i] & runtime::kLookAtDegenerate, 0) << i;
    // The head's rotation is YawPitchRotation of its share.
    const glm::quat r = animation::YawPitchRotation(h.head_yaw[i], h.head_pitch[i], s.axes);
    EXPECT_NEAR(h.rotation[0][i], r.w, 2e-6f) << i;
    EXPECT_NEAR(h.rotation[1][i], r.x, 2e-6f) << i;
    EXPECT_NEAR(h.rotation[2][i], r.y, 2e-6f) << i;
    EXPECT_NEAR(h.rotation[3][i], r.z, 2e-6f) << i;
  }
  // The random heads cover every case.
  EXPECT_GT(eyes_only, 50);
  EXPECT_GT(clamped, 300);
  EXPECT_GT(on_target, 300);
}

TEST(LookAtBatch, EveryWidthAndPlaceInABatchGivesTheSameBits) {
  LookAtBatchSettings s;
  s.axes.forward = glm::normalize(glm::vec3(0.1f, -0.05f, 1.0f));
  s.axes.up = glm::normalize(glm::cross(s.axes.forward, glm::vec3(-1.0f, 0.0f, 0.0f)));
  for (size_t n : {1u, 3u, 4u, 7u, 8u, 9u, 37u}) {
    Heads ref = RandomHeads(n, 100 + static_cast<uint32_t>(n));
    // Degenerate and vertical heads among them.
    // (Head 0 looks straight up its axes' up, under a parent at rest.)
    for (int k = 0; k < 3; ++k) ref.target[k][0] = ref.head[k][0] + 2.0f * s.axes.up[k];
    ref.q[0][0] = 1.0f, ref.q[1][0] = ref.q[2][0] = ref.q[3][0] = 0.0f;
    if (n > 2) ref.target[1][2] = kNaN;
    ASSERT_TRUE(runtime::SolveLookAtBatchOn(1, s, ref.Batch()));
    for (int width : {4, 8}) {
      Heads h = ref;
      if (!runtime::SolveLookAtBatchOn(width, s, h.Batch())) {
        ASSERT_EQ(width, 8) << "SSE2 is the default x86-64 target";
        continue;  // no AVX2 here
      }
      for (auto [a, b] : {std::pair{&h.head_yaw, &ref.head_yaw},
                          {&h.head_pitch, &ref.head_pitch},
                          {&h.eye_yaw, &ref.eye_yaw},
                          {&h.eye_pitch, &ref.eye_pitch},
                          {&h.rotation[0], &ref.rotation[0]},
                          {&h.rotation[3], &ref.rotation[3]}})
        ASSERT_EQ(std::memcmp(a->data(), b->data(), n * sizeof(float)), 0) << n << " on " << width;
      ASSERT_EQ(h.flags, ref.flags) << n << " on " << width;
    }
    // Each head alone gives its bits in the batch.
    for (size_t i = 0; i < n; ++i) {
      Heads one(1);
      for (int k = 0; k < 4; ++k) one.q[k][0] = ref.q[k][i];
      for (int k = 0; k < 3; ++k)
        one.head[k][0] = ref.head[k][i], one.target[k][0] = ref.target[k][i];
      one.fallback[0] = ref.fallback[i];
      ASSERT_TRUE(runtime::SolveLookAtBatch(s, one.Batch()));
      ASSERT_EQ(std::memcmp(&one.head_yaw[0], &ref.head_yaw[i], 4), 0) << i;
      ASSERT_EQ(std::memcmp(&one.eye_pitch[0], &ref.eye_pitch[i], 4), 0) << i;
      ASSERT_EQ(one.flags[0], ref.flags[i]) << i;
    }
    EXPECT_NE(ref.flags[0] & runtime::kLookAtVertical, 0);
    if (n > 2) {
      EXPECT_NE(ref.flags[2] & runtime::kLookAtDegenerate, 0);
    }
  }
}

TEST(LookAtBatch, ATargetFarAroundStopsTheHeadAtItsLimitAndTheEyesAtTheirs) {
  LookAtBatchSettings s;
  Heads h(2);
  for (size_t i = 0; i < 2; ++i) h.q[0][i] = 1.0f, h.head[1][i] = 1.6f;
  // 100 degrees to the left (+X is the side axis at the defaults), and one a little off.
  const float a = 100.0f * 3.14159265f / 180.0f;
  h.target[0][0] = 2.0f * std::sin(a), h.target[1][0] = 1.6f, h.target[2][0] = 2.0f * std::cos(a);
  h.target[0][1] = 0.2f, h.target[1][1] = 1.6f, h.target[2][1] = 2.0f;
  ASSERT_TRUE(runtime::SolveLookAtBatch(s, h.Batch()));
  EXPECT_EQ(h.head_yaw[0], s.limits.yaw_max);
  EXPECT_EQ(h.eye_yaw[0], s.gaze.eye_yaw_limit);
  EXPECT_EQ(h.flags[0] & (runtime::kLookAtReachable | runtime::kLookAtOnTarget), 0);
  // 5.7 degrees: the eyes alone, on target.
  EXPECT_EQ(h.head_yaw[1], 0.0f);
  EXPECT_NEAR(h.eye_yaw[1], std::atan2(0.2f, 2.0f), 2e-5f);
  EXPECT_EQ(h.flags[1], runtime::kLookAtReachable | runtime::kLookAtOnTarget);
}

TEST(LookAtBatch, BadSettingsOrMissingColumnsWriteNothing) {
  Heads h = RandomHeads(5, 3);
  const Heads before = h;
  LookAtBatchSettings bad_axes;
  bad_axes.axes.up = glm::vec3(0.0f, 0.0f, 1.0f);  // parallel to forward
  EXPECT_FALSE(runtime::SolveLookAtBatch(bad_axes, h.Batch()));
  LookAtBatchSettings bad_limits;
  bad_limits.limits.yaw_max = kNaN;
  EXPECT_FALSE(runtime::SolveLookAtBatch(bad_limits, h.Batch()));
  LookAtBatchSettings bad_split;
  bad_split.gaze.eye_settle_offset = 2.0f * bad_split.gaze.eyes_only_amplitude;
  EXPECT_FALSE(runtime::SolveLookAtBatch(bad_split, h.Batch()));
  LookAtBatchSettings bad_distance;
  bad_distance.min_distance = 0.0f;
  EXPECT_FALSE(runtime::SolveLookAtBatch(bad_distance, h.Batch()));
  LookAtBatch missing = h.Batch();
  missing.target[1] = nullptr;
  EXPECT_FALSE(runtime::SolveLookAtBatch(LookAtBatchSettings{}, missing));
  EXPECT_EQ(h.head_yaw, before.head_yaw);
  EXPECT_EQ(h.flags, before.flags);
  // An empty batch needs no columns.
  EXPECT_TRUE(runtime::SolveLookAtBatch(LookAtBatchSettings{}, LookAtBatch{}));
}

}  // namespace
}  // namespace enliven::test
