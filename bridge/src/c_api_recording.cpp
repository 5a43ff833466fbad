// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Recording a character's poses and baking them to an animated .glb.
#include <cmath>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "c_api_checks.h"
#include "enliven/animation/gltf_io.h"
#include "enliven/animation/recording.h"

using enliven::bridge::CheckPointer;
using enliven::bridge::Fail;
using enliven::bridge::ResolveCharacter;

/// A recorder: offline tooling, so its frames live on the ordinary heap.
struct enl_recorder {
  enl_context* context = nullptr;
  enl_character character{};
  std::shared_ptr<const enliven::runtime::RigEntry> rig;
  enliven::animation::Recording recording;
};

extern "C" {

enl_result enl_recorder_create(enl_context* context, enl_character character,
                               enl_recorder** out_recorder) {
  return enliven::bridge::Guarded(context, "enl_recorder_create", [&]() -> enl_result {
    constexpr const char* fn = "enl_recorder_create";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(out_recorder, "out_recorder", fn));
    try {
      // Owned until it is handed out: copying the bone list may throw (LeakSanitizer found
      // the recorder leaked by CApiFailure.RecordingSurvivesEveryAllocationFailure).
      auto r = std::make_unique<enl_recorder>();
      r->context = context;
      r->character = character;
      r->rig = context->characters.pose(i).rig;
      r->recording.morph_count = context->characters.pose(i).morph_count();
      r->recording.bones = r->rig->driven_bones;
      *out_recorder = r.release();
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
    }
    return ENL_OK;
  });
}

enl_result enl_recorder_capture(enl_recorder* recorder) {
  return enliven::bridge::Guarded("enl_recorder_capture", [&]() -> enl_result {
    constexpr const char* fn = "enl_recorder_capture";
    ENL_TRY(CheckPointer(recorder, "recorder", fn));
    uint32_t i;
    ENL_TRY(ResolveCharacter(recorder->context, recorder->character, fn, &i));
    const auto& chars = recorder->context->characters;
    auto& rec = recorder->recording;
    const auto t = static_cast<float>(chars.time(i));
    if (!rec.times.empty() && t <= rec.times.back()) return ENL_OK;
    const auto& pose = chars.pose(i);
    try {
      rec.times.push_back(t);
      rec.weights.insert(rec.weights.end(), pose.weights.begin(),
                         pose.weights.begin() + pose.morph_count());
      const auto bones = recorder->rig->rig.bones();
      for (size_t b = 0; b < rec.bones.size(); ++b) {
        // Bones the engine posed itself are recorded as it posed them, so that a bake
        // shows them (the demo's bending arm).
        const auto& offset = pose.Source(static_cast<uint32_t>(b));
        rec.transforms.push_back(enliven::animation::ApplyOffset(bones[rec.bones[b]].rest, offset));
      }
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory after %zu frames", fn,
                  rec.times.size());
    }
    return ENL_OK;
  });
}

enl_result enl_recorder_get_frame_count(const enl_recorder* recorder, uint32_t* out_count) {
  return enliven::bridge::Guarded("enl_recorder_get_frame_count", [&]() -> enl_result {
    constexpr const char* fn = "enl_recorder_get_frame_count";
    ENL_TRY(CheckPointer(recorder, "recorder", fn));
    ENL_TRY(CheckPointer(out_count, "out_count", fn));
    *out_count = static_cast<uint32_t>(recorder->recording.frame_count());
    return ENL_OK;
  });
}

namespace {

// The recorder's bake as enl_recorder_write_glb writes it, in memory; `recorded` says
// whether the file's last animation is the recording.
enl_result BakeToMemory(const enl_recorder* recorder, const char* fn, std::vector<uint8_t>* out,
                        bool* recorded) {
  const auto& rig = recorder->rig->rig;
  // The built-in rig carries its own mesh; a rig read from a file is baked back onto that
  // file, so the user watches the recording on their own character.
  if (!rig.mesh() && rig.source().path.empty())
    return Fail(ENL_ERROR_UNSUPPORTED,
                "%s: rig '%s' carries no mesh and was not loaded from a file, so there is "
                "no model to bake onto",
                fn, rig.name().c_str());
  std::string error;
  const bool written =
      rig.mesh() ? enliven::animation::WriteGlbMemory(rig, &recorder->recording, out, &error)
                 : enliven::animation::WriteAnimatedSourceGlbMemory(rig, recorder->recording, out,
                                                                    &error, recorded);
  if (!written) return Fail(ENL_ERROR_IO, "%s: %s", fn, error.c_str());
  // The built-in rig's file holds one animation, the recording, when there are frames.
  if (rig.mesh()) *recorded = recorder->recording.frame_count() > 0;
  return ENL_OK;
}

enl_result WriteBytes(const std::vector<uint8_t>& bytes, const char* path, const char* fn) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (file)
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  if (!file) return Fail(ENL_ERROR_IO, "%s: cannot write '%s'", fn, path);
  return ENL_OK;
}

}  // namespace

enl_result enl_recorder_write_glb(const enl_recorder* recorder, const char* path) {
  return enliven::bridge::Guarded("enl_recorder_write_glb", [&]() -> enl_result {
    constexpr const char* fn = "enl_recorder_write_glb";
    ENL_TRY(CheckPointer(recorder, "recorder", fn));
    ENL_TRY(CheckPointer(path, "path", fn));
    try {
      std::vector<uint8_t> bytes;
      bool recorded = false;
      ENL_TRY(BakeToMemory(recorder, fn, &bytes, &recorded));
      return WriteBytes(bytes, path, fn);
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
    }
  });
}

enl_result enl_recorder_write_scene_glb(const enl_recorder* const* recorders, uint32_t count,
                                        const char* const* names, const float* world_matrices,
                                        const char* path) {
  return enliven::bridge::Guarded("enl_recorder_write_scene_glb", [&]() -> enl_result {
    constexpr const char* fn = "enl_recorder_write_scene_glb";
    ENL_TRY(CheckPointer(recorders, "recorders", fn));
    ENL_TRY(CheckPointer(path, "path", fn));
    if (count == 0) return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: count is 0", fn);
    for (uint32_t i = 0; i < count; ++i)
      if (!recorders[i])
        return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: recorders[%u] is NULL", fn, i);
    if (world_matrices)
      for (uint32_t k = 0; k < 16u * count; ++k)
        if (!std::isfinite(world_matrices[k]))
          return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: world_matrices[%u] is not finite", fn, k);
    try {
      std::vector<std::vector<uint8_t>> files(count);
      std::vector<enliven::animation::SceneCharacter> scene(count);
      for (uint32_t i = 0; i < count; ++i) {
        ENL_TRY(BakeToMemory(recorders[i], fn, &files[i], &scene[i].recorded_animation));
        scene[i].glb = files[i];
        scene[i].name = names && names[i] ? names[i] : "character " + std::to_string(i);
        if (world_matrices) scene[i].world = glm::make_mat4(world_matrices + 16u * i);
      }
      std::vector<uint8_t> bytes;
      std::string error;
      if (!enliven::animation::WriteSceneGlbMemory(scene, &bytes, &error))
        return Fail(ENL_ERROR_IO, "%s: %s", fn, error.c_str());
      return WriteBytes(bytes, path, fn);
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
    }
  });
}

void enl_recorder_destroy(enl_recorder* recorder) { delete recorder; }

}  // extern "C"
