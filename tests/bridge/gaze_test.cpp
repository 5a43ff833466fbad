// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The gaze of a whole character, measured from its output pose through forward
// kinematics: where the eye bones point in the world, how the head turns and how fast,
// what the lids do. Numbers from shared/HUMAN_DATA.md sections 1-3 (docs/gaze.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "enliven/animation/random.h"
#include "enliven/animation/saccades.h"
#include "gltf_text_rig.h"
#include "support/character_fixture.h"
#include "support/pose_fk.h"

namespace enliven::test {
namespace {

constexpr double kRadToDeg = 57.29577951308232;
constexpr float kDegF = 0.017453292519943295f;

// One built-in character with its pose solved into world space each step.
class GazeSim {
 public:
  explicit GazeSim(uint64_t seed, bool quiet = true) : GazeSim(seed, quiet, nullptr) {}
  /// On a rig loaded from `rig_file` (made from `desc`), instead of the built-in one.
  GazeSim(uint64_t seed, bool quiet, const char* rig_file,
          animation::RigDesc desc = animation::MakeDefaultCharacterDesc())
      : c_(rig_file ? f_.CreateOn(LoadRig(f_, rig_file), seed) : f_.Create(seed)),
        fk_(f_, c_, std::move(desc)) {
    left_eye_ = fk_.Bone("leftEye");
    right_eye_ = fk_.Bone("rightEye");
    head_ = fk_.Bone("head");
    chest_ = fk_.Bone("chest");
    if (quiet) {
      // No idle noise and no breathing motion: the head then moves by the gaze alone,
      // so angles can be compared exactly.
      EXPECT_EQ(enl_character_set_idle_noise(ctx(), c_, 0.0f, 1.0f), ENL_OK);
      EXPECT_EQ(enl_character_set_breathing(ctx(), c_, 13.2f, 0.0f), ENL_OK);
    }
    Step(0.0f);
  }

  static enl_rig LoadRig(CharacterFixture& f, const char* path) {
    enl_rig rig{};
    EXPECT_EQ(enl_rig_create_from_file(f.context(), path, &rig), ENL_OK) << enl_last_error();
    return rig;
  }

  enl_context* ctx() const { return f_.context(); }
  enl_character c() const { return c_; }
  CharacterFixture& fixture() { return f_; }

  void Step(float dt) {
    ASSERT_EQ(enl_character_update(ctx(), c_, dt), ENL_OK);
    pose_ = fk_.Solve(f_.Bones(c_, ENL_BONE_SPACE_LOCAL), world_);
  }
  void Run(double seconds, float fps, const std::function<void(double)>& each = {}) {
    const int n = static_cast<int>(std::lround(seconds * fps));
    for (int i = 0; i < n; ++i) {
      if (each) each(i / static_cast<double>(fps));
      Step(1.0f / fps);
    }
  }

  void Target(const glm::vec3& p) {
    const float v[3] = {p.x, p.y, p.z};
    ASSERT_EQ(enl_character_set_attention_target(ctx(), c_, v), ENL_OK);
  }
  void Clear() { ASSERT_EQ(enl_character_clear_attention_target(ctx(), c_), ENL_OK); }
  void SetWorld(const glm::mat4& m) {
    world_ = m;
    ASSERT_EQ(enl_character_set_world_transform(ctx(), c_, ENL_WORLD_ROOT, &m[0][0]), ENL_OK);
  }

  /// A point at yaw/pitch (degrees, from straight ahead of the rest eyes) and distance.
  glm::vec3 At(double yaw_deg, double pitch_deg, double distance) const {
    const double y = yaw_deg / kRadToDeg, p = pitch_deg / kRadToDeg;
    const glm::vec3 d(static_cast<float>(std::cos(p) * std::sin(y)),
                      static_cast<float>(std::sin(p)),
                      static_cast<float>(std::cos(p) * std::cos(y)));
    return glm::vec3(world_ * glm::vec4(rest_eye_mid_ + static_cast<float>(distance) * d, 1.0f));
  }

  glm::vec3 EyePos(int e) const { return glm::vec3(pose_[Eye(e)][3]); }
  glm::vec3 EyeDir(int e) const { return Forward(pose_[Eye(e)]); }
  /// Error of eye e's aim at `target`, degrees.
  double AimError(int e, const glm::vec3& target) const {
    return AngleDeg(EyeDir(e), target - EyePos(e));
  }
  /// Rotation of the head relative to the chest, and of eye e relative to the head.
  glm::quat HeadInChest() const {
    return glm::quat_cast(glm::inverse(Rot(chest_)) * Rot(head_));
  }
  glm::quat EyeInHead(int e) const { return glm::quat_cast(glm::inverse(Rot(head_)) * Rot(Eye(e))); }
  double HeadYaw() const { return YawDeg(HeadInChest() * glm::vec3(0, 0, 1)); }
  double HeadPitch() const { return PitchDeg(HeadInChest() * glm::vec3(0, 0, 1)); }
  double EyeYaw(int e) const { return YawDeg(EyeInHead(e) * glm::vec3(0, 0, 1)); }
  double EyePitch(int e) const { return PitchDeg(EyeInHead(e) * glm::vec3(0, 0, 1)); }
  /// Gaze direction relative to the chest (both eyes' mean).
  glm::vec3 GazeInChest() const {
    const glm::mat3 to_chest = glm::inverse(Rot(chest_));
    return glm::normalize(to_chest * (EyeDir(0) + EyeDir(1)));
  }

  enl_gaze_state Gaze() const {
    enl_gaze_state s{};
    EXPECT_EQ(enl_character_get_gaze(ctx(), c_, &s), ENL_OK);
    return s;
  }
  float Weight(const char* name) const { return f_.Weights(c_)[f_.MorphIndex(c_, name)]; }

 private:
  int Eye(int e) const { return e == 0 ? left_eye_ : right_eye_; }
  glm::mat3 Rot(int b) const {
    const glm::mat3 m(pose_[b]);
    return glm::mat3(glm::normalize(m[0]), glm::normalize(m[1]), glm::normalize(m[2]));
  }

