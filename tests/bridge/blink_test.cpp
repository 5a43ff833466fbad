// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Procedural blinking, measured from the pose over long seeded runs. Bounds come from
// shared/HUMAN_DATA.md section 1 (see docs/blinking.md).
#include <gtest/gtest.h>

#include <cmath>

#include "enliven/animation/blink_metrics.h"
#include "enliven/animation/random.h"
#include "support/character_fixture.h"

namespace enliven::test {
namespace {

using namespace animation::metrics;  // NOLINT: the measurement vocabulary

// Runs `c` for `seconds` with steps from `next_dt` and samples both eyelids.
template <typename NextDt>
EyeTrace Simulate(CharacterFixture& f, enl_character c, double seconds, NextDt next_dt) {
  const int left = f.MorphIndex(c, "eyeBlinkLeft");
  const int right = f.MorphIndex(c, "eyeBlinkRight");
  EXPECT_GE(left, 0);
  EXPECT_GE(right, 0);
  EyeTrace trace;
  std::vector<float> w = f.Weights(c);
  double t = 0.0;
  EXPECT_EQ(enl_character_get_time(f.context(), c, &t), ENL_OK);
  // The pose before the first step, so that a blink starting at once is seen rising.
  trace.time.push_back(t);
  trace.left.push_back(w[left]);
  trace.right.push_back(w[right]);
  const double end = t + seconds;
  while (t < end) {
    const float dt = next_dt();
    EXPECT_EQ(enl_character_update(f.context(), c, dt), ENL_OK);
    EXPECT_EQ(enl_character_get_time(f.context(), c, &t), ENL_OK);
    enl_character_get_morph_weights(f.context(), c, w.data(), static_cast<uint32_t>(w.size()));
    trace.time.push_back(t);
    trace.left.push_back(w[left]);
    trace.right.push_back(w[right]);
  }
  return trace;
}

EyeTrace RunFixed(CharacterFixture& f, enl_character c, double seconds, float fps) {
  return Simulate(f, c, seconds, [fps] { return 1.0f / fps; });
}

constexpr double kHour = 3600.0;

// A character whose eyes and head hold still (no wander saccades, no idle noise for the
// eyes to counter-rotate against): its lids then show blinks alone, without the share
// that follows the eyes down and without gaze-shift blinks (gaze_test.cpp measures those).
enl_character CreateStill(CharacterFixture& f, uint64_t seed, float blink_rate = 0.0f) {
  const enl_character c = f.Create(seed, blink_rate);
  EXPECT_EQ(enl_character_set_gaze_wander(f.context(), c, 0.0f, 1.0f), ENL_OK);
  EXPECT_EQ(enl_character_set_idle_noise(f.context(), c, 0.0f, 1.0f), ENL_OK);
  return c;
}

TEST(Blink, IntervalsAreRightSkewedWithMeanFromTheRate) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 42);  // default 15/min: 4 s mean interval
  const EyeTrace trace = RunFixed(f, c, kHour, 60.0f);
  const auto blinks = DetectBlinks(trace.time, trace.left);
  const Stats iv = Describe(Intervals(blinks));
  ASSERT_GT(iv.n, 700u);
  // Mean 4 s (60 / 15) within 8 %; CV about 0.6 (Garcia 2011); right-skewed.
  EXPECT_NEAR(iv.mean, 4.0, 0.32);
  EXPECT_NEAR(iv.cv(), 0.6, 0.08);
  EXPECT_GT(iv.skew, 1.0);
  EXPECT_LT(iv.median, iv.mean);
  const double per_min = static_cast<double>(blinks.size()) / (kHour / 60.0);
  EXPECT_NEAR(per_min, 15.0, 1.2);
}

TEST(Blink, CloseFastReopenAboutTwiceAsSlowly) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 7);
  const EyeTrace trace = RunFixed(f, c, 1200.0, 144.0f);
  const auto blinks = DetectBlinks(trace.time, trace.left);
  ASSERT_GT(blinks.size(), 200u);
  std::vector<double> close, reopen, ratio;
  for (const EyeBlink& b : blinks) {
    close.push_back(b.close());
    reopen.push_back(b.reopen());
    ratio.push_back(b.reopen() / b.close());
  }
  const Stats c_s = Describe(close), r_s = Describe(reopen), q = Describe(ratio);
  EXPECT_GE(c_s.mean, 0.060);  // spontaneous down-phase 60-100 ms
  EXPECT_LE(c_s.mean, 0.100);
  EXPECT_GE(q.mean, 1.6);  // reopen about twice the close
  EXPECT_LE(q.mean, 2.6);
  EXPECT_GT(r_s.mean, c_s.mean);
  // Every blink is over within half a second (no stuck or long closures at rest).
  for (const EyeBlink& b : blinks) EXPECT_LT(b.end - b.onset, 0.5);
}

