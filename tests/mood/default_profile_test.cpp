// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The built-in profile, judged from ProfileJob's outputs for held affect states (made with
// MakeAffectState, so each emotion also pushes the effective PAD as it does in play):
// the FACS prototypes of HUMAN_DATA 5, the PSPI pain score, the fatigue signs of HUMAN_DATA
// 1 and the breathing and grip ranges the profile's comments promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "enliven/mood/profile.h"

namespace enliven::mood {
namespace {

using animation::MorphChannel;
using M = MorphChannel;

ProfileOutput Outputs(const AffectTargets& t) {
  const AffectState s = MakeAffectState(t);
  ProfileOutput out{};
  ProfileJob job{&DefaultProfile(), {&s, 1}, {&out, 1}, {}};
  EXPECT_TRUE(job.Run());
  return out;
}

AffectTargets EmotionAt(Emotion e, float v) {
  AffectTargets t;
  t.emotion[static_cast<int>(e)] = v;
  return t;
}

AffectTargets Calm() { return {}; }

float F(const ProfileOutput& o, M c) { return o.Face(c); }
float D(const ProfileOutput& o, ProfileDrive d) { return o.Drive(d); }

// PSPI from ARKit weights (HUMAN_DATA 5): AU = weight x 5; AU43 = 1 when the lid stays
// above 0.8 closed. The resting lid is max(eyeBlink, eyelid_baseline) (profile.h). Sides
// are averaged.
float Pspi(const ProfileOutput& o) {
  const auto au = [&](M l, M r) { return 5.0f * 0.5f * (F(o, l) + F(o, r)); };
  const float au4 = au(M::kBrowDownLeft, M::kBrowDownRight);
  const float au6 = au(M::kCheekSquintLeft, M::kCheekSquintRight);
  const float au7 = au(M::kEyeSquintLeft, M::kEyeSquintRight);
  const float au9 = au(M::kNoseSneerLeft, M::kNoseSneerRight);
  const float au10 = au(M::kMouthUpperUpLeft, M::kMouthUpperUpRight);
  const float baseline = D(o, ProfileDrive::kEyelidBaseline);
  const float lid = std::min(std::max(F(o, M::kEyeBlinkLeft), baseline),
                             std::max(F(o, M::kEyeBlinkRight), baseline));
  const float au43 = lid > 0.8f ? 1.0f : 0.0f;
  return au4 + std::max(au6, au7) + std::max(au9, au10) + au43;
}

TEST(DefaultProfile, LoadsWithTheSameLoaderAsAnyProfile) {
  Profile p;
  ProfileError error;
  ASSERT_TRUE(LoadProfileFromJson(DefaultProfileJson(), "default", &p, &error))
      << FormatProfileError(error);
  EXPECT_EQ(p.name(), "default");
  EXPECT_TRUE(p.desc() == DefaultProfile().desc());
  EXPECT_GT(DefaultProfile().term_count(), 50);
  // It carries its sources.
  for (const char* source : {"Prkachin & Solomon", "Sundelin 2013", "Caffier 2003", "VSS 2012",
                             "Tomashin 2025", "expressions.md"})
    EXPECT_NE(DefaultProfileJson().find(source), std::string_view::npos) << source;
}

TEST(DefaultProfile, CalmIsNeutral) {
  const ProfileOutput o = Outputs(Calm());
  for (int c = 0; c < animation::kMorphChannelCount; ++c)
    EXPECT_EQ(o.face[c], 0.0f) << ProfileOutputName(c);
  EXPECT_NEAR(D(o, ProfileDrive::kBreathingRate), 12.0f, 1.0f);
  EXPECT_EQ(D(o, ProfileDrive::kBlinkRateScale), 1.0f);
  EXPECT_EQ(D(o, ProfileDrive::kEyelidBaseline), 0.0f);
  EXPECT_EQ(D(o, ProfileDrive::kGripTension), 0.2f);
  EXPECT_EQ(D(o, ProfileDrive::kGazePitchOffsetDeg), 0.0f);
  EXPECT_EQ(o.blink_suppression[0], 0.0f);
  EXPECT_EQ(o.blink_suppression[1], 0.0f);
}

TEST(DefaultProfile, JoyShowsTheDuchenneSmile) {
  const ProfileOutput o = Outputs(EmotionAt(Emotion::kJoy, 1.0f));
  EXPECT_GE(F(o, M::kMouthSmileLeft), 0.6f);
  EXPECT_GE(F(o, M::kMouthSmileRight), 0.6f);
  EXPECT_GE(F(o, M::kCheekSquintLeft), 0.4f);
  EXPECT_GE(F(o, M::kCheekSquintRight), 0.4f);
  // A little joy already shows (the ease-out), and more joy shows more.
  const float quarter = F(Outputs(EmotionAt(Emotion::kJoy, 0.25f)), M::kMouthSmileLeft);
  const float half = F(Outputs(EmotionAt(Emotion::kJoy, 0.5f)), M::kMouthSmileLeft);
  EXPECT_GT(quarter, 0.2f);
  EXPECT_GT(half, quarter);
  EXPECT_GT(F(o, M::kMouthSmileLeft), half);
}

// Each emotion at 1: its prototype channels (HUMAN_DATA 5 on the ARKit table) are each
// larger than every other face channel.
struct Prototype {
  Emotion emotion;
  std::vector<M> channels;
};

TEST(DefaultProfile, EachEmotionsPrototypeDominates) {
  const std::vector<Prototype> prototypes = {
      {Emotion::kJoy,
       {M::kCheekSquintLeft, M::kCheekSquintRight, M::kMouthSmileLeft, M::kMouthSmileRight}},
      {Emotion::kSadness,
       {M::kBrowInnerUp, M::kBrowDownLeft, M::kBrowDownRight, M::kMouthFrownLeft,
        M::kMouthFrownRight}},
      {Emotion::kAnger,
       {M::kBrowDownLeft, M::kBrowDownRight, M::kEyeWideLeft, M::kEyeWideRight, M::kEyeSquintLeft,
        M::kEyeSquintRight, M::kMouthPressLeft, M::kMouthPressRight}},
      {Emotion::kFear,
       {M::kBrowInnerUp, M::kBrowOuterUpLeft, M::kBrowOuterUpRight, M::kBrowDownLeft,
        M::kBrowDownRight, M::kEyeWideLeft, M::kEyeWideRight, M::kMouthStretchLeft,
        M::kMouthStretchRight, M::kJawOpen}},
      {Emotion::kSurprise,
       {M::kBrowInnerUp, M::kBrowOuterUpLeft, M::kBrowOuterUpRight, M::kEyeWideLeft,
        M::kEyeWideRight, M::kJawOpen}},
      {Emotion::kDisgust,
       {M::kNoseSneerLeft, M::kNoseSneerRight, M::kMouthFrownLeft, M::kMouthFrownRight,
        M::kMouthLowerDownLeft, M::kMouthLowerDownRight}},
      {Emotion::kContempt, {M::kMouthSmileLeft, M::kMouthDimpleLeft}},
  };
  for (const Prototype& p : prototypes) {
    const ProfileOutput o = Outputs(EmotionAt(p.emotion, 1.0f));
    float weakest = 1.0f;
    for (M c : p.channels) weakest = std::min(weakest, F(o, c));
    EXPECT_GE(weakest, 0.2f) << EmotionName(p.emotion);  // visible: FACS A or more
    for (int c = 0; c < animation::kMorphChannelCount; ++c) {
      if (std::find(p.channels.begin(), p.channels.end(), static_cast<M>(c)) != p.channels.end())
        continue;
      EXPECT_LT(o.face[c], weakest) << EmotionName(p.emotion) << ": " << ProfileOutputName(c);
    }
  }
}

TEST(DefaultProfile, ContemptIsOneSided) {
  const ProfileOutput o = Outputs(EmotionAt(Emotion::kContempt, 1.0f));
  EXPECT_GE(F(o, M::kMouthSmileLeft), 0.2f);
  EXPECT_GE(F(o, M::kMouthDimpleLeft), 0.2f);
  EXPECT_LT(F(o, M::kMouthSmileRight), 0.02f);
  EXPECT_LT(F(o, M::kMouthDimpleRight), 0.02f);
  EXPECT_GT(F(o, M::kMouthSmileLeft) - F(o, M::kMouthSmileRight), 0.2f);
}

TEST(DefaultProfile, PainFollowsPspi) {
  AffectTargets t;
  t.pain = 1.0f;
  const ProfileOutput worst = Outputs(t);
  EXPECT_GE(D(worst, ProfileDrive::kEyelidBaseline), 0.85f);
  EXPECT_GE(Pspi(worst), 10.0f);
  EXPECT_NEAR(Pspi(worst), 16.0f, 0.5f);  // pain 1 is PSPI 16 of 16 (affect.h)
  EXPECT_LE(Pspi(Outputs(Calm())), 1.0f);
  // In between it rises with pain, near 16 x pain (AU43 joins only when the eyes shut).
  float previous = Pspi(Outputs(Calm()));
  for (float pain : {0.25f, 0.5f, 0.75f}) {
    t.pain = pain;
    const float pspi = Pspi(Outputs(t));
    EXPECT_GT(pspi, previous) << pain;
    EXPECT_NEAR(pspi, 16.0f * pain, 2.0f) << pain;
    previous = pspi;
  }
  // The closed, squeezed eyes suppress the procedural blink.
  EXPECT_EQ(worst.blink_suppression[0], 1.0f);
  EXPECT_EQ(worst.blink_suppression[1], 1.0f);
}

TEST(DefaultProfile, FatigueDroopsTheLidsAndSlowsTheEyes) {
  AffectTargets t;
  const ProfileOutput rested = Outputs(t);
  t.fatigue = 1.0f;
  const ProfileOutput tired = Outputs(t);
  EXPECT_GE(D(tired, ProfileDrive::kEyelidBaseline), 0.3f);
  EXPECT_LT(D(tired, ProfileDrive::kEyelidBaseline), 0.8f);  // droopy, not shut
  EXPECT_GT(D(tired, ProfileDrive::kBlinkRateScale), D(rested, ProfileDrive::kBlinkRateScale));
  EXPECT_NEAR(D(tired, ProfileDrive::kBlinkRateScale), 1.5f, 0.01f);
  EXPECT_GT(D(tired, ProfileDrive::kBlinkReopenScale), 1.5f);
  EXPECT_LT(D(tired, ProfileDrive::kSaccadeRateScale), D(rested, ProfileDrive::kSaccadeRateScale));
  EXPECT_LE(D(tired, ProfileDrive::kGazePitchOffsetDeg), -8.0f);  // looks down
  EXPECT_GT(F(tired, M::kBrowInnerUp), 0.0f);
  EXPECT_GT(F(tired, M::kMouthFrownLeft), 0.0f);  // drooping corners
  // PERCLOS: long closures of >= 1 s alone hold the eyes shut >= 10 % of each minute when
  // exhausted (VSS 2012's threshold), and there are none when rested.
  EXPECT_GE(D(tired, ProfileDrive::kLongClosurePerMin) * 1.0f / 60.0f, 0.10f);
  EXPECT_EQ(D(rested, ProfileDrive::kLongClosurePerMin), 0.0f);
  t.fatigue = 0.5f;
  EXPECT_LT(D(Outputs(t), ProfileDrive::kLongClosurePerMin), 1.0f);  // only when exhausted
}

TEST(DefaultProfile, BreathingRisesWithArousalPainAndExhaustion) {
  AffectTargets t;
  t.arousal = 1.0f;
  EXPECT_GE(D(Outputs(t), ProfileDrive::kBreathingRate), 18.0f);
  EXPECT_LE(D(Outputs(t), ProfileDrive::kBreathingRate), 21.0f);
  t = {};
  t.pain = 1.0f;
  EXPECT_GE(D(Outputs(t), ProfileDrive::kBreathingRate), 18.0f);
  t = {};
  t.fatigue = 1.0f;
  EXPECT_GE(D(Outputs(t), ProfileDrive::kBreathingRate), 18.0f);
  t = {};
  t.arousal = -1.0f;  // deeply calm: slower than rest
  EXPECT_LT(D(Outputs(t), ProfileDrive::kBreathingRate), 12.0f);
  // Everything at once stays within the breathing drive (maximal exercise is 36 +- 9).
  t = {};
  t.arousal = t.pain = t.fatigue = 1.0f;
  EXPECT_LE(D(Outputs(t), ProfileDrive::kBreathingRate), 40.0f);
  // Relief deepens the breath (a sigh).
  EXPECT_GT(D(Outputs(EmotionAt(Emotion::kRelief, 1.0f)), ProfileDrive::kBreathingDepth), 1.2f);
}

TEST(DefaultProfile, GripTightensWithAngerFearPainAndLoosensWithRelief) {
  EXPECT_GE(D(Outputs(EmotionAt(Emotion::kAnger, 1.0f)), ProfileDrive::kGripTension), 0.7f);
  EXPECT_GT(D(Outputs(EmotionAt(Emotion::kFear, 1.0f)), ProfileDrive::kGripTension), 0.4f);
  AffectTargets t;
  t.pain = 1.0f;
  EXPECT_GT(D(Outputs(t), ProfileDrive::kGripTension), 0.5f);
  EXPECT_LT(D(Outputs(EmotionAt(Emotion::kRelief, 1.0f)), ProfileDrive::kGripTension), 0.1f);
  t = {};
  t.arousal = -1.0f;
  EXPECT_LT(D(Outputs(t), ProfileDrive::kGripTension), 0.2f);
  // Anger, fear and pain together saturate rather than stack.
  t.arousal = 0.0f;
  t.pain = 1.0f;
  t.emotion[static_cast<int>(Emotion::kAnger)] = 1.0f;
  t.emotion[static_cast<int>(Emotion::kFear)] = 1.0f;
  EXPECT_LE(D(Outputs(t), ProfileDrive::kGripTension), 0.9f);
}

TEST(DefaultProfile, TheAnxiousScanMore) {
  const float calm = D(Outputs(Calm()), ProfileDrive::kSaccadeRateScale);
  EXPECT_GT(D(Outputs(EmotionAt(Emotion::kFear, 1.0f)), ProfileDrive::kSaccadeRateScale),
            calm + 0.5f);
  AffectTargets t;
  t.arousal = 1.0f;
  EXPECT_GT(D(Outputs(t), ProfileDrive::kSaccadeRateScale), calm);
  EXPECT_GT(D(Outputs(t), ProfileDrive::kFaceNoiseScale),
            D(Outputs(Calm()), ProfileDrive::kFaceNoiseScale));
}

TEST(DefaultProfile, BlendsTakeTheStrongerAuAndMixDifferentOnes) {
  // Anger and fear both use AU4: the stronger (anger, 0.7) wins; they do not sum.
  AffectTargets t = EmotionAt(Emotion::kAnger, 1.0f);
  t.emotion[static_cast<int>(Emotion::kFear)] = 1.0f;
  const ProfileOutput both = Outputs(t);
  EXPECT_NEAR(F(both, M::kBrowDownLeft),
              F(Outputs(EmotionAt(Emotion::kAnger, 1.0f)), M::kBrowDownLeft), 1e-6f);
  // Fear brings what anger lacks: the stretched lips and the raised brows.
  EXPECT_GT(F(both, M::kMouthStretchLeft), 0.3f);
  EXPECT_GT(F(both, M::kBrowInnerUp), 0.5f);
  EXPECT_GT(F(both, M::kMouthPressLeft), 0.3f);
  // A tonic layer adds under an emotion: tired and sad frowns more than sad alone.
  t = EmotionAt(Emotion::kSadness, 1.0f);
  const float sad = F(Outputs(t), M::kMouthFrownLeft);
  t.fatigue = 1.0f;
  EXPECT_GT(F(Outputs(t), M::kMouthFrownLeft), sad + 0.1f);
}

TEST(DefaultProfile, LidTightenersAttenuateTheirOwnEyesBlinkAsVrmBlend) {
  EXPECT_EQ(Outputs(Calm()).blink_suppression[0], 0.0f);
  // Anger tightens both lids (AU7): each eye's blink closes only the rest of the way,
  // by that eye's squint and not by the pair's sum.
  const ProfileOutput anger = Outputs(EmotionAt(Emotion::kAnger, 1.0f));
  EXPECT_GT(F(anger, M::kEyeSquintLeft), 0.2f);
  EXPECT_NEAR(anger.blink_suppression[0], F(anger, M::kEyeSquintLeft), 1e-6f);
  EXPECT_NEAR(anger.blink_suppression[1], F(anger, M::kEyeSquintRight), 1e-6f);
  // A smile raises the cheeks (AU6), not the lids: a smiling person blinks fully.
  const ProfileOutput joy = Outputs(EmotionAt(Emotion::kJoy, 1.0f));
  EXPECT_GT(F(joy, M::kCheekSquintLeft), 0.3f);
  EXPECT_EQ(joy.blink_suppression[0], 0.0f);
  EXPECT_EQ(joy.blink_suppression[1], 0.0f);
  // Surprise widens the eyes: no squint, no suppression.
  EXPECT_EQ(Outputs(EmotionAt(Emotion::kSurprise, 1.0f)).blink_suppression[1], 0.0f);
}

// ---- Sweeps: one input moved across its range, the others held at a random state --------

// The inputs in ProfileInput's order, which is AffectTargets' order: fatigue, pain, the PAD
// mood, then the emotions.
constexpr int kInputs = kProfileInputCount;
float& Input(AffectTargets& t, int input) {
  switch (input) {
    case 0:
      return t.fatigue;
    case 1:
      return t.pain;
    case 2:
      return t.pleasure;
    case 3:
      return t.arousal;
    case 4:
      return t.dominance;
    default:
      return t.emotion[input - 5];
  }
}
float InputMin(int input) { return input >= 2 && input <= 4 ? -1.0f : 0.0f; }
std::string InputName(int input) {
  return std::string(ProfileInputName(static_cast<ProfileInput>(input)));
}

// States a game produces: any mood, any fatigue and pain, a few emotions at once.
AffectTargets RandomState(uint32_t& seed) {
  const auto next = [&seed] {
    seed = seed * 1664525u + 1013904223u;  // Numerical Recipes' LCG: portable, enough here
    return static_cast<float>(seed >> 8) / static_cast<float>(1u << 24);
  };
  AffectTargets t;
  for (int i = 0; i < 5; ++i) Input(t, i) = InputMin(i) + (1.0f - InputMin(i)) * next();
  for (float& e : t.emotion) e = next() < 0.3f ? next() : 0.0f;
  return t;
}

std::string Describe(AffectTargets t) {
  std::string s;
  for (int i = 0; i < kInputs; ++i) {
    if (!s.empty()) s.append(", ");
    s.append(InputName(i)).append(" ").append(std::to_string(Input(t, i)));
  }
  return s;
}

// Every output of ProfileOutput as one list, with its range: the face channels, the blink
// suppression, then the drives.
constexpr int kSweptOutputs = animation::kMorphChannelCount + 2 + kProfileDriveCount;
float SweptOutput(const ProfileOutput& o, int i) {
  if (i < animation::kMorphChannelCount) return o.face[i];
  if (i < animation::kMorphChannelCount + 2) return o.blink_suppression[i - animation::kMorphChannelCount];
  return o.drive[i - animation::kMorphChannelCount - 2];
}
std::string SweptName(int i) {
  if (i == animation::kMorphChannelCount) return "blink_suppression[left]";
  if (i == animation::kMorphChannelCount + 1) return "blink_suppression[right]";
  const int output = i < animation::kMorphChannelCount ? i : i - 2;
  return std::string(ProfileOutputName(output));
}
float SweptRange(int i) {
  if (i < animation::kMorphChannelCount + 2) return 1.0f;
  const int output = i - 2;
  return ProfileOutputMax(output) - ProfileOutputMin(output);
}

// No pops. The affect layer moves the state smoothly, so the face stays smooth only if the
// profile is continuous: a curve with a step ("constant" interpolation) or a near-vertical
// segment would snap a channel at some state however gently the AI changes it. Sweeping
// each input across its range in 1/256 steps, with the others at 150 random states, no
// output may move faster than 2 x its range per unit of input (the default profile's
// steepest face channel or drive is pain's lid closure, [0.5, 0.1] -> [1, 0.9] on
// eyelid_baseline: 1.6 per unit), so a jump anywhere of more than 1-2 % of an output's
// range fails. Each eye's blink suppression is its lid tightener's weight, no steeper than
// the channel.
float MaxSlope(int /*swept*/) { return 2.0f; }

TEST(DefaultProfile, NoOutputJumpsWhenOneInputMovesALittle) {
  constexpr int kStates = 150, kSteps = 256;
  uint32_t seed = 12345u;
  for (int input = 0; input < kInputs; ++input) {
    const float lo = InputMin(input), step = (1.0f - lo) / kSteps;
    float worst = 0.0f;
    int worst_output = 0;
    float worst_x = 0.0f;
    AffectTargets worst_state;
    for (int n = 0; n < kStates; ++n) {
      AffectTargets t = RandomState(seed);
      Input(t, input) = lo;
      ProfileOutput previous = Outputs(t);
      for (int k = 1; k <= kSteps; ++k) {
        Input(t, input) = k == kSteps ? 1.0f : lo + step * static_cast<float>(k);
        const ProfileOutput o = Outputs(t);
        for (int i = 0; i < kSweptOutputs; ++i) {
          // In output ranges per unit of input, over the output's own bound.
          const float slope = std::fabs(SweptOutput(o, i) - SweptOutput(previous, i)) /
                              (SweptRange(i) * step * MaxSlope(i));
          if (slope > worst) {
            worst = slope;
            worst_output = i;
            worst_x = Input(t, input);
            worst_state = t;
          }
        }
        previous = o;
      }
    }
    const float moved = worst * MaxSlope(worst_output) * step;  // of the output's range
    EXPECT_LE(worst, 1.0f) << SweptName(worst_output) << " moves by " << moved
                           << " of its range in one step of " << step << " as " << InputName(input)
                           << " reaches " << worst_x << ", at " << Describe(worst_state);
    std::printf("[no pops] %s: steepest %.3f of its bound, on %s\n", InputName(input).c_str(),
                static_cast<double>(worst), SweptName(worst_output).c_str());
  }
}

// What the profile promises, as a direction: more of an input never moves an output the
// wrong way, whatever else the character feels (150 random states, each input swept in 64
// steps). Sources are the profile's comments (mood/src/default_profile.cpp).
struct Promise {
  int input;
  const char* output;
  float (*measure)(const ProfileOutput&);
  float direction;  // +1: never falls, -1: never rises
};

float Lids(const ProfileOutput& o) {
  // The resting closure of both eyes (profile.h): max(eyeBlink, eyelid_baseline).
  const float baseline = D(o, ProfileDrive::kEyelidBaseline);
  return std::max(F(o, M::kEyeBlinkLeft), baseline) + std::max(F(o, M::kEyeBlinkRight), baseline);
}

TEST(DefaultProfile, MoreOfAStateNeverMovesItsSignsTheWrongWay) {
  const auto input = [](const char* name) { return static_cast<int>(*FindProfileInput(name)); };
  const Promise promises[] = {
      // PSPI: pain 1 is PSPI 16, and a worse pain never reads as a milder one.
      {input("pain"), "PSPI", Pspi, +1.0f},
      // Hanging lids when tired (Sundelin 2013): more fatigue never opens the eyes...
      {input("fatigue"), "lid closure", Lids, +1.0f},
      // ...never raises the gaze, never slows blinking (sleep loss raises the rate).
      {input("fatigue"), "gaze_pitch_offset_deg",
       [](const ProfileOutput& o) { return D(o, ProfileDrive::kGazePitchOffsetDeg); }, -1.0f},
      {input("fatigue"), "blink_rate_scale",
       [](const ProfileOutput& o) { return D(o, ProfileDrive::kBlinkRateScale); }, +1.0f},
      // Anxiety raises the breathing rate (Kato 2017): more arousal never slows it.
      {input("arousal"), "breathing_rate",
       [](const ProfileOutput& o) { return D(o, ProfileDrive::kBreathingRate); }, +1.0f},
      // Anger, fear and pain clench the hands; relief loosens them.
      {input("anger"), "grip_tension",
       [](const ProfileOutput& o) { return D(o, ProfileDrive::kGripTension); }, +1.0f},
      {input("fear"), "grip_tension",
       [](const ProfileOutput& o) { return D(o, ProfileDrive::kGripTension); }, +1.0f},
      {input("pain"), "grip_tension",
       [](const ProfileOutput& o) { return D(o, ProfileDrive::kGripTension); }, +1.0f},
      {input("relief"), "grip_tension",
       [](const ProfileOutput& o) { return D(o, ProfileDrive::kGripTension); }, -1.0f},
      // More joy never smiles less, on either side.
      {input("joy"), "mouthSmileLeft",
       [](const ProfileOutput& o) { return F(o, M::kMouthSmileLeft); }, +1.0f},
      {input("joy"), "mouthSmileRight",
       [](const ProfileOutput& o) { return F(o, M::kMouthSmileRight); }, +1.0f},
  };
  constexpr int kStates = 150, kSteps = 64;
  constexpr float kRounding = 1e-5f;  // float evaluation of the curves, in output units
  uint32_t seed = 777u;
  std::vector<AffectTargets> states;
  for (int n = 0; n < kStates; ++n) states.push_back(RandomState(seed));
  for (const Promise& p : promises) {
    float worst = 0.0f;  // the largest move the wrong way
    std::string where;
    for (AffectTargets t : states) {
      const float lo = InputMin(p.input);
      Input(t, p.input) = lo;
      float previous = p.measure(Outputs(t));
      for (int k = 1; k <= kSteps; ++k) {
        const float x = lo + (1.0f - lo) * static_cast<float>(k) / kSteps;
        Input(t, p.input) = x;
        const float value = p.measure(Outputs(t));
        const float wrong_way = -p.direction * (value - previous);
        if (wrong_way > worst) {
          worst = wrong_way;
          where = InputName(p.input) + " " + std::to_string(x) + " at " + Describe(t);
        }
        previous = value;
      }
    }
    EXPECT_LE(worst, kRounding) << p.output << (p.direction > 0 ? " falls" : " rises") << " by "
                                << worst << " as " << InputName(p.input) << " rises, reaching "
                                << where;
  }
}

}  // namespace
}  // namespace enliven::mood
