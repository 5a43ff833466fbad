// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "character_pool.h"

#include <algorithm>

#include "enliven/mood/drive_mapping.h"

namespace enliven::bridge {
namespace {
constexpr uint32_t kSlotMask = (1u << CharacterPool::kSlotBits) - 1;
constexpr uint32_t kGenerationMask = 0xFFFu;

// Moves the last element into position i and drops the last.
template <typename V>
void SwapRemove(V& v, uint32_t i) {
  if (i + 1 != v.size()) v[i] = std::move(v.back());
  v.pop_back();
}

int32_t WeightIndex(int32_t bound, uint32_t morph_count) {
  // Unbound channels write to the scratch slot after the last weight: the write pass
  // needs no branch.
  return bound >= 0 ? bound : static_cast<int32_t>(morph_count);
}
}  // namespace

CharacterPool::CharacterPool(const Hooks* hooks, uint32_t capacity)
    : hooks_(hooks),
      capacity_(std::min(capacity, kMaxCapacity)),
      slot_generation_(HookAllocator<uint32_t>(hooks)),
      slot_dense_(HookAllocator<uint32_t>(hooks)),
      free_slots_(HookAllocator<uint32_t>(hooks)),
      dense_slot_(HookAllocator<uint32_t>(hooks)),
      ai_(HookAllocator<mood::AiState>(hooks)),
      base_(HookAllocator<mood::BaseDrives>(hooks)),
      blink_drives_(HookAllocator<animation::BlinkDrives>(hooks)),
      blink_(HookAllocator<animation::BlinkState>(hooks)),
      blink_left_(HookAllocator<float>(hooks)),
      blink_right_(HookAllocator<float>(hooks)),
      bind_blink_left_(HookAllocator<int32_t>(hooks)),
      bind_blink_right_(HookAllocator<int32_t>(hooks)),
      weights_(HookAllocator<float*>(hooks)),
      time_(HookAllocator<double>(hooks)),
      pose_(HookAllocator<PoseBuffers>(hooks)) {
  // Reserve everything now: creating a character never reallocates these arrays, so
  // spans and pointers into them stay valid and creation cost stays flat.
  slot_generation_.reserve(capacity_);
  slot_dense_.reserve(capacity_);
  free_slots_.reserve(capacity_);
  dense_slot_.reserve(capacity_);
  ai_.reserve(capacity_);
  base_.reserve(capacity_);
  blink_drives_.reserve(capacity_);
  blink_.reserve(capacity_);
  blink_left_.reserve(capacity_);
  blink_right_.reserve(capacity_);
  bind_blink_left_.reserve(capacity_);
  bind_blink_right_.reserve(capacity_);
  weights_.reserve(capacity_);
  time_.reserve(capacity_);
  pose_.reserve(capacity_);
}

uint32_t CharacterPool::Resolve(uint32_t id) const {
  const uint32_t slot_plus_one = id & kSlotMask;
  if (slot_plus_one == 0 || slot_plus_one > slot_generation_.size()) return kInvalid;
  const uint32_t slot = slot_plus_one - 1;
  if (slot_generation_[slot] != (id >> kSlotBits) || slot_dense_[slot] == kInvalid)
    return kInvalid;
  return slot_dense_[slot];
}

uint32_t CharacterPool::Create(const CharacterSetup& setup) {
  if (size() >= capacity_ || !setup.rig) return 0;
  // Build the pose buffers first: if they throw, nothing has changed.
  PoseBuffers pose(hooks_);
  const RigEntry& rig = *setup.rig;
  pose.rig = setup.rig;
  pose.weights.assign(rig.rig.morph_names().size() + 1, 0.0f);
  pose.offsets.assign(rig.driven_bones.size(), animation::Transform{});

  uint32_t slot;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
  } else {
    slot = static_cast<uint32_t>(slot_generation_.size());
    slot_generation_.push_back(0);
    slot_dense_.push_back(kInvalid);
  }
  const uint32_t dense = size();
  slot_dense_[slot] = dense;
  ++created_;
  const uint64_t seed = setup.seed != 0 ? setup.seed : animation::MixSeed(created_);

  dense_slot_.push_back(slot);
  ai_.push_back(mood::AiState{});
  mood::BaseDrives base;
  base.blink_rate_per_min = setup.blink_rate_per_min;
  base_.push_back(base);
  blink_drives_.push_back(animation::BlinkDrives{});
  blink_.push_back(animation::MakeBlinkState(seed, blink_params_));
  blink_left_.push_back(0.0f);
  blink_right_.push_back(0.0f);
  const uint32_t morphs = pose.morph_count();
  using animation::MorphChannel;
  bind_blink_left_.push_back(
      WeightIndex(rig.binding.morph[static_cast<int>(MorphChannel::kEyeBlinkLeft)], morphs));
  bind_blink_right_.push_back(
      WeightIndex(rig.binding.morph[static_cast<int>(MorphChannel::kEyeBlinkRight)], morphs));
  time_.push_back(0.0);
  pose_.push_back(std::move(pose));
  weights_.push_back(pose_.back().weights.data());
  return (slot_generation_[slot] << kSlotBits) | (slot + 1);
}

void CharacterPool::Destroy(uint32_t dense) {
  const uint32_t slot = dense_slot_[dense];
  const uint32_t moved_slot = dense_slot_.back();
  SwapRemove(dense_slot_, dense);
  SwapRemove(ai_, dense);
  SwapRemove(base_, dense);
  SwapRemove(blink_drives_, dense);
  SwapRemove(blink_, dense);
  SwapRemove(blink_left_, dense);
  SwapRemove(blink_right_, dense);
  SwapRemove(bind_blink_left_, dense);
  SwapRemove(bind_blink_right_, dense);
  SwapRemove(weights_, dense);
  SwapRemove(time_, dense);
  SwapRemove(pose_, dense);
  if (moved_slot != slot) slot_dense_[moved_slot] = dense;
  slot_dense_[slot] = kInvalid;
  slot_generation_[slot] = (slot_generation_[slot] + 1) & kGenerationMask;
  free_slots_.push_back(slot);
}

void CharacterPool::Update(uint32_t first, uint32_t count, float dt) {
  const std::span<const mood::AiState> ai(ai_.data() + first, count);
  const std::span<const mood::BaseDrives> base(base_.data() + first, count);
  const std::span<animation::BlinkDrives> blink_drives(blink_drives_.data() + first, count);
  const std::span<float> left(blink_left_.data() + first, count);
  const std::span<float> right(blink_right_.data() + first, count);

  // 1. AI state -> drives.
  mood::DriveMappingJob{ai, base, blink_drives}.Run();
  // 2. Drives -> controllers.
  animation::BlinkJob blink;
  blink.dt = dt;
  blink.params = &blink_params_;
  blink.drives = blink_drives;
  blink.states = std::span<animation::BlinkState>(blink_.data() + first, count);
  blink.out_left = left;
  blink.out_right = right;
  blink.Run();
  // 3. Controllers -> pose: scatter channel values to the indices bound at creation.
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t i = first + k;
    float* w = weights_[i];
    w[bind_blink_left_[i]] = left[k];
    w[bind_blink_right_[i]] = right[k];
    time_[i] += dt;
  }
}

}  // namespace enliven::bridge
