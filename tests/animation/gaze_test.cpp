// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The eye-head coordination job: its contract, then its behaviour measured from the
// output joints only (eyes, head, neck and the total gaze they give).
#include "enliven/animation/gaze.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "enliven/animation/random.h"

namespace enliven::animation {
namespace {

constexpr float kDeg = kGazeDegToRad;
constexpr float kToDeg = 1.0f / kGazeDegToRad;

// One character driven frame by frame.
struct Sim {
  GazeParams params;
  std::vector<GazeDrives> drives = std::vector<GazeDrives>(1);
  std::vector<GazeState> states = std::vector<GazeState>(1);
  std::vector<GazeOutput> out = std::vector<GazeOutput>(1);
  bool outputs_kept = false;  ///< GazeJob::outputs_kept: `out` is kept from Step to Step.

  GazeOutput Step(float dt, float yaw, float pitch, bool target = true) {
    drives[0].desired_yaw = yaw;
    drives[0].desired_pitch = pitch;
    drives[0].has_target = target ? 1 : 0;
    GazeJob job{dt, &params, drives, states, out, outputs_kept};
    EXPECT_TRUE(job.Run());
    return out[0];
  }
};

float ChainYaw(const GazeOutput& o) { return o.head_yaw + o.neck_yaw; }
float ChainPitch(const GazeOutput& o) { return o.head_pitch + o.neck_pitch; }

// ---------------------------------------------------------------------------------------
// Contract.

struct Batch {
  GazeParams params;
  std::vector<GazeDrives> drives = std::vector<GazeDrives>(3);
  std::vector<GazeState> states = std::vector<GazeState>(3);
  std::vector<GazeOutput> out = std::vector<GazeOutput>(3);
  std::vector<GazeState> states_before;

