// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The gaze of a range of characters, one frame: attention target -> look-at solve ->
// (or saccadic wander) -> eye-head split -> per-eye aim with vergence -> neck, head and
// eye bone offsets, eyeLook/eyeWide morphs and the eyelids' share of eyeBlink, plus
// blinks triggered by large gaze shifts. Per-character data lives in flat arrays owned
// by the stage, indexed like the pool's; the stage never allocates after Reserve().
//
// Spaces: the game gives world-space targets and the character's world transform (of its
// root, or of the neck's parent bone). Everything else happens in the chain-parent space
// P of gaze_binding.h, with the character's facing (model-space forward/up, default +Z/+Y)
// carried into P.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "enliven/animation/blink.h"
#include "enliven/animation/gaze.h"
#include "enliven/animation/idle_noise.h"
#include "enliven/animation/look_at.h"
#include "enliven/animation/random.h"
#include "enliven/animation/saccades.h"
#include "enliven/mood/profile.h"
#include "enliven/runtime/allocator.h"
#include "enliven/runtime/body_pose.h"
#include "enliven/runtime/gaze_binding.h"
#include "enliven/runtime/gaze_eyes.h"
#include "enliven/runtime/noise_columns.h"

namespace enliven::runtime {

struct PoseBuffers;
struct PoseRefs;

inline constexpr float kDeg = 0.017453292519943295f;

/// Shared by a context's characters. Angles radians, speeds rad/s, distances in the rig's
/// units (metres for human-sized rigs).
struct GazeSettings {
  animation::GazeParams gaze;
  animation::SaccadeParams saccades;
  /// Derived by Derive(): the range the gaze can reach (head chain + eyes), used for the
  /// target solve ("within limits") and the tracker that fades targets behind the head.
  animation::LookAtLimits reach;
  animation::LookAtTrackerParams tracker;
  /// Vergence speed cap (HUMAN_DATA 2: vergence is slow, <= 25-70 deg/s).
  float vergence_speed = 40.0f * kDeg;
  /// Where idle eyes converge while wandering (judgement: across a room).
  float idle_fixation = 2.0f;
  /// The nearest target the eyes converge on (the adult near point of convergence is
  /// about 6-10 cm; judgement at its far end, so the eyes never cross).
  float near_point = 0.1f;
  /// Each eye's rotation in the head never exceeds this (oculomotor range +-55 deg,
  /// Guitton & Volle 1987); the gaze job keeps the conjugate within the comfortable range.
  float eye_range_max = 55.0f * kDeg;
  /// Lid-eye coupling: eyeBlink weight when the eye looks fully down (the eye's pitch
  /// down limit), eyeWide weight when it looks fully up. The upper lid follows the eye's
  /// vertical rotation (lid saccades accompany vertical eye saccades, Becker & Fuchs 1988);
  /// the weights are a judgement for "a little" on ARKit-style targets.
  float lid_follow_down = 0.35f;
  float lid_follow_up = 0.2f;
  /// Gaze shifts larger than this trigger a blink with this probability (Evinger 1994:
  /// orbicularis activity accompanies 97 % of shifts > 33 deg; HUMAN_DATA 1 says "add a
  /// blink hazard on gaze shifts > 30 deg"; 0.85 leaves some shifts without a visible one).
  float shift_blink_threshold = 30.0f * kDeg;
  float shift_blink_probability = 0.85f;
  /// Idle head and neck noise is multiplied by this while the gaze tracks a target
  /// (judgement: a fixating head is steadier, and the eyes would have to cancel it).
  float tracking_noise_scale = 0.3f;
  /// eyeLook weight 1 at these eye angles (judgement; the built-in rig's eyeLook targets
  /// swing the eye 28 deg; VRM's default range map is 90 deg to weight 1).
  float morph_yaw_range = 30.0f * kDeg;
  float morph_up_range = 25.0f * kDeg;
  float morph_down_range = 25.0f * kDeg;
  /// The gaze counts as "on the target" within this angle of it (for time-on-target).
  float on_target_tolerance = 3.0f * kDeg;
  /// In conversation the gaze alternates between the partner (the target) and short looks
  /// away. Mean bout lengths from Eyes Alive (Lee, Badler & Badler 2002, HUMAN_DATA 2):
  /// listening, mutual gaze 7.9 s and aversion 0.43 s; speaking, 3.1 s and 0.93 s. Each
  /// bout is drawn log-normal with this CV (judgement: bouts are clearly variable).
  float listening_mutual_s = 7.9f;
  float listening_aversion_s = 0.43f;
  float speaking_mutual_s = 3.1f;
  float speaking_aversion_s = 0.93f;
  float bout_cv = 0.5f;

