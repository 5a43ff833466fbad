// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Profiles: the JSON format feature by feature (and back through SaveProfileToJson), every
// kind of load error with its exact line, column and JSON pointer, then ProfileJob's
// contract (bad spans refused, nothing written, no allocation) and its overrides.
#include "enliven/mood/profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "support/allocation_counter.h"

#ifndef ENLIVEN_TEST_OUTPUT_DIR
#define ENLIVEN_TEST_OUTPUT_DIR "."
#endif

namespace enliven::mood {
namespace {

using animation::MorphChannel;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

Profile MustLoad(std::string_view text) {
  Profile p;
  ProfileError error;
  EXPECT_TRUE(LoadProfileFromJson(text, "test.json", &p, &error)) << FormatProfileError(error);
  return p;
}

ProfileError MustFail(std::string_view text) {
  Profile p;
  ProfileError error;
  EXPECT_FALSE(LoadProfileFromJson(text, "test.json", &p, &error));
  EXPECT_EQ(error.file, "test.json");
  return error;
}

ProfileOutput Eval(const Profile& p, const AffectState& s,
                   const ProfileOverrides* overrides = nullptr) {
  ProfileOutput out{};
  const ProfileOverrides* list[1] = {overrides};
  ProfileJob job;
  job.profile = &p;
  job.states = {&s, 1};
  job.outputs = {&out, 1};
  if (overrides != nullptr) job.overrides = list;
  EXPECT_TRUE(job.Run());
  return out;
}

// A state with one input set directly (pleasure/arousal/dominance are the effective ones).
AffectState With(ProfileInput input, float v, AffectState s = {}) {
  switch (input) {
    case ProfileInput::kFatigue:
      s.fatigue = v;
      break;
    case ProfileInput::kPain:
      s.pain = v;
      break;
    case ProfileInput::kPleasure:
      s.effective_pleasure = v;
      break;
    case ProfileInput::kArousal:
      s.effective_arousal = v;
      break;
    case ProfileInput::kDominance:
      s.effective_dominance = v;
      break;
    default:
      s.emotion[static_cast<int>(input) - 5] = v;
  }
  return s;
}

float Face(const ProfileOutput& o, MorphChannel c) { return o.Face(c); }

std::string Doc(const std::string& outputs, const std::string& extra = "") {
  return R"({"enliven_profile": 1, "outputs": {)" + outputs + "}" + extra + "}";
}

void ExpectError(const ProfileError& e, int line, int column, const std::string& key,
                 const std::string& message_part) {
  EXPECT_EQ(e.line, line) << FormatProfileError(e);
  EXPECT_EQ(e.column, column) << FormatProfileError(e);
  EXPECT_EQ(e.key, key) << FormatProfileError(e);
  EXPECT_NE(e.message.find(message_part), std::string::npos)
      << "\"" << e.message << "\" lacks \"" << message_part << "\"";
}

// ---- Names -------------------------------------------------------------------------------

TEST(ProfileNames, EveryInputAndOutputNameRoundTrips) {
  for (int i = 0; i < kProfileInputCount; ++i) {
    const auto input = static_cast<ProfileInput>(i);
    ASSERT_FALSE(ProfileInputName(input).empty());
    EXPECT_EQ(FindProfileInput(ProfileInputName(input)), input);
  }
  for (int e = 0; e < kEmotionCount; ++e)  // the emotions keep affect.h's names and order
    EXPECT_EQ(ProfileInputName(static_cast<ProfileInput>(5 + e)),
              EmotionName(static_cast<Emotion>(e)));
  for (int o = 0; o < kProfileOutputCount; ++o) {
    ASSERT_FALSE(ProfileOutputName(o).empty());
    EXPECT_EQ(FindProfileOutput(ProfileOutputName(o)), o);
    EXPECT_LE(ProfileOutputMin(o), ProfileOutputDefault(o));
    EXPECT_GE(ProfileOutputMax(o), ProfileOutputDefault(o));
  }
  EXPECT_EQ(ProfileOutputName(ProfileOutputIndex(MorphChannel::kMouthSmileLeft)), "mouthSmileLeft");
  EXPECT_EQ(ProfileOutputName(ProfileOutputIndex(ProfileDrive::kGazePitchOffsetDeg)),
            "gaze_pitch_offset_deg");
  EXPECT_EQ(kProfileInputCount, 13);
  EXPECT_EQ(kProfileDriveCount, 12);
  EXPECT_FALSE(FindProfileOutput("MouthSmileLeft"));  // exact names
  EXPECT_FALSE(FindProfileInput("Joy"));
  EXPECT_TRUE(ProfileOutputName(kProfileOutputCount).empty());
  EXPECT_TRUE(ProfileOutputName(-1).empty());
}

// ---- Format ------------------------------------------------------------------------------

TEST(ProfileJson, MinimalProfileKeepsEveryDefault) {
  for (const Profile& p : {Profile(), MustLoad(R"({"enliven_profile": 1})")}) {
    const ProfileOutput o = Eval(p, With(ProfileInput::kJoy, 1.0f));
    for (int c = 0; c < animation::kMorphChannelCount; ++c) EXPECT_EQ(o.face[c], 0.0f);
    for (int d = 0; d < kProfileDriveCount; ++d)
      EXPECT_EQ(o.drive[d], ProfileOutputDefault(ProfileOutputIndex(static_cast<ProfileDrive>(d))));
    EXPECT_EQ(o.Drive(ProfileDrive::kBreathingRate), 12.0f);
    EXPECT_EQ(o.blink_suppression[0], 0.0f);
    EXPECT_EQ(o.blink_suppression[1], 0.0f);
    EXPECT_EQ(p.term_count(), 0);
  }
}

// One document with every feature of the format.
constexpr std::string_view kEveryFeature = R"({
  // Comments are allowed, // and /* */.
  "enliven_profile": 1,
  "name": "every \"feature\"",
  "outputs": {
    "mouthSmileLeft": {
      "base": 0.1,
      "terms": [
        {"inputs": {"joy": 1.0}, "curve": [
          {"x": 0, "y": 0, "interpolation": "hermite", "out_tangent": 1.2},
          {"x": 1, "y": 0.8, "in_tangent": 0.4}], "combine": "add"},
        {"inputs": {"pleasure": 0.5, "relief": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"}
      ]
    },
    "jawOpen": {"terms": [{"inputs": {"surprise": 1},
                           "curve": [{"x": 0, "y": 0, "interpolation": "constant"}, [0.5, 0.7]]}]},
    "breathing_rate": {"base": 14, "terms": [{"inputs": {"arousal": 1}, "curve": [[-1, -2], [1, 8]]}]},
    "grip_tension": {"base": 0.3}
  },
  "blink_override": {"eyeSquintLeft": "blend", "eyeBlinkLeft": "block", "jawOpen": "none"}
})";

TEST(ProfileJson, ReadsEveryFeature) {
  const Profile p = MustLoad(kEveryFeature);
  EXPECT_EQ(p.name(), "every \"feature\"");
  const ProfileDesc& d = p.desc();
  const int smile = ProfileOutputIndex(MorphChannel::kMouthSmileLeft);
  const int jaw = ProfileOutputIndex(MorphChannel::kJawOpen);
  const int breathing = ProfileOutputIndex(ProfileDrive::kBreathingRate);
  EXPECT_EQ(d.outputs[smile].base, 0.1f);
  ASSERT_EQ(d.outputs[smile].terms.size(), 2u);
  const ProfileTermDesc& t0 = d.outputs[smile].terms[0];
  EXPECT_EQ(t0.combine, ProfileCombine::kAdd);
  ASSERT_EQ(t0.inputs.size(), 1u);
  EXPECT_EQ(t0.inputs[0].input, ProfileInput::kJoy);
  ASSERT_EQ(t0.curve.size(), 2u);
  EXPECT_EQ(t0.curve[0].interpolation, CurveInterpolation::kHermite);
  EXPECT_EQ(t0.curve[0].out_tangent, 1.2f);
  EXPECT_EQ(t0.curve[1].in_tangent, 0.4f);
  EXPECT_EQ(t0.curve[1].y, 0.8f);
  const ProfileTermDesc& t1 = d.outputs[smile].terms[1];
  EXPECT_EQ(t1.combine, ProfileCombine::kMax);
  ASSERT_EQ(t1.inputs.size(), 2u);
  EXPECT_EQ(t1.inputs[0].input, ProfileInput::kPleasure);  // document order
  EXPECT_EQ(t1.inputs[0].weight, 0.5f);
  EXPECT_EQ(t1.inputs[1].input, ProfileInput::kRelief);
  EXPECT_EQ(t1.curve[1].interpolation, CurveInterpolation::kLinear);  // short form
  EXPECT_EQ(d.outputs[jaw].terms[0].curve[0].interpolation, CurveInterpolation::kConstant);
  EXPECT_EQ(d.outputs[breathing].base, 14.0f);
  EXPECT_EQ(d.outputs[ProfileOutputIndex(ProfileDrive::kGripTension)].base, 0.3f);
  EXPECT_EQ(d.blink_override[static_cast<int>(MorphChannel::kEyeSquintLeft)],
            BlinkOverride::kBlend);
  EXPECT_EQ(d.blink_override[static_cast<int>(MorphChannel::kEyeBlinkLeft)], BlinkOverride::kBlock);
  EXPECT_EQ(d.blink_override[static_cast<int>(MorphChannel::kJawOpen)], BlinkOverride::kNone);
  EXPECT_EQ(p.term_count(), 4);
  EXPECT_EQ(p.TermOutput(p.TermIndex(smile, 1)), smile);
  EXPECT_EQ(p.TermIndex(smile, 2), -1);

  // And what it evaluates to. Joy 0.5: 0.1 + (1.2 x - 0.4 x^2) = 0.1 + 0.5 = 0.6, then max
  // with the relief term (0).
  EXPECT_NEAR(Face(Eval(p, With(ProfileInput::kJoy, 0.5f)), MorphChannel::kMouthSmileLeft), 0.6f,
              1e-5f);
  // Constant segment: 0 below x 0.5, 0.7 from it.
  EXPECT_EQ(Face(Eval(p, With(ProfileInput::kSurprise, 0.49f)), MorphChannel::kJawOpen), 0.0f);
  EXPECT_EQ(Face(Eval(p, With(ProfileInput::kSurprise, 0.5f)), MorphChannel::kJawOpen), 0.7f);
  // Breathing: 14 + the line from (-1, -2) to (1, 8): at arousal 0, +3.
  EXPECT_NEAR(Eval(p, {}).Drive(ProfileDrive::kBreathingRate), 17.0f, 1e-5f);
  EXPECT_NEAR(Eval(p, {}).Drive(ProfileDrive::kGripTension), 0.3f, 1e-6f);
}

TEST(ProfileJson, RoundTripsThroughSave) {
  for (const std::string_view text : {kEveryFeature, DefaultProfileJson()}) {
    const Profile a = MustLoad(text);
    const std::string saved = SaveProfileToJson(a.desc());
    const Profile b = MustLoad(saved);
    EXPECT_TRUE(a.desc() == b.desc()) << saved;
    EXPECT_EQ(SaveProfileToJson(b.desc()), saved);  // a fixed point
    // Same numbers out, for a spread of states.
    for (int i = 0; i < kProfileInputCount; ++i) {
      for (float v : {-1.0f, -0.3f, 0.25f, 0.7f, 1.0f}) {
        const AffectState s = With(static_cast<ProfileInput>(i), v);
        const ProfileOutput oa = Eval(a, s), ob = Eval(b, s);
        for (int c = 0; c < animation::kMorphChannelCount; ++c) EXPECT_EQ(oa.face[c], ob.face[c]);
        for (int d = 0; d < kProfileDriveCount; ++d) EXPECT_EQ(oa.drive[d], ob.drive[d]);
        EXPECT_EQ(oa.blink_suppression[0], ob.blink_suppression[0]);
        EXPECT_EQ(oa.blink_suppression[1], ob.blink_suppression[1]);
      }
    }
  }
  // The saved text is readable: shortest decimals, short keys where the key is plain.
  const std::string saved = SaveProfileToJson(MustLoad(kEveryFeature).desc());
  EXPECT_NE(saved.find("0.8"), std::string::npos);
  EXPECT_EQ(saved.find("0.800000"), std::string::npos);
  EXPECT_NE(saved.find("\"hermite\""), std::string::npos);
}

TEST(ProfileJson, ShortAndLongCurveFormsAreTheSame) {
  const Profile s = MustLoad(Doc(R"("jawOpen": {"terms": [{"inputs": {"fear": 1},
      "curve": [[0, 0.1], [0.4, 0.3], [1, 0.9]]}]})"));
  const Profile l = MustLoad(Doc(R"("jawOpen": {"terms": [{"inputs": {"fear": 1},
      "curve": [{"x": 0, "y": 0.1}, {"x": 0.4, "y": 0.3, "interpolation": "linear"},
                {"x": 1, "y": 0.9, "in_tangent": 0, "out_tangent": 0}]}]})"));
  EXPECT_TRUE(s.desc() == l.desc());
  for (int i = 0; i <= 20; ++i) {
    const AffectState st = With(ProfileInput::kFear, static_cast<float>(i) / 20.0f);
    EXPECT_EQ(Face(Eval(s, st), MorphChannel::kJawOpen), Face(Eval(l, st), MorphChannel::kJawOpen));
  }
  EXPECT_NEAR(Face(Eval(s, With(ProfileInput::kFear, 0.2f)), MorphChannel::kJawOpen), 0.2f, 1e-6f);
}

