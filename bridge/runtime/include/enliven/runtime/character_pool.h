// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The characters of a context, composed of mood and animation state, kept as flat arrays
// indexed by a dense character index (structure of arrays). One frame is one pass over a
// range of them: AI state -> drives -> controllers -> pose -> channel expressions.
// Handles map to dense indices through a slot table with generations, so destroyed
// handles are detected and destroying swaps the last character into the hole.

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "enliven/animation/blink.h"
#include "enliven/animation/breathing.h"
#include "enliven/animation/expressions.h"
#include "enliven/animation/grip.h"
#include "enliven/animation/idle_noise.h"
#include "enliven/mood/ai_state.h"
#include "enliven/runtime/allocator.h"
#include "enliven/runtime/gaze_stage.h"
#include "enliven/runtime/grip_columns.h"
#include "enliven/runtime/mood_stage.h"
#include "enliven/runtime/noise_columns.h"
#include "enliven/runtime/pose_buffers.h"
#include "enliven/runtime/rig_entry.h"

namespace enliven::runtime {

struct CharacterSetup {
  std::shared_ptr<const RigEntry> rig;
  uint64_t seed = 0;
  float blink_rate_per_min = 15.0f;
};

class CharacterPool {
 public:
  static constexpr uint32_t kInvalid = 0xFFFFFFFFu;
  static constexpr uint32_t kSlotBits = 20;
  static constexpr uint32_t kMaxCapacity = (1u << kSlotBits) - 1;
  /// How many enl_context_update_range calls may run at once (one evaluator each).
  static constexpr uint32_t kMaxConcurrentUpdates = 8;
  /// Expression sets a context holds at once.
  static constexpr uint32_t kMaxExpressionSets = 256;

  CharacterPool(const Hooks* hooks, uint32_t capacity);

  uint32_t size() const { return static_cast<uint32_t>(dense_slot_.size()); }
  uint32_t capacity() const { return capacity_; }

  /// Returns the new handle id (slot + generation), or 0 when full. May throw bad_alloc.
  uint32_t Create(const CharacterSetup& setup);
  void Destroy(uint32_t dense);
  /// The dense index of a handle id, or kInvalid.
  uint32_t Resolve(uint32_t id) const;

  /// One frame for dense indices [first, first + count). Never allocates or locks.
  /// Returns false when kMaxConcurrentUpdates updates are already running.
  bool Update(uint32_t first, uint32_t count, float dt);
  /// One frame for each dense index dense_of(k), k in [0, count), in that order, holding
  /// one update slot for the whole list: it runs for all of them, or (false, when
  /// kMaxConcurrentUpdates updates are already running) for none.
  template <typename DenseOf>
  bool UpdateEach(uint32_t count, DenseOf dense_of, float dt) {
    const int slot = AcquireUpdateSlot();
    if (slot < 0) return false;
    for (uint32_t k = 0; k < count; ++k) UpdateInSlot(dense_of(k), 1, dt, slot);
    ReleaseUpdateSlot(slot);
    return true;
  }

  /// The stages of a frame, in the order Update runs them.
  enum class Stage : uint8_t { kMood, kBody, kGaze, kBlink, kFace, kExpressions, kRetarget };
  static constexpr int kStageCount = 7;
  static const char* StageName(Stage stage);
  /// Runs one stage alone over [first, first + count), on what the stages before it last
  /// wrote: the per-stage breakdown of the benchmark (a frame is Update, all of them in
  /// order). False when kMaxConcurrentUpdates updates are running.
  bool RunStageAlone(Stage stage, uint32_t first, uint32_t count, float dt);

