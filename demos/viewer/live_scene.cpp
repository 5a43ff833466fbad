// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "live_scene.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "runner.h"

namespace viewer {
namespace {

using nlohmann::json;

constexpr const char* kStateNames[5] = {"fatigue", "pain", "pleasure", "arousal", "dominance"};
constexpr const char* kConversationNames[3] = {"idle", "listening", "speaking"};

std::string LastError(const std::string& what) { return what + ": " + enl_last_error(); }

bool ReadFloat(const json& v, const char* key, float lo, float hi, float* out, std::string* error) {
  if (!v.is_number()) {
    *error = std::string(key) + ": a number is needed";
    return false;
  }
  const double x = v.get<double>();
  if (!(x >= lo && x <= hi)) {
    *error = std::string(key) + ": " + std::to_string(x) + " is outside [" + std::to_string(lo) +
             ", " + std::to_string(hi) + "]";
    return false;
  }
  *out = static_cast<float>(x);
  return true;
}

}  // namespace

LiveScene::~LiveScene() {
  if (context_) enl_context_destroy(context_);
}

bool LiveScene::Load(const enliven::scenario::Scenario& scenario, const std::string& cache_dir,
                     std::string* error) {
  enl_context_desc desc{};
  desc.max_characters = static_cast<uint32_t>(scenario.characters.size());
  if (enl_context_create(&desc, &context_) != ENL_OK) {
    *error = LastError("enl_context_create");
    return false;
  }
  if (scenario.gaze && enl_context_set_gaze_desc(context_, &*scenario.gaze) != ENL_OK) {
    *error = LastError("gaze");
    return false;
  }
  std::error_code ec;
  std::filesystem::create_directories(cache_dir, ec);
  std::map<std::pair<std::string, std::string>, std::pair<enl_rig, size_t>> rigs;
  for (const auto& spec : scenario.characters) {
    const std::string who = "character \"" + spec.id + "\": ";
    if (!spec.profile.empty() || !spec.expressions.empty())
      fprintf(stderr, "viewer: %sits profile and expressions are not applied (built-in ones used)\n",
              who.c_str());
    LiveCharacter c;
    c.id = spec.id;
    c.position = spec.position;
    c.yaw_deg = spec.yaw_deg;
    c.scale = spec.scale;
    const auto key = std::make_pair(spec.model, spec.mapping);
    auto found = rigs.find(key);
    const bool new_rig = found == rigs.end();
    if (new_rig) {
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
      if (r != ENL_OK) {
        *error = LastError(who + "rig");
        return false;
      }
      found = rigs.emplace(key, std::make_pair(rig, model_files_.size())).first;
      model_files_.push_back((std::filesystem::path(cache_dir) /
                              ("model_" + std::to_string(model_files_.size()) + ".glb"))
                                 .string());
    }
    c.rig = found->second.first;
    c.model_index = found->second.second;
    enl_character_desc cd{};
    cd.rig = c.rig;
    cd.seed = spec.seed;
    cd.blink_rate_per_min = spec.blink_rate;
    float m[16];
    enliven::scenario::PlacementMatrix(c.position, c.yaw_deg, c.scale, m);
    if (enl_character_create(context_, &cd, &c.handle) != ENL_OK ||
        enl_character_set_eye_output(context_, c.handle, spec.eye_output) != ENL_OK ||
        enl_character_set_world_transform(context_, c.handle, ENL_WORLD_ROOT, m) != ENL_OK) {
      *error = LastError(who);
      return false;
    }
    if (new_rig) {
      // The rest pose, one frame: the page only needs the mesh, skeleton and targets.
      enl_recorder* recorder = nullptr;
      const bool ok = enl_recorder_create(context_, c.handle, &recorder) == ENL_OK &&
                      enl_recorder_capture(recorder) == ENL_OK &&
                      enl_recorder_write_glb(recorder, model_files_[c.model_index].c_str()) == ENL_OK;
      enl_recorder_destroy(recorder);
      if (!ok) {
        *error = LastError(who + "writing its model for the page");
        return false;
      }
    }
    characters_.push_back(c);
  }
  timeline_ = scenario.timeline;
  return Step(0.0f, error);  // the first pose, so that a poll before any frame has one
}

bool LiveScene::Step(float dt, std::string* error) {
  PlayTimeline(time_ + dt);
  // A target on another character follows its eyes as of the last frame (as the
  // scenario runner does).
  for (auto& c : characters_) {
    if (c.follow < 0) continue;
    enl_gaze_state other{};
    enl_character_get_gaze(context_, characters_[size_t(c.follow)].handle, &other);
    std::copy(other.origin, other.origin + 3, c.target);
    enl_character_set_attention_target(context_, c.handle, c.target);
  }
  const auto start = std::chrono::steady_clock::now();
  const enl_result r = enl_context_update(context_, dt);
  const auto end = std::chrono::steady_clock::now();
  if (r != ENL_OK) {
    *error = LastError("enl_context_update");
    return false;
  }
  update_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(end - start).count();
  update_ns_mean_ = frame_ == 0 ? double(update_ns_) : update_ns_mean_ + (double(update_ns_) - update_ns_mean_) / 60.0;
  if (dt > 0) ++frame_;
  time_ += dt;
  return true;
}

void LiveScene::PlayTimeline(double until) {
  while (next_event_ < timeline_.size() && timeline_[next_event_].at <= until) {
    const auto& e = timeline_[next_event_++];
    for (const auto& who : e.who)
      if (LiveCharacter* c = Find(who)) ApplyEvent(e, *c);
  }
}

void LiveScene::ApplyEvent(const enliven::scenario::Event& e, LiveCharacter& c) {
  using K = enliven::scenario::Event::Kind;
  const enl_character h = c.handle;
  enl_result r = ENL_OK;
  switch (e.kind) {
    case K::kState:
      for (const auto& [s, v] : e.values) {
        r = enl_character_set_state(context_, h, s, v);
        if (r == ENL_OK && s >= 0 && s < 5) c.state[s] = v;
      }
      break;
    case K::kEmotion:
      for (const auto& [em, v] : e.values) {
        r = enl_character_set_emotion(context_, h, em, v);
        if (r == ENL_OK && em >= 0 && em < ENL_EMOTION_COUNT) c.emotion[em] = v;
      }
      break;
    case K::kConversation:
      r = enl_character_set_conversation_mode(context_, h, e.mode);
      if (r == ENL_OK) c.conversation = e.mode;
      break;
    case K::kTarget:
      if (e.relative_target || !e.path.empty()) {
        fprintf(stderr, "viewer: %s (%s): relative targets and target paths are not played\n",
                e.pointer.c_str(), c.id.c_str());
        return;
      }
      c.follow = -1;
      if (!e.target_character.empty()) {
        for (size_t i = 0; i < characters_.size(); ++i)
          if (characters_[i].id == e.target_character && &characters_[i] != &c) c.follow = int(i);
        c.has_target = c.follow >= 0;
        return;
      }
      std::copy(e.point.begin(), e.point.end(), c.target);
      r = enl_character_set_attention_target(context_, h, c.target);
      c.has_target = r == ENL_OK;
      break;
    case K::kClearTarget:
      c.follow = -1;
      c.has_target = false;
      r = enl_character_clear_attention_target(context_, h);
      break;
    case K::kBlink: r = enl_character_request_blink(context_, h); break;
    case K::kWink: r = enl_character_request_wink(context_, h, e.mode, e.a); break;
    case K::kLod:
      r = enl_character_set_lod(context_, h, e.mode);
      if (r == ENL_OK) c.lod = e.mode;
      break;
    case K::kBlinkRate: r = enl_character_set_blink_rate(context_, h, e.a); break;
    case K::kBreathing: r = enl_character_set_breathing(context_, h, e.a, e.b); break;
    case K::kWander: r = enl_character_set_gaze_wander(context_, h, e.a, e.b); break;
    case K::kIdleNoise: r = enl_character_set_idle_noise(context_, h, e.a, e.b); break;
    case K::kGrip:
      for (const auto& [hand, v] : e.values) r = enl_character_set_grip(context_, h, hand, v);
      break;
    default:
      fprintf(stderr, "viewer: %s (%s): this kind of event is not played by the viewer\n",
              e.pointer.c_str(), c.id.c_str());
      return;
  }
  if (r != ENL_OK)
    fprintf(stderr, "viewer: %s (%s): %s\n", e.pointer.c_str(), c.id.c_str(), enl_last_error());
}

LiveCharacter* LiveScene::Find(const std::string& id) {
  for (auto& c : characters_)
    if (c.id == id) return &c;
  return nullptr;
}

bool LiveScene::Control(const json& body, std::string* error) {
  if (!body.is_object() || !body.contains("id") || !body["id"].is_string()) {
    *error = "a control needs {\"id\": \"<character>\", ...}";
    return false;
  }
  LiveCharacter* c = Find(body["id"].get<std::string>());
  if (!c) {
    *error = "no character \"" + body["id"].get<std::string>() + "\"";
    return false;
  }
  auto call = [&](enl_result r, const std::string& what) {
    if (r != ENL_OK) *error = LastError(what);
    return r == ENL_OK;
  };
  for (const auto& [key, value] : body.items()) {
    if (key == "id") continue;
    bool done = false;
    for (int s = 0; s < 5 && !done; ++s) {
      if (key != kStateNames[s]) continue;
      done = true;
      if (!ReadFloat(value, kStateNames[s], s < 2 ? 0.f : -1.f, 1.f, &c->state[s], error) ||
          !call(enl_character_set_state(context_, c->handle, s, c->state[s]), key))
        return false;
    }
    if (done) continue;
    if (key == "emotions") {
      if (!value.is_object()) {
        *error = "emotions: an object {\"joy\": 0.5, ...} is needed";
        return false;
      }
      for (const auto& [name, intensity] : value.items()) {
        int e = 0;
        while (e < ENL_EMOTION_COUNT && name != enl_emotion_name(e)) ++e;
        if (e == ENL_EMOTION_COUNT) {
          *error = "emotions: unknown emotion \"" + name + "\"";
          return false;
        }
        if (!ReadFloat(intensity, name.c_str(), 0.f, 1.f, &c->emotion[e], error) ||
            !call(enl_character_set_emotion(context_, c->handle, e, c->emotion[e]), name))
          return false;
      }
    } else if (key == "conversation") {
      int mode = 0;
      while (mode < 3 && !(value.is_string() && value.get<std::string>() == kConversationNames[mode])) ++mode;
      if (mode == 3) {
        *error = "conversation: idle, listening or speaking";
        return false;
      }
      c->conversation = mode;
      if (!call(enl_character_set_conversation_mode(context_, c->handle, mode), key)) return false;
    } else if (key == "lod") {
      if (!value.is_number_integer() || !call(enl_character_set_lod(context_, c->handle, value.get<int32_t>()), key)) {
        if (error->empty()) *error = "lod: 0..3 (full, no fingers, face only, off screen)";
        return false;
      }
      c->lod = value.get<int32_t>();
    } else if (key == "target") {
      if (value.is_null()) {
        c->follow = -1;
        c->has_target = false;
        if (!call(enl_character_clear_attention_target(context_, c->handle), key)) return false;
        continue;
      }
      if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
          !value[2].is_number()) {
        *error = "target: [x, y, z] in metres, world space, or null";
        return false;
      }
      c->follow = -1;  // the page's target replaces the timeline's
      float p[3] = {value[0].get<float>(), value[1].get<float>(), value[2].get<float>()};
      if (!call(enl_character_set_attention_target(context_, c->handle, p), key)) return false;
      c->has_target = true;
      std::copy(p, p + 3, c->target);
    } else if (key == "blink") {
      if (!call(enl_character_request_blink(context_, c->handle), key)) return false;
    } else if (key == "still") {
      // For reproducible stills: no spontaneous blinks, saccades, idle noise or breathing,
      // so that only what the controls ask for moves.
      if (!call(enl_character_set_blink_rate(context_, c->handle, 0), key) ||
          !call(enl_character_set_gaze_wander(context_, c->handle, 0, 0), key) ||
          !call(enl_character_set_idle_noise(context_, c->handle, 0, 1), key) ||
          !call(enl_character_set_breathing(context_, c->handle, 12, 0), key))
        return false;
    } else {
      *error = "unknown control \"" + key + "\"";
      return false;
    }
  }
  return true;
}

