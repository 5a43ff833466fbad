// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The grip job's contract (invalid inputs are refused and touch nothing) and its
// behaviour measured from the finger curls it writes, over long seeded runs.
#include "enliven/animation/grip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace enliven::animation {
namespace {

constexpr float kDt = 1.0f / 60.0f;
constexpr float kDeg = 0.0174533f;

struct Sim {
  GripParams params;
  std::vector<GripDrives> drives;
  std::vector<GripState> states;
  std::vector<GripOutput> out;
  explicit Sim(size_t n = 1, uint64_t seed = 1) : drives(n), out(n) {
    for (uint64_t i = 0; i < n; ++i) states.push_back(MakeGripState(seed + i, params));
  }
  GripJob Job(float dt = kDt) {
    GripJob job;
    job.dt = dt;
    job.params = &params;
    job.drives = drives;
    job.states = states;
    job.outputs = out;
    return job;
  }
  void SetTension(float t, size_t i = 0) { drives[i].tension[0] = drives[i].tension[1] = t; }
};

struct Stats {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  void Add(double x) {
    sum += x;
    sum2 += x * x;
    ++n;
  }
  double Mean() const { return sum / n; }
  double Sd() const { return std::sqrt(std::max(sum2 / n - Mean() * Mean(), 0.0)); }
};

double Correlation(const std::vector<float>& a, const std::vector<float>& b) {
  Stats sa, sb;
  double ab = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    sa.Add(a[i]);
    sb.Add(b[i]);
    ab += double{a[i]} * b[i];
  }
  const double cov = ab / static_cast<double>(a.size()) - sa.Mean() * sb.Mean();
  return cov / (sa.Sd() * sb.Sd());
}

TEST(GripJob, CurlIsMonotonicInTension) {
  for (float hold : {0.0f, 1.0f}) {
    std::vector<Sim> sims;
    const int levels = 11;
    for (int k = 0; k < levels; ++k) {
      sims.emplace_back(1, 77);
      sims.back().SetTension(static_cast<float>(k) / (levels - 1));
      sims.back().drives[0].hold[0] = sims.back().drives[0].hold[1] = hold;
      sims.back().drives[0].hold_tension[0] = 0.4f;
      sims.back().drives[0].hold_tension[1] = 0.7f;
    }
    for (int f = 0; f < 60 * 120; ++f) {
      for (Sim& s : sims) ASSERT_TRUE(s.Job().Run());
      for (int k = 1; k < levels; ++k) {
        const GripOutput& lo = sims[static_cast<size_t>(k - 1)].out[0];
        const GripOutput& hi = sims[static_cast<size_t>(k)].out[0];
        for (int h = 0; h < 2; ++h) {
          ASSERT_GE(hi.effective_tension[h], lo.effective_tension[h]);
          for (int fi = 0; fi < 5; ++fi) {
            for (int j = 0; j < 3; ++j) {
              ASSERT_GE(hi.curl_rad[h][fi][j], lo.curl_rad[h][fi][j])
                  << "hold " << hold << " level " << k << " frame " << f;
            }
          }
        }
      }
    }
  }
}

TEST(GripJob, FistIsTighterThanARelaxedHand) {
  Sim relaxed(1, 5), fist(1, 5);
  relaxed.SetTension(0.0f);
  fist.SetTension(1.0f);
  Stats r_pip, f_pip, r_mcp, f_mcp;
  for (int f = 0; f < 60 * 120; ++f) {
    ASSERT_TRUE(relaxed.Job().Run());
    ASSERT_TRUE(fist.Job().Run());
    for (int h = 0; h < 2; ++h) {
      for (int fi = 1; fi < 5; ++fi) {
        ASSERT_GT(fist.out[0].curl_rad[h][fi][1], relaxed.out[0].curl_rad[h][fi][1] + 45 * kDeg);
      }
      r_pip.Add(relaxed.out[0].curl_rad[h][2][1]);
      f_pip.Add(fist.out[0].curl_rad[h][2][1]);
      r_mcp.Add(relaxed.out[0].curl_rad[h][2][0]);
      f_mcp.Add(fist.out[0].curl_rad[h][2][0]);
    }
  }
  // A relaxed hand is slightly curled (12-15 deg plus a little fidget), a fist nearly
  // at the set maxima (95 deg PIP, 80 deg MCP).
  EXPECT_GT(r_pip.Mean(), 14.0 * kDeg);
  EXPECT_LT(r_pip.Mean(), 25.0 * kDeg);
  EXPECT_GT(f_pip.Mean(), 85.0 * kDeg);
  EXPECT_GT(f_mcp.Mean(), 72.0 * kDeg);
  EXPECT_LT(r_mcp.Mean(), 20.0 * kDeg);
}

