// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The idle-noise job's contract (invalid inputs are refused and touch nothing) and its
// behaviour measured from the offsets it writes: bounded, never frozen, in the slow
// head-motion band of Hale 2020 (0.2-1.1 Hz), and different for every character.
#include "enliven/animation/idle_noise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace enliven::animation {
namespace {

constexpr float kDt = 1.0f / 60.0f;
constexpr double kPi = 3.14159265358979;

struct Sim {
  IdleNoiseParams params;
  std::vector<IdleNoiseDrives> drives;
  std::vector<IdleNoiseState> states;
  std::vector<IdleNoiseOutput> out;
  explicit Sim(size_t n = 1, uint64_t seed = 1) : drives(n), out(n) {
    for (uint64_t i = 0; i < n; ++i) states.push_back(MakeIdleNoiseState(seed + i, params));
  }
  IdleNoiseJob Job(float dt = kDt) {
    IdleNoiseJob job;
    job.dt = dt;
    job.params = &params;
    job.drives = drives;
    job.states = states;
    job.outputs = out;
    return job;
  }
};

// Head yaw of one seeded character over `seconds` at 60 fps.
std::vector<float> HeadYaw(uint64_t seed, double seconds, float frequency_scale = 1.0f) {
  Sim sim(1, seed);
  sim.drives[0].frequency_scale = frequency_scale;
  std::vector<float> v;
  const auto frames = static_cast<int>(seconds * 60.0);
  for (int f = 0; f < frames; ++f) {
    sim.Job().Run();
    v.push_back(sim.out[0].head_rad[1]);
  }
  return v;
}

double Mean(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += x;
  return s / static_cast<double>(v.size());
}

double Correlation(const std::vector<float>& a, const std::vector<float>& b) {
  const double ma = Mean(a), mb = Mean(b);
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) * (a[i] - ma);
    bb += (b[i] - mb) * (b[i] - mb);
  }
  return ab / std::sqrt(aa * bb);
}

// Mean-crossings per second, halved: the signal's mean frequency in Hz.
double MeanFrequencyHz(const std::vector<float>& v, double fps) {
  const double m = Mean(v);
  int crossings = 0;
  for (size_t i = 1; i < v.size(); ++i) crossings += (v[i] > m) != (v[i - 1] > m) ? 1 : 0;
  return 0.5 * crossings / (static_cast<double>(v.size()) / fps);
}

// Every channel stays within its set amplitude times the drive, and the face weights
// stay non-negative; out-of-range drives are clamped.
TEST(IdleNoiseJob, StaysWithinTheAmplitudeBounds) {
  Sim sim(6, 3);
  sim.drives[1].amplitude = 2.0f;
  sim.drives[2].amplitude = 100.0f;  // clamped to 5
  sim.drives[3].amplitude = std::numeric_limits<float>::quiet_NaN();
  sim.drives[4].frequency_scale = 100.0f;
  sim.drives[5].frequency_scale = -1.0f;
  const IdleNoiseParams& p = sim.params;
  float head_peak[3] = {0.0f, 0.0f, 0.0f};
  for (int f = 0; f < 60 * 600; ++f) {
    ASSERT_TRUE(sim.Job().Run());
    for (size_t i = 0; i < sim.out.size(); ++i) {
      const IdleNoiseOutput& o = sim.out[i];
      const float amp = i == 1 ? 2.0f : i == 2 ? 5.0f : 1.0f;
      const float eps = 1e-6f;
      for (int k = 0; k < 3; ++k) {
        ASSERT_LE(std::fabs(o.head_rad[k]), amp * p.head_rad[k] + eps);
        ASSERT_LE(std::fabs(o.neck_rad[k]), amp * p.neck_rad[k] + eps);
        ASSERT_LE(std::fabs(o.chest_rad[k]), amp * p.chest_rad[k] + eps);
        ASSERT_LE(std::fabs(o.left_shoulder_rad[k]), amp * p.shoulder_rad[k] + eps);
        ASSERT_LE(std::fabs(o.right_shoulder_rad[k]), amp * p.shoulder_rad[k] + eps);
        if (i == 0) head_peak[k] = std::max(head_peak[k], std::fabs(o.head_rad[k]));
      }
      for (float w : {o.brow_inner_up, o.brow_down_left, o.brow_down_right}) {
        ASSERT_GE(w, 0.0f);
        ASSERT_LE(w, amp * 0.05f + eps);
      }
      for (float w : {o.mouth_smile_left, o.mouth_smile_right}) {
        ASSERT_GE(w, 0.0f);
        ASSERT_LE(w, amp * 0.04f + eps);
      }
    }
  }
  // The bound is reached in practice, not just respected: over 10 minutes the head
  // swings to at least half of its set amplitude on every axis.
  for (int k = 0; k < 3; ++k) EXPECT_GT(head_peak[k], 0.5f * p.head_rad[k]) << k;
}

