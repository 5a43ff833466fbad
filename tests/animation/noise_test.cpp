// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The 1D gradient noise under the idle-noise and grip controllers: bounded, zero at the
// lattice points, C1 across them, with its measured mean frequency, uncorrelated between
// channels and keys, exact far from the origin, and the vector path equal to the
// per-channel definition.
#include "enliven/animation/noise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace enliven::animation {
namespace {

constexpr uint64_t kKey = 0x0123456789ABCDEFULL;

double Correlation(const std::vector<float>& a, const std::vector<float>& b) {
  double ma = 0.0, mb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) * (a[i] - ma);
    bb += (b[i] - mb) * (b[i] - mb);
  }
  return ab / std::sqrt(aa * bb);
}

// Every lane reads the same 16 slopes, evenly spread over [-2, 2] and never 0, from the
// 16 values of its 4-bit field (the top field, which holds the sign bit, included).
TEST(Noise, GradientsAreSixteenEvenSlopesInEveryLane) {
  for (int k = 0; k < 8; ++k) {
    std::vector<float> slopes;
    for (uint32_t n = 0; n < 16; ++n) slopes.push_back(NoiseGradient(n << (4 * k), k));
    std::sort(slopes.begin(), slopes.end());
    for (int i = 0; i < 16; ++i) {
      EXPECT_NEAR(slopes[static_cast<size_t>(i)], -2.0f + 4.0f * static_cast<float>(i) / 15.0f,
                  1e-6f)
          << "lane " << k;
    }
    // The other fields do not leak in.
    EXPECT_EQ(NoiseGradient(~(0xFu << (4 * k)), k), NoiseGradient(0u, k)) << "lane " << k;
  }
}

// Bounded by 1, reaching near it, 0 at every lattice point, and continuous with a
// continuous slope across the lattice points (the quintic fade).
TEST(Noise, BoundedZeroAtLatticePointsAndSmooth) {
  float peak = 0.0f;
  for (int i = 0; i < 200000; ++i) {
    const float n = GradientNoise(kKey, 3, i * 0.01037);
    ASSERT_LE(std::fabs(n), 1.0f);
    peak = std::max(peak, std::fabs(n));
  }
  EXPECT_GT(peak, 0.8f);
  const double h = 1e-4;
  for (uint64_t cell = 1; cell < 2000; ++cell) {
    const auto x = static_cast<double>(cell);
    ASSERT_EQ(GradientNoise(kKey, 3, x), 0.0f);
    // One-sided slopes on both sides of the lattice point agree.
    const double left = (GradientNoise(kKey, 3, x) - GradientNoise(kKey, 3, x - h)) / h;
    const double right = (GradientNoise(kKey, 3, x + h) - GradientNoise(kKey, 3, x)) / h;
    ASSERT_NEAR(left, right, 0.01) << cell;
  }
}

// The controllers convert frequencies to cells with 0.75 mean-crossing cycles per cell.
TEST(Noise, CrossesItsMeanAtTheDocumentedRate) {
  const double step = 0.05;
  const int samples = 400000;  // 20,000 cells
  double mean = 0.0;
  std::vector<float> v(samples);
  for (int i = 0; i < samples; ++i) {
    v[static_cast<size_t>(i)] = GradientNoise(kKey, 5, i * step);
    mean += v[static_cast<size_t>(i)];
  }
  mean /= samples;
  int crossings = 0;
  for (size_t i = 1; i < v.size(); ++i) crossings += (v[i] > mean) != (v[i - 1] > mean) ? 1 : 0;
  const double cycles_per_cell = 0.5 * crossings / (samples * step);
  EXPECT_NEAR(cycles_per_cell, 0.75, 0.03);
}

// The channels of one AddGradientNoise call, different streams and different keys are
// uncorrelated; so are consecutive lattice cells.
TEST(Noise, ChannelsStreamsAndKeysAreUncorrelated) {
  constexpr int kCount = 16;
  float phase[kCount];
  for (int c = 0; c < kCount; ++c) phase[c] = static_cast<float>(c) / kCount;
  std::vector<std::vector<float>> lanes(kCount);
  std::vector<float> other_stream, other_key;
  for (int i = 0; i < 100000; ++i) {
    const double x = i * 0.05;
    float sum[kCount] = {};
    AddGradientNoise<kCount>(kKey, 0, x, phase, 1.0f, sum);
    for (int c = 0; c < kCount; ++c) lanes[static_cast<size_t>(c)].push_back(sum[c]);
    other_stream.push_back(GradientNoise(kKey, 1, x));
    other_key.push_back(GradientNoise(kKey + 1, 0, x));
  }
  double worst = 0.0;
  for (size_t a = 0; a < kCount; ++a) {
    for (size_t b = a + 1; b < kCount; ++b) {
      worst = std::max(worst, std::fabs(Correlation(lanes[a], lanes[b])));
    }
    worst = std::max(worst, std::fabs(Correlation(lanes[a], other_stream)));
    worst = std::max(worst, std::fabs(Correlation(lanes[a], other_key)));
  }
  EXPECT_LT(worst, 0.1);
  // Gradients of neighbouring cells are independent: the slopes at consecutive lattice
  // points do not correlate.
  std::vector<float> g0, g1;
  for (uint64_t cell = 0; cell < 100000; ++cell) {
    g0.push_back(NoiseGradient(static_cast<uint32_t>(NoiseLatticeHash(kKey, 0, cell)), 0));
    g1.push_back(NoiseGradient(static_cast<uint32_t>(NoiseLatticeHash(kKey, 0, cell + 1)), 0));
  }
  EXPECT_LT(std::fabs(Correlation(g0, g1)), 0.02);
}

