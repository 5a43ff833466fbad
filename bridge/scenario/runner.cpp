// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "runner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <utility>

namespace enliven::scenario {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Events and hitches happen at the first frame that starts within this of their time: the
// frame times are floats (as a game passes them) summed, so 1.0 s may be reached as
// 0.99999997 s.
constexpr double kTimeTolerance = 1e-4;

std::string LastError(const char* what) {
  std::string s = what;
  s += ": ";
  s += enl_last_error();
  return s;
}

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

// What the runner keeps per character beyond the trace.
struct Live {
  enl_character handle{};
  enl_rig rig{};
  FrameInputs inputs;
  std::array<float, 3> position{0, 0, 0};
  float yaw_deg = 0, scale = 1;
  const Event* moving_target = nullptr;  // a path or another character's eyes
  int32_t target_character = -1;
  double move_start = 0;  // when the moving target's event began
};

class Runner {
 public:
  Runner(const Scenario& s, const RunOptions& o, RunResult* out) : s_(s), o_(o), out_(out) {}
  ~Runner() {
    if (context_ && o_.on_finish && !handles_.empty()) o_.on_finish(context_, handles_);
    if (context_) enl_context_destroy(context_);
  }

  bool Run(std::string* error) {
    error_ = error;
    if (!Setup()) return false;
    Clock clock(s_);
    double now = 0;
    size_t next_event = 0;
    // dt 0 evaluates the pose without advancing time: frame 0 then has where the eyes are.
    if (enl_context_update(context_, 0.0f) != ENL_OK) return Fail(LastError("enl_context_update"));
    if (!Capture(0.0f)) return false;
    const double end = s_.duration - kTimeTolerance;
    int reported = -1;
    while (now < end) {
      while (next_event < s_.timeline.size() && s_.timeline[next_event].at <= now + kTimeTolerance)
        Apply(s_.timeline[next_event++], now);
      MoveTargets(now);
      const float dt = clock.Next(now);
      if (enl_context_update(context_, dt) != ENL_OK) return Fail(LastError("enl_context_update"));
      now += dt;
      ++out_->frames;
      if (!Capture(dt)) return false;
      if (o_.progress) {
        const int percent = static_cast<int>(100.0 * std::min(now / s_.duration, 1.0));
        if (percent != reported) o_.progress(percent / 100.0), reported = percent;
      }
    }
    return true;
  }

 private:
  bool Fail(const std::string& message) {
    if (error_) *error_ = message;
    return false;
  }

  bool Setup() {
    enl_context_desc desc{};
    desc.max_characters = static_cast<uint32_t>(s_.characters.size());
    if (enl_context_create(&desc, &context_) != ENL_OK) return Fail(LastError("enl_context_create"));
    if (s_.gaze && enl_context_set_gaze_desc(context_, &*s_.gaze) != ENL_OK)
      return Fail(LastError("gaze"));
    for (const auto& [name, source] : s_.profiles) {
      enl_profile p{};
      enl_profile_error pe{};
      const enl_result r = source.path.empty()
                               ? enl_profile_create_from_json(context_, source.text.c_str(), name.c_str(), &p, &pe)
                               : enl_profile_create_from_file(context_, source.path.c_str(), &p, &pe);
      if (r != ENL_OK) return Fail("profile \"" + name + "\": " + enl_last_error());
      profiles_[name] = p;
    }
    std::map<std::pair<std::string, std::string>, enl_rig> rigs;
    for (const CharacterSpec& c : s_.characters) {
      Live live;
      const auto key = std::make_pair(c.model, c.mapping);
      auto found = rigs.find(key);
      if (found == rigs.end()) {
        enl_rig rig{};
        enl_result r;
        if (c.model == "builtin") {
          r = enl_rig_create_builtin(context_, &rig);
        } else {
          enl_rig_desc rd{};
          rd.path = c.model.c_str();
          rd.mapping_path = c.mapping.empty() ? nullptr : c.mapping.c_str();
          r = enl_rig_create(context_, &rd, &rig, nullptr);
        }
        if (r != ENL_OK) return Fail("character \"" + c.id + "\": " + enl_last_error());
        found = rigs.emplace(key, rig).first;
      }
      live.rig = found->second;
      enl_character_desc cd{};
      cd.rig = live.rig;
      cd.seed = c.seed;
      cd.blink_rate_per_min = c.blink_rate;
      const std::string who = "character \"" + c.id + "\": ";
      if (enl_character_create(context_, &cd, &live.handle) != ENL_OK) return Fail(who + enl_last_error());
      if (!c.profile.empty() && enl_character_set_profile(context_, live.handle, profiles_[c.profile]) != ENL_OK)
        return Fail(who + enl_last_error());
      if (!c.expressions.empty()) {
        enl_expressions ex{};
        enl_expression_error ee{};
        const enl_result r =
            c.expressions.path.empty()
                ? enl_expressions_create_from_json(context_, c.expressions.text.c_str(), &ex, &ee)
                : enl_expressions_create_from_file(context_, c.expressions.path.c_str(), &ex, &ee);
        if (r != ENL_OK || enl_character_set_expressions(context_, live.handle, ex) != ENL_OK)
          return Fail(who + "expressions: " + enl_last_error());
      }
      if (enl_character_set_eye_output(context_, live.handle, c.eye_output) != ENL_OK)
        return Fail(who + enl_last_error());
      live.position = c.position;
      live.yaw_deg = c.yaw_deg;
      live.scale = c.scale;
      if (!Place(live)) return Fail(who + enl_last_error());
      CharacterTrace trace;
      trace.id = c.id;
      std::string rig_error;
      if (!ReadRigInfo(context_, live.rig, live.handle, &trace.rig, &rig_error))
        return Fail(who + rig_error);
      enl_context_get_gaze_desc(context_, &trace.gaze_desc);
      out_->trace.characters.push_back(std::move(trace));
      live_.push_back(live);
      handles_.push_back(live.handle);
    }
    return true;
  }

