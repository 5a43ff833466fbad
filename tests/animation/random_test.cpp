// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The hand-written distributions have the moments they claim, over long seeded runs.
#include "enliven/animation/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace enliven::animation {
namespace {

TEST(Random, UniformIsInRangeWithTheRightMean) {
  Random r = Random::Make(5, 9);
  double sum = 0;
  for (int i = 0; i < 200000; ++i) {
    const float u = r.Uniform();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    sum += u;
  }
  EXPECT_NEAR(sum / 200000, 0.5, 0.005);
}

TEST(Random, LogNormalHasTheRequestedMeanAndCv) {
  Random r = Random::Make(17, 3);
  std::vector<double> v;
  for (int i = 0; i < 200000; ++i) v.push_back(r.LogNormalMeanCv(4.0f, 0.6f));
  double mean = 0, var = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (double x : v) var += (x - mean) * (x - mean);
  var /= static_cast<double>(v.size());
  EXPECT_NEAR(mean, 4.0, 0.04);
  EXPECT_NEAR(std::sqrt(var) / mean, 0.6, 0.02);
}

TEST(Random, SameSeedSameSequenceAndKnownFirstValue) {
  Random a = Random::Make(42, 54), b = Random::Make(42, 54);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.NextU32(), b.NextU32());
  // pcg32(42, 54)'s first output, from the PCG reference (pcg32-demo): 0xa15c02b7.
  EXPECT_EQ(Random::Make(42, 54).NextU32(), 0xa15c02b7u);
}

}  // namespace
}  // namespace enliven::animation
