// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "live_scenario.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace enliven::scenario {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Events happen at the first frame that starts within this of their time: the frame times
// are floats (as a game passes them) summed, so 1.0 s may be reached as 0.99999997 s.
constexpr double kTimeTolerance = 1e-4;

std::string LastError(const char* what) {
  std::string s = what;
  s += ": ";
  s += enl_last_error();
  return s;
}

// Where a path is `t` seconds after its event began: linear between its points, held at
// its ends, or repeating when it loops.
void PathAt(const Event& e, double t, float out[3]) {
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

}  // namespace

void PlacementMatrix(const std::array<float, 3>& position, float yaw_deg, float scale, float m[16]) {
  const double a = yaw_deg * kPi / 180.0;
  const float c = static_cast<float>(std::cos(a)) * scale, s = static_cast<float>(std::sin(a)) * scale;
  const float out[16] = {c, 0, -s, 0, 0, scale, 0, 0, s, 0, c, 0, position[0], position[1], position[2], 1};
  for (int k = 0; k < 16; ++k) m[k] = out[k];
}

LiveScenario::~LiveScenario() {
  if (context_) enl_context_destroy(context_);
}

bool LiveScenario::Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

bool LiveScenario::Load(const Scenario& scenario, std::string* error) {
  scenario_ = &scenario;
  enl_context_desc desc{};
  desc.max_characters = static_cast<uint32_t>(scenario.characters.size());
  if (enl_context_create(&desc, &context_) != ENL_OK) return Fail(error, LastError("enl_context_create"));
  if (scenario.gaze && enl_context_set_gaze_desc(context_, &*scenario.gaze) != ENL_OK)
    return Fail(error, LastError("gaze"));
  for (const auto& [name, source] : scenario.profiles) {
    enl_profile p{};
    enl_profile_error pe{};
    const enl_result r = source.path.empty()
                             ? enl_profile_create_from_json(context_, source.text.c_str(), name.c_str(), &p, &pe)
                             : enl_profile_create_from_file(context_, source.path.c_str(), &p, &pe);
    if (r != ENL_OK) return Fail(error, "profile \"" + name + "\": " + enl_last_error());
    profiles_[name] = p;
  }
  // One rig per model and mapping, shared by the characters that use it.
  std::map<std::pair<std::string, std::string>, enl_rig> rigs;
  for (const CharacterSpec& spec : scenario.characters)
    if (!MakeCharacter(spec, &rigs, error)) return false;
  return true;
}

bool LiveScenario::MakeCharacter(const CharacterSpec& spec,
                                 std::map<std::pair<std::string, std::string>, enl_rig>* rigs,
                                 std::string* error) {
  const std::string who = "character \"" + spec.id + "\": ";
  Character c;
  const auto key = std::make_pair(spec.model, spec.mapping);
  auto found = rigs->find(key);
  if (found == rigs->end()) {
    enl_rig rig{};
    enl_result r;
    if (spec.model == "builtin") {
      r = enl_rig_create_builtin(context_, &rig);
    } else {
      enl_rig_desc rd{};
      rd.path = spec.model.c_str();
      rd.mapping_path = spec.mapping.empty() ? nullptr : spec.mapping.c_str();
      r = enl_rig_create(context_, &rd, &rig, nullptr);
    }
    if (r != ENL_OK) return Fail(error, who + enl_last_error());
    found = rigs->emplace(key, rig).first;
  }
  c.rig = found->second;
  enl_character_desc cd{};
  cd.rig = c.rig;
  cd.seed = spec.seed;
  cd.blink_rate_per_min = spec.blink_rate;
  if (enl_character_create(context_, &cd, &c.handle) != ENL_OK) return Fail(error, who + enl_last_error());
  handles_.push_back(c.handle);
  if (!spec.profile.empty() && enl_character_set_profile(context_, c.handle, profiles_[spec.profile]) != ENL_OK)
    return Fail(error, who + enl_last_error());
  if (!spec.expressions.empty()) {
    enl_expressions ex{};
    enl_expression_error ee{};
    const enl_result r =
        spec.expressions.path.empty()
            ? enl_expressions_create_from_json(context_, spec.expressions.text.c_str(), &ex, &ee)
            : enl_expressions_create_from_file(context_, spec.expressions.path.c_str(), &ex, &ee);
    if (r != ENL_OK || enl_character_set_expressions(context_, c.handle, ex) != ENL_OK)
      return Fail(error, who + "expressions: " + enl_last_error());
  }
  if (enl_character_set_eye_output(context_, c.handle, spec.eye_output) != ENL_OK)
    return Fail(error, who + enl_last_error());
  c.position = spec.position;
  c.yaw_deg = spec.yaw_deg;
  c.scale = spec.scale;
  if (!Place(c)) return Fail(error, who + enl_last_error());
  std::string rig_error;
  if (!ReadRigInfo(context_, c.rig, c.handle, &c.rig_info, &rig_error)) return Fail(error, who + rig_error);
  characters_.push_back(std::move(c));
  return true;
}