json LiveScene::SceneJson() const {
  json out = json::object();
  out["characters"] = json::array();
  for (const auto& c : characters_) {
    json j;
    j["id"] = c.id;
    j["model"] = "/models/" + std::to_string(c.model_index) + ".glb";
    j["position"] = c.position;
    j["yaw_deg"] = c.yaw_deg;
    j["scale"] = c.scale;
    enl_rig_info info{};
    enl_rig_get_info(context_, c.rig, &info);
    j["forward"] = {info.forward[0], info.forward[1], info.forward[2]};
    uint32_t n = 0;
    enl_character_get_morph_count(context_, c.handle, &n);
    j["morphs"] = json::array();
    for (uint32_t i = 0; i < n; ++i) {
      const char* name = "";
      enl_character_get_morph_name(context_, c.handle, i, &name);
      j["morphs"].push_back(name);
    }
    // Driven bones in pose order, each with its role so the page can find the head and eyes.
    enl_character_get_bone_count(context_, c.handle, &n);
    j["bones"] = json::array();
    for (uint32_t i = 0; i < n; ++i) j["bones"].push_back(json{{"name", ""}, {"role", ""}});
    uint32_t morphs = 0, bones = 0;
    enl_rig_get_counts(context_, c.rig, &morphs, &bones);
    for (uint32_t b = 0; b < bones; ++b) {
      enl_rig_bone bone{};
      if (enl_rig_get_bone(context_, c.rig, b, &bone) != ENL_OK || bone.driven_index < 0) continue;
      j["bones"][bone.driven_index] = json{{"name", bone.name}, {"role", bone.role}};
    }
    j["emotions"] = json::array();
    for (int e = 0; e < ENL_EMOTION_COUNT; ++e) j["emotions"].push_back(enl_emotion_name(e));
    out["characters"].push_back(std::move(j));
  }
  return out;
}

