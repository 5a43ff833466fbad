// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/character_pool.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "enliven/mood/drive_mapping.h"
#include "enliven/mood/profile.h"
#include "enliven/runtime/expression_channels.h"
#include "grip_pass.h"
#include "idle_noise_pass.h"
#include "slow_channels.h"

namespace enliven::runtime {
namespace {
constexpr uint32_t kSlotMask = (1u << CharacterPool::kSlotBits) - 1;
constexpr uint32_t kGenerationMask = 0xFFFu;

// Moves the last element into position i and drops the last.
template <typename V>
void SwapRemove(V& v, uint32_t i) {
  if (i + 1 != v.size()) v[i] = std::move(v.back());
  v.pop_back();
}

template <typename T>
std::span<T> Slice(std::vector<T, HookAllocator<T>>& v, uint32_t first, uint32_t count) {
  return std::span<T>(v.data() + first, count);
}

// Tries to take one of the bits of `busy`; returns its index or -1.
int AcquireBit(std::atomic<uint32_t>& busy, uint32_t count) {
  for (uint32_t b = 0; b < count; ++b) {
    const uint32_t bit = 1u << b;
    if ((busy.fetch_or(bit, std::memory_order_acquire) & bit) == 0) return static_cast<int>(b);
  }
  return -1;
}
}  // namespace

CharacterPool::CharacterPool(const Hooks* hooks, uint32_t capacity)
    : hooks_(hooks),
      capacity_(std::min(capacity, kMaxCapacity)),
      grip_shape_(animation::grip_layout::MakeShape(grip_params_)),
      noise_shape_(animation::idle_noise_layout::MakeShape(noise_params_)),
      slot_generation_(HookAllocator<uint32_t>(hooks)),
      slot_dense_(HookAllocator<uint32_t>(hooks)),
      free_slots_(HookAllocator<uint32_t>(hooks)),
      dense_slot_(HookAllocator<uint32_t>(hooks)),
      ai_(HookAllocator<mood::AiState>(hooks)),
      base_(HookAllocator<mood::BaseDrives>(hooks)),
      breathing_drives_(HookAllocator<animation::BreathingDrives>(hooks)),
      grip_drives_(HookAllocator<animation::GripDrives>(hooks)),
      noise_drives_(HookAllocator<animation::IdleNoiseDrives>(hooks)),
      blink_drives_(HookAllocator<animation::BlinkDrives>(hooks)),
      blink_(HookAllocator<animation::BlinkState>(hooks)),
      blink_left_(HookAllocator<float>(hooks)),
      blink_right_(HookAllocator<float>(hooks)),
      breathing_(HookAllocator<animation::BreathingState>(hooks)),
      breathing_out_(HookAllocator<animation::BreathingOutput>(hooks)),
      grip_(HookAllocator<GripBlock>(hooks)),
      noise_(HookAllocator<IdleNoiseBlock>(hooks)),
      noise_rows_(HookAllocator<IdleNoiseRows>(hooks)),
      slow_period_(kSlowPeriod),
      slow_left_(HookAllocator<float>(hooks)),
      slow_span_(HookAllocator<float>(hooks)),
      grip_dt_(HookAllocator<float>(hooks)),
      fingers_stale_(HookAllocator<uint8_t>(hooks)),
      drives_stale_(HookAllocator<uint8_t>(hooks)),
      grip_check_(HookAllocator<uint8_t>(hooks)),
      refs_(HookAllocator<PoseRefs>(hooks)),
      time_(HookAllocator<double>(hooks)),
      expression_set_(HookAllocator<uint32_t>(hooks)),
      pose_serial_(HookAllocator<uint32_t>(hooks)),
      face_stale_(HookAllocator<uint8_t>(hooks)),
      riders_(HookAllocator<FaceRiders>(hooks)),
      lod_(HookAllocator<uint8_t>(hooks)),
      shift_blink_(HookAllocator<uint8_t>(hooks)),
      pose_(HookAllocator<PoseBuffers>(hooks)),
      gaze_(hooks),
      mood_(hooks) {
  // Reserve everything now: creating a character never reallocates these arrays, so
  // spans and pointers into them stay valid and creation cost stays flat.
  slot_generation_.reserve(capacity_);
  slot_dense_.reserve(capacity_);
  free_slots_.reserve(capacity_);
  dense_slot_.reserve(capacity_);
  ai_.reserve(capacity_);
  base_.reserve(capacity_);
  breathing_drives_.reserve(capacity_);
  grip_drives_.reserve(capacity_);
  noise_drives_.reserve(capacity_);
  blink_drives_.reserve(capacity_);
  blink_.reserve(capacity_);
  blink_left_.reserve(capacity_);
  blink_right_.reserve(capacity_);
  breathing_.reserve(capacity_);
  breathing_out_.reserve(capacity_);
  grip_.reserve((capacity_ + kGripBlock - 1) / kGripBlock);
  noise_.reserve((capacity_ + kNoiseBlock - 1) / kNoiseBlock);
  noise_rows_.reserve((capacity_ + kNoiseBlock - 1) / kNoiseBlock);
  slow_left_.reserve(capacity_);
  slow_span_.reserve(capacity_);
  grip_dt_.reserve(capacity_);
  fingers_stale_.reserve(capacity_);
  drives_stale_.reserve(capacity_);
  grip_check_.reserve(capacity_);
  refs_.reserve(capacity_);
  time_.reserve(capacity_);
  expression_set_.reserve(capacity_);
  pose_serial_.reserve(capacity_);
  face_stale_.reserve(capacity_);
  riders_.reserve(capacity_);
  lod_.reserve(capacity_);
  shift_blink_.reserve(capacity_);
  pose_.reserve(capacity_);
  gaze_.Reserve(capacity_);
  mood_.Reserve(capacity_);
  expression_sets_.reserve(kMaxExpressionSets);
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
  pose.weights.assign(rig.rig.morph_names().size() + animation::kMorphChannelCount + 1, 0.0f);
  pose.AssignBones(rig.driven_bones.size(), rig.body.moves);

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
  breathing_drives_.push_back(animation::BreathingDrives{});
  grip_drives_.push_back(animation::GripDrives{});
  noise_drives_.push_back(animation::IdleNoiseDrives{});
  blink_drives_.push_back(animation::BlinkDrives{});
  blink_.push_back(animation::MakeBlinkState(seed, blink_params_));
  blink_left_.push_back(0.0f);
  blink_right_.push_back(0.0f);
  breathing_.push_back(animation::MakeBreathingState(seed, breathing_params_));
  breathing_out_.push_back(animation::BreathingOutput{});
  if (dense % kGripBlock == 0) grip_.push_back(GripBlock{});
  SetGripLane(animation::MakeGripState(seed, grip_params_), grip_[dense / kGripBlock],
              static_cast<int>(dense % kGripBlock));
  if (dense % kNoiseBlock == 0) {
    noise_.push_back(IdleNoiseBlock{});
    noise_rows_.push_back(IdleNoiseRows{});
  }
  SetNoiseLane(animation::MakeIdleNoiseState(seed, noise_params_), noise_[dense / kNoiseBlock],
               noise_rows_[dense / kNoiseBlock], static_cast<int>(dense % kNoiseBlock));
  // Staggered: characters made together run their slow channels in four turns, in runs
  // of 16 neighbours (two whole blocks of the grip's and the noise's columns).
  slow_left_.push_back(slow_period_ * static_cast<float>(1 + ((dense >> 4) & 3)) / 4.0f);
  slow_span_.push_back(slow_left_.back());
  grip_dt_.push_back(0.0f);
  fingers_stale_.push_back(1);
  drives_stale_.push_back(1);
  grip_check_.push_back(1);
  time_.push_back(0.0);
  expression_set_.push_back(0);
  pose_serial_.push_back(1);  // never 0 (pose_serial)
  face_stale_.push_back(1);  // (the first face stage fills riders_ too)
  riders_.push_back(FaceRiders{});
  lod_.push_back(static_cast<uint8_t>(Lod::kFull));
  shift_blink_.push_back(0);
  pose_.push_back(std::move(pose));
  refs_.push_back(RefsOf(pose_.back()));
  gaze_.Push(seed);
  gaze_.input(dense).facing.forward = rig.facing.forward;
  gaze_.input(dense).facing.up = rig.facing.up;
  mood_.Push();
  return (slot_generation_[slot] << kSlotBits) | (slot + 1);
}

void CharacterPool::Destroy(uint32_t dense) {
  const uint32_t slot = dense_slot_[dense];
  const uint32_t moved_slot = dense_slot_.back();
  SwapRemove(dense_slot_, dense);
  SwapRemove(ai_, dense);
  SwapRemove(base_, dense);
  SwapRemove(breathing_drives_, dense);
  SwapRemove(grip_drives_, dense);
  SwapRemove(noise_drives_, dense);
  SwapRemove(blink_drives_, dense);
  SwapRemove(blink_, dense);
  SwapRemove(blink_left_, dense);
  SwapRemove(blink_right_, dense);
  SwapRemove(breathing_, dense);
  SwapRemove(breathing_out_, dense);
  {  // The last character's grip and noise into lane `dense`, then the last blocks go if
     // they are empty.
    static_assert(kGripBlock == kNoiseBlock);
    const uint32_t last = static_cast<uint32_t>(dense_slot_.size());  // (already removed)
    const auto from = static_cast<int>(last % kNoiseBlock);
    const auto to = static_cast<int>(dense % kNoiseBlock);
    if (dense != last) {
      CopyGripLane(grip_[last / kGripBlock], from, grip_[dense / kGripBlock], to);
      CopyNoiseLane(noise_[last / kNoiseBlock], noise_rows_[last / kNoiseBlock], from,
                    noise_[dense / kNoiseBlock], noise_rows_[dense / kNoiseBlock], to);
    }
    if (from == 0) {
      grip_.pop_back();
      noise_.pop_back();
      noise_rows_.pop_back();
    }
  }
  SwapRemove(slow_left_, dense);
  SwapRemove(slow_span_, dense);
  SwapRemove(grip_dt_, dense);
  SwapRemove(fingers_stale_, dense);
  SwapRemove(drives_stale_, dense);
  SwapRemove(grip_check_, dense);
  SwapRemove(refs_, dense);
  SwapRemove(time_, dense);
  SwapRemove(expression_set_, dense);
  SwapRemove(pose_serial_, dense);
  SwapRemove(face_stale_, dense);
  SwapRemove(riders_, dense);
  SwapRemove(lod_, dense);
  SwapRemove(shift_blink_, dense);
  SwapRemove(pose_, dense);
  gaze_.SwapRemove(dense);
  mood_.SwapRemove(dense);
  if (moved_slot != slot) slot_dense_[moved_slot] = dense;
  slot_dense_[slot] = kInvalid;
  slot_generation_[slot] = (slot_generation_[slot] + 1) & kGenerationMask;
  free_slots_.push_back(slot);
}

void CharacterPool::SetLod(uint32_t i, Lod lod) {
  // An engine may send every character's tier every frame: the same tier changes nothing
  // (and leaves the pose serial where it is).
  if (static_cast<Lod>(lod_[i]) == lod) return;
  fingers_stale_[i] = 1;  // a tier that writes them again does so at once
  if (lod == Lod::kNoFingers || lod == Lod::kFaceOnly) {
    PoseBuffers& pose = pose_[i];
    RestBodyPose(pose.rig->body, lod == Lod::kNoFingers, pose);
    TouchPose(i);
  }
  lod_[i] = static_cast<uint8_t>(lod);
}

int CharacterPool::AcquireUpdateSlot() { return AcquireBit(busy_updates_, kMaxConcurrentUpdates); }

void CharacterPool::ReleaseUpdateSlot(int slot) {
  busy_updates_.fetch_and(~(1u << slot), std::memory_order_release);
}

bool CharacterPool::Update(uint32_t first, uint32_t count, float dt) {
  const int update_slot = AcquireUpdateSlot();
  if (update_slot < 0) return false;
  UpdateInSlot(first, count, dt, update_slot);
  ReleaseUpdateSlot(update_slot);
  return true;
}

void CharacterPool::UpdateInSlot(uint32_t first, uint32_t count, float dt, int update_slot) {
  // Each group of characters goes through every stage before the next group starts, so
  // what one stage writes is still in cache when the next reads it (a stage sweeping all
  // 10 000 characters first left ~3 KB each to fetch again). Groups end on multiples of
  // kUpdateGroup, so that a range starting mid-block cuts the column blocks of 8 (gaze
  // eyes, grip, idle noise) at its ends only.
  for (uint32_t g = first, n = 0; g < first + count; g += n) {
    n = GroupAt(g, first + count);
    RunMoodStage(g, n, dt);
    RunBodyStage(g, n, dt);
    RunGazeStage(g, n, dt);
    RunBlinkStage(g, n, dt);
    RunFaceStage(g, n, dt);
    if (!expression_sets_.empty()) RunExpressions(g, n, static_cast<uint32_t>(update_slot));
    RunRetargetStage(g, n);
  }
}

const char* CharacterPool::StageName(Stage stage) {
  switch (stage) {
    case Stage::kMood: return "mood";
    case Stage::kBody: return "body";
    case Stage::kGaze: return "gaze";
    case Stage::kBlink: return "blink";
    case Stage::kFace: return "face";
    case Stage::kExpressions: return "expressions";
    case Stage::kRetarget: return "retarget";
  }
  return "?";
}

bool CharacterPool::RunStageAlone(Stage stage, uint32_t first, uint32_t count, float dt) {
  const int slot = AcquireUpdateSlot();
  if (slot < 0) return false;
  for (uint32_t g = first, n = 0; g < first + count; g += n) {
    n = GroupAt(g, first + count);
    switch (stage) {
      case Stage::kMood: RunMoodStage(g, n, dt); break;
      case Stage::kBody: RunBodyStage(g, n, dt); break;
      case Stage::kGaze: RunGazeStage(g, n, dt); break;
      case Stage::kBlink: RunBlinkStage(g, n, dt); break;
      case Stage::kFace: RunFaceStage(g, n, dt); break;
      case Stage::kExpressions:
        if (!expression_sets_.empty()) RunExpressions(g, n, static_cast<uint32_t>(slot));
        break;
      case Stage::kRetarget: RunRetargetStage(g, n); break;
    }
  }
  ReleaseUpdateSlot(slot);
  return true;
}

// 1. AI state -> smoothed affect -> profile outputs -> drives (the game's own drive
//    settings modulated by the profile). The drives depend on nothing else, and those
//    change rarely: they are recomputed only for a character whose profile output was
//    re-evaluated or whose inputs were handed out for writing (Marked, MoodStage::game).
void CharacterPool::RunMoodStage(uint32_t first, uint32_t count, float dt) {
  mood_.Run(first, count, dt);
  assert(count <= kUpdateGroup);
  uint8_t due[kUpdateGroup];
  for (uint32_t i = first; i < first + count; ++i) {
    due[i - first] = drives_stale_[i] | mood_.output_changed(i) | mood_.game_changed(i);
    drives_stale_[i] = 0;
    mood_.ClearGameChanged(i);
  }
  ForEachDueRun(first, count, due, [&](uint32_t b, uint32_t e) {
    mood::DriveMappingJob{Slice(ai_, b, e - b), Slice(base_, b, e - b),
                          Slice(blink_drives_, b, e - b)}
        .Run();
    ApplyProfileDrives(b, e - b);
  });
}

// 2. Body controllers and their bone offsets: the chest's rotation is the frame the gaze
//    chain hangs from.
void CharacterPool::RunBodyStage(uint32_t first, uint32_t count, float dt) {
  animation::BreathingJob{dt, &breathing_params_, Slice(breathing_drives_, first, count),
                          Slice(breathing_, first, count), Slice(breathing_out_, first, count)}
      .Run();
  // The slow channels (slow_channels.h): which characters run them this frame (the
  // callers pass groups of at most kUpdateGroup).
  assert(count <= kUpdateGroup);
  uint8_t noise_due[kUpdateGroup], grip_due[kUpdateGroup];
  for (uint32_t i = first; i < first + count; ++i) {
    const uint32_t k = i - first;
    slow_left_[i] -= dt;
    grip_dt_[i] += dt;
    noise_due[k] = slow_left_[i] <= 0.5f * dt ? 1 : 0;
    if (noise_due[k]) {
      // At least this frame: a period of 0 (or under a frame) runs every frame.
      slow_span_[i] = std::max(slow_left_[i] + slow_period_, dt);
      slow_left_[i] = slow_span_[i];
    }
    grip_due[k] = noise_due[k] ? 1 : 0;
    if (!grip_check_[i]) continue;  // settled on drives that have not changed since
    if (GripMoving(grip_drives_[i], grip_[i / kGripBlock], static_cast<int>(i % kGripBlock))) {
      // A drive moved: from this frame on the grip runs every frame. The time since its
      // last run is dropped, not integrated towards the new drive (that would start the
      // clench up to a period early); it only held the old one, within kGripMovingGap.
      grip_due[k] = 1;
      grip_dt_[i] = dt;
    } else {
      grip_check_[i] = 0;
    }
  }
  // The grip in columns of 8 neighbours (grip_pass.h), as the noise below: a block's due
  // lanes follow their drives one by one, then all 8 are computed at once, and a block the
  // range cuts runs on a copy of its lanes in the range. (The last block's lanes past the
  // last character are nobody's: it runs in place.)
  auto owns_block = [this](uint32_t lo, uint32_t hi, uint32_t base) {
    static_assert(kGripBlock == kNoiseBlock);
    return lo == base && (hi == base + kGripBlock || hi == size());
  };
  for (uint32_t b = first / kGripBlock; b * kGripBlock < first + count; ++b) {
    const uint32_t base = b * kGripBlock;
    const uint32_t lo = std::max(first, base);
    const uint32_t hi = std::min(first + count, base + kGripBlock);
    uint8_t due[kGripBlock] = {};
    bool any_due = false;
    for (uint32_t i = lo; i < hi; ++i) {
      if (!grip_due[i - first]) continue;
      const auto l = static_cast<int>(i - base);
      due[l] = 1;
      AdvanceGripLane(grip_[b], l, grip_shape_, grip_drives_[i], grip_dt_[i]);
      grip_dt_[i] = 0.0f;
      any_due = true;
    }
    if (!any_due) continue;
    if (owns_block(lo, hi, base))
      RunGripBlock(grip_[b], grip_shape_, due);
    else
      RunGripLanes(grip_[b], static_cast<int>(lo - base), static_cast<int>(hi - base),
                   grip_shape_, due);
  }
  // The noise one span ahead of now. A run starts from where the last one was headed (the
  // noise now); in between, each frame moves the noise its share (dt of the seconds that
  // were left) of the way on: a straight line to the run's value, as a blend from the last
  // run's, without keeping that one.
  //
  // In columns of 8 neighbours (idle_noise_pass.h): a block's due lanes move on one by
  // one, then all 8 are computed at once. A block the range cuts runs on a copy of its
  // lanes in the range (another thread may be running the rest).
  for (uint32_t b = first / kNoiseBlock; b * kNoiseBlock < first + count; ++b) {
    const uint32_t base = b * kNoiseBlock;
    const uint32_t lo = std::max(first, base);
    const uint32_t hi = std::min(first + count, base + kNoiseBlock);
    NoiseFrame frame;
    bool any_due = false;
    for (uint32_t i = lo; i < hi; ++i) {
      const auto l = static_cast<int>(i - base);
      if (noise_due[i - first]) {
        frame.due[l] = 1;
        AdvanceNoiseLane(noise_[b], l, noise_shape_, noise_drives_[i], slow_span_[i]);
        any_due = true;
      } else {
        // More than half a frame was left, so the share is below 1 (0 for dt 0).
        frame.share[l] = dt / (slow_left_[i] + dt);
      }
    }
    if (owns_block(lo, hi, base))
      RunNoiseBlock(noise_[b], noise_rows_[b], noise_shape_, frame, any_due);
    else
      RunNoiseLanes(noise_[b], noise_rows_[b], static_cast<int>(lo - base),
                    static_cast<int>(hi - base), noise_shape_, frame);
  }
  for (uint32_t i = first; i < first + count; ++i) {
    const auto lod = static_cast<Lod>(lod_[i]);
    if (lod >= Lod::kFaceOnly) continue;
    const PoseRefs& pose = refs_[i];
    // The fingers only when the grip moved (or the tier brought them back).
    const bool fingers = lod == Lod::kFull && (grip_due[i - first] || fingers_stale_[i]);
    ComposeBodyPose(pose.rig->body, breathing_out_[i], grip_[i / kGripBlock],
                    noise_rows_[i / kNoiseBlock], static_cast<int>(i % kNoiseBlock), fingers,
                    pose);
    if (fingers) fingers_stale_[i] = 0;
  }
}

// 3. Gaze: wander or look-at, eyes/head/neck offsets; a large shift requests a blink,
//    which the blink stage starts in this same frame.
void CharacterPool::RunGazeStage(uint32_t first, uint32_t count, float dt) {
  gaze_.Run(first, count, dt, std::span<const PoseRefs>(refs_.data(), refs_.size()),
            std::span<const IdleNoiseRows>(noise_rows_.data(), noise_rows_.size()),
            std::span<uint8_t>(shift_blink_.data(), shift_blink_.size()),
            std::span<const uint8_t>(lod_.data(), lod_.size()));
}

void CharacterPool::RunBlinkStage(uint32_t first, uint32_t count, float dt) {
  // The gaze stage's requests (a large shift), taken up in the frame that made them.
  for (uint32_t i = first; i < first + count; ++i)
    if (shift_blink_[i]) {
      animation::RequestBlink(blink_[i]);
      shift_blink_[i] = 0;
    }
  animation::BlinkJob blink;
  blink.dt = dt;
  blink.params = &blink_params_;
  blink.drives = Slice(blink_drives_, first, count);
  blink.states = Slice(blink_, first, count);
  blink.out_left = Slice(blink_left_, first, count);
  blink.out_right = Slice(blink_right_, first, count);
  blink.Run();
}

// 4. Morph weights: the profile's face, then what rides on it (noise, lids, blinks,
//    gaze), scattered to the indices bound at creation.
void CharacterPool::RunFaceStage(uint32_t first, uint32_t count, float dt) {
  for (uint32_t i = first; i < first + count; ++i) {
    time_[i] += dt;
    const bool changed = mood_.output_changed(i);
    if (static_cast<Lod>(lod_[i]) == Lod::kOffScreen) {
      face_stale_[i] |= changed ? 1 : 0;
      continue;
    }
    // Only the profile changes the face's base; what rides on it is rewritten every frame.
    const bool shared = expression_set_[i] != 0 || !refs_[i].rig->retarget.empty();
    WriteFace(i, changed || face_stale_[i] || shared);
    face_stale_[i] = 0;
    TouchPose(i);
  }
}

// 6. The rig's own expressions and morphs, from the finished face (rigs without ARKit
//    targets: VRM presets, mapped emotions). After the channel expressions (5).
void CharacterPool::RunRetargetStage(uint32_t first, uint32_t count) {
  for (uint32_t i = first; i < first + count; ++i)
    if (!refs_[i].rig->retarget.empty() && static_cast<Lod>(lod_[i]) != Lod::kOffScreen)
      RunRetarget(i);
}

void CharacterPool::ApplyProfileDrives(uint32_t first, uint32_t count) {
  using mood::ProfileDrive;
  const int breathing_rate = mood::ProfileOutputIndex(ProfileDrive::kBreathingRate);
  const int grip_tension = mood::ProfileOutputIndex(ProfileDrive::kGripTension);
  for (uint32_t i = first; i < first + count; ++i) {
    const mood::ProfileOutput& po = mood_.output(i);
    const GameDrives& game = std::as_const(mood_).game(i);  // (read: not marked changed)
    animation::BlinkDrives& b = blink_drives_[i];
    b.rate_per_min = std::min(b.rate_per_min * po.Drive(ProfileDrive::kBlinkRateScale), 60.0f);
    b.reopen_scale = po.Drive(ProfileDrive::kBlinkReopenScale);
    b.long_closure_per_min = po.Drive(ProfileDrive::kLongClosurePerMin);
    // A rate or tension the game set is the character's own base: the profile's state
    // terms add to it (its value minus its base, the character's override if it has one).
    const float rate = po.Drive(ProfileDrive::kBreathingRate);
    animation::BreathingDrives& br = breathing_drives_[i];
    br.rate_per_min =
        std::isnan(game.breathing_rate)
            ? rate
            : std::clamp(rate + game.breathing_rate - mood_.Base(i, breathing_rate), 4.0f, 40.0f);
    br.depth = std::clamp(game.breathing_depth * po.Drive(ProfileDrive::kBreathingDepth), 0.0f, 3.0f);
    const float grip = po.Drive(ProfileDrive::kGripTension);
    for (int h = 0; h < 2; ++h)
      grip_drives_[i].tension[h] =
          std::isnan(game.grip[h])
              ? grip
              : std::clamp(grip + game.grip[h] - mood_.Base(i, grip_tension), 0.0f, 1.0f);
    animation::IdleNoiseDrives& n = noise_drives_[i];
    n.amplitude = std::clamp(game.noise_amplitude * po.Drive(ProfileDrive::kHeadNoiseScale), 0.0f, 5.0f);
    n.frequency_scale = game.noise_frequency;
    n.face_amplitude = po.Drive(ProfileDrive::kFaceNoiseScale);
    animation::SaccadeDrives& w = gaze_.wander(i);
    w.saccades_per_min =
        std::clamp(game.wander_rate * po.Drive(ProfileDrive::kSaccadeRateScale), 0.0f, 240.0f);
    w.amplitude_scale =
        std::clamp(game.wander_amplitude * po.Drive(ProfileDrive::kSaccadeAmplitudeScale), 0.0f, 2.0f);
    GazeInput& gaze = gaze_.input(i);
    gaze.wander_pitch_offset = po.Drive(ProfileDrive::kGazePitchOffsetDeg) * kDeg;
    gaze.conversation = static_cast<uint8_t>(ai_[i].mode);
    grip_check_[i] = 1;
  }
}

void CharacterPool::WriteFace(uint32_t i, bool base) {
  using animation::MorphChannel;
  float* w = refs_[i].weights;
  const RigEntry& rig = *refs_[i].rig;
  const std::array<int32_t, animation::kMorphChannelCount>& at = rig.face_index;
  FaceRiders& r = riders_[i];
  // Every weight the rest of this function writes is rewritten from the riders each
  // frame, after the base: skipping the base when it is what it was leaves the same
  // weights. The riders are the profile output's, taken with the base.
  if (base) {
    const mood::ProfileOutput& po = mood_.output(i);
    for (int c = 0; c < animation::kMorphChannelCount; ++c) w[at[c]] = po.face[c];
    r.brow_inner_up = po.Face(MorphChannel::kBrowInnerUp);
    r.brow_down[0] = po.Face(MorphChannel::kBrowDownLeft);
    r.brow_down[1] = po.Face(MorphChannel::kBrowDownRight);
    r.smile[0] = po.Face(MorphChannel::kMouthSmileLeft);
    r.smile[1] = po.Face(MorphChannel::kMouthSmileRight);
    r.eye_blink[0] = po.Face(MorphChannel::kEyeBlinkLeft);
    r.eye_blink[1] = po.Face(MorphChannel::kEyeBlinkRight);
    r.eye_wide[0] = po.Face(MorphChannel::kEyeWideLeft);
    r.eye_wide[1] = po.Face(MorphChannel::kEyeWideRight);
    r.lid_baseline = po.Drive(mood::ProfileDrive::kEyelidBaseline);
    r.blink_suppression[0] = po.blink_suppression[0];
    r.blink_suppression[1] = po.blink_suppression[1];
  }
  auto index = [&](MorphChannel c) { return at[static_cast<int>(c)]; };
  auto add = [&](MorphChannel c, float mood, float v) { w[index(c)] = std::min(mood + v, 1.0f); };
  const IdleNoiseRows& noise = noise_rows_[i / kNoiseBlock];
  const auto n = [&, lane = i % kNoiseBlock](int row) { return noise.now[row][lane]; };
  add(MorphChannel::kBrowInnerUp, r.brow_inner_up, n(kNoiseBrowInnerUp));
  add(MorphChannel::kBrowDownLeft, r.brow_down[0], n(kNoiseBrowDownLeft));
  add(MorphChannel::kBrowDownRight, r.brow_down[1], n(kNoiseBrowDownRight));
  add(MorphChannel::kMouthSmileLeft, r.smile[0], n(kNoiseSmileLeft));
  add(MorphChannel::kMouthSmileRight, r.smile[1], n(kNoiseSmileRight));
  // The lids rest where mood and gaze put them (each lowers them independently); a blink
  // closes the rest of the way, attenuated by expressions that already close the eyes
  // (VRM's overrideBlink "blend"), and never past 1.
  const float blink[2] = {blink_left_[i], blink_right_[i]};
  const MorphChannel lids[2] = {MorphChannel::kEyeBlinkLeft, MorphChannel::kEyeBlinkRight};
  for (int e = 0; e < 2; ++e) {
    const float mood_lid = std::max(r.lid_baseline, r.eye_blink[e]);
    const float lid = 1.0f - (1.0f - gaze_.lid_down(i, e)) * (1.0f - mood_lid);
    w[index(lids[e])] = lid + (1.0f - lid) * blink[e] * (1.0f - r.blink_suppression[e]);
  }
  gaze_.WriteMorphs(i, rig.gaze, r.eye_wide, w);
}

void CharacterPool::RunRetarget(uint32_t i) {
  const RigEntry& rig = *refs_[i].rig;
  float* w = refs_[i].weights;
  float src[kSourceCount];
  for (int c = 0; c < animation::kMorphChannelCount; ++c) src[kSourceChannel + c] = w[rig.face_index[c]];
  const mood::AffectState& a = mood_.state(i);
  for (int e = 0; e < mood::kEmotionCount; ++e) src[kSourceEmotion + e] = a.emotion[e];
  src[kSourceFatigue] = a.fatigue;
  src[kSourcePain] = a.pain;
  src[kSourcePleasure] = a.effective_pleasure;
  src[kSourceArousal] = a.effective_arousal;
  src[kSourceDominance] = a.effective_dominance;
  constexpr float kToDeg = 57.29577951308232f;
  src[kSourceGazeYawDeg] = 0.5f * (gaze_.eye_yaw(i, 0) + gaze_.eye_yaw(i, 1)) * kToDeg;
  src[kSourceGazePitchDeg] = 0.5f * (gaze_.eye_pitch(i, 0) + gaze_.eye_pitch(i, 1)) * kToDeg;
  const float left = src[kSourceChannel + static_cast<int>(animation::MorphChannel::kEyeBlinkLeft)];
  const float right = src[kSourceChannel + static_cast<int>(animation::MorphChannel::kEyeBlinkRight)];
  const float both = std::min(left, right);
  src[kSourceBlink] = both;
  src[kSourceBlinkLeftOnly] = left - both;
  src[kSourceBlinkRightOnly] = right - both;
  rig.retarget.Run(src, w);
}

}  // namespace enliven::runtime