bool LiveScenario::Place(Character& c) {
  PlacementMatrix(c.position, c.yaw_deg, c.scale, c.world);
  return enl_character_set_world_transform(context_, c.handle, ENL_WORLD_ROOT, c.world) == ENL_OK;
}

bool LiveScenario::Start(std::string* error) {
  if (enl_context_update(context_, 0.0f) != ENL_OK) return Fail(error, LastError("enl_context_update"));
  Snapshot();
  return true;
}

bool LiveScenario::Step(float dt, std::string* error) {
  const std::vector<Event>& timeline = scenario_->timeline;
  while (next_event_ < timeline.size() && timeline[next_event_].at <= now_ + kTimeTolerance)
    Apply(timeline[next_event_++]);
  MoveTargets();
  if (enl_context_update(context_, dt) != ENL_OK) return Fail(error, LastError("enl_context_update"));
  now_ += dt;
  Snapshot();
  return true;
}

void LiveScenario::Snapshot() {
  for (Character& c : characters_) {
    enl_gaze_state gaze{};
    if (enl_character_get_gaze(context_, c.handle, &gaze) == ENL_OK) std::copy(gaze.origin, gaze.origin + 3, c.eyes);
  }
}

int32_t LiveScenario::Index(const std::string& id) const {
  for (size_t i = 0; i < scenario_->characters.size() && i < characters_.size(); ++i)
    if (scenario_->characters[i].id == id) return static_cast<int32_t>(i);
  return -1;
}

void LiveScenario::EventFailed(const Event& e, const std::string& who, const std::string& message) {
  event_failures_.push_back({e.pointer, e.at, who, message});
}

void LiveScenario::Apply(const Event& e) {
  ++events_applied_;
  if (e.kind == Event::Kind::kReloadProfile) {
    std::string message;
    if (!Reload(e, &message)) EventFailed(e, "profile " + e.profile, message);
    return;
  }
  for (const std::string& id : e.who) {
    const int32_t index = Index(id);
    std::string message;
    if (index < 0)
      EventFailed(e, id, "no character \"" + id + "\"");
    else if (!ApplyTo(e, index, characters_[static_cast<size_t>(index)], &message))
      EventFailed(e, id, message);
  }
}

