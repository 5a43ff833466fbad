// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The scenario measures on traces built by hand, whose answers are known: blinks of known
// timing at 30 and 144 fps, a breath of known rate and I:E under noise, a head turned too
// fast, bad weights, saccades of known amplitude; and every measure that cannot be taken
// says why.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "measures.h"
#include "scenario/measure_helpers.h"
#include "trace.h"

namespace enliven::scenario {
namespace {

using test::Mean;
using test::Scalar;
using test::Spec;
using test::Values;

constexpr double kPi = 3.14159265358979323846;
constexpr float kDeg = 0.017453292519943295f;

// ---- Hand-made rigs and traces ----------------------------------------------------------

// A head on a neck on a chest (the root), two eyes in the head, a breastbone on the chest;
// the head, eyes and breastbone are driven (slots 0..3). Facing +Z, up +Y.
RigInfo HeadRig() {
  RigInfo rig;
  auto bone = [&](const char* name, const char* role, int32_t parent, float x, float y, float z,
                  int32_t slot) {
    RigBone b;
    b.name = name;
    b.role = role;
    b.parent = parent;
    b.driven_index = slot;
    b.translation[0] = x;
    b.translation[1] = y;
    b.translation[2] = z;
    rig.bones.push_back(b);
  };
  bone("Chest", "chest", -1, 0.0f, 1.3f, 0.0f, -1);
  bone("Neck", "neck", 0, 0.0f, 0.2f, 0.0f, -1);
  bone("Head", "head", 1, 0.0f, 0.1f, 0.0f, 0);
  bone("EyeL", "leftEye", 2, 0.03f, 0.06f, 0.08f, 1);
  bone("EyeR", "rightEye", 2, -0.03f, 0.06f, 0.08f, 2);
  bone("Breastbone", "breastbone", 0, 0.0f, 0.05f, 0.1f, 3);
  rig.driven = {2, 3, 4, 5};
  rig.morph_names = {"eyeBlinkLeft", "eyeBlinkRight", "jawOpen"};
  rig.face = {{"eyeBlinkLeft", 0}, {"eyeBlinkRight", 1}, {"jawOpen", 2}};
  rig.lids[0] = {0, 1.0f, "eyeBlinkLeft"};
  rig.lids[1] = {1, 1.0f, "eyeBlinkRight"};
  return rig;
}

glm::quat YawPitch(double yaw_deg, double pitch_deg) {
  // Yaw about up, then pitch about the turned side axis (a positive rotation about +X tips
  // +Z down, so pitch up is a negative one), as the look-at composes them.
  return glm::angleAxis(static_cast<float>(yaw_deg) * kDeg, glm::vec3(0, 1, 0)) *
         glm::angleAxis(-static_cast<float>(pitch_deg) * kDeg, glm::vec3(1, 0, 0));
}

void SetRotation(enl_bone_pose* p, const glm::quat& q) {
  p->rotation[0] = q.x;
  p->rotation[1] = q.y;
  p->rotation[2] = q.z;
  p->rotation[3] = q.w;
}

// What a test sets per frame, at time t.
struct Pose {
  float lid[2] = {0, 0};
  double head_yaw = 0, head_pitch = 0;
  double eye_yaw = 0, eye_pitch = 0;  // both eyes, in the head
  float breastbone_scale = 1.0f;
};

// A trace of HeadRig() at `fps` for `seconds`, posed by `pose(t)`.
CharacterTrace MakeTrace(double fps, double seconds, const std::function<Pose(double)>& pose) {
  CharacterTrace trace;
  trace.id = "synthetic";
  trace.rig = HeadRig();
  const int n = static_cast<int>(std::lround(seconds * fps)) + 1;
  for (int i = 0; i < n; ++i) {
    Frame f;
    f.time = i / fps;
    f.dt = i ? static_cast<float>(1.0 / fps) : 0.0f;
    const Pose p = pose(f.time);
    f.weights = {p.lid[0], p.lid[1], 0.0f};
    for (int32_t b : trace.rig.driven) {
      enl_bone_pose bp{};
      bp.bone_index = static_cast<uint32_t>(b);
      for (int k = 0; k < 3; ++k) {
        bp.translation[k] = trace.rig.bones[static_cast<size_t>(b)].translation[k];
        bp.scale[k] = 1.0f;
      }
      bp.rotation[3] = 1.0f;
      f.bones.push_back(bp);
    }
    SetRotation(&f.bones[0], YawPitch(p.head_yaw, p.head_pitch));
    SetRotation(&f.bones[1], YawPitch(p.eye_yaw, p.eye_pitch));
    SetRotation(&f.bones[2], YawPitch(p.eye_yaw, p.eye_pitch));
    f.bones[3].scale[2] = p.breastbone_scale;
    trace.frames.push_back(std::move(f));
  }
  return trace;
}

// ---- Blinks -------------------------------------------------------------------------------

// A lid closing at constant speed over close_s, held hold_s, reopening over reopen_s, from
// `base` to `peak`: the shape whose times the measures give exactly.
float Ramp(double t, double start, double close_s, double hold_s, double reopen_s, float base = 0,
           float peak = 1) {
  const double u = t - start;
  double c = 0;
  if (u <= 0) c = 0;
  else if (u < close_s) c = u / close_s;
  else if (u < close_s + hold_s) c = 1;
  else if (u < close_s + hold_s + reopen_s) c = 1 - (u - close_s - hold_s) / reopen_s;
  return base + (peak - base) * static_cast<float>(c);
}

struct BlinkSpec {
  double start, close_s, hold_s, reopen_s;
};
// Six blinks of different shapes in a minute, off the frame grid of both rates; and one
// wink of the left eye at 40 s that is not a blink.
const BlinkSpec kBlinks[] = {{3.013, 0.080, 0.020, 0.200}, {11.507, 0.060, 0.010, 0.140},
                             {19.731, 0.095, 0.015, 0.230}, {28.222, 0.070, 0.008, 0.160},
                             {47.371, 0.090, 0.030, 0.400}, {55.049, 0.066, 0.012, 0.150}};
constexpr double kWinkStart = 40.3;

CharacterTrace BlinkTrace(double fps) {
  return MakeTrace(fps, 60.0, [](double t) {
    Pose p;
    for (const BlinkSpec& b : kBlinks)
      for (int e = 0; e < 2; ++e) p.lid[e] = std::max(p.lid[e], Ramp(t, b.start, b.close_s, b.hold_s, b.reopen_s));
    p.lid[0] = std::max(p.lid[0], Ramp(t, kWinkStart, 0.08, 0.5, 0.2));
    return p;
  });
}

TEST(Measures, BlinksAreCountedAndTimedAlikeAt30And144Fps) {
  for (double fps : {30.0, 144.0}) {
    SCOPED_TRACE(fps);
    const CharacterTrace t = BlinkTrace(fps);
    // Six blinks in 60 s; the wink is one eye only.
    EXPECT_NEAR(Scalar(t, Spec("blinks_per_minute")), 6.0, 1e-9);
    EXPECT_EQ(Scalar(t, Spec("winks")), 1.0);
    EXPECT_EQ(Scalar(t, Spec("winks", 1)), 0.0);  // the right eye never winked
    EXPECT_NEAR(Scalar(t, Spec("blinks_per_minute", 0)), 7.0, 1e-9);  // the left eye: 6 + the wink
    const std::vector<double> close = Values(t, Spec("blink_close_ms"));
    const std::vector<double> reopen = Values(t, Spec("blink_reopen_ms"));
    const std::vector<double> duration = Values(t, Spec("blink_duration_ms"));
    std::vector<double> times;
    std::string error;
    ASSERT_TRUE(Measure(t, Spec("blink_close_ms"), Window{}, nullptr, &times, &error)) << error;
    ASSERT_EQ(close.size(), std::size(kBlinks));
    ASSERT_EQ(reopen.size(), std::size(kBlinks));
    ASSERT_EQ(duration.size(), std::size(kBlinks));
    // Interpolated between frames: within a frame at 30 fps (where a 66 ms closing is two
    // frames), within a quarter of one at 144 fps, wherever the blinks fall on the grid.
    const double frame_ms = 1000.0 / fps;
    const double tolerance_ms = fps < 100 ? frame_ms : 0.25 * frame_ms;
    for (size_t k = 0; k < std::size(kBlinks); ++k) {
      const BlinkSpec& b = kBlinks[k];
      EXPECT_NEAR(close[k], 1000 * b.close_s, tolerance_ms) << "blink " << k;
      EXPECT_NEAR(reopen[k], 1000 * b.reopen_s, tolerance_ms) << "blink " << k;
      EXPECT_NEAR(duration[k], 1000 * (b.close_s + b.hold_s + b.reopen_s), tolerance_ms)
          << "blink " << k;
      EXPECT_NEAR(times[k], b.start, tolerance_ms / 1000) << "blink " << k;
    }
  }
}

TEST(Measures, APartialBlinkFromLoweredLidsCountsAndTimesFromWhereTheLidsWere) {
  // Tired lids at 0.35; a blink that closes them to 0.75 only: past half closed, so a blink,
  // timed on its own rise (0.35 to 0.75), not from an open eye.
  const CharacterTrace t = MakeTrace(60.0, 20.0, [](double time) {
    Pose p;
    p.lid[0] = p.lid[1] = Ramp(time, 10.0, 0.08, 0.0, 0.2, 0.35f, 0.75f);
    return p;
  });
  EXPECT_NEAR(Scalar(t, Spec("blinks_per_minute")), 3.0, 1e-9);
  EXPECT_NEAR(Mean(Values(t, Spec("blink_close_ms"))), 80.0, 250.0 / 60.0);
  EXPECT_NEAR(Mean(Values(t, Spec("blink_reopen_ms"))), 200.0, 250.0 / 60.0);
  // The same lids never passing 0.5 (a partial blink to 0.45) are not a blink.
  const CharacterTrace shallow = MakeTrace(60.0, 20.0, [](double time) {
    Pose p;
    p.lid[0] = p.lid[1] = Ramp(time, 10.0, 0.08, 0.0, 0.2, 0.35f, 0.45f);
    return p;
  });
  EXPECT_EQ(Scalar(shallow, Spec("blinks_per_minute")), 0.0);
}

TEST(Measures, PerclosIsTheShareOfTimeTheLidsAreAtLeast80PercentClosed) {
  // Closed (0.9) from 10 s to 16 s of 60 s, half closed (0.6) from 30 s to 45 s.
  const CharacterTrace t = MakeTrace(30.0, 60.0, [](double time) {
    Pose p;
    const float c = time > 10.0 && time <= 16.0 ? 0.9f : time > 30.0 && time <= 45.0 ? 0.6f : 0.0f;
    p.lid[0] = p.lid[1] = c;
    return p;
  });
  EXPECT_NEAR(Scalar(t, Spec("perclos")), 0.1, 1e-6);
  EXPECT_NEAR(Scalar(t, Spec("perclos", -1, 0.5)), 21.0 / 60.0, 1e-6);
  EXPECT_NEAR(Scalar(t, Spec("perclos"), Window{0.0, 20.0}), 0.3, 1e-6);
}

// ---- Breathing ------------------------------------------------------------------------------

// A breath of `rate` per minute whose inhalation takes `ti` of the cycle, as the breastbone's
// forward scale (0.5 - 0.5 cos rising, then falling, as Enliven's waveform), plus `sway` of
// a breath of slow drift at 0.21 Hz (the chest's idle noise: 0.4 deg at 0.3 x 0.7 Hz against
// a breath's 1 deg) and `jitter` of a breath of frame-to-frame noise.
CharacterTrace BreathTrace(double fps, double rate, double ti, double seconds, double sway = 0,
                           double jitter = 0) {
  uint32_t state = 12345;
  auto random = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 16777216.0 - 0.5;
  };
  return MakeTrace(fps, seconds, [&](double t) {
    const double u = std::fmod(t * rate / 60.0 + 0.3, 1.0);
    const double lung = u < ti ? 0.5 - 0.5 * std::cos(kPi * u / ti)
                               : 0.5 + 0.5 * std::cos(kPi * (u - ti) / (1 - ti));
    const double noise = sway * std::sin(2 * kPi * 0.21 * t) + jitter * random();
    Pose p;
    p.breastbone_scale = static_cast<float>(1.0 + 0.04 * (lung + noise));
    return p;
  });
}

TEST(Measures, BreathRateAndIeRatioOfAKnownBreath) {
  for (double fps : {30.0, 144.0}) {
    SCOPED_TRACE(fps);
    // 15 breaths/min, I:E 1:2 (inhalation a third of the cycle).
    const CharacterTrace t = BreathTrace(fps, 15.0, 1.0 / 3.0, 120.0);
    EXPECT_NEAR(Scalar(t, Spec("breaths_per_minute")), 15.0, 0.1);
    EXPECT_NEAR(Scalar(t, Spec("ie_ratio")), 0.5, 0.02);
    // A window of 30 s, anywhere.
    EXPECT_NEAR(Scalar(t, Spec("breaths_per_minute"), Window{41.7, 71.7}), 15.0, 0.1);
  }
  // The resting figures of HUMAN_DATA 4: 13.2/min, TI/TT 0.37 (I:E 1:1.7).
  const CharacterTrace rest = BreathTrace(60.0, 13.2, 0.37, 180.0);
  EXPECT_NEAR(Scalar(rest, Spec("breaths_per_minute")), 13.2, 0.1);
  EXPECT_NEAR(Scalar(rest, Spec("ie_ratio")), 0.37 / 0.63, 0.02);
}

TEST(Measures, BreathsAreCountedThroughTheIdleNoise) {
  // A drift of 0.3 of a breath at 0.21 Hz, near the breathing's own 0.25 Hz where no filter
  // can part them, and 10 % of frame-to-frame jitter: every breath still counts once.
  for (double fps : {30.0, 144.0}) {
    SCOPED_TRACE(fps);
    const CharacterTrace t = BreathTrace(fps, 15.0, 1.0 / 3.0, 120.0, 0.3, 0.1);
    EXPECT_NEAR(Scalar(t, Spec("breaths_per_minute")), 15.0, 0.3);
    const CharacterTrace fast = BreathTrace(fps, 30.0, 0.4, 120.0, 0.3, 0.1);
    EXPECT_NEAR(Scalar(fast, Spec("breaths_per_minute")), 30.0, 0.5);
  }
}

// ---- Head and eyes --------------------------------------------------------------------------

TEST(Measures, HeadAndEyeAnglesAreMeasuredWithTheGazeStatesSigns) {
  // Head 30 deg to the character's left and 10 up; eyes 12 deg further left and 5 down.
  const CharacterTrace t = MakeTrace(30.0, 1.0, [](double) {
    Pose p;
    p.head_yaw = 30;
    p.head_pitch = 10;
    p.eye_yaw = 12;
    p.eye_pitch = -5;
    return p;
  });
  EXPECT_NEAR(Mean(Values(t, Spec("head_yaw_deg"))), 30.0, 1e-4);
  EXPECT_NEAR(Mean(Values(t, Spec("head_pitch_deg"))), 10.0, 1e-4);
  EXPECT_NEAR(Mean(Values(t, Spec("eye_yaw_deg", 0))), 12.0, 1e-4);
  EXPECT_NEAR(Mean(Values(t, Spec("eye_pitch_deg", 1))), -5.0, 1e-4);
  // The gaze: the head's turn and the eyes' added (not exactly 42 and 5: the pitch is taken
  // after the yaw, in the neck parent's frame).
  const double yaw = Mean(Values(t, Spec("gaze_yaw_deg")));
  const double pitch = Mean(Values(t, Spec("gaze_pitch_deg")));
  EXPECT_NEAR(yaw, 42.0, 1.5);
  EXPECT_NEAR(pitch, 5.0, 1.0);
  // An offset from rest read as channel expressions read it.
  MeasureSpec rot = Spec("bone");
  rot.channel = "head.rotY";
  const CharacterTrace turned = MakeTrace(30.0, 1.0, [](double) {
    Pose p;
    p.head_yaw = 25;
    return p;
  });
  EXPECT_NEAR(Mean(Values(turned, rot)), 25.0, 1e-3);
  rot.channel = "Breastbone.scaleZ";  // by the bone's own name
  EXPECT_NEAR(Mean(Values(turned, rot)), 1.0, 1e-6);
}

TEST(Measures, AHeadTurningFasterThanItsCapViolatesTheSpeedInvariant) {
  // A 60 deg turn in 0.15 s (400 deg/s, the cap is 200) at 2 s; a 150 deg/s one passes.
  auto turn = [](double speed) {
    return MakeTrace(60.0, 4.0, [speed](double t) {
      Pose p;
      p.head_yaw = std::clamp((t - 2.0) * speed, 0.0, 60.0);
      return p;
    });
  };
  std::string violation, error;
  EXPECT_FALSE(CheckInvariant(turn(400.0), "joint_speed_within_limits", Window{}, &violation, &error));
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_NE(violation.find("head yaw"), std::string::npos) << violation;
  EXPECT_NE(violation.find("t=2."), std::string::npos) << violation;
  EXPECT_NE(violation.find("400 deg/s"), std::string::npos) << violation;
  EXPECT_TRUE(CheckInvariant(turn(150.0), "joint_speed_within_limits", Window{}, &violation, &error))
      << violation << error;
  // The window decides: before the turn, it holds.
  EXPECT_TRUE(CheckInvariant(turn(400.0), "joint_speed_within_limits", Window{0.0, 1.9}, &violation,
                             &error))
      << violation;
  // Eyes jumping 40 deg in one 144 fps frame (5760 deg/s) are too fast as well.
  const CharacterTrace eyes = MakeTrace(144.0, 2.0, [](double t) {
    Pose p;
    p.eye_yaw = t > 1.0 ? 40.0 : 0.0;
    return p;
  });
  EXPECT_FALSE(CheckInvariant(eyes, "joint_speed_within_limits", Window{}, &violation, &error));
  EXPECT_NE(violation.find("left eye"), std::string::npos) << violation;
}

TEST(Measures, AHeadPastItsLimitOrFlippingIsCaught) {
  std::string violation, error;
  const CharacterTrace far = MakeTrace(30.0, 2.0, [](double t) {
    Pose p;
    p.head_yaw = t > 1.0 ? 70.0 : 62.0;  // the limit is 60, +3 tolerance
    return p;
  });
  EXPECT_FALSE(CheckInvariant(far, "head_within_limits", Window{}, &violation, &error));
  EXPECT_NE(violation.find("head yaw 70"), std::string::npos) << violation;
  EXPECT_TRUE(CheckInvariant(far, "head_within_limits", Window{0.0, 0.99}, &violation, &error))
      << violation;
  const CharacterTrace flip = MakeTrace(30.0, 2.0, [](double t) {
    Pose p;
    p.head_yaw = t > 1.0 ? -55.0 : 55.0;
    return p;
  });
  EXPECT_FALSE(CheckInvariant(flip, "no_flip", Window{}, &violation, &error));
  EXPECT_NE(violation.find("110 deg in one frame"), std::string::npos) << violation;
  EXPECT_TRUE(CheckInvariant(far, "no_flip", Window{}, &violation, &error)) << violation;
}

// Minimum-jerk position of a saccade (docs/gaze.md's profile): 10 s^3 - 15 s^4 + 6 s^5.
double MinimumJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10 - 15 * s + 6 * s * s);
}