  bool Place(Live& live) {
    float m[16];
    PlacementMatrix(live.position, live.yaw_deg, live.scale, m);
    return enl_character_set_world_transform(context_, live.handle, ENL_WORLD_ROOT, m) == ENL_OK;
  }

  int32_t Index(const std::string& id) const {
    for (size_t i = 0; i < s_.characters.size(); ++i)
      if (s_.characters[i].id == id) return static_cast<int32_t>(i);
    return -1;
  }

  void EventFailed(const Event& e, const std::string& who, const std::string& message) {
    out_->event_failures.push_back({e.pointer, e.at, who, message});
  }

  void Apply(const Event& e, double now) {
    ++out_->events_applied;
    if (e.kind == Event::Kind::kReloadProfile) {
      std::string message;
      if (!Reload(e, &message)) EventFailed(e, "profile " + e.profile, message);
      return;
    }
    for (const std::string& id : e.who) {
      const int32_t index = Index(id);
      Live& live = live_[static_cast<size_t>(index)];
      std::string message;
      if (!ApplyTo(e, index, live, now, &message)) EventFailed(e, id, message);
    }
  }

  // One event on one character; false with `*message` when it did not do what it says.
  bool ApplyTo(const Event& e, int32_t index, Live& live, double now, std::string* message) {
    using K = Event::Kind;
    const enl_character c = live.handle;
    auto call = [&](enl_result r, const char* what) {
      if (r == ENL_OK) return true;
      *message = LastError(what);
      return false;
    };
    switch (e.kind) {
      case K::kState:
        for (const auto& [state, value] : e.values) {
          if (!call(enl_character_set_state(context_, c, state, value), "state")) return false;
          live.inputs.SetState(state, value);
        }
        return true;
      case K::kEmotion:
        for (const auto& [emotion, value] : e.values) {
          if (!call(enl_character_set_emotion(context_, c, emotion, value), "emotion")) return false;
          live.inputs.emotion[emotion] = value;
        }
        return true;
      case K::kConversation:
        live.inputs.conversation = e.mode;
        return call(enl_character_set_conversation_mode(context_, c, e.mode), "conversation");
      case K::kTarget:
        live.moving_target = nullptr;
        if (e.relative_target) {
          float p[3];
          RelativeTarget(e, index, p);
          live.inputs.has_target = true;
          std::copy(p, p + 3, live.inputs.target);
          return call(enl_character_set_attention_target(context_, c, p), "target");
        }
        if (e.path.empty() && e.target_character.empty()) {
          live.inputs.has_target = true;
          std::copy(e.point.begin(), e.point.end(), live.inputs.target);
          return call(enl_character_set_attention_target(context_, c, e.point.data()), "target");
        }
        if (!e.target_character.empty() && Index(e.target_character) == index) {
          *message = "a character cannot look at its own eyes";
          return false;
        }
        live.moving_target = &e;
        live.target_character = e.target_character.empty() ? -1 : Index(e.target_character);
        live.move_start = now;
        return true;
      case K::kClearTarget:
        live.moving_target = nullptr;
        live.inputs.has_target = false;
        return call(enl_character_clear_attention_target(context_, c), "clear target");
      case K::kBlink:
        return call(enl_character_request_blink(context_, c), "blink");
      case K::kWink:
        return call(enl_character_request_wink(context_, c, e.mode, e.a), "wink");
      case K::kBones:
        return FeedBones(e, index, live, message);
      case K::kClearBones:
        return call(enl_character_clear_input_bones(context_, c), "clear bones");
      case K::kGrip:
        for (const auto& [hand, value] : e.values)
          if (!call(enl_character_set_grip(context_, c, hand, value), "grip")) return false;
        return true;
      case K::kHold:
        for (const auto& [hand, value] : e.values)
          if (!call(enl_character_set_grip_hold(context_, c, hand, value >= 0 ? 1 : 0, value >= 0 ? value : 0),
                    "hold"))
            return false;
        return true;
      case K::kBreathing:
        return call(enl_character_set_breathing(context_, c, e.a, e.b), "breathing");
      case K::kBlinkRate:
        return call(enl_character_set_blink_rate(context_, c, e.a), "blink rate");
      case K::kWander:
        return call(enl_character_set_gaze_wander(context_, c, e.a, e.b), "wander");
      case K::kLod:
        return call(enl_character_set_lod(context_, c, e.mode), "lod");
      case K::kIdleNoise:
        return call(enl_character_set_idle_noise(context_, c, e.a, e.b), "idle noise");
      case K::kProfile: {
        const enl_profile p = e.profile.empty() ? enl_profile{} : profiles_[e.profile];
        return call(enl_character_set_profile(context_, c, p), "profile");
      }
      case K::kReloadProfile:  // applied once, in Apply
        return true;
      case K::kPlace:
        live.position = e.point;
        live.yaw_deg = e.a;
        return call(Place(live) ? ENL_OK : ENL_ERROR_INVALID_ARGUMENT, "place");
    }
    return true;
  }

