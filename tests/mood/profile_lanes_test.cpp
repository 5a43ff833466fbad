// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The profile evaluates four characters at a time (Curve::Evaluate4, ProfileJob's blocks).
// A character's output must not depend on whether it was evaluated alone or beside others:
// the same bits, for every kind of curve and for inputs at and past every edge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "enliven/mood/curve.h"
#include "enliven/mood/profile.h"

namespace enliven::mood {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

// A random curve of 1..kMaxCurveKeys keys with every interpolation, and sometimes an
// output clamp inside its range.
Curve RandomCurve(std::mt19937& rng, std::vector<CurveKey>* keys_out) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const int n = 1 + static_cast<int>(rng() % kMaxCurveKeys);
  std::vector<CurveKey> keys;
  float x = u(rng);
  for (int k = 0; k < n; ++k) {
    CurveKey key;
    key.x = x;
    key.y = (rng() % 5 == 0) ? -0.0f : u(rng);
    key.in_tangent = 3.0f * u(rng);
    key.out_tangent = 3.0f * u(rng);
    key.interpolation = static_cast<CurveInterpolation>(rng() % 3);
    keys.push_back(key);
    x += 0.05f + 0.5f * std::fabs(u(rng));
  }
  Curve curve;
  const bool clamp = rng() % 3 == 0;
  const bool ok = clamp ? Curve::Compile(keys, -0.3f, 0.4f, &curve, nullptr)
                        : Curve::Compile(keys, &curve, nullptr);
  EXPECT_TRUE(ok);
  *keys_out = keys;
  return curve;
}

// x values at the edges a curve must get right (its knots, past its ends, non-finite,
// signed zeros) and in between.
float RandomX(std::mt19937& rng, const std::vector<CurveKey>& keys) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  switch (rng() % 8) {
    case 0:
      return keys[rng() % keys.size()].x;
    case 1:
      return std::nextafter(keys[rng() % keys.size()].x, kInf);
    case 2:
      return std::nextafter(keys[rng() % keys.size()].x, -kInf);
    case 3: {
      const float specials[] = {kNan, kInf, -kInf, 0.0f, -0.0f, 1e30f, -1e30f};
      return specials[rng() % 7];
    }
    default:
      return keys.front().x - 0.2f +
             (keys.back().x - keys.front().x + 0.4f) * (0.5f + 0.5f * u(rng));
  }
}

TEST(ProfileLanes, FourAtOnceIsEachAloneBitForBitOnEveryKindOfCurve) {
  std::mt19937 rng(11);
  long compared = 0;
  for (int c = 0; c < 3000; ++c) {
    std::vector<CurveKey> keys;
    const Curve curve = RandomCurve(rng, &keys);
    for (int r = 0; r < 8; ++r) {
      float x[4], y[4];
      for (float& v : x) v = RandomX(rng, keys);
      curve.Evaluate4(x, y);
      for (int k = 0; k < 4; ++k) {
        const float alone = curve.Evaluate(x[k]);
        ASSERT_TRUE(SameBits(y[k], alone))
            << "curve " << c << " of " << keys.size() << " keys at x " << x[k] << ": " << y[k]
            << " vs " << alone;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 3000 * 8 * 4);
}

// A "max" term whose curve gives -0 (at joy 0: -0 + 0 * -1) on an output that keeps it
// (its range reaches below 0): max(+0, -0) is the base's +0, whichever operand comes first
// in the code.
constexpr const char* kSignedZeros = R"json({
  "enliven_profile": 1,
  "name": "signed zeros",
  "outputs": {
    "gaze_pitch_offset_deg": {"base": 0, "terms": [
      {"inputs": {"joy": 1}, "curve": [[0, -0.0], [1, -1]], "combine": "max"},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [0.5, 3], [1, -2]], "combine": "max"}
    ]}
  }
})json";

class ProfileLanesCrowd : public testing::TestWithParam<int> {};

TEST_P(ProfileLanesCrowd, AJobOverACrowdGivesEachCharacterItsOwnOutput) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.2f, 1.2f);
  Profile signed_zeros;
  ProfileError error;
  ASSERT_TRUE(LoadProfileFromJson(kSignedZeros, "signed_zeros.json", &signed_zeros, &error))
      << FormatProfileError(error);
  const Profile& profile = GetParam() == 0 ? DefaultProfile() : signed_zeros;
  for (int trial = 0; trial < 200; ++trial) {
    const size_t n = 1 + rng() % 13;  // whole blocks of four and the rest
    std::vector<AffectState> states(n);
    for (AffectState& s : states) {
      s.fatigue = u(rng);
      s.pain = u(rng);
      s.effective_pleasure = 2.0f * u(rng) - 1.0f;
      s.effective_arousal = 2.0f * u(rng) - 1.0f;
      s.effective_dominance = 2.0f * u(rng) - 1.0f;
      for (float& e : s.emotion) e = rng() % 3 == 0 ? (rng() % 2 ? 0.0f : -0.0f) : u(rng);
      if (rng() % 10 == 0) s.emotion[rng() % kEmotionCount] = rng() % 2 ? kNan : kInf;
    }
    std::vector<ProfileOutput> together(n), alone(n);
    ASSERT_TRUE((ProfileJob{&profile, states, together, {}}.Run()));
    for (size_t i = 0; i < n; ++i)
      ASSERT_TRUE((ProfileJob{
          &profile,
          std::span<const AffectState>(&states[i], 1),
          std::span<ProfileOutput>(&alone[i], 1),
          {}}.Run()));
    for (size_t i = 0; i < n; ++i)
      ASSERT_EQ(std::memcmp(&together[i], &alone[i], sizeof(ProfileOutput)), 0)
          << "trial " << trial << ": character " << i << " of " << n;
  }
}

INSTANTIATE_TEST_SUITE_P(DefaultAndSignedZeros, ProfileLanesCrowd, testing::Values(0, 1));

}  // namespace
}  // namespace enliven::mood