// One event on one character; false with `*message` when it did not do what it says.
bool LiveScenario::ApplyTo(const Event& e, int32_t index, Character& live, std::string* message) {
  using K = Event::Kind;
  const enl_character c = live.handle;
  auto call = [&](enl_result r, const char* what) {
    if (r == ENL_OK) return true;
    *message = LastError(what);
    return false;
  };
  const auto i = static_cast<size_t>(index);
  switch (e.kind) {
    case K::kState:
      for (const auto& [state, value] : e.values)
        if (!call(SetState(i, state, value), "state")) return false;
      return true;
    case K::kEmotion:
      for (const auto& [emotion, value] : e.values)
        if (!call(SetEmotion(i, emotion, value), "emotion")) return false;
      return true;
    case K::kConversation:
      return call(SetConversation(i, e.mode), "conversation");
    case K::kTarget:
      if (e.relative_target) {
        float p[3];
        RelativeTarget(e, live, p);
        return call(SetTarget(i, p), "target");
      }
      if (e.path.empty() && e.target_character.empty()) return call(SetTarget(i, e.point.data()), "target");
      live.moving_target = nullptr;  // even when refused below: the event replaces the last
      if (!e.target_character.empty() && Index(e.target_character) == index) {
        *message = "a character cannot look at its own eyes";
        return false;
      }
      live.moving_target = &e;
      live.target_character = e.target_character.empty() ? -1 : Index(e.target_character);
      live.move_start = now_;
      return true;
    case K::kClearTarget:
      return call(SetTarget(i, nullptr), "clear target");
    case K::kBlink:
      return call(enl_character_request_blink(context_, c), "blink");
    case K::kWink:
      return call(enl_character_request_wink(context_, c, e.mode, e.a), "wink");
    case K::kBones:
      return FeedBones(e, live, message);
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
      return call(SetLod(i, e.mode), "lod");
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
void LiveScenario::RelativeTarget(const Event& e, const Character& c, float out[3]) const {
  double f[3], u[3];
  for (int r = 0; r < 3; ++r) {
    f[r] = u[r] = 0;
    for (int k = 0; k < 3; ++k) {
      f[r] += c.world[k * 4 + r] * c.rig_info.forward[k];
      u[r] += c.world[k * 4 + r] * c.rig_info.up[k];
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
    out[k] = static_cast<float>(c.eyes[k] + e.a * d);
  }
}

bool LiveScenario::FeedBones(const Event& e, Character& c, std::string* message) {
  const RigInfo& rig = c.rig_info;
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
  if (enl_character_set_input_bones(context_, c.handle, e.space, poses.data(),
                                    static_cast<uint32_t>(poses.size())) != ENL_OK) {
    *message = LastError("bones");
    return false;
  }
  return true;
}

bool LiveScenario::Reload(const Event& e, std::string* message) {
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
void LiveScenario::MoveTargets() {
  for (size_t i = 0; i < characters_.size(); ++i) {
    Character& live = characters_[i];
    const Event* e = live.moving_target;
    if (!e) continue;
    float p[3];
    if (live.target_character >= 0) {
      // The other character's eyes as the C API reported them last frame.
      const float* other = characters_[static_cast<size_t>(live.target_character)].eyes;
      std::copy(other, other + 3, p);
    } else {
      PathAt(*e, now_ - live.move_start, p);
    }
    if (e->within > 0) {
      // The game's awareness radius, from the eyes as the C API reported them last frame.
      const float* eyes = live.eyes;
      const double d = std::hypot(p[0] - eyes[0], p[1] - eyes[1], p[2] - eyes[2]);
      if (d > e->within) {
        if (live.inputs.has_target && enl_character_clear_attention_target(context_, live.handle) != ENL_OK)
          EventFailed(*e, scenario_->characters[i].id, LastError("moving target"));
        live.inputs.has_target = false;
        continue;
      }
    }
    std::copy(p, p + 3, live.inputs.target);
    live.inputs.has_target = true;
    if (enl_character_set_attention_target(context_, live.handle, p) != ENL_OK) {
      EventFailed(*e, scenario_->characters[i].id, LastError("moving target"));
      live.moving_target = nullptr;
    }
  }
}

enl_result LiveScenario::SetState(size_t i, int32_t state, float value) {
  Character& c = characters_.at(i);
  const enl_result r = enl_character_set_state(context_, c.handle, state, value);
  if (r == ENL_OK) c.inputs.SetState(state, value);
  return r;
}

enl_result LiveScenario::SetEmotion(size_t i, int32_t emotion, float value) {
  Character& c = characters_.at(i);
  const enl_result r = enl_character_set_emotion(context_, c.handle, emotion, value);
  if (r == ENL_OK) c.inputs.emotion[emotion] = value;
  return r;
}

enl_result LiveScenario::SetConversation(size_t i, int32_t mode) {
  Character& c = characters_.at(i);
  const enl_result r = enl_character_set_conversation_mode(context_, c.handle, mode);
  if (r == ENL_OK) c.inputs.conversation = mode;
  return r;
}

enl_result LiveScenario::SetLod(size_t i, int32_t lod) {
  Character& c = characters_.at(i);
  const enl_result r = enl_character_set_lod(context_, c.handle, lod);
  if (r == ENL_OK) c.lod = lod;
  return r;
}

enl_result LiveScenario::SetTarget(size_t i, const float* point) {
  Character& c = characters_.at(i);
  c.moving_target = nullptr;
  const enl_result r = point ? enl_character_set_attention_target(context_, c.handle, point)
                             : enl_character_clear_attention_target(context_, c.handle);
  if (r != ENL_OK) return r;
  c.inputs.has_target = point != nullptr;
  if (point) std::copy(point, point + 3, c.inputs.target);
  return r;
}

}  // namespace enliven::scenario
