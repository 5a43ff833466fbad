// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The affect job's contract (invalid inputs refused, nothing touched), then its dynamics
// measured from the smoothed state against the time constants affect.h documents.
#include "enliven/mood/affect.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace enliven::mood {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

struct Sim {
  AffectParams params;
  std::vector<AffectTargets> targets;
  std::vector<AffectState> states;
  explicit Sim(size_t n = 1) : targets(n), states(n) {}
  AffectJob Job(float dt) { return {dt, &params, targets, states}; }
  void Run(float seconds, float fps = 60.0f) {
    const long frames = std::lround(seconds * fps);
    for (long f = 0; f < frames; ++f) ASSERT_TRUE(Job(1.0f / fps).Run());
  }
};

// Every smoothed value by index, with its range, its dynamics and its target.
constexpr int kValueCount = 5 + kEmotionCount;
struct ValueInfo {
  float lo, hi, rise_s, fall_s, max_speed;
};
ValueInfo Info(const AffectParams& p, int i) {
  switch (i) {
    case 0:
      return {0, 1, p.fatigue_rise_s, p.fatigue_fall_s, p.fatigue_max_speed};
    case 1:
      return {0, 1, p.pain_rise_s, p.pain_fall_s, p.pain_max_speed};
    case 2:
    case 3:
    case 4:
      return {-1, 1, p.mood_s, p.mood_s, p.mood_max_speed};
    default:
      return {0, 1, p.emotion_rise_s, p.emotion_decay_s, p.emotion_max_speed};
  }
}
template <typename T>
auto& Value(T& s, int i) {
  switch (i) {
    case 0:
      return s.fatigue;
    case 1:
      return s.pain;
    case 2:
      return s.pleasure;
    case 3:
      return s.arousal;
    case 4:
      return s.dominance;
    default:
      return s.emotion[i - 5];
  }
}

float Joy(const AffectState& s) { return s.emotion[static_cast<int>(Emotion::kJoy)]; }
float& Joy(AffectTargets& t) { return t.emotion[static_cast<int>(Emotion::kJoy)]; }

TEST(AffectJob, EmotionRisesInAFractionOfASecond) {
  Sim sim;
  ASSERT_EQ(sim.params.emotion_rise_s, 0.2f);
  Joy(sim.targets[0]) = 1.0f;
  sim.Run(0.5f);
  EXPECT_GE(Joy(sim.states[0]), 0.9f);
  EXPECT_NEAR(Joy(sim.states[0]), 1.0f - std::exp(-0.5f / 0.2f), 1e-4f);
  sim.Run(0.5f);
  EXPECT_GE(Joy(sim.states[0]), 0.99f);
}

TEST(AffectJob, EmotionDecaysOverSeconds) {
  Sim sim;
  ASSERT_EQ(sim.params.emotion_decay_s, 3.0f);
  AffectTargets joyful;
  Joy(joyful) = 1.0f;
  sim.states[0] = MakeAffectState(joyful);
  sim.Run(3.0f);
  EXPECT_NEAR(Joy(sim.states[0]), std::exp(-1.0f), 1e-4f);
  sim.Run(6.0f);
  EXPECT_LT(Joy(sim.states[0]), 0.05f);  // 9 s
  sim.Run(5.0f);
  EXPECT_LT(Joy(sim.states[0]), 0.01f);  // 14 s
}

TEST(AffectJob, PainFlinchesFastAndEasesSlowly) {
  Sim sim;
  ASSERT_EQ(sim.params.pain_rise_s, 0.1f);
  ASSERT_EQ(sim.params.pain_fall_s, 2.0f);
  sim.targets[0].pain = 1.0f;
  sim.Run(0.3f);
  EXPECT_GE(sim.states[0].pain, 0.95f);
  sim.states[0].pain = 1.0f;
  sim.targets[0].pain = 0.0f;
  sim.Run(2.0f);
  EXPECT_NEAR(sim.states[0].pain, std::exp(-1.0f), 1e-4f);
}

