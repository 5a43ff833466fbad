// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/random.h"

#include <cmath>

namespace enliven::animation {
namespace {
constexpr float kTwoPi = 6.283185307179586f;
}  // namespace

uint32_t Random::NextU32() { return engine(); }

float Random::Uniform() { return static_cast<float>(NextU32() >> 8) * (1.0f / 16777216.0f); }

float Random::Normal() {
  // 1 - U is in (0, 1], so the log is finite.
  const float u1 = 1.0f - Uniform();
  const float u2 = Uniform();
  return std::sqrt(-2.0f * std::log(u1)) * std::cos(kTwoPi * u2);
}

float Random::LogNormalMeanCv(float mean, float cv) {
  // For X = exp(mu + sigma Z): E[X] = exp(mu + sigma^2/2), CV^2 = exp(sigma^2) - 1.
  const float sigma2 = std::log1p(cv * cv);
  const float mu = std::log(mean) - 0.5f * sigma2;
  return std::exp(mu + std::sqrt(sigma2) * Normal());
}

uint64_t MixSeed(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace enliven::animation
