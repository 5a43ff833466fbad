// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// `enliven bake`: a short idle (optionally with emotions and a look to one side), or a
// scenario's characters, written back onto their models as animations.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "tool_common.h"

namespace enliven::tool {
namespace {

struct BakeOptions {
  std::string out = "enliven_bake.glb";
  float seconds = 10.0f;
  float fps = 30.0f;
  uint64_t seed = 1;
  std::vector<std::string> emotions;  // NAME or NAME=INTENSITY
  float look_yaw_deg = 0.0f;          // a target this far to the character's left
  bool look = false;
  std::string scenario;  // bake this scenario's characters instead
  bool each = false;     // one file per character instead of one scene
  std::string assets;
};

// With --each: OUT.glb for one character; OUT_ID.glb for each of several.
std::string OutputFor(const std::string& out, const std::string& id, size_t count) {
  if (count == 1) return out;
  std::filesystem::path p(out);
  const std::string stem = p.stem().string() + "_" + id + ".glb";
  return (p.parent_path() / stem).string();
}

int BakeScenario(const BakeOptions& b) {
  const std::string assets = AssetsDir(b.assets);
  scenario::Scenario s;
  switch (LoadScenario(b.scenario, assets, &s)) {
    case Loaded::kOk: break;
    case Loaded::kFailed: return 1;
    case Loaded::kSkipped: return kExitSkipped;
  }
  // One recorder per character, made at the first frame (the rest pose) and fed every frame.
  std::vector<enl_recorder*> recorders;
  bool recording_failed = false;
  scenario::RunOptions options;
  options.on_frame = [&](enl_context* context, const std::vector<enl_character>& characters) {
    if (recorders.empty()) {
      for (enl_character c : characters) {
        enl_recorder* r = nullptr;
        if (enl_recorder_create(context, c, &r) != ENL_OK) recording_failed = true;
        recorders.push_back(r);
      }
    }
    for (enl_recorder* r : recorders)
      if (r && enl_recorder_capture(r) != ENL_OK) recording_failed = true;
  };
  scenario::RunResult run;
  int status = 0;
  auto write_each = [&]() {
    for (size_t i = 0; i < recorders.size(); ++i) {
      if (!recorders[i]) continue;
      const std::string out = OutputFor(b.out, s.characters[i].id, recorders.size());
      if (enl_recorder_write_glb(recorders[i], out.c_str()) != ENL_OK) {
        std::fprintf(stderr, "enliven: bake %s: %s\n", s.characters[i].id.c_str(), enl_last_error());
        status = 1;
      } else {
        uint32_t n = 0;
        enl_recorder_get_frame_count(recorders[i], &n);
        std::printf("wrote %s: %s, %u frames\n", out.c_str(), s.characters[i].id.c_str(), n);
      }
    }
  };
  // One scene: every character under its id, placed where the run's first frame had it
  // (a later `place` event moves the character in the run, not in the file).
  auto write_scene = [&]() {
    std::vector<const char*> names;
    std::vector<float> world;
    for (size_t i = 0; i < recorders.size(); ++i) {
      names.push_back(s.characters[i].id.c_str());
      const auto& frames = run.trace.characters[i].frames;
      const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
      const float* m = frames.empty() ? identity : frames.front().world;
      world.insert(world.end(), m, m + 16);
    }
    if (enl_recorder_write_scene_glb(recorders.data(), static_cast<uint32_t>(recorders.size()),
                                     names.data(), world.data(), b.out.c_str()) != ENL_OK) {
      std::fprintf(stderr, "enliven: bake: %s\n", enl_last_error());
      status = 1;
      return;
    }
    uint32_t n = 0;
    enl_recorder_get_frame_count(recorders[0], &n);
    std::printf("wrote %s: %zu characters, %u frames\n", b.out.c_str(), recorders.size(), n);
  };
  // Recorders are written and destroyed while the run's context is still alive.
  options.on_finish = [&](enl_context*, const std::vector<enl_character>&) {
    if (!recording_failed) {
      if (b.each || recorders.size() == 1) write_each();
      else write_scene();
    }
    for (enl_recorder* r : recorders) enl_recorder_destroy(r);
    recorders.clear();
  };
  const bool ok = RunWithProgress(s, options, &run);
  if (!ok) return 1;
  if (recording_failed) {
    std::fprintf(stderr, "enliven: recording: %s\n", enl_last_error());
    return 1;
  }
  return status;
}

int Bake(const RigOptions& o, const BakeOptions& b) {
  enl_context* context = nullptr;
  enl_rig rig{};
  if (!OpenRig(o, &context, &rig)) return 1;
  enl_character npc{};
  enl_character_desc desc{};
  desc.rig = rig;
  desc.seed = b.seed;
  auto fail = [&](const char* what) {
    std::fprintf(stderr, "enliven: %s: %s\n", what, enl_last_error());
    enl_context_destroy(context);
    return 1;
  };
  if (enl_character_create(context, &desc, &npc) != ENL_OK) return fail("character");
  for (const std::string& e : b.emotions) {
    const size_t eq = e.find('=');
    const std::string name = e.substr(0, eq);
    float v = 1.0f;
    if (eq != std::string::npos) {
      char* end = nullptr;
      const std::string value = e.substr(eq + 1);
      v = std::strtof(value.c_str(), &end);
      if (value.empty() || *end != '\0') {
        std::fprintf(stderr, "enliven: --emotion %s: '%s' is not a number\n", e.c_str(), value.c_str());
        enl_context_destroy(context);
        return 1;
      }
    }
    if (enl_character_set_emotion_by_name(context, npc, name.c_str(), v) != ENL_OK)
      return fail("emotion");
  }
  if (b.look) {
    // 2 m away at eye height (the rig's facing: the gaze solves in its own frame).
    enl_rig_info info{};
    enl_rig_get_info(context, rig, &info);
    const float yaw = b.look_yaw_deg * 3.14159265f / 180.0f;
    const float left[3] = {info.up[1] * info.forward[2] - info.up[2] * info.forward[1],
                           info.up[2] * info.forward[0] - info.up[0] * info.forward[2],
                           info.up[0] * info.forward[1] - info.up[1] * info.forward[0]};
    float target[3];
    for (int k = 0; k < 3; ++k)
      target[k] = 2.0f * (std::cos(yaw) * info.forward[k] + std::sin(yaw) * left[k]) + 1.5f * info.up[k];
    if (enl_character_set_attention_target(context, npc, target) != ENL_OK) return fail("target");
  }
  enl_recorder* recorder = nullptr;
  if (enl_recorder_create(context, npc, &recorder) != ENL_OK) return fail("recorder");
  const int frames = static_cast<int>(std::lround(b.seconds * b.fps));
  for (int f = 0; f <= frames; ++f) {
    if (f > 0) enl_context_update(context, 1.0f / b.fps);
    enl_recorder_capture(recorder);
  }
  const enl_result r = enl_recorder_write_glb(recorder, b.out.c_str());
  enl_recorder_destroy(recorder);
  if (r != ENL_OK) return fail("bake");
  std::printf("wrote %s: %d frames at %g fps\n", b.out.c_str(), frames + 1, static_cast<double>(b.fps));
  enl_context_destroy(context);
  return 0;
}

}  // namespace

Command AddBakeCommand(CLI::App& app) {
  auto rig = std::make_shared<RigOptions>();
  auto bake = std::make_shared<BakeOptions>();
  CLI::App* b = app.add_subcommand("bake", "Run an idle on the model and write it back as an animation");
  b->add_option("model", rig->model, "The .gltf, .glb or .vrm file ('builtin' for the built-in character)");
  b->add_option("--scenario", bake->scenario,
                "Bake this scenario's characters instead: one .glb holding them all, placed")
      ->check(CLI::ExistingFile);
  b->add_flag("--each", bake->each, "With --scenario: one .glb per character (OUT_ID.glb) instead");
  AddAssetsOption(b, &bake->assets);
  b->add_option("--mapping", rig->mapping, "A mapping file");
  b->add_option("-o,--out", bake->out, "The .glb to write")->capture_default_str();
  b->add_option("--seconds", bake->seconds, "Simulated seconds")->check(CLI::Range(0.1f, 3600.0f))->capture_default_str();
  b->add_option("--fps", bake->fps, "Frames per second of the bake")->check(CLI::Range(1.0f, 240.0f))->capture_default_str();
  b->add_option("--seed", bake->seed, "The character's seed (non-zero)")->check(CLI::Range(1ull, ~0ull));
  b->add_option("--emotion", bake->emotions, "An emotion to show, NAME or NAME=INTENSITY (joy, anger, ...)");
  b->add_option("--look", bake->look_yaw_deg, "Look at a point this many degrees to the character's left")
      ->check(CLI::Range(-180.0f, 180.0f))
      ->each([bake](const std::string&) { bake->look = true; });
  return {b, [rig, bake] {
            if (!bake->scenario.empty()) {
              if (!rig->model.empty()) {
                std::fprintf(stderr, "enliven: bake: give a model or --scenario, not both\n");
                return 1;
              }
              return BakeScenario(*bake);
            }
            if (rig->model.empty()) {
              std::fprintf(stderr, "enliven: bake: give a model (or 'builtin') or --scenario\n");
              return 1;
            }
            return Bake(*rig, *bake);
          }};
}

}  // namespace enliven::tool