TEST(Blink, ReopeningDecelerates) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 3, 0.0f);
  ASSERT_EQ(enl_character_set_blink_rate(f.context(), c, 0.0f), ENL_OK);
  ASSERT_EQ(enl_character_request_blink(f.context(), c), ENL_OK);
  const EyeTrace trace = RunFixed(f, c, 0.6, 1000.0f);
  // Lid speed in the first and last thirds of the reopening.
  const auto blinks = DetectBlinks(trace.time, trace.left);
  ASSERT_EQ(blinks.size(), 1u);
  const EyeBlink& b = blinks[0];
  auto value_at = [&](double t) {
    size_t i = 0;
    while (i + 1 < trace.time.size() && trace.time[i] < t) ++i;
    return static_cast<double>(trace.left[i]);
  };
  const double span = b.end - b.last_peak_time;
  const double early = value_at(b.last_peak_time) - value_at(b.last_peak_time + span / 3);
  const double late = value_at(b.end - span / 3) - value_at(b.end);
  EXPECT_GT(early, 2.0 * late);
}

TEST(Blink, AboutHalfArePartial) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 11);
  const EyeTrace trace = RunFixed(f, c, kHour, 144.0f);
  const auto blinks = DetectBlinks(trace.time, trace.left);
  ASSERT_GT(blinks.size(), 700u);  // the share's sd is then under 0.02
  size_t partial = 0;
  for (const EyeBlink& b : blinks) partial += b.peak < 0.95f;
  const double share = static_cast<double>(partial) / static_cast<double>(blinks.size());
  EXPECT_NEAR(share, 0.529, 0.06);  // Ousler 2014: 52.9 % partial
  // Full blinks close fully (Trutoiu 2011 found fully closing blinks most natural).
  for (const EyeBlink& b : blinks) EXPECT_TRUE(b.peak < 0.9f || b.peak > 0.99f) << b.peak;
}

TEST(Blink, EyesAreOffsetByAFewMilliseconds) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 5);
  const EyeTrace trace = RunFixed(f, c, 600.0, 1000.0f);
  const auto offsets =
      EyeOffsets(DetectBlinks(trace.time, trace.left), DetectBlinks(trace.time, trace.right));
  ASSERT_GT(offsets.size(), 100u);
  const Stats s = Describe(offsets);
  EXPECT_GT(s.mean, 0.0015);  // not exactly together...
  EXPECT_LT(s.mean, 0.0065);  // ...but well under a 60 fps frame
  for (double o : offsets) EXPECT_LT(o, 0.0075);
}

TEST(Blink, SameStatisticsAt30And144Fps) {
  Stats iv[2];
  double share[2];
  size_t count[2];
  const float fps[2] = {30.0f, 144.0f};
  for (int k = 0; k < 2; ++k) {
    CharacterFixture f;
    const enl_character c = CreateStill(f, 99);
    const EyeTrace trace = RunFixed(f, c, 1800.0, fps[k]);
    const auto blinks = DetectBlinks(trace.time, trace.left);
    iv[k] = Describe(Intervals(blinks));
    size_t partial = 0;
    for (const EyeBlink& b : blinks) partial += b.peak < 0.8f;
    share[k] = static_cast<double>(partial) / static_cast<double>(blinks.size());
    count[k] = blinks.size();
  }
  // Onsets are placed inside the frame where they fall, so the same seed gives the same
  // blinks whatever the frame rate.
  EXPECT_NEAR(static_cast<double>(count[0]), static_cast<double>(count[1]), 3.0);
  EXPECT_NEAR(iv[0].mean, iv[1].mean, 0.05);
  EXPECT_NEAR(iv[0].cv(), iv[1].cv(), 0.03);
  EXPECT_NEAR(share[0], share[1], 0.08);
  EXPECT_NEAR(iv[1].mean, 4.0, 0.4);
}

