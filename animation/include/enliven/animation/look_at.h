// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The look-at math of the gaze controller: pure functions and one small stateful helper,
// no allocation, no logging, no exceptions.
//
// - SolveLookAtOrientation: a full world-space orientation that points the head's forward
//   axis at a target, keeping its up axis as close to the world up as it can (the classic
//   F / U = F x R / R = U x F construction, what glm::quatLookAt does for -Z forward).
// - SolveLookAtYawPitch: the two-degree-of-freedom form in the head's parent space that a
//   neck can actually do (yaw about up, then pitch about the turned side axis, no roll),
//   with per-axis limits and a `reachable` flag.
// - LookAtTracker: turns per-frame solved targets into head angles that never jump: a
//   speed limit on both axes, an influence that fades as the target goes behind the head,
//   and a held side, so that a target crossing behind the head never flips the head from
//   one limit to the other (pixiv/three-vrm#1173, malaybaku/VMagicMirror#136).
//
// Conventions (all angles in radians):
// - Head axes: forward +Z and up +Y by default (glTF, VRM); side = up x forward, which is +X
//   and therefore the *character's left* for a glTF character facing +Z.
// - Yaw > 0 turns forward towards `side` (the character's left at the defaults); it is
//   atan2(x_side, z_forward), in (-pi, pi].
// - Pitch > 0 looks UP (towards `up`); it is atan2(y_up, sqrt(x^2 + z^2)), in [-pi/2, pi/2].
//   As a rotation about the side axis it is a rotation by -pitch (a positive rotation about
//   +X tips +Z down), which is the sign of BreathingOutput::chest_pitch_rad as well.

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace enliven::animation {

inline constexpr float kLookAtDegToRad = 0.0174532925199433f;

/// The head's facing convention. Both vectors are unit and perpendicular (Validate()); the
/// third axis is side = up x forward, so (side, up, forward) is a right-handed basis and
/// every convention, left- or right-facing, is a choice of forward and up.
struct HeadAxes {
  glm::vec3 forward{0.0f, 0.0f, 1.0f};  ///< Looking direction. Default +Z (glTF).
  glm::vec3 up{0.0f, 1.0f, 0.0f};       ///< Top of the head. Default +Y (glTF).

  glm::vec3 Side() const { return glm::cross(up, forward); }  ///< +X (the character's left).
  /// False unless both are finite, unit (1e-3) and perpendicular (|dot| < 1e-3).
  bool Validate() const;
};

// ---------------------------------------------------------------------------------------
// 1. Orientation-matrix construction (world space).

struct LookAtOrientationInput {
  glm::vec3 head_position{0.0f};         ///< Look-at pivot, world space, metres.
  glm::vec3 target{0.0f, 0.0f, 1.0f};    ///< Point to look at, world space, metres.
  glm::vec3 world_up{0.0f, 1.0f, 0.0f};  ///< Unit. Default +Y.
  HeadAxes axes;                         ///< Forward/up of the head in the head bone's own space.
  /// The head's current world rotation. Returned as is when the target is degenerate, and
  /// the source of the fallback up when the target is straight above or below.
  glm::quat current_rotation{1.0f, 0.0f, 0.0f, 0.0f};
  /// Targets closer than this to the pivot have no direction. [Limit: > 0] Default 0.1 mm.
  float min_distance = 1e-4f;
};

struct LookAtOrientation {
  /// World rotation of the head: maps axes.forward to `forward`, axes.up to `up` and
  /// axes.Side() to `side`. `current_rotation` when degenerate.
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  /// The constructed world basis: columns side R, up U, forward F (unit, right-handed).
  glm::mat3 basis{1.0f};
  glm::vec3 forward{0.0f, 0.0f, 1.0f};  ///< F = normalize(target - head), world space.
  glm::vec3 up{0.0f, 1.0f, 0.0f};       ///< U = F x R, world space.
  glm::vec3 side{1.0f, 0.0f, 0.0f};     ///< R = normalize(U_guess x F), world space.
  /// F was (within ~0.06 deg of) parallel to world_up, so U_guess was the fallback: the
  /// head's current forward, negated when looking up (the top of the head tips back,
  /// away from where it was looking, so the solution is continuous with approaching the
  /// pole from that direction); then the current up; then world +Z, then world +X.
  bool used_fallback_up = false;
  /// The target is within min_distance of the pivot, or an input is not finite: the
  /// rotation is current_rotation and the basis is its (side, up, forward).
  bool degenerate = false;
};

LookAtOrientation SolveLookAtOrientation(const LookAtOrientationInput& input);

// ---------------------------------------------------------------------------------------
// 2. Yaw/pitch in the head's parent space.

/// Per-axis head limits, radians. Defaults: yaw +-60 deg (inside Source's +-90 and Second
/// Life's 72, as a comfortable share of the neck's ~+-80 deg rotation, Ferrario 2002);
/// pitch 35 deg up / 45 deg down (the product's head range; HUMAN_DATA 3: the eyes' own
/// comfortable range is +20 / -25 deg and the neck flexes further down than up).
struct LookAtLimits {
  float yaw_min = -60.0f * kLookAtDegToRad;    ///< [Limit: -pi..0]
  float yaw_max = 60.0f * kLookAtDegToRad;     ///< [Limit: 0..pi]
  float pitch_up = 35.0f * kLookAtDegToRad;    ///< Highest pitch, >= 0. [Limit: 0..pi/2]
  float pitch_down = 45.0f * kLookAtDegToRad;  ///< Lowest pitch is -pitch_down. [Limit: 0..pi/2]

  bool Validate() const;
};

struct LookAtYawPitchInput {
  /// World transform of the head's parent bone (e.g. the neck). May hold non-uniform
  /// scale and shear: only its rotation is used, the orthogonal factor of its polar
  /// decomposition, so a parent scaled (2, 1, 1) gives the angles of the unscaled one.
  /// Its determinant must be > 0 (a mirroring parent is reported as degenerate).
  glm::mat4 parent_world{1.0f};
  glm::vec3 head_position{0.0f};       ///< Look-at pivot, world space, metres.
  glm::vec3 target{0.0f, 0.0f, 1.0f};  ///< World space, metres.
  /// The head's neutral forward/up *in parent space* (its rest rotation applied to its
  /// bone-space axes). Yaw and pitch are measured from these.
  HeadAxes axes;
  LookAtLimits limits;
  /// Yaw used when the target is straight above or below the pivot, where yaw has no
  /// meaning (e.g. the previous frame's yaw). Clamped to the limits like any yaw.
  float fallback_yaw = 0.0f;
  float min_distance = 1e-4f;  ///< As in LookAtOrientationInput. [Limit: > 0]
};

struct LookAtSolution {
  float yaw = 0.0f;              ///< Clamped to [yaw_min, yaw_max], exactly the limit when clamped.
  float pitch = 0.0f;            ///< > 0 up. Clamped to [-pitch_down, pitch_up].
  float unclamped_yaw = 0.0f;    ///< (-pi, pi]; the input of LookAtTracker::Update.
  float unclamped_pitch = 0.0f;  ///< [-pi/2, pi/2].
  /// Parent-space rotation of the head away from its neutral axes: YawPitchRotation(yaw,
  /// pitch, axes). The head's local rotation is rotation * rest_rotation.
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  bool reachable = false;  ///< Neither angle was clamped and the target is not degenerate.
  bool vertical = false;   ///< Straight above/below the pivot: yaw is fallback_yaw.
  /// No direction (target within min_distance of the pivot, non-finite input, singular
  /// or mirroring parent): angles are 0 (yaw fallback_yaw), rotation from those.
  bool degenerate = false;
};

LookAtSolution SolveLookAtYawPitch(const LookAtYawPitchInput& input);

/// Yaw about axes.up, then pitch about the turned side axis (intrinsic, no roll):
/// angleAxis(yaw, up) * angleAxis(-pitch, side).
glm::quat YawPitchRotation(float yaw, float pitch, const HeadAxes& axes);

/// The rotation part of an affine transform with any positive-determinant linear part:
/// the orthogonal factor Q of the polar decomposition M = Q P (P symmetric positive
/// definite), which is the rotation closest to M. For M = R S or S R with S a positive
/// scale, Q = R exactly. Returns false (and identity) if M is singular or mirroring.
/// A matrix that is already a rotation to float rounding is returned as it is.
bool RigidRotation(const glm::mat4& m, glm::mat3& rotation);

/// r's columns are unit and perpendicular to 1e-6 and right-handed: a rotation, to the
/// rounding of float arithmetic on one (its inverse is its transpose).
inline bool IsRotation(const glm::mat3& r) {
  constexpr float kTolerance = 1e-6f;
  auto near = [](float x, float v) { return std::fabs(x - v) <= kTolerance; };
  return near(glm::dot(r[0], r[0]), 1.0f) && near(glm::dot(r[1], r[1]), 1.0f) &&
         near(glm::dot(r[2], r[2]), 1.0f) && near(glm::dot(r[0], r[1]), 0.0f) &&
         near(glm::dot(r[0], r[2]), 0.0f) && near(glm::dot(r[1], r[2]), 0.0f) &&
         glm::dot(glm::cross(r[0], r[1]), r[2]) > 0.0f;
}

// ---------------------------------------------------------------------------------------
// 3. Following a moving target without flips.

struct LookAtTrackerParams {
  LookAtLimits limits;
  /// Speed caps, rad/s. Source caps the head at 30 deg yaw and 10 deg pitch per think
  /// (ai_baseactor.cpp:1014-1016); at a 0.1 s NPC think interval (assumed, not checked
  /// against the SDK) that is 300 and 100 deg/s: a 120 deg sweep from limit to limit takes
  /// 0.4 s, the full 80 deg pitch range 0.8 s. [Limit: > 0]
  float max_yaw_speed = 300.0f * kLookAtDegToRad;
  float max_pitch_speed = 100.0f * kLookAtDegToRad;
  /// Influence stays 1 until the target is `fade_margin` past a limit (on either axis)
  /// and falls with a smoothstep to `behind_weight` over the next `fade_range`. At the
  /// defaults the head holds its 60 deg limit while the target is at 60..90 deg yaw, comes
  /// back to neutral by 150 deg and stays there while the target is behind. Source fades
  /// over 135..180 deg for its +-90 deg head (ai_baseactor.cpp:751-830); here the fade ends
  /// 30 deg short of 180 so that the back seam lies in a band where the head is neutral.
  float fade_margin = 30.0f * kLookAtDegToRad;  ///< [Limit: >= 0]
  float fade_range = 60.0f * kLookAtDegToRad;   ///< [Limit: > 0]
  /// Influence once fully faded. 0: the head returns to neutral for a target behind it
  /// (Source). 1: it holds at the limit on the side where the target went behind (Unity
  /// MultiAim). [Limit: 0..1]
  float behind_weight = 0.0f;
  /// Seconds for the influence to go from 0 to 1 (it moves at 1 / influence_time per
  /// second; 0 = it follows the target's weight at once). [Limit: >= 0]
  float influence_time = 0.25f;

  bool Validate() const;
};

/// Per-character (per-head) state; plain data. Default-constructed = head neutral with no
/// influence, so the first target is turned to at the speed limit, never snapped to.
struct LookAtTracker {
  /// Output head angles in the parent space of LookAtSolution, influence already applied:
  /// use them directly (YawPitchRotation), do not weight them again.
  float yaw = 0.0f;
  float pitch = 0.0f;
  /// Smoothed weight of the target in [0, 1], for layers that blend other motion in.
  float influence = 0.0f;
  /// Side of the head (+1 towards yaw_max, -1 towards yaw_min, 0 none yet) where the target
  /// last was while in front of the head; held while the target is behind.
  int8_t side = 0;

  /// Advances by `dt` seconds towards `target` (a SolveLookAtYawPitch result; its
  /// unclamped angles are used). Per frame |d yaw| <= max_yaw_speed * dt and |d pitch| <=
  /// max_pitch_speed * dt, always. Policy:
  /// - In front (|yaw| <= 90 deg) the goal is the target clamped to the limits and the side
  ///   follows the target. Behind (|yaw| > 90 deg), the target's |yaw| is put on the held
  ///   side and clamped (so: the limit on that side, for limits under 90 deg). A target
  ///   passing behind the head (yaw through +-180) therefore never switches sides, which
  ///   is the flip of three-vrm#1173 / VMagicMirror#136. The side is released (it follows
  ///   the target) wherever the target's weight is ~0, since the head is neutral anyway;
  ///   when it switches at full weight (behind_weight > 0, target back in front on the
  ///   other side) the head sweeps across at the speed limit, never in one frame.
  /// - Goal angles are multiplied by the influence (see fade_margin), so the head comes
  ///   back to neutral instead of straining to turn backwards.
  /// - A degenerate target holds everything; a vertical one holds the yaw.
  /// Returns false and changes nothing if params are invalid or dt is negative/not finite.
  bool Update(const LookAtSolution& target, float dt, const LookAtTrackerParams& params);

  /// The output angles as a parent-space rotation (YawPitchRotation).
  glm::quat Rotation(const HeadAxes& axes) const { return YawPitchRotation(yaw, pitch, axes); }
};

}  // namespace enliven::animation