  // Per-character access by dense index. The controllers' drives are recomputed only when
  // what they come from may have changed (RunMoodStage): handing out one of these for
  // writing marks the character's drives for the next frame, as a changed profile output
  // or mood().game(i) do. The drives themselves are the pool's: the next recomputation
  // overwrites what a caller wrote into them, except the grip's holds.
  mood::AiState& ai(uint32_t i) { return *Marked(i, &ai_[i]); }
  const mood::AiState& ai(uint32_t i) const { return ai_[i]; }
  mood::BaseDrives& base(uint32_t i) { return *Marked(i, &base_[i]); }
  animation::BreathingDrives& breathing_drives(uint32_t i) {
    return *Marked(i, &breathing_drives_[i]);
  }
  animation::GripDrives& grip_drives(uint32_t i) { return *Marked(i, &grip_drives_[i]); }
  animation::IdleNoiseDrives& noise_drives(uint32_t i) { return *Marked(i, &noise_drives_[i]); }
  animation::BlinkState& blink(uint32_t i) { return blink_[i]; }
  const animation::BlinkParams& blink_params() const { return blink_params_; }
  /// Lid closure by blinks alone (before the gaze's share), per eye (0 left).
  float blink_closure(uint32_t i, int eye) const {
    return eye == 0 ? blink_left_[i] : blink_right_[i];
  }
  const animation::BreathingOutput& breathing(uint32_t i) const { return breathing_out_[i]; }
  const animation::BreathingState& breathing_state(uint32_t i) const { return breathing_[i]; }
  /// Each hand's tension after fidget and hold (GripOutput::effective_tension), 0 left.
  float grip_tension(uint32_t i, int hand) const {
    return grip_[i / kGripBlock].effective_tension[hand][i % kGripBlock];
  }
  MoodStage& mood() { return mood_; }
  const MoodStage& mood() const { return mood_; }
  GazeStage& gaze() { return gaze_; }
  const GazeStage& gaze() const { return gaze_; }
  const PoseBuffers& pose(uint32_t i) const { return pose_[i]; }
  PoseBuffers& mutable_pose(uint32_t i) { return pose_[i]; }
  double time(uint32_t i) const { return time_[i]; }
  /// Counts the writes of character i's pose: each update that writes it, and each call
  /// that changes it outside an update. Equal serials mean equal outputs, so a reader can
  /// skip a character whose serial it has already seen (enl_read_poses). Never 0 (a new
  /// character starts at 1 and the count skips 0 when it wraps), so a reader's 0 means
  /// "never read" and always differs.
  uint32_t pose_serial(uint32_t i) const { return pose_serial_[i]; }
  void TouchPose(uint32_t i) { pose_serial_[i] = NextSerial(pose_serial_[i]); }
  static constexpr uint32_t NextSerial(uint32_t serial) {
    return serial == 0xFFFFFFFFu ? 1u : serial + 1u;
  }
  Lod lod(uint32_t i) const { return static_cast<Lod>(lod_[i]); }
  /// Seconds between two runs of the body's slow channels (grip, idle noise; see
  /// slow_channels.h), staggered across characters; 0 runs them every frame. Default
  /// 1/15 s, at most 0.1 s (the longest step those controllers take at once). It applies
  /// from each character's next run.
  void set_slow_period(float seconds) {
    slow_period_ = std::isfinite(seconds) && seconds > 0.0f ? std::fmin(seconds, 0.1f) : 0.0f;
  }
  float slow_period() const { return slow_period_; }
  /// Sets the tier; what the new tier no longer writes goes back to rest at once.
  void SetLod(uint32_t i, Lod lod);

  /// Expression sets: added once (allocates evaluators), then assigned to characters.
  /// Returns the set's id (never 0), 0 when the table is full. May throw bad_alloc.
  uint32_t AddExpressionSet(std::shared_ptr<const animation::ExpressionSet> set);
  /// Removes a set; its characters stop evaluating it and their outputs go back to
  /// rest. False for an id that is not alive.
  bool RemoveExpressionSet(uint32_t id);
  /// Gives a character the set `id`, 0 for none. The channels the previous set wrote go
  /// back to rest (a pose write: the serial moves). False for an id that is not alive.
  bool SetExpressions(uint32_t dense, uint32_t id);

 private:
  int AcquireUpdateSlot();  // -1 when kMaxConcurrentUpdates updates are running
  void ReleaseUpdateSlot(int slot);
  void UpdateInSlot(uint32_t first, uint32_t count, float dt, int update_slot);
  template <typename T>
  using Vec = std::vector<T, HookAllocator<T>>;

  struct ExpressionSlot {
    uint32_t generation = 0;
    std::shared_ptr<const animation::ExpressionSet> set;
    // One evaluator per concurrent update; each evaluates one character at a time.
    std::array<std::unique_ptr<animation::ExpressionEvaluator>, kMaxConcurrentUpdates> evaluators;
  };

  /// Characters per group that goes through all the stages at once (the group's state,
  /// a few hundred bytes each, stays in L2).
  static constexpr uint32_t kUpdateGroup = 64;
  /// Characters in the group starting at g of a range ending at `end`: up to the next
  /// multiple of kUpdateGroup.
  static uint32_t GroupAt(uint32_t g, uint32_t end) {
    return std::min(end, (g / kUpdateGroup + 1) * kUpdateGroup) - g;
  }
  // The stages of one frame, in order; each reads what the ones before it wrote.
  void RunMoodStage(uint32_t first, uint32_t count, float dt);
  void RunBodyStage(uint32_t first, uint32_t count, float dt);
  void RunGazeStage(uint32_t first, uint32_t count, float dt);
  void RunBlinkStage(uint32_t first, uint32_t count, float dt);
  void RunFaceStage(uint32_t first, uint32_t count, float dt);
  void RunExpressions(uint32_t first, uint32_t count, uint32_t update_slot);
  void RunRetargetStage(uint32_t first, uint32_t count);
  void ApplyProfileDrives(uint32_t first, uint32_t count);
  /// Marks character i's drives for recomputation at its next mood stage; returns p.
  template <typename T>
  T* Marked(uint32_t i, T* p) {
    drives_stale_[i] = 1;
    return p;
  }
  void WriteFace(uint32_t i, bool base);
  void RunRetarget(uint32_t i);
  uint32_t ExpressionSlotOf(uint32_t id) const;