TEST(Blink, VariableFrameTimesKeepTheRate) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 123);
  animation::Random dts = animation::Random::Make(1, 2);
  const EyeTrace trace = Simulate(f, c, 1800.0, [&] { return dts.Uniform(0.004f, 0.06f); });
  const Stats iv = Describe(Intervals(DetectBlinks(trace.time, trace.left)));
  EXPECT_NEAR(iv.mean, 4.0, 0.4);
  EXPECT_NEAR(iv.cv(), 0.6, 0.1);
}

TEST(Blink, RateIsADrive) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 8);
  ASSERT_EQ(enl_character_set_blink_rate(f.context(), c, 30.0f), ENL_OK);
  const EyeTrace fast = RunFixed(f, c, 1200.0, 60.0f);
  const double per_min = static_cast<double>(DetectBlinks(fast.time, fast.left).size()) / 20.0;
  EXPECT_NEAR(per_min, 30.0, 3.0);
  ASSERT_EQ(enl_character_set_blink_rate(f.context(), c, 0.0f), ENL_OK);
  const EyeTrace none = RunFixed(f, c, 60.0, 60.0f);
  EXPECT_LE(DetectBlinks(none.time, none.left).size(), 1u);  // one may be under way
}

// A blink is scheduled at the rate in force; a new rate reschedules it, keeping the part
// of the wait already counted. A rate that changes every 1.5 s, shorter than most waits,
// must still give the mean of its rates (a schedule that restarted or dropped the counted
// wait at each change would give far fewer blinks, one that counted it twice more).
TEST(Blink, ARateThatKeepsChangingGivesItsMeanRate) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 31);
  const int left = f.MorphIndex(c, "eyeBlinkLeft");
  EyeTrace trace;
  std::vector<float> w = f.Weights(c);
  double t = 0.0;
  for (int frame = 0; frame < 40 * 60 * 60; ++frame) {
    if (frame % 90 == 0) {
      const float rate = (frame / 90) % 2 == 0 ? 8.0f : 32.0f;
      ASSERT_EQ(enl_character_set_blink_rate(f.context(), c, rate), ENL_OK);
    }
    ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / 60.0f), ENL_OK);
    ASSERT_EQ(enl_character_get_time(f.context(), c, &t), ENL_OK);
    enl_character_get_morph_weights(f.context(), c, w.data(), static_cast<uint32_t>(w.size()));
    trace.time.push_back(t);
    trace.left.push_back(w[left]);
    trace.right.push_back(w[left]);
  }
  const double per_min = static_cast<double>(DetectBlinks(trace.time, trace.left).size()) / 40.0;
  EXPECT_NEAR(per_min, 20.0, 2.0);
}

TEST(Blink, SpeakingBlinksMoreThanIdle) {
  CharacterFixture f;
  const enl_character idle = CreateStill(f, 21);
  const enl_character speaking = CreateStill(f, 21);
  ASSERT_EQ(enl_character_set_conversation_mode(f.context(), speaking, ENL_CONVERSATION_SPEAKING),
            ENL_OK);
  const EyeTrace a = RunFixed(f, idle, 1200.0, 60.0f);
  const EyeTrace b = RunFixed(f, speaking, 1200.0, 60.0f);
  const double ratio = static_cast<double>(DetectBlinks(b.time, b.left).size()) /
                       static_cast<double>(DetectBlinks(a.time, a.left).size());
  EXPECT_NEAR(ratio, 26.0 / 17.0, 0.15);  // Bentivoglio 1997: 26 vs 17 per minute
}

TEST(Blink, RequestedBlinkClosesBothEyesFully) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 4);
  ASSERT_EQ(enl_character_set_blink_rate(f.context(), c, 0.0f), ENL_OK);
  RunFixed(f, c, 1.0, 60.0f);  // let any first blink finish
  ASSERT_EQ(enl_character_request_blink(f.context(), c), ENL_OK);
  const EyeTrace t = RunFixed(f, c, 1.0, 144.0f);
  const auto l = DetectBlinks(t.time, t.left), r = DetectBlinks(t.time, t.right);
  ASSERT_EQ(l.size(), 1u);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_GT(l[0].peak, 0.99f);
  EXPECT_GT(r[0].peak, 0.99f);
  EXPECT_LT(l[0].onset - t.time.front(), 0.02);
}