  CharacterFixture f_;
  enl_character c_;
  BuiltinFk fk_;
  int left_eye_ = -1, right_eye_ = -1, head_ = -1, chest_ = -1;
  glm::mat4 world_{1.0f};
  std::vector<glm::mat4> pose_;
  const glm::vec3 rest_eye_mid_{0.0f, 1.65f, 0.087f};  // between the built-in eye centres
};

// Rotation angle between two unit quaternions, degrees. From the chord |a - b| = 2 sin(t/4)
// rather than acos(dot), which rounds small angles to multiples of ~0.04 deg in float.
double AngleBetween(const glm::quat& a, const glm::quat& b) {
  auto chord = [](const glm::quat& p, const glm::quat& q) {
    const double w = p.w - q.w, x = p.x - q.x, y = p.y - q.y, z = p.z - q.z;
    return std::sqrt(w * w + x * x + y * y + z * z);
  };
  const double c = std::fmin(chord(a, b), chord(a, -b));
  return 4.0 * std::asin(std::fmin(1.0, 0.5 * c)) * kRadToDeg;
}

TEST(Gaze, EyesOfThePoseLandOnEveryTarget) {
  GazeSim s(1, /*quiet=*/false);  // with idle noise and breathing: the eyes hold anyway
  animation::Random rng = animation::Random::Make(5, 1);
  for (int k = 0; k < 40; ++k) {
    const glm::vec3 target = s.At(rng.Uniform(-80.0f, 80.0f), rng.Uniform(-45.0f, 40.0f),
                                  rng.Uniform(0.5f, 5.0f));
    s.Target(target);
    s.Run(1.5, 60.0f);
    for (int e = 0; e < 2; ++e) EXPECT_LT(s.AimError(e, target), 0.5) << "target " << k;
    const enl_gaze_state g = s.Gaze();
    const glm::vec3 origin(g.origin[0], g.origin[1], g.origin[2]);
    EXPECT_LT(AngleDeg(glm::vec3(g.direction[0], g.direction[1], g.direction[2]), target - origin),
              0.5);
    EXPECT_EQ(g.has_target, 1);
    EXPECT_EQ(g.target_within_limits, 1);
    EXPECT_GT(g.time_on_target, 0.8f);
    EXPECT_FLOAT_EQ(g.tracking, 1.0f);
  }
}

// The gaze stage keeps the eyes in blocks of 8 characters (gaze_eyes.h): a character made
// where a removed one was starts with fresh eyes, not the other's, as a character in a new
// context does, before its first update and after it.
TEST(Gaze, ACharacterMadeInARemovedOnesPlaceStartsWithFreshEyes) {
  CharacterFixture f, fresh;
  const enl_character stays = f.Create(1);
  enl_character goes = f.Create(2);
  const float side[3] = {3.0f, 1.8f, 0.5f};
  ASSERT_EQ(enl_character_set_attention_target(f.context(), goes, side), ENL_OK);
  for (int frame = 0; frame < 120; ++frame)
    ASSERT_EQ(enl_context_update(f.context(), 1.0f / 60.0f), ENL_OK);
  ASSERT_EQ(enl_character_destroy(f.context(), goes), ENL_OK);
  const enl_character a = f.Create(3), b = fresh.Create(3);
  for (int frame = 0; frame < 2; ++frame) {
    enl_gaze_state ga{}, gb{};
    ASSERT_EQ(enl_character_get_gaze(f.context(), a, &ga), ENL_OK);
    ASSERT_EQ(enl_character_get_gaze(fresh.context(), b, &gb), ENL_OK);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(ga.direction[c], gb.direction[c]) << "frame " << frame;
    for (int e = 0; e < 2; ++e) {
      EXPECT_EQ(ga.eye_yaw_deg[e], gb.eye_yaw_deg[e]) << "frame " << frame;
      EXPECT_EQ(ga.eye_pitch_deg[e], gb.eye_pitch_deg[e]) << "frame " << frame;
    }
    EXPECT_EQ(ga.time_on_target, gb.time_on_target);
    ASSERT_EQ(enl_character_update(f.context(), a, 1.0f / 60.0f), ENL_OK);
    ASSERT_EQ(enl_character_update(fresh.context(), b, 1.0f / 60.0f), ENL_OK);
  }
  (void)stays;
}

TEST(Gaze, SmallShiftsMoveTheEyesAlone) {
  GazeSim s(2);
  ASSERT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
  s.Target(s.At(0, 0, 2));
  s.Run(1.5, 60.0f);
  const glm::vec3 target = s.At(12, -5, 2);
  s.Target(target);
  double head_max = 0;
  s.Run(1.5, 120.0f, [&](double) { head_max = std::max(head_max, std::fabs(s.HeadYaw())); });
  EXPECT_LT(head_max, 0.5);  // Freedman & Sparks: < 20 deg with the eyes centred, no head
  EXPECT_LT(s.AimError(0, target), 0.3);
  EXPECT_NEAR(s.EyeYaw(0), 12.0, 1.0);
}

TEST(Gaze, LargeShiftsBringTheHeadAfterTheEyes) {
  GazeSim s(3);
  s.Target(s.At(0, 0, 2));
  s.Run(1.5, 60.0f);
  const glm::vec3 target = s.At(55, 0, 2);
  s.Target(target);
  double eye_start = -1, head_start = -1, eye_max = 0;
  s.Run(2.0, 240.0f, [&](double t) {
    if (eye_start < 0 && s.EyeYaw(0) > 2.0) eye_start = t;
    if (head_start < 0 && s.HeadYaw() > 1.0) head_start = t;
    eye_max = std::max(eye_max, s.EyeYaw(0));
  });
  ASSERT_GE(eye_start, 0.0);
  ASSERT_GE(head_start, 0.0);
  // The head trails the eyes by 50-140 ms (HUMAN_DATA 3), plus the time to turn 1 deg.
  EXPECT_GT(head_start - eye_start, 0.03);
  EXPECT_LT(head_start - eye_start, 0.2);
  EXPECT_LT(eye_max, 36.0);           // the eyes stop near their comfortable range
  EXPECT_GT(s.HeadYaw(), 40.0);       // the head takes the rest
  EXPECT_LT(s.AimError(0, target), 0.5);
  EXPECT_LT(s.AimError(1, target), 0.5);
}

TEST(Gaze, HeadStopsExactlyAtItsLimits) {
  auto sim = [] {
    auto s = std::make_unique<GazeSim>(4);
    EXPECT_EQ(enl_character_set_gaze_wander(s->ctx(), s->c(), 0.0f, 1.0f), ENL_OK);
    return s;
  };
  {  // 85 deg: past the head's 60 but within reach (60 + 35): the eyes make up the rest.
    auto s = sim();
    const glm::vec3 side = s->At(85, 0, 2);
    s->Target(side);
    s->Run(2.0, 60.0f);
    EXPECT_NEAR(s->HeadYaw(), 60.0, 0.01);
    EXPECT_LT(s->AimError(0, side), 0.5);
    EXPECT_EQ(s->Gaze().target_within_limits, 1);
  }
  {  // 105 deg: beyond reach. The head stays at 60 and the eyes at their 35 deg range.
    auto s = sim();
    s->Target(s->At(105, 0, 2));
    s->Run(2.0, 60.0f);
    EXPECT_NEAR(s->HeadYaw(), 60.0, 0.01);
    EXPECT_NEAR(s->Gaze().yaw_deg, 95.0f, 0.1f);
    EXPECT_EQ(s->Gaze().target_within_limits, 0);
  }
  {  // 65 deg up: head pitch at its 35 deg, the eyes 20 more. (Targets further past the
     // reach fade out, as behind the head: docs/gaze.md.)
    auto s = sim();
    s->Target(s->At(0, 65, 2));
    s->Run(2.0, 60.0f);
    EXPECT_NEAR(s->HeadPitch(), 35.0, 0.01);
    EXPECT_NEAR(s->Gaze().pitch_deg, 55.0f, 0.1f);
  }
  {  // A narrower limit set through the desc is where the head stops.
    auto s = sim();
    enl_gaze_desc desc = ENL_GAZE_DESC_DEFAULT;
    desc.head_yaw_limit_deg = 30.0f;
    ASSERT_EQ(enl_context_set_gaze_desc(s->ctx(), &desc), ENL_OK);
    s->Target(s->At(60, 0, 2));
    s->Run(2.0, 60.0f);
    EXPECT_NEAR(s->HeadYaw(), 30.0, 0.01);
  }
}

// Per-frame angular speeds of the joints, from the pose, against their limits.
struct SpeedCheck {
  glm::quat head, eye[2];
  bool first = true;
  double head_max = 0, eye_max = 0;
  void Sample(const GazeSim& s, double dt) {
    const glm::quat h = s.HeadInChest(), e0 = s.EyeInHead(0), e1 = s.EyeInHead(1);
    if (!first) {
      head_max = std::max(head_max, AngleBetween(h, head) / dt);
      eye_max = std::max({eye_max, AngleBetween(e0, eye[0]) / dt, AngleBetween(e1, eye[1]) / dt});
    }
    first = false;
    head = h;
    eye[0] = e0;
    eye[1] = e1;
  }
};

TEST(Gaze, ATargetCirclingTheHeadNeverFlipsItNorSpeedsItUp) {
  for (float fps : {30.0f, 60.0f, 144.0f}) {
    GazeSim s(5);
    SpeedCheck speed;
    std::vector<double> yaw;
    s.Run(12.0, fps, [&](double t) {
      const double a = 90.0 * t;  // one turn in 4 s around the head, at 1 m
      s.Target(s.At(a, 0, 1.0));
      speed.Sample(s, 1.0 / fps);
      yaw.push_back(s.HeadYaw());
    });
    // Head chain: 200 deg/s yaw (docs/gaze.md); eyes 500 deg/s plus vergence.
    EXPECT_LT(speed.head_max, 200.0 * 1.02) << fps;
    EXPECT_LT(speed.eye_max, 550.0) << fps;
    // Never from one side's limit to the other's within 0.25 s (a flip).
    const int window = static_cast<int>(0.25 * fps);
    for (size_t i = 0; i + window < yaw.size(); ++i)
      EXPECT_FALSE(std::fabs(yaw[i] - yaw[i + window]) > 75.0) << "flip at frame " << i;
    for (double y : yaw) EXPECT_LE(std::fabs(y), 60.01);
  }
}

TEST(Gaze, ATargetBehindTheHeadIsLetGoOfSmoothly) {
  GazeSim s(6);
  ASSERT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
  s.Target(s.At(40, 0, 2));
  s.Run(1.0, 60.0f);
  SpeedCheck speed;
  // Walk the target round to straight behind at 30 deg/s and leave it there.
  s.Run(8.0, 60.0f, [&](double t) {
    s.Target(s.At(std::min(40.0 + 30.0 * t, 180.0), 0, 2));
    speed.Sample(s, 1.0 / 60.0);
  });
  const enl_gaze_state g = s.Gaze();
  EXPECT_EQ(g.tracking, 0.0f);
  EXPECT_EQ(g.target_within_limits, 0);
  EXPECT_LT(std::fabs(s.HeadYaw()), 10.0);  // back near neutral, not straining backwards
  EXPECT_LT(speed.head_max, 204.0);
  // It comes round the other side: the gaze picks it up again.
  const glm::vec3 back = s.At(-50, 0, 2);
  s.Target(back);
  s.Run(2.0, 60.0f);
  EXPECT_LT(s.AimError(0, back), 0.5);
}

TEST(Gaze, NoWanderSaccadeStartsWhileATargetIsSet) {
  GazeSim s(7);
  s.Run(5.0, 60.0f);
  const uint32_t before_target = s.Gaze().saccade_count;
  EXPECT_GT(before_target, 1u);  // it was wandering
  const glm::vec3 target = s.At(10, -5, 1.5);
  s.Target(target);
  s.Run(1.0, 60.0f);
  const uint32_t at_target = s.Gaze().saccade_count;
  glm::vec3 last = s.EyeDir(0);
  double jump = 0;
  s.Run(60.0, 60.0f, [&](double) {
    jump = std::max(jump, AngleDeg(last, s.EyeDir(0)));
    last = s.EyeDir(0);
  });
  EXPECT_EQ(s.Gaze().saccade_count, at_target);
  EXPECT_LT(jump, 0.05);
  EXPECT_LT(s.AimError(0, target), 0.3);
  // Cleared: the wander resumes.
  s.Clear();
  s.Run(10.0, 60.0f);
  EXPECT_GT(s.Gaze().saccade_count, at_target + 3);
  EXPECT_EQ(s.Gaze().tracking, 0.0f);
}

TEST(Gaze, NoJointExceedsItsSpeedAtAnyTransition) {
  for (float fps : {30.0f, 60.0f, 144.0f}) {
    GazeSim s(8, /*quiet=*/false);
    SpeedCheck speed;
    auto run = [&](double seconds, const std::function<void(double)>& each = {}) {
      s.Run(seconds, fps, [&](double t) {
        if (each) each(t);
        speed.Sample(s, 1.0 / fps);
      });
    };
    run(2.0);                                   // wander
    s.Target(s.At(40, 10, 1.5));                // a target appears
    run(1.0);
    s.Target(s.At(-60, -20, 1.0));              // jumps across
    run(1.0);
    run(1.5, [&](double t) {                    // a bird flies past at 8 m/s, 2 m away
      s.Target(s.At(0, 20, 0) + glm::vec3(-6.0 + 8.0 * t, 0.0, 2.0));
    });
    s.Clear();                                  // it is gone
    run(2.0);
    s.Target(s.At(170, 0, 2));                  // one appears behind
    run(1.0);
    s.Target(s.At(20, 0, 0.3));                 // one very near
    run(1.0);
    s.Clear();
    run(1.0);
    // Head chain within 200 deg/s yaw and 150 deg/s pitch (250 combined) plus the idle
    // noise's own motion; eyes within 500 deg/s plus vergence (40 deg/s).
    EXPECT_LT(speed.head_max, 255.0) << fps;
    EXPECT_LT(speed.eye_max, 560.0) << fps;
  }
}

TEST(Gaze, IdleHeadNoiseIsKeptWhileWanderingAndReducedWhileTracking) {
  // Same seed, same noise; one holds a target straight ahead. Wander off in both, so the
  // head moves by its idle noise alone.
  auto head_spread = [](bool tracking) {
    GazeSim s(18, /*quiet=*/false);
    EXPECT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
    if (tracking) s.Target(s.At(0, 0, 3));
    double sum = 0, sum2 = 0;
    int n = 0;
    s.Run(30.0, 60.0f, [&](double) {
      const double y = s.HeadYaw();
      sum += y;
      sum2 += y * y;
      ++n;
    });
    return std::sqrt(sum2 / n - (sum / n) * (sum / n));
  };
  const double wandering = head_spread(false), tracking = head_spread(true);
  EXPECT_GT(wandering, 0.2);  // degrees: the idle noise is there
  EXPECT_NEAR(tracking / wandering, 0.3, 0.1);  // tracking_noise_scale
}

// In conversation the gaze leaves the partner now and then: Eyes Alive's bouts (HUMAN_DATA
// 2: listening 7.9 s at the partner, 0.43 s away; speaking 3.1 s and 0.93 s).
TEST(Gaze, ConversationLooksAwayFromThePartnerAsEyesAliveMeasured) {
  struct Bouts {
    double away_share = 0, mean_away_s = 0, mean_at_s = 0;
  };
  auto measure = [](enl_conversation_mode mode) {
    GazeSim s(19);
    EXPECT_EQ(enl_character_set_conversation_mode(s.ctx(), s.c(), mode), ENL_OK);
    const glm::vec3 partner = s.At(0, 0, 1.5);
    s.Target(partner);
    int away_frames = 0, frames = 0, away_bouts = 0, at_bouts = 0;
    bool was_away = false;
    double away_off_target = 0;
    s.Run(20.0 * 60.0, 30.0f, [&](double) {
      const enl_gaze_state g = s.Gaze();
      ++frames;
      away_frames += g.averting;
      if (g.averting && !was_away) ++away_bouts;
      if (!g.averting && was_away) ++at_bouts;
      if (g.averting) away_off_target += s.AimError(0, partner) > 1.0;
      was_away = g.averting != 0;
    });
    Bouts b;
    b.away_share = static_cast<double>(away_frames) / frames;
    b.mean_away_s = away_bouts ? away_frames / 30.0 / away_bouts : 0;
    b.mean_at_s = at_bouts ? (frames - away_frames) / 30.0 / std::max(at_bouts, 1) : 0;
    // While averting the eyes really are elsewhere most of the time (the saccade away and
    // back takes part of each short bout).
    if (away_frames > 0) {
      EXPECT_GT(away_off_target / away_frames, 0.5);
    }
    return b;
  };
  const Bouts idle = measure(ENL_CONVERSATION_IDLE);
  const Bouts listening = measure(ENL_CONVERSATION_LISTENING);
  const Bouts speaking = measure(ENL_CONVERSATION_SPEAKING);
  EXPECT_EQ(idle.away_share, 0.0);
  EXPECT_NEAR(speaking.mean_away_s, 0.93, 0.15 * 0.93);
  EXPECT_NEAR(speaking.mean_at_s, 3.1, 0.15 * 3.1);
  EXPECT_NEAR(listening.mean_away_s, 0.43, 0.15 * 0.43);
  EXPECT_NEAR(listening.mean_at_s, 7.9, 0.15 * 7.9);
  EXPECT_NEAR(speaking.away_share, 0.93 / (0.93 + 3.1), 0.04);
  EXPECT_NEAR(listening.away_share, 0.43 / (0.43 + 7.9), 0.02);
}

TEST(Gaze, LargeShiftsBlinkMostOfTheTimeSmallOnesNever) {
  auto blinks_for = [](double amplitude) {
    GazeSim s(9);
    EXPECT_EQ(enl_character_set_blink_rate(s.ctx(), s.c(), 0.0f), ENL_OK);
    EXPECT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
    int blinks = 0;
    bool closed = false;
    for (int k = 0; k < 100; ++k) {
      s.Target(s.At((k % 2 ? 0.5 : -0.5) * amplitude, 0, 2));
      s.Run(1.5, 60.0f, [&](double) {
        const bool now = s.Weight("eyeBlinkLeft") > 0.5f;
        if (now && !closed) ++blinks;
        closed = now;
      });
    }
    return blinks;
  };
  // Evinger 1994: lid activity with 97 % of shifts > 33 deg; Enliven blinks for 85 %.
  const int large = blinks_for(60.0);
  EXPECT_GE(large, 72);
  EXPECT_LE(large, 96);
  EXPECT_EQ(blinks_for(16.0), 0);
}

TEST(Gaze, EyelidsFollowTheEyesUpAndDown) {
  GazeSim s(10);
  ASSERT_EQ(enl_character_set_blink_rate(s.ctx(), s.c(), 0.0f), ENL_OK);
  ASSERT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
  s.Target(s.At(0, -15, 2));  // eyes about 15 deg down (the head takes none of it)
  s.Run(1.5, 60.0f);
  const double down = -s.EyePitch(0);
  EXPECT_NEAR(down, 15.0, 1.0);
  // eyeBlink = lid_follow_down (0.35) x down / 25 deg: the upper lids come down.
  EXPECT_NEAR(s.Weight("eyeBlinkLeft"), 0.35 * down / 25.0, 0.01);
  EXPECT_NEAR(s.Weight("eyeBlinkRight"), 0.35 * down / 25.0, 0.02);
  EXPECT_EQ(s.Weight("eyeWideLeft"), 0.0f);
  enl_eyelid_state lids{};
  ASSERT_EQ(enl_character_get_eyelids(s.ctx(), s.c(), &lids), ENL_OK);
  EXPECT_EQ(lids.blink[0], 0.0f);
  EXPECT_NEAR(lids.gaze_lowering[0], s.Weight("eyeBlinkLeft"), 1e-6);
  // A blink rides on top and never passes 1.
  ASSERT_EQ(enl_character_request_blink(s.ctx(), s.c()), ENL_OK);
  float peak = 0;
  s.Run(0.5, 240.0f, [&](double) { peak = std::max(peak, s.Weight("eyeBlinkLeft")); });
  EXPECT_GT(peak, 0.99f);
  EXPECT_LE(peak, 1.0f);
  s.Target(s.At(0, 12, 2));  // up: the lids rise
  s.Run(1.5, 60.0f);
  EXPECT_EQ(s.Weight("eyeBlinkLeft"), 0.0f);
  EXPECT_NEAR(s.Weight("eyeWideLeft"), 0.2 * s.EyePitch(0) / 20.0, 0.01);
}

TEST(Gaze, EyeMorphsCarryTheDirectionForRigsWithoutEyeBones) {
  GazeSim s(11);
  ASSERT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
  s.Target(s.At(-15, 0, 3));  // to the character's right
  s.Run(1.5, 60.0f);
  // AUTO on a rig with eye bones: bones turn, eyeLook weights stay 0.
  EXPECT_NEAR(s.EyeYaw(0), -15.0, 1.0);
  EXPECT_EQ(s.Weight("eyeLookOutRight"), 0.0f);
  ASSERT_EQ(enl_character_set_eye_output(s.ctx(), s.c(), ENL_EYE_OUTPUT_MORPHS), ENL_OK);
  s.Step(1.0f / 60.0f);
  EXPECT_NEAR(s.EyeYaw(0), 0.0, 1e-3);  // bones at rest
  const enl_gaze_state g = s.Gaze();
  // Weight 1 at 30 deg: the right eye looks out, the left eye in, by the eyes' own yaw.
  EXPECT_NEAR(s.Weight("eyeLookOutRight"), -g.eye_yaw_deg[1] / 30.0f, 1e-3f);
  EXPECT_NEAR(s.Weight("eyeLookInLeft"), -g.eye_yaw_deg[0] / 30.0f, 1e-3f);
  EXPECT_NEAR(s.Weight("eyeLookInLeft"), 0.5f, 0.05f);
  EXPECT_EQ(s.Weight("eyeLookOutLeft"), 0.0f);
  EXPECT_EQ(s.Weight("eyeLookInRight"), 0.0f);
  ASSERT_EQ(enl_character_set_eye_output(s.ctx(), s.c(), ENL_EYE_OUTPUT_BOTH), ENL_OK);
  s.Step(1.0f / 60.0f);
  EXPECT_NEAR(s.EyeYaw(0), -15.0, 1.0);
  EXPECT_GT(s.Weight("eyeLookOutRight"), 0.4f);
}

TEST(Gaze, EyesConvergeOnNearTargetsAtVergenceSpeed) {
  GazeSim s(12);
  ASSERT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
  const glm::vec3 far_target = s.At(0, 0, 4.0);
  s.Target(far_target);
  s.Run(2.0, 60.0f);
  const double ipd = glm::length(s.EyePos(0) - s.EyePos(1));
  EXPECT_NEAR(AngleDeg(s.EyeDir(0), s.EyeDir(1)), 2.0 * std::atan(0.5 * ipd / 4.0) * kRadToDeg, 0.1);
  const glm::vec3 near_target = s.At(0, 0, 0.25);
  s.Target(near_target);
  double last = AngleDeg(s.EyeDir(0), s.EyeDir(1)), fastest = 0;
  s.Run(1.0, 120.0f, [&](double) {
    const double v = AngleDeg(s.EyeDir(0), s.EyeDir(1));
    fastest = std::max(fastest, (v - last) * 120.0);
    last = v;
  });
  EXPECT_NEAR(last, 2.0 * std::atan(0.5 * ipd / 0.25) * kRadToDeg, 0.3);
  EXPECT_LT(fastest, 41.0);  // vergence is slow: <= 25-70 deg/s (HUMAN_DATA 2), 40 here
  EXPECT_LT(s.AimError(0, near_target), 0.3);
  EXPECT_LT(s.AimError(1, near_target), 0.3);
}

TEST(Gaze, WorldTransformAndFacingAreHonoured) {
  GazeSim s(13);
  ASSERT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
  // Turned 90 deg to the world's +X and moved: a target ahead of it needs no turn.
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, 3)) *
                          glm::mat4_cast(glm::angleAxis(1.5707963f, glm::vec3(0, 1, 0)));
  s.SetWorld(world);
  const glm::vec3 ahead = s.At(0, 0, 3);
  EXPECT_GT(ahead.x, 7.0f);
  s.Target(ahead);
  s.Run(1.5, 60.0f);
  EXPECT_LT(std::fabs(s.HeadYaw()), 0.1);
  EXPECT_LT(s.AimError(0, ahead), 0.3);
  const glm::vec3 left = s.At(70, 0, 3);
  s.Target(left);
  s.Run(1.5, 60.0f);
  EXPECT_LT(s.AimError(0, left), 0.5);
  EXPECT_GT(s.HeadYaw(), 30.0);
}

