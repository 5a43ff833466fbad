// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/gaze_stage.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "enliven/runtime/pose_buffers.h"
#include "enliven/runtime/rig_entry.h"
#include "enliven/runtime/pose_math.h"
#include "gaze_pose_pass.h"

namespace enliven::runtime {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kHalfPi = 0.5f * kPi;

// A tracker bit for bit at its defaults (+0, not -0: the reset writes +0).
bool AtRest(const animation::LookAtTracker& t) {
  return std::bit_cast<uint32_t>(t.yaw) == 0 && std::bit_cast<uint32_t>(t.pitch) == 0 &&
         std::bit_cast<uint32_t>(t.influence) == 0 && t.side == 0;
}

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

// Lane a of `from` into lane b of `to`.
void CopyEyeLane(const GazeEyeBlock& from, int a, GazeEyeBlock& to, int b) {
  to.vergence[b] = from.vergence[a];
  for (int k = 0; k < 2; ++k) {
    to.eye_yaw[k][b] = from.eye_yaw[k][a];
    to.eye_pitch[k][b] = from.eye_pitch[k][a];
    to.lid_down[k][b] = from.lid_down[k][a];
    to.lid_up[k][b] = from.lid_up[k][a];
  }
  for (int c = 0; c < 3; ++c) {
    to.direction[c][b] = from.direction[c][a];
    to.eye_mid_now[c][b] = from.eye_mid_now[c][a];
  }
  to.time_on_target[b] = from.time_on_target[a];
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
// (`rotations`: the pose's, PoseBuffers::rotations or PoseRefs::rotations.)
glm::mat4 ChainParentWorldOf(const glm::mat4& world, const GazeInput& in, const GazeBinding& g,
                             const glm::quat* rotations) {
  // The engine's world matrix of the parent bone carries the rig's scale; P does not.
  if (in.world_is_chain_parent)
    return world * glm::mat4(glm::vec4(1.0f / g.parent_scale.x, 0.0f, 0.0f, 0.0f),
                             glm::vec4(0.0f, 1.0f / g.parent_scale.y, 0.0f, 0.0f),
                             glm::vec4(0.0f, 0.0f, 1.0f / g.parent_scale.z, 0.0f),
                             glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  glm::mat4 pw = world * g.parent_model;
  // The parent's own offset (breathing and noise on the chest) turns the chain with it.
  if (g.parent_driven) pw = pw * glm::mat4_cast(rotations[g.parent_slot]);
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
      world_(HookAllocator<glm::mat4>(h)),
      saccade_drives_(HookAllocator<animation::SaccadeDrives>(h)),
      saccade_(HookAllocator<animation::SaccadeState>(h)),
      saccade_out_(HookAllocator<animation::SaccadeOutput>(h)),
      tracker_(HookAllocator<animation::LookAtTracker>(h)),
      solution_(HookAllocator<animation::LookAtSolution>(h)),
      solution_clear_(HookAllocator<uint8_t>(h)),
      gaze_drives_(HookAllocator<animation::GazeDrives>(h)),
      gaze_(HookAllocator<animation::GazeState>(h)),
      gaze_out_(HookAllocator<animation::GazeOutput>(h)),
      rng_(HookAllocator<animation::Random>(h)),
      blink_armed_(HookAllocator<uint8_t>(h)),
      bout_end_(HookAllocator<double>(h)),
      frame_(HookAllocator<Flags>(h)),
      eyes_(HookAllocator<GazeEyeBlock>(h)) {
  settings_.Derive();
}

void GazeStage::Reserve(uint32_t n) {
  input_.reserve(n);
  world_.reserve(n);
  saccade_drives_.reserve(n);
  saccade_.reserve(n);
  saccade_out_.reserve(n);
  tracker_.reserve(n);
  solution_.reserve(n);
  solution_clear_.reserve(n);
  gaze_drives_.reserve(n);
  gaze_.reserve(n);
  gaze_out_.reserve(n);
  rng_.reserve(n);
  blink_armed_.reserve(n);
  bout_end_.reserve(n);
  frame_.reserve(n);
  eyes_.reserve((n + kGazeBlock - 1) / kGazeBlock);
}

void GazeStage::Push(uint64_t seed) {
  input_.push_back(GazeInput{});
  world_.push_back(glm::mat4(1.0f));
  saccade_drives_.push_back(animation::SaccadeDrives{});
  saccade_.push_back(animation::MakeSaccadeState(seed, settings_.saccades));
  saccade_out_.push_back(animation::SaccadeOutput{});
  tracker_.push_back(animation::LookAtTracker{});
  solution_.push_back(animation::LookAtSolution{});
  solution_clear_.push_back(1);
  gaze_drives_.push_back(animation::GazeDrives{});
  gaze_.push_back(animation::GazeState{});
  gaze_out_.push_back(animation::GazeOutput{});
  // Stream 0x6A2E: the gaze stage's own draws (saccades are 0x5ACC, blinks 0xB1).
  rng_.push_back(animation::Random::Make(seed, 0x6A2E));
  blink_armed_.push_back(1);
  bout_end_.push_back(-1.0);
  frame_.push_back(Flags{});
  // The new character's lane at GazeFrame's defaults (a block's lanes past the last
  // character hold whatever a removed one left).
  const auto i = static_cast<uint32_t>(frame_.size() - 1);
  if (i % kGazeBlock == 0) eyes_.push_back(GazeEyeBlock{});
  static constexpr GazeEyeBlock kRest{};
  CopyEyeLane(kRest, 0, eye_block(i), static_cast<int>(i % kGazeBlock));
}

void GazeStage::SwapRemove(uint32_t i) {
  // The last character's eyes into lane i, then the last block goes if it is empty.
  const auto last = static_cast<uint32_t>(frame_.size() - 1);
  if (i != last) {
    CopyEyeLane(eye_block(last), static_cast<int>(last % kGazeBlock), eye_block(i),
                static_cast<int>(i % kGazeBlock));
  }
  if (last % kGazeBlock == 0) eyes_.pop_back();
  Remove(input_, i);
  Remove(world_, i);
  Remove(saccade_drives_, i);
  Remove(saccade_, i);
  Remove(saccade_out_, i);
  Remove(tracker_, i);
  Remove(solution_, i);
  Remove(solution_clear_, i);
  Remove(gaze_drives_, i);
  Remove(gaze_, i);
  Remove(gaze_out_, i);
  Remove(rng_, i);
  Remove(blink_armed_, i);
  Remove(bout_end_, i);
  Remove(frame_, i);
}

void GazeStage::Run(uint32_t first, uint32_t count, float dt, std::span<const PoseRefs> poses,
                    std::span<const IdleNoiseRows> noise,
                    std::span<uint8_t> blink_requests, std::span<const uint8_t> lods) {
  for (uint32_t c = first; c < first + count; c += kChunk)
    RunChunk(c, std::min(kChunk, first + count - c), dt, poses, noise, blink_requests, lods);
}

void GazeStage::RunChunk(uint32_t first, uint32_t count, float dt, std::span<const PoseRefs> poses,
                         std::span<const IdleNoiseRows> noise,
                         std::span<uint8_t> blink_requests, std::span<const uint8_t> lods) {
  const GazeSettings& s = settings_;
  // P's world transform of each tracking character, from step 2 to step 4.
  glm::mat4 parent_world[kChunk];
  const float step = std::min(dt, animation::kGazeMaxStep);
  // 0. Conversation: mutual-gaze and aversion bouts while talking to the target, as events
  //    on the character's gaze clock (its saccade controller's, which steps by `step` in
  //    step 1 below): a frame compares the clock with the bout's end. The leftover of a
  //    bout carries into the next, so bouts do not depend on the frame rate. Out of
  //    conversation nothing is rewritten (a line left clean is not written back).
  for (uint32_t i = first; i < first + count; ++i) {
    const GazeInput& in = input_[i];
    Flags& f = frame_[i];
    double& end = bout_end_[i];
    if (!in.has_target || in.conversation == 0) {
      if (end >= 0.0) end = -1.0;
      if (f.averting) f.averting = 0;
      continue;
    }
    const bool speaking = in.conversation == 2;
    auto draw = [&](bool averting) {
      const float mean = averting ? (speaking ? s.speaking_aversion_s : s.listening_aversion_s)
                                  : (speaking ? s.speaking_mutual_s : s.listening_mutual_s);
      return rng_[i].LogNormalMeanCv(mean, s.bout_cv);
    };
    static_assert(animation::kGazeMaxStep == animation::kSaccadeMaxStep,
                  "the bouts' clock is the saccades': both must step by the same clamp");
    // The clock at the start of this frame's step.
    const double clock = saccade_[i].clock;
    if (end < 0.0) {  // a conversation starts with the partner
      f.averting = 0;
      end = clock + double{draw(false)};
    }
    const double now = clock + double{step};
    while (end <= now) {
      f.averting ^= 1;
      end += double{std::max(draw(f.averting != 0), 0.05f)};
    }
  }
  // 1. Wander: no saccade starts while the character attends to a target. (Written when it
  //    changes: a line left clean is not written back to memory, and most frames change
  //    nothing here.)
  for (uint32_t i = first; i < first + count; ++i) {
    const float suppress = input_[i].has_target && !frame_[i].averting ? 1.0f : 0.0f;
    if (saccade_drives_[i].suppress != suppress) saccade_drives_[i].suppress = suppress;
  }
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
      q.parent_world = ChainParentWorldOf(world_[i], in, g, poses[i].rotations);
      parent_world[i - first] = q.parent_world;  // for the vergence below
      q.head_position = glm::vec3(q.parent_world * glm::vec4(g.eye_mid, 1.0f));
      q.target = in.target;
      const Axes a = AxesInP(g, in.facing);
      q.axes.forward = a.forward;
      q.axes.up = a.up;
      q.limits = s.reach;
      q.fallback_yaw = tr.yaw;
      solution_[i] = animation::SolveLookAtYawPitch(q);
      solution_clear_[i] = 0;
      tr.Update(solution_[i], dt, s.tracker);
    } else {
      // Looking away, or nothing to look at: the wander has the gaze. (An aversion keeps
      // the last solve, so "within limits" still describes the target.) Both are reset
      // once, not rewritten every frame (see step 1).
      if (!AtRest(tr)) tr = animation::LookAtTracker{};
      if (!in.has_target && !solution_clear_[i]) {
        solution_[i] = animation::LookAtSolution{};
        solution_clear_[i] = 1;
      }
    }
    const animation::SaccadeOutput& w = saccade_out_[i];
    animation::GazeDrives& d = gaze_drives_[i];
    d.desired_yaw = tr.yaw + (1.0f - tr.influence) * w.yaw_rad;
    d.desired_pitch = tr.pitch + (1.0f - tr.influence) * (w.pitch_rad + in.wander_pitch_offset);
    d.has_target = in.has_target && tr.influence > 0.0f ? 1 : 0;
  }

  // 3. Eyes, head and neck share the shift, each within its speed limit.
  animation::GazeJob{dt, &s.gaze, Slice(gaze_drives_, first, count), Slice(gaze_, first, count),
                     Slice(gaze_out_, first, count), /*outputs_kept=*/true}
      .Run();

  // 4. The pose: neck and head from the job (with their scaled idle noise), each eye aimed
  //    from where it now is at the fixation point (gaze_pose_pass.h, 8 characters at a
  //    time), then blinks for large shifts.
  GazePoseConstants pc{};
  pc.vergence_step = s.vergence_speed * step;
  pc.eye_range_max = s.eye_range_max;
  pc.max_eye_step = (s.gaze.eye_max_speed + s.vergence_speed) * step;
  pc.lid_follow_down = s.lid_follow_down;
  pc.eye_pitch_down_limit = s.gaze.eye_pitch_down_limit;
  pc.lid_follow_up = s.lid_follow_up;
  pc.eye_pitch_up_limit = s.gaze.eye_pitch_up_limit;
  pc.cos_on_target = std::cos(s.on_target_tolerance);
  GazePoseBlock block{};
  const GazeBinding* lane_rig[kGazeBlock] = {};  // whose rig columns each lane holds
  uint32_t lane_of[kGazeBlock];
  int lanes = 0;
  // One character's inputs and state into lane l.
  auto gather = [&](uint32_t i, int l) {
    const GazeInput& in = input_[i];
    const PoseRefs& pose = poses[i];
    const GazeBinding& g = pose.rig->gaze;
    const animation::GazeOutput& o = gaze_out_[i];
    const IdleNoiseRows& n = noise[i / kNoiseBlock];
    const auto nl = static_cast<int>(i % kNoiseBlock);
    Flags& f = frame_[i];
    GazePoseBlock& b = block;
    b.neck_yaw[l] = o.neck_yaw;
    b.neck_pitch[l] = o.neck_pitch;
    b.head_yaw[l] = o.head_yaw;
    b.head_pitch[l] = o.head_pitch;
    b.gaze_yaw[l] = o.gaze_yaw;
    b.gaze_pitch[l] = o.gaze_pitch;
    b.noise_scale[l] = 1.0f - (1.0f - s.tracking_noise_scale) * tracker_[i].influence;
    for (int c = 0; c < 3; ++c) {
      b.neck_noise[c][l] = n.now[kNoiseNeck + c][nl];
      b.head_noise[c][l] = n.now[kNoiseHead + c][nl];
      b.facing_forward[c][l] = in.facing.forward[c];
      b.facing_up[c][l] = in.facing.up[c];
    }
    // The rig's columns, unless this lane already holds them (a crowd on one rig fills
    // them in the first block only).
    if (!g.frames_identity) pc.any_frames = 1;
    if (lane_rig[l] != &g) {
      lane_rig[l] = &g;
      for (int c = 0; c < 3; ++c) {
        b.neck_pivot[c][l] = g.neck_pivot[c];
        b.head_pivot[c][l] = g.head_pivot[c];
        b.eye[0][c][l] = g.eye[0][c];
        b.eye[1][c][l] = g.eye[1][c];
        b.eye_mid[c][l] = g.eye_mid[c];
      }
      b.parent_rotation[0][l] = g.parent_rotation.w;
      b.parent_rotation[1][l] = g.parent_rotation.x;
      b.parent_rotation[2][l] = g.parent_rotation.y;
      b.parent_rotation[3][l] = g.parent_rotation.z;
      b.half_ipd[l] = 0.5f * g.ipd;
      // Noise is in each bone's own frame; the chain's rotations are in P.
      b.plain[l] = g.frames_identity != 0 ? 1 : 0;
      for (int j = 0; j < kGazeJointCount && !g.frames_identity; ++j) {
        b.frame[j][0][l] = g.frame[j].w;
        b.frame[j][1][l] = g.frame[j].x;
        b.frame[j][2][l] = g.frame[j].y;
        b.frame[j][3][l] = g.frame[j].z;
      }
      // Without a neck bone the head takes the neck's turn too (about its own pivot).
      b.neck_bound[l] = g.bound[kGazeNeck] ? 1 : 0;
      b.head_bound[l] = g.bound[kGazeHead] ? 1 : 0;
    }
    // Vergence: the angle between the eyes moves towards the fixation distance's at the
    // vergence speed; the fixation point lies along the job's gaze at that distance.
    // Without vergence (a distant character) the eyes converge at the idle distance and
    // the time on target is not measured: no inverse of the chain's frame.
    const bool tracking = gaze_drives_[i].has_target != 0;
    const bool vergence_on = static_cast<Lod>(lods[i]) == Lod::kFull;
    glm::vec3 target_p(0.0f);
    float goal_distance = s.idle_fixation;
    if (tracking && vergence_on) {  // (tracking: step 2 solved, and kept P's world)
      target_p = InverseTransformPoint(parent_world[i - first], in.target);
      goal_distance = std::max(glm::length(target_p - g.eye_mid), s.near_point);
    }
    b.goal_distance[l] = goal_distance;
    for (int c = 0; c < 3; ++c) b.target_p[c][l] = target_p[c];
    b.can_be_on_target[l] = tracking && vergence_on ? 1 : 0;
    const int eye_mode = in.eye_output == EyeOutput::kAuto ? (g.has_eye_bones ? 1 : 2)
                                                           : static_cast<int>(in.eye_output);
    f.eye_bones = (eye_mode & 1) ? 1 : 0;
    f.eye_morphs = (eye_mode & 2) ? 1 : 0;
    b.eye_bones[l] = f.eye_bones;
  };
  // Lane l's results into its character's pose and time on target.
  auto scatter = [&](int l) {
    const uint32_t i = lane_of[l];
    const GazePoseBlock& b = block;
    const PoseRefs& pose = poses[i];
    const GazeBinding& g = pose.rig->gaze;
    auto quat = [&](int j) {
      return glm::quat(b.rotation[j][0][l], b.rotation[j][1][l], b.rotation[j][2][l],
                       b.rotation[j][3][l]);
    };
    // In the joints' order: unbound joints share the scratch slot.
    pose.rotations[g.slot[kGazeNeck]] = quat(kGazeNeck);
    pose.rotations[g.slot[kGazeHead]] = quat(kGazeHead);
    pose.rotations[g.slot[kGazeLeftEye]] = quat(kGazeLeftEye);
    pose.rotations[g.slot[kGazeRightEye]] = quat(kGazeRightEye);
    float& t = eye_block(i).time_on_target[i % kGazeBlock];
    t = b.on_target[l] != 0.0f ? t + dt : 0.0f;
  };
  GazeEyeBlock loose;  // the eyes of a block that is not one of the columns' blocks
  auto run_block = [&]() {
    // Idle lanes repeat the first character: their results are dropped.
    for (int l = lanes; l < kGazeBlock; ++l) gather(lane_of[0], l);
    // Eight neighbours that make up one block of the eye columns (the usual case: a
    // crowd on screen) run the pass on that block in place; other lanes (a range that
    // starts mid-block, characters off screen in between) carry their eyes in and out.
    // (lane_of rises, so 8 lanes spanning 7 are consecutive.)
    const uint32_t base = lane_of[0];
    const bool in_place = lanes == kGazeBlock && base % kGazeBlock == 0 &&
                          lane_of[kGazeBlock - 1] == base + kGazeBlock - 1;
    auto lane = [&](int l) { return static_cast<int>(lane_of[l < lanes ? l : 0] % kGazeBlock); };
    if (!in_place)
      for (int l = 0; l < kGazeBlock; ++l)
        CopyEyeLane(eye_block(lane_of[l < lanes ? l : 0]), lane(l), loose, l);
    RunGazePosePass(block, in_place ? eye_block(base) : loose, pc);
    if (!in_place)
      for (int l = 0; l < lanes; ++l) CopyEyeLane(loose, l, eye_block(lane_of[l]), lane(l));
    for (int l = 0; l < lanes; ++l) scatter(l);
    lanes = 0;
    pc.any_frames = 0;
  };
  for (uint32_t i = first; i < first + count; ++i) {
    Flags& f = frame_[i];
    f.tracking = tracker_[i].influence;
    f.reachable = input_[i].has_target && solution_[i].reachable ? 1 : 0;
    // Off screen only the state moves on: the shift blinks below (they are part of the
    // blink rhythm); the eyes, head and neck are aimed again when the pose is next written.
    if (static_cast<Lod>(lods[i]) == Lod::kOffScreen) continue;
    lane_of[lanes] = i;
    gather(i, lanes++);
    if (lanes == kGazeBlock) run_block();
  }
  if (lanes > 0) run_block();
  for (uint32_t i = first; i < first + count; ++i) TriggerShiftBlink(i, blink_requests[i]);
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
  return ChainParentWorldOf(world_[i], input_[i], pose.rig->gaze, pose.rotations.data());
}

void GazeStage::WriteMorphs(uint32_t i, const GazeBinding& g, const float (&eye_wide)[2],
                            float* w) const {
  const GazeEyeBlock& eyes = eye_block(i);
  const auto l = i % kGazeBlock;
  const GazeSettings& s = settings_;
  auto ramp = [](float x) { return std::clamp(x, 0.0f, 1.0f); };
  for (int e = 0; e < 2; ++e) {
    // The left eye (e = 0) looks out towards +yaw, the right eye towards -yaw.
    const float yaw = eyes.eye_yaw[e][l], pitch = eyes.eye_pitch[e][l];
    const float out_yaw = e == 0 ? yaw : -yaw;
    if (frame_[i].eye_morphs) {
      w[g.morph[kLookUpLeft + e]] = ramp(pitch / s.morph_up_range);
      w[g.morph[kLookDownLeft + e]] = ramp(-pitch / s.morph_down_range);
      w[g.morph[kLookOutLeft + e]] = ramp(out_yaw / s.morph_yaw_range);
      w[g.morph[kLookInLeft + e]] = ramp(-out_yaw / s.morph_yaw_range);
    } else {  // the eyes are bones: no division for four zeros
      w[g.morph[kLookUpLeft + e]] = 0.0f;
      w[g.morph[kLookDownLeft + e]] = 0.0f;
      w[g.morph[kLookOutLeft + e]] = 0.0f;
      w[g.morph[kLookInLeft + e]] = 0.0f;
    }
    w[g.morph[kEyeWideLeft + e]] = std::min(eye_wide[e] + eyes.lid_up[e][l], 1.0f);
  }
}

GazeFrame GazeStage::frame(uint32_t i) const {
  const GazeEyeBlock& eyes = eye_block(i);
  const auto l = i % kGazeBlock;
  const Flags& f = frame_[i];
  GazeFrame out;
  for (int e = 0; e < 2; ++e) {
    out.eye_yaw[e] = eyes.eye_yaw[e][l];
    out.eye_pitch[e] = eyes.eye_pitch[e][l];
    out.lid_down[e] = eyes.lid_down[e][l];
    out.lid_up[e] = eyes.lid_up[e][l];
  }
  for (int c = 0; c < 3; ++c) {
    out.direction_p[c] = eyes.direction[c][l];
    out.eye_mid_p[c] = eyes.eye_mid_now[c][l];
  }
  out.tracking = f.tracking;
  out.time_on_target = eyes.time_on_target[l];
  out.reachable = f.reachable;
  out.averting = f.averting;
  out.eye_bones = f.eye_bones;
  out.eye_morphs = f.eye_morphs;
  return out;
}

}  // namespace enliven::runtime
