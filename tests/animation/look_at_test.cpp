// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The look-at solver's contract (invalid inputs are refused), its agreement with the
// matrix construction and with glm::quatLookAt, its limits, degenerate cases and parent
// scale, and the tracker's promise, measured from the output rotation: a target circling
// or jumping behind the head never makes the head flip or exceed its speed limit.
#include "enliven/animation/look_at.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "enliven/animation/random.h"

namespace enliven::animation {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDeg = kLookAtDegToRad;
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// Angle between two rotations, robust for tiny angles (atan2 of the vector part rather
// than acos of w, which loses ~0.04 deg of resolution in float).
float AngleBetween(const glm::quat& a, const glm::quat& b) {
  const glm::quat d = glm::inverse(a) * b;
  const float s = glm::length(glm::vec3(d.x, d.y, d.z));
  return 2.0f * std::atan2(s, std::abs(d.w));
}

float AngleBetween(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Unit direction for yaw/pitch in the default convention (+X side, +Y up, +Z forward).
glm::vec3 Direction(float yaw, float pitch) {
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

// Yaw and pitch of the head as a user sees it: where the output rotation points +Z.
float PoseYaw(const glm::quat& q) {
  const glm::vec3 f = q * glm::vec3(0.0f, 0.0f, 1.0f);
  return std::atan2(f.x, f.z);
}
float PosePitch(const glm::quat& q) {
  const glm::vec3 f = q * glm::vec3(0.0f, 0.0f, 1.0f);
  return std::atan2(f.y, std::sqrt(f.x * f.x + f.z * f.z));
}

glm::mat4 BodyTransform(const glm::vec3& position, float body_yaw) {
  return glm::rotate(glm::translate(glm::mat4(1.0f), position), body_yaw,
                     glm::vec3(0.0f, 1.0f, 0.0f));
}

// ---------------------------------------------------------------------------------------
// Invalid inputs.

TEST(LookAtValidate, HeadAxesRefuseNonUnitParallelAndNan) {
  EXPECT_TRUE(HeadAxes{}.Validate());
  EXPECT_TRUE((HeadAxes{{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}}.Validate()));
  EXPECT_FALSE((HeadAxes{{0.0f, 0.0f, 2.0f}, {0.0f, 1.0f, 0.0f}}.Validate()));
  EXPECT_FALSE((HeadAxes{{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}}.Validate()));
  EXPECT_FALSE((HeadAxes{{0.0f, 0.0f, 1.0f}, {0.0f, 0.7071f, 0.7071f}}.Validate()));
  EXPECT_FALSE((HeadAxes{{0.0f, 0.0f, kNan}, {0.0f, 1.0f, 0.0f}}.Validate()));
}

TEST(LookAtValidate, LimitsRefuseWrongSignsRangeAndNan) {
  EXPECT_TRUE(LookAtLimits{}.Validate());
  LookAtLimits l;
  l.yaw_min = 0.1f;
  EXPECT_FALSE(l.Validate());
  l = {};
  l.yaw_max = -0.1f;
  EXPECT_FALSE(l.Validate());
  l = {};
  l.yaw_max = 4.0f;
  EXPECT_FALSE(l.Validate());
  l = {};
  l.pitch_up = -0.1f;
  EXPECT_FALSE(l.Validate());
  l = {};
  l.pitch_down = 2.0f;
  EXPECT_FALSE(l.Validate());
  l = {};
  l.pitch_up = kNan;
  EXPECT_FALSE(l.Validate());
}

TEST(LookAtValidate, TrackerParamsRefuseEachBadField) {
  EXPECT_TRUE(LookAtTrackerParams{}.Validate());
  const auto bad = [](auto set) {
    LookAtTrackerParams p;
    set(p);
    return !p.Validate();
  };
  EXPECT_TRUE(bad([](LookAtTrackerParams& p) { p.limits.yaw_min = 1.0f; }));
  EXPECT_TRUE(bad([](LookAtTrackerParams& p) { p.max_yaw_speed = 0.0f; }));
  EXPECT_TRUE(bad([](LookAtTrackerParams& p) { p.max_pitch_speed = -1.0f; }));
  EXPECT_TRUE(bad([](LookAtTrackerParams& p) { p.max_yaw_speed = kNan; }));
  EXPECT_TRUE(bad([](LookAtTrackerParams& p) { p.fade_margin = -0.1f; }));
  EXPECT_TRUE(bad([](LookAtTrackerParams& p) { p.fade_range = 0.0f; }));
  EXPECT_TRUE(bad([](LookAtTrackerParams& p) { p.behind_weight = 1.5f; }));
  EXPECT_TRUE(bad([](LookAtTrackerParams& p) { p.influence_time = -1.0f; }));
}

TEST(LookAtValidate, TrackerUpdateRefusesBadDtAndParamsAndChangesNothing) {
  LookAtTracker tracker;
  tracker.yaw = 0.3f;
  tracker.pitch = -0.1f;
  tracker.influence = 0.5f;
  LookAtSolution target;
  target.unclamped_yaw = 1.0f;
  LookAtTrackerParams params;
  EXPECT_FALSE(tracker.Update(target, -0.01f, params));
  EXPECT_FALSE(tracker.Update(target, kNan, params));
  EXPECT_FALSE(tracker.Update(target, std::numeric_limits<float>::infinity(), params));
  params.max_yaw_speed = 0.0f;
  EXPECT_FALSE(tracker.Update(target, 0.016f, params));
  EXPECT_EQ(tracker.yaw, 0.3f);
  EXPECT_EQ(tracker.pitch, -0.1f);
  EXPECT_EQ(tracker.influence, 0.5f);
  EXPECT_EQ(tracker.side, 0);
}

// ---------------------------------------------------------------------------------------
// 1. Orientation-matrix construction.

TEST(LookAtOrientation, AgreesWithQuatLookAtForPlusZForward) {
  Random rng = Random::Make(7, 1);
  float worst = 0.0f;
  for (int i = 0; i < 1000; ++i) {
    LookAtOrientationInput in;
    in.head_position = {rng.Uniform(-5.0f, 5.0f), rng.Uniform(0.0f, 2.0f),
                        rng.Uniform(-5.0f, 5.0f)};
    const glm::vec3 dir = Direction(rng.Uniform(-kPi, kPi), rng.Uniform(-1.4f, 1.4f));
    in.target = in.head_position + rng.Uniform(0.2f, 5.0f) * dir;
    const LookAtOrientation o = SolveLookAtOrientation(in);
    ASSERT_FALSE(o.degenerate);
    ASSERT_FALSE(o.used_fallback_up);
    // glm's right-handed quatLookAt points -Z along its direction: give it -dir so that
    // its +Z is our forward.
    const glm::quat reference = glm::quatLookAt(-dir, glm::vec3(0.0f, 1.0f, 0.0f));
    worst = std::max(worst, AngleBetween(o.rotation, reference));
    worst = std::max(worst, AngleBetween(o.rotation * glm::vec3(0.0f, 0.0f, 1.0f), dir));
    // No roll: the side axis stays horizontal.
    ASSERT_NEAR(o.side.y, 0.0f, 1e-6f);
    ASSERT_GT(o.up.y, 0.0f);
  }
  EXPECT_LT(worst, 0.01f * kDeg);
}

TEST(LookAtOrientation, MapsConfiguredAxesOntoTheBasis) {
  // A bone convention with forward +X and up +Z (e.g. an exported Blender bone).
  Random rng = Random::Make(7, 2);
  LookAtOrientationInput in;
  in.axes = {{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 dir = Direction(rng.Uniform(-kPi, kPi), rng.Uniform(-1.4f, 1.4f));
    in.target = 2.0f * dir;
    const LookAtOrientation o = SolveLookAtOrientation(in);
    ASSERT_LT(AngleBetween(o.rotation * in.axes.forward, dir), 0.01f * kDeg);
    ASSERT_LT(AngleBetween(o.rotation * in.axes.up, o.up), 0.01f * kDeg);
    ASSERT_LT(AngleBetween(o.rotation * in.axes.Side(), o.side), 0.01f * kDeg);
  }
}

TEST(LookAtOrientation, StraightUpAndDownUseTheFallbackUp) {
  LookAtOrientationInput in;
  in.target = {0.0f, 3.0f, 0.0f};
  LookAtOrientation o = SolveLookAtOrientation(in);
  EXPECT_FALSE(o.degenerate);
  EXPECT_TRUE(o.used_fallback_up);
  EXPECT_LT(AngleBetween(o.rotation * glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
            1e-5f);
  // Continuous with tipping the head back from +Z: side stays +X, the top points back.
  EXPECT_LT(AngleBetween(o.side, glm::vec3(1.0f, 0.0f, 0.0f)), 1e-5f);
  EXPECT_LT(AngleBetween(o.up, glm::vec3(0.0f, 0.0f, -1.0f)), 1e-5f);

  in.target = {0.0f, -3.0f, 0.0f};
  o = SolveLookAtOrientation(in);
  EXPECT_TRUE(o.used_fallback_up);
  EXPECT_LT(AngleBetween(o.side, glm::vec3(1.0f, 0.0f, 0.0f)), 1e-5f);
  EXPECT_LT(AngleBetween(o.up, glm::vec3(0.0f, 0.0f, 1.0f)), 1e-5f);

  // The head already looks straight up: its current up is the next fallback.
  in.target = {0.0f, 3.0f, 0.0f};
  in.current_rotation = glm::angleAxis(-0.5f * kPi, glm::vec3(1.0f, 0.0f, 0.0f));
  o = SolveLookAtOrientation(in);
  EXPECT_TRUE(o.used_fallback_up);
  EXPECT_LT(AngleBetween(o.rotation, in.current_rotation), 1e-5f);
}

TEST(LookAtOrientation, TargetAtThePivotKeepsTheCurrentRotation) {
  LookAtOrientationInput in;
  in.head_position = {1.0f, 1.6f, 0.0f};
  in.target = in.head_position + glm::vec3(0.0f, 0.0f, 1e-6f);
  in.current_rotation = glm::angleAxis(0.4f, glm::vec3(0.0f, 1.0f, 0.0f));
  LookAtOrientation o = SolveLookAtOrientation(in);
  EXPECT_TRUE(o.degenerate);
  EXPECT_LT(AngleBetween(o.rotation, in.current_rotation), 1e-6f);
  in.target = {kNan, 0.0f, 0.0f};
  o = SolveLookAtOrientation(in);
  EXPECT_TRUE(o.degenerate);
  EXPECT_TRUE(std::isfinite(o.rotation.w));
}

// ---------------------------------------------------------------------------------------
// 2. Yaw/pitch in parent space.

TEST(LookAtYawPitch, AgreesWithMatrixConstructionAndQuatLookAt) {
  Random rng = Random::Make(11, 1);
  const LookAtLimits limits;
  float worst_angle = 0.0f;
  float worst_matrix = 0.0f;
  float worst_glm = 0.0f;
  for (int i = 0; i < 1000; ++i) {
    // The body (the head's parent) stands somewhere, turned about world up.
    const float body_yaw = rng.Uniform(-kPi, kPi);
    LookAtYawPitchInput in;
    in.parent_world = BodyTransform(
        {rng.Uniform(-10.0f, 10.0f), rng.Uniform(0.0f, 2.0f), rng.Uniform(-10.0f, 10.0f)},
        body_yaw);
    in.head_position = glm::vec3(in.parent_world * glm::vec4(0.0f, 0.1f, 0.02f, 1.0f));
    const float yaw = rng.Uniform(limits.yaw_min, limits.yaw_max);
    const float pitch = rng.Uniform(-limits.pitch_down, limits.pitch_up);
    const glm::quat body = glm::angleAxis(body_yaw, glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::vec3 dir = body * Direction(yaw, pitch);
    in.target = in.head_position + rng.Uniform(0.2f, 5.0f) * dir;

    const LookAtSolution s = SolveLookAtYawPitch(in);
    ASSERT_TRUE(s.reachable);
    ASSERT_FALSE(s.degenerate);
    worst_angle = std::max({worst_angle, std::abs(s.yaw - yaw), std::abs(s.pitch - pitch)});

    LookAtOrientationInput oin;
    oin.head_position = in.head_position;
    oin.target = in.target;
    const glm::quat world = body * s.rotation;
    worst_matrix =
        std::max(worst_matrix, AngleBetween(world, SolveLookAtOrientation(oin).rotation));
    worst_glm = std::max(worst_glm,
                         AngleBetween(world, glm::quatLookAt(-dir, glm::vec3(0.0f, 1.0f, 0.0f))));
  }
  EXPECT_LT(worst_angle, 0.01f * kDeg);
  EXPECT_LT(worst_matrix, 0.01f * kDeg);
  EXPECT_LT(worst_glm, 0.01f * kDeg);
}

TEST(LookAtYawPitch, SignConventionsArePositiveTowardsSideAndUp) {
  LookAtYawPitchInput in;
  in.target = {1.0f, 0.0f, 1.0f};  // +X: the glTF character's left.
  EXPECT_NEAR(SolveLookAtYawPitch(in).yaw, 45.0f * kDeg, 1e-6f);
  in.target = {0.0f, 0.5f, 1.0f};
  const LookAtSolution up = SolveLookAtYawPitch(in);
  EXPECT_GT(up.pitch, 0.0f);
  EXPECT_GT((up.rotation * glm::vec3(0.0f, 0.0f, 1.0f)).y, 0.0f);
}

TEST(LookAtYawPitch, OutOfRangeTargetsClampExactlyAtTheLimits) {
  Random rng = Random::Make(11, 2);
  const LookAtLimits limits;
  for (int i = 0; i < 1000; ++i) {
    LookAtYawPitchInput in;
    // Yaw beyond a limit (either side, up to behind), pitch anywhere inside.
    const float side = rng.Uniform() < 0.5f ? -1.0f : 1.0f;
    const float yaw = side * rng.Uniform(61.0f * kDeg, 179.0f * kDeg);
    const float pitch = rng.Uniform(-limits.pitch_down, limits.pitch_up);
    in.target = rng.Uniform(0.2f, 5.0f) * Direction(yaw, pitch);
    const LookAtSolution s = SolveLookAtYawPitch(in);
    ASSERT_FALSE(s.reachable);
    ASSERT_EQ(s.yaw, side > 0.0f ? limits.yaw_max : limits.yaw_min);
    ASSERT_NEAR(s.pitch, pitch, 1e-5f);
    ASSERT_NEAR(s.unclamped_yaw, yaw, 1e-5f);
    ASSERT_LT(AngleBetween(s.rotation * glm::vec3(0.0f, 0.0f, 1.0f), Direction(s.yaw, s.pitch)),
              0.01f * kDeg);
  }
  for (int i = 0; i < 1000; ++i) {
    LookAtYawPitchInput in;
    const bool up = rng.Uniform() < 0.5f;
    const float pitch =
        up ? rng.Uniform(36.0f * kDeg, 89.0f * kDeg) : -rng.Uniform(46.0f * kDeg, 89.0f * kDeg);
    const float yaw = rng.Uniform(limits.yaw_min, limits.yaw_max);
    in.target = rng.Uniform(0.2f, 5.0f) * Direction(yaw, pitch);
    const LookAtSolution s = SolveLookAtYawPitch(in);
    ASSERT_FALSE(s.reachable);
    ASSERT_EQ(s.pitch, up ? limits.pitch_up : -limits.pitch_down);
    ASSERT_NEAR(s.yaw, yaw, 1e-4f);
  }
}

TEST(LookAtYawPitch, DegenerateTargetsGiveFiniteResults) {
  const auto finite = [](const LookAtSolution& s) {
    return std::isfinite(s.yaw) && std::isfinite(s.pitch) && std::isfinite(s.rotation.w) &&
           std::isfinite(s.rotation.x) && std::isfinite(s.rotation.y) &&
           std::isfinite(s.rotation.z);
  };
  const LookAtLimits limits;
  LookAtYawPitchInput in;
  in.head_position = {0.0f, 1.6f, 0.0f};
  in.fallback_yaw = 0.3f;

  in.target = {0.0f, 5.0f, 0.0f};  // Straight up.
  LookAtSolution s = SolveLookAtYawPitch(in);
  EXPECT_TRUE(finite(s));
  EXPECT_TRUE(s.vertical);
  EXPECT_FALSE(s.degenerate);
  EXPECT_FALSE(s.reachable);
  EXPECT_EQ(s.yaw, 0.3f);
  EXPECT_EQ(s.pitch, limits.pitch_up);

  in.target = {-0.0f, -5.0f, -0.0f};  // Straight down, with signed zeros (atan2 would say pi).
  s = SolveLookAtYawPitch(in);
  EXPECT_TRUE(finite(s));
  EXPECT_TRUE(s.vertical);
  EXPECT_EQ(s.yaw, 0.3f);
  EXPECT_EQ(s.pitch, -limits.pitch_down);

  in.target = in.head_position;  // At the pivot.
  s = SolveLookAtYawPitch(in);
  EXPECT_TRUE(finite(s));
  EXPECT_TRUE(s.degenerate);
  EXPECT_FALSE(s.reachable);
  EXPECT_EQ(s.pitch, 0.0f);

  in.target = {0.0f, 1.6f, 1.0f};
  in.parent_world = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 1.0f));  // Singular.
  s = SolveLookAtYawPitch(in);
  EXPECT_TRUE(finite(s));
  EXPECT_TRUE(s.degenerate);
  in.parent_world = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));  // Mirroring.
  s = SolveLookAtYawPitch(in);
  EXPECT_TRUE(finite(s));
  EXPECT_TRUE(s.degenerate);
  in.parent_world = glm::mat4(1.0f);
  in.target = {kNan, 0.0f, 0.0f};
  s = SolveLookAtYawPitch(in);
  EXPECT_TRUE(finite(s));
  EXPECT_TRUE(s.degenerate);
}

TEST(LookAtYawPitch, NonUniformParentScaleDoesNotSkewTheAngles) {
  Random rng = Random::Make(11, 3);
  const glm::vec3 scales[] = {{2.0f, 1.0f, 1.0f}, {1.0f, 3.0f, 0.5f}};
  float worst = 0.0f;
  for (int i = 0; i < 500; ++i) {
    const glm::vec3 axis = glm::normalize(
        glm::vec3(rng.Uniform(-1.0f, 1.0f), rng.Uniform(-1.0f, 1.0f), rng.Uniform(-1.0f, 1.0f)) +
        glm::vec3(0.0f, 0.01f, 0.0f));
    const glm::mat4 rigid =
        glm::translate(glm::mat4(1.0f),
                       glm::vec3(rng.Uniform(-3.0f, 3.0f), 1.5f, rng.Uniform(-3.0f, 3.0f))) *
        glm::mat4_cast(glm::angleAxis(rng.Uniform(-kPi, kPi), axis));
    LookAtYawPitchInput in;
    in.parent_world = rigid;
    in.head_position = glm::vec3(rigid * glm::vec4(0.0f, 0.12f, 0.0f, 1.0f));
    in.target = in.head_position + glm::vec3(rng.Uniform(-3.0f, 3.0f), rng.Uniform(-3.0f, 3.0f),
                                             rng.Uniform(-3.0f, 3.0f));
    const LookAtSolution reference = SolveLookAtYawPitch(in);
    ASSERT_FALSE(reference.degenerate);
    for (const glm::vec3& scale : scales) {
      // Scale in the parent's own frame (R S, the bone's own scale) and in the frame above
      // it (S R, a scaled grandparent); only the rotation R may count.
      const glm::mat4 s = glm::scale(glm::mat4(1.0f), scale);
      const glm::mat4 rotation_only = glm::mat4(glm::mat3(rigid));
      for (const glm::mat4& parent :
           {rigid * s, glm::mat4(rigid[0], rigid[1], rigid[2], glm::vec4(0, 0, 0, 1)) * s,
            glm::translate(glm::mat4(1.0f), glm::vec3(rigid[3])) * s * rotation_only}) {
        in.parent_world = parent;
        const LookAtSolution scaled = SolveLookAtYawPitch(in);
        ASSERT_FALSE(scaled.degenerate);
        worst = std::max({worst, std::abs(scaled.unclamped_yaw - reference.unclamped_yaw),
                          std::abs(scaled.unclamped_pitch - reference.unclamped_pitch),
                          std::abs(scaled.yaw - reference.yaw),
                          std::abs(scaled.pitch - reference.pitch)});
        ASSERT_EQ(scaled.reachable, reference.reachable);
      }
    }
  }
  EXPECT_LT(worst, 0.01f * kDeg);
}

TEST(LookAtYawPitch, RigidRotationOfAShearedMatrixIsOrthonormal) {
  glm::mat4 m(1.0f);
  m[1][0] = 0.4f;  // Shear x by y.
  m[2][1] = -0.3f;
  m = glm::mat4_cast(glm::angleAxis(0.7f, glm::normalize(glm::vec3(1, 2, 3)))) * m;
  glm::mat3 r;
  ASSERT_TRUE(RigidRotation(m, r));
  const glm::mat3 should_be_identity = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(should_be_identity[c][k], c == k ? 1.0f : 0.0f, 1e-6f);
  }
  EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-6f);
}