TEST(ProfileJson, AddAndMaxFoldInListedOrder) {
  // base 0.1; add 0.3 then max 0.2: max(0.4, 0.2) = 0.4.
  const Profile add_then_max = MustLoad(Doc(R"("jawOpen": {"base": 0.1, "terms": [
      {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.3]], "combine": "add"},
      {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.2]], "combine": "max"}]})"));
  // base 0.1; max 0.2 then add 0.3: max(0.1, 0.2) + 0.3 = 0.5.
  const Profile max_then_add = MustLoad(Doc(R"("jawOpen": {"base": 0.1, "terms": [
      {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.2]], "combine": "max"},
      {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.3]]}]})"));
  const AffectState joy = With(ProfileInput::kJoy, 1.0f);
  EXPECT_NEAR(Face(Eval(add_then_max, joy), MorphChannel::kJawOpen), 0.4f, 1e-6f);
  EXPECT_NEAR(Face(Eval(max_then_add, joy), MorphChannel::kJawOpen), 0.5f, 1e-6f);
  // Two "max" terms: the larger wins, they do not sum.
  const Profile two_max = MustLoad(Doc(R"("jawOpen": {"terms": [
      {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.6]], "combine": "max"},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"}]})"));
  const AffectState both = With(ProfileInput::kFear, 1.0f, joy);
  EXPECT_NEAR(Face(Eval(two_max, both), MorphChannel::kJawOpen), 0.6f, 1e-6f);
  const Profile two_add = MustLoad(Doc(R"("jawOpen": {"terms": [
      {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.6]]},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.3]]}]})"));
  EXPECT_NEAR(Face(Eval(two_add, both), MorphChannel::kJawOpen), 0.9f, 1e-6f);
}

