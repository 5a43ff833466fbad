// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "runner.h"

#include <algorithm>
#include <utility>

namespace enliven::scenario {
namespace {

// Hitches happen at the first frame that starts within this of their time (as events do,
// live_scenario.cpp): the frame times are floats (as a game passes them) summed, so 1.0 s
// may be reached as 0.99999997 s.
constexpr double kTimeTolerance = 1e-4;

// Frame times: a cycle, random within bounds, or 1/fps; hitches replace the frame that
// starts at or after their time.
class Clock {
 public:
  explicit Clock(const Scenario& s)
      : s_(s), rng_(s.dt_seed ? s.dt_seed : 1), used_(s.hitches.size(), false) {}
  float Next(double now) {
    for (size_t h = 0; h < s_.hitches.size(); ++h) {
      if (!used_[h] && now + kTimeTolerance >= s_.hitches[h].at) {
        used_[h] = true;
        return s_.hitches[h].dt;
      }
    }
    if (!s_.dt_cycle.empty()) return s_.dt_cycle[cycle_++ % s_.dt_cycle.size()];
    if (s_.dt_random_max > 0) {
      // xorshift64*: the same frame times on every platform, unlike std distributions.
      rng_ ^= rng_ >> 12;
      rng_ ^= rng_ << 25;
      rng_ ^= rng_ >> 27;
      const double u = static_cast<double>((rng_ * 2685821657736338717ull) >> 11) * 0x1.0p-53;
      return static_cast<float>(s_.dt_random_min + u * (s_.dt_random_max - s_.dt_random_min));
    }
    return static_cast<float>(1.0 / s_.fps);
  }

 private:
  const Scenario& s_;
  uint64_t rng_;
  size_t cycle_ = 0;
  std::vector<bool> used_;
};

class Runner {
 public:
  Runner(const Scenario& s, const RunOptions& o, RunResult* out) : s_(s), o_(o), out_(out) {}
  ~Runner() {
    if (live_.context() && o_.on_finish && !live_.handles().empty()) o_.on_finish(live_.context(), live_.handles());
  }

  bool Run(std::string* error) {
    const bool ok = Play(error);
    out_->event_failures = live_.event_failures();
    out_->events_applied = live_.events_applied();
    return ok;
  }

 private:
  bool Play(std::string* error) {
    if (!live_.Load(s_, error)) return false;
    for (size_t i = 0; i < live_.characters().size(); ++i) {
      CharacterTrace trace;
      trace.id = s_.characters[i].id;
      trace.rig = live_.characters()[i].rig_info;
      enl_context_get_gaze_desc(live_.context(), &trace.gaze_desc);
      out_->trace.characters.push_back(std::move(trace));
    }
    Clock clock(s_);
    if (!live_.Start(error) || !Capture(0.0f, error)) return false;
    const double end = s_.duration - kTimeTolerance;
    int reported = -1;
    while (live_.now() < end) {
      const float dt = clock.Next(live_.now());
      if (!live_.Step(dt, error)) return false;
      ++out_->frames;
      if (!Capture(dt, error)) return false;
      if (o_.progress) {
        const int percent = static_cast<int>(100.0 * std::min(live_.now() / s_.duration, 1.0));
        if (percent != reported) o_.progress(percent / 100.0), reported = percent;
      }
    }
    return true;
  }

  bool Capture(float dt, std::string* error) {
    const auto& characters = live_.characters();
    for (size_t i = 0; i < characters.size(); ++i) {
      const LiveScenario::Character& live = characters[i];
      CharacterTrace& trace = out_->trace.characters[i];
      Frame f;
      std::string message;
      if (!CaptureFrame(live_.context(), live.handle, trace.rig, &f, &message)) {
        if (error) *error = trace.id + ": " + message;
        return false;
      }
      f.dt = dt;
      std::copy(live.world, live.world + 16, f.world);
      f.inputs = live.inputs;
      trace.frames.push_back(std::move(f));
    }
    if (o_.on_frame) o_.on_frame(live_.context(), live_.handles());
    return true;
  }

  const Scenario& s_;
  const RunOptions& o_;
  RunResult* out_;
  LiveScenario live_;
};

}  // namespace

bool RunScenario(const Scenario& scenario, const RunOptions& options, RunResult* out,
                 std::string* error) {
  *out = RunResult{};
  Runner runner(scenario, options, out);
  return runner.Run(error);
}

}  // namespace enliven::scenario