// The vector path is the per-channel definition: channel c is NoiseInCell in its own
// cell of x + phase[c], with gradient c % 8 of the low or high half of the hashes.
TEST(Noise, AddGradientNoiseEqualsThePerChannelDefinition) {
  constexpr int kCount = 13;
  float phase[kCount];
  for (int c = 0; c < kCount; ++c) phase[c] = std::fmod(0.37f * static_cast<float>(c), 1.0f);
  phase[kCount - 1] = kNoiseBelowOne;
  for (double x : {0.0, 0.4, 0.999999, 1.0, 17.625, 1e6 + 0.3, 3.0e9 + 0.75}) {
    float sum[kCount];
    for (float& v : sum) v = 0.25f;
    AddGradientNoise<kCount>(kKey, 7, x, phase, 0.5f, sum);
    for (int c = 0; c < kCount; ++c) {
      const double u = x + phase[c];
      const auto cell = static_cast<uint64_t>(std::floor(u));
      const auto t = static_cast<float>(u - std::floor(u));
      const int shift = c < 8 ? 0 : 32;
      const auto h0 = static_cast<uint32_t>(NoiseLatticeHash(kKey, 7, cell) >> shift);
      const auto h1 = static_cast<uint32_t>(NoiseLatticeHash(kKey, 7, cell + 1) >> shift);
      const float expected =
          0.25f + 0.5f * NoiseInCell(NoiseGradient(h0, c % 8), NoiseGradient(h1, c % 8), t);
      EXPECT_NEAR(sum[c], expected, 2e-6f) << "x " << x << " channel " << c;
    }
  }
}

// The cached hashes give the same bits as hashing every time, whether the coordinate
// creeps within a cell, steps into the next, jumps ahead or goes back, from the first
// use at cell 0 on.
TEST(Noise, CachedHashesGiveTheSameBits) {
  constexpr int kCount = 16;
  float phase[kCount];
  for (int c = 0; c < kCount; ++c) phase[c] = std::fmod(0.61f * static_cast<float>(c), 1.0f);
  NoiseHashCache group, single;
  const double walk[] = {0.0, 0.3, 0.99, 1.0, 1.5, 2.2, 2.9, 3.1, 9.5, 9.7, 4.0, 4.2, 1e6, 1e6 + 1.0};
  int moved = 0;
  for (double x : walk) {
    const uint64_t before = group.cell;
    float cached[kCount] = {}, direct[kCount] = {};
    AddGradientNoise<kCount>(group, kKey, 7, x, phase, 0.5f, cached);
    AddGradientNoise<kCount>(kKey, 7, x, phase, 0.5f, direct);
    EXPECT_EQ(std::memcmp(cached, direct, sizeof(cached)), 0) << "x " << x;
    EXPECT_EQ(GradientNoise(single, kKey, 3, x), GradientNoise(kKey, 3, x)) << "x " << x;
    moved += group.cell != before;
  }
  EXPECT_GE(moved, 8) << "the walk moves the cache on, by one cell and by jumps";
}

// The cell is split in double, so the fraction is as exact far out as near the origin;
// negative and non-finite coordinates land on 0, and the fraction stays below 1.
TEST(Noise, SplitsCellsExactlyFarFromTheOrigin) {
  const double far = 68719476736.0;  // 2^36 cells: centuries of play at 5 cells/s
  NoiseCell at = SplitNoiseCell(far + 0.25);
  EXPECT_EQ(at.cell, 68719476736u);
  EXPECT_EQ(at.t, 0.25f);
  at = SplitNoiseCell(std::nextafter(4.0, 0.0));
  EXPECT_EQ(at.cell, 3u);
  EXPECT_LT(at.t, 1.0f);
  for (double bad : {-1.0, std::nan(""), -HUGE_VAL}) {
    at = SplitNoiseCell(bad);
    EXPECT_EQ(at.cell, 0u);
    EXPECT_EQ(at.t, 0.0f);
  }
  EXPECT_EQ(SplitNoiseCell(HUGE_VAL).cell, static_cast<uint64_t>(kNoiseMaxCell));
  // And the noise there moves as it does near the origin.
  float lo = 1.0f, hi = -1.0f;
  for (int i = 0; i < 1000; ++i) {
    const float n = GradientNoise(kKey, 0, far + i * 0.01);
    lo = std::min(lo, n);
    hi = std::max(hi, n);
  }
  EXPECT_GT(hi - lo, 0.2f);
}

}  // namespace
}  // namespace enliven::animation