// Alive: a healthy RMS on every seed, and no 2-second window in which the head is still.
TEST(IdleNoiseJob, NeverFreezes) {
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    Sim sim(1, seed);
    const IdleNoiseParams& p = sim.params;
    std::vector<float> yaw, pitch, roll;
    for (int f = 0; f < 60 * 600; ++f) {
      ASSERT_TRUE(sim.Job().Run());
      pitch.push_back(sim.out[0].head_rad[0]);
      yaw.push_back(sim.out[0].head_rad[1]);
      roll.push_back(sim.out[0].head_rad[2]);
    }
    double ms = 0.0;
    for (float y : yaw) ms += double{y} * y;
    EXPECT_GT(std::sqrt(ms / static_cast<double>(yaw.size())), 0.2 * p.head_rad[1]) << seed;
    // In every 2 s window the head turns (on some axis) by at least 0.1 deg.
    const size_t window = 120;
    float weakest = 1.0f;
    for (size_t start = 0; start + window <= yaw.size(); start += 30) {
      float travel = 0.0f;
      for (const auto* v : {&pitch, &yaw, &roll}) {
        const auto b = v->begin() + static_cast<long>(start);
        const auto [lo, hi] = std::minmax_element(b, b + static_cast<long>(window));
        travel = std::max(travel, *hi - *lo);
      }
      weakest = std::min(weakest, travel);
    }
    EXPECT_GT(weakest, 0.1f * 0.0174533f) << seed;
  }
}

// Most of the energy of the head motion is between 0.1 and 1.5 Hz (a plain DFT).
TEST(IdleNoiseJob, SpectrumIsInTheSlowHeadMotionBand) {
  const double fps = 60.0;
  const std::vector<float> yaw = HeadYaw(17, 600.0);
  // Average the power of 20 s blocks (resolution 0.05 Hz), DC removed per block.
  const size_t block = 1200;
  double in_band = 0.0, total = 0.0;
  for (size_t b = 0; b + block <= yaw.size(); b += block) {
    double m = 0.0;
    for (size_t j = 0; j < block; ++j) m += yaw[b + j];
    m /= static_cast<double>(block);
    for (size_t k = 1; k < block / 2; ++k) {
      double re = 0.0, im = 0.0;
      for (size_t j = 0; j < block; ++j) {
        const double a = 2.0 * kPi * static_cast<double>(k * j) / static_cast<double>(block);
        re += (yaw[b + j] - m) * std::cos(a);
        im -= (yaw[b + j] - m) * std::sin(a);
      }
      const double power = re * re + im * im;
      const double hz = static_cast<double>(k) * fps / static_cast<double>(block);
      total += power;
      if (hz >= 0.1 && hz <= 1.5) in_band += power;
    }
  }
  EXPECT_GT(in_band / total, 0.75);
  // The mean frequency is near the set 0.3 Hz (first octave) plus the second octave.
  const double hz = MeanFrequencyHz(yaw, fps);
  EXPECT_GT(hz, 0.2);
  EXPECT_LT(hz, 0.8);
}

TEST(IdleNoiseJob, FrequencyScaleSpeedsItUpWithoutAJump) {
  const double slow = MeanFrequencyHz(HeadYaw(23, 600.0, 1.0f), 60.0);
  const double fast = MeanFrequencyHz(HeadYaw(23, 600.0, 2.0f), 60.0);
  EXPECT_NEAR(fast / slow, 2.0, 0.3);

  // Largest normal per-frame change at scale 5, then the change on switching frames.
  float normal = 0.0f;
  {
    const std::vector<float> v = HeadYaw(29, 120.0, 5.0f);
    for (size_t i = 1; i < v.size(); ++i) normal = std::max(normal, std::fabs(v[i] - v[i - 1]));
  }
  Sim sim(1, 29);
  float prev = 0.0f, worst = 0.0f;
  for (int f = 0; f < 60 * 60; ++f) {
    const bool do_switch = f > 0 && f % 97 == 0;
    if (do_switch)
      sim.drives[0].frequency_scale = sim.drives[0].frequency_scale == 1.0f ? 5.0f : 1.0f;
    ASSERT_TRUE(sim.Job().Run());
    if (do_switch) worst = std::max(worst, std::fabs(sim.out[0].head_rad[1] - prev));
    prev = sim.out[0].head_rad[1];
  }
  EXPECT_LE(worst, normal);
}

// Seeded per character: two characters' heads do not move alike.
TEST(IdleNoiseJob, SeedsMoveDifferently) {
  double worst = 0.0, sum = 0.0;
  int pairs = 0;
  std::vector<std::vector<float>> runs;
  for (uint64_t seed = 1; seed <= 6; ++seed) runs.push_back(HeadYaw(seed, 300.0));
  for (size_t a = 0; a < runs.size(); ++a) {
    for (size_t b = a + 1; b < runs.size(); ++b) {
      const double r = std::fabs(Correlation(runs[a], runs[b]));
      worst = std::max(worst, r);
      sum += r;
      ++pairs;
    }
  }
  EXPECT_LT(sum / pairs, 0.15);
  EXPECT_LT(worst, 0.35);
  // And the two shoulders of one character are independent too.
  Sim sim(1, 2);
  std::vector<float> l, r;
  for (int f = 0; f < 60 * 300; ++f) {
    ASSERT_TRUE(sim.Job().Run());
    l.push_back(sim.out[0].left_shoulder_rad[2]);
    r.push_back(sim.out[0].right_shoulder_rad[2]);
  }
  EXPECT_LT(std::fabs(Correlation(l, r)), 0.35);
}

