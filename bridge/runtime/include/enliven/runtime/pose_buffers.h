// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// What a frame writes per character, declared apart from the stages that write it: the
// body, gaze, face and expression stages meet only here (and in the controller outputs the
// pool hands each of them), never in each other's state.

#include <cstdint>
#include <memory>
#include <vector>

#include "enliven/animation/channels.h"
#include "enliven/animation/transform.h"
#include "enliven/runtime/allocator.h"

namespace enliven::runtime {

struct RigEntry;

/// A character's output buffers, allocated once at creation.
struct PoseBuffers {
  template <typename T>
  using Vec = std::vector<T, HookAllocator<T>>;

  std::shared_ptr<const RigEntry> rig;
  /// The rig's morph weights, then one slot per face channel the rig lacks (RigEntry::
  /// face_index), then one scratch slot.
  Vec<float> weights;
  /// Each driven bone's offset from rest (+ 1 scratch slot), by part: a frame rotates a few
  /// bones and moves or scales fewer, and a part kept with its kind packs the bones a frame
  /// writes into fewer cache lines (30 finger rotations in 8 lines, not 19). offset() and
  /// SetOffset() give and take a whole Transform.
  Vec<glm::quat> rotations;
  Vec<glm::vec3> translations;
  Vec<glm::vec3> scales;
  /// Bone poses the engine fed in (as offsets from rest), per driven bone; expressions
  /// read them instead of Enliven's own where `has_input` is set. Both stay empty (no
  /// memory) until the engine first feeds one (EnsureInputs): most characters never do.
  Vec<animation::Transform> inputs;
  Vec<uint8_t> has_input;

  explicit PoseBuffers(const Hooks* h)
      : weights(HookAllocator<float>(h)),
        rotations(HookAllocator<glm::quat>(h)),
        translations(HookAllocator<glm::vec3>(h)),
        scales(HookAllocator<glm::vec3>(h)),
        inputs(HookAllocator<animation::Transform>(h)),
        has_input(HookAllocator<uint8_t>(h)) {}
  uint32_t morph_count() const {
    return static_cast<uint32_t>(weights.size()) - 1u - animation::kMorphChannelCount;
  }
  uint32_t bone_count() const { return static_cast<uint32_t>(rotations.size() - 1); }
  /// Room for `bones` driven bones (and the scratch slot), all at rest (may throw bad_alloc).
  void AssignBones(size_t bones) {
    const animation::Transform rest;
    rotations.assign(bones + 1, rest.rotation);
    translations.assign(bones + 1, rest.translation);
    scales.assign(bones + 1, rest.scale);
  }
  /// Bone `slot`'s offset from rest.
  animation::Transform offset(uint32_t slot) const {
    return {translations[slot], rotations[slot], scales[slot]};
  }
  void SetOffset(uint32_t slot, const animation::Transform& t) {
    translations[slot] = t.translation;
    rotations[slot] = t.rotation;
    scales[slot] = t.scale;
  }
  /// The engine fed bone `slot`'s pose.
  bool HasInput(uint32_t slot) const { return !has_input.empty() && has_input[slot] != 0; }
  /// The pose the expressions read for bone `slot`: the engine's where it fed one.
  animation::Transform Source(uint32_t slot) const {
    return HasInput(slot) ? inputs[slot] : offset(slot);
  }
  /// Makes room for the engine's poses (once; may throw bad_alloc).
  void EnsureInputs() {
    if (!inputs.empty()) return;
    inputs.assign(rotations.size(), animation::Transform{});
    has_input.assign(rotations.size(), 0);
  }
};

/// How much of a character's pose an update writes (set by the engine per character, e.g.
/// from its distance to the camera). Every tier advances the whole state (blinks,
/// breathing, mood, gaze timing), so a character that comes back keeps its rhythm.
enum class Lod : uint8_t {
  kFull = 0,
  kNoFingers = 1,  ///< No finger curls (they rest); the eyes converge at the idle distance.
  kFaceOnly = 2,   ///< Face weights, eyes, head and neck; the body's bones rest.
  kOffScreen = 3,  ///< State advances; no pose is written (the last one stays).
};
inline constexpr uint8_t kLodCount = 4;

}  // namespace enliven::runtime