TEST(ProfileJson, TermsReadAWeightedSumOfInputs) {
  // x = 0.5 joy - anger, through the identity on [-2, 2].
  const Profile p = MustLoad(Doc(R"("gaze_pitch_offset_deg": {"terms": [
      {"inputs": {"joy": 0.5, "anger": -1}, "curve": [[-2, -2], [2, 2]]}]})"));
  AffectState s = With(ProfileInput::kJoy, 1.0f);
  EXPECT_NEAR(Eval(p, s).Drive(ProfileDrive::kGazePitchOffsetDeg), 0.5f, 1e-6f);
  s = With(ProfileInput::kAnger, 0.8f, s);
  EXPECT_NEAR(Eval(p, s).Drive(ProfileDrive::kGazePitchOffsetDeg), -0.3f, 1e-6f);
}

TEST(ProfileJson, ReadsTheEffectivePadAndSanitisesInputs) {
  const Profile p = MustLoad(Doc(R"("gaze_pitch_offset_deg": {"terms": [
      {"inputs": {"pleasure": 1}, "curve": [[-5, -5], [5, 5]]}]})"));
  AffectState s;
  s.pleasure = 1.0f;  // the mood alone: not what the profile reads
  EXPECT_EQ(Eval(p, s).Drive(ProfileDrive::kGazePitchOffsetDeg), 0.0f);
  s.effective_pleasure = 0.25f;
  EXPECT_NEAR(Eval(p, s).Drive(ProfileDrive::kGazePitchOffsetDeg), 0.25f, 1e-6f);
  s.effective_pleasure = 7.0f;  // clamped to the input's range
  EXPECT_NEAR(Eval(p, s).Drive(ProfileDrive::kGazePitchOffsetDeg), 1.0f, 1e-6f);
  s.effective_pleasure = kNaN;  // reads as 0
  EXPECT_EQ(Eval(p, s).Drive(ProfileDrive::kGazePitchOffsetDeg), 0.0f);
  s.effective_pleasure = -kInf;
  EXPECT_EQ(Eval(p, s).Drive(ProfileDrive::kGazePitchOffsetDeg), 0.0f);
}