  // `e.a` metres from the character's eyes (as the C API reported them last frame), `e.b`
  // degrees to its left and `e.c` up, about its facing carried into the world.
  void RelativeTarget(const Event& e, int32_t index, float out[3]) const {
    const CharacterTrace& trace = out_->trace.characters[static_cast<size_t>(index)];
    const Frame& last = trace.frames.back();
    double f[3], u[3];
    for (int r = 0; r < 3; ++r) {
      f[r] = u[r] = 0;
      for (int k = 0; k < 3; ++k) {
        f[r] += last.world[k * 4 + r] * trace.rig.forward[k];
        u[r] += last.world[k * 4 + r] * trace.rig.up[k];
      }
    }
    auto normalize = [](double v[3]) {
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      for (int k = 0; k < 3; ++k) v[k] /= n > 0 ? n : 1;
    };
    normalize(f);
    normalize(u);
    const double l[3] = {u[1] * f[2] - u[2] * f[1], u[2] * f[0] - u[0] * f[2], u[0] * f[1] - u[1] * f[0]};
    const double yaw = e.b * kPi / 180.0, pitch = e.c * kPi / 180.0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::cos(pitch) * (std::cos(yaw) * f[k] + std::sin(yaw) * l[k]) + std::sin(pitch) * u[k];
      out[k] = static_cast<float>(last.gaze.origin[k] + e.a * d);
    }
  }

  bool FeedBones(const Event& e, int32_t index, Live& live, std::string* message) {
    const RigInfo& rig = out_->trace.characters[static_cast<size_t>(index)].rig;
    std::vector<enl_bone_pose> poses;
    for (const BoneInput& b : e.bones) {
      int32_t bone = rig.FindRole(b.bone);
      for (size_t k = 0; bone < 0 && k < rig.bones.size(); ++k)
        if (rig.bones[k].name == b.bone) bone = static_cast<int32_t>(k);
      if (bone < 0) {
        *message = "the rig has no bone or role \"" + b.bone + "\"";
        return false;
      }
      enl_bone_pose p{};
      p.bone_index = static_cast<uint32_t>(bone);
      std::copy(b.translation.begin(), b.translation.end(), p.translation);
      std::copy(b.rotation.begin(), b.rotation.end(), p.rotation);
      std::copy(b.scale.begin(), b.scale.end(), p.scale);
      poses.push_back(p);
    }
    if (enl_character_set_input_bones(context_, live.handle, e.space, poses.data(),
                                      static_cast<uint32_t>(poses.size())) != ENL_OK) {
      *message = LastError("bones");
      return false;
    }
    return true;
  }

