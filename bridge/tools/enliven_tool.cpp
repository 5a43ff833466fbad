// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// `enliven`: the command line. `inspect` prints what Enliven binds on a glTF/VRM file;
// `bake` runs a short idle (optionally with an emotion and a look to one side) and writes
// it back onto the model as an animation. It uses only the public C API.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "enliven/enliven.h"

namespace {

struct RigOptions {
  std::string model;
  std::string mapping;
};

// Creates the context and the rig; prints why on failure.
bool OpenRig(const RigOptions& o, enl_context** context, enl_rig* rig) {
  if (enl_context_create(nullptr, context) != ENL_OK) {
    std::fprintf(stderr, "enliven: %s\n", enl_last_error());
    return false;
  }
  enl_rig_desc desc{};
  const bool builtin = o.model == "builtin";
  desc.path = o.model.c_str();
  desc.mapping_path = o.mapping.empty() ? nullptr : o.mapping.c_str();
  const enl_result r = builtin ? enl_rig_create_builtin(*context, rig)
                               : enl_rig_create(*context, &desc, rig, nullptr);
  if (r != ENL_OK) {
    std::fprintf(stderr, "enliven: %s (%s)\n", enl_last_error(), enl_result_string(r));
    enl_context_destroy(*context);
    return false;
  }
  return true;
}

int Inspect(const RigOptions& o) {
  enl_context* context = nullptr;
  enl_rig rig{};
  if (!OpenRig(o, &context, &rig)) return 1;
  const char* text = nullptr;
  enl_rig_get_binding_report(context, rig, &text);
  std::fputs(text, stdout);
  enl_context_destroy(context);
  return 0;
}

struct BakeOptions {
  std::string out = "enliven_bake.glb";
  float seconds = 10.0f;
  float fps = 30.0f;
  uint64_t seed = 1;
  std::vector<std::string> emotions;  // NAME or NAME=INTENSITY
  float look_yaw_deg = 0.0f;          // a target this far to the character's left
  bool look = false;
};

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

int main(int argc, char** argv) {
  CLI::App app{"enliven: bind, inspect and bake living characters (docs/cli.md)"};
  app.require_subcommand(1);
  RigOptions rig;
  BakeOptions bake;

  CLI::App* inspect = app.add_subcommand("inspect", "Print what Enliven binds on a glTF/VRM file");
  inspect->add_option("model", rig.model, "The .gltf, .glb or .vrm file ('builtin' for the built-in character)")
      ->required();
  inspect->add_option("--mapping", rig.mapping, "A mapping file (docs/bring_your_own_character.md)");

  CLI::App* b = app.add_subcommand("bake", "Run an idle on the model and write it back as an animation");
  b->add_option("model", rig.model, "The .gltf, .glb or .vrm file ('builtin' for the built-in character)")
      ->required();
  b->add_option("--mapping", rig.mapping, "A mapping file");
  b->add_option("-o,--out", bake.out, "The .glb to write")->capture_default_str();
  b->add_option("--seconds", bake.seconds, "Simulated seconds")->check(CLI::Range(0.1f, 3600.0f))->capture_default_str();
  b->add_option("--fps", bake.fps, "Frames per second of the bake")->check(CLI::Range(1.0f, 240.0f))->capture_default_str();
  b->add_option("--seed", bake.seed, "The character's seed (non-zero)")->check(CLI::Range(1ull, ~0ull));
  b->add_option("--emotion", bake.emotions, "An emotion to show, NAME or NAME=INTENSITY (joy, anger, ...)");
  b->add_option("--look", bake.look_yaw_deg, "Look at a point this many degrees to the character's left")
      ->check(CLI::Range(-180.0f, 180.0f))
      ->each([&](const std::string&) { bake.look = true; });

  CLI11_PARSE(app, argc, argv);
  if (inspect->parsed()) return Inspect(rig);
  return Bake(rig, bake);
}
