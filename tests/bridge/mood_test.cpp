// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The mood layer through the C API, measured from the pose: the AI sets fatigue, pain,
// mood and emotions, and the face, lids, blinks, breathing and hands show them as the
// default profile says (docs/mood.md; numbers from shared/HUMAN_DATA.md 1, 4, 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "support/character_fixture.h"

namespace enliven::test {
namespace {

constexpr double kPi = 3.14159265358979;

class MoodSim {
 public:
  explicit MoodSim(uint64_t seed = 1) : c_(f_.Create(seed)) {
    uint32_t n = 0;
    enl_character_get_morph_count(ctx(), c_, &n);
    for (uint32_t i = 0; i < n; ++i) {
      const char* s = nullptr;
      enl_character_get_morph_name(ctx(), c_, i, &s);
      names_.push_back(s);
    }
  }
  enl_context* ctx() const { return f_.context(); }
  enl_character c() const { return c_; }
  CharacterFixture& fixture() { return f_; }

  void Run(double seconds, float fps = 60.0f, const std::function<void()>& each = {}) {
    const int n = static_cast<int>(std::lround(seconds * fps));
    for (int k = 0; k < n; ++k) {
      ASSERT_EQ(enl_character_update(ctx(), c_, 1.0f / fps), ENL_OK);
      if (each) each();
    }
  }
  float W(const std::string& name) const {
    const std::vector<float> w = f_.Weights(c_);
    for (size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return w[i];
    ADD_FAILURE() << "no morph " << name;
    return 0.0f;
  }
  std::map<std::string, float> Face() const {
    const std::vector<float> w = f_.Weights(c_);
    std::map<std::string, float> m;
    for (size_t i = 0; i < names_.size(); ++i) m[names_[i]] = w[i];
    return m;
  }
  /// PSPI of the current pose (Prkachin & Solomon 2008): AU = weight x 5, AU43 = 1 when
  /// the eyes are closed (eyeBlink > 0.8), HUMAN_DATA 5. Mean of the two sides.
  double Pspi() const {
    auto au = [&](const char* l, const char* r) { return 2.5 * (W(l) + W(r)); };
    const double au4 = au("browDownLeft", "browDownRight");
    const double au6 = au("cheekSquintLeft", "cheekSquintRight");
    const double au7 = au("eyeSquintLeft", "eyeSquintRight");
    const double au9 = au("noseSneerLeft", "noseSneerRight");
    const double au10 = au("mouthUpperUpLeft", "mouthUpperUpRight");
    const double au43 = 0.5 * (W("eyeBlinkLeft") + W("eyeBlinkRight")) > 0.8 ? 1.0 : 0.0;
    return au4 + std::max(au6, au7) + std::max(au9, au10) + au43;
  }

 private:
  CharacterFixture f_;
  enl_character c_;
  std::vector<std::string> names_;
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(Mood, JoyHeldTwoSecondsSmilesWithTheEyes) {
  MoodSim s;
  ASSERT_EQ(enl_character_set_emotion(s.ctx(), s.c(), ENL_EMOTION_JOY, 1.0f), ENL_OK);
  s.Run(2.0);
  // AU12 + AU6, the Duchenne smile (HUMAN_DATA 5).
  EXPECT_GE(s.W("mouthSmileLeft"), 0.6f);
  EXPECT_GE(s.W("mouthSmileRight"), 0.6f);
  EXPECT_GE(s.W("cheekSquintLeft"), 0.4f);
  EXPECT_GE(s.W("cheekSquintRight"), 0.4f);
}

TEST(Mood, EachEmotionsPrototypeDominatesTheFace) {
  const std::map<enl_emotion, std::set<std::string>> prototypes = {
      {ENL_EMOTION_JOY, {"cheekSquintLeft", "cheekSquintRight", "mouthSmileLeft", "mouthSmileRight"}},
      {ENL_EMOTION_SADNESS,
       {"browInnerUp", "browDownLeft", "browDownRight", "mouthFrownLeft", "mouthFrownRight"}},
      {ENL_EMOTION_ANGER,
       {"browDownLeft", "browDownRight", "eyeWideLeft", "eyeWideRight", "eyeSquintLeft",
        "eyeSquintRight", "mouthPressLeft", "mouthPressRight"}},
      {ENL_EMOTION_FEAR,
       {"browInnerUp", "browOuterUpLeft", "browOuterUpRight", "browDownLeft", "browDownRight",
        "eyeWideLeft", "eyeWideRight", "mouthStretchLeft", "mouthStretchRight", "jawOpen"}},
      {ENL_EMOTION_SURPRISE,
       {"browInnerUp", "browOuterUpLeft", "browOuterUpRight", "eyeWideLeft", "eyeWideRight",
        "jawOpen"}},
      {ENL_EMOTION_DISGUST,
       {"noseSneerLeft", "noseSneerRight", "mouthFrownLeft", "mouthFrownRight",
        "mouthLowerDownLeft", "mouthLowerDownRight"}},
      {ENL_EMOTION_CONTEMPT, {"mouthSmileLeft", "mouthDimpleLeft"}},
  };
  for (const auto& [emotion, channels] : prototypes) {
    MoodSim s(3);
    // Eyes held still: the lids and eyeWide then show the face alone.
    ASSERT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
    ASSERT_EQ(enl_character_set_emotion(s.ctx(), s.c(), emotion, 1.0f), ENL_OK);
    s.Run(2.0);
    float lowest_prototype = 1.0f, highest_other = 0.0f;
    std::string other;
    for (const auto& [name, w] : s.Face()) {
      if (name.rfind("eyeBlink", 0) == 0 || name.rfind("eyeLook", 0) == 0) continue;
      if (channels.count(name)) {
        lowest_prototype = std::min(lowest_prototype, w);
      } else if (w > highest_other) {
        highest_other = w;
        other = name;
      }
    }
    EXPECT_GE(lowest_prototype, 0.2f) << enl_emotion_name(emotion);
    EXPECT_GT(lowest_prototype, highest_other) << enl_emotion_name(emotion) << ": " << other;
  }
}

TEST(Mood, ContemptIsOneSided) {
  MoodSim s;
  ASSERT_EQ(enl_character_set_emotion_by_name(s.ctx(), s.c(), "Contempt", 1.0f), ENL_OK);
  s.Run(2.0);
  EXPECT_GT(s.W("mouthDimpleLeft"), 0.3f);
  EXPECT_LT(s.W("mouthDimpleRight"), 0.05f);
  EXPECT_GT(s.W("mouthSmileLeft") - s.W("mouthSmileRight"), 0.2f);
}

TEST(Mood, PainFollowsPrkachinAndSolomon) {
  MoodSim none(4), full(4);
  ASSERT_EQ(enl_character_set_state(full.ctx(), full.c(), ENL_STATE_PAIN, 1.0f), ENL_OK);
  none.Run(3.0);
  full.Run(3.0);
  std::vector<double> p0, p1;
  none.Run(10.0, 60.0f, [&] { p0.push_back(none.Pspi()); });
  full.Run(10.0, 60.0f, [&] { p1.push_back(full.Pspi()); });
  EXPECT_LE(Median(p0), 1.0);
  EXPECT_GE(Median(p1), 10.0);
  EXPECT_GE(*std::min_element(p1.begin(), p1.end()), 10.0);  // never relaxes at full pain
  // And it rises with pain.
  double last = -1;
  for (float pain : {0.25f, 0.5f, 0.75f}) {
    MoodSim s(4);
    ASSERT_EQ(enl_character_set_state(s.ctx(), s.c(), ENL_STATE_PAIN, pain), ENL_OK);
    s.Run(3.0);
    std::vector<double> p;
    s.Run(5.0, 60.0f, [&] { p.push_back(s.Pspi()); });
    EXPECT_GT(Median(p), last) << pain;
    last = Median(p);
  }
}

// Blinks, lid baseline and PERCLOS over a minute, after the state has settled.
struct Lids {
  double baseline = 1, blinks_per_min = 0, perclos = 0;
};
Lids MeasureLids(float fatigue) {
  MoodSim s(5);
  EXPECT_EQ(enl_character_set_state(s.ctx(), s.c(), ENL_STATE_FATIGUE, fatigue), ENL_OK);
  s.Run(300.0, 30.0f);  // fatigue follows over a minute (docs/mood.md): settled by 5 min
  Lids l;
  int closed_frames = 0, frames = 0, blinks = 0;
  bool blinking = false;
  s.Run(120.0, 60.0f, [&] {
    const float w = s.W("eyeBlinkLeft");
    enl_eyelid_state lids{};
    enl_character_get_eyelids(s.ctx(), s.c(), &lids);
    l.baseline = std::min(l.baseline, static_cast<double>(w));
    closed_frames += w >= 0.8f;  // P80 (Wierwille 1994)
    ++frames;
    const bool now = lids.blink[0] > 0.3f;
    blinks += now && !blinking;
    blinking = now;
  });
  l.perclos = static_cast<double>(closed_frames) / frames;
  l.blinks_per_min = blinks / 2.0;
  return l;
}

TEST(Mood, FatigueDroopsTheLidsBlinksMoreAndPassesPerclos) {
  const Lids rested = MeasureLids(0.0f), exhausted = MeasureLids(1.0f);
  EXPECT_GE(exhausted.baseline, 0.3);  // hanging lids (Sundelin 2013)
  EXPECT_GT(exhausted.blinks_per_min, rested.blinks_per_min);
  EXPECT_GT(exhausted.perclos, 0.10);  // the drowsiness threshold (HUMAN_DATA 1)
  EXPECT_LT(rested.perclos, 0.10);
}

double BreathsPerMinute(MoodSim& s, double seconds) {
  int breaths = 0;
  float last = 0.0f;
  s.Run(seconds, 60.0f, [&] {
    enl_breathing_state b{};
    enl_character_get_breathing(s.ctx(), s.c(), &b);
    breaths += b.phase < last;
    last = b.phase;
  });
  return breaths / (seconds / 60.0);
}

TEST(Mood, ArousalQuickensTheBreathingCalmKeepsItAtTwelve) {
  MoodSim calm(6), aroused(6);
  ASSERT_EQ(enl_character_set_state(aroused.ctx(), aroused.c(), ENL_STATE_AROUSAL, 1.0f), ENL_OK);
  calm.Run(40.0);
  aroused.Run(40.0);  // the mood follows over ~8 s
  EXPECT_NEAR(BreathsPerMinute(calm, 300.0), 12.0, 1.0);
  EXPECT_GE(BreathsPerMinute(aroused, 300.0), 18.0);
}

// Mean curl of the right index finger's middle joint over a time, degrees.
double MeanCurl(MoodSim& s, double seconds) {
  const int idx = s.fixture().BoneIndex(s.c(), "rightIndexIntermediate");
  double sum = 0;
  int n = 0;
  s.Run(seconds, 60.0f, [&] {
    const enl_bone_pose p = s.fixture().Bones(s.c())[idx];
    sum += 2.0 * std::acos(std::min(1.0f, std::fabs(p.rotation[3]))) * 180.0 / kPi;
    ++n;
  });
  return sum / n;
}

TEST(Mood, AngerClenchesTheHandsAsATensionOfAtLeastSevenTenths) {
  MoodSim angry(7), reference(7);
  ASSERT_EQ(enl_character_set_emotion(angry.ctx(), angry.c(), ENL_EMOTION_ANGER, 1.0f), ENL_OK);
  ASSERT_EQ(enl_character_set_grip(reference.ctx(), reference.c(), ENL_HAND_RIGHT, 0.7f), ENL_OK);
  angry.Run(5.0);
  reference.Run(5.0);
  EXPECT_GE(MeanCurl(angry, 20.0), MeanCurl(reference, 20.0));
  // Relief loosens below the resting 0.2.
  MoodSim relieved(7), rest(7);
  ASSERT_EQ(enl_character_set_emotion(relieved.ctx(), relieved.c(), ENL_EMOTION_RELIEF, 1.0f),
            ENL_OK);
  relieved.Run(5.0);
  rest.Run(5.0);
  EXPECT_LT(MeanCurl(relieved, 20.0), MeanCurl(rest, 20.0));
}

TEST(Mood, AJumpOfEveryInputNeverPopsTheFace) {
  for (float fps : {30.0f, 60.0f, 144.0f}) {
    MoodSim s(8);
    ASSERT_EQ(enl_character_set_blink_rate(s.ctx(), s.c(), 0.0f), ENL_OK);
    ASSERT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
    s.Run(1.0, fps);
    auto jump = [&](float v) {
      for (int e = 0; e < ENL_EMOTION_COUNT; ++e)
        ASSERT_EQ(enl_character_set_emotion(s.ctx(), s.c(), static_cast<enl_emotion>(e), v), ENL_OK);
      for (int k = 0; k < 5; ++k)
        ASSERT_EQ(enl_character_set_state(s.ctx(), s.c(), static_cast<enl_state>(k), v), ENL_OK);
    };
    double worst = 0;
    std::map<std::string, float> last = s.Face();
    auto track = [&] {
      const auto now = s.Face();
      for (const auto& [name, w] : now) worst = std::max(worst, std::fabs(double{w} - last[name]));
      last = now;
    };
    jump(1.0f);
    s.Run(3.0, fps, track);
    jump(0.0f);
    s.Run(3.0, fps, track);
    // Emotions and pain are capped at 6 and 12 units/s (docs/mood.md) and the default
    // curves' slopes stay under ~1.2: at most ~14 weight/s, so under 0.5 in a 30 fps frame.
    EXPECT_LT(worst * fps, 15.0) << fps;
  }
}

TEST(Mood, TheAnxiousScanMoreTheTiredLookDownAndSlower) {
  struct Gaze {
    double saccades_per_min = 0, mean_pitch_deg = 0;
  };
  auto measure = [](enl_emotion emotion, float fatigue) {
    MoodSim s(14);
    if (emotion != ENL_EMOTION_COUNT) {
      EXPECT_EQ(enl_character_set_emotion(s.ctx(), s.c(), emotion, 1.0f), ENL_OK);
    }
    EXPECT_EQ(enl_character_set_state(s.ctx(), s.c(), ENL_STATE_FATIGUE, fatigue), ENL_OK);
    s.Run(300.0, 30.0f);  // settled (fatigue follows over a minute)
    enl_gaze_state g{};
    enl_character_get_gaze(s.ctx(), s.c(), &g);
    const uint32_t start = g.saccade_count;
    double pitch = 0;
    int n = 0;
    s.Run(300.0, 30.0f, [&] {
      enl_character_get_gaze(s.ctx(), s.c(), &g);
      pitch += g.pitch_deg;
      ++n;
    });
    return Gaze{(g.saccade_count - start) / 5.0, pitch / n};
  };
  const Gaze calm = measure(ENL_EMOTION_COUNT, 0.0f);
  const Gaze afraid = measure(ENL_EMOTION_FEAR, 0.0f);
  const Gaze tired = measure(ENL_EMOTION_COUNT, 1.0f);
  EXPECT_GT(afraid.saccades_per_min, 1.3 * calm.saccades_per_min);
  EXPECT_LT(tired.saccades_per_min, 0.8 * calm.saccades_per_min);
  EXPECT_LT(tired.mean_pitch_deg, calm.mean_pitch_deg - 5.0);  // the gaze drifts down
}

TEST(Mood, ArousalLivensTheSmallFacialMotion) {
  // Spread of the idle brow motion over 2 min, the head and gaze otherwise alike.
  auto brow_spread = [](float arousal) {
    MoodSim s(15);
    EXPECT_EQ(enl_character_set_state(s.ctx(), s.c(), ENL_STATE_AROUSAL, arousal), ENL_OK);
    s.Run(40.0);
    double sum = 0, sum2 = 0;
    int n = 0;
    s.Run(120.0, 60.0f, [&] {
      const double w = s.W("browInnerUp");
      sum += w;
      sum2 += w * w;
      ++n;
    });
    return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
  };
  const double calm = brow_spread(0.0f), aroused = brow_spread(1.0f);
  EXPECT_GT(calm, 0.0);
  EXPECT_GT(aroused, 1.3 * calm);
}

TEST(Mood, TheSmoothedStateCanBeReadBack) {
  MoodSim s;
  ASSERT_EQ(enl_character_set_state(s.ctx(), s.c(), ENL_STATE_PLEASURE, -0.5f), ENL_OK);
  ASSERT_EQ(enl_character_set_emotion(s.ctx(), s.c(), ENL_EMOTION_FEAR, 0.8f), ENL_OK);
  s.Run(0.1);
  enl_affect now{}, target{};
  ASSERT_EQ(enl_character_get_affect(s.ctx(), s.c(), &now, &target), ENL_OK);
  EXPECT_EQ(target.pleasure, -0.5f);
  EXPECT_EQ(target.emotion[ENL_EMOTION_FEAR], 0.8f);
  EXPECT_GT(now.emotion[ENL_EMOTION_FEAR], 0.2f);  // rising fast
  EXPECT_LT(now.emotion[ENL_EMOTION_FEAR], 0.8f);
  EXPECT_LT(now.pleasure, 0.0f);                   // the mood follows slowly
  EXPECT_GT(now.pleasure, -0.1f);
  EXPECT_LT(target.effective_pleasure, target.pleasure);  // fear pushes it further down
  s.Run(60.0);  // 7.5 time constants of the mood (8 s)
  ASSERT_EQ(enl_character_get_affect(s.ctx(), s.c(), &now, nullptr), ENL_OK);
  EXPECT_NEAR(now.pleasure, -0.5f, 0.01f);
  EXPECT_NEAR(now.effective_pleasure, target.effective_pleasure, 0.01f);
}

TEST(Mood, TheDynamicsAreTunable) {
  MoodSim s;
  enl_affect_desc d{};
  ASSERT_EQ(enl_context_get_affect_desc(s.ctx(), &d), ENL_OK);
  const enl_affect_desc defaults = ENL_AFFECT_DESC_DEFAULT;
  EXPECT_EQ(std::memcmp(&d, &defaults, sizeof d), 0);
  d.fatigue_rise_s = 5.0f;  // a time-lapse of a long day
  ASSERT_EQ(enl_context_set_affect_desc(s.ctx(), &d), ENL_OK);
  ASSERT_EQ(enl_character_set_state(s.ctx(), s.c(), ENL_STATE_FATIGUE, 1.0f), ENL_OK);
  s.Run(15.0);  // three time constants
  enl_affect now{};
  ASSERT_EQ(enl_character_get_affect(s.ctx(), s.c(), &now, nullptr), ENL_OK);
  EXPECT_NEAR(now.fatigue, 1.0 - std::exp(-3.0), 0.01);
  for (int k = 0; k < 7; ++k) {
    enl_affect_desc bad = defaults;
    reinterpret_cast<float*>(&bad)[k] = 0.0f;
    EXPECT_EQ(enl_context_set_affect_desc(s.ctx(), &bad), ENL_ERROR_INVALID_ARGUMENT);
  }
  EXPECT_EQ(enl_context_set_affect_desc(s.ctx(), nullptr), ENL_ERROR_INVALID_ARGUMENT);
}

TEST(Mood, ClosedEyesHoldTheBlinkBackAndNothingPassesOne) {
  MoodSim s(9);
  ASSERT_EQ(enl_character_set_state(s.ctx(), s.c(), ENL_STATE_PAIN, 1.0f), ENL_OK);
  s.Run(3.0);
  float hi = 0;
  s.Run(30.0, 60.0f, [&] {
    for (const auto& [name, w] : s.Face()) hi = std::max(hi, w);
  });
  EXPECT_LE(hi, 1.0f);
  // A smile raises the cheeks (AU6), not the lids: a smiling NPC blinks all the way, as a
  // calm one does. Anger tightens the lids (AU7, eyeSquint 0.4): its blinks close only the
  // rest of the way (VRM's overrideBlink blend, per eye).
  MoodSim smiling(10), angry(10), plain(10);
  ASSERT_EQ(enl_character_set_emotion(smiling.ctx(), smiling.c(), ENL_EMOTION_JOY, 1.0f), ENL_OK);
  ASSERT_EQ(enl_character_set_emotion(angry.ctx(), angry.c(), ENL_EMOTION_ANGER, 1.0f), ENL_OK);
  for (MoodSim* m : {&smiling, &angry, &plain}) {
    ASSERT_EQ(enl_character_set_gaze_wander(m->ctx(), m->c(), 0.0f, 1.0f), ENL_OK);
    m->Run(2.0);
  }
  float peak_smiling = 0, peak_angry = 0, peak_plain = 0, angry_squint = 0;
  smiling.Run(30.0, 60.0f, [&] { peak_smiling = std::max(peak_smiling, smiling.W("eyeBlinkLeft")); });
  angry.Run(30.0, 60.0f, [&] {
    peak_angry = std::max(peak_angry, angry.W("eyeBlinkRight"));
    angry_squint = angry.W("eyeSquintRight");
  });
  plain.Run(30.0, 60.0f, [&] { peak_plain = std::max(peak_plain, plain.W("eyeBlinkLeft")); });
  EXPECT_GT(peak_plain, 0.95f);
  EXPECT_GT(peak_smiling, 0.95f);
  EXPECT_GT(angry_squint, 0.3f);
  EXPECT_GT(peak_angry, 0.45f);  // it still blinks...
  EXPECT_LT(peak_angry, 1.0f - 0.8f * angry_squint);  // ...by the part the squint left open
}

// ---- Profiles --------------------------------------------------------------------------

const char* SmileProfile(float smile) {
  static std::string text;
  text = R"({"enliven_profile": 1, "name": "test", "outputs": {"mouthSmileLeft": {"base": )" +
         std::to_string(smile) + "}}}";
  return text.c_str();
}

TEST(Profiles, ACharacterShowsItsProfileAndHotReloadSwapsIt) {
  MoodSim s(11);
  ASSERT_EQ(enl_character_set_idle_noise(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
  enl_profile p{};
  ASSERT_EQ(enl_profile_create_from_json(s.ctx(), SmileProfile(0.3f), "test.json", &p, nullptr),
            ENL_OK)
      << enl_last_error();
  ASSERT_EQ(enl_character_set_profile(s.ctx(), s.c(), p), ENL_OK);
  s.Run(0.1);
  EXPECT_NEAR(s.W("mouthSmileLeft"), 0.3f, 1e-5f);
  // A good reload is seen at the next update.
  ASSERT_EQ(enl_profile_reload_from_json(s.ctx(), p, SmileProfile(0.7f), "test.json", nullptr),
            ENL_OK);
  s.Run(1.0 / 60.0);
  EXPECT_NEAR(s.W("mouthSmileLeft"), 0.7f, 1e-5f);
  // A bad one changes nothing and says why, with the position.
  enl_profile_error err{};
  EXPECT_EQ(enl_profile_reload_from_json(s.ctx(), p,
                                         "{\"enliven_profile\": 1,\n  \"outptus\": {}}",
                                         "bad.json", &err),
            ENL_ERROR_INVALID_DATA);
  EXPECT_EQ(err.line, 2);
  EXPECT_EQ(err.column, 3);
  EXPECT_STREQ(err.key, "/outptus");
  EXPECT_NE(std::string(enl_last_error()).find("bad.json:2:3"), std::string::npos) << enl_last_error();
  s.Run(0.1);
  EXPECT_NEAR(s.W("mouthSmileLeft"), 0.7f, 1e-5f);
  // Destroyed: the character goes back to the built-in profile (neutral when calm).
  ASSERT_EQ(enl_profile_destroy(s.ctx(), p), ENL_OK);
  s.Run(0.1);
  EXPECT_LT(s.W("mouthSmileLeft"), 0.05f);
  EXPECT_EQ(enl_character_set_profile(s.ctx(), s.c(), p), ENL_ERROR_INVALID_HANDLE);
}

TEST(Profiles, FilesLoadAndErrorsNameTheirPlace) {
  CharacterFixture f;
  const std::string good = std::string(ENLIVEN_TEST_OUTPUT_DIR) + "/good_profile.json";
  const std::string bad = std::string(ENLIVEN_TEST_OUTPUT_DIR) + "/bad_profile.json";
  std::ofstream(good) << enl_builtin_profile_json();
  std::ofstream(bad) << "{\"enliven_profile\": 1, \"outputs\": {\n"
                        "  \"jawOpen\": {\"terms\": [{\"inputs\": {\"joyy\": 1},"
                        " \"curve\": [[0, 0], [1, 1]]}]}}}";
  enl_profile p{};
  ASSERT_EQ(enl_profile_create_from_file(f.context(), good.c_str(), &p, nullptr), ENL_OK)
      << enl_last_error();
  enl_profile_error err{};
  EXPECT_EQ(enl_profile_create_from_file(f.context(), bad.c_str(), &p, &err), ENL_ERROR_INVALID_DATA);
  EXPECT_EQ(err.line, 2);
  EXPECT_GT(err.column, 20);
  EXPECT_STREQ(err.key, "/outputs/jawOpen/terms/0/inputs/joyy");
  EXPECT_NE(std::string(enl_last_error()).find("joy"), std::string::npos);  // did you mean
  EXPECT_EQ(enl_profile_create_from_file(f.context(), "/nonexistent/x.json", &p, &err), ENL_ERROR_IO);
  EXPECT_EQ(enl_profile_reload_from_json(f.context(), enl_profile{0}, "{}", nullptr, nullptr),
            ENL_ERROR_INVALID_HANDLE);  // the built-in profile stays
  EXPECT_EQ(enl_profile_destroy(f.context(), enl_profile{0}), ENL_ERROR_INVALID_HANDLE);
}

TEST(Profiles, AnOverrideChangesOneCharacterOnly) {
  CharacterFixture f;
  const enl_character a = f.Create(12), b = f.Create(13);
  for (enl_character c : {a, b}) {
    ASSERT_EQ(enl_character_set_blink_rate(f.context(), c, 0.0f), ENL_OK);
    ASSERT_EQ(enl_character_set_gaze_wander(f.context(), c, 0.0f, 1.0f), ENL_OK);
  }
  ASSERT_EQ(enl_character_set_profile_override(f.context(), a, "eyelid_baseline", 0.5f), ENL_OK);
  for (int k = 0; k < 30; ++k) enl_context_update(f.context(), 1.0f / 60.0f);
  const int lid = f.MorphIndex(a, "eyeBlinkLeft");
  EXPECT_NEAR(f.Weights(a)[lid], 0.5f, 0.02f);
  EXPECT_LT(f.Weights(b)[lid], 0.02f);
  EXPECT_EQ(enl_character_set_profile_override(f.context(), a, "eyelid_basline", 0.5f),
            ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_profile_override(f.context(), a, "eyelid_baseline", 1.5f),
            ENL_ERROR_INVALID_ARGUMENT);
  // Seven more fill the eight slots; a ninth is refused.
  const std::pair<const char*, float> more[] = {{"jawOpen", 0.0f},       {"browInnerUp", 0.0f},
                                                {"breathing_rate", 12.0f}, {"grip_tension", 0.2f},
                                                {"mouthClose", 0.0f},    {"cheekPuff", 0.0f},
                                                {"tongueOut", 0.0f}};
  for (const auto& [name, value] : more)
    ASSERT_EQ(enl_character_set_profile_override(f.context(), a, name, value), ENL_OK) << name;
  EXPECT_EQ(enl_character_set_profile_override(f.context(), a, "jawForward", 0.0f), ENL_ERROR_CAPACITY);
  ASSERT_EQ(enl_character_clear_profile_overrides(f.context(), a), ENL_OK);
  for (int k = 0; k < 2; ++k) enl_context_update(f.context(), 1.0f / 60.0f);
  EXPECT_LT(f.Weights(a)[lid], 0.02f);
}

TEST(Profiles, MangledProfilesAreRefusedNeverCrash) {
  // The built-in profile with random bytes overwritten, cut short or spliced: every result
  // is OK (then it runs) or INVALID_DATA with a message, whatever the damage.
  CharacterFixture f;
  const enl_character c = f.Create(1);
  const std::string good = enl_builtin_profile_json();
  uint64_t x = 0x9E3779B97F4A7C15ull;
  auto next = [&x] {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  };
  int loaded = 0;
  for (int k = 0; k < 300; ++k) {
    std::string text = good;
    switch (k % 3) {
      case 0:
        for (int m = 0; m < 3; ++m) text[next() % text.size()] = static_cast<char>(next() % 256);
        break;
      case 1:
        text.resize(next() % text.size());
        break;
      default: {
        const size_t a = next() % text.size(), b = next() % text.size();
        text = text.substr(0, std::min(a, b)) + text.substr(std::max(a, b));
      }
    }
    enl_profile p{};
    enl_profile_error err{};
    const enl_result r = enl_profile_create_from_json(f.context(), text.c_str(), "m.json", &p, &err);
    ASSERT_TRUE(r == ENL_OK || r == ENL_ERROR_INVALID_DATA) << enl_result_string(r);
    if (r == ENL_OK) {
      ++loaded;
      ASSERT_EQ(enl_character_set_profile(f.context(), c, p), ENL_OK);
      ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / 60.0f), ENL_OK);
      ASSERT_EQ(enl_profile_destroy(f.context(), p), ENL_OK);
    } else {
      EXPECT_NE(std::string(enl_last_error()).find("m.json"), std::string::npos);
      EXPECT_GE(err.line, 1);
    }
  }
  EXPECT_LT(loaded, 300);  // the damage was real
}

TEST(Profiles, TheGamesOwnRateStaysTheBaseUnderAnOverride) {
  // An override of the profile's breathing base and the game's own rate together: at calm
  // the game's rate is what shows, and the state's terms still add on top.
  MoodSim s(20);
  ASSERT_EQ(enl_character_set_profile_override(s.ctx(), s.c(), "breathing_rate", 16.0f), ENL_OK);
  ASSERT_EQ(enl_character_set_breathing(s.ctx(), s.c(), 18.0f, 1.0f), ENL_OK);
  s.Run(10.0);
  EXPECT_NEAR(BreathsPerMinute(s, 300.0), 18.0, 1.0);
}

TEST(MoodApi, RefusesBadInput) {
  CharacterFixture f;
  const enl_character c = f.Create(1);
  enl_context* ctx = f.context();
  EXPECT_EQ(enl_character_set_state(ctx, c, ENL_STATE_FATIGUE, 1.5f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_state(ctx, c, ENL_STATE_PAIN, -0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_state(ctx, c, ENL_STATE_AROUSAL, NAN), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_state(ctx, c, ENL_STATE_PLEASURE, INFINITY), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_state(ctx, c, BadEnum<enl_state>(9), 0.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_state(ctx, c, ENL_STATE_DOMINANCE, -1.0f), ENL_OK);
  EXPECT_EQ(enl_character_set_state(ctx, enl_character{0}, ENL_STATE_PAIN, 0.0f), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_set_emotion(ctx, c, BadEnum<enl_emotion>(8), 1.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_emotion(ctx, c, ENL_EMOTION_JOY, 1.01f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_emotion(ctx, c, ENL_EMOTION_JOY, NAN), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_emotion_by_name(ctx, c, "glee", 1.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_emotion_by_name(ctx, c, nullptr, 1.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_get_affect(ctx, c, nullptr, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_emotion_name(BadEnum<enl_emotion>(-1)), nullptr);
  EXPECT_STREQ(enl_emotion_name(ENL_EMOTION_SURPRISE), "surprise");
  enl_profile p{};
  EXPECT_EQ(enl_profile_create_from_json(ctx, nullptr, nullptr, &p, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_profile_create_from_json(ctx, "{}", nullptr, nullptr, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_profile_create_from_json(ctx, "not json", nullptr, &p, nullptr), ENL_ERROR_INVALID_DATA);
  EXPECT_EQ(enl_character_set_profile(ctx, c, enl_profile{12345}), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_set_profile_override(ctx, c, nullptr, 0.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_profile_override(ctx, c, "jawOpen", NAN), ENL_ERROR_INVALID_ARGUMENT);
}

}  // namespace
}  // namespace enliven::test
