// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The breathing job's contract (invalid inputs are refused and touch nothing) and its
// behaviour measured from the output pose over long seeded runs, against the figures of
// shared/HUMAN_DATA.md section 4 that breathing.h claims to follow.
#include "enliven/animation/breathing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace enliven::animation {
namespace {

// One character (or a few) and its job.
struct Sim {
  BreathingParams params;
  std::vector<BreathingDrives> drives;
  std::vector<BreathingState> states;
  std::vector<BreathingOutput> out;
  explicit Sim(size_t n = 1, uint64_t seed = 1) : drives(n), out(n) {
    for (uint64_t i = 0; i < n; ++i) states.push_back(MakeBreathingState(seed + i, params));
  }
  BreathingJob Job(float dt) {
    BreathingJob job;
    job.dt = dt;
    job.params = &params;
    job.drives = drives;
    job.states = states;
    job.outputs = out;
    return job;
  }
};

// Breaths seen in the breastbone's forward scale: one starts at each upward crossing of a
// level just above rest (every breath, even the shallowest, crosses it once).
struct BreathTracker {
  float level = 1.005f;
  double prev_t = 0.0;
  float prev = 1.0f;
  bool started = false;
  float peak = 1.0f;
  std::vector<double> onsets;  // Seconds, interpolated between frames.
  std::vector<float> peaks;    // Peak scale of each completed breath.