TEST(ProfileJson, OutputsAreClampedToTheirRanges) {
  const Profile p = MustLoad(Doc(R"(
      "jawOpen": {"base": 0.9, "terms": [{"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.5]]}]},
      "mouthFrownLeft": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0], [1, -0.5]]}]},
      "breathing_rate": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0], [1, 100]]}]},
      "gaze_pitch_offset_deg": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0], [1, -100]]}]},
      "blink_reopen_scale": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0], [1, -100]]}]},
      "grip_tension": {"terms": [{"inputs": {"joy": 1e30}, "curve": [[0, 0], [1, 5]]},
                                 {"inputs": {"joy": -1e30}, "curve": [[-1, -5], [0, 0]]}]})"));
  const ProfileOutput o = Eval(p, With(ProfileInput::kJoy, 1.0f));
  EXPECT_EQ(Face(o, MorphChannel::kJawOpen), 1.0f);
  EXPECT_EQ(Face(o, MorphChannel::kMouthFrownLeft), 0.0f);
  EXPECT_EQ(o.Drive(ProfileDrive::kBreathingRate), 40.0f);
  EXPECT_EQ(o.Drive(ProfileDrive::kGazePitchOffsetDeg), -30.0f);
  EXPECT_EQ(o.Drive(ProfileDrive::kBlinkReopenScale), 0.5f);
  EXPECT_NEAR(o.Drive(ProfileDrive::kGripTension), 0.2f, 1e-6f);  // 0.2 + 5 - 5
  EXPECT_NEAR(Face(Eval(p, With(ProfileInput::kJoy, 0.1f)), MorphChannel::kJawOpen), 0.95f, 1e-6f);
}

TEST(ProfileJson, BlinkOverrideFollowsVrmPerEye) {
  const std::string outputs = R"(
      "eyeSquintLeft": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0], [1, 1]]}]},
      "eyeSquintRight": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.5]]}]},
      "eyeBlinkLeft": {"terms": [{"inputs": {"pain": 1}, "curve": [[0, 0], [1, 1]]}]},
      "cheekSquintLeft": {"terms": [{"inputs": {"anger": 1}, "curve": [[0, 0], [1, 0.3]]}]},
      "browInnerUp": {"terms": [{"inputs": {"sadness": 1}, "curve": [[0, 0], [1, 1]]}]},
      "jawOpen": {"terms": [{"inputs": {"fear": 1}, "curve": [[0, 0], [1, 1]]}]})";
  const Profile p = MustLoad(Doc(outputs, R"(, "blink_override": {"eyeSquintLeft": "blend",
      "eyeSquintRight": "blend", "eyeBlinkLeft": "block", "cheekSquintLeft": "blend",
      "browInnerUp": "blend", "jawOpen": "none"})"));
  const auto left = [&](const AffectState& s) { return Eval(p, s).blink_suppression[0]; };
  const auto right = [&](const AffectState& s) { return Eval(p, s).blink_suppression[1]; };
  // blend: each eye sums the weights of its own side's channels, saturated.
  EXPECT_EQ(left({}), 0.0f);
  EXPECT_NEAR(left(With(ProfileInput::kJoy, 0.2f)), 0.2f, 1e-6f);
  EXPECT_NEAR(right(With(ProfileInput::kJoy, 0.2f)), 0.1f, 1e-6f);
  EXPECT_NEAR(left(With(ProfileInput::kJoy, 0.3f, With(ProfileInput::kAnger, 1.0f))), 0.6f, 1e-6f);
  EXPECT_NEAR(right(With(ProfileInput::kJoy, 0.3f, With(ProfileInput::kAnger, 1.0f))), 0.15f, 1e-6f);
  EXPECT_EQ(left(With(ProfileInput::kJoy, 1.0f)), 1.0f);
  EXPECT_NEAR(right(With(ProfileInput::kJoy, 1.0f)), 0.5f, 1e-6f);
  // A channel of neither side counts for both eyes.
  EXPECT_NEAR(left(With(ProfileInput::kSadness, 0.25f)), 0.25f, 1e-6f);
  EXPECT_NEAR(right(With(ProfileInput::kSadness, 0.25f)), 0.25f, 1e-6f);
  // none: ignored.
  EXPECT_EQ(left(With(ProfileInput::kFear, 1.0f)), 0.0f);
  // block: any weight > 0 suppresses its eye fully, whatever the blends say; not the other.
  EXPECT_EQ(left(With(ProfileInput::kPain, 0.001f)), 1.0f);
  EXPECT_EQ(right(With(ProfileInput::kPain, 0.001f)), 0.0f);
  EXPECT_EQ(left(With(ProfileInput::kPain, 0.001f, With(ProfileInput::kJoy, 0.1f))), 1.0f);
  // Overrides are read from the output weights, after clamping and overrides.
  ProfileOverrides ov;
  ASSERT_TRUE(ov.SetBase(ProfileOutputIndex(MorphChannel::kEyeSquintLeft), 0.25f));
  EXPECT_NEAR(Eval(p, {}, &ov).blink_suppression[0], 0.25f, 1e-6f);
  EXPECT_EQ(Eval(p, {}, &ov).blink_suppression[1], 0.0f);
}

// ---- Errors: exact positions -------------------------------------------------------------

TEST(ProfileErrors, UnknownTopLevelKey) {
  ExpectError(MustFail(R"({
  "enliven_profile": 1,
  "nmae": "x"
})"),
              3, 3, "/nmae", "unknown key \"nmae\" at the top level (did you mean \"name\"?)");
}