TEST(Gaze, ARigFacingMinusZLooksRightOnceItsFacingIsSet) {
  // The built-in character turned to face -Z in its own model space, as VRM 0.x models
  // do, written to a file and loaded back like any third-party rig.
  animation::RigDesc desc = animation::MakeDefaultCharacterDesc();
  desc.bones[0].rest.rotation = glm::angleAxis(3.14159265f, glm::vec3(0, 1, 0));
  ASSERT_EQ(desc.bones[0].name, "root");
  animation::Rig rig;
  std::string error;
  ASSERT_TRUE(animation::Rig::Build(desc, &rig, &error)) << error;
  const std::string path = std::string(ENLIVEN_TEST_OUTPUT_DIR) + "/facing_minus_z.glb";
  ASSERT_TRUE(animation::WriteGlbFile(rig, nullptr, path, &error)) << error;
  GazeSim s(17, true, path.c_str(), desc);
  ASSERT_EQ(enl_character_set_gaze_wander(s.ctx(), s.c(), 0.0f, 1.0f), ENL_OK);
  const float forward[3] = {0, 0, -1}, up[3] = {0, 1, 0};
  ASSERT_EQ(enl_character_set_facing(s.ctx(), s.c(), forward, up), ENL_OK);
  // 30 deg to the character's own left (its left is world -X when it faces -Z).
  const glm::vec3 eye_mid(0.0f, 1.65f, -0.087f);
  const glm::vec3 target = eye_mid + 2.0f * glm::vec3(-std::sin(30 * kDegF), 0, -std::cos(30 * kDegF));
  s.Target(target);
  s.Run(1.5, 60.0f);
  EXPECT_LT(s.AimError(0, target), 0.5);
  EXPECT_LT(s.AimError(1, target), 0.5);
  EXPECT_NEAR(s.Gaze().yaw_deg, 30.0f, 0.5f);
  EXPECT_EQ(s.Gaze().target_within_limits, 1);
}