TEST(AffectJob, FatigueTakesAboutAMinute) {
  Sim sim;
  ASSERT_EQ(sim.params.fatigue_rise_s, 60.0f);
  ASSERT_EQ(sim.params.fatigue_fall_s, 60.0f);
  sim.targets[0].fatigue = 1.0f;
  sim.Run(60.0f);
  EXPECT_NEAR(sim.states[0].fatigue, 1.0f - std::exp(-1.0f), 1e-3f);
  sim.Run(120.0f);
  EXPECT_GE(sim.states[0].fatigue, 0.95f);  // 3 tau
  sim.targets[0].fatigue = 0.0f;
  const float start = sim.states[0].fatigue;
  sim.Run(60.0f);
  EXPECT_NEAR(sim.states[0].fatigue, start * std::exp(-1.0f), 1e-3f);
}

TEST(AffectJob, MoodShiftsOverSeconds) {
  Sim sim;
  ASSERT_EQ(sim.params.mood_s, 8.0f);
  sim.states[0].pleasure = -1.0f;
  sim.targets[0].pleasure = 1.0f;
  sim.Run(8.0f);
  EXPECT_NEAR(1.0f - sim.states[0].pleasure, 2.0f * std::exp(-1.0f), 1e-3f);
}

// Every target jumps from its minimum to its maximum and back: no value moves in one
// frame by more than max_speed * dt, nor by more than the exponential step.
void ExpectNoPops(const AffectParams& params, float fps) {
  Sim sim;
  sim.params = params;
  const float dt = 1.0f / fps;
  for (int phase = 0; phase < 2; ++phase) {
    for (int i = 0; i < kValueCount; ++i) {
      const ValueInfo v = Info(params, i);
      Value(sim.targets[0], i) = phase == 0 ? v.hi : v.lo;
    }
    for (int f = 0; f < static_cast<int>(3.0f * fps); ++f) {
      const AffectState before = sim.states[0];
      ASSERT_TRUE(sim.Job(dt).Run());
      for (int i = 0; i < kValueCount; ++i) {
        const ValueInfo v = Info(params, i);
        const float gap = Value(sim.targets[0], i) - Value(before, i);
        const float tau = gap > 0 ? v.rise_s : v.fall_s;
        const float exp_step = std::fabs(gap) * (tau > 0 ? 1.0f - std::exp(-dt / tau) : 1.0f);
        const float moved = std::fabs(Value(sim.states[0], i) - Value(before, i));
        // Slack: 2 ulps at 1, the rounding of x + step and of the difference taken here.
        ASSERT_LE(moved, v.max_speed * dt + 2.4e-7f) << "value " << i << " fps " << fps;
        // ... except the last step onto the target, where the exponential step rounds
        // away (affect.h): that one is only held to the speed limit above.
        if (Value(sim.states[0], i) != Value(sim.targets[0], i)) {
          ASSERT_LE(moved, exp_step + 2.4e-7f) << "value " << i << " fps " << fps;
        }
      }
    }
  }
}

TEST(AffectJob, NoValuePopsWhenEveryTargetJumps) {
  for (float fps : {30.0f, 144.0f}) ExpectNoPops(AffectParams{}, fps);
}

TEST(AffectJob, SpeedLimitStillHoldsWithInstantTimeConstants) {
  AffectParams instant;
  instant.emotion_rise_s = instant.emotion_decay_s = instant.mood_s = 0.0f;
  instant.pain_rise_s = instant.pain_fall_s = 0.0f;
  instant.fatigue_rise_s = instant.fatigue_fall_s = 0.0f;
  for (float fps : {30.0f, 144.0f}) ExpectNoPops(instant, fps);
  // The limit is then the whole motion: 0 to 1 at 6/s takes 1/6 s.
  Sim sim;
  sim.params = instant;
  Joy(sim.targets[0]) = 1.0f;
  sim.Run(0.1f);
  EXPECT_NEAR(Joy(sim.states[0]), 0.6f, 1e-4f);
  sim.Run(0.1f);
  EXPECT_EQ(Joy(sim.states[0]), 1.0f);
}

TEST(AffectJob, TrajectoryDoesNotDependOnTheFrameRate) {
  // Targets change every 0.5 s, a whole number of frames at both rates (15 and 72).
  const auto script = [](int step, AffectTargets* t) {
    for (int i = 0; i < kValueCount; ++i) {
      const float lo = i >= 2 && i <= 4 ? -1.0f : 0.0f;
      Value(*t, i) = ((step + i) % 3 == 0) ? 1.0f : lo;
    }
  };
  Sim slow, fast;
  for (int step = 0; step < 12; ++step) {
    script(step, &slow.targets[0]);
    script(step, &fast.targets[0]);
    slow.Run(0.5f, 30.0f);
    fast.Run(0.5f, 144.0f);
    for (int i = 0; i < kValueCount; ++i) {
      EXPECT_NEAR(Value(slow.states[0], i), Value(fast.states[0], i), 1e-5f)
          << "value " << i << " at " << 0.5f * static_cast<float>(step + 1) << " s";
    }
    EXPECT_NEAR(slow.states[0].effective_arousal, fast.states[0].effective_arousal, 1e-4f);
  }
}