// Holding an object: the grip stays on the hold pose whatever the tension does.
TEST(GripJob, HoldKeepsTheCurlNearTheHoldPose) {
  const float pose = 0.6f;
  for (float tension : {0.0f, 0.5f, 1.0f}) {
    Sim sim(1, 31);
    sim.SetTension(tension);
    sim.drives[0].hold[0] = sim.drives[0].hold[1] = 1.0f;
    sim.drives[0].hold_tension[0] = sim.drives[0].hold_tension[1] = pose;
    const GripParams& p = sim.params;
    float lo = 1.0f, hi = 0.0f;
    for (int f = 0; f < 60 * 300; ++f) {
      ASSERT_TRUE(sim.Job().Run());
      if (f < 60) continue;  // the drives are followed over ~0.1 s
      for (int h = 0; h < 2; ++h) {
        const float e = sim.out[0].effective_tension[h];
        lo = std::min(lo, e);
        hi = std::max(hi, e);
        // Middle finger (no bias): within a few degrees of the hold pose.
        const float pose_pip =
            p.finger_base_rad[1] + (p.finger_max_rad[1] - p.finger_base_rad[1]) * pose;
        ASSERT_NEAR(sim.out[0].curl_rad[h][2][1], pose_pip, 8.0f * kDeg) << tension;
      }
    }
    // Never opens more than the margin below the pose; squeezes only a little above it.
    EXPECT_GE(lo, pose - p.hold_open_margin - 1e-6f) << tension;
    EXPECT_LE(hi, pose + p.hold_influence * (1.0f + 0.2f - pose) + 1e-6f) << tension;
    if (tension == 1.0f) {
      EXPECT_GT(lo, pose);  // a tense hand grips harder
    }
  }
}

TEST(GripJob, ToggledHoldBlendsWithoutAPop) {
  Sim sim(1, 4);
  sim.SetTension(0.1f);
  sim.drives[0].hold_tension[0] = sim.drives[0].hold_tension[1] = 0.9f;
  float prev = 0.0f, max_step = 0.0f;
  for (int f = 0; f < 60 * 20; ++f) {
    const float hold = (f / 120) % 2 == 1 ? 1.0f : 0.0f;  // toggles every 2 s
    sim.drives[0].hold[0] = sim.drives[0].hold[1] = hold;
    ASSERT_TRUE(sim.Job().Run());
    const float c = sim.out[0].curl_rad[0][2][1];
    if (f > 0) max_step = std::max(max_step, std::fabs(c - prev));
    prev = c;
  }
  // A 60 deg change spread over ~0.3 s: well under 10 deg in any 16 ms frame.
  EXPECT_LT(max_step, 10.0f * kDeg);
}