TEST(ProfileErrors, UnknownKeyInsideATerm) {
  ExpectError(MustFail(R"({
  "enliven_profile": 1,
  "outputs": {
    "jawOpen": {"terms": [
      {"inputs": {"joy": 1}, "combin": "max", "curve": [[0, 0], [1, 1]]}
    ]}
  }
})"),
              5, 30, "/outputs/jawOpen/terms/0/combin", "did you mean \"combine\"?");
}

TEST(ProfileErrors, UnknownOutputNameAfterCommentsAndEscapes) {
  // Comments holding quotes and braces, and a string with escaped quotes, do not move the
  // position.
  ExpectError(MustFail(R"({
  "enliven_profile": 1, "name": "a \"quoted\" } name // not a comment",
  "outputs": {
    // a comment with "quotes" and { braces }
    /* and a block "comment" ] */ "mouthSmileLeftt": {"base": 0.5}
  }
})"),
              5, 35, "/outputs/mouthSmileLeftt", "(did you mean \"mouthSmileLeft\"?)");
}

TEST(ProfileErrors, UnknownInputName) {
  const ProfileError e = MustFail(
      R"({"enliven_profile": 1, "outputs": {"jawOpen": {"terms": [{"inputs": {"joy": 1, "angr": 0.5}, "curve": [[0, 0]]}]}}})");
  ExpectError(e, 1, 80, "/outputs/jawOpen/terms/0/inputs/angr", "did you mean \"anger\"?");
}

TEST(ProfileErrors, WrongType) {
  ExpectError(MustFail(R"({
  "enliven_profile": 1,
  "outputs": {
    "breathing_rate": {
      "base": "fast"
    }
  }
})"),
              5, 15, "/outputs/breathing_rate/base", "must be a number, not a string");
  ExpectError(MustFail(R"({"enliven_profile": 1, "outputs": []})"), 1, 35, "/outputs",
              "must be an object, not an array");
  ExpectError(
      MustFail(Doc(R"("jawOpen": {"terms": [{"inputs": {"joy": true}, "curve": [[0, 0]]}]})")), 1,
      77, "/outputs/jawOpen/terms/0/inputs/joy", "a weight must be a number");
}

TEST(ProfileErrors, BadCurveNonIncreasingX) {
  ExpectError(MustFail(R"({
  "enliven_profile": 1,
  /* block comment: "outputs": { "x": 1 } */
  "outputs": {
    "mouthSmileLeft": {"terms": [{"inputs": {"joy": 1}, "curve": [
      {"x": 0, "y": 0},
      {"x": 0.5, "y": 0.4},
      {"x": 0.5, "y": 0.8}
    ]}]}
  }
})"),
              8, 13, "/outputs/mouthSmileLeft/terms/0/curve/2/x",
              "key 2: x 0.5 is not greater than the previous key's x 0.5");
  // Short form: the pointer names the x element of [x, y].
  ExpectError(
      MustFail(Doc(
          R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0], [1, 1], [1, 2]]}]})")),
      1, 108, "/outputs/jawOpen/terms/0/curve/2/0", "not greater");
}

TEST(ProfileErrors, OtherCurveErrors) {
  ExpectError(MustFail(Doc(R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": []}]})")), 1,
              90, "/outputs/jawOpen/terms/0/curve", "1 to 16 keys, not 0");
  ExpectError(
      MustFail(Doc(R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0, 1]]}]})")), 1,
      91, "/outputs/jawOpen/terms/0/curve/0", "[x, y], not 3 values");
  ExpectError(
      MustFail(Doc(R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": [{"x": 0}]}]})")), 1,
      91, "/outputs/jawOpen/terms/0/curve/0", "needs \"y\"");
  ExpectError(
      MustFail(Doc(
          R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": [{"x": 0, "y": 0, "slope": 1}]}]})")),
      1, 108, "/outputs/jawOpen/terms/0/curve/0/slope", "unknown key \"slope\" in a curve key");
  ExpectError(
      MustFail(Doc(
          R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0], {"x": 1, "y": 1, "interpolation": "hermite"}]}]})")),
      1, 116, "/outputs/jawOpen/terms/0/curve/1/interpolation", "the last key starts no segment");
  ExpectError(
      MustFail(Doc(
          R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": [{"x": 0, "y": 0, "interpolation": "cubic"}, [1, 1]]}]})")),
      1, 125, "/outputs/jawOpen/terms/0/curve/0/interpolation", "not \"cubic\"");
  ExpectError(
      MustFail(Doc(R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 1e300]]}]})")), 1,
      95, "/outputs/jawOpen/terms/0/curve/0/1", "out of the float range");
}

TEST(ProfileErrors, SyntaxError) {
  // nlohmann points at the last character it read: the closing quote of "terms".
  const ProfileError e = MustFail(R"({
  "enliven_profile": 1,
  "outputs": {
    "jawOpen": {"base": 0.1 "terms": []}
  }
})");
  ExpectError(e, 4, 35, "/outputs/jawOpen", "JSON syntax error: syntax error while parsing object");
  EXPECT_EQ(e.message.find("json.exception"), std::string::npos);
  // Missing value: the pointer is the member being read.
  ExpectError(MustFail("{\"enliven_profile\": 1,\n \"name\": }"), 2, 10, "/name", "syntax error");
  // Unterminated comment: one past the end of the text.
  ExpectError(MustFail("{\"enliven_profile\": 1} /* open"), 1, 31, "", "syntax error");
  ExpectError(MustFail(""), 1, 1, "", "syntax error");
}