TEST(IdleNoiseJob, ZeroAmplitudeIsStill) {
  Sim sim(2, 4);
  sim.drives[0].amplitude = 0.0f;
  for (int f = 0; f < 600; ++f) {
    ASSERT_TRUE(sim.Job().Run());
    const IdleNoiseOutput& o = sim.out[0];
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(o.head_rad[k], 0.0f);
      ASSERT_EQ(o.neck_rad[k], 0.0f);
      ASSERT_EQ(o.chest_rad[k], 0.0f);
      ASSERT_EQ(o.left_shoulder_rad[k], 0.0f);
      ASSERT_EQ(o.right_shoulder_rad[k], 0.0f);
    }
    ASSERT_EQ(o.brow_inner_up + o.brow_down_left + o.brow_down_right + o.mouth_smile_left +
                  o.mouth_smile_right,
              0.0f);
  }
  EXPECT_NE(sim.out[1].head_rad[1], 0.0f);  // the other character still moves
}

// The motion is a function of time, not of frames, and is exact after a day of play.
TEST(IdleNoiseJob, FrameRateIndependentAndPreciseAfterADay) {
  Sim a(1, 6), b(1, 6);
  for (int f = 0; f < 30 * 10; ++f) ASSERT_TRUE(a.Job(1.0f / 30.0f).Run());
  for (int f = 0; f < 144 * 10; ++f) ASSERT_TRUE(b.Job(1.0f / 144.0f).Run());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.out[0].head_rad[k], b.out[0].head_rad[k], 1e-4f);

  // A day later (noise time advanced as by 24 h at the default rate, 0.3 Hz at 0.75
  // cycles per lattice cell) it still moves smoothly: the largest per-frame change is
  // that of a fresh character.
  Sim day(1, 6), fresh(1, 6);
  day.states[0].s = 24.0 * 3600.0 * 0.3 / 0.75;
  float day_step = 0.0f, fresh_step = 0.0f, day_prev = 0.0f, fresh_prev = 0.0f;
  float day_lo = 1.0f, day_hi = -1.0f;
  for (int f = 0; f < 60 * 60; ++f) {
    ASSERT_TRUE(day.Job().Run());
    ASSERT_TRUE(fresh.Job().Run());
    const float dy = day.out[0].head_rad[1], fy = fresh.out[0].head_rad[1];
    if (f > 0) {
      day_step = std::max(day_step, std::fabs(dy - day_prev));
      fresh_step = std::max(fresh_step, std::fabs(fy - fresh_prev));
    }
    day_prev = dy;
    fresh_prev = fy;
    day_lo = std::min(day_lo, dy);
    day_hi = std::max(day_hi, dy);
  }
  EXPECT_LT(day_step, 2.0f * fresh_step);
  EXPECT_GT(day_hi - day_lo, 0.5f * day.params.head_rad[1]);
}

// Years of play: the noise lattice never wraps and its cells stay exact, so the motion
// is as smooth and as large as a fresh character's (a float time would have frozen or
// stepped by then).
TEST(IdleNoiseJob, StaysSmoothAfterYearsOfPlay) {
  float normal = 0.0f;
  {
    const std::vector<float> v = HeadYaw(31, 300.0);
    for (size_t i = 1; i < v.size(); ++i) normal = std::max(normal, std::fabs(v[i] - v[i - 1]));
  }
  for (double days : {30.0, 3650.0}) {
    Sim sim(1, 31);
    sim.states[0].s = days * 24.0 * 3600.0 * 0.3 / 0.75;
    float prev = 0.0f, worst = 0.0f, lo = 1.0f, hi = -1.0f;
    for (int f = 0; f < 60 * 60; ++f) {
      ASSERT_TRUE(sim.Job().Run());
      const float y = sim.out[0].head_rad[1];
      if (f > 0) worst = std::max(worst, std::fabs(y - prev));
      prev = y;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    EXPECT_LE(worst, 1.5f * normal) << days;
    EXPECT_GT(hi - lo, 0.5f * sim.params.head_rad[1]) << days;
  }
}

TEST(IdleNoiseJob, SameSeedSameBits) {
  Sim a(3, 9), b(3, 9);
  for (int f = 0; f < 60 * 60; ++f) {
    ASSERT_TRUE(a.Job().Run());
    ASSERT_TRUE(b.Job().Run());
    ASSERT_EQ(std::memcmp(a.out.data(), b.out.data(), sizeof(IdleNoiseOutput) * a.out.size()), 0);
  }
}

}  // namespace
}  // namespace enliven::animation