TEST(Blink, WinkClosesOneEyeForTheGivenTime) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 4);
  ASSERT_EQ(enl_character_set_blink_rate(f.context(), c, 0.0f), ENL_OK);
  RunFixed(f, c, 1.0, 60.0f);
  ASSERT_EQ(enl_character_request_wink(f.context(), c, ENL_EYE_LEFT, 0.5f), ENL_OK);
  const EyeTrace t = RunFixed(f, c, 1.5, 120.0f);
  const auto l = DetectBlinks(t.time, t.left);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_GT(l[0].peak, 0.99f);
  EXPECT_NEAR(l[0].last_peak_time - l[0].peak_time, 0.5, 0.03);
  for (float w : t.right) EXPECT_EQ(w, 0.0f);
}

TEST(Blink, SecondWinkWhileClosedExtendsIt) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 4);
  ASSERT_EQ(enl_character_set_blink_rate(f.context(), c, 0.0f), ENL_OK);
  RunFixed(f, c, 1.0, 60.0f);
  ASSERT_EQ(enl_character_request_wink(f.context(), c, ENL_EYE_RIGHT, 0.3f), ENL_OK);
  EyeTrace a = RunFixed(f, c, 0.2, 100.0f);
  ASSERT_EQ(enl_character_request_wink(f.context(), c, ENL_EYE_RIGHT, 0.5f), ENL_OK);
  EyeTrace b = RunFixed(f, c, 1.5, 100.0f);
  a.time.insert(a.time.end(), b.time.begin(), b.time.end());
  a.right.insert(a.right.end(), b.right.begin(), b.right.end());
  const auto r = DetectBlinks(a.time, a.right);
  ASSERT_EQ(r.size(), 1u);  // one closure, never reopened in between
  EXPECT_GT(r[0].last_peak_time - r[0].peak_time, 0.55);
}

TEST(Blink, LongHitchNeitherPopsNorSticks) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 4);
  ASSERT_EQ(enl_character_set_blink_rate(f.context(), c, 0.0f), ENL_OK);
  RunFixed(f, c, 1.0, 60.0f);
  ASSERT_EQ(enl_character_request_blink(f.context(), c), ENL_OK);
  const int li = f.MorphIndex(c, "eyeBlinkLeft");
  float before = 0.0f;
  for (int i = 0; i < 100 && before < 0.4f; ++i) {
    enl_character_update(f.context(), c, 1.0f / 240.0f);
    before = f.Weights(c)[li];
  }
  ASSERT_GT(before, 0.4f);                                        // mid-close
  ASSERT_EQ(enl_character_update(f.context(), c, 5.0f), ENL_OK);  // a 5 s hitch
  const float after = f.Weights(c)[li];
  EXPECT_FALSE(std::isnan(after));
  const EyeTrace t = RunFixed(f, c, 1.0, 60.0f);
  EXPECT_EQ(t.left.back(), 0.0f);  // fully open again, nothing stuck half-closed
  EXPECT_EQ(t.right.back(), 0.0f);
  // After the hitch the lids move no faster than a normal 60 fps frame allows.
  float prev = after;
  for (float w : t.left) {
    EXPECT_LT(std::fabs(w - prev), 0.45f);
    prev = w;
  }
}

TEST(Blink, ZeroAndTinyStepsAreHandled) {
  CharacterFixture f;
  const enl_character c = CreateStill(f, 77);
  RunFixed(f, c, 2.3, 60.0f);
  const std::vector<float> w0 = f.Weights(c);
  ASSERT_EQ(enl_character_update(f.context(), c, 0.0f), ENL_OK);
  EXPECT_EQ(f.Weights(c), w0);  // dt = 0 advances nothing
  // 50 us steps still blink at about the drive's rate (15/min).
  const EyeTrace tiny = RunFixed(f, c, 60.0, 20000.0f);
  const double per_min = static_cast<double>(DetectBlinks(tiny.time, tiny.left).size());
  EXPECT_GT(per_min, 7.0);
  EXPECT_LT(per_min, 25.0);
}

}  // namespace
}  // namespace enliven::test