// The fast path: a matrix that is a rotation to float rounding is its own polar factor;
// one with the slightest scale (1 + 1e-5 on an axis) still takes Newton's iteration, whose
// answer is the rotation without that scale.
TEST(LookAtYawPitch, RigidRotationOfARotationIsItselfAndAScaleIsRemoved) {
  const glm::mat4 rotation = glm::mat4_cast(glm::angleAxis(1.1f, glm::normalize(glm::vec3(-2, 1, 4))));
  glm::mat3 r;
  ASSERT_TRUE(IsRotation(glm::mat3(rotation)));
  ASSERT_TRUE(RigidRotation(rotation, r));
  EXPECT_EQ(r, glm::mat3(rotation));
  for (float scale : {1.00001f, 1.5f, 0.01f}) {
    const glm::mat4 scaled = rotation * glm::scale(glm::mat4(1.0f), glm::vec3(scale, 1.0f, 1.0f));
    EXPECT_FALSE(IsRotation(glm::mat3(scaled))) << scale;
    ASSERT_TRUE(RigidRotation(scaled, r)) << scale;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(r[c][k], rotation[c][k], 2e-6f) << scale;
  }
  // A mirror is not a rotation.
  EXPECT_FALSE(IsRotation(glm::mat3(glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)))));
}

