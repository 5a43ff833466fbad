// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The live viewer's control posts (POST /api/control, demos/viewer/control.h): the input is
// the request body, one post or a JSON array of posts applied in turn, each followed by a
// frame, on a fresh two-character scene (the viewer listens on localhost, but any page
// the browser runs can post to it). Nothing may crash; a refused post changes nothing the
// pose reports; an accepted one is echoed as set; every pose keeps the header's promises.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "control.h"
#include "fuzz_common.h"
#include "live_scene.h"
#include "scenario.h"

namespace {

using nlohmann::json;

// Two NPCs talking, one with a moving target, so that a post meets a timeline too.
constexpr std::string_view kScene = R"({
  "duration": 10,
  "characters": [{"id": "a", "model": "builtin", "seed": 3, "position": [0, 0, 0]},
                 {"id": "b", "model": "builtin", "seed": 5, "position": [0, 0, 1.2], "yaw_deg": 180}],
  "timeline": [{"at": 0, "who": "a", "target": {"character": "b"}},
               {"at": 0, "who": "b", "target": {"path": [[0, 1, 1.6, 0], [1, -1, 1.6, 1]], "loop": true}},
               {"at": 0.05, "who": "b", "conversation": "speaking"}]
})";

const enliven::scenario::Scenario& Scene() {
  static const enliven::scenario::Scenario scene = [] {
    enliven::scenario::Scenario s;
    enliven::scenario::ScenarioError error;
    if (!enliven::scenario::ParseScenario(kScene, "fuzz_viewer_control", {}, &s, &error))
      enliven::fuzz::Violation("the fuzz scene does not parse", 0);
    return s;
  }();
  return scene;
}

// What the pose reports of what a character was told, as text.
std::string Told(const json& character) {
  json told;
  for (const char* key : {"state", "emotions", "conversation", "lod", "target"}) told[key] = character[key];
  return told.dump();
}

void Post(viewer::LiveScene& scene, const json& body) {
  viewer::ControlRequest request;
  std::string error;
  const json before = scene.PoseJson()["characters"];
  const bool parsed = viewer::ParseControl(body, &request, &error);
  const bool applied = parsed && scene.Control(request, &error);
  if (!applied) {
    if (error.empty()) enliven::fuzz::Violation("a refused post without a reason", 0);
    const json after = scene.PoseJson()["characters"];
    for (size_t i = 0; i < after.size(); ++i)
      if (Told(after[i]) != Told(before[i])) enliven::fuzz::Violation("a refused post changed a character", static_cast<double>(i));
  } else {
    const int32_t i = scene.live().Index(request.id);
    const json now = scene.PoseJson()["characters"][static_cast<size_t>(i)];
    for (int s = 0; s < 5; ++s)
      if (request.state[s] && now["state"][viewer::kStateNames[s]].get<float>() != *request.state[s])
        enliven::fuzz::Violation("a state was not echoed as set", s);
    if (request.lod && now["lod"].get<int>() != *request.lod) enliven::fuzz::Violation("lod not echoed", 0);
    if (request.set_target && now["target"].is_null() != !request.target)
      enliven::fuzz::Violation("target not echoed", 0);
  }
  std::string step_error;
  if (!scene.Step(1.0f / 60.0f, &step_error)) enliven::fuzz::Violation("a frame failed after a post", 0);
  for (const enliven::scenario::LiveScenario::Character& c : scene.live().characters())
    enliven::fuzz::ReadAndCheckPose(scene.live().context(), c.handle);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const json body = json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (body.is_discarded()) return 0;
  viewer::LiveScene scene;
  std::string error;
  if (!scene.Load(Scene(), "", &error)) enliven::fuzz::Violation("the fuzz scene does not load", 0);
  if (scene.SceneJson()["characters"].size() != 2) enliven::fuzz::Violation("the scene lists its characters", 0);
  if (body.is_array() && !body.empty() && body[0].is_object()) {
    size_t posts = 0;
    for (const json& post : body)
      if (++posts <= 16) Post(scene, post);
  } else {
    Post(scene, body);
  }
  return 0;
}
