// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Rigs: the built-in character and glTF files.
#include <algorithm>
#include <new>
#include <string>

#include "c_api_checks.h"
#include "enliven/animation/default_character.h"
#include "enliven/animation/gltf_io.h"

namespace enliven::bridge {
namespace {

enl_result AddRigEntry(enl_context* context, animation::RigDesc desc, const char* fn,
                       enl_rig* out_rig) {
  if (context->rigs.size() >= context->max_rigs &&
      std::all_of(context->rigs.begin(), context->rigs.end(),
                  [](const enl_context::RigSlot& s) { return s.rig != nullptr; }))
    return Fail(ENL_ERROR_CAPACITY, "%s: the context already holds max_rigs = %u rigs", fn,
                context->max_rigs);
  auto entry = std::allocate_shared<RigEntry>(HookAllocator<RigEntry>(&context->hooks));
  std::string error;
  if (!animation::Rig::Build(std::move(desc), &entry->rig, &error))
    return Fail(ENL_ERROR_INVALID_DATA, "%s: %s", fn, error.c_str());
  entry->binding = animation::BindRig(entry->rig);
  for (int32_t bone : entry->binding.bone)
    if (bone >= 0 && std::find(entry->driven_bones.begin(), entry->driven_bones.end(), bone) ==
                         entry->driven_bones.end())
      entry->driven_bones.push_back(bone);
  entry->facing = animation::DetectFacing(entry->rig, entry->binding);
  entry->body = MakeBodyBinding(entry->rig, entry->binding, entry->driven_bones, entry->facing);
  entry->gaze = MakeGazeBinding(entry->rig, entry->binding, entry->driven_bones, entry->facing);
  const auto scratch = static_cast<int32_t>(entry->rig.morph_names().size());
  for (int c = 0; c < animation::kMorphChannelCount; ++c)
    entry->face_index[c] = entry->binding.morph[c] >= 0 ? entry->binding.morph[c] : scratch;
  using animation::MorphChannel;
  if (entry->binding.morph[static_cast<int>(MorphChannel::kEyeBlinkLeft)] < 0 ||
      entry->binding.morph[static_cast<int>(MorphChannel::kEyeBlinkRight)] < 0) {
    const std::string message = "rig '" + entry->rig.name() +
                                "' has no eyeBlinkLeft/eyeBlinkRight morph targets: its "
                                "characters will not show blinks";
    context->Log(ENL_LOG_WARNING, message.c_str());
  }
  const uint32_t id = context->AddRig(std::move(entry));
  if (id == 0) return Fail(ENL_ERROR_CAPACITY, "%s: no free rig slot", fn);
  out_rig->id = id;
  return ENL_OK;
}

}  // namespace
}  // namespace enliven::bridge

using enliven::bridge::CheckContext;
using enliven::bridge::CheckPointer;
using enliven::bridge::Fail;

extern "C" {

enl_result enl_rig_create_builtin(enl_context* context, enl_rig* out_rig) {
  constexpr const char* fn = "enl_rig_create_builtin";
  ENL_TRY(CheckContext(context, fn));
  ENL_TRY(CheckPointer(out_rig, "out_rig", fn));
  try {
    return enliven::bridge::AddRigEntry(context, enliven::animation::MakeDefaultCharacterDesc(),
                                        fn, out_rig);
  } catch (const std::bad_alloc&) {
    return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
  }
}

enl_result enl_rig_create_from_file(enl_context* context, const char* path, enl_rig* out_rig) {
  constexpr const char* fn = "enl_rig_create_from_file";
  ENL_TRY(CheckContext(context, fn));
  ENL_TRY(CheckPointer(path, "path", fn));
  ENL_TRY(CheckPointer(out_rig, "out_rig", fn));
  try {
    enliven::animation::RigDesc desc;
    std::string error;
    enliven::animation::GltfErrorKind kind{};
    if (!enliven::animation::LoadRigDescFromGltfFile(path, &desc, &error, &kind)) {
      using enliven::animation::GltfErrorKind;
      const enl_result r = kind == GltfErrorKind::kIo            ? ENL_ERROR_IO
                           : kind == GltfErrorKind::kUnsupported ? ENL_ERROR_UNSUPPORTED
                                                                 : ENL_ERROR_INVALID_DATA;
      return Fail(r, "%s: %s", fn, error.c_str());
    }
    return enliven::bridge::AddRigEntry(context, std::move(desc), fn, out_rig);
  } catch (const std::bad_alloc&) {
    return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory loading '%s'", fn, path);
  }
}

enl_result enl_rig_destroy(enl_context* context, enl_rig rig) {
  constexpr const char* fn = "enl_rig_destroy";
  ENL_TRY(CheckContext(context, fn));
  if (!context->FindRig(rig))
    return Fail(ENL_ERROR_INVALID_HANDLE, "%s: rig handle 0x%08x is not alive", fn, rig.id);
  context->RemoveRig(rig);
  return ENL_OK;
}

enl_result enl_rig_get_counts(const enl_context* context, enl_rig rig, uint32_t* out_morph_count,
                              uint32_t* out_bone_count) {
  constexpr const char* fn = "enl_rig_get_counts";
  ENL_TRY(CheckContext(context, fn));
  ENL_TRY(CheckPointer(out_morph_count, "out_morph_count", fn));
  ENL_TRY(CheckPointer(out_bone_count, "out_bone_count", fn));
  const auto* entry = context->FindRig(rig);
  if (!entry)
    return Fail(ENL_ERROR_INVALID_HANDLE, "%s: rig handle 0x%08x is not alive", fn, rig.id);
  *out_morph_count = static_cast<uint32_t>((*entry)->rig.morph_names().size());
  *out_bone_count = static_cast<uint32_t>((*entry)->rig.bones().size());
  return ENL_OK;
}

}  // extern "C"
