// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The scene the live viewer shows: a scenario file played by bridge/scenario's
// LiveScenario, exactly as `enliven scenario` plays it (profiles, expressions, every kind
// of timeline event, moving targets), frame by frame at the viewer's rate, and steered by
// the page's controls on top. Expectations are not checked (that is `enliven scenario`).
// Not thread safe: the server holds one lock around every call.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control.h"
#include "live_scenario.h"

namespace viewer {

class LiveScene {
 public:
  /// Plays `scenario`, which must outlive this, and bakes each distinct rig's rest pose
  /// into a GLB under `cache_dir` (the page loads those: the built-in character has no file
  /// of its own, and a .gltf's external buffers come embedded); an empty `cache_dir` bakes
  /// nothing (ModelFiles() stays empty and SceneJson's model URLs are null: the tests
  /// and the fuzz target). False with `*error`.
  bool Load(const enliven::scenario::Scenario& scenario, const std::string& cache_dir,
            std::string* error);

  /// One frame of `dt` seconds; measures its enl_context_update.
  bool Step(float dt, std::string* error);

  /// Applies a checked control post (control.h). False with `*error`, and nothing changed,
  /// when it names no character.
  bool Control(const ControlRequest& request, std::string* error);

  nlohmann::json SceneJson() const;  ///< Characters, their models, morph and bone names.
  /// This frame: each character's weights and bones (LOCAL rotation, translation, scale),
  /// what it was told, the frame's cost.
  nlohmann::json PoseJson() const;

  const std::vector<std::string>& ModelFiles() const { return model_files_; }
  uint64_t frame() const { return frame_; }
  const enliven::scenario::LiveScenario& live() const { return live_; }

 private:
  const enliven::scenario::Scenario* scenario_ = nullptr;
  enliven::scenario::LiveScenario live_;
  std::vector<size_t> model_index_;       ///< By character, into model_files_.
  std::vector<std::string> model_files_;  ///< Baked GLBs, one per distinct rig.
  uint64_t frame_ = 0;
  int64_t update_ns_ = 0;      ///< The last frame's Step.
  double update_ns_mean_ = 0;  ///< Exponential mean over about 60 frames.
};

}  // namespace viewer