TEST(Measures, SaccadesOfKnownAmplitudeAt30And144Fps) {
  // Five saccades with the main sequence's durations (25 ms + 2.4 ms/deg), alternating
  // direction, over 10 s.
  const double amplitude[5] = {4, 10, 15, 8, 20};
  const double start[5] = {1.013, 3.207, 5.555, 7.31, 8.9};
  for (double fps : {30.0, 144.0}) {
    SCOPED_TRACE(fps);
    const CharacterTrace t = MakeTrace(fps, 10.0, [&](double time) {
      Pose p;
      double yaw = 0;
      for (int k = 0; k < 5; ++k) {
        const double duration = 0.025 + 0.0024 * amplitude[k];
        yaw += (k % 2 ? -1 : 1) * amplitude[k] * MinimumJerk((time - start[k]) / duration);
      }
      p.eye_yaw = yaw;
      return p;
    });
    const std::vector<double> a = Values(t, Spec("saccade_amplitude_deg"));
    ASSERT_EQ(a.size(), 5u);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(a[k], amplitude[k], 0.05 * amplitude[k]) << k;
    EXPECT_NEAR(Scalar(t, Spec("saccades_per_second")), 0.5, 1e-9);
    if (fps > 100) {
      // A minimum-jerk peak is 1.875 x the mean speed; a 144 fps frame samples it closely.
      const std::vector<double> peak = Values(t, Spec("saccade_peak_speed_deg_s"));
      for (int k = 0; k < 5; ++k)
        EXPECT_NEAR(peak[k], 1.875 * amplitude[k] / (0.025 + 0.0024 * amplitude[k]),
                    0.12 * peak[k])
            << k;
    }
  }
}

