// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The contract every body controller job shares (ozz's job pattern): invalid inputs are
// refused by Validate() and Run(), and a refused Run() touches neither state nor output.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "enliven/animation/breathing.h"
#include "enliven/animation/grip.h"
#include "enliven/animation/idle_noise.h"

namespace enliven::animation {
namespace {

template <typename JobT, typename ParamsT, typename DrivesT, typename StateT, typename OutputT,
          StateT (*kMake)(uint64_t, const ParamsT&)>
struct JobKind {
  using Job = JobT;
  using Params = ParamsT;
  using Drives = DrivesT;
  using State = StateT;
  using Output = OutputT;
  static State Make(uint64_t seed, const Params& p) { return kMake(seed, p); }
};

using Kinds = ::testing::Types<
    JobKind<BreathingJob, BreathingParams, BreathingDrives, BreathingState, BreathingOutput,
            &MakeBreathingState>,
    JobKind<GripJob, GripParams, GripDrives, GripState, GripOutput, &MakeGripState>,
    JobKind<IdleNoiseJob, IdleNoiseParams, IdleNoiseDrives, IdleNoiseState, IdleNoiseOutput,
            &MakeIdleNoiseState>>;

template <typename K>
class JobContract : public ::testing::Test {
 protected:
  typename K::Params params;
  std::vector<typename K::Drives> drives = std::vector<typename K::Drives>(3);
  std::vector<typename K::State> states;
  std::vector<typename K::Output> out = std::vector<typename K::Output>(3);

  JobContract() {
    for (uint64_t i = 0; i < 3; ++i) states.push_back(K::Make(i + 1, params));
    // A byte pattern no job writes, to see that a refused job wrote nothing.
    std::memset(static_cast<void*>(out.data()), 0xA5, out.size() * sizeof(out[0]));
  }
  typename K::Job Job(float dt = 1.0f / 60.0f) { return {dt, &params, drives, states, out}; }

  void ExpectUntouched(const std::vector<typename K::State>& states_before) {
    std::vector<unsigned char> pattern(out.size() * sizeof(out[0]), 0xA5);
    EXPECT_EQ(std::memcmp(out.data(), pattern.data(), pattern.size()), 0);
    EXPECT_EQ(std::memcmp(states.data(), states_before.data(), states.size() * sizeof(states[0])),
              0);
  }
};
TYPED_TEST_SUITE(JobContract, Kinds);

TYPED_TEST(JobContract, RefusesMissingParams) {
  const auto before = this->states;
  auto job = this->Job();
  job.params = nullptr;
  EXPECT_FALSE(job.Validate());
  EXPECT_FALSE(job.Run());
  this->ExpectUntouched(before);
}

TYPED_TEST(JobContract, RefusesBadDt) {
  const auto before = this->states;
  for (float dt : {-0.1f, std::numeric_limits<float>::quiet_NaN(),
                   std::numeric_limits<float>::infinity()}) {
    EXPECT_FALSE(this->Job(dt).Run());
    this->ExpectUntouched(before);
  }
}

TYPED_TEST(JobContract, RefusesMismatchedSpans) {
  const auto before = this->states;
  auto job = this->Job();
  job.outputs = job.outputs.first(2);
  EXPECT_FALSE(job.Run());
  job = this->Job();
  job.drives = job.drives.first(1);
  EXPECT_FALSE(job.Run());
  this->ExpectUntouched(before);
}

TYPED_TEST(JobContract, RunsOnValidInput) {
  EXPECT_TRUE(this->Job().Validate());
  EXPECT_TRUE(this->Job().Run());
}

}  // namespace
}  // namespace enliven::animation
