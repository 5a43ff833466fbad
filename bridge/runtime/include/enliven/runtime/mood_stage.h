// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The mood of a range of characters, one frame: the AI's targets -> smoothed affect
// (mood/affect.h) -> the character's profile (mood/profile.h) -> face channels and drive
// values. A character's profile output is recomputed only when its affect has moved
// (more than kProfileInputEpsilon on any input) or its profile changed, so a crowd at
// rest costs the affect step alone.
//
// Profiles live in a context-wide table; slot 0 is the built-in default profile and
// cannot be removed. Replacing a slot's profile (hot reload) is seen by every character
// on it at its next update.

#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "enliven/mood/affect.h"
#include "enliven/mood/profile.h"
#include "enliven/runtime/allocator.h"

namespace enliven::runtime {

/// Profile outputs change by less than a curve's slope times this when skipped.
inline constexpr float kProfileInputEpsilon = 1e-4f;

/// Drive values the game set through the C API, before the profile modulates them.
/// NaN: not set, the profile's value is used as is.
struct GameDrives {
  float breathing_rate = NAN;  ///< Breaths/min; the profile's state terms add to it.
  float breathing_depth = 1.0f;
  float grip[2] = {NAN, NAN};  ///< Per hand; the profile's state terms add to it.
  float noise_amplitude = 1.0f;  ///< The profile's head/face noise scales multiply it.
  float noise_frequency = 1.0f;
  float wander_rate = 60.0f;  ///< Saccades/min; the profile's scale multiplies it.
  float wander_amplitude = 1.0f;
};

class ProfileTable {
 public:
  static constexpr uint32_t kMaxProfiles = 256;
  ProfileTable();

  /// Returns the new id (never 0: 0 is the built-in profile), 0 when full.
  uint32_t Add(std::shared_ptr<const mood::Profile> profile);
  /// The slot of an id (0 for the default profile), or -1 when not alive.
  int32_t Slot(uint32_t id) const;
  void Replace(int32_t slot, std::shared_ptr<const mood::Profile> profile);
  void Remove(int32_t slot);
  const mood::Profile& at(uint32_t slot) const { return *slots_[slot].profile; }
  /// Bumped by Replace and Remove, so characters know to re-evaluate.
  uint32_t version(uint32_t slot) const { return slots_[slot].version; }

 private:
  struct Entry {
    uint32_t generation = 0;
    uint32_t version = 0;
    std::shared_ptr<const mood::Profile> profile;
  };
  std::vector<Entry> slots_;
};

class MoodStage {
 public:
  template <typename T>
  using Vec = std::vector<T, HookAllocator<T>>;

  explicit MoodStage(const Hooks* hooks);
  void Reserve(uint32_t capacity);
  void Push();
  void SwapRemove(uint32_t i);

  mood::AffectParams& params() { return params_; }
  const mood::AffectParams& params() const { return params_; }
  ProfileTable& profiles() { return profiles_; }
  const ProfileTable& profiles() const { return profiles_; }

  /// Handing them out for writing wakes a settled affect (it checks them at its next Run).
  mood::AffectTargets& targets(uint32_t i) {
    targets_changed_[i] = 1;
    return targets_[i];
  }
  const mood::AffectTargets& targets(uint32_t i) const { return targets_[i]; }
  const mood::AffectState& state(uint32_t i) const { return state_[i]; }
  /// The game's drives; handing them out for writing marks them changed (game_changed).
  GameDrives& game(uint32_t i) {
    game_changed_[i] = 1;
    return game_[i];
  }
  const GameDrives& game(uint32_t i) const { return game_[i]; }
  const mood::ProfileOutput& output(uint32_t i) const { return output_[i]; }
  /// Whether the last Run re-evaluated character i's profile output (it may have changed).
  bool output_changed(uint32_t i) const { return output_changed_[i] != 0; }
  /// Whether game(i) was handed out for writing since ClearGameChanged(i) (or creation).
  bool game_changed(uint32_t i) const { return game_changed_[i] != 0; }
  void ClearGameChanged(uint32_t i) { game_changed_[i] = 0; }

  uint32_t profile_slot(uint32_t i) const { return profile_[i]; }
  void SetProfileSlot(uint32_t i, uint32_t slot);
  /// Moves every character on `slot` to the default profile (before the slot goes).
  void ResetSlot(uint32_t slot);
  /// The base of `output` for character i: its override if it has one, else the profile's.
  float Base(uint32_t i, int output) const;
  /// The character's overrides, made on first use. May throw bad_alloc.
  mood::ProfileOverrides& overrides(uint32_t i);
  void ClearOverrides(uint32_t i);

  /// One frame for [first, first + count). Never allocates.
  void Run(uint32_t first, uint32_t count, float dt);

 private:
  const Hooks* hooks_;
  mood::AffectParams params_;
  ProfileTable profiles_;
  Vec<mood::AffectTargets> targets_;
  Vec<mood::AffectState> state_;
  Vec<mood::AffectState> evaluated_;  ///< The state the output was computed from.
  Vec<uint32_t> profile_;             ///< Slot in profiles_.
  Vec<uint32_t> profile_version_;     ///< Its version when evaluated; ~0: re-evaluate.
  Vec<std::shared_ptr<mood::ProfileOverrides>> overrides_;
  Vec<GameDrives> game_;
  Vec<uint8_t> game_changed_;
  Vec<mood::ProfileOutput> output_;
  Vec<uint8_t> output_changed_;
  Vec<uint8_t> settled_;  ///< The affect is at its targets (mood::AffectSettled) ...
  Vec<uint8_t> targets_changed_;  ///< ... and they were not handed out since: it still is.
};

}  // namespace enliven::runtime
