// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "live_scene.h"

#include <chrono>
#include <filesystem>
#include <map>

namespace viewer {
namespace {

using nlohmann::json;

std::string LastError(const std::string& what) { return what + ": " + enl_last_error(); }

}  // namespace

bool LiveScene::Load(const enliven::scenario::Scenario& scenario, const std::string& cache_dir,
                     std::string* error) {
  scenario_ = &scenario;
  if (!live_.Load(scenario, error)) return false;
  if (cache_dir.empty()) return live_.Start(error);
  std::error_code ec;
  std::filesystem::create_directories(cache_dir, ec);
  // Before the first update every character is at its rest pose: the page only needs the
  // mesh, skeleton and targets of each rig, once.
  std::map<uint64_t, size_t> file_of_rig;
  const auto& characters = live_.characters();
  for (size_t i = 0; i < characters.size(); ++i) {
    const auto [at, made] = file_of_rig.emplace(characters[i].rig.id, model_files_.size());
    model_index_.push_back(at->second);
    if (!made) continue;
    model_files_.push_back(
        (std::filesystem::path(cache_dir) / ("model_" + std::to_string(model_files_.size()) + ".glb")).string());
    enl_recorder* recorder = nullptr;
    const bool ok = enl_recorder_create(live_.context(), characters[i].handle, &recorder) == ENL_OK &&
                    enl_recorder_capture(recorder) == ENL_OK &&
                    enl_recorder_write_glb(recorder, model_files_.back().c_str()) == ENL_OK;
    enl_recorder_destroy(recorder);
    if (!ok) {
      *error = LastError("character \"" + scenario.characters[i].id + "\": writing its model for the page");
      return false;
    }
  }
  // The first pose, so that a poll before any frame has one.
  return live_.Start(error);
}

bool LiveScene::Step(float dt, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  if (!live_.Step(dt, error)) return false;
  const auto end = std::chrono::steady_clock::now();
  update_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(end - start).count();
  update_ns_mean_ = frame_ == 0 ? double(update_ns_) : update_ns_mean_ + (double(update_ns_) - update_ns_mean_) / 60.0;
  ++frame_;
  return true;
}

bool LiveScene::Control(const ControlRequest& q, std::string* error) {
  const int32_t index = live_.Index(q.id);
  if (index < 0) {
    *error = "no character \"" + q.id + "\"";
    return false;
  }
  // Everything was checked by ParseControl: the calls below take any value it lets
  // through, so a post is applied whole.
  const auto i = static_cast<size_t>(index);
  const enl_character h = live_.characters()[i].handle;
  enl_context* context = live_.context();
  bool ok = true;
  auto call = [&](enl_result r, const char* what) {
    if (r != ENL_OK && ok) *error = LastError(what), ok = false;
  };
  for (int s = 0; s < 5; ++s)
    if (q.state[s]) call(live_.SetState(i, s, *q.state[s]), kStateNames[s]);
  for (const auto& [emotion, value] : q.emotions) call(live_.SetEmotion(i, emotion, value), "emotions");
  if (q.conversation) call(live_.SetConversation(i, *q.conversation), "conversation");
  if (q.lod) call(live_.SetLod(i, *q.lod), "lod");
  if (q.set_target) call(live_.SetTarget(i, q.target ? q.target->data() : nullptr), "target");
  if (q.blink) call(enl_character_request_blink(context, h), "blink");
  if (q.still) {
    call(enl_character_set_blink_rate(context, h, 0), "still");
    call(enl_character_set_gaze_wander(context, h, 0, 0), "still");
    call(enl_character_set_idle_noise(context, h, 0, 1), "still");
    call(enl_character_set_breathing(context, h, 12, 0), "still");
  }
  return ok;
}

json LiveScene::SceneJson() const {
  enl_context* context = live_.context();
  json out = json::object();
  out["characters"] = json::array();
  const auto& characters = live_.characters();
  for (size_t i = 0; i < characters.size(); ++i) {
    const auto& c = characters[i];
    json j;
    j["id"] = scenario_->characters[i].id;
    // No model URL when Load baked none (an empty cache folder).
    j["model"] = i < model_index_.size() ? json("/models/" + std::to_string(model_index_[i]) + ".glb") : json(nullptr);
    j["position"] = c.position;
    j["yaw_deg"] = c.yaw_deg;
    j["scale"] = c.scale;
    j["forward"] = {c.rig_info.forward[0], c.rig_info.forward[1], c.rig_info.forward[2]};
    uint32_t n = 0;
    enl_character_get_morph_count(context, c.handle, &n);
    j["morphs"] = json::array();
    for (uint32_t m = 0; m < n; ++m) {
      const char* name = "";
      enl_character_get_morph_name(context, c.handle, m, &name);
      j["morphs"].push_back(name);
    }
    // Driven bones in pose order, each with its role so the page can find the head and eyes.
    enl_character_get_bone_count(context, c.handle, &n);
    j["bones"] = json::array();
    for (uint32_t b = 0; b < n; ++b) j["bones"].push_back(json{{"name", ""}, {"role", ""}});
    uint32_t morphs = 0, bones = 0;
    enl_rig_get_counts(context, c.rig, &morphs, &bones);
    for (uint32_t b = 0; b < bones; ++b) {
      enl_rig_bone bone{};
      if (enl_rig_get_bone(context, c.rig, b, &bone) != ENL_OK || bone.driven_index < 0) continue;
      j["bones"][bone.driven_index] = json{{"name", bone.name}, {"role", bone.role}};
    }
    j["emotions"] = json::array();
    for (int e = 0; e < ENL_EMOTION_COUNT; ++e) j["emotions"].push_back(enl_emotion_name(e));
    out["characters"].push_back(std::move(j));
  }
  return out;
}

json LiveScene::PoseJson() const {
  enl_context* context = live_.context();
  json out;
  out["frame"] = frame_;
  out["time"] = live_.now();
  out["update_ns"] = update_ns_;
  out["update_ns_mean"] = update_ns_mean_;
  out["characters"] = json::array();
  std::vector<float> weights;
  std::vector<enl_bone_pose> poses;
  const auto& characters = live_.characters();
  for (size_t i = 0; i < characters.size(); ++i) {
    const auto& c = characters[i];
    json j;
    j["id"] = scenario_->characters[i].id;
    uint32_t n = 0;
    enl_character_get_morph_count(context, c.handle, &n);
    weights.assign(n, 0.0f);
    if (n) enl_character_get_morph_weights(context, c.handle, weights.data(), n);
    j["morphs"] = weights;
    enl_character_get_bone_count(context, c.handle, &n);
    poses.assign(n, enl_bone_pose{});
    if (n) enl_character_get_bone_poses(context, c.handle, ENL_BONE_SPACE_LOCAL, poses.data(), n);
    // Each driven bone's whole local transform: breathing lifts the shoulders and
    // expressions scale bones (a biceps), not only rotate them.
    json bones = json::array();
    for (const auto& p : poses)
      bones.push_back({p.rotation[0], p.rotation[1], p.rotation[2], p.rotation[3], p.translation[0],
                       p.translation[1], p.translation[2], p.scale[0], p.scale[1], p.scale[2]});
    j["bones"] = std::move(bones);
    enl_eyelid_state lids{};
    enl_character_get_eyelids(context, c.handle, &lids);
    j["blink"] = {lids.blink[0], lids.blink[1]};
    enl_gaze_state gaze{};
    enl_character_get_gaze(context, c.handle, &gaze);
    j["head_yaw_deg"] = gaze.head_yaw_deg;
    j["head_pitch_deg"] = gaze.head_pitch_deg;
    const auto& in = c.inputs;
    const float state[5] = {in.fatigue, in.pain, in.pleasure, in.arousal, in.dominance};
    json states;
    for (int s = 0; s < 5; ++s) states[kStateNames[s]] = state[s];
    j["state"] = states;
    json emotions;
    for (int e = 0; e < ENL_EMOTION_COUNT; ++e) emotions[enl_emotion_name(e)] = in.emotion[e];
    j["emotions"] = emotions;
    j["conversation"] = kConversationNames[in.conversation];
    j["lod"] = c.lod;
    j["target"] = in.has_target ? json{in.target[0], in.target[1], in.target[2]} : json(nullptr);
    out["characters"].push_back(std::move(j));
  }
  return out;
}

}  // namespace viewer