TEST(ProfileErrors, DuplicateKey) {
  ExpectError(MustFail(R"({
  "enliven_profile": 1,
  "outputs": {
    "jawOpen": {"base": 0.1},
    "jawOpen": {"base": 0.2}
  }
})"),
              5, 5, "/outputs/jawOpen", "duplicate key \"jawOpen\" (first at line 4, column 5)");
  ExpectError(
      MustFail(
          Doc(R"("jawOpen": {"terms": [{"inputs": {"joy": 1, "joy": 2}, "curve": [[0, 0]]}]})")),
      1, 80, "/outputs/jawOpen/terms/0/inputs/joy",
      "duplicate key \"joy\" (first at line 1, column 70)");
}

TEST(ProfileErrors, ValueOutOfRangeAndBadValues) {
  ExpectError(MustFail(Doc(R"("jawOpen": {"base": 1.5})")), 1, 56, "/outputs/jawOpen/base",
              "base 1.5 is outside jawOpen's range [0, 1]");
  ExpectError(MustFail(Doc(R"("breathing_rate": {"base": 2})")), 1, 63,
              "/outputs/breathing_rate/base", "range [4, 40]");
  ExpectError(
      MustFail(Doc(
          R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0]], "combine": "min"}]})")),
      1, 111, "/outputs/jawOpen/terms/0/combine", "\"add\" or \"max\", not \"min\"");
  ExpectError(MustFail(Doc("", R"(, "blink_override": {"eyeSquintLeft": "soft"})")), 1, 75,
              "/blink_override/eyeSquintLeft", "not \"soft\"");
  ExpectError(MustFail(Doc("", R"(, "blink_override": {"grip_tension": "blend"})")), 1, 58,
              "/blink_override/grip_tension", "is a drive");
  ExpectError(MustFail(Doc("", R"(, "blink_override": {"eyeSqintLeft": "blend"})")), 1, 58,
              "/blink_override/eyeSqintLeft", "did you mean \"eyeSquintLeft\"?");
}

TEST(ProfileErrors, MissingKeysAndVersions) {
  // A term without a curve: at the term's '{'.
  ExpectError(MustFail(Doc(R"("jawOpen": {"terms": [{"inputs": {"joy": 1}}]})")), 1, 58,
              "/outputs/jawOpen/terms/0", "needs a \"curve\"");
  ExpectError(MustFail(Doc(R"("jawOpen": {"terms": [{"inputs": {}, "curve": [[0, 0]]}]})")), 1, 69,
              "/outputs/jawOpen/terms/0/inputs", "1 input or more");
  ExpectError(MustFail("{\"name\": \"x\"}"), 1, 1, "", "missing \"enliven_profile\"");
  ExpectError(MustFail("{\"enliven_profile\": 2}"), 1, 21, "/enliven_profile", "must be 1");
  ExpectError(MustFail("  [1, 2]"), 1, 3, "", "a profile is an object, not an array");
}

TEST(ProfileErrors, LoadFromFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(ENLIVEN_TEST_OUTPUT_DIR) / "profiles";
  fs::create_directories(dir);
  const std::string good = (dir / "good.json").string();
  const std::string bad = (dir / "bad.json").string();
  std::ofstream(good) << kEveryFeature;
  std::ofstream(bad) << "{\n  \"enliven_profile\": 1,\n  \"outptus\": {}\n}\n";
  Profile p;
  ProfileError error;
  ASSERT_TRUE(LoadProfileFromFile(good, &p, &error)) << FormatProfileError(error);
  EXPECT_EQ(p.name(), "every \"feature\"");
  EXPECT_FALSE(LoadProfileFromFile(bad, &p, &error));
  EXPECT_EQ(error.file, bad);
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 3);
  EXPECT_EQ(FormatProfileError(error),
            bad +
                ":3:3: /outptus: unknown key \"outptus\" at the top level (did you mean "
                "\"outputs\"?); expected enliven_profile, name, outputs or blink_override");
  EXPECT_FALSE(LoadProfileFromFile((dir / "missing.json").string(), &p, &error));
  EXPECT_EQ(error.line, 0);
  EXPECT_NE(error.message.find("cannot open"), std::string::npos);
  EXPECT_EQ(p.name(), "every \"feature\"");  // still the good one
}

TEST(ProfileErrors, FailedLoadLeavesThePreviousProfile) {
  Profile p = MustLoad(kEveryFeature);
  const ProfileDesc before = p.desc();
  const ProfileOutput out_before = Eval(p, With(ProfileInput::kJoy, 0.5f));
  // Fails late: after outputs were read, on the blink override.
  const std::string bad =
      Doc(R"("jawOpen": {"base": 0.5})", R"(, "blink_override": {"x": "blend"})");
  ProfileError error;
  EXPECT_FALSE(LoadProfileFromJson(bad, "bad.json", &p, &error));
  EXPECT_FALSE(LoadProfileFromJson("{", "bad.json", &p, &error));
  EXPECT_TRUE(p.desc() == before);
  const ProfileOutput out_after = Eval(p, With(ProfileInput::kJoy, 0.5f));
  EXPECT_EQ(Face(out_after, MorphChannel::kMouthSmileLeft),
            Face(out_before, MorphChannel::kMouthSmileLeft));
  EXPECT_EQ(Face(out_after, MorphChannel::kJawOpen), 0.0f);
  // A null error is allowed.
  EXPECT_FALSE(LoadProfileFromJson(bad, "bad.json", &p, nullptr));
}