TEST(AffectJob, EffectivePadOfFullJoyIsJoysPad) {
  Sim sim;
  Joy(sim.targets[0]) = 1.0f;
  sim.Run(3.0f);
  const float* joy = kEmotionPad[static_cast<int>(Emotion::kJoy)];
  EXPECT_NEAR(sim.states[0].effective_pleasure, joy[0], 1e-4f);
  EXPECT_NEAR(sim.states[0].effective_arousal, joy[1], 1e-4f);
  EXPECT_NEAR(sim.states[0].effective_dominance, joy[2], 1e-4f);
  EXPECT_FLOAT_EQ(joy[0], 0.4f);  // ALMA Table 2
}

TEST(AffectJob, EffectivePadAddsTheMoodAndSaturates) {
  AffectTargets t;
  t.pleasure = 0.3f;
  Joy(t) = 1.0f;
  EXPECT_NEAR(MakeAffectState(t).effective_pleasure, 0.7f, 1e-6f);
  // Every negative emotion at once pulls P far below -1: it saturates there.
  AffectTargets grim;
  for (Emotion e : {Emotion::kSadness, Emotion::kAnger, Emotion::kFear, Emotion::kDisgust}) {
    grim.emotion[static_cast<int>(e)] = 1.0f;
  }
  grim.pleasure = -1.0f;
  const AffectState s = MakeAffectState(grim);
  EXPECT_EQ(s.effective_pleasure, -1.0f);
  EXPECT_GE(s.effective_arousal, -1.0f);
  EXPECT_LE(s.effective_arousal, 1.0f);
}

TEST(AffectJob, ClampsTargetsIntoRange) {
  Sim sim(2);
  for (int i = 0; i < kValueCount; ++i) {
    Value(sim.targets[0], i) = i % 2 ? 5.0f : kInf;
    Value(sim.targets[1], i) = i % 2 ? -5.0f : -kInf;
  }
  for (int f = 0; f < 60 * 600; ++f) {  // 10 fatigue time constants
    ASSERT_TRUE(sim.Job(1.0f / 60.0f).Run());
    for (const AffectState& s : sim.states) {
      for (int i = 0; i < kValueCount; ++i) {
        const ValueInfo v = Info(sim.params, i);
        ASSERT_GE(Value(s, i), v.lo);
        ASSERT_LE(Value(s, i), v.hi);
      }
    }
  }
  for (int i = 0; i < kValueCount; ++i) {
    const ValueInfo v = Info(sim.params, i);
    EXPECT_NEAR(Value(sim.states[0], i), v.hi, 1e-3f) << i;
    EXPECT_NEAR(Value(sim.states[1], i), v.lo, 1e-3f) << i;
  }
}

TEST(AffectJob, NanTargetKeepsTheCurrentValue) {
  Sim sim;
  AffectTargets start;
  Joy(start) = 0.5f;
  start.pleasure = 0.4f;
  start.fatigue = 0.7f;
  sim.states[0] = MakeAffectState(start);
  Joy(sim.targets[0]) = kNaN;
  sim.targets[0].pleasure = kNaN;
  sim.targets[0].fatigue = kNaN;
  sim.targets[0].emotion[static_cast<int>(Emotion::kAnger)] = 1.0f;
  sim.Run(2.0f);
  EXPECT_EQ(Joy(sim.states[0]), 0.5f);
  EXPECT_EQ(sim.states[0].pleasure, 0.4f);
  EXPECT_EQ(sim.states[0].fatigue, 0.7f);
  EXPECT_GT(sim.states[0].emotion[static_cast<int>(Emotion::kAnger)], 0.99f);
}

TEST(AffectJob, AHitchAdvancesATenthOfASecondAtMost) {
  Sim sim;
  Joy(sim.targets[0]) = 1.0f;
  ASSERT_TRUE(sim.Job(5.0f).Run());
  EXPECT_NEAR(Joy(sim.states[0]), 1.0f - std::exp(-kAffectMaxStep / 0.2f), 1e-6f);
}