  Batch() {
    for (size_t i = 0; i < 3; ++i) {
      drives[i].desired_yaw = 30.0f * kDeg * static_cast<float>(i);
      drives[i].has_target = 1;
      states[i].eye_yaw = 0.01f * static_cast<float>(i);
    }
    states_before = states;
    std::memset(static_cast<void*>(out.data()), 0xA5, out.size() * sizeof(out[0]));
  }
  GazeJob Job(float dt = 1.0f / 60.0f) { return {dt, &params, drives, states, out}; }
  void ExpectUntouched() const {
    std::vector<unsigned char> pattern(out.size() * sizeof(out[0]), 0xA5);
    EXPECT_EQ(std::memcmp(out.data(), pattern.data(), pattern.size()), 0);
    EXPECT_EQ(std::memcmp(states.data(), states_before.data(), states.size() * sizeof(states[0])),
              0);
  }
};

TEST(GazeJob, RefusesMissingParams) {
  Batch b;
  GazeJob job = b.Job();
  job.params = nullptr;
  EXPECT_FALSE(job.Validate());
  EXPECT_FALSE(job.Run());
  b.ExpectUntouched();
}

TEST(GazeJob, RefusesInvalidParams) {
  Batch b;
  b.params.eye_max_speed = 0.0f;
  EXPECT_FALSE(b.Job().Run());
  b.params = GazeParams{};
  b.params.neck_share = 1.5f;
  EXPECT_FALSE(b.Job().Run());
  b.params = GazeParams{};
  b.params.latency_large_amplitude = b.params.latency_small_amplitude;
  EXPECT_FALSE(b.Job().Run());
  b.params = GazeParams{};
  b.params.head_max_yaw_speed = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(b.Job().Run());
  b.ExpectUntouched();
}

TEST(GazeJob, RefusesBadDt) {
  Batch b;
  for (float dt :
       {-0.01f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    EXPECT_FALSE(b.Job(dt).Validate());
    EXPECT_FALSE(b.Job(dt).Run());
  }
  b.ExpectUntouched();
}

TEST(GazeJob, RefusesMismatchedSpans) {
  Batch b;
  GazeJob job = b.Job();
  job.drives = std::span<const GazeDrives>(b.drives.data(), 2);
  EXPECT_FALSE(job.Run());
  job = b.Job();
  job.outputs = std::span<GazeOutput>(b.out.data(), 2);
  EXPECT_FALSE(job.Run());
  b.ExpectUntouched();
}

TEST(GazeJob, RunsOnValidInputAndEmptyRange) {
  Batch b;
  EXPECT_TRUE(b.Job().Run());
  EXPECT_TRUE(b.Job(0.0f).Run());
  GazeJob empty{0.016f, &b.params, {}, {}, {}};
  EXPECT_TRUE(empty.Run());
}

// ---------------------------------------------------------------------------------------
// Behaviour.

TEST(Gaze, SmallShiftMovesEyesOnly) {
  Sim sim;
  float max_head = 0.0f;
  GazeOutput o{};
  for (int f = 0; f < 60; ++f) {
    o = sim.Step(1.0f / 60.0f, 10.0f * kDeg, 0.0f);
    max_head = std::max({max_head, std::fabs(ChainYaw(o)), std::fabs(ChainPitch(o)),
                         std::fabs(o.head_yaw), std::fabs(o.neck_yaw)});
    EXPECT_EQ(o.head_moving, 0);
  }
  EXPECT_LT(max_head * kToDeg, 0.1f);
  EXPECT_NEAR(o.eye_yaw * kToDeg, 10.0f, 0.01f);
  EXPECT_NEAR(o.gaze_yaw * kToDeg, 10.0f, 0.01f);
}

TEST(Gaze, LargeShiftBringsHeadAfterEyesWithVor) {
  for (float fps : {60.0f, 144.0f}) {
    SCOPED_TRACE(fps);
    Sim sim;
    const float dt = 1.0f / fps;
    const float target = 50.0f * kDeg;
    std::vector<GazeOutput> frames;
    for (int f = 0; f < static_cast<int>(2.0f * fps); ++f)
      frames.push_back(sim.Step(dt, target, 0.0f));
    auto time = [&](size_t f) { return static_cast<float>(f + 1) * dt; };
    size_t eye_start = frames.size(), head_start = frames.size(), arrive = frames.size();
    for (size_t f = 0; f < frames.size(); ++f) {
      if (eye_start == frames.size() && std::fabs(frames[f].eye_yaw) > 0.1f * kDeg) eye_start = f;
      if (head_start == frames.size() && std::fabs(ChainYaw(frames[f])) > 0.1f * kDeg)
        head_start = f;
      if (arrive == frames.size() && std::fabs(frames[f].gaze_yaw - target) < 1.0f * kDeg)
        arrive = f;
    }
    ASSERT_LT(head_start, frames.size());
    ASSERT_LT(arrive, frames.size());
    const float latency = time(head_start) - time(eye_start);
    EXPECT_GE(latency, 0.040f);
    EXPECT_LE(latency, 0.150f);
    const GazeOutput& last = frames.back();
    // The head settles so that the eyes sit within eye_settle_offset of centre.
    EXPECT_NEAR(last.eye_yaw * kToDeg, 10.0f, 0.01f);
    EXPECT_NEAR(ChainYaw(last) * kToDeg, 40.0f, 0.01f);
    EXPECT_NEAR(last.neck_yaw / ChainYaw(last), 0.4f, 1e-4f);
    EXPECT_EQ(last.head_moving, 0);
    // The eyes get the gaze there first, while the head still has most of its turn ahead.
    EXPECT_LT(ChainYaw(frames[arrive]), 0.5f * ChainYaw(last));
    EXPECT_GT(frames[arrive].eye_yaw * kToDeg, 30.0f);
    EXPECT_EQ(frames[arrive].head_moving, 1);
    // From then on the gaze stays on target while the eyes counter-rotate.
    for (size_t f = arrive; f < frames.size(); ++f) {
      EXPECT_NEAR(frames[f].gaze_yaw * kToDeg, 50.0f, 1.0f) << f;
      EXPECT_NEAR(frames[f].gaze_yaw, frames[f].eye_yaw + frames[f].head_yaw + frames[f].neck_yaw,
                  1e-5f);
      if (f > arrive) {
        EXPECT_LE(frames[f].eye_yaw, frames[f - 1].eye_yaw + 1e-6f) << f;
        EXPECT_GE(ChainYaw(frames[f]), ChainYaw(frames[f - 1]) - 1e-6f) << f;
      }
    }
    // Small corrections after the head has settled are eyes only again.
    const float chain_before = ChainYaw(last);
    GazeOutput o{};
    for (int f = 0; f < static_cast<int>(fps); ++f) {
      o = sim.Step(dt, 55.0f * kDeg, 3.0f * kDeg);
      EXPECT_NEAR(ChainYaw(o), chain_before, 0.1f * kDeg);
      EXPECT_NEAR(ChainPitch(o), 0.0f, 0.1f * kDeg);
    }
    EXPECT_NEAR(o.gaze_yaw * kToDeg, 55.0f, 0.01f);
    EXPECT_NEAR(o.gaze_pitch * kToDeg, 3.0f, 0.01f);
  }
}

TEST(Gaze, VerticalShiftKeepsEyesInRange) {
  Sim sim;
  GazeOutput o{};
  float lowest_eye = 0.0f;
  for (int f = 0; f < 120; ++f) {
    o = sim.Step(1.0f / 60.0f, 0.0f, -40.0f * kDeg);
    lowest_eye = std::min(lowest_eye, o.eye_pitch);
  }
  EXPECT_GE(lowest_eye * kToDeg, -25.0f - 1e-4f);
  EXPECT_LT(lowest_eye * kToDeg, -24.0f);  // The eyes went to their limit first.
  EXPECT_NEAR(o.gaze_pitch * kToDeg, -40.0f, 0.01f);
  EXPECT_NEAR(o.eye_pitch * kToDeg, -10.0f, 0.01f);
  EXPECT_NEAR(ChainYaw(o), 0.0f, 1e-6f);
}

TEST(Gaze, WithoutTargetHeadReturnsToNeutralAndGazeIsHeld) {
  Sim sim;
  for (int f = 0; f < 60; ++f) sim.Step(1.0f / 60.0f, 12.0f * kDeg, 0.0f);
  // A look-at that was eyes only leaves the head straight ahead.
  GazeOutput o = sim.Step(1.0f / 60.0f, 12.0f * kDeg, 0.0f, false);
  EXPECT_NEAR(ChainYaw(o), 0.0f, 1e-6f);
  for (int f = 0; f < 120; ++f) sim.Step(1.0f / 60.0f, 50.0f * kDeg, 0.0f);
  // Target lost while the head is turned: the wander (here a fixed 30 deg) keeps the gaze,
  // and the head comes back towards neutral, stopping where the eyes are idle_eye_radius
  // (14 deg) off-centre, with the eyes compensating; it does not hunt back and forth.
  for (int f = 0; f < 120; ++f) {
    o = sim.Step(1.0f / 60.0f, 30.0f * kDeg, 0.0f, false);
    if (f > 30) {
      EXPECT_NEAR(o.gaze_yaw * kToDeg, 30.0f, 1.0f) << f;
    }
  }
  EXPECT_NEAR(o.eye_yaw * kToDeg, 14.0f, 0.01f);
  EXPECT_NEAR(ChainYaw(o) * kToDeg, 16.0f, 0.01f);
  EXPECT_EQ(o.head_moving, 0);
  // A wander near the centre lets the head come all the way back.
  for (int f = 0; f < 120; ++f) o = sim.Step(1.0f / 60.0f, 5.0f * kDeg, -3.0f * kDeg, false);
  EXPECT_NEAR(ChainYaw(o), 0.0f, 1e-6f);
  EXPECT_NEAR(ChainPitch(o), 0.0f, 1e-6f);
  EXPECT_NEAR(o.gaze_yaw * kToDeg, 5.0f, 0.01f);
}

TEST(Gaze, HeadSettlesForAnyHeldGazeWithOrWithoutTarget) {
  // A held gaze, after any previous turn, ends with the head still (no hunting between
  // engaging and returning) and the eyes within their comfortable range.
  int unsettled = 0;
  for (float start : {-50.0f, 0.0f, 50.0f}) {
    for (float yaw = -60.0f; yaw <= 60.0f; yaw += 15.0f) {
      for (float pitch = -30.0f; pitch <= 20.0f; pitch += 10.0f) {
        for (bool target : {true, false}) {
          Sim sim;
          for (int f = 0; f < 60; ++f) sim.Step(1.0f / 60.0f, start * kDeg, 10.0f * kDeg);
          for (int f = 0; f < 240; ++f) {
            const GazeOutput o = sim.Step(1.0f / 60.0f, yaw * kDeg, pitch * kDeg, target);
            if (f >= 180) unsettled += o.head_moving;
          }
        }
      }
    }
  }
  EXPECT_EQ(unsettled, 0);
}

// A gaze at rest skips its sub-steps (GazeState::settled): the same bits as running them,
// and whatever it depends on wakes it: a new desired gaze, the target flag, the params, dt.
// With its outputs kept (GazeJob::outputs_kept) it does not write them either: the same
// bits again, the head's motion flag down from the first frame at rest.
TEST(Gaze, ASettledGazeSkipsItsWorkAndWakesForWhatItDependsOn) {
  for (int change = 0; change < 8; ++change) {
    Sim skip, full;
    skip.outputs_kept = change >= 4;
    for (int f = 0; f < 240; ++f) {
      const GazeOutput a = skip.Step(1.0f / 60.0f, 40.0f * kDeg, 5.0f * kDeg);
      const GazeOutput b = full.Step(1.0f / 60.0f, 40.0f * kDeg, 5.0f * kDeg);
      full.states[0].settled = 0;  // the reference never skips
      ASSERT_EQ(std::memcmp(&a, &b, sizeof(a)), 0) << "change " << change << " frame " << f;
    }
    ASSERT_EQ(skip.states[0].settled, 1) << "the head came to rest";
    float yaw = 40.0f * kDeg, dt = 1.0f / 60.0f;
    bool target = true;
    if (change % 4 == 0) yaw = 20.0f * kDeg;
    if (change % 4 == 1) target = false;
    if (change % 4 == 2) skip.params.eye_yaw_limit = full.params.eye_yaw_limit = 5.0f * kDeg;
    if (change % 4 == 3) dt = 1.0f / 30.0f;
    for (int f = 0; f < 120; ++f) {
      const GazeOutput a = skip.Step(dt, yaw, 5.0f * kDeg, target);
      const GazeOutput b = full.Step(dt, yaw, 5.0f * kDeg, target);
      full.states[0].settled = 0;
      ASSERT_EQ(std::memcmp(&a, &b, sizeof(a)), 0) << "change " << change << " frame " << f;
    }
    EXPECT_NE(ChainYaw(skip.out[0]), 0.0f);
  }
  // The new eye range applies at once to a gaze that was at rest.
  Sim sim;
  for (int f = 0; f < 240; ++f) sim.Step(1.0f / 60.0f, 40.0f * kDeg, 0.0f);
  ASSERT_GT(sim.out[0].eye_yaw, 6.0f * kDeg);
  sim.params.eye_yaw_limit = 5.0f * kDeg;
  sim.Step(1.0f / 60.0f, 40.0f * kDeg, 0.0f);
  EXPECT_LE(sim.out[0].eye_yaw, 5.0f * kDeg);
}

TEST(Gaze, HeadLatencyFollowsHumanData) {
  GazeParams p;
  EXPECT_NEAR(GazeHeadLatency(p, 10.0f * kDeg), 0.139f, 1e-6f);
  EXPECT_NEAR(GazeHeadLatency(p, 40.0f * kDeg), 0.050f, 1e-6f);
  EXPECT_NEAR(GazeHeadLatency(p, 25.0f * kDeg), 0.0945f, 1e-5f);
  EXPECT_NEAR(GazeHeadLatency(p, 90.0f * kDeg), 0.050f, 1e-6f);
}

// Checks every joint's per-frame change against its speed limit and the eyes' range.
struct LimitChecker {
  const GazeParams& p;
  GazeOutput prev{};
  int violations = 0;
  float max_eye_abs_yaw = 0.0f;

  void Check(const GazeOutput& o, float dt) {
    constexpr float kEps = 1e-5f;
    const float step = std::min(dt, kGazeMaxStep);
    const float s = p.neck_share;
    auto over = [&](float a, float b, float limit) {
      return std::fabs(a - b) > limit * step + kEps;
    };
    violations += over(o.neck_yaw, prev.neck_yaw, s * p.head_max_yaw_speed);
    violations += over(o.head_yaw, prev.head_yaw, (1.0f - s) * p.head_max_yaw_speed);
    violations += over(o.neck_pitch, prev.neck_pitch, s * p.head_max_pitch_speed);
    violations += over(o.head_pitch, prev.head_pitch, (1.0f - s) * p.head_max_pitch_speed);
    const float eye_move = std::hypot(o.eye_yaw - prev.eye_yaw, o.eye_pitch - prev.eye_pitch);
    violations += eye_move > p.eye_max_speed * step + kEps;
    violations += std::fabs(o.eye_yaw) > p.eye_yaw_limit;
    violations += o.eye_pitch > p.eye_pitch_up_limit;
    violations += o.eye_pitch < -p.eye_pitch_down_limit;
    max_eye_abs_yaw = std::max(max_eye_abs_yaw, std::fabs(o.eye_yaw));
    prev = o;
  }
};

TEST(Gaze, SpeedLimitsAndEyeRangeHoldForRandomJumps) {
  for (float fps : {30.0f, 60.0f, 144.0f}) {
    SCOPED_TRACE(fps);
    Sim sim;
    LimitChecker check{sim.params};
    Random rng = Random::Make(7, 0x6A2E);
    float yaw = 0.0f, pitch = 0.0f, hold = 0.0f;
    bool target = true;
    const float dt = 1.0f / fps;
    for (int f = 0; f < static_cast<int>(60.0f * fps); ++f) {
      hold -= dt;
      if (hold <= 0.0f) {
        yaw = rng.Uniform(-100.0f, 100.0f) * kDeg;
        pitch = rng.Uniform(-60.0f, 50.0f) * kDeg;
        target = rng.Uniform() < 0.7f;
        hold = rng.Uniform(0.02f, 0.8f);
      }
      check.Check(sim.Step(dt, yaw, pitch, target), dt);
    }
    // A hitch longer than the maximum step.
    check.Check(sim.Step(0.5f, -yaw, -pitch), 0.5f);
    EXPECT_EQ(check.violations, 0);
    EXPECT_GT(check.max_eye_abs_yaw * kToDeg, 34.0f);  // The range was actually used.
  }
}

TEST(Gaze, SpeedLimitsHoldForFastSweep) {
  for (float fps : {30.0f, 144.0f}) {
    SCOPED_TRACE(fps);
    Sim sim;
    LimitChecker check{sim.params};
    const float dt = 1.0f / fps;
    // Triangle wave +-80 deg yaw at 300 deg/s, with a pitch sine.
    for (int f = 0; f < static_cast<int>(10.0f * fps); ++f) {
      const float t = static_cast<float>(f) * dt;
      const float phase = std::fmod(t * 300.0f, 640.0f);
      const float yaw = (phase < 320.0f ? phase - 160.0f : 480.0f - phase) * 0.5f * kDeg;
      const float pitch = 30.0f * kDeg * std::sin(4.0f * t);
      const GazeOutput o = sim.Step(dt, yaw, pitch);
      check.Check(o, dt);
      EXPECT_TRUE(std::isfinite(o.gaze_yaw) && std::isfinite(o.gaze_pitch));
    }
    EXPECT_EQ(check.violations, 0);
  }
}

// The same scenario at 30 and 144 fps, compared at shared instants (every 1/6 s).
std::vector<GazeOutput> RunScenario(float fps) {
  Sim sim;
  const float dt = 1.0f / fps;
  const int per_sample = static_cast<int>(std::lround(fps / 6.0f));
  std::vector<GazeOutput> samples;
  for (int f = 0; f < static_cast<int>(4.0f * fps); ++f) {
    const float t = static_cast<float>(f) * dt;
    float yaw = 50.0f * kDeg, pitch = 0.0f;
    if (t >= 1.0f) yaw = -20.0f * kDeg, pitch = 15.0f * kDeg;
    if (t >= 2.0f) yaw = -25.0f * kDeg, pitch = 12.0f * kDeg;
    if (t >= 3.0f) yaw = 5.0f * kDeg, pitch = -35.0f * kDeg;
    const GazeOutput o = sim.Step(dt, yaw, pitch, t < 3.0f);
    if ((f + 1) % per_sample == 0) samples.push_back(o);
  }
  return samples;
}

TEST(Gaze, FrameRateIndependent) {
  const std::vector<GazeOutput> a = RunScenario(30.0f);
  const std::vector<GazeOutput> b = RunScenario(144.0f);
  ASSERT_EQ(a.size(), b.size());
  float worst = 0.0f;
  for (size_t i = 0; i < a.size(); ++i) {
    const float d[6] = {a[i].eye_yaw - b[i].eye_yaw,   a[i].eye_pitch - b[i].eye_pitch,
                        a[i].head_yaw - b[i].head_yaw, a[i].head_pitch - b[i].head_pitch,
                        a[i].neck_yaw - b[i].neck_yaw, a[i].neck_pitch - b[i].neck_pitch};
    for (float x : d) worst = std::max(worst, std::fabs(x));
  }
  EXPECT_LT(worst * kToDeg, 1.0f);
}

TEST(Gaze, NonFiniteDesiredHoldsPreviousGaze) {
  Sim sim;
  for (int f = 0; f < 60; ++f) sim.Step(1.0f / 60.0f, 8.0f * kDeg, 4.0f * kDeg);
  const GazeOutput o = sim.Step(1.0f / 60.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f);
  EXPECT_NEAR(o.gaze_yaw * kToDeg, 8.0f, 1e-3f);
  EXPECT_NEAR(o.gaze_pitch * kToDeg, 4.0f, 1e-3f);
}

}  // namespace
}  // namespace enliven::animation
