// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/gaze_stage.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "enliven/runtime/pose_buffers.h"
#include "enliven/runtime/rig_entry.h"
#include "enliven/runtime/pose_math.h"

namespace enliven::runtime {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kHalfPi = 0.5f * kPi;

bool Positive(float x) { return std::isfinite(x) && x > 0.0f; }
bool Unit(float x) { return std::isfinite(x) && x >= 0.0f && x <= 1.0f; }

template <typename T>
std::span<T> Slice(std::vector<T, HookAllocator<T>>& v, uint32_t first, uint32_t count) {
  return std::span<T>(v.data() + first, count);
}

template <typename V>
void Remove(V& v, uint32_t i) {
  if (i + 1 != v.size()) v[i] = std::move(v.back());
  v.pop_back();
}

// tan(x) for 0 <= x <= 0.35 rad (half a vergence angle): series to x^9, error < 1e-7.
float TanSmall(float x) {
  const float x2 = x * x;
  return x * (1.0f + x2 * (1.0f / 3.0f + x2 * (2.0f / 15.0f + x2 * (17.0f / 315.0f +
                                                                     x2 * (62.0f / 2835.0f)))));
}

// The character's facing carried into P: forward, up and side (= up x forward).
struct Axes {
  glm::vec3 forward, up, side;
};

Axes AxesInP(const GazeBinding& g, const animation::HeadAxes& facing) {
  const glm::quat to_p = glm::conjugate(g.parent_rotation);
  Axes a;
  a.forward = to_p * facing.forward;
  a.up = to_p * facing.up;
  a.side = glm::cross(a.up, a.forward);
  return a;
}

// World transform of P this frame.
glm::mat4 ChainParentWorldOf(const GazeInput& in, const GazeBinding& g, const PoseBuffers& pose) {
  // The engine's world matrix of the parent bone carries the rig's scale; P does not.
  if (in.world_is_chain_parent)
    return in.world * glm::mat4(glm::vec4(1.0f / g.parent_scale.x, 0.0f, 0.0f, 0.0f),
                                glm::vec4(0.0f, 1.0f / g.parent_scale.y, 0.0f, 0.0f),
                                glm::vec4(0.0f, 0.0f, 1.0f / g.parent_scale.z, 0.0f),
                                glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  glm::mat4 pw = in.world * g.parent_model;
  // The parent's own offset (breathing and noise on the chest) turns the chain with it.
  if (g.parent_driven) pw = pw * glm::mat4_cast(pose.offsets[g.parent_slot].rotation);
  return pw;
}

}  // namespace

void GazeSettings::Derive() {
  const animation::LookAtLimits& c = gaze.chain_limits;
  reach.yaw_min = std::max(c.yaw_min - gaze.eye_yaw_limit, -kPi);
  reach.yaw_max = std::min(c.yaw_max + gaze.eye_yaw_limit, kPi);
  reach.pitch_up = std::min(c.pitch_up + gaze.eye_pitch_up_limit, kHalfPi);
  reach.pitch_down = std::min(c.pitch_down + gaze.eye_pitch_down_limit, kHalfPi);
  tracker.limits = reach;
  // The tracker only decides where the gaze should go (the held side and the fade for a
  // target behind the head, look_at.h); the eye-head job limits every joint's speed, so
  // the tracker's own caps are out of the way and its influence follows at once (a new
  // target is reached with a saccade, not a slow blend).
  tracker.max_yaw_speed = 100.0f;
  tracker.max_pitch_speed = 100.0f;
  tracker.influence_time = 0.0f;
  tracker.behind_weight = 0.0f;
  // Full weight to 15 deg past the reach, none 45 deg further: at the defaults (reach
  // +-95 deg) the gaze holds its limit up to 110 deg and lets go by 155 deg.
  tracker.fade_margin = 15.0f * kDeg;
  tracker.fade_range = 45.0f * kDeg;
}

bool GazeSettings::Validate() const {
  return gaze.Validate() && reach.Validate() && tracker.Validate() && Positive(vergence_speed) &&
         Positive(idle_fixation) && Positive(near_point) && Positive(eye_range_max) &&
         eye_range_max <= kHalfPi && Unit(lid_follow_down) && Unit(lid_follow_up) &&
         Positive(shift_blink_threshold) && Unit(shift_blink_probability) &&
         Unit(tracking_noise_scale) && Positive(morph_yaw_range) && Positive(morph_up_range) &&
         Positive(morph_down_range) && Positive(on_target_tolerance);
}

GazeStage::GazeStage(const Hooks* h)
    : input_(HookAllocator<GazeInput>(h)),
      saccade_drives_(HookAllocator<animation::SaccadeDrives>(h)),
      saccade_(HookAllocator<animation::SaccadeState>(h)),
      saccade_out_(HookAllocator<animation::SaccadeOutput>(h)),
      tracker_(HookAllocator<animation::LookAtTracker>(h)),
      solution_(HookAllocator<animation::LookAtSolution>(h)),
      gaze_drives_(HookAllocator<animation::GazeDrives>(h)),
      gaze_(HookAllocator<animation::GazeState>(h)),
      gaze_out_(HookAllocator<animation::GazeOutput>(h)),
      rng_(HookAllocator<animation::Random>(h)),
      vergence_(HookAllocator<float>(h)),
      blink_armed_(HookAllocator<uint8_t>(h)),
      bout_left_(HookAllocator<float>(h)),
      frame_(HookAllocator<GazeFrame>(h)) {
  settings_.Derive();
}

void GazeStage::Reserve(uint32_t n) {
  input_.reserve(n);
  saccade_drives_.reserve(n);
  saccade_.reserve(n);
  saccade_out_.reserve(n);
  tracker_.reserve(n);
  solution_.reserve(n);
  gaze_drives_.reserve(n);
  gaze_.reserve(n);
  gaze_out_.reserve(n);
  rng_.reserve(n);
  vergence_.reserve(n);
  blink_armed_.reserve(n);
  bout_left_.reserve(n);
  frame_.reserve(n);
}

void GazeStage::Push(uint64_t seed) {
  input_.push_back(GazeInput{});
  saccade_drives_.push_back(animation::SaccadeDrives{});
  saccade_.push_back(animation::MakeSaccadeState(seed, settings_.saccades));
  saccade_out_.push_back(animation::SaccadeOutput{});
  tracker_.push_back(animation::LookAtTracker{});
  solution_.push_back(animation::LookAtSolution{});
  gaze_drives_.push_back(animation::GazeDrives{});
  gaze_.push_back(animation::GazeState{});
  gaze_out_.push_back(animation::GazeOutput{});
  // Stream 0x6A2E: the gaze stage's own draws (saccades are 0x5ACC, blinks 0xB1).
  rng_.push_back(animation::Random::Make(seed, 0x6A2E));
  vergence_.push_back(0.0f);
  blink_armed_.push_back(1);
  bout_left_.push_back(-1.0f);
  frame_.push_back(GazeFrame{});
}

void GazeStage::SwapRemove(uint32_t i) {
  Remove(input_, i);
  Remove(saccade_drives_, i);
  Remove(saccade_, i);
  Remove(saccade_out_, i);
  Remove(tracker_, i);
  Remove(solution_, i);
  Remove(gaze_drives_, i);
  Remove(gaze_, i);
  Remove(gaze_out_, i);
  Remove(rng_, i);
  Remove(vergence_, i);
  Remove(blink_armed_, i);
  Remove(bout_left_, i);
  Remove(frame_, i);
}

void GazeStage::Run(uint32_t first, uint32_t count, float dt, std::span<PoseBuffers> poses,
                    std::span<const animation::IdleNoiseOutput> noise,
                    std::span<uint8_t> blink_requests, std::span<const uint8_t> lods) {
  const GazeSettings& s = settings_;
  const float step = std::min(dt, animation::kGazeMaxStep);
  // 0. Conversation: mutual-gaze and aversion bouts while talking to the target. The
  //    leftover of a bout carries into the next, so bouts do not depend on the frame rate.
  for (uint32_t i = first; i < first + count; ++i) {
    const GazeInput& in = input_[i];
    GazeFrame& f = frame_[i];
    float& left = bout_left_[i];
    if (!in.has_target || in.conversation == 0) {
      left = -1.0f;
      f.averting = 0;
      continue;
    }
    const bool speaking = in.conversation == 2;
    auto draw = [&](bool averting) {
      const float mean = averting ? (speaking ? s.speaking_aversion_s : s.listening_aversion_s)
                                  : (speaking ? s.speaking_mutual_s : s.listening_mutual_s);
      return rng_[i].LogNormalMeanCv(mean, s.bout_cv);
    };
    if (left < 0.0f) {  // a conversation starts with the partner
      f.averting = 0;
      left = draw(false);
    }
    left -= step;
    while (left <= 0.0f) {
      f.averting ^= 1;
      left += std::max(draw(f.averting != 0), 0.05f);
    }
  }
  // 1. Wander: no saccade starts while the character attends to a target.
  for (uint32_t i = first; i < first + count; ++i)
    saccade_drives_[i].suppress = input_[i].has_target && !frame_[i].averting ? 1.0f : 0.0f;
  animation::SaccadeJob{dt, &s.saccades, Slice(saccade_drives_, first, count),
                        Slice(saccade_, first, count), Slice(saccade_out_, first, count)}
      .Run();

  // 2. Where the gaze should go: the target (solved in P, faded behind the head, its side
  //    held) overrides the wander by the tracker's influence.
  for (uint32_t i = first; i < first + count; ++i) {
    const GazeInput& in = input_[i];
    const GazeBinding& g = poses[i].rig->gaze;
    animation::LookAtTracker& tr = tracker_[i];
    if (in.has_target && !frame_[i].averting) {
      animation::LookAtYawPitchInput q;
      q.parent_world = ChainParentWorldOf(in, g, poses[i]);
      q.head_position = glm::vec3(q.parent_world * glm::vec4(g.eye_mid, 1.0f));
      q.target = in.target;
      const Axes a = AxesInP(g, in.facing);
      q.axes.forward = a.forward;
      q.axes.up = a.up;
      q.limits = s.reach;
      q.fallback_yaw = tr.yaw;
      solution_[i] = animation::SolveLookAtYawPitch(q);
      tr.Update(solution_[i], dt, s.tracker);
    } else {
      // Looking away, or nothing to look at: the wander has the gaze. (An aversion keeps
      // the last solve, so "within limits" still describes the target.)
      tr = animation::LookAtTracker{};
      if (!in.has_target) solution_[i] = animation::LookAtSolution{};
    }
    const animation::SaccadeOutput& w = saccade_out_[i];
    animation::GazeDrives& d = gaze_drives_[i];
    d.desired_yaw = tr.yaw + (1.0f - tr.influence) * w.yaw_rad;
    d.desired_pitch = tr.pitch + (1.0f - tr.influence) * (w.pitch_rad + in.wander_pitch_offset);
    d.has_target = in.has_target && tr.influence > 0.0f ? 1 : 0;
  }

  // 3. Eyes, head and neck share the shift, each within its speed limit.
  animation::GazeJob{dt, &s.gaze, Slice(gaze_drives_, first, count), Slice(gaze_, first, count),
                     Slice(gaze_out_, first, count)}
      .Run();

  // 4. The pose: neck and head from the job (with their scaled idle noise), each eye aimed
  //    from where it now is at the fixation point, blinks for large shifts.
  for (uint32_t i = first; i < first + count; ++i) {
    const GazeInput& in = input_[i];
    PoseBuffers& pose = poses[i];
    const GazeBinding& g = pose.rig->gaze;
    const animation::GazeOutput& o = gaze_out_[i];
    const animation::LookAtTracker& tr = tracker_[i];
    const animation::IdleNoiseOutput& n = noise[i];
    GazeFrame& f = frame_[i];
    const auto lod = static_cast<Lod>(lods[i]);
    // Off screen only the state moves on: the shift blinks below (they are part of the
    // blink rhythm); the eyes, head and neck are aimed again when the pose is next written.
    if (lod == Lod::kOffScreen) {
      f.tracking = tr.influence;
      f.reachable = in.has_target && solution_[i].reachable ? 1 : 0;
      TriggerShiftBlink(i, blink_requests[i]);
      continue;
    }
    const Axes a = AxesInP(g, in.facing);

    const float k = 1.0f - (1.0f - s.tracking_noise_scale) * tr.influence;
    const glm::quat neck_noise =
        SmallRotation(k * n.neck_rad[0], k * n.neck_rad[1], k * n.neck_rad[2]);
    const glm::quat head_noise =
        SmallRotation(k * n.head_rad[0], k * n.head_rad[1], k * n.head_rad[2]);
    // Noise is in each bone's own frame; the chain's rotations are in P.
    const bool plain = g.frames_identity != 0;
    auto to_p = [&](GazeJoint j, const glm::quat& q) {
      return plain ? q : g.frame[j] * q * glm::conjugate(g.frame[j]);
    };
    auto to_bone = [&](GazeJoint j, const glm::quat& q) {
      return plain ? q : InFrame(g.frame[j], q);
    };
    const glm::quat qn = YawPitchRotationFast(o.neck_yaw, o.neck_pitch, a.up, a.side) *
                         to_p(kGazeNeck, neck_noise);
    const glm::quat qh = YawPitchRotationFast(o.head_yaw, o.head_pitch, a.up, a.side) *
                         to_p(kGazeHead, head_noise);
    // Without a neck bone the head takes the neck's turn too (about its own pivot).
    const glm::quat identity(1.0f, 0.0f, 0.0f, 0.0f);
    const glm::quat neck_applied = g.bound[kGazeNeck] ? qn : identity;
    const glm::quat head_total = g.bound[kGazeHead] ? qn * qh : neck_applied;
    pose.offsets[g.slot[kGazeNeck]].rotation = to_bone(kGazeNeck, qn);
    pose.offsets[g.slot[kGazeHead]].rotation =
        to_bone(kGazeHead, g.bound[kGazeNeck] ? qh : qn * qh);

    // Vergence: the angle between the eyes moves towards the fixation distance's at the
    // vergence speed; the fixation point lies along the job's gaze at that distance.
    const bool tracking = gaze_drives_[i].has_target != 0;
    glm::vec3 target_p(0.0f);
    float goal_distance = s.idle_fixation;
    // Without vergence (a distant character) the eyes converge at the idle distance and
    // the time on target is not measured: no inverse of the chain's frame.
    const bool vergence_on = lod == Lod::kFull;
    if (tracking && vergence_on) {
      target_p = glm::vec3(glm::inverse(ChainParentWorldOf(in, g, pose)) * glm::vec4(in.target, 1.0f));
      goal_distance = std::max(glm::length(target_p - g.eye_mid), s.near_point);
    }
    const float half_ipd = 0.5f * g.ipd;
    const float goal_vergence = 2.0f * animation::Atan2Fast(half_ipd, goal_distance);
    float& vergence = vergence_[i];
    vergence += std::clamp(goal_vergence - vergence, -s.vergence_speed * step,
                           s.vergence_speed * step);
    const float fixation =
        vergence > 1e-6f ? half_ipd / TanSmall(0.5f * vergence) : goal_distance;
    const glm::vec3 gaze_p =
        YawPitchDirection(o.gaze_yaw, o.gaze_pitch, a.forward, a.up, a.side);
    const glm::vec3 fixation_point = g.eye_mid + fixation * gaze_p;

    const glm::vec3 head_pivot = g.neck_pivot + neck_applied * (g.head_pivot - g.neck_pivot);
    const glm::quat to_head = glm::conjugate(head_total);
    glm::vec3 looked(0.0f);
    glm::vec3 eye_mid(0.0f);
    const int eye_mode = in.eye_output == EyeOutput::kAuto
                             ? (g.has_eye_bones ? 1 : 2)
                             : static_cast<int>(in.eye_output);
    f.eye_bones = (eye_mode & 1) ? 1 : 0;
    f.eye_morphs = (eye_mode & 2) ? 1 : 0;
    const float max_eye_step = (s.gaze.eye_max_speed + s.vergence_speed) * step;
    for (int e = 0; e < 2; ++e) {
      const glm::vec3 eye = head_pivot + head_total * (g.eye[e] - g.head_pivot);
      eye_mid += 0.5f * eye;
      const glm::vec3 v = to_head * (fixation_point - eye);
      const float x = glm::dot(v, a.side), y = glm::dot(v, a.up), z = glm::dot(v, a.forward);
      float yaw = std::clamp(animation::Atan2Fast(x, z), -s.eye_range_max, s.eye_range_max);
      float pitch = std::clamp(animation::Atan2Fast(y, std::sqrt(x * x + z * z)),
                               -s.eye_range_max, s.eye_range_max);
      // Each eye within the conjugate speed plus vergence: its own aim also moves with the
      // parallax of a near target while the head turns, which the job does not see.
      const float dy = yaw - f.eye_yaw[e], dp = pitch - f.eye_pitch[e];
      const float moved = std::sqrt(dy * dy + dp * dp);
      if (moved > max_eye_step) {
        const float keep = max_eye_step / moved;
        yaw = f.eye_yaw[e] + keep * dy;
        pitch = f.eye_pitch[e] + keep * dp;
      }
      f.eye_yaw[e] = yaw;
      f.eye_pitch[e] = pitch;
      const glm::quat eye_rot = YawPitchRotationFast(yaw, pitch, a.up, a.side);
      looked += head_total * (eye_rot * a.forward);
      const GazeJoint joint = e == 0 ? kGazeLeftEye : kGazeRightEye;
      pose.offsets[g.slot[joint]].rotation = f.eye_bones ? to_bone(joint, eye_rot) : identity;
      f.lid_down[e] =
          s.lid_follow_down * std::clamp(-pitch / s.gaze.eye_pitch_down_limit, 0.0f, 1.0f);
      f.lid_up[e] = s.lid_follow_up * std::clamp(pitch / s.gaze.eye_pitch_up_limit, 0.0f, 1.0f);
    }
    f.direction_p = glm::normalize(looked);
    f.eye_mid_p = eye_mid;
    f.tracking = tr.influence;
    f.reachable = in.has_target && solution_[i].reachable ? 1 : 0;
    const bool on_target =
        tracking && vergence_on &&
        glm::dot(f.direction_p, glm::normalize(target_p - eye_mid)) >= std::cos(s.on_target_tolerance);
    f.time_on_target = on_target ? f.time_on_target + dt : 0.0f;
    TriggerShiftBlink(i, blink_requests[i]);
  }
}

void GazeStage::TriggerShiftBlink(uint32_t i, uint8_t& blink_request) {
  // A large shift (the job's gaze this far from where it is asked to go) blinks most of
  // the time; re-armed once the gaze has nearly arrived.
  const GazeSettings& s = settings_;
  const animation::GazeOutput& o = gaze_out_[i];
  const float lag_yaw = gaze_drives_[i].desired_yaw - o.gaze_yaw;
  const float lag_pitch = gaze_drives_[i].desired_pitch - o.gaze_pitch;
  const float lag = std::sqrt(lag_yaw * lag_yaw + lag_pitch * lag_pitch);
  if (blink_armed_[i] && lag > s.shift_blink_threshold) {
    blink_armed_[i] = 0;
    if (rng_[i].Uniform() < s.shift_blink_probability) blink_request = 1;
  } else if (!blink_armed_[i] && lag < 0.5f * s.shift_blink_threshold) {
    blink_armed_[i] = 1;
  }
}

glm::mat4 GazeStage::ChainParentWorld(uint32_t i, const PoseBuffers& pose) const {
  return ChainParentWorldOf(input_[i], pose.rig->gaze, pose);
}

void GazeStage::WriteMorphs(uint32_t i, const GazeBinding& g, const mood::ProfileOutput& face,
                            float* w) const {
  const GazeFrame& f = frame_[i];
  const float on = f.eye_morphs ? 1.0f : 0.0f;
  const GazeSettings& s = settings_;
  auto ramp = [](float x) { return std::clamp(x, 0.0f, 1.0f); };
  for (int e = 0; e < 2; ++e) {
    // The left eye (e = 0) looks out towards +yaw, the right eye towards -yaw.
    const float out_yaw = e == 0 ? f.eye_yaw[e] : -f.eye_yaw[e];
    w[g.morph[kLookUpLeft + e]] = on * ramp(f.eye_pitch[e] / s.morph_up_range);
    w[g.morph[kLookDownLeft + e]] = on * ramp(-f.eye_pitch[e] / s.morph_down_range);
    w[g.morph[kLookOutLeft + e]] = on * ramp(out_yaw / s.morph_yaw_range);
    w[g.morph[kLookInLeft + e]] = on * ramp(-out_yaw / s.morph_yaw_range);
    const auto wide = static_cast<int>(e == 0 ? animation::MorphChannel::kEyeWideLeft
                                              : animation::MorphChannel::kEyeWideRight);
    w[g.morph[kEyeWideLeft + e]] = std::min(face.face[wide] + f.lid_up[e], 1.0f);
  }
}

}  // namespace enliven::runtime