  /// Recomputes `reach` and `tracker` from `gaze` (call after changing the limits).
  void Derive();
  bool Validate() const;
};

enum class EyeOutput : uint8_t {
  kAuto = 0,  ///< Bones when the rig has both eye bones, else the eyeLook morphs.
  kBones = 1,
  kMorphs = 2,
  kBoth = 3,
};

/// What the game set for one character (its world transform is apart, GazeStage::world:
/// read only while it tracks a target, it would take most of the lines every frame reads).
struct GazeInput {
  glm::vec3 target{0.0f};  ///< World-space attention target.
  animation::HeadAxes facing;  ///< Model-space forward/up of the character.
  float wander_pitch_offset = 0.0f;  ///< Added to the wander's pitch (tired looks down), rad.
  /// The conversational mode (mood::ConversationMode: 0 idle, 1 listening, 2 speaking):
  /// with a target, listening and speaking look away from it now and then.
  uint8_t conversation = 0;
  uint8_t world_is_chain_parent = 0;  ///< GazeStage::world is the neck's parent's.
  uint8_t has_target = 0;
  EyeOutput eye_output = EyeOutput::kAuto;
};

/// Results of the last frame, for the queries (GazeStage::frame).
struct GazeFrame {
  std::array<float, 2> eye_yaw{};  ///< Per eye, in the head (+ = the character's left).
  std::array<float, 2> eye_pitch{};
  std::array<float, 2> lid_down{};  ///< eyeBlink share of the lid-eye coupling.
  std::array<float, 2> lid_up{};    ///< eyeWide share.
  /// Where the eyes look (unit, mean of both), in P; the queries carry it to world space.
  glm::vec3 direction_p{0.0f, 0.0f, 1.0f};
  glm::vec3 eye_mid_p{0.0f};  ///< The point between the eyes now, in P.
  float tracking = 0.0f;        ///< Influence of the target in [0, 1].
  float time_on_target = 0.0f;  ///< Seconds the gaze has been on the target.
  uint8_t reachable = 0;        ///< The target lies within the gaze's reach.
  uint8_t averting = 0;         ///< A conversational look away from the target.
  uint8_t eye_bones = 0;        ///< The eyes are written as bones this frame.
  uint8_t eye_morphs = 0;       ///< ... as eyeLook morphs.
};

class GazeStage {
 public:
  template <typename T>
  using Vec = std::vector<T, HookAllocator<T>>;

  explicit GazeStage(const Hooks* hooks);
  void Reserve(uint32_t capacity);
  void Push(uint64_t seed);
  void SwapRemove(uint32_t i);

  GazeSettings& settings() { return settings_; }
  const GazeSettings& settings() const { return settings_; }
  GazeInput& input(uint32_t i) { return input_[i]; }
  const GazeInput& input(uint32_t i) const { return input_[i]; }
  /// World transform of character i's root, or of its neck's parent (GazeInput::
  /// world_is_chain_parent).
  glm::mat4& world(uint32_t i) { return world_[i]; }
  const glm::mat4& world(uint32_t i) const { return world_[i]; }
  animation::SaccadeDrives& wander(uint32_t i) { return saccade_drives_[i]; }
  /// Character i's last frame (its eyes come from their columns).
  GazeFrame frame(uint32_t i) const;
  /// Parts of it, read where the face is written: eye e's yaw and pitch in the head and
  /// its lid's eyeBlink share.
  float eye_yaw(uint32_t i, int e) const { return eye_block(i).eye_yaw[e][i % kGazeBlock]; }
  float eye_pitch(uint32_t i, int e) const { return eye_block(i).eye_pitch[e][i % kGazeBlock]; }
  float lid_down(uint32_t i, int e) const { return eye_block(i).lid_down[e][i % kGazeBlock]; }
  const animation::GazeOutput& joints(uint32_t i) const { return gaze_out_[i]; }
  const animation::SaccadeOutput& saccades(uint32_t i) const { return saccade_out_[i]; }