  const Hooks* hooks_;
  uint32_t capacity_;
  uint64_t created_ = 0;
  animation::BlinkParams blink_params_;
  animation::BreathingParams breathing_params_;
  animation::GripParams grip_params_;
  animation::grip_layout::Shape grip_shape_;  ///< What the grip pass reads of its params.
  animation::IdleNoiseParams noise_params_;
  animation::idle_noise_layout::Shape noise_shape_;  ///< What the noise pass reads of its params.
  std::atomic<uint32_t> busy_updates_{0};  // one bit per running Update

  // Slot table. A handle id is (generation << kSlotBits) | (slot + 1): never 0, and a
  // destroyed handle's generation no longer matches (until it wraps after 4096 reuses).
  Vec<uint32_t> slot_generation_;
  Vec<uint32_t> slot_dense_;
  Vec<uint32_t> free_slots_;

  // Dense arrays, one entry per live character.
  Vec<uint32_t> dense_slot_;
  Vec<mood::AiState> ai_;
  Vec<mood::BaseDrives> base_;
  Vec<animation::BreathingDrives> breathing_drives_;
  Vec<animation::GripDrives> grip_drives_;
  Vec<animation::IdleNoiseDrives> noise_drives_;
  Vec<animation::BlinkDrives> blink_drives_;
  Vec<animation::BlinkState> blink_;
  Vec<float> blink_left_;
  Vec<float> blink_right_;
  Vec<animation::BreathingState> breathing_;
  Vec<animation::BreathingOutput> breathing_out_;
  Vec<GripBlock> grip_;  ///< Character i in lane i % 8 of block i / 8.
  Vec<IdleNoiseBlock> noise_;  ///< Character i in lane i % 8 of block i / 8.
  Vec<IdleNoiseRows> noise_rows_;  ///< Its outputs, block by block.
  // The slow channels' schedule (slow_channels.h).
  float slow_period_;
  Vec<float> slow_left_;   ///< Seconds until the next run of the slow channels.
  Vec<float> slow_span_;   ///< Seconds from the last run to the next (the noise's step).
  Vec<float> grip_dt_;     ///< Seconds since the grip last ran.
  Vec<uint8_t> fingers_stale_;  ///< Write the fingers at the next full frame.
  /// An input of the drives was handed out for writing (Marked): recompute them.
  Vec<uint8_t> drives_stale_;
  /// The grip's drives changed since it was last seen settled (GripMoving false): look
  /// again. A settled grip stays settled while its drives hold, as each run only brings
  /// its smoothed drives nearer to them.
  Vec<uint8_t> grip_check_;
  Vec<PoseRefs> refs_;  ///< RefsOf(pose_[i]), for the stages that write the pose.
  Vec<double> time_;
  Vec<uint32_t> expression_set_;  ///< Slot + 1 in expression_sets_; 0: none.
  Vec<uint32_t> pose_serial_;
  /// The profile's face must be written in full at the next face stage: set at creation,
  /// when an expression set went (it reset weights) and when a profile output changed
  /// while the character was off screen. Otherwise the face stage rewrites only what
  /// moves every frame, unless expressions or the rig's retarget also write weights.
  Vec<uint8_t> face_stale_;
  /// What the face stage lays over the profile's base every frame, taken from the
  /// profile's output whenever the base is written (both come from it, and it changes
  /// rarely): 12 floats in one cache line, where reading them from the 264-byte output
  /// touched four lines per character per frame.
  struct FaceRiders {
    float brow_inner_up = 0.0f;
    float brow_down[2] = {};    ///< left, right
    float smile[2] = {};        ///< mouthSmile left, right
    float eye_blink[2] = {};    ///< The mood's eyeBlink left, right.
    float eye_wide[2] = {};     ///< The mood's eyeWide left, right.
    float lid_baseline = 0.0f;  ///< ProfileDrive::kEyelidBaseline.
    float blink_suppression[2] = {};
  };
  Vec<FaceRiders> riders_;
  Vec<uint8_t> lod_;  ///< Lod per character.
  /// Set by the gaze stage when a large shift asks for a blink; the blink stage takes it
  /// up (the gaze never writes the blink's state).
  Vec<uint8_t> shift_blink_;
  Vec<PoseBuffers> pose_;  // Moving one keeps its buffers where they are.
  GazeStage gaze_;         // The gaze's own per-character arrays, indexed alike.
  MoodStage mood_;         // Affect and profile per character, indexed alike.

  std::vector<ExpressionSlot> expression_sets_;  // index = id - 1; null set: free
};

}  // namespace enliven::runtime
