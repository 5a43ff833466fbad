// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// What a frame writes per character, declared apart from the stages that write it: the
// body, gaze, face and expression stages meet only here (and in the controller outputs the
// pool hands each of them), never in each other's state.

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <memory>
#include <vector>

#include "enliven/animation/channels.h"
#include "enliven/animation/transform.h"
#include "enliven/runtime/allocator.h"

namespace enliven::runtime {

struct RigEntry;

/// Which of a rig's bone slots can carry a translation or a scale: a frame rotates many
/// bones (the fingers, the gaze chain) but moves two (the shoulders' breathing lift) and
/// scales one (the breastbone), so the pose keeps translations and scales only for those
/// (and the scratch slot), with one shared entry at rest for every other slot: 5 entries
/// of 24 bytes where one per bone took 936 bytes on the built-in rig. Built with the rig
/// (body_pose.h), shared by its characters.
struct MoveTable {
  /// Entry per slot (the driven bones, then the scratch slot); `count` for "at rest".
  std::vector<uint16_t> index;
  uint16_t count = 0;  ///< Entries that can move; entry `count` is the shared rest.
};

/// A character's output buffers, allocated once at creation.
struct PoseBuffers {
  template <typename T>
  using Vec = std::vector<T, HookAllocator<T>>;

  std::shared_ptr<const RigEntry> rig;
  /// The rig's morph weights, then one slot per face channel the rig lacks (RigEntry::
  /// face_index), then one scratch slot.
  Vec<float> weights;
  /// Each driven bone's rotation from rest (+ 1 scratch slot), by part: a part kept with
  /// its kind packs the bones a frame writes into fewer cache lines (30 finger rotations
  /// in 8 lines, not 19). offset() and SetOffset() give and take a whole Transform.
  Vec<glm::quat> rotations;
  /// Translations and scales per move entry (MoveTable; translation() and scale() read
  /// them by slot). An expression set that moves or scales other bones makes every slot
  /// movable first (MakeAllMovable, when it is given to the character), so a frame never
  /// allocates.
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
        has_input(HookAllocator<uint8_t>(h)),
        own_moves_(HookAllocator<uint16_t>(h)) {}
  uint32_t morph_count() const {
    return static_cast<uint32_t>(weights.size()) - 1u - animation::kMorphChannelCount;
  }
  uint32_t bone_count() const { return static_cast<uint32_t>(rotations.size() - 1); }
  /// Room for `bones` driven bones (and the scratch slot), all at rest, translations and
  /// scales for the slots `moves` lets move (may throw bad_alloc). `moves` must outlive
  /// the buffers (it is the rig's, which `rig` holds).
  void AssignBones(size_t bones, const MoveTable& moves) {
    const animation::Transform rest;
    rotations.assign(bones + 1, rest.rotation);
    translations.assign(moves.count + 1u, rest.translation);
    scales.assign(moves.count + 1u, rest.scale);
    moves_ = moves.index.data();
    rest_move_ = moves.count;
    own_moves_.clear();
  }
  /// Every slot gets its own translation and scale (once; may throw bad_alloc, and then
  /// nothing changed). The entries that could move before keep their index and value.
  /// The translations and scales move: refresh any PoseRefs of these buffers.
  void MakeAllMovable() {
    if (AllMovable()) return;
    const uint32_t slots = static_cast<uint32_t>(rotations.size());
    Vec<uint16_t> index(moves_, moves_ + slots, own_moves_.get_allocator());
    uint32_t next = rest_move_;
    for (uint16_t& m : index)
      if (m == rest_move_) m = static_cast<uint16_t>(next++);
    const animation::Transform rest;
    // (The old rest entry is now a slot's, at rest.)
    Vec<glm::vec3> t(next, rest.translation, translations.get_allocator());
    Vec<glm::vec3> s(next, rest.scale, scales.get_allocator());
    std::copy(translations.begin(), translations.end(), t.begin());
    std::copy(scales.begin(), scales.end(), s.begin());
    // Nothing below throws.
    translations.swap(t);
    scales.swap(s);
    own_moves_.swap(index);
    moves_ = nullptr;
  }
  bool AllMovable() const { return moves_ == nullptr; }
  /// Bone `slot` has a translation and scale of its own (else it reads the shared rest).
  bool CanMove(uint32_t slot) const { return MoveOf(slot) != rest_move_ || AllMovable(); }
  /// The entry of translations and scales that slot `slot` reads.
  uint32_t MoveOf(uint32_t slot) const { return moves_ ? moves_[slot] : own_moves_[slot]; }
  glm::vec3 translation(uint32_t slot) const { return translations[MoveOf(slot)]; }
  glm::vec3 scale(uint32_t slot) const { return scales[MoveOf(slot)]; }
  /// Writable translation and scale of a slot that CanMove.
  glm::vec3& translation_at(uint32_t slot) { return translations[CheckedMove(slot)]; }
  glm::vec3& scale_at(uint32_t slot) { return scales[CheckedMove(slot)]; }
  /// Bone `slot`'s offset from rest.
  animation::Transform offset(uint32_t slot) const {
    const uint32_t m = MoveOf(slot);
    return {translations[m], rotations[slot], scales[m]};
  }
  /// Sets bone `slot`'s offset; a slot that cannot move takes only the rotation (its
  /// translation and scale must be at rest: the shared entry stays so).
  void SetOffset(uint32_t slot, const animation::Transform& t) {
    rotations[slot] = t.rotation;
    if (!CanMove(slot)) {
      assert(t.translation == animation::Transform{}.translation &&
             t.scale == animation::Transform{}.scale);
      return;
    }
    const uint32_t m = MoveOf(slot);
    translations[m] = t.translation;
    scales[m] = t.scale;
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

 private:
  uint32_t CheckedMove(uint32_t slot) const {
    assert(CanMove(slot));
    return MoveOf(slot);
  }
  const uint16_t* moves_ = nullptr;  ///< The rig's MoveTable::index; null: own_moves_.
  uint16_t rest_move_ = 0;           ///< The shared rest entry (while moves_ is set).
  Vec<uint16_t> own_moves_;          ///< After MakeAllMovable: an entry for every slot.
};

/// Where a character's pose buffers are, for the stages that write them every frame: 40
/// bytes per character in one array of the pool. Reached through PoseBuffers they cost a
/// read of its 256-byte header first, and past the caches (BM_Stage/1/100000), with dozens
/// of per-character arrays swept at once, that read waited on memory. Valid until the
/// buffers are reallocated (only at creation and in MakeAllMovable, which refresh it).
struct PoseRefs {
  const RigEntry* rig = nullptr;
  float* weights = nullptr;
  glm::quat* rotations = nullptr;
  glm::vec3* translations = nullptr;  ///< By move entry (PoseBuffers::MoveOf), as there.
  glm::vec3* scales = nullptr;
};
inline PoseRefs RefsOf(PoseBuffers& p) {
  return {p.rig.get(), p.weights.data(), p.rotations.data(), p.translations.data(),
          p.scales.data()};
}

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