  /// Advances characters [first, first + count): solves, moves the joints, writes the
  /// neck/head/eye offsets into `poses` (after the body pose, whose chest rotation moves
  /// the chain's parent), and sets `blink_requests` (1) for large shifts that ask for a
  /// blink: the blink stage takes them up, so the gaze never touches its state. `lods`
  /// (character_pool.h's Lod per character): no vergence from kNoFingers on, no pose
  /// (nor the eye aim that only feeds it) for kOffScreen; the state advances at every tier.
  /// `noise`: the idle noise's rows (character i in lane i % 8 of block i / 8).
  void Run(uint32_t first, uint32_t count, float dt, std::span<const PoseRefs> poses,
           std::span<const IdleNoiseRows> noise,
           std::span<uint8_t> blink_requests, std::span<const uint8_t> lods);

  /// Writes character i's eyeLook weights and adds its lids' rise to the profile's eyeWide
  /// (`eye_wide`, left and right; its eyeBlink share, lid_down, is merged with the blink
  /// by the caller).
  void WriteMorphs(uint32_t i, const GazeBinding& rig, const float (&eye_wide)[2],
                   float* weights) const;

  /// World transform of the chain's parent for character i this frame.
  glm::mat4 ChainParentWorld(uint32_t i, const PoseBuffers& pose) const;

 private:
  /// Run over at most kChunk characters (its scratch lives on the stack).
  static constexpr uint32_t kChunk = 64;
  void RunChunk(uint32_t first, uint32_t count, float dt, std::span<const PoseRefs> poses,
                std::span<const IdleNoiseRows> noise,
                std::span<uint8_t> blink_requests, std::span<const uint8_t> lods);
  void TriggerShiftBlink(uint32_t i, uint8_t& blink_request);
  /// Character i's lane of the eye columns.
  GazeEyeBlock& eye_block(uint32_t i) { return eyes_[i / kGazeBlock]; }
  const GazeEyeBlock& eye_block(uint32_t i) const { return eyes_[i / kGazeBlock]; }
  /// What the stage keeps of a frame per character besides its eyes.
  struct Flags {
    float tracking = 0.0f;   ///< GazeFrame::tracking, and so on.
    uint8_t reachable = 0;
    uint8_t averting = 0;
    uint8_t eye_bones = 0;
    uint8_t eye_morphs = 0;
  };

  GazeSettings settings_;
  Vec<GazeInput> input_;
  Vec<glm::mat4> world_;
  Vec<animation::SaccadeDrives> saccade_drives_;
  Vec<animation::SaccadeState> saccade_;
  Vec<animation::SaccadeOutput> saccade_out_;
  Vec<animation::LookAtTracker> tracker_;
  Vec<animation::LookAtSolution> solution_;
  Vec<uint8_t> solution_clear_;  ///< solution_ holds its default (no target since).
  Vec<animation::GazeDrives> gaze_drives_;
  Vec<animation::GazeState> gaze_;
  Vec<animation::GazeOutput> gaze_out_;
  Vec<animation::Random> rng_;  ///< Draws for gaze-triggered blinks.
  Vec<uint8_t> blink_armed_;    ///< A shift over the threshold may trigger a blink.
  /// When the conversational bout ends, on the saccade controller's clock; < 0: none.
  Vec<double> bout_end_;
  Vec<Flags> frame_;
  Vec<GazeEyeBlock> eyes_;  ///< Character i in lane i % kGazeBlock of block i / kGazeBlock.
};

}  // namespace enliven::runtime
