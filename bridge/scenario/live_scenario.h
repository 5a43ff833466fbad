// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// A scenario's world made through the public C API and played frame by frame: the context,
// its profiles, rigs and characters, every timeline event as it comes due, moving targets
// (paths, another character's eyes, awareness radii). The runner records it (runner.h);
// the live viewer shows it and lets a page steer it on top, so both play exactly the same
// thing. What an event's call refuses is kept as an event failure, not a crash.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "scenario.h"
#include "trace.h"

namespace enliven::scenario {

/// An event that did not do what the scenario said (a refused call, a reload that loaded
/// though it was expected to fail or the other way round).
struct EventFailure {
  std::string pointer;  ///< "/timeline/3".
  double at = 0;
  std::string who;
  std::string message;
};

/// A character's root placement as given to enl_character_set_world_transform:
/// translate * rotate `yaw_deg` about +Y * uniform `scale`, column-major.
void PlacementMatrix(const std::array<float, 3>& position, float yaw_deg, float scale, float m[16]);

class LiveScenario {
 public:
  struct Character {
    enl_character handle{};
    enl_rig rig{};
    RigInfo rig_info;
    /// What the scenario (or a caller through the setters below) told the character.
    FrameInputs inputs;
    int32_t lod = ENL_LOD_FULL;
    std::array<float, 3> position{0, 0, 0};
    float yaw_deg = 0, scale = 1;
    /// The eyes' midpoint as the C API reported it after the last update (what relative
    /// targets, awareness radii and character targets use).
    float eyes[3] = {0, 0, 0};
    /// The root placement last given to the C API (PlacementMatrix of the three above).
    float world[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const Event* moving_target = nullptr;  ///< A path or another character's eyes.
    int32_t target_character = -1;
    double move_start = 0;  ///< When the moving target's event began.
  };

  LiveScenario() = default;
  LiveScenario(const LiveScenario&) = delete;
  LiveScenario& operator=(const LiveScenario&) = delete;
  ~LiveScenario();

  /// Makes the context, profiles, rigs and characters of `scenario`, which must outlive
  /// this. No update runs yet: each character is at its rest pose. False with `*error`
  /// (a model, profile or expression set refused, a gaze desc out of limits).
  bool Load(const Scenario& scenario, std::string* error);
  /// The first pose: an update of dt 0, which evaluates without advancing time.
  bool Start(std::string* error);
  /// One frame: the timeline's events due by now, the moving targets, then an update of
  /// `dt` seconds. False with `*error` when the update fails.
  bool Step(float dt, std::string* error);

  enl_context* context() const { return context_; }
  double now() const { return now_; }
  /// In scenario order; those made so far when Load failed part way.
  const std::vector<Character>& characters() const { return characters_; }
  const std::vector<enl_character>& handles() const { return handles_; }
  /// -1 when no character has that id.
  int32_t Index(const std::string& id) const;

  const std::vector<EventFailure>& event_failures() const { return event_failures_; }
  size_t events_applied() const { return events_applied_; }

  // Through the C API and into the character's inputs: what the timeline's events set, and
  // a caller steering the scene (the viewer's page) too. Each returns the C API's result.
  enl_result SetState(size_t i, int32_t state, float value);
  enl_result SetEmotion(size_t i, int32_t emotion, float value);
  enl_result SetConversation(size_t i, int32_t mode);
  enl_result SetLod(size_t i, int32_t lod);
  /// Replaces any target, the timeline's moving one included; null clears it.
  enl_result SetTarget(size_t i, const float* point);

 private:
  bool Fail(std::string* error, const std::string& message);
  bool MakeCharacter(const CharacterSpec& spec, std::map<std::pair<std::string, std::string>, enl_rig>* rigs,
                     std::string* error);
  bool Place(Character& c);
  void Snapshot();
  void Apply(const Event& e);
  bool ApplyTo(const Event& e, int32_t index, Character& c, std::string* message);
  void RelativeTarget(const Event& e, const Character& c, float out[3]) const;
  bool FeedBones(const Event& e, Character& c, std::string* message);
  bool Reload(const Event& e, std::string* message);
  void MoveTargets();
  void EventFailed(const Event& e, const std::string& who, const std::string& message);

  const Scenario* scenario_ = nullptr;
  enl_context* context_ = nullptr;
  std::map<std::string, enl_profile> profiles_;
  std::vector<Character> characters_;
  std::vector<enl_character> handles_;
  size_t next_event_ = 0;
  double now_ = 0;
  std::vector<EventFailure> event_failures_;
  size_t events_applied_ = 0;
};

}  // namespace enliven::scenario
