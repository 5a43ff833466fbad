// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The characters of a context, composed of mood and animation state, kept as flat arrays
// indexed by a dense character index (structure of arrays). One frame is one pass over a
// range of them: AI state -> drives -> controllers -> pose. Handles map to dense indices
// through a slot table with generations, so destroyed handles are detected and
// destroying swaps the last character into the hole.

#include <cstdint>
#include <memory>
#include <vector>

#include "enliven/animation/binding.h"
#include "enliven/animation/blink.h"
#include "enliven/animation/rig.h"
#include "enliven/mood/ai_state.h"
#include "hook_allocator.h"

namespace enliven::bridge {

/// A rig shared by its characters: immutable once made.
struct RigEntry {
  animation::Rig rig;
  animation::RigBinding binding;
  std::vector<int32_t> driven_bones;  ///< Rig bone indices the pose carries, in role order.
};

/// A character's output buffers, allocated once at creation.
struct PoseBuffers {
  std::shared_ptr<const RigEntry> rig;
  std::vector<float, HookAllocator<float>> weights;  ///< morph count + 1 scratch slot.
  std::vector<animation::Transform, HookAllocator<animation::Transform>> offsets;  ///< Per driven bone.

  explicit PoseBuffers(const Hooks* h) : weights(HookAllocator<float>(h)), offsets(HookAllocator<animation::Transform>(h)) {}
  uint32_t morph_count() const { return static_cast<uint32_t>(weights.size() - 1); }
};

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

  CharacterPool(const Hooks* hooks, uint32_t capacity);

  uint32_t size() const { return static_cast<uint32_t>(dense_slot_.size()); }
  uint32_t capacity() const { return capacity_; }

  /// Returns the new handle id (slot + generation), or 0 when full. May throw bad_alloc.
  uint32_t Create(const CharacterSetup& setup);
  void Destroy(uint32_t dense);
  /// The dense index of a handle id, or kInvalid.
  uint32_t Resolve(uint32_t id) const;

  /// One frame for dense indices [first, first + count). Never allocates.
  void Update(uint32_t first, uint32_t count, float dt);

  // Per-character access by dense index.
  mood::AiState& ai(uint32_t i) { return ai_[i]; }
  mood::BaseDrives& base(uint32_t i) { return base_[i]; }
  animation::BlinkState& blink(uint32_t i) { return blink_[i]; }
  const animation::BlinkParams& blink_params() const { return blink_params_; }
  const PoseBuffers& pose(uint32_t i) const { return pose_[i]; }
  double time(uint32_t i) const { return time_[i]; }

 private:
  template <typename T>
  using Vec = std::vector<T, HookAllocator<T>>;

  const Hooks* hooks_;
  uint32_t capacity_;
  uint64_t created_ = 0;
  animation::BlinkParams blink_params_;

  // Slot table. A handle id is (generation << kSlotBits) | (slot + 1): never 0, and a
  // destroyed handle's generation no longer matches (until it wraps after 4096 reuses).
  Vec<uint32_t> slot_generation_;
  Vec<uint32_t> slot_dense_;
  Vec<uint32_t> free_slots_;

  // Dense arrays, one entry per live character.
  Vec<uint32_t> dense_slot_;
  Vec<mood::AiState> ai_;
  Vec<mood::BaseDrives> base_;
  Vec<animation::BlinkDrives> blink_drives_;
  Vec<animation::BlinkState> blink_;
  Vec<float> blink_left_;
  Vec<float> blink_right_;
  Vec<int32_t> bind_blink_left_;   ///< Index into the weights, morph count when unbound.
  Vec<int32_t> bind_blink_right_;
  Vec<float*> weights_;            ///< pose_[i]->weights.data(), for the write pass.
  Vec<double> time_;
  Vec<PoseBuffers> pose_;  // Moving one keeps its buffers where they are.
};

}  // namespace enliven::bridge