namespace enliven::runtime {
namespace {

// Reads channel `id` of one character (expression_channels.h's layout).
// Double because of `time`: as a float it would step by 7.8 ms after a day of play (the
// float spacing at 86400), and time-relative expressions would move unevenly.
double ReadChannel(const PoseBuffers& pose, const animation::BreathingOutput& breathing,
                   const float (&grip_tension)[2], double time, int32_t id) {
  const RigEntry& rig = *pose.rig;
  if (id < kMorphChannelBase) {
    const int32_t role = id / kBoneComponentCount;
    const auto component = static_cast<BoneComponent>(id % kBoneComponentCount);
    const int16_t slot = rig.body.slot[static_cast<size_t>(role)];
    // A role the rig lacks reads as rest: its scratch slot holds whatever was last
    // written to any unbound role.
    static const animation::Transform kRest{};
    if (slot == static_cast<int16_t>(pose.bone_count())) return ReadBoneComponent(kRest, component);
    const animation::Transform t = pose.Source(static_cast<uint32_t>(slot));
    return ReadBoneComponent(t, component);
  }
  if (id < kStateChannelBase)  // a channel the rig lacks reads its own slot
    return pose.weights[static_cast<size_t>(rig.face_index[static_cast<size_t>(id - kMorphChannelBase)])];
  switch (static_cast<StateChannel>(id - kStateChannelBase)) {
    case StateChannel::kTime: return time;
    case StateChannel::kBreathRate: return breathing.rate_per_min;
    case StateChannel::kBreathPhase: return breathing.phase;
    case StateChannel::kBreathLung: return breathing.lung;
    case StateChannel::kGripLeft: return grip_tension[0];
    case StateChannel::kGripRight: return grip_tension[1];
    case StateChannel::kCount: break;
  }
  return 0.0f;
}

void WriteChannel(PoseBuffers& pose, int32_t id, float value) {
  const RigEntry& rig = *pose.rig;
  if (id < kMorphChannelBase) {
    const int32_t role = id / kBoneComponentCount;
    const int16_t slot = rig.body.slot[static_cast<size_t>(role)];
    WriteBoneComponent(pose, static_cast<uint32_t>(slot),
                       static_cast<BoneComponent>(id % kBoneComponentCount), value);
  } else if (id < kStateChannelBase) {
    const int32_t slot = rig.face_index[static_cast<size_t>(id - kMorphChannelBase)];
    pose.weights[static_cast<size_t>(slot)] = std::clamp(value, 0.0f, 1.0f);
  }
}

// Puts the channels a set wrote back to rest, so that removing an expression does not
// leave its last value behind.
void ResetOutputs(PoseBuffers& pose, const animation::ExpressionSet& set) {
  for (int32_t id : set.outputs()) {
    if (id < kMorphChannelBase) {
      const int16_t slot = pose.rig->body.slot[static_cast<size_t>(id / kBoneComponentCount)];
      const auto c = static_cast<BoneComponent>(id % kBoneComponentCount);
      const float rest = c == BoneComponent::kScale || c == BoneComponent::kSx ||
                                 c == BoneComponent::kSy || c == BoneComponent::kSz
                             ? 1.0f
                             : 0.0f;
      WriteBoneComponent(pose, static_cast<uint32_t>(slot), c, rest);
    } else {
      WriteChannel(pose, id, 0.0f);
    }
  }
}

// The set writes a translation or scale of a bone that `pose` keeps at the shared rest.
bool NeedsMovableBones(const PoseBuffers& pose, const animation::ExpressionSet& set) {
  for (int32_t id : set.outputs()) {
    if (id >= kMorphChannelBase) continue;
    const auto c = static_cast<BoneComponent>(id % kBoneComponentCount);
    if (c == BoneComponent::kRotX || c == BoneComponent::kRotY || c == BoneComponent::kRotZ)
      continue;
    const int16_t slot = pose.rig->body.slot[static_cast<size_t>(id / kBoneComponentCount)];
    if (!pose.CanMove(static_cast<uint32_t>(slot))) return true;
  }
  return false;
}

}  // namespace

void CharacterPool::RunExpressions(uint32_t first, uint32_t count, uint32_t update_slot) {
  for (uint32_t i = first; i < first + count; ++i) {
    const uint32_t id = expression_set_[i];
    if (id == 0 || static_cast<Lod>(lod_[i]) == Lod::kOffScreen) continue;
    ExpressionSlot& slot = expression_sets_[id - 1];
    animation::ExpressionEvaluator& ev = *slot.evaluators[update_slot];
    PoseBuffers& pose = pose_[i];
    const float grip[2] = {grip_tension(i, 0), grip_tension(i, 1)};
    for (int32_t ch : slot.set->inputs())
      ev.input(ch)[0] = ReadChannel(pose, breathing_out_[i], grip, time_[i], ch);
    ev.Evaluate(1);
    for (int32_t ch : slot.set->outputs()) WriteChannel(pose, ch, ev.output(ch)[0]);
  }
}

// Expression-set ids: (generation << 8) | (slot + 1), like character handles.
constexpr uint32_t kSetSlotBits = 8;
constexpr uint32_t kSetSlotMask = (1u << kSetSlotBits) - 1;

uint32_t CharacterPool::AddExpressionSet(std::shared_ptr<const animation::ExpressionSet> set) {
  size_t k = 0;
  while (k < expression_sets_.size() && expression_sets_[k].set) ++k;
  if (k == expression_sets_.size() && k >= kMaxExpressionSets) return 0;
  ExpressionSlot slot;
  for (auto& ev : slot.evaluators) ev = std::make_unique<animation::ExpressionEvaluator>(set, 1);
  slot.set = std::move(set);
  if (k == expression_sets_.size()) {
    expression_sets_.push_back(std::move(slot));
  } else {
    slot.generation = expression_sets_[k].generation;
    expression_sets_[k] = std::move(slot);
  }
  return (expression_sets_[k].generation << kSetSlotBits) | static_cast<uint32_t>(k + 1);
}

uint32_t CharacterPool::ExpressionSlotOf(uint32_t id) const {
  const uint32_t k = (id & kSetSlotMask);
  if (k == 0 || k > expression_sets_.size()) return kInvalid;
  const ExpressionSlot& slot = expression_sets_[k - 1];
  if (!slot.set || slot.generation != (id >> kSetSlotBits)) return kInvalid;
  return k - 1;
}

bool CharacterPool::RemoveExpressionSet(uint32_t id) {
  const uint32_t k = ExpressionSlotOf(id);
  if (k == kInvalid) return false;
  for (uint32_t i = 0; i < size(); ++i)
    if (expression_set_[i] == k + 1) SetExpressions(i, 0);
  const uint32_t generation = (expression_sets_[k].generation + 1) & 0xFFFFFFu;
  expression_sets_[k] = ExpressionSlot{};
  expression_sets_[k].generation = generation;
  return true;
}

bool CharacterPool::SetExpressions(uint32_t dense, uint32_t id) {
  uint32_t slot_plus_one = 0;
  if (id != 0) {
    const uint32_t k = ExpressionSlotOf(id);
    if (k == kInvalid) return false;
    slot_plus_one = k + 1;
  }
  // A set that moves or scales a bone the body does not gets room for every bone's
  // translation and scale now (may throw bad_alloc, before anything changed), so its
  // frames never allocate.
  if (slot_plus_one != 0 &&
      NeedsMovableBones(pose_[dense], *expression_sets_[slot_plus_one - 1].set))
  {
    pose_[dense].MakeAllMovable();
    refs_[dense] = RefsOf(pose_[dense]);  // the translations and scales moved
  }
  const uint32_t old = expression_set_[dense];
  if (old != 0 && old != slot_plus_one) {
    ResetOutputs(pose_[dense], *expression_sets_[old - 1].set);
    face_stale_[dense] = 1;
    TouchPose(dense);
  }
  expression_set_[dense] = slot_plus_one;
  return true;
}

}  // namespace enliven::runtime