TEST(ProfileErrors, CompileChecksADescriptionWithJsonPointers) {
  ProfileDesc d;
  Profile p;
  ProfileError error;
  const int jaw = ProfileOutputIndex(MorphChannel::kJawOpen);
  d.outputs[jaw].base = -0.1f;
  EXPECT_FALSE(Profile::Compile(d, &p, &error));
  EXPECT_EQ(error.key, "/outputs/jawOpen/base");
  d.outputs[jaw].base = 0.0f;
  ProfileTermDesc t;
  t.curve = {{0.0f, 0.0f}};
  d.outputs[jaw].terms = {t};
  EXPECT_FALSE(Profile::Compile(d, &p, &error));
  EXPECT_EQ(error.key, "/outputs/jawOpen/terms/0/inputs");
  d.outputs[jaw].terms[0].inputs = {{ProfileInput::kJoy, 1.0f}, {ProfileInput::kJoy, 2.0f}};
  EXPECT_FALSE(Profile::Compile(d, &p, &error));
  EXPECT_EQ(error.key, "/outputs/jawOpen/terms/0/inputs/joy");
  d.outputs[jaw].terms[0].inputs = {{ProfileInput::kJoy, kNaN}};
  EXPECT_FALSE(Profile::Compile(d, &p, &error));
  d.outputs[jaw].terms[0].inputs = {{ProfileInput::kJoy, 1.0f}};
  d.outputs[jaw].terms[0].curve = {{1.0f, 0.0f}, {0.0f, 1.0f}};
  EXPECT_FALSE(Profile::Compile(d, &p, &error));
  EXPECT_EQ(error.key, "/outputs/jawOpen/terms/0/curve/1");
  EXPECT_EQ(p.term_count(), 0);  // untouched
  d.outputs[jaw].terms[0].curve = {{0.0f, 0.0f}, {1.0f, 1.0f}};
  ASSERT_TRUE(Profile::Compile(d, &p, &error)) << FormatProfileError(error);
  EXPECT_NEAR(Face(Eval(p, With(ProfileInput::kJoy, 0.3f)), MorphChannel::kJawOpen), 0.3f, 1e-6f);
}

// ---- Overrides ---------------------------------------------------------------------------

TEST(ProfileOverridesTest, ChangeOnlyTheirEntry) {
  const Profile& p = DefaultProfile();
  const AffectState s = With(ProfileInput::kJoy, 0.6f, With(ProfileInput::kArousal, 0.5f));
  const ProfileOutput plain = Eval(p, s);

  const int breathing = ProfileOutputIndex(ProfileDrive::kBreathingRate);
  ProfileOverrides base;
  ASSERT_TRUE(base.SetBase(breathing, 15.0f));
  const ProfileOutput with_base = Eval(p, s, &base);
  EXPECT_NEAR(with_base.Drive(ProfileDrive::kBreathingRate),
              plain.Drive(ProfileDrive::kBreathingRate) + 3.0f, 1e-4f);

  const int smile = ProfileOutputIndex(MorphChannel::kMouthSmileLeft);
  const int term = p.TermIndex(smile, 0);  // the joy term
  ASSERT_GE(term, 0);
  ProfileOverrides curve;
  ASSERT_TRUE(curve.SetCurve(term, Curve::Constant(0.05f)));
  const ProfileOutput with_curve = Eval(p, s, &curve);
  EXPECT_LT(Face(with_curve, MorphChannel::kMouthSmileLeft),
            Face(plain, MorphChannel::kMouthSmileLeft) - 0.2f);

  for (int c = 0; c < animation::kMorphChannelCount; ++c) {
    EXPECT_EQ(with_base.face[c], plain.face[c]);
    if (c != smile) {
      EXPECT_EQ(with_curve.face[c], plain.face[c]) << ProfileOutputName(c);
    }
  }
  for (int d = 0; d < kProfileDriveCount; ++d) {
    if (d != static_cast<int>(ProfileDrive::kBreathingRate)) {
      EXPECT_EQ(with_base.drive[d], plain.drive[d]);
    }
    EXPECT_EQ(with_curve.drive[d], plain.drive[d]);
  }
  // The base override is still clamped to the range.
  ASSERT_TRUE(base.SetBase(breathing, 1000.0f));  // replaces, does not add an entry
  EXPECT_EQ(base.base_count, 1);
  EXPECT_EQ(Eval(p, s, &base).Drive(ProfileDrive::kBreathingRate), 40.0f);
}

TEST(ProfileOverridesTest, RefuseBadEntriesAndKeepTheirCapacity) {
  ProfileOverrides o;
  EXPECT_FALSE(o.SetBase(-1, 0.0f));
  EXPECT_FALSE(o.SetBase(kProfileOutputCount, 0.0f));
  EXPECT_FALSE(o.SetBase(0, kNaN));
  EXPECT_FALSE(o.SetCurve(-1, Curve()));
  for (int i = 0; i < kMaxProfileBaseOverrides; ++i) EXPECT_TRUE(o.SetBase(i, 0.5f));
  EXPECT_FALSE(o.SetBase(kMaxProfileBaseOverrides, 0.5f));
  EXPECT_TRUE(o.SetBase(0, 0.25f));  // replacing still works when full
  for (int i = 0; i < kMaxProfileCurveOverrides; ++i) EXPECT_TRUE(o.SetCurve(i, Curve()));
  EXPECT_FALSE(o.SetCurve(kMaxProfileCurveOverrides, Curve()));
  EXPECT_EQ(o.base_count, kMaxProfileBaseOverrides);
  EXPECT_EQ(o.curve_count, kMaxProfileCurveOverrides);
  o.Clear();
  EXPECT_EQ(o.base_count + o.curve_count, 0);
}

// ---- Job contract ------------------------------------------------------------------------

struct Batch {
  std::vector<AffectState> states;
  std::vector<ProfileOutput> outputs;
  explicit Batch(size_t n) : states(n), outputs(n) {
    for (size_t i = 0; i < n; ++i) {
      states[i] = With(ProfileInput::kJoy, static_cast<float>(i) / static_cast<float>(n));
      outputs[i].face[0] = -7.0f;  // sentinel: a refused job writes nothing
    }
  }
  ProfileJob Job(const Profile* p) { return {p, states, outputs, {}}; }
  bool Untouched() const {
    for (const ProfileOutput& o : outputs)
      if (o.face[0] != -7.0f) return false;
    return true;
  }
};