TEST(Gaze, ANeckParentTransformGivesTheSamePoseAsTheRoot) {
  GazeSim a(15), b(15);
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, -2)) *
                          glm::mat4_cast(glm::angleAxis(0.7f, glm::vec3(0, 1, 0)));
  a.SetWorld(world);
  // The chest's world transform: the root's times the chest's rest model matrix.
  const glm::mat4 chest = world * glm::translate(glm::mat4(1.0f), glm::vec3(0, 1.26f, 0));
  ASSERT_EQ(enl_character_set_world_transform(b.ctx(), b.c(), ENL_WORLD_NECK_PARENT, &chest[0][0]),
            ENL_OK);
  const glm::vec3 target = glm::vec3(world * glm::vec4(0.8f, 1.9f, 1.5f, 1.0f));
  a.Target(target);
  b.Target(target);
  for (int i = 0; i < 120; ++i) {
    a.Step(1.0f / 60.0f);
    b.Step(1.0f / 60.0f);
    ASSERT_LT(AngleBetween(a.HeadInChest(), b.HeadInChest()), 1e-2) << i;
    ASSERT_LT(AngleBetween(a.EyeInHead(0), b.EyeInHead(0)), 1e-2) << i;
  }
}

// Saccades measured from the eye bones over a long wander: amplitudes follow Eyes Alive's
// exp(-A / 6.9 deg) and durations the main sequence 25 ms + 2.4 ms/deg (HUMAN_DATA 2).
TEST(Gaze, WanderSaccadesFollowEyesAliveAndTheMainSequence) {
  GazeSim s(16);
  const float fps = 240.0f;
  std::vector<glm::vec3> gaze;
  s.Run(20.0 * 60.0, fps, [&](double) { gaze.push_back(s.GazeInChest()); });
  // Minimum-jerk position fractions at 10 % and 90 % of the way (10s^3 - 15s^4 + 6s^5).
  auto tau_at = [](double frac) {
    double lo = 0, hi = 1;
    for (int k = 0; k < 60; ++k) {
      const double m = 0.5 * (lo + hi), p = m * m * m * (10 - 15 * m + 6 * m * m);
      (p < frac ? lo : hi) = m;
    }
    return lo;
  };
  const double tau_span = tau_at(0.9) - tau_at(0.1);
  std::vector<double> amplitudes;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n_fit = 0;
  size_t i = 1;
  const double v_on = 20.0;  // deg/s: head-free fixations move far slower than this
  while (i < gaze.size()) {
    if (AngleDeg(gaze[i - 1], gaze[i]) * fps < v_on) {
      ++i;
      continue;
    }
    const size_t start = i - 1;
    while (i < gaze.size() && AngleDeg(gaze[i - 1], gaze[i]) * fps >= v_on * 0.25) ++i;
    const size_t end = std::min(i, gaze.size() - 1);
    const double a = AngleDeg(gaze[start], gaze[end]);
    if (a < 0.5) continue;
    amplitudes.push_back(a);
    if (a < 15.0 && a > 2.0) {  // eyes-only saccades: the head does not stretch them
      // Time from 10 % to 90 % of the way, interpolated between frames.
      auto crossing = [&](double frac) {
        for (size_t k = start + 1; k <= end; ++k) {
          const double p0 = AngleDeg(gaze[start], gaze[k - 1]) / a;
          const double p1 = AngleDeg(gaze[start], gaze[k]) / a;
          if (p1 >= frac) return (static_cast<double>(k - 1) + (frac - p0) / std::max(p1 - p0, 1e-9)) / fps;
        }
        return static_cast<double>(end) / fps;
      };
      const double d = (crossing(0.9) - crossing(0.1)) / tau_span;
      sx += a;
      sy += d;
      sxx += a * a;
      sxy += a * d;
      ++n_fit;
    }
  }
  ASSERT_GT(amplitudes.size(), 800u);
  // Shares below 5, 10 and 15 deg against the truncated exponential on [0.5, 25] deg
  // (look-aways, 5 % of saccades at 20-40 deg, sit above 15 deg).
  const animation::SaccadeParams p;
  const double lam = 1.0 / (p.amplitude_decay * kRadToDeg);
  const double lo = p.min_amplitude * kRadToDeg, hi = p.max_amplitude * kRadToDeg;
  auto cdf = [&](double x) {
    return (std::exp(-lam * lo) - std::exp(-lam * x)) / (std::exp(-lam * lo) - std::exp(-lam * hi));
  };
  for (double edge : {5.0, 10.0, 15.0}) {
    const double share =
        static_cast<double>(std::count_if(amplitudes.begin(), amplitudes.end(),
                                          [&](double a) { return a < edge; })) /
        static_cast<double>(amplitudes.size());
    const double model = (1.0 - p.look_away_share) * cdf(edge);
    EXPECT_NEAR(share, model, 0.15 * model) << "below " << edge;
  }
  ASSERT_GT(n_fit, 300);
  const double slope = (n_fit * sxy - sx * sy) / (n_fit * sxx - sx * sx);
  const double intercept = (sy - slope * sx) / n_fit;
  EXPECT_NEAR(slope * 1000.0, 2.4, 0.15 * 2.4);     // ms per degree
  EXPECT_NEAR(intercept * 1000.0, 25.0, 0.15 * 25.0);  // ms
}