// ---------------------------------------------------------------------------------------
// 3. Tracker.

constexpr float kDt = 1.0f / 60.0f;

struct StepStats {
  float max_yaw_step = 0.0f;
  float max_pitch_step = 0.0f;
  float max_abs_yaw = 0.0f;
  int wrong_side_frames = 0;  // Head turned away from a target in front of it.
  int behind_not_neutral_frames = 0;
};

// A target circling the head at `radius` (horizontal circle, or tilted by `tilt`), fed
// through the solver and the tracker; everything measured from the output rotation.
StepStats RunCircle(float speed_deg_s, float seconds, const LookAtTrackerParams& params, float tilt,
                    bool expect_neutral_behind) {
  StepStats stats;
  LookAtTracker tracker;
  const glm::vec3 head(0.0f, 1.6f, 0.0f);
  float prev_yaw = PoseYaw(tracker.Rotation(HeadAxes{}));
  float prev_pitch = PosePitch(tracker.Rotation(HeadAxes{}));
  const int frames = static_cast<int>(seconds / kDt);
  for (int frame = 1; frame <= frames; ++frame) {
    const float angle = speed_deg_s * kDeg * kDt * static_cast<float>(frame);
    const glm::vec3 offset(std::sin(angle), std::sin(tilt) * std::cos(angle * 0.5f),
                           std::cos(angle));
    LookAtYawPitchInput in;
    in.head_position = head;
    in.target = head + glm::normalize(offset);  // 1 m radius.
    in.limits = params.limits;
    in.fallback_yaw = tracker.yaw;
    const LookAtSolution s = SolveLookAtYawPitch(in);
    tracker.Update(s, kDt, params);
    const glm::quat q = tracker.Rotation(HeadAxes{});
    const float yaw = PoseYaw(q);
    const float pitch = PosePitch(q);
    stats.max_yaw_step = std::max(stats.max_yaw_step, std::abs(yaw - prev_yaw));
    stats.max_pitch_step = std::max(stats.max_pitch_step, std::abs(pitch - prev_pitch));
    stats.max_abs_yaw = std::max(stats.max_abs_yaw, std::abs(yaw));
    const float t = s.unclamped_yaw;
    if (static_cast<float>(frame) * kDt > 1.0f && std::abs(t) > 5.0f * kDeg &&
        std::abs(t) < 90.0f * kDeg && yaw * t < 0.0f) {
      ++stats.wrong_side_frames;
    }
    if (expect_neutral_behind && std::abs(t) > 155.0f * kDeg && std::abs(yaw) > 0.5f * kDeg) {
      ++stats.behind_not_neutral_frames;
    }
    prev_yaw = yaw;
    prev_pitch = pitch;
  }
  return stats;
}

