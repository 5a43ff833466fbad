// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/mood_stage.h"

#include <algorithm>

namespace enliven::runtime {
namespace {

constexpr uint32_t kSlotBits = 8;
constexpr uint32_t kSlotMask = (1u << kSlotBits) - 1;
constexpr uint32_t kStale = 0xFFFFFFFFu;

template <typename V>
void Remove(V& v, uint32_t i) {
  if (i + 1 != v.size()) v[i] = std::move(v.back());
  v.pop_back();
}

// The inputs a profile reads, as one array, to see whether they moved.
void Inputs(const mood::AffectState& s, float out[mood::kProfileInputCount]) {
  out[0] = s.fatigue;
  out[1] = s.pain;
  out[2] = s.effective_pleasure;
  out[3] = s.effective_arousal;
  out[4] = s.effective_dominance;
  for (int e = 0; e < mood::kEmotionCount; ++e) out[5 + e] = s.emotion[e];
}
static_assert(mood::kProfileInputCount == 5 + mood::kEmotionCount);

bool Moved(const mood::AffectState& a, const mood::AffectState& b) {
  float x[mood::kProfileInputCount], y[mood::kProfileInputCount];
  Inputs(a, x);
  Inputs(b, y);
  float d = 0.0f;
  for (int k = 0; k < mood::kProfileInputCount; ++k) d = std::max(d, std::fabs(x[k] - y[k]));
  return d > kProfileInputEpsilon;
}

}  // namespace

ProfileTable::ProfileTable() {
  slots_.reserve(kMaxProfiles);
  Entry builtin;
  builtin.profile = std::shared_ptr<const mood::Profile>(&mood::DefaultProfile(),
                                                         [](const mood::Profile*) {});
  slots_.push_back(std::move(builtin));
}

uint32_t ProfileTable::Add(std::shared_ptr<const mood::Profile> profile) {
  size_t k = 1;
  while (k < slots_.size() && slots_[k].profile) ++k;
  if (k == slots_.size()) {
    if (k >= kMaxProfiles) return 0;
    slots_.push_back(Entry{});
  }
  slots_[k].profile = std::move(profile);
  slots_[k].version += 1;
  return (slots_[k].generation << kSlotBits) | static_cast<uint32_t>(k);
}

int32_t ProfileTable::Slot(uint32_t id) const {
  if (id == 0) return 0;
  const uint32_t k = id & kSlotMask;
  if (k == 0 || k >= slots_.size() || !slots_[k].profile ||
      slots_[k].generation != (id >> kSlotBits))
    return -1;
  return static_cast<int32_t>(k);
}

void ProfileTable::Replace(int32_t slot, std::shared_ptr<const mood::Profile> profile) {
  slots_[static_cast<size_t>(slot)].profile = std::move(profile);
  slots_[static_cast<size_t>(slot)].version += 1;
}

void ProfileTable::Remove(int32_t slot) {
  Entry& e = slots_[static_cast<size_t>(slot)];
  e.profile.reset();
  e.generation = (e.generation + 1) & 0xFFFFFFu;
  e.version += 1;
}

MoodStage::MoodStage(const Hooks* h)
    : hooks_(h),
      targets_(HookAllocator<mood::AffectTargets>(h)),
      state_(HookAllocator<mood::AffectState>(h)),
      evaluated_(HookAllocator<mood::AffectState>(h)),
      profile_(HookAllocator<uint32_t>(h)),
      profile_version_(HookAllocator<uint32_t>(h)),
      overrides_(HookAllocator<std::shared_ptr<mood::ProfileOverrides>>(h)),
      game_(HookAllocator<GameDrives>(h)),
      game_changed_(HookAllocator<uint8_t>(h)),
      output_(HookAllocator<mood::ProfileOutput>(h)),
      output_changed_(HookAllocator<uint8_t>(h)),
      settled_(HookAllocator<uint8_t>(h)),
      targets_changed_(HookAllocator<uint8_t>(h)) {}

void MoodStage::Reserve(uint32_t n) {
  targets_.reserve(n);
  state_.reserve(n);
  evaluated_.reserve(n);
  profile_.reserve(n);
  profile_version_.reserve(n);
  overrides_.reserve(n);
  game_.reserve(n);
  game_changed_.reserve(n);
  output_.reserve(n);
  output_changed_.reserve(n);
  settled_.reserve(n);
  targets_changed_.reserve(n);
}

void MoodStage::Push() {
  targets_.push_back(mood::AffectTargets{});
  state_.push_back(mood::MakeAffectState(mood::AffectTargets{}));
  evaluated_.push_back(state_.back());
  profile_.push_back(0);
  profile_version_.push_back(kStale);
  overrides_.push_back(nullptr);
  game_.push_back(GameDrives{});
  game_changed_.push_back(1);
  // Evaluated once now, so that the first frame's drives are the profile's.
  mood::ProfileOutput out{};
  const mood::AffectState* s = &state_.back();
  mood::ProfileJob{&profiles_.at(0), std::span<const mood::AffectState>(s, 1),
                   std::span<mood::ProfileOutput>(&out, 1), {}}
      .Run();
  output_.push_back(out);
  output_changed_.push_back(1);
  settled_.push_back(0);
  targets_changed_.push_back(1);
}

void MoodStage::SwapRemove(uint32_t i) {
  Remove(targets_, i);
  Remove(state_, i);
  Remove(evaluated_, i);
  Remove(profile_, i);
  Remove(profile_version_, i);
  Remove(overrides_, i);
  Remove(game_, i);
  Remove(game_changed_, i);
  Remove(output_, i);
  Remove(output_changed_, i);
  Remove(settled_, i);
  Remove(targets_changed_, i);
}

void MoodStage::SetProfileSlot(uint32_t i, uint32_t slot) {
  profile_[i] = slot;
  profile_version_[i] = kStale;
  // Overrides are the previous profile's entries by output; they stay (they name outputs,
  // which every profile has).
}

void MoodStage::ResetSlot(uint32_t slot) {
  for (uint32_t i = 0; i < profile_.size(); ++i)
    if (profile_[i] == slot) SetProfileSlot(i, 0);
}

mood::ProfileOverrides& MoodStage::overrides(uint32_t i) {
  if (!overrides_[i])
    overrides_[i] = std::allocate_shared<mood::ProfileOverrides>(
        HookAllocator<mood::ProfileOverrides>(hooks_));
  profile_version_[i] = kStale;
  return *overrides_[i];
}

float MoodStage::Base(uint32_t i, int output) const {
  if (const mood::ProfileOverrides* o = overrides_[i].get()) {
    for (int k = 0; k < o->base_count; ++k)
      if (o->base[k].output == output) return o->base[k].value;
  }
  return profiles_.at(profile_[i]).base(output);
}

void MoodStage::ClearOverrides(uint32_t i) {
  if (overrides_[i]) overrides_[i]->Clear();
  profile_version_[i] = kStale;
}

void MoodStage::Run(uint32_t first, uint32_t count, float dt) {
  // Only the characters whose affect still moves are integrated, in runs of neighbours
  // (a crowd at rest mostly skips the job; one whose mood changes runs it as before).
  auto integrate = [&](uint32_t begin, uint32_t end) {
    if (begin == end) return;
    mood::AffectJob{dt, &params_,
                    std::span<const mood::AffectTargets>(targets_.data() + begin, end - begin),
                    std::span<mood::AffectState>(state_.data() + begin, end - begin)}
        .Run();
  };
  uint32_t run = first;
  for (uint32_t i = first; i < first + count; ++i) {
    // Only this stage writes the state, and not while it is settled: with the same
    // targets it still is (a flag instead of the check's 13 clamps).
    if (!settled_[i] || targets_changed_[i]) {
      settled_[i] = mood::AffectSettled(targets_[i], state_[i]) ? 1 : 0;
      targets_changed_[i] = 0;
    }
    if (settled_[i]) {
      integrate(run, i);
      run = i + 1;
    }
  }
  integrate(run, first + count);
  // The profile of each character whose state moved (or whose profile changed), for runs
  // of neighbours on one profile at once (ProfileJob takes four characters a step); a
  // character with overrides alone.
  for (uint32_t i = first; i < first + count; ++i) {
    const uint32_t version = profiles_.version(profile_[i]);
    const bool due =
        profile_version_[i] != version || (!settled_[i] && Moved(state_[i], evaluated_[i]));
    output_changed_[i] = due ? 1 : 0;
  }
  auto evaluate = [&](uint32_t b, uint32_t e) {
    const mood::ProfileOverrides* o = overrides_[b].get();
    mood::ProfileJob job{&profiles_.at(profile_[b]),
                         std::span<const mood::AffectState>(state_.data() + b, e - b),
                         std::span<mood::ProfileOutput>(output_.data() + b, e - b),
                         o ? std::span<const mood::ProfileOverrides* const>(&o, 1)
                           : std::span<const mood::ProfileOverrides* const>()};
    if (!job.Run()) return;  // overrides that do not fit: keep the last output
    const uint32_t version = profiles_.version(profile_[b]);
    for (uint32_t i = b; i < e; ++i) {
      evaluated_[i] = state_[i];
      profile_version_[i] = version;
    }
  };
  uint32_t i = first;
  while (i < first + count) {
    if (!output_changed_[i]) {
      ++i;
      continue;
    }
    uint32_t j = i + 1;
    if (!overrides_[i])
      while (j < first + count && output_changed_[j] && !overrides_[j] &&
             profile_[j] == profile_[i])
        ++j;
    evaluate(i, j);
    i = j;
  }
}

}  // namespace enliven::runtime
