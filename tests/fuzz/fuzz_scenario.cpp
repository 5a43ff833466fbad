// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Scenario JSON (what `enliven scenario` reads) -> ParseScenario; when it parses, the run is
// shortened to at most 2 simulated seconds at no more than 4 characters on the built-in rig
// (models named by path are swapped for it: the glTF target fuzzes files), run through the
// C API, and every expectation is measured: a scenario file from a modder may make a
// measure fail, never crash, hang or read out of bounds.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "expectations.h"
#include "fuzz_common.h"
#include "runner.h"
#include "scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace enliven::scenario;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  ScenarioError error;
  if (!ParseScenario(text, "fuzz/scenario.json", ParseOptions{"/nonexistent"}, &s, &error)) {
    if (FormatScenarioError(error).empty()) enliven::fuzz::Violation("empty scenario error", 0);
    return 0;
  }
  if (s.characters.size() > 4) return 0;
  // Bounded work per input: 2 s of simulation at 240 frames at most; no file is read.
  s.duration = std::min(s.duration, 2.0);
  s.fps = std::min(s.fps, 120.0);
  for (float& dt : s.dt_cycle) dt = std::max(dt, 1.0f / 120.0f);
  s.dt_random_min = std::max(s.dt_random_min, 1.0f / 120.0f);
  s.dt_random_max = std::max(s.dt_random_max, s.dt_random_min);
  if (s.dt_random_max <= s.dt_random_min) s.dt_random_max = 0;
  for (CharacterSpec& c : s.characters) {
    c.model = "builtin";
    c.mapping.clear();
    if (!c.expressions.path.empty()) c.expressions = {};
  }
  for (auto& p : s.profiles)
    if (!p.second.path.empty()) p.second = {"", "{\"enliven_profile\": 1}"};
  for (Event& e : s.timeline)
    if (e.kind == Event::Kind::kReloadProfile && !e.source.path.empty()) e.source = {"", "{}"};
  RunResult run;
  std::string run_error;
  if (!RunScenario(s, {}, &run, &run_error)) return 0;
  for (const CharacterTrace& c : run.trace.characters)
    for (const Frame& f : c.frames) {
      enliven::fuzz::CheckWeights(f.weights.data(), static_cast<uint32_t>(f.weights.size()));
      enliven::fuzz::CheckBonePoses(f.bones.data(), static_cast<uint32_t>(f.bones.size()));
    }
  for (const ExpectationResult& r : CheckExpectations(s, run))
    if (r.line.empty()) enliven::fuzz::Violation("an expectation without a result line", 0);
  return 0;
}