TEST(LookAtTracker, CirclingTargetNeverFlipsNorExceedsTheSpeedLimit) {
  const LookAtTrackerParams params;
  const float eps = 1e-5f;
  for (float direction : {1.0f, -1.0f}) {
    for (float tilt : {0.0f, 50.0f * kDeg}) {
      SCOPED_TRACE(testing::Message() << "direction " << direction << " tilt " << tilt);
      const StepStats st = RunCircle(direction * 90.0f, 5.0f * 4.0f, params, tilt, tilt == 0.0f);
      EXPECT_LE(st.max_yaw_step, params.max_yaw_speed * kDt + eps);
      EXPECT_LE(st.max_pitch_step, params.max_pitch_speed * kDt + eps);
      EXPECT_LE(st.max_abs_yaw, params.limits.yaw_max + eps);
      EXPECT_EQ(st.wrong_side_frames, 0);
      EXPECT_EQ(st.behind_not_neutral_frames, 0);
      // A flip would be a 120 deg step. At 90 deg/s the largest steps are the ramp-in of
      // the influence (2.9 deg) and the fade behind the head (2.25 deg): the head never
      // even needs its speed limit, so the limit is not what hides a flip.
      EXPECT_LT(st.max_yaw_step, 0.75f * params.max_yaw_speed * kDt);
    }
  }
}