TEST(GazeApi, RefusesBadInput) {
  CharacterFixture f;
  const enl_character c = f.Create(1);
  enl_context* ctx = f.context();
  const float id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float m[16];
  std::copy(id, id + 16, m);
  EXPECT_EQ(enl_character_set_world_transform(ctx, c, ENL_WORLD_ROOT, nullptr),
            ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_world_transform(ctx, c, BadEnum<enl_world_space>(7), id),
            ENL_ERROR_INVALID_ARGUMENT);
  m[5] = NAN;
  EXPECT_EQ(enl_character_set_world_transform(ctx, c, ENL_WORLD_ROOT, m), ENL_ERROR_INVALID_ARGUMENT);
  m[5] = 1;
  m[3] = 0.5f;  // projective row
  EXPECT_EQ(enl_character_set_world_transform(ctx, c, ENL_WORLD_ROOT, m), ENL_ERROR_INVALID_ARGUMENT);
  m[3] = 0;
  m[0] = -1;  // mirroring
  EXPECT_EQ(enl_character_set_world_transform(ctx, c, ENL_WORLD_ROOT, m), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(enl_last_error()).find("mirroring"), std::string::npos);
  m[0] = 0;  // singular
  EXPECT_EQ(enl_character_set_world_transform(ctx, c, ENL_WORLD_ROOT, m), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_world_transform(ctx, enl_character{0}, ENL_WORLD_ROOT, id),
            ENL_ERROR_INVALID_HANDLE);
  const float nan3[3] = {0, NAN, 1};
  EXPECT_EQ(enl_character_set_attention_target(ctx, c, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_attention_target(ctx, c, nan3), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_clear_attention_target(ctx, enl_character{0}), ENL_ERROR_INVALID_HANDLE);
  const float fwd[3] = {0, 0, 1}, zero[3] = {0, 0, 0}, tilted[3] = {0, 1, 0.2f};
  EXPECT_EQ(enl_character_set_facing(ctx, c, zero, fwd), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_facing(ctx, c, fwd, tilted), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_facing(ctx, c, fwd, nan3), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_eye_output(ctx, c, BadEnum<enl_eye_output>(4)),
            ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_gaze_wander(ctx, c, -1.0f, 1.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_gaze_wander(ctx, c, 60.0f, 2.5f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_set_gaze_wander(ctx, c, NAN, 1.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_get_gaze(ctx, c, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_get_eyelids(ctx, c, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  // Every desc field out of its limits is refused and named; nothing changes.
  const enl_gaze_desc good = ENL_GAZE_DESC_DEFAULT;
  constexpr int kFields = sizeof(enl_gaze_desc) / sizeof(float);
  const char* names[kFields] = {"head_yaw_limit_deg", "head_pitch_up_limit_deg",
                                "head_pitch_down_limit_deg", "eye_yaw_limit_deg",
                                "eye_pitch_up_limit_deg", "eye_pitch_down_limit_deg",
                                "eyes_only_deg", "eye_speed_deg_s", "head_yaw_speed_deg_s",
                                "head_pitch_speed_deg_s", "neck_share", "vergence_speed_deg_s",
                                "shift_blink_threshold_deg", "shift_blink_probability",
                                "tracking_noise_scale", "lid_follow_down", "lid_follow_up"};
  for (int k = 0; k < kFields; ++k) {
    for (float bad : {-5.0f, 5000.0f, NAN}) {
      enl_gaze_desc d = good;
      reinterpret_cast<float*>(&d)[k] = bad;
      EXPECT_EQ(enl_context_set_gaze_desc(ctx, &d), ENL_ERROR_INVALID_ARGUMENT) << names[k];
      EXPECT_NE(std::string(enl_last_error()).find(names[k]), std::string::npos) << names[k];
    }
  }
  enl_gaze_desc now{};
  ASSERT_EQ(enl_context_get_gaze_desc(ctx, &now), ENL_OK);
  for (int k = 0; k < kFields; ++k)
    EXPECT_NEAR(reinterpret_cast<float*>(&now)[k], reinterpret_cast<const float*>(&good)[k], 1e-4f)
        << "the default desc is the macro: " << names[k];
  EXPECT_EQ(enl_context_set_gaze_desc(nullptr, &good), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_context_set_gaze_desc(ctx, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_context_get_gaze_desc(ctx, nullptr), ENL_ERROR_INVALID_ARGUMENT);
}

// Found by fuzz_gltf (tests/fuzz): an eye bone with a zero scale on one axis (how glTF files
// hide a node) under a rotated head gave NaN bone rotations: the eye's frame normalised a
// zero column. Its frame now comes from the other two axes.
TEST(Gaze, AZeroScaledEyeUnderARotatedHeadKeepsEveryRotationUnit) {
  const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"name": "Hips", "children": [1], "translation": [0, 1, 0]},
           {"name": "Spine", "children": [2], "translation": [0, 0.2, 0]},
           {"name": "Head", "children": [3, 4], "rotation": [0, 0, 2, 1]},
           {"name": "LeftEye", "translation": [0.03, 0.05, 0.08]},
           {"name": "RightEye", "translation": [-0.03, 0.05, 0.08], "scale": [0, 1, 1]}],
 "extensionsUsed": ["VRMC_vrm"],
 "extensions": {"VRMC_vrm": {"specVersion": "1.0", "humanoid": {"humanBones": {"hips": {"node": 0},
   "head": {"node": 2}, "leftEye": {"node": 3}}}, "lookAt": {"type": "bone"}}}})";
  enl_context* ctx = nullptr;
  ASSERT_EQ(enl_context_create(nullptr, &ctx), ENL_OK);
  const enl_rig rig = RigFromGltfText(ctx, gltf);
  ASSERT_NE(rig.id, 0u);
  enl_character_desc cd{};
  cd.rig = rig;
  cd.seed = 1;
  enl_character c{};
  ASSERT_EQ(enl_character_create(ctx, &cd, &c), ENL_OK);
  const float target[3] = {0.5f, 1.6f, 1.0f};
  ASSERT_EQ(enl_character_set_attention_target(ctx, c, target), ENL_OK);
  uint32_t n = 0;
  ASSERT_EQ(enl_character_get_bone_count(ctx, c, &n), ENL_OK);
  ASSERT_GT(n, 0u);
  std::vector<enl_bone_pose> poses(n);
  for (float dt : {0.0f, 1.0f / 60.0f, 0.5f}) {
    ASSERT_EQ(enl_character_update(ctx, c, dt), ENL_OK);
    ASSERT_EQ(enl_character_get_bone_poses(ctx, c, ENL_BONE_SPACE_LOCAL, poses.data(), n), ENL_OK);
    for (const enl_bone_pose& p : poses) {
      const float* q = p.rotation;
      EXPECT_NEAR(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), 1.0f, 1e-3f)
          << "bone " << p.bone_index << " at dt " << dt;
    }
  }
  enl_context_destroy(ctx);
}

// The gaze's promise of determinism, read where a game reads it: two characters with the
// same seed and the same calls look the same way bit for bit (gaze state and eye/head
// bones), one with another seed does not.
TEST(Gaze, SameSeedSameGazeBitsDifferentSeedsDiffer) {
  CharacterFixture f;
  const enl_character c[3] = {f.Create(5), f.Create(5), f.Create(6)};
  bool other_differs = false;
  for (int frame = 0; frame < 1800; ++frame) {
    // Wander, then follow a moving target, then wander again.
    for (enl_character ch : c) {
      if (frame == 600 || (frame > 600 && frame < 1200)) {
        const float a = 0.02f * static_cast<float>(frame);
        const float p[3] = {1.5f * std::sin(a), 1.6f + 0.3f * std::cos(a), 2.0f};
        ASSERT_EQ(enl_character_set_attention_target(f.context(), ch, p), ENL_OK);
      } else if (frame == 1200) {
        ASSERT_EQ(enl_character_clear_attention_target(f.context(), ch), ENL_OK);
      }
    }
    ASSERT_EQ(enl_context_update(f.context(), 1.0f / 60.0f), ENL_OK);
    enl_gaze_state g[3];
    for (int k = 0; k < 3; ++k) ASSERT_EQ(enl_character_get_gaze(f.context(), c[k], &g[k]), ENL_OK);
    ASSERT_EQ(std::memcmp(&g[0], &g[1], sizeof(enl_gaze_state)), 0) << "frame " << frame;
    const auto b0 = f.Bones(c[0], ENL_BONE_SPACE_LOCAL), b1 = f.Bones(c[1], ENL_BONE_SPACE_LOCAL);
    ASSERT_EQ(std::memcmp(b0.data(), b1.data(), b0.size() * sizeof(enl_bone_pose)), 0)
        << "frame " << frame;
    other_differs |= std::memcmp(&g[0], &g[2], sizeof(enl_gaze_state)) != 0;
  }
  EXPECT_TRUE(other_differs);
}

// A rig whose only bone is a head with a rotated rest pose (10 degrees about Y) and no neck
// turns toward a target as one whose head rests straight does: the face's world forward,
// rest facing (+Z) carried by the posed head, measured by forward kinematics.
TEST(Gaze, HeadWithRotatedRestAndNoNeckTurnsToTheTarget) {
  auto write = [](const char* file, const char* rotation) {
    const std::string path = std::string(ENLIVEN_TEST_OUTPUT_DIR) + "/" + file;
    std::FILE* fp = std::fopen(path.c_str(), "wb");
    EXPECT_NE(fp, nullptr);
    if (fp) {
      std::fprintf(fp, R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
                       R"("nodes":[{"name":"Head","rotation":[%s]}]})", rotation);
      std::fclose(fp);
    }
    return path;
  };
  const glm::quat rests[2] = {glm::quat(1.0f, 0.0f, 0.0f, 0.0f),
                              glm::quat(0.9961947f, 0.0f, 0.0871557f, 0.0f)};  // w, x, y, z
  const std::string paths[2] = {write("head_straight.gltf", "0, 0, 0, 1"),
                                write("head_rotated.gltf", "0, 0.0871557, 0, 0.9961947")};
  float yaw_deg[2] = {0.0f, 0.0f}, pitch_deg[2] = {0.0f, 0.0f};
  for (int k = 0; k < 2; ++k) {
    CharacterFixture f;
    enl_rig rig{};
    ASSERT_EQ(enl_rig_create_from_file(f.context(), paths[k].c_str(), &rig), ENL_OK)
        << enl_last_error();
    const enl_character c = f.CreateOn(rig, 8);
    ASSERT_EQ(enl_character_set_gaze_wander(f.context(), c, 0.0f, 0.0f), ENL_OK);
    // 40 degrees to the character's left (+X when facing +Z), 2 m away and 0.7 m up, so
    // that the turn does not commute with the rest's rotation about Y.
    const float target[3] = {2.0f * std::sin(0.6981317f), 0.7f, 2.0f * std::cos(0.6981317f)};
    ASSERT_EQ(enl_character_set_attention_target(f.context(), c, target), ENL_OK);
    for (int i = 0; i < 180; ++i) ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / 60.0f), ENL_OK);
    const int head = f.BoneIndex(c, "Head");
    ASSERT_GE(head, 0);
    const enl_bone_pose p = f.Bones(c, ENL_BONE_SPACE_LOCAL)[head];
    const glm::quat local(p.rotation[3], p.rotation[0], p.rotation[1], p.rotation[2]);
    const glm::vec3 forward = local * (glm::inverse(rests[k]) * glm::vec3(0.0f, 0.0f, 1.0f));
    yaw_deg[k] = std::atan2(forward.x, forward.z) * 57.29578f;
    pitch_deg[k] = std::asin(std::clamp(forward.y, -1.0f, 1.0f)) * 57.29578f;
  }
  EXPECT_GT(yaw_deg[0], 10.0f);  // the straight head turns toward the target
  EXPECT_GT(pitch_deg[0], 5.0f);
  EXPECT_NEAR(yaw_deg[1], yaw_deg[0], 1.0f) << "straight " << yaw_deg[0] << ", rotated " << yaw_deg[1];
  EXPECT_NEAR(pitch_deg[1], pitch_deg[0], 1.0f)
      << "straight " << pitch_deg[0] << ", rotated " << pitch_deg[1];
}

}  // namespace
}  // namespace enliven::test