  bool Reload(const Event& e, std::string* message) {
    const enl_profile p = profiles_[e.profile];
    enl_profile_error pe{};
    const enl_result r =
        e.source.path.empty()
            ? enl_profile_reload_from_json(context_, p, e.source.text.c_str(), e.pointer.c_str(), &pe)
            : enl_profile_reload_from_file(context_, p, e.source.path.c_str(), &pe);
    const std::string error = r == ENL_OK ? "" : enl_last_error();
    if (!e.expect_error && r != ENL_OK) {
      *message = "reload of \"" + e.profile + "\" failed: " + error;
      return false;
    }
    if (e.expect_error && r == ENL_OK) {
      *message = "reload of \"" + e.profile + "\" was expected to fail, and it loaded";
      return false;
    }
    if (e.expect_error && error.find(e.expect_error_text) == std::string::npos) {
      *message = "reload of \"" + e.profile + "\" failed as expected, but its error \"" + error +
                 "\" does not say \"" + e.expect_error_text + "\"";
      return false;
    }
    return true;
  }

  // Paths and character-to-character targets move every frame.
  void MoveTargets(double now) {
    for (size_t i = 0; i < live_.size(); ++i) {
      Live& live = live_[i];
      const Event* e = live.moving_target;
      if (!e) continue;
      float p[3];
      if (live.target_character >= 0) {
        // The other character's eyes as the C API reported them last frame.
        const Frame& other = out_->trace.characters[static_cast<size_t>(live.target_character)].frames.back();
        std::copy(other.gaze.origin, other.gaze.origin + 3, p);
      } else {
        PathAt(*e, now - live.move_start, p);
      }
      if (e->within > 0) {
        // The game's awareness radius, from the eyes as the C API reported them last frame.
        const float* eyes = out_->trace.characters[i].frames.back().gaze.origin;
        const double d = std::hypot(p[0] - eyes[0], p[1] - eyes[1], p[2] - eyes[2]);
        if (d > e->within) {
          if (live.inputs.has_target &&
              enl_character_clear_attention_target(context_, live.handle) != ENL_OK)
            EventFailed(*e, s_.characters[i].id, LastError("moving target"));
          live.inputs.has_target = false;
          continue;
        }
      }
      std::copy(p, p + 3, live.inputs.target);
      live.inputs.has_target = true;
      if (enl_character_set_attention_target(context_, live.handle, p) != ENL_OK) {
        EventFailed(*e, s_.characters[i].id, LastError("moving target"));
        live.moving_target = nullptr;
      }
    }
  }

  static void PathAt(const Event& e, double t, float out[3]) {
    const std::vector<PathPoint>& path = e.path;
    const double span = path.back().t;
    if (e.loop && span > 0) t = std::fmod(t, span);
    if (t <= path.front().t || path.size() == 1) {
      std::copy(path.front().p.begin(), path.front().p.end(), out);
      return;
    }
    for (size_t k = 1; k < path.size(); ++k) {
      if (t <= path[k].t) {
        const double u = (t - path[k - 1].t) / (path[k].t - path[k - 1].t);
        for (size_t j = 0; j < 3; ++j)
          out[j] = static_cast<float>(path[k - 1].p[j] + u * (path[k].p[j] - path[k - 1].p[j]));
        return;
      }
    }
    std::copy(path.back().p.begin(), path.back().p.end(), out);
  }

  bool Capture(float dt) {
    for (size_t i = 0; i < live_.size(); ++i) {
      const Live& live = live_[i];
      CharacterTrace& trace = out_->trace.characters[i];
      Frame f;
      std::string error;
      if (!CaptureFrame(context_, live.handle, trace.rig, &f, &error)) return Fail(trace.id + ": " + error);
      f.dt = dt;
      PlacementMatrix(live.position, live.yaw_deg, live.scale, f.world);
      f.inputs = live.inputs;
      trace.frames.push_back(std::move(f));
    }
    if (o_.on_frame) o_.on_frame(context_, handles_);
    return true;
  }

  const Scenario& s_;
  const RunOptions& o_;
  RunResult* out_;
  std::string* error_ = nullptr;
  enl_context* context_ = nullptr;
  std::map<std::string, enl_profile> profiles_;
  std::vector<Live> live_;
  std::vector<enl_character> handles_;
};

}  // namespace

void PlacementMatrix(const std::array<float, 3>& position, float yaw_deg, float scale, float m[16]) {
  const double a = yaw_deg * kPi / 180.0;
  const float c = static_cast<float>(std::cos(a)) * scale, s = static_cast<float>(std::sin(a)) * scale;
  const float out[16] = {c, 0, -s, 0, 0, scale, 0, 0, s, 0, c, 0, position[0], position[1], position[2], 1};
  for (int k = 0; k < 16; ++k) m[k] = out[k];
}

bool RunScenario(const Scenario& scenario, const RunOptions& options, RunResult* out,
                 std::string* error) {
  *out = RunResult{};
  Runner runner(scenario, options, out);
  return runner.Run(error);
}

}  // namespace enliven::scenario