// Waiting people clench and release: slowly, more when tense, each hand on its own.
TEST(GripJob, FidgetIsSlowPerHandAndGrowsWithTension) {
  Sim calm(1, 12), tense(1, 12);
  calm.SetTension(0.0f);
  tense.SetTension(0.6f);
  std::vector<float> left, right;
  Stats calm_e, tense_e;
  double max_rate = 0.0;
  float prev = 0.0f;
  const int frames = 60 * 600;
  for (int f = 0; f < frames; ++f) {
    ASSERT_TRUE(calm.Job().Run());
    ASSERT_TRUE(tense.Job().Run());
    const float e = tense.out[0].effective_tension[0];
    left.push_back(e);
    right.push_back(tense.out[0].effective_tension[1]);
    tense_e.Add(e);
    calm_e.Add(calm.out[0].effective_tension[0]);
    if (f > 0) max_rate = std::max(max_rate, double{std::fabs(e - prev)} / kDt);
    prev = e;
  }
  // It moves: the tense hand wanders by several hundredths of tension.
  EXPECT_GT(tense_e.Sd(), 0.02);
  const auto [lo, hi] = std::minmax_element(left.begin(), left.end());
  EXPECT_GT(*hi - *lo, 0.1f);
  EXPECT_LT(*hi - *lo, 0.4f);
  // Slowly: never faster than 0.5 tension per second, and the demeaned signal crosses
  // its mean less than once per second (no tremor).
  EXPECT_LT(max_rate, 0.5);
  int crossings = 0;
  const auto mean = static_cast<float>(tense_e.Mean());
  for (size_t i = 1; i < left.size(); ++i) {
    crossings += (left[i] > mean) != (left[i - 1] > mean) ? 1 : 0;
  }
  EXPECT_LT(crossings / 600.0, 1.0);
  EXPECT_GT(crossings, 10);
  // The relaxed hand moves less (and is mostly at rest near the base curl).
  EXPECT_LT(calm_e.Sd(), 0.6 * tense_e.Sd());
  // Two hands, two minds.
  EXPECT_LT(std::fabs(Correlation(left, right)), 0.5);
}

// The fingers do not curl in lockstep: a radial-to-ulnar cascade plus their own wander.
TEST(GripJob, FingersDoNotMoveInLockstep) {
  Sim sim(1, 19);
  sim.SetTension(0.5f);
  Stats index, little, index_minus_middle;
  for (int f = 0; f < 60 * 300; ++f) {
    ASSERT_TRUE(sim.Job().Run());
    const auto& c = sim.out[0].curl_rad[1];
    index.Add(c[1][1]);
    little.Add(c[4][1]);
    index_minus_middle.Add(double{c[1][1]} - c[2][1]);
  }
  EXPECT_GT(little.Mean(), index.Mean() + 4.0 * kDeg);
  EXPECT_LT(index_minus_middle.Mean(), 0.0);
  EXPECT_GT(index_minus_middle.Sd(), 0.5 * kDeg);
}

// Years of play: the noise lattice never wraps and its cells stay exact, so the hand
// fidgets as smoothly and as much as at the start.
TEST(GripJob, StaysSmoothAfterYearsOfPlay) {
  auto run = [](double start_t, float* range) -> float {
    Sim sim(1, 8);
    sim.SetTension(0.8f);
    sim.states[0].t = start_t;
    float prev = 0.0f, worst = 0.0f, lo = 1.0f, hi = 0.0f;
    for (int f = 0; f < 60 * 60; ++f) {
      EXPECT_TRUE(sim.Job().Run());
      const float e = sim.out[0].effective_tension[0];
      if (f > 0) worst = std::max(worst, std::fabs(e - prev));
      prev = e;
      if (f >= 60) lo = std::min(lo, e), hi = std::max(hi, e);  // after the drives settle
    }
    *range = hi - lo;
    return worst;
  };
  float fresh_range = 0.0f, range = 0.0f;
  const float normal = run(0.0, &fresh_range);
  for (double days : {30.0, 3650.0}) {
    EXPECT_LE(run(days * 24.0 * 3600.0, &range), 1.5f * normal) << days;
    EXPECT_GT(range, 0.5f * fresh_range) << days;
  }
}

TEST(GripJob, SameSeedSameBitsAndCharactersDiffer) {
  Sim a(2, 50), b(2, 50);
  for (Sim* s : {&a, &b}) s->SetTension(0.5f, 0), s->SetTension(0.5f, 1);
  std::vector<float> c0, c1;
  for (int f = 0; f < 60 * 120; ++f) {
    ASSERT_TRUE(a.Job().Run());
    ASSERT_TRUE(b.Job().Run());
    ASSERT_EQ(std::memcmp(a.out.data(), b.out.data(), sizeof(GripOutput) * a.out.size()), 0);
    c0.push_back(a.out[0].effective_tension[0]);
    c1.push_back(a.out[1].effective_tension[0]);
  }
  EXPECT_LT(std::fabs(Correlation(c0, c1)), 0.6);
}

}  // namespace
}  // namespace enliven::animation