TEST(LookAtTracker, HoldPolicyKeepsTheSideBehindAndSweepsAtTheLimit) {
  LookAtTrackerParams params;
  params.behind_weight = 1.0f;  // Hold at the limit while the target is behind.
  const float eps = 1e-5f;
  const StepStats st = RunCircle(90.0f, 20.0f, params, 0.0f, false);
  EXPECT_LE(st.max_yaw_step, params.max_yaw_speed * kDt + eps);
  EXPECT_LE(st.max_abs_yaw, params.limits.yaw_max + eps);

  // Behind the head, crossing the back seam: the held side does not change.
  LookAtTracker tracker;
  LookAtYawPitchInput in;
  float yaw_deg = 100.0f;
  for (int frame = 0; frame < 300; ++frame, yaw_deg += 0.5f) {
    in.target = Direction(std::remainder(yaw_deg * kDeg, 2.0f * kPi), 0.0f);
    ASSERT_TRUE(tracker.Update(SolveLookAtYawPitch(in), kDt, params));
    if (yaw_deg > 120.0f && yaw_deg < 265.0f) {
      ASSERT_NEAR(tracker.yaw, params.limits.yaw_max, 1e-6f) << yaw_deg;
    }
  }
}

TEST(LookAtTracker, JumpAcrossMovesAtTheSpeedLimitOnly) {
  const LookAtTrackerParams params;
  LookAtTracker tracker;
  LookAtYawPitchInput in;
  in.target = Direction(50.0f * kDeg, 0.0f);
  for (int i = 0; i < 120; ++i) tracker.Update(SolveLookAtYawPitch(in), kDt, params);
  ASSERT_NEAR(PoseYaw(tracker.Rotation(HeadAxes{})), 50.0f * kDeg, 1e-5f);

  in.target = Direction(-50.0f * kDeg, 0.0f);
  const float step = params.max_yaw_speed * kDt;
  float prev = PoseYaw(tracker.Rotation(HeadAxes{}));
  int moving_frames = 0;
  for (int i = 0; i < 60; ++i) {
    tracker.Update(SolveLookAtYawPitch(in), kDt, params);
    const float yaw = PoseYaw(tracker.Rotation(HeadAxes{}));
    const float d = prev - yaw;
    ASSERT_LE(std::abs(d), step + 1e-5f);
    ASSERT_GE(d, -1e-6f);  // Monotonic, straight across the front.
    if (d > 1e-6f) {
      ++moving_frames;
      // Every frame but the last is a full speed-limit step.
      if (std::abs(yaw + 50.0f * kDeg) > 1e-5f) {
        ASSERT_NEAR(d, step, 1e-5f);
      }
    }
    prev = yaw;
  }
  EXPECT_NEAR(prev, -50.0f * kDeg, 1e-5f);
  EXPECT_EQ(moving_frames, 20);  // 100 deg at 300 deg/s = 1/3 s = 20 frames.
}