// ---- Bad poses --------------------------------------------------------------------------------

TEST(Measures, BadWeightsAndRotationsBreakTheirInvariants) {
  CharacterTrace t = MakeTrace(30.0, 2.0, [](double) { return Pose{}; });
  std::string violation, error;
  for (const char* name : {"no_nan", "weights_in_range", "unit_rotations"})
    EXPECT_TRUE(CheckInvariant(t, name, Window{}, &violation, &error)) << name << ": " << violation;
  t.frames[31].weights[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(CheckInvariant(t, "no_nan", Window{}, &violation, &error));
  EXPECT_NE(violation.find("weight 'jawOpen' is nan"), std::string::npos) << violation;
  EXPECT_NE(violation.find("t=1.033"), std::string::npos) << violation;
  EXPECT_FALSE(CheckInvariant(t, "weights_in_range", Window{}, &violation, &error));
  EXPECT_TRUE(CheckInvariant(t, "no_nan", Window{1.1, -1}, &violation, &error)) << violation;
  t.frames[40].weights[0] = 1.2f;
  t.frames[41].bones[0].rotation[3] = 0.9f;  // no longer unit
  EXPECT_FALSE(CheckInvariant(t, "weights_in_range", Window{1.1, -1}, &violation, &error));
  EXPECT_NE(violation.find("eyeBlinkLeft' is 1.2"), std::string::npos) << violation;
  EXPECT_FALSE(CheckInvariant(t, "unit_rotations", Window{}, &violation, &error));
  EXPECT_NE(violation.find("Head"), std::string::npos) << violation;
  t.frames[50].bones[1].translation[1] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(CheckInvariant(t, "no_nan", Window{1.1, -1}, &violation, &error));
  EXPECT_NE(violation.find("bone 'EyeL' translation[1] is inf"), std::string::npos) << violation;
}

// ---- The face --------------------------------------------------------------------------------

TEST(Measures, TheWorstPainFaceScoresPspi16AndItsPrototypeWins) {
  CharacterTrace t = MakeTrace(30.0, 1.0, [](double) { return Pose{}; });
  const char* const channels[] = {"browDownLeft", "browDownRight", "cheekSquintLeft",
                                  "cheekSquintRight", "eyeSquintLeft", "eyeSquintRight",
                                  "noseSneerLeft", "noseSneerRight", "mouthUpperUpLeft",
                                  "mouthUpperUpRight", "mouthSmileLeft", "mouthSmileRight"};
  const float weights[] = {1.0f, 1.0f, 0.8f, 0.8f, 1.0f, 1.0f, 0.8f, 0.8f, 1.0f, 1.0f, 0.1f, 0.1f};
  for (size_t k = 0; k < std::size(channels); ++k) {
    const int32_t m = static_cast<int32_t>(t.rig.morph_names.size());
    t.rig.morph_names.push_back(channels[k]);
    t.rig.face.push_back({channels[k], m});
    for (Frame& f : t.frames) f.weights.push_back(weights[k]);
  }
  for (Frame& f : t.frames) f.weights[0] = f.weights[1] = 0.9f;  // lids closed (AU43)
  // Prkachin & Solomon's maximum: AU4 5 + max(AU6 4, AU7 5) + max(AU9 4, AU10 5) + AU43 1.
  EXPECT_NEAR(Mean(Values(t, Spec("pspi"))), 16.0, 1e-5);
  for (Frame& f : t.frames) f.weights[0] = 0.5f;  // one eye open: no AU43
  EXPECT_NEAR(Mean(Values(t, Spec("pspi"))), 15.0, 1e-5);
  // The pain face is not joy's: its smile is faint.
  MeasureSpec joy = Spec("emotion_margin");
  joy.emotion = "Joy";
  EXPECT_LT(Mean(Values(t, joy)), 0.0);
}

// ---- What cannot be measured says why ------------------------------------------------------

TEST(Measures, EachMeasureThatCannotBeTakenSaysWhy) {
  const CharacterTrace t = MakeTrace(30.0, 2.0, [](double) { return Pose{}; });
  CharacterTrace no_eyes = t;
  no_eyes.rig.bones[3].role = no_eyes.rig.bones[4].role = "";
  CharacterTrace no_lids = t;
  no_lids.rig.lids[0] = no_lids.rig.lids[1] = LidMorph{};
  std::vector<double> v;
  std::string error;
  auto fails = [&](const CharacterTrace& trace, MeasureSpec s, const char* says, Window w = {}) {
    error.clear();
    EXPECT_FALSE(Measure(trace, s, w, &v, nullptr, &error)) << s.name;
    EXPECT_NE(error.find(says), std::string::npos) << s.name << ": " << error;
  };
  MeasureSpec weight = Spec("weight");
  weight.channel = "mouthSmileLeft";
  fails(t, weight, "no morph target 'mouthSmileLeft'");
  fails(t, Spec("weight"), "needs a channel");
  fails(no_eyes, Spec("eye_yaw_deg", 0), "no eye bones");
  fails(no_eyes, Spec("gaze_on_target"), "no eye bones");
  fails(no_eyes, Spec("saccades_per_second"), "no eye bones");
  fails(t, Spec("gaze_on_target"), "no target");
  fails(no_lids, Spec("blinks_per_minute"), "shows no blink");
  fails(t, Spec("head_yaw_deg"), "no frames in the window", Window{5.0, 6.0});
  MeasureSpec emotion = Spec("emotion_score");
  emotion.emotion = "glee";
  fails(t, emotion, "unknown emotion 'glee'");
  emotion.emotion = "relief";
  fails(t, emotion, "relief has no facial prototype");
  emotion.emotion = "joy";
  fails(t, emotion, "binds no cheekSquintLeft");
  fails(t, Spec("pspi"), "browDownLeft");
  fails(t, Spec("grip_curl_deg", 0), "no finger joints on the left hand");
  fails(t, Spec("breaths_per_minute"), "does not move");
  fails(t, Spec("nonsense"), "unknown measure");
  fails(t, Spec("blinks_per_minute", 2), "side 2");
  MeasureSpec bone = Spec("bone");
  bone.channel = "tail.rotX";
  fails(t, bone, "no role nor bone named 'tail'");
  bone.channel = "head.twist";
  fails(t, bone, "unknown bone channel 'twist'");
  MeasureSpec input = Spec("input");
  input.channel = "hunger";
  fails(t, input, "unknown input 'hunger'");
  EXPECT_FALSE(MeasureSeries(t, Spec("blinks_per_minute"), &v, &error));
  EXPECT_NE(error.find("not a per-frame measure"), std::string::npos) << error;
  std::string violation;
  EXPECT_FALSE(CheckInvariant(no_eyes, "no_wander_saccade_while_target", Window{}, &violation, &error));
  EXPECT_NE(error.find("no eye bones"), std::string::npos) << error;
  EXPECT_TRUE(violation.empty());
  EXPECT_FALSE(CheckInvariant(t, "no_such_invariant", Window{}, &violation, &error));
  EXPECT_NE(error.find("unknown invariant"), std::string::npos) << error;
}

TEST(Measures, EveryMeasureAndInvariantIsListedWithASummary) {
  for (const MeasureInfo& m : MeasureNames()) {
    EXPECT_EQ(FindMeasure(m.name), &m);
    EXPECT_GT(std::string(m.summary).size(), 40u) << m.name;
  }
  for (const char* name : {"weight", "bone", "eyelid_closure", "head_yaw_deg", "gaze_target_error_deg",
                           "breath_signal", "grip_curl_deg", "emotion_score", "emotion_margin", "pspi",
                           "input", "blink_close_ms", "saccade_peak_speed_deg_s", "blinks_per_minute",
                           "winks", "perclos", "breaths_per_minute", "ie_ratio",
                           "saccades_per_second", "gaze_on_target"})
    EXPECT_NE(FindMeasure(name), nullptr) << name;
  for (const InvariantInfo& i : InvariantNames()) {
    EXPECT_EQ(FindInvariant(i.name), &i);
    EXPECT_GT(std::string(i.summary).size(), 40u) << i.name;
  }
  EXPECT_EQ(InvariantNames().size(), 7u);
}

}  // namespace
}  // namespace enliven::scenario