TEST(ProfileJobTest, RefusesNullProfile) {
  Batch b(3);
  EXPECT_FALSE(b.Job(nullptr).Validate());
  EXPECT_FALSE(b.Job(nullptr).Run());
  EXPECT_TRUE(b.Untouched());
}

TEST(ProfileJobTest, RefusesOutputsOfAnotherSize) {
  Batch b(3);
  ProfileJob job = b.Job(&DefaultProfile());
  job.outputs = std::span<ProfileOutput>(b.outputs).first(2);
  EXPECT_FALSE(job.Run());
  EXPECT_TRUE(b.Untouched());
}

TEST(ProfileJobTest, RefusesOverridesOfAnotherSize) {
  Batch b(3);
  ProfileJob job = b.Job(&DefaultProfile());
  const ProfileOverrides* two[2] = {nullptr, nullptr};
  job.overrides = two;
  EXPECT_FALSE(job.Run());
  EXPECT_TRUE(b.Untouched());
}

TEST(ProfileJobTest, RefusesOverridesOutsideTheProfile) {
  Batch b(3);
  const Profile small =
      MustLoad(Doc(R"("jawOpen": {"terms": [{"inputs": {"joy": 1}, "curve": [[0, 0]]}]})"));
  ProfileOverrides o;
  ASSERT_TRUE(o.SetCurve(1, Curve()));  // small has one term only
  const ProfileOverrides* list[3] = {nullptr, &o, nullptr};
  ProfileJob job = b.Job(&small);
  job.overrides = list;
  EXPECT_FALSE(job.Run());
  EXPECT_TRUE(b.Untouched());
  // A corrupted count or output index is refused too.
  ProfileOverrides broken;
  broken.base_count = kMaxProfileBaseOverrides + 1;
  list[1] = &broken;
  EXPECT_FALSE(job.Run());
  broken.base_count = 1;
  broken.base[0] = {static_cast<uint16_t>(kProfileOutputCount), 0.0f};
  EXPECT_FALSE(job.Run());
  EXPECT_TRUE(b.Untouched());
  // And an empty range is fine.
  EXPECT_TRUE((ProfileJob{&small, {}, {}, {}}).Run());
}

TEST(ProfileJobTest, BatchEqualsOneByOne) {
  Batch b(17);
  ProfileOverrides o;
  ASSERT_TRUE(o.SetBase(ProfileOutputIndex(MorphChannel::kJawOpen), 0.3f));
  std::vector<const ProfileOverrides*> list(b.states.size(), nullptr);
  list[5] = &o;
  ProfileJob job = b.Job(&DefaultProfile());
  job.overrides = list;
  ASSERT_TRUE(job.Run());
  for (size_t i = 0; i < b.states.size(); ++i) {
    const ProfileOutput one = Eval(DefaultProfile(), b.states[i], list[i]);
    for (int c = 0; c < animation::kMorphChannelCount; ++c)
      EXPECT_EQ(b.outputs[i].face[c], one.face[c]);
    for (int d = 0; d < kProfileDriveCount; ++d) EXPECT_EQ(b.outputs[i].drive[d], one.drive[d]);
    EXPECT_EQ(b.outputs[i].blink_suppression[0], one.blink_suppression[0]);
    EXPECT_EQ(b.outputs[i].blink_suppression[1], one.blink_suppression[1]);
  }
  EXPECT_EQ(b.outputs[5].Face(MorphChannel::kJawOpen), 0.3f);
}

TEST(ProfileJobTest, RunDoesNotAllocate) {
  Batch b(64);
  for (size_t i = 0; i < b.states.size(); ++i) {
    b.states[i] = With(ProfileInput::kPain, 0.5f, b.states[i]);
    b.states[i] = With(ProfileInput::kArousal, -0.5f, b.states[i]);
  }
  ProfileOverrides o;
  ASSERT_TRUE(o.SetBase(ProfileOutputIndex(ProfileDrive::kGripTension), 0.9f));
  ASSERT_TRUE(o.SetCurve(0, Curve::Linear(0.0f, 0.0f, 1.0f, 1.0f)));
  std::vector<const ProfileOverrides*> list(b.states.size(), &o);
  const Profile& p = DefaultProfile();  // loaded before the window
  ProfileJob job = b.Job(&p);
  job.overrides = list;
  {
    test::CountAllocations counter;
    const bool ok = job.Run() && job.Run();
    EXPECT_EQ(counter.count(), 0u);  // read before anything else can allocate
    EXPECT_TRUE(ok);
  }
  {  // The counter works: a container that allocates is seen.
    test::CountAllocations counter;
    std::vector<int> v(100);
    EXPECT_GE(counter.count(), 1u);
  }
}

// A failure while loading the built-in profile (memory ran out on first use) used to
// leave an empty profile behind for the rest of the process: every face blank. Now the
// call throws and the next one loads it. Needs a process in which nothing loaded it yet,
// as ctest runs each test; run in one binary after other tests, it skips.
TEST(DefaultProfile, AFailedFirstLoadIsRetriedNotKeptEmpty) {
  bool threw = false;
  {
    test::FailAllocation fail(1);
    try {
      (void)DefaultProfile();
    } catch (const std::bad_alloc&) {
      threw = true;
    }
    if (!fail.failed()) GTEST_SKIP() << "the built-in profile was already loaded in this process";
  }
  EXPECT_TRUE(threw);
  EXPECT_GT(DefaultProfile().term_count(), 20);
}

}  // namespace
}  // namespace enliven::mood
