// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The scenario measures on real runs: characters driven through the C API, recorded as a
// scenario run records them (live_trace.h), measured against what a person would notice and
// the published figures of HUMAN_DATA.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "measures.h"
#include "scenario/measure_helpers.h"
#include "scenario/live_trace.h"
#include "support/assets.h"
#include "support/character_fixture.h"

namespace enliven::scenario {
namespace {

using enliven::test::CharacterFixture;
using test::LiveTrace;
using test::Mean;
using test::Scalar;
using test::Spec;
using test::Values;

MeasureSpec EmotionSpec(const char* name, int emotion) {
  MeasureSpec s = Spec(name);
  s.emotion = enl_emotion_name(emotion);
  return s;
}

void ExpectInvariantsHold(const CharacterTrace& t) {
  for (const InvariantInfo& i : InvariantNames()) {
    std::string violation, error;
    EXPECT_TRUE(CheckInvariant(t, i.name, Window{}, &violation, &error))
        << i.name << ": " << violation << error;
  }
}

// A point `metres` from `eye` at `yaw_deg` towards the character's left of `forward`, level.
void Around(const float eye[3], const float forward[3], const float left[3], double yaw_deg,
            double metres, float out[3]) {
  const double a = yaw_deg * 0.017453292519943295;
  for (int k = 0; k < 3; ++k)
    out[k] = eye[k] + static_cast<float>(metres * (std::cos(a) * forward[k] + std::sin(a) * left[k]));
}

constexpr float kForward[3] = {0, 0, 1}, kLeft[3] = {1, 0, 0};  // the built-in character's

TEST(MeasuresOnEnliven, ATargetToTheLeftTurnsTheHeadPartWayAndHoldsTheGaze) {
  for (double fps : {30.0, 144.0}) {
    SCOPED_TRACE(fps);
    CharacterFixture f;
    LiveTrace live(f.context(), f.rig(), f.Create(7));
    live.Run(0.5, fps);
    float eye[3], target[3];
    live.EyeOrigin(eye);
    Around(eye, kForward, kLeft, 40.0, 2.0, target);
    live.SetTarget(target);
    live.Run(6.0, fps);
    const CharacterTrace& t = live.trace();
    // Freedman & Sparks: past 20 deg the head takes part of the shift, the eyes the rest.
    const double head = Mean(Values(t, Spec("head_yaw_deg"), Window{3.0, -1}));
    EXPECT_GT(head, 20.0);
    EXPECT_LT(head, 40.0);
    EXPECT_GT(Scalar(t, Spec("gaze_on_target"), Window{0.5, -1}), 0.8);
    EXPECT_LT(Mean(Values(t, Spec("gaze_target_error_deg"), Window{2.0, -1})), 0.5);
    // The eyes carry the rest, to the same side.
    EXPECT_GT(Mean(Values(t, Spec("eye_yaw_deg"), Window{3.0, -1})), 5.0);
    ExpectInvariantsHold(t);
  }
}

// The continuity scenario of docs/gaze.md: wander, a target, a jump, a bird flying past at
// 8 m/s, clear, a target behind the head, one very near, clear; then a target circling the
// head. No frame rate makes the head flip, pass its limits or its speed.
TEST(MeasuresOnEnliven, TheGazeKeepsItsInvariantsThroughJumpsABirdAndATargetBehind) {
  for (double fps : {30.0, 144.0}) {
    SCOPED_TRACE(fps);
    CharacterFixture f;
    LiveTrace live(f.context(), f.rig(), f.Create(21));
    live.Run(2.0, fps);
    float eye[3];
    live.EyeOrigin(eye);
    const float a[3] = {eye[0] + 1.5f, eye[1] + 0.3f, eye[2] + 1.0f};
    live.SetTarget(a);
    live.Run(2.0, fps);
    const float b[3] = {eye[0] - 1.5f, eye[1] - 0.5f, eye[2] + 1.0f};
    live.SetTarget(b);
    live.Run(2.0, fps);
    for (int i = 0; i < static_cast<int>(3 * fps); ++i) {
      const float bird[3] = {eye[0] + static_cast<float>(-4.0 + 8.0 * i / fps), eye[1] + 1.0f,
                             eye[2] + 3.0f};
      live.SetTarget(bird);
      live.Run(1.0 / fps, fps);
    }
    live.ClearTarget();
    live.Run(2.0, fps);
    const float behind[3] = {eye[0] + 0.3f, eye[1], eye[2] - 2.0f};
    live.SetTarget(behind);
    live.Run(2.0, fps);
    const float near[3] = {eye[0] + 0.05f, eye[1], eye[2] + 0.15f};
    live.SetTarget(near);
    live.Run(2.0, fps);
    live.ClearTarget();
    live.Run(1.0, fps);
    for (int i = 0; i < static_cast<int>(12 * fps); ++i) {  // round the head at 90 deg/s
      float circling[3];
      Around(eye, kForward, kLeft, 90.0 * i / fps, 1.0, circling);
      live.SetTarget(circling);
      live.Run(1.0 / fps, fps);
    }
    ExpectInvariantsHold(live.trace());
  }
}

TEST(MeasuresOnEnliven, FatigueClosesTheEyesPastThePerclosThreshold) {
  double perclos[2], rate[2], reopen[2];
  for (int tired = 0; tired < 2; ++tired) {
    CharacterFixture f;
    enl_affect_desc affect = ENL_AFFECT_DESC_DEFAULT;
    affect.fatigue_rise_s = 1.0f;  // a time-lapse of a long day, as the demo does
    ASSERT_EQ(enl_context_set_affect_desc(f.context(), &affect), ENL_OK);
    LiveTrace live(f.context(), f.rig(), f.Create(13));
    live.SetState(ENL_STATE_FATIGUE, tired ? 1.0f : 0.0f);
    live.Run(130.0, 30.0);
    const Window settled{10.0, -1};
    perclos[tired] = Scalar(live.trace(), Spec("perclos"), settled);
    rate[tired] = Scalar(live.trace(), Spec("blinks_per_minute"), settled);
    reopen[tired] = Mean(Values(live.trace(), Spec("blink_reopen_ms"), settled));
  }
  // P80 past 10 %, the drowsiness threshold (VSS 2012: 6.1 % alert, 10.5 % at the first
  // microsleep); at rest well under the alert baseline.
  EXPECT_GT(perclos[1], 0.10);
  EXPECT_LT(perclos[0], 0.061);
  EXPECT_GT(perclos[1], perclos[0] + 0.05);
  // Tired people blink more and reopen more slowly (Eur Neurol 2003; Caffier 2003).
  EXPECT_GT(rate[1], 1.3 * rate[0]);
  EXPECT_GT(reopen[1], 1.5 * reopen[0]);
}

TEST(MeasuresOnEnliven, EachEmotionsPrototypeDominatesTheFaceItShows) {
  const int emotions[] = {ENL_EMOTION_JOY,      ENL_EMOTION_SADNESS,  ENL_EMOTION_ANGER,
                          ENL_EMOTION_FEAR,     ENL_EMOTION_SURPRISE, ENL_EMOTION_DISGUST,
                          ENL_EMOTION_CONTEMPT};
  for (int shown : emotions) {
    SCOPED_TRACE(enl_emotion_name(shown));
    CharacterFixture f;
    const enl_character c = f.Create(3);
    // Eyes held still: the lids and eyeWide then show the face alone.
    ASSERT_EQ(enl_character_set_gaze_wander(f.context(), c, 0.0f, 1.0f), ENL_OK);
    LiveTrace live(f.context(), f.rig(), c);
    live.SetEmotion(shown, 1.0f);
    live.Run(3.0, 60.0);
    const Window risen{1.5, -1};
    // Its own prototype stands out of the face; no other's does.
    for (int other : emotions) {
      const double margin = Mean(Values(live.trace(), EmotionSpec("emotion_margin", other), risen));
      if (other == shown) {
        EXPECT_GT(margin, 0.1);
      } else {
        EXPECT_LT(margin, 0.0) << enl_emotion_name(other);
      }
    }
    if (shown == ENL_EMOTION_JOY) {
      const double joy = Mean(Values(live.trace(), EmotionSpec("emotion_score", shown), risen));
      for (int other : emotions) {
        if (other == shown) continue;
        EXPECT_GT(joy, Mean(Values(live.trace(), EmotionSpec("emotion_score", other), risen)) + 0.1)
            << enl_emotion_name(other);
      }
    }
  }
}

TEST(MeasuresOnEnliven, PainScoresOnThePspiScale) {
  double pspi[2];
  for (int hurt = 0; hurt < 2; ++hurt) {
    CharacterFixture f;
    LiveTrace live(f.context(), f.rig(), f.Create(4));
    live.SetState(ENL_STATE_PAIN, hurt ? 1.0f : 0.0f);
    live.Run(8.0, 60.0);
    pspi[hurt] = Mean(Values(live.trace(), Spec("pspi"), Window{3.0, -1}));
  }
  // Pain 1 is PSPI 16 of 16 on the default profile (Prkachin & Solomon 2008's range).
  EXPECT_GT(pspi[1], 14.0);
  EXPECT_LT(pspi[0], 1.0);
}

// Ten minutes of a resting character, measured from its pose against the published figures.
TEST(MeasuresOnEnliven, ALongIdleRunBlinksBreathesAndLooksAroundAsPeopleDo) {
  CharacterFixture f;
  const enl_character c = f.Create(11, 15.0f);
  ASSERT_EQ(enl_character_set_breathing(f.context(), c, 15.0f, 1.0f), ENL_OK);
  LiveTrace live(f.context(), f.rig(), c);
  live.Run(600.0, 30.0);
  const CharacterTrace& t = live.trace();
  // Blinks in primary gaze: 8-21/min (95 % range, Doughty 2001); none of them a wink.
  const double blinks = Scalar(t, Spec("blinks_per_minute"));
  EXPECT_GE(blinks, 8.0);
  EXPECT_LE(blinks, 21.0);
  EXPECT_EQ(Scalar(t, Spec("winks")), 0.0);
  // A spontaneous blink closes in about 66 ms and reopens about twice as slowly (search-coil
  // study; Trutoiu 2011), some 300-400 ms in all at most.
  const double close = Mean(Values(t, Spec("blink_close_ms")));
  const double reopen = Mean(Values(t, Spec("blink_reopen_ms")));
  EXPECT_GT(close, 45.0);
  EXPECT_LT(close, 100.0);
  EXPECT_GT(reopen, 1.5 * close);
  EXPECT_LT(Mean(Values(t, Spec("blink_duration_ms"))), 400.0);
  // The lids are open: P80 far under the alert 6.1 % (VSS 2012).
  EXPECT_LT(Scalar(t, Spec("perclos")), 0.03);
  // Breathing at the rate set, inhaling faster than exhaling (TI/TT 0.37, I:E 1:1.65,
  // HUMAN_DATA 4; docs/breathing.md's 1:1.4-1:2.0).
  EXPECT_NEAR(Scalar(t, Spec("breaths_per_minute")), 15.0, 0.5);
  const double ie = Scalar(t, Spec("ie_ratio"));
  EXPECT_GT(ie, 1.0 / 2.0);
  EXPECT_LT(ie, 1.0 / 1.4);
  // The eyes wander at the drive's 1/s; at 30 fps the smallest (under a degree or two, too
  // slow across a frame to pass 50 deg/s) go unseen. Most are small (Malinov 2000: 83 %
  // under 15 deg).
  const double saccades = Scalar(t, Spec("saccades_per_second"));
  EXPECT_GT(saccades, 0.6);
  EXPECT_LT(saccades, 1.2);
  EXPECT_LT(Mean(Values(t, Spec("saccade_amplitude_deg"))), 15.0);
  ExpectInvariantsHold(t);
}

// The same seed at 30 and 144 fps blinks at the same moments (docs/blinking.md): the
// measures, interpolating between frames, see the same blinks with the same shape.
TEST(MeasuresOnEnliven, ThirtyAnd144FpsMeasureTheSameBlinks) {
  std::vector<double> close[2], reopen[2], start[2];
  double rate[2];
  const double fps[2] = {30.0, 144.0};
  for (int k = 0; k < 2; ++k) {
    CharacterFixture f;
    LiveTrace live(f.context(), f.rig(), f.Create(17, 20.0f));
    live.Run(120.0, fps[k]);
    rate[k] = Scalar(live.trace(), Spec("blinks_per_minute"));
    close[k] = Values(live.trace(), Spec("blink_close_ms"));
    reopen[k] = Values(live.trace(), Spec("blink_reopen_ms"));
    std::string error;
    ASSERT_TRUE(Measure(live.trace(), Spec("blink_close_ms"), Window{}, nullptr, &start[k], &error)) << error;
  }
  EXPECT_NEAR(rate[0], rate[1], 0.5);  // one blink in two minutes
  // Blink by blink, the same start within under half a 30 fps frame (33 ms): a frame's
  // sampling moves a blink's start only where the curve bends between the samples.
  size_t matched = 0;
  for (double s : start[1])
    for (double r : start[0]) matched += std::fabs(r - s) < 0.015;
  EXPECT_GE(matched + 1, start[1].size()) << "of " << start[1].size() << " blinks";
  // The same shape: a 60-95 ms closing is two or three 30 fps frames, so its time agrees
  // within half a frame; the slower reopening closer.
  EXPECT_NEAR(Mean(close[0]), Mean(close[1]), 1000.0 / 60.0);
  EXPECT_NEAR(Mean(reopen[0]), Mean(reopen[1]), 10.0);
}

TEST(MeasuresOnEnliven, AWinkIsOneEyeAndNotABlink) {
  CharacterFixture f;
  const enl_character c = f.Create(5, 0.0001f);  // practically no spontaneous blinks
  LiveTrace live(f.context(), f.rig(), c);
  live.Run(1.0, 60.0);
  ASSERT_EQ(enl_character_request_wink(f.context(), c, ENL_EYE_RIGHT, 0.4f), ENL_OK);
  live.Run(2.0, 60.0);
  ASSERT_EQ(enl_character_request_blink(f.context(), c), ENL_OK);
  live.Run(2.0, 60.0);
  const CharacterTrace& t = live.trace();
  EXPECT_EQ(Scalar(t, Spec("winks")), 1.0);
  EXPECT_EQ(Scalar(t, Spec("winks", ENL_EYE_RIGHT)), 1.0);
  EXPECT_EQ(Scalar(t, Spec("winks", ENL_EYE_LEFT)), 0.0);
  EXPECT_NEAR(Scalar(t, Spec("blinks_per_minute")), 60.0 / 5.0, 1e-6);  // the blink alone
}

// A VRM 0.x model without eyeBlink morphs nor eye bones, facing -Z: the blink is read from
// the morphs its blink presets move (the binding report), the head's yaw in its own facing,
// and the eyes' angles say why they cannot be measured.
TEST(MeasuresOnEnliven, AVrmWithoutEyeBlinkMorphsStillShowsItsBlinksAndHeadTurn) {
  ENLIVEN_ASSETS(assets);
  CharacterFixture f;
  enl_rig rig{};
  const std::string path = enliven::test::Asset(assets, "Godette_vrm/Godette_vrm_v4.vrm").string();
  ASSERT_EQ(enl_rig_create_from_file(f.context(), path.c_str(), &rig), ENL_OK) << enl_last_error();
  const enl_character c = f.CreateOn(rig, 8, 15.0f);
  LiveTrace live(f.context(), rig, c);
  const RigInfo& info = live.trace().rig;
  ASSERT_GE(info.lids[0].morph, 0) << "no lid morph found";
  EXPECT_EQ(info.morph_names[static_cast<size_t>(info.lids[0].morph)], "blink_left") << info.lids[0].how;
  EXPECT_EQ(info.morph_names[static_cast<size_t>(info.lids[1].morph)], "blink_right") << info.lids[1].how;
  live.Run(1.0, 30.0);
  float eye[3], target[3];
  live.EyeOrigin(eye);
  const float forward[3] = {info.forward[0], info.forward[1], info.forward[2]};
  const float left[3] = {forward[2], 0.0f, -forward[0]};  // up x forward with +Y up
  Around(eye, forward, left, 50.0, 2.0, target);
  live.SetTarget(target);
  live.Run(179.0, 30.0);
  const CharacterTrace& t = live.trace();
  const double blinks = Scalar(t, Spec("blinks_per_minute"));
  EXPECT_GE(blinks, 8.0);
  EXPECT_LE(blinks, 21.0);
  const double head = Mean(Values(t, Spec("head_yaw_deg"), Window{5.0, -1}));
  EXPECT_GT(head, 15.0);
  EXPECT_LT(head, 50.0);
  std::vector<double> v;
  std::string error;
  EXPECT_FALSE(Measure(t, Spec("eye_yaw_deg", 0), Window{}, &v, nullptr, &error));
  EXPECT_NE(error.find("no eye bones"), std::string::npos) << error;
}

}  // namespace
}  // namespace enliven::scenario
