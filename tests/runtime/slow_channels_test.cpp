// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The body's slow channels (grip, idle noise) run at 15 Hz, staggered, instead of every
// frame (slow_channels.h). Measured from the pose of long seeded runs, the low-rate crowd
// must move as the full-rate one does: the same trunk sway, as smooth from frame to frame,
// the same finger fidget, and a clench that arrives as fast. And the low rate must really
// skip the work: the fingers are written on about one frame in four.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "enliven/animation/default_character.h"
#include "enliven/runtime/runtime.h"
#include "runtime/built_in_rig.h"
#include "slow_channels.h"

namespace enliven::test {
namespace {

using animation::BoneRole;
using runtime::CharacterPool;
using runtime::RigEntry;

constexpr float kDt = 1.0f / 60.0f;

size_t Slot(const RigEntry& rig, BoneRole role) {
  const int32_t bone = rig.binding.bone[static_cast<int>(role)];
  for (size_t k = 0; k < rig.driven_bones.size(); ++k)
    if (rig.driven_bones[k] == bone) return k;
  ADD_FAILURE() << "the built-in rig drives every role used here";
  return 0;
}

struct Series {
  double sum = 0, sum2 = 0, step2 = 0, max_step = 0;
  long n = 0, steps = 0, crossings = 0, changed = 0;
  float last = 0;
  void Add(float x) {
    if (n > 0) {
      const double d = x - last;
      step2 += d * d;
      max_step = std::max(max_step, std::fabs(d));
      ++steps;
      changed += x != last;
    }
    sum += x, sum2 += double{x} * x, ++n;
    last = x;
  }
  double Mean() const { return sum / static_cast<double>(n); }
  double Sd() const { return std::sqrt(sum2 / static_cast<double>(n) - Mean() * Mean()); }
  double StepRms() const { return std::sqrt(step2 / static_cast<double>(steps)); }
};

// One crowd at a slow period (0: every frame), its chest's yaw (idle noise only: the
// breathing pitches it) and an index finger's curl (grip), per character.
struct CrowdRun {
  std::vector<Series> chest_yaw, finger;
  explicit CrowdRun(float slow_period, int characters, float seconds, float tension) {
    runtime::Hooks hooks;
    auto rig = BuiltInRig(&hooks);
    CharacterPool pool(&hooks, static_cast<uint32_t>(characters));
    pool.set_slow_period(slow_period);
    for (int c = 0; c < characters; ++c)
      pool.Create({rig, static_cast<uint64_t>(c + 1)});
    for (int c = 0; c < characters; ++c) {
      pool.mood().game(static_cast<uint32_t>(c)).grip[0] = tension;
      pool.mood().game(static_cast<uint32_t>(c)).grip[1] = tension;
    }
    const size_t chest = Slot(*rig, BoneRole::kChest);
    const size_t index = Slot(*rig, BoneRole::kLeftIndexProximal);
    chest_yaw.resize(static_cast<size_t>(characters));
    finger.resize(static_cast<size_t>(characters));
    const auto frames = static_cast<long>(seconds / kDt);
    for (long f = 0; f < frames; ++f) {
      pool.Update(0, pool.size(), kDt);
      if (f < 120) continue;  // past the first runs
      for (uint32_t c = 0; c < pool.size(); ++c) {
        const auto& rotations = pool.pose(c).rotations;
        chest_yaw[c].Add(2.0f * rotations[chest].y);  // small angle about up
        finger[c].Add(glm::angle(rotations[index]));
      }
    }
  }
};

double MeanOf(const std::vector<Series>& v, double (Series::*f)() const) {
  double s = 0;
  for (const Series& x : v) s += (x.*f)();
  return s / static_cast<double>(v.size());
}

TEST(SlowChannels, TheLowRateCrowdSwaysAndFidgetsAsTheFullRateOne) {
  // 24 characters x 5 minutes at each rate (different seeds' lattices are the same in
  // both: what differs is only when the channels are computed).
  const CrowdRun slow(runtime::kSlowPeriod, 24, 300.0f, 0.4f);
  const CrowdRun full(0.0f, 24, 300.0f, 0.4f);
  // Trunk sway: its amplitude, and how much it moves from frame to frame. A held (not
  // blended) noise would step every 4th frame: twice the frame-to-frame RMS.
  const double sd_slow = MeanOf(slow.chest_yaw, &Series::Sd);
  const double sd_full = MeanOf(full.chest_yaw, &Series::Sd);
  EXPECT_GT(sd_full, 1e-3) << "the chest sways (rad)";
  EXPECT_NEAR(sd_slow / sd_full, 1.0, 0.05);
  const double step_slow = MeanOf(slow.chest_yaw, &Series::StepRms);
  const double step_full = MeanOf(full.chest_yaw, &Series::StepRms);
  EXPECT_NEAR(step_slow / step_full, 1.0, 0.1) << "as smooth from frame to frame";
  double max_slow = 0, max_full = 0;
  for (const Series& s : slow.chest_yaw) max_slow = std::max(max_slow, s.max_step);
  for (const Series& s : full.chest_yaw) max_full = std::max(max_full, s.max_step);
  EXPECT_LT(max_slow, 1.5 * max_full) << "no frame jumps";
  // Finger fidget: the curl's mean and spread.
  const double curl_slow = MeanOf(slow.finger, &Series::Mean);
  const double curl_full = MeanOf(full.finger, &Series::Mean);
  EXPECT_GT(curl_full, 0.2) << "a 0.4 tension curls the finger (rad)";
  EXPECT_NEAR(curl_slow / curl_full, 1.0, 0.03);
  const double spread_slow = MeanOf(slow.finger, &Series::Sd);
  const double spread_full = MeanOf(full.finger, &Series::Sd);
  EXPECT_GT(spread_full, 0.005) << "the fingers fidget";
  EXPECT_NEAR(spread_slow / spread_full, 1.0, 0.08);
  // The work skipped: at rest the fingers are written on one frame in four (15 of 60 Hz);
  // at the full rate on every frame.
  long changed_slow = 0, steps_slow = 0, changed_full = 0, steps_full = 0;
  for (const Series& s : slow.finger) changed_slow += s.changed, steps_slow += s.steps;
  for (const Series& s : full.finger) changed_full += s.changed, steps_full += s.steps;
  EXPECT_NEAR(static_cast<double>(changed_slow) / static_cast<double>(steps_slow), 0.25, 0.03);
  EXPECT_GT(static_cast<double>(changed_full) / static_cast<double>(steps_full), 0.99);
}

// A clench (tension 0 -> 1) runs the grip every frame until it arrives: the finger curls
// as fast as at the full rate, frame for frame within a few hundredths of a radian.
TEST(SlowChannels, AClenchIsNotSteppedByTheLowRate) {
  float curl[2][90] = {};
  for (int r = 0; r < 2; ++r) {
    runtime::Hooks hooks;
    auto rig = BuiltInRig(&hooks);
    CharacterPool pool(&hooks, 1);
    pool.set_slow_period(r == 0 ? runtime::kSlowPeriod : 0.0f);
    pool.Create({rig, 5});
    pool.mood().game(0).grip[0] = 0.0f;
    for (int f = 0; f < 120; ++f) pool.Update(0, 1, kDt);
    pool.mood().game(0).grip[0] = 1.0f;
    const size_t index = Slot(*rig, BoneRole::kLeftIndexProximal);
    for (int f = 0; f < 90; ++f) {
      pool.Update(0, 1, kDt);
      curl[r][f] = glm::angle(pool.pose(0).rotations[index]);
    }
  }
  float worst = 0;
  int moved_frames = 0;
  for (int f = 0; f < 90; ++f) {
    worst = std::max(worst, std::fabs(curl[0][f] - curl[1][f]));
    if (f > 0 && curl[0][f] != curl[0][f - 1]) ++moved_frames;
  }
  EXPECT_GT(curl[1][89] - curl[1][0], 0.5f) << "the finger clenched";
  EXPECT_LT(worst, 0.03f) << "rad";
  EXPECT_GE(moved_frames, 25) << "the clench moves the finger every frame, not in steps";
}

// Frames of dt 0 (a paused game) at either period leave every value finite and the pose as
// it was (at period 0 the noise's blend spans 0 s: it must not divide by it).
TEST(SlowChannels, APausedFrameChangesNothingAtEitherPeriod) {
  for (float period : {runtime::kSlowPeriod, 0.0f}) {
    runtime::Hooks hooks;
    auto rig = BuiltInRig(&hooks);
    CharacterPool pool(&hooks, 2);
    pool.set_slow_period(period);
    pool.Create({rig, 3});
    pool.Update(0, 1, 0.0f);  // the very first frame paused
    for (const glm::quat& q : pool.pose(0).rotations)
      for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(q[c])) << "period " << period;
    for (int f = 0; f < 30; ++f) pool.Update(0, 1, kDt);
    const std::vector<glm::quat> before(pool.pose(0).rotations.begin(),
                                        pool.pose(0).rotations.end());
    for (int f = 0; f < 3; ++f) pool.Update(0, 1, 0.0f);
    const auto& after = pool.pose(0).rotations;
    for (size_t k = 0; k < before.size(); ++k) {
      for (int c = 0; c < 4; ++c) {
        ASSERT_TRUE(std::isfinite(after[k][c])) << "period " << period << " bone " << k;
        EXPECT_EQ(after[k][c], before[k][c]) << "period " << period << " bone " << k;
      }
    }
  }
}

}  // namespace
}  // namespace enliven::test
