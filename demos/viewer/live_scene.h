// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The scene the live viewer shows: a scenario file's characters (bridge/scenario) made
// through the C API, advanced frame by frame, their timeline played as it comes due, and
// steered by the page's controls on top. Expectations are not checked (that is `enliven
// scenario`). Not thread safe: the server holds one lock around every call.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "enliven/enliven.h"
#include "scenario.h"

namespace viewer {

struct LiveCharacter {
  std::string id;
  enl_character handle{};
  enl_rig rig{};
  size_t model_index = 0;          ///< Into LiveScene::ModelFiles().
  std::array<float, 3> position{0, 0, 0};
  float yaw_deg = 0;
  float scale = 1;
  // What the page set, echoed in every pose so that its controls show the truth.
  float state[5] = {0, 0, 0, 0, 0};
  float emotion[ENL_EMOTION_COUNT] = {};
  int32_t conversation = ENL_CONVERSATION_IDLE;
  int32_t lod = ENL_LOD_FULL;
  bool has_target = false;
  float target[3] = {0, 0, 0};
  int follow = -1;  ///< A timeline target on another character's eyes: its index.
};

class LiveScene {
 public:
  ~LiveScene();
  /// Makes the context and characters, and bakes each distinct rig's rest pose into a GLB
  /// under `cache_dir` (the page loads those: the built-in character has no file of its
  /// own, and a .gltf's external buffers come embedded). False with `*error`.
  bool Load(const enliven::scenario::Scenario& scenario, const std::string& cache_dir,
            std::string* error);

  /// One frame of `dt` seconds; measures enl_context_update.
  bool Step(float dt, std::string* error);

  /// The page's control post: {"id": "a", "fatigue": 0.5, "emotions": {"joy": 1},
  /// "conversation": "listening", "lod": 2, "target": [x, y, z] | null, "blink": true,
  /// "still": true}. Unknown keys are refused, so a typo in the page shows.
  bool Control(const nlohmann::json& body, std::string* error);

  nlohmann::json SceneJson() const;  ///< Characters, their models, morph and bone names.
  nlohmann::json PoseJson() const;   ///< This frame: weights, bone rotations, cost.

  const std::vector<std::string>& ModelFiles() const { return model_files_; }
  uint64_t frame() const { return frame_; }

 private:
  LiveCharacter* Find(const std::string& id);
  /// Plays the timeline's events due by `until` seconds; what the viewer cannot play
  /// (target paths, bones, profiles...) is said once on stderr and skipped.
  void PlayTimeline(double until);
  void ApplyEvent(const enliven::scenario::Event& e, LiveCharacter& c);

  std::vector<enliven::scenario::Event> timeline_;
  size_t next_event_ = 0;

  enl_context* context_ = nullptr;
  std::vector<LiveCharacter> characters_;
  std::vector<std::string> model_files_;  ///< Baked GLBs, one per distinct rig.
  uint64_t frame_ = 0;
  double time_ = 0;
  int64_t update_ns_ = 0;       ///< enl_context_update of the last frame.
  double update_ns_mean_ = 0;   ///< Exponential mean over about 60 frames.
};

}  // namespace viewer
