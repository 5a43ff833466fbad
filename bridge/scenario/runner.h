// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Runs a scenario through the public C API: plays it frame by frame (live_scenario.h) at
// the scenario's frame times and records every character's pose (trace.h). What an
// event's call refuses is kept as an event failure, not a crash.

#include <functional>
#include <string>
#include <vector>

#include "live_scenario.h"
#include "scenario.h"
#include "trace.h"

namespace enliven::scenario {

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

/// Runs `scenario`. False with `*error` when it cannot start (a model, profile or
/// expression set refused, a gaze desc out of limits) or an update fails.
bool RunScenario(const Scenario& scenario, const RunOptions& options, RunResult* out,
                 std::string* error);

}  // namespace enliven::scenario