TEST(AffectJob, ACorruptStateRestartsFromZero) {
  Sim sim;
  sim.states[0].emotion[static_cast<int>(Emotion::kJoy)] = kNaN;
  sim.states[0].pleasure = kInf;
  ASSERT_TRUE(sim.Job(1.0f / 60.0f).Run());
  EXPECT_EQ(Joy(sim.states[0]), 0.0f);
  EXPECT_EQ(sim.states[0].pleasure, 0.0f);
  EXPECT_TRUE(std::isfinite(sim.states[0].effective_pleasure));
}

TEST(AffectJob, MakeAffectStateSnapsToTheClampedTargets) {
  AffectTargets t;
  t.pain = 2.0f;
  t.dominance = -0.5f;
  t.fatigue = kNaN;
  const AffectState s = MakeAffectState(t);
  EXPECT_EQ(s.pain, 1.0f);
  EXPECT_EQ(s.dominance, -0.5f);
  EXPECT_EQ(s.fatigue, 0.0f);
}

// A refused job leaves every state bit as it was.
void ExpectRefused(Sim& sim, const AffectJob& job) {
  const std::vector<AffectState> before = sim.states;
  EXPECT_FALSE(job.Validate());
  EXPECT_FALSE(job.Run());
  EXPECT_EQ(std::memcmp(before.data(), sim.states.data(), before.size() * sizeof(before[0])), 0);
}

// A lag in float stalls short of its target (its step rounds away); there it goes the rest
// of the way, so a character whose mood moved is seen as settled again and the runtime
// skips it. Measured over every value: each arrives exactly, in a time its tau explains.
TEST(AffectJob, EveryValueArrivesAndThenStaysBitForBit) {
  for (int v = 0; v < kValueCount; ++v) {
    Sim sim;
    const ValueInfo info = Info(sim.params, v);
    Value(sim.targets[0], v) = info.hi;
    ASSERT_FALSE(AffectSettled(sim.targets[0], sim.states[0])) << v;
    // Within 14 of its taus (a gap of 1 shrinks to 1e-6 in 13.8), plus a margin for the
    // speed limit; before the rest-of-the-way step fatigue never arrived.
    const float tau = std::max(info.rise_s, info.fall_s);
    int frames = 0;
    const auto limit = static_cast<int>(
        (tau * 14.0f + 2.0f * (info.hi - info.lo) / info.max_speed) * 60.0f);
    while (!AffectSettled(sim.targets[0], sim.states[0]) && frames < limit) {
      ASSERT_TRUE(sim.Job(1.0f / 60.0f).Run());
      ++frames;
    }
    ASSERT_TRUE(AffectSettled(sim.targets[0], sim.states[0])) << v << " after " << frames;
    EXPECT_EQ(Value(sim.states[0], v), info.hi) << v;
    // It took more than 5 rise taus: no jump to the target while the lag still moves
    // (1 - exp(-5) leaves 0.7 % of the way).
    EXPECT_GT(static_cast<float>(frames) / 60.0f, 5.0f * info.rise_s) << v;
    // Settled means a step, at any dt, leaves the bits as they are.
    AffectState before = sim.states[0];
    for (float dt : {1.0f / 60.0f, 0.05f, 0.0f, 0.1f}) {
      ASSERT_TRUE(sim.Job(dt).Run());
      EXPECT_EQ(std::memcmp(&before, &sim.states[0], sizeof(before)), 0) << v << " dt " << dt;
    }
  }
}

TEST(AffectJob, SettledOnlyAtTheTargetsAndNeverOnMinusZero) {
  AffectTargets t;
  AffectState s = MakeAffectState(t);
  EXPECT_TRUE(AffectSettled(t, s));
  Joy(t) = 0.5f;
  EXPECT_FALSE(AffectSettled(t, s));  // a target moved
  Joy(t) = kNaN;
  EXPECT_TRUE(AffectSettled(t, s));  // NaN keeps the current value
  t = AffectTargets{};
  s.pain = -0.0f;  // equal to 0, but a step would turn it into +0
  EXPECT_FALSE(AffectSettled(t, s));
  s.pain = 0.0f;
  s.arousal = kInf;
  EXPECT_FALSE(AffectSettled(t, s));
}