json LiveScene::PoseJson() const {
  json out;
  out["frame"] = frame_;
  out["time"] = time_;
  out["update_ns"] = update_ns_;
  out["update_ns_mean"] = update_ns_mean_;
  out["characters"] = json::array();
  std::vector<float> weights;
  std::vector<enl_bone_pose> poses;
  for (const auto& c : characters_) {
    json j;
    j["id"] = c.id;
    uint32_t n = 0;
    enl_character_get_morph_count(context_, c.handle, &n);
    weights.assign(n, 0.0f);
    if (n) enl_character_get_morph_weights(context_, c.handle, weights.data(), n);
    j["morphs"] = weights;
    enl_character_get_bone_count(context_, c.handle, &n);
    poses.assign(n, enl_bone_pose{});
    if (n) enl_character_get_bone_poses(context_, c.handle, ENL_BONE_SPACE_LOCAL, poses.data(), n);
    json bones = json::array();
    for (const auto& p : poses)
      bones.push_back({p.rotation[0], p.rotation[1], p.rotation[2], p.rotation[3]});
    j["bones"] = std::move(bones);
    enl_eyelid_state lids{};
    enl_character_get_eyelids(context_, c.handle, &lids);
    j["blink"] = {lids.blink[0], lids.blink[1]};
    enl_gaze_state gaze{};
    enl_character_get_gaze(context_, c.handle, &gaze);
    j["head_yaw_deg"] = gaze.head_yaw_deg;
    j["head_pitch_deg"] = gaze.head_pitch_deg;
    json state;
    for (int s = 0; s < 5; ++s) state[kStateNames[s]] = c.state[s];
    j["state"] = state;
    json emotions;
    for (int e = 0; e < ENL_EMOTION_COUNT; ++e) emotions[enl_emotion_name(e)] = c.emotion[e];
    j["emotions"] = emotions;
    j["conversation"] = kConversationNames[c.conversation];
    j["lod"] = c.lod;
    j["target"] = c.has_target ? json{c.target[0], c.target[1], c.target[2]} : json(nullptr);
    out["characters"].push_back(std::move(j));
  }
  return out;
}

}  // namespace viewer