  void Add(double t, float z) {
    if (started && prev < level && z >= level) {
      const double f = (level - prev) / double{z - prev};
      if (!onsets.empty()) peaks.push_back(peak);
      onsets.push_back(prev_t + f * (t - prev_t));
      peak = z;
    }
    peak = std::max(peak, z);
    prev = z;
    prev_t = t;
    started = true;
  }
  // Breaths per minute between the first and the last onset.
  double RatePerMin() const {
    if (onsets.size() < 2) return 0.0;
    return 60.0 * static_cast<double>(onsets.size() - 1) / (onsets.back() - onsets.front());
  }
};

float Median(std::vector<float> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

TEST(BreathingJob, OutOfRangeDrivesAreClamped) {
  Sim sim(4);
  sim.drives[0].rate_per_min = std::numeric_limits<float>::infinity();
  sim.drives[1].rate_per_min = -5.0f;
  sim.drives[2].rate_per_min = std::numeric_limits<float>::quiet_NaN();
  sim.drives[2].depth = std::numeric_limits<float>::quiet_NaN();
  sim.drives[3].depth = 100.0f;
  for (int f = 0; f < 60 * 120; ++f) {
    ASSERT_TRUE(sim.Job(1.0f / 60.0f).Run());
    for (const BreathingOutput& o : sim.out) {
      ASSERT_TRUE(std::isfinite(o.breastbone_scale[2]));
      ASSERT_GE(o.phase, 0.0f);
      ASSERT_LT(o.phase, 1.0f);
      ASSERT_GE(o.rate_per_min, 4.0f * 0.5f);  // limit over the largest period jitter
      ASSERT_LE(o.rate_per_min, 40.0f * 2.0f);
      // Depth limit 3, times the deepest sigh (2.5), times the z gain.
      ASSERT_LE(o.breastbone_scale[2], 1.0f + 3.0f * 2.5f * 0.04f + 1e-5f);
    }
  }
}

TEST(BreathingWaveform, InhalesFasterThanItExhalesAndIsSmooth) {
  const float ti = 0.37f;
  EXPECT_FLOAT_EQ(BreathingWaveform(0.0f, ti), 0.0f);
  EXPECT_FLOAT_EQ(BreathingWaveform(ti, ti), 1.0f);
  EXPECT_NEAR(BreathingWaveform(0.9999f, ti), 0.0f, 1e-6f);
  // Monotonic up to the peak, down after it.
  for (float u = 0.001f; u < 1.0f; u += 0.001f) {
    const float a = BreathingWaveform(u - 0.001f, ti), b = BreathingWaveform(u, ti);
    if (u <= ti) {
      EXPECT_GE(b, a) << u;
    }
    if (u > ti + 0.001f) {
      EXPECT_LE(b, a) << u;
    }
  }
  // C1: the one-sided slopes vanish at the peak and at the wrap. A one-sided difference
  // over h is O(h) there (0.018 at h = 1e-3 on the inhale side) against a mid-inhale
  // slope of pi / (2 ti) = 4.2, so 0.03 separates a smooth join from a kink.
  const float h = 1e-3f;
  const float left = (BreathingWaveform(ti, ti) - BreathingWaveform(ti - h, ti)) / h;
  const float right = (BreathingWaveform(ti + h, ti) - BreathingWaveform(ti, ti)) / h;
  EXPECT_NEAR(left, 0.0f, 0.03f);
  EXPECT_NEAR(right, 0.0f, 0.03f);
  EXPECT_NEAR(BreathingWaveform(h, ti) / h, 0.0f, 0.03f);
  EXPECT_NEAR(BreathingWaveform(1.0f - h, ti) / h, 0.0f, 0.03f);
  EXPECT_GT((BreathingWaveform(ti / 2 + h, ti) - BreathingWaveform(ti / 2, ti)) / h, 4.0f);
  // Not a sine: at the quarter cycle a sine would be at its peak.
  EXPECT_LT(BreathingWaveform(0.25f, ti), 0.8f);
}

// Rate from the pose, at the rates and frame rates a game uses.
TEST(BreathingJob, RateMatchesTheDriveAtAnyFrameRate) {
  for (float fps : {30.0f, 60.0f, 144.0f}) {
    for (float rate : {12.0f, 16.0f, 20.0f}) {
      Sim sim(1, 7);
      sim.drives[0].rate_per_min = rate;
      BreathTracker tracker;
      const float dt = 1.0f / fps;
      const auto frames = static_cast<int>(30.0f * 60.0f * fps);  // 30 minutes
      for (int f = 0; f < frames; ++f) {
        ASSERT_TRUE(sim.Job(dt).Run());
        tracker.Add(f * double{dt}, sim.out[0].breastbone_scale[2]);
      }
      EXPECT_NEAR(tracker.RatePerMin(), rate, 0.5) << "fps " << fps << " rate " << rate;
    }
  }
}

// Inhale time vs exhale time, measured as frames where the chest rises vs falls.
TEST(BreathingJob, InspirationToExpirationRatioIsHuman) {
  Sim sim(1, 11);
  int rising = 0, falling = 0;
  float prev = 1.0f;
  for (int f = 0; f < 60 * 60 * 20; ++f) {  // 20 minutes at 60 fps
    ASSERT_TRUE(sim.Job(1.0f / 60.0f).Run());
    const float z = sim.out[0].breastbone_scale[2];
    if (f > 0 && z > prev) ++rising;
    if (f > 0 && z < prev) ++falling;
    prev = z;
  }
  const double ie = double{static_cast<float>(falling)} / rising;
  // Front Physiol 2019: I:E 1:1.65 (TI/TT 0.37).
  EXPECT_GE(ie, 1.4);
  EXPECT_LE(ie, 2.0);
}

// A new rate mid-breath changes the speed of the chest, never its position.
TEST(BreathingJob, RateChangeMidBreathIsContinuous) {
  const float dt = 1.0f / 60.0f;
  // The largest normal per-frame change at the faster rate, over many breaths.
  float normal_max_step = 0.0f;
  {
    Sim sim(1, 3);
    sim.drives[0].rate_per_min = 24.0f;
    float prev = 0.0f;
    for (int f = 0; f < 60 * 60 * 10; ++f) {
      ASSERT_TRUE(sim.Job(dt).Run());
      const float z = sim.out[0].breastbone_scale[2];
      if (f > 0) normal_max_step = std::max(normal_max_step, std::fabs(z - prev));
      prev = z;
    }
  }
  for (float to : {24.0f, 6.0f}) {
    Sim sim(1, 3);
    sim.drives[0].rate_per_min = 12.0f;
    float prev = 0.0f;
    int switches = 0, last_switch = -1000;
    float max_jump = 0.0f;
    for (int f = 0; f < 60 * 180; ++f) {
      // Switch in mid-inhale or mid-exhale, back and forth, at most once per 2 s.
      const float phase = sim.out[0].phase;
      const bool mid = (phase > 0.15f && phase < 0.2f) || (phase > 0.6f && phase < 0.65f);
      const bool do_switch = f > 0 && mid && switches < 8 && f - last_switch > 120;
      if (do_switch) {
        sim.drives[0].rate_per_min = sim.drives[0].rate_per_min == 12.0f ? to : 12.0f;
        ++switches;
        last_switch = f;
      }
      ASSERT_TRUE(sim.Job(dt).Run());
      const float z = sim.out[0].breastbone_scale[2];
      if (do_switch) {
        max_jump = std::max(max_jump, std::fabs(z - prev));
        EXPECT_LT(std::fabs(sim.out[0].phase - phase), 0.02f);
      }
      prev = z;
    }
    EXPECT_EQ(switches, 8);
    EXPECT_LE(max_jump, normal_max_step) << "to " << to;
  }
}

// A day of play at 60 fps (5.2M steps on one character): no drift of rate or amplitude.
TEST(BreathingJob, DayLongRunKeepsRateAndAmplitude) {
  Sim sim(1, 42);
  const float rate = 13.2f;
  sim.drives[0].rate_per_min = rate;
  const float dt = 1.0f / 60.0f;
  const int frames_per_hour = 60 * 60 * 60;
  BreathTracker first, last;
  for (int f = 0; f < 24 * frames_per_hour; ++f) {
    ASSERT_TRUE(sim.Job(dt).Run());
    const float z = sim.out[0].breastbone_scale[2];
    if (f < frames_per_hour) first.Add(f * double{dt}, z);
    if (f >= 23 * frames_per_hour) last.Add(f * double{dt}, z);
  }
  const double expected = rate * 60.0;
  EXPECT_NEAR(static_cast<double>(first.onsets.size()), expected, 0.5 * 60.0);
  EXPECT_NEAR(static_cast<double>(last.onsets.size()), expected, 0.5 * 60.0);
  EXPECT_NEAR(last.RatePerMin(), rate, 0.5);
  // The median breath (sighs do not move it) is as deep in hour 24 as in hour 1.
  const float first_amp = Median(first.peaks) - 1.0f;
  const float last_amp = Median(last.peaks) - 1.0f;
  EXPECT_NEAR(last_amp / first_amp, 1.0f, 0.03f);
  EXPECT_NEAR(first_amp, 0.04f, 0.004f);
}

// Sighs: breaths of about twice the median depth, 9-10 per hour at rest, at any rate.
TEST(BreathingJob, SighsPerHourMatchTheRestingRate) {
  for (float rate : {13.2f, 20.0f}) {
    Sim sim(1, 5);
    sim.drives[0].rate_per_min = rate;
    BreathTracker tracker;
    const float dt = 1.0f / 20.0f;
    const double hours = 10.0;
    const auto frames = static_cast<int>(hours * 3600.0 * 20.0);
    for (int f = 0; f < frames; ++f) {
      ASSERT_TRUE(sim.Job(dt).Run());
      tracker.Add(f * double{dt}, sim.out[0].breastbone_scale[2]);
    }
    const float median = Median(tracker.peaks) - 1.0f;
    int sighs = 0;
    for (float p : tracker.peaks) sighs += (p - 1.0f) > 1.8f * median ? 1 : 0;
    const double per_hour = sighs / hours;
    // Expected 9.5/h; 95 sighs in 10 h have a Poisson sd of ~1 per hour.
    EXPECT_GE(per_hour, 7.0) << rate;
    EXPECT_LE(per_hour, 12.0) << rate;
    EXPECT_EQ(static_cast<int>(sim.states[0].sigh_count), sighs) << rate;
  }
}

// Breath-to-breath timing varies like a person's (period CV 0.10, Front Physiol 2019).
TEST(BreathingJob, BreathToBreathPeriodVariesByAboutTenPercent) {
  Sim sim(1, 9);
  BreathTracker tracker;
  const float dt = 1.0f / 60.0f;
  for (int f = 0; f < 60 * 60 * 60; ++f) {
    ASSERT_TRUE(sim.Job(dt).Run());
    tracker.Add(f * double{dt}, sim.out[0].breastbone_scale[2]);
  }
  std::vector<double> periods;
  for (size_t k = 1; k < tracker.onsets.size(); ++k) {
    periods.push_back(tracker.onsets[k] - tracker.onsets[k - 1]);
  }
  double mean = 0.0, var = 0.0;
  for (double p : periods) mean += p;
  mean /= static_cast<double>(periods.size());
  for (double p : periods) var += (p - mean) * (p - mean);
  var /= static_cast<double>(periods.size() - 1);
  const double cv = std::sqrt(var) / mean;
  EXPECT_GE(cv, 0.07);
  EXPECT_LE(cv, 0.14);
  // Depth varies too: peaks are not all alike.
  const auto [lo, hi] = std::minmax_element(tracker.peaks.begin(), tracker.peaks.end());
  EXPECT_GT(*hi - *lo, 0.01f);
}

// Modest amplitudes and the right signs: the chest extends and the shoulders rise.
TEST(BreathingJob, AmplitudesAreModestAndDepthScalesThem) {
  for (float depth : {0.0f, 1.0f, 2.0f}) {
    Sim sim(1, 13);
    sim.params.sighs_per_hour = 0.0f;
    sim.drives[0].depth = depth;
    float max_z = 1.0f, max_x = 1.0f, min_pitch = 0.0f, max_lift = 0.0f, min_z = 2.0f;
    std::vector<float> peaks;
    BreathTracker tracker;
    for (int f = 0; f < 60 * 60 * 10; ++f) {
      ASSERT_TRUE(sim.Job(1.0f / 60.0f).Run());
      const BreathingOutput& o = sim.out[0];
      tracker.Add(f / 60.0, o.breastbone_scale[2]);
      max_z = std::max(max_z, o.breastbone_scale[2]);
      min_z = std::min(min_z, o.breastbone_scale[2]);
      max_x = std::max(max_x, o.breastbone_scale[0]);
      min_pitch = std::min(min_pitch, o.chest_pitch_rad);
      max_lift = std::max(max_lift, o.shoulder_lift_m);
      ASSERT_LE(o.chest_pitch_rad, 0.0f);  // extension only
      ASSERT_GE(o.shoulder_lift_m, 0.0f);
    }
    EXPECT_GE(min_z, 1.0f);  // never smaller than at rest
    if (depth == 0.0f) {
      EXPECT_EQ(max_z, 1.0f);
      EXPECT_EQ(max_lift, 0.0f);
      continue;
    }
    const float median = Median(tracker.peaks) - 1.0f;
    EXPECT_NEAR(median, 0.04f * depth, 0.005f * depth);
    // Jittered breaths stay within the per-breath clamp (1.6x mean depth).
    EXPECT_LE(max_z - 1.0f, 0.04f * 1.6f * depth + 1e-5f);
    EXPECT_LE(max_x - 1.0f, 0.01f * 1.6f * depth + 1e-5f);
    EXPECT_GT(-min_pitch, 0.5f * 0.01745f * depth);  // about 1 degree
    EXPECT_LT(-min_pitch, 1.6f * 0.01746f * depth + 1e-6f);
    EXPECT_GT(max_lift, 0.002f * depth);  // about 3 mm
    EXPECT_LT(max_lift, 0.003f * 1.6f * depth + 1e-6f);
  }
}

TEST(BreathingJob, SameSeedSameBitsAndSeedsDiffer) {
  Sim a(3, 100), b(3, 100);
  float max_diff = 0.0f;
  for (int f = 0; f < 60 * 60; ++f) {
    ASSERT_TRUE(a.Job(1.0f / 60.0f).Run());
    ASSERT_TRUE(b.Job(1.0f / 60.0f).Run());
    ASSERT_EQ(std::memcmp(a.out.data(), b.out.data(), sizeof(BreathingOutput) * a.out.size()), 0);
    max_diff =
        std::max(max_diff, std::fabs(a.out[0].breastbone_scale[2] - a.out[1].breastbone_scale[2]));
  }
  // Characters created together do not breathe in step.
  EXPECT_GT(max_diff, 0.01f);
}

TEST(BreathingJob, LongFrameAdvancesByTheMaxStepOnly) {
  Sim a(1, 8), b(1, 8);
  ASSERT_TRUE(a.Job(5.0f).Run());
  ASSERT_TRUE(b.Job(kBreathingMaxStep).Run());
  EXPECT_EQ(a.out[0].phase, b.out[0].phase);
}

// The job computes a run's pose on lanes across characters; each output must be the
// scalar pose of its own state (BreathingWaveform and breathing.h's formulas), bit for bit,
// whatever its place in the run: crowds of 1 to 70 (past one 64-character run), with
// every kind of drive, including ones the job must clamp or replace.
TEST(BreathingJob, ACrowdGivesEachCharacterItsOwnPoseBitForBit) {
  const float drives[][2] = {
      {13.2f, 1.0f},         {40.0f, 3.0f},
      {4.0f, 0.0f},          {1e9f, -1.0f},
      {-5.0f, 2.5f},         {20.0f, 0.4f},
      {std::nanf(""), 1.0f}, {15.0f, std::numeric_limits<float>::infinity()}};
  for (size_t n : {1u, 3u, 4u, 5u, 13u, 64u, 70u}) {
    Sim sim(n, 40 + n);
    for (size_t i = 0; i < n; ++i) {
      sim.drives[i].rate_per_min = drives[i % 8][0];
      sim.drives[i].depth = drives[(i / 8 + i) % 8][1];
    }
    for (int f = 0; f < 400; ++f) {
      ASSERT_TRUE(sim.Job(f % 7 == 0 ? 0.05f : 1.0f / 60.0f).Run());
      for (size_t i = 0; i < n; ++i) {
        const BreathingState& s = sim.states[i];
        const BreathingOutput& o = sim.out[i];
        const float phase = std::min(static_cast<float>(s.phase), 0.99999994f);
        const float lung = BreathingWaveform(phase, sim.params.inspiratory_fraction);
        const float a = s.depth * s.depth_scale * lung;
        BreathingOutput want;
        for (int k = 0; k < 3; ++k)
          want.breastbone_scale[k] = 1.0f + sim.params.breastbone_scale_gain[k] * a;
        want.chest_pitch_rad = -sim.params.chest_extension_rad * a;
        want.shoulder_lift_m = sim.params.shoulder_lift_m * a;
        want.phase = phase;
        want.rate_per_min = s.rate_per_min;
        want.lung = lung;
        ASSERT_EQ(std::memcmp(&o, &want, sizeof(o)), 0)
            << "crowd of " << n << ", character " << i << ", frame " << f << ": lung " << o.lung
            << " vs " << want.lung << ", phase " << o.phase << " vs " << want.phase;
      }
    }
  }
}

}  // namespace
}  // namespace enliven::animation
