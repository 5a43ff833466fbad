// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Runs a scenario through the public C API: makes the context, profiles, rigs and
// characters it names, plays its timeline frame by frame and records every character's
// pose (trace.h). What an event's call refuses is kept as an event failure, not a crash.

#include <array>
#include <functional>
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

struct RunResult {
  Trace trace;
  std::vector<EventFailure> event_failures;
  size_t events_applied = 0;
  size_t frames = 0;  ///< Updates run.
};

struct RunOptions {
  /// Called with the fraction done, about 100 times a run (e.g. for a progress bar).
  std::function<void(double)> progress;
  /// Called after every frame is recorded (also for the rest pose before the first
  /// update), with the context and each character in scenario order: a bake records here.
  std::function<void(enl_context*, const std::vector<enl_character>&)> on_frame;
  /// Called once after the last frame, before the context is destroyed (also when the run
  /// fails after the characters were made).
  std::function<void(enl_context*, const std::vector<enl_character>&)> on_finish;
};

/// A character's root placement as the runner gives it to enl_character_set_world_transform:
/// translate * rotate `yaw_deg` about +Y * uniform `scale`, column-major.
void PlacementMatrix(const std::array<float, 3>& position, float yaw_deg, float scale, float m[16]);

/// Runs `scenario`. False with `*error` when it cannot start (a model, profile or
/// expression set refused, a gaze desc out of limits) or an update fails.
bool RunScenario(const Scenario& scenario, const RunOptions& options, RunResult* out,
                 std::string* error);

}  // namespace enliven::scenario