TEST(LookAtTracker, FirstTargetIsTurnedToNotSnappedTo) {
  const LookAtTrackerParams params;
  LookAtTracker tracker;
  LookAtYawPitchInput in;
  in.target = Direction(-40.0f * kDeg, 20.0f * kDeg);
  tracker.Update(SolveLookAtYawPitch(in), kDt, params);
  EXPECT_LE(std::abs(tracker.yaw), params.max_yaw_speed * kDt + 1e-6f);
  EXPECT_LE(std::abs(tracker.pitch), params.max_pitch_speed * kDt + 1e-6f);
  for (int i = 0; i < 120; ++i) tracker.Update(SolveLookAtYawPitch(in), kDt, params);
  EXPECT_NEAR(PoseYaw(tracker.Rotation(HeadAxes{})), -40.0f * kDeg, 1e-5f);
  EXPECT_NEAR(PosePitch(tracker.Rotation(HeadAxes{})), 20.0f * kDeg, 1e-5f);
  EXPECT_FLOAT_EQ(tracker.influence, 1.0f);
}

TEST(LookAtTracker, DegenerateTargetHoldsAndVerticalTargetHoldsYaw) {
  const LookAtTrackerParams params;
  LookAtTracker tracker;
  LookAtYawPitchInput in;
  in.target = Direction(30.0f * kDeg, 10.0f * kDeg);
  for (int i = 0; i < 120; ++i) tracker.Update(SolveLookAtYawPitch(in), kDt, params);
  const LookAtTracker before = tracker;

  in.target = in.head_position;
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(tracker.Update(SolveLookAtYawPitch(in), kDt, params));
  EXPECT_EQ(tracker.yaw, before.yaw);
  EXPECT_EQ(tracker.pitch, before.pitch);

  in.target = {0.0f, 2.0f, 0.0f};  // Straight up: pitch goes to its limit, yaw stays.
  in.fallback_yaw = -1.0f;         // Even a wild fallback yaw does not move the head.
  for (int i = 0; i < 120; ++i) ASSERT_TRUE(tracker.Update(SolveLookAtYawPitch(in), kDt, params));
  EXPECT_EQ(tracker.yaw, before.yaw);
  EXPECT_GT(tracker.pitch, before.pitch);
  EXPECT_TRUE(std::isfinite(tracker.pitch));
}

}  // namespace
}  // namespace enliven::animation