TEST(AffectJob, RefusesMissingParams) {
  Sim sim(3);
  sim.targets[0].pain = 1.0f;
  AffectJob job = sim.Job(0.016f);
  job.params = nullptr;
  ExpectRefused(sim, job);
}

TEST(AffectJob, RefusesBadDt) {
  Sim sim(3);
  sim.targets[0].pain = 1.0f;
  for (float dt : {-0.01f, kNaN, kInf}) ExpectRefused(sim, sim.Job(dt));
}

TEST(AffectJob, RefusesMismatchedSpans) {
  Sim sim(3);
  sim.targets.resize(2);
  ExpectRefused(sim, sim.Job(0.016f));
}

TEST(AffectJob, RefusesInvalidParams) {
  EXPECT_TRUE(AffectParams{}.Validate());
  float AffectParams::*const taus[] = {
      &AffectParams::emotion_rise_s, &AffectParams::emotion_decay_s, &AffectParams::mood_s,
      &AffectParams::pain_rise_s,    &AffectParams::pain_fall_s,     &AffectParams::fatigue_rise_s,
      &AffectParams::fatigue_fall_s};
  float AffectParams::*const speeds[] = {
      &AffectParams::emotion_max_speed, &AffectParams::mood_max_speed,
      &AffectParams::pain_max_speed, &AffectParams::fatigue_max_speed};
  for (auto field : taus) {
    for (float bad : {-0.1f, 3601.0f, kNaN, kInf}) {
      Sim sim(2);
      sim.targets[0].pain = 1.0f;
      sim.params.*field = bad;
      ExpectRefused(sim, sim.Job(0.016f));
    }
  }
  for (auto field : speeds) {
    for (float bad : {0.0f, -1.0f, kNaN, kInf}) {
      Sim sim(2);
      sim.targets[0].pain = 1.0f;
      sim.params.*field = bad;
      ExpectRefused(sim, sim.Job(0.016f));
    }
  }
}

TEST(AffectJob, EmptyRangeAndZeroDtAreFine) {
  AffectParams p;
  EXPECT_TRUE((AffectJob{0.016f, &p, {}, {}}.Run()));
  Sim sim;
  Joy(sim.targets[0]) = 1.0f;
  ASSERT_TRUE(sim.Job(0.0f).Run());
  EXPECT_EQ(Joy(sim.states[0]), 0.0f);
}

TEST(Emotion, NamesRoundTripCaseInsensitively) {
  for (int i = 0; i < kEmotionCount; ++i) {
    const Emotion e = static_cast<Emotion>(i);
    Emotion back = Emotion::kCount;
    ASSERT_TRUE(EmotionFromName(EmotionName(e), &back));
    EXPECT_EQ(back, e);
  }
  Emotion e = Emotion::kCount;
  EXPECT_TRUE(EmotionFromName("JoY", &e));
  EXPECT_EQ(e, Emotion::kJoy);
  EXPECT_TRUE(EmotionFromName("CONTEMPT", &e));
  EXPECT_EQ(e, Emotion::kContempt);
  EXPECT_STREQ(EmotionName(Emotion::kRelief), "relief");
  EXPECT_STREQ(EmotionName(Emotion::kCount), "unknown");
  e = Emotion::kFear;
  EXPECT_FALSE(EmotionFromName("happiness", &e));
  EXPECT_FALSE(EmotionFromName("", &e));
  EXPECT_FALSE(EmotionFromName("joy ", &e));
  EXPECT_EQ(e, Emotion::kFear);  // untouched
}

TEST(Emotion, PadValuesAreInRangeAndSignedAsTheirSources) {
  for (const auto& pad : kEmotionPad) {
    for (float v : pad) {
      EXPECT_GE(v, -1.0f);
      EXPECT_LE(v, 1.0f);
    }
  }
  // Contempt sits in ALMA's -,-,+ "disdainful" octant; fear is submissive, anger is not.
  const float* contempt = kEmotionPad[static_cast<int>(Emotion::kContempt)];
  EXPECT_LT(contempt[0], 0.0f);
  EXPECT_LT(contempt[1], 0.0f);
  EXPECT_GT(contempt[2], 0.0f);
  EXPECT_LT(kEmotionPad[static_cast<int>(Emotion::kFear)][2], 0.0f);
  EXPECT_GT(kEmotionPad[static_cast<int>(Emotion::kAnger)][2], 0.0f);
}

}  // namespace
}  // namespace enliven::mood
