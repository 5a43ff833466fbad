// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Rigs: the built-in character and glTF files.
#include <algorithm>
#include <cstdio>
#include <new>
#include <string>

#include "c_api_checks.h"
#include "c_api_rig_internal.h"
#include "enliven/animation/default_character.h"
#include "enliven/animation/gltf_io.h"
#include "enliven/runtime/rig_mapping.h"

namespace enliven::bridge {
namespace {

void CopyMappingError(const MappingError& e, enl_mapping_error* out) {
  if (!out) return;
  *out = enl_mapping_error{};
  out->line = e.line;
  out->column = e.column;
  std::snprintf(out->key, sizeof(out->key), "%s", e.key.c_str());
}

// Builds the rig, binds it (with the mapping, if any) and stores it. `mapping` may be null.
enl_result AddRigEntry(enl_context* context, animation::RigDesc desc, const RigMappingDesc* mapping,
                       const char* fn, enl_rig* out_rig, enl_mapping_error* out_error) {
  if (context->rigs.size() >= context->max_rigs &&
      std::all_of(context->rigs.begin(), context->rigs.end(),
                  [](const enl_context::RigSlot& s) { return s.rig != nullptr; }))
    return Fail(ENL_ERROR_CAPACITY, "%s: the context already holds max_rigs = %u rigs", fn,
                context->max_rigs);
  runtime::RigEntryError error;
  std::string warning;
  auto entry = runtime::BuildRigEntry(std::move(desc), mapping, &context->hooks, &error, &warning);
  if (!entry) {
    if (error.kind == runtime::RigEntryError::Kind::kInvalidMapping)
      CopyMappingError(error.mapping, out_error);
    return Fail(ENL_ERROR_INVALID_DATA, "%s: %s", fn, error.message.c_str());
  }
  if (!warning.empty()) context->Log(ENL_LOG_WARNING, warning.c_str());
  const uint32_t id = context->AddRig(std::move(entry));
  if (id == 0) return Fail(ENL_ERROR_CAPACITY, "%s: no free rig slot", fn);
  out_rig->id = id;
  return ENL_OK;
}

enl_result LoadError(animation::GltfErrorKind kind, const std::string& error, const char* fn) {
  using animation::GltfErrorKind;
  const enl_result r = kind == GltfErrorKind::kIo            ? ENL_ERROR_IO
                       : kind == GltfErrorKind::kUnsupported ? ENL_ERROR_UNSUPPORTED
                       : kind == GltfErrorKind::kOutOfMemory ? ENL_ERROR_OUT_OF_MEMORY
                                                             : ENL_ERROR_INVALID_DATA;
  return Fail(r, "%s: %s", fn, error.c_str());
}

}  // namespace

enl_result CreateRig(enl_context* context, const enl_rig_desc* desc, enl_rig* out_rig,
                     enl_mapping_error* out_error, const char* fn) {
  ENL_TRY(CheckContext(context, fn));
  ENL_TRY(CheckPointer(desc, "desc", fn));
  ENL_TRY(CheckPointer(desc->path, "desc->path", fn));
  ENL_TRY(CheckPointer(out_rig, "out_rig", fn));
  if (out_error) *out_error = enl_mapping_error{};
  if (desc->mapping_json && desc->mapping_path)
    return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: give mapping_json or mapping_path, not both", fn);
  try {
    RigMappingDesc mapping;
    const RigMappingDesc* use_mapping = nullptr;
    MappingError mapping_error;
    if (desc->mapping_json) {
      const char* name = desc->mapping_name ? desc->mapping_name : "mapping";
      if (!ParseRigMapping(desc->mapping_json, name, &mapping, &mapping_error)) {
        CopyMappingError(mapping_error, out_error);
        return Fail(ENL_ERROR_INVALID_DATA, "%s: %s", fn, FormatMappingError(mapping_error).c_str());
      }
      use_mapping = &mapping;
    } else if (desc->mapping_path) {
      bool io = false;
      if (!LoadRigMappingFile(desc->mapping_path, &mapping, &mapping_error, &io)) {
        CopyMappingError(mapping_error, out_error);
        return Fail(io ? ENL_ERROR_IO : ENL_ERROR_INVALID_DATA, "%s: %s", fn,
                    FormatMappingError(mapping_error).c_str());
      }
      use_mapping = &mapping;
    }
    animation::RigDesc rig;
    std::string error;
    animation::GltfErrorKind kind{};
    if (!animation::LoadRigDescFromGltfFile(desc->path, &rig, &error, &kind))
      return LoadError(kind, error, fn);
    return AddRigEntry(context, std::move(rig), use_mapping, fn, out_rig, out_error);
  } catch (const std::bad_alloc&) {
    return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory loading '%s'", fn, desc->path);
  } catch (const std::exception& e) {
    return Fail(ENL_ERROR_INVALID_DATA, "%s: '%s': %s", fn, desc->path, e.what());
  } catch (...) {
    return Fail(ENL_ERROR_INVALID_DATA, "%s: '%s': unexpected failure", fn, desc->path);
  }
}

enl_result CreateRigFromDesc(enl_context* context, animation::RigDesc desc,
                             const RigMappingDesc* mapping, enl_rig* out_rig) {
  return Guarded("CreateRigFromDesc", [&]() -> enl_result {
    constexpr const char* fn = "CreateRigFromDesc";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_rig, "out_rig", fn));
    return AddRigEntry(context, std::move(desc), mapping, fn, out_rig, nullptr);
  });
}

}  // namespace enliven::bridge

using enliven::bridge::CheckContext;
using enliven::bridge::CheckPointer;
using enliven::bridge::Fail;

extern "C" {

enl_result enl_rig_create_builtin(enl_context* context, enl_rig* out_rig) {
  return enliven::bridge::Guarded(context, "enl_rig_create_builtin", [&]() -> enl_result {
    constexpr const char* fn = "enl_rig_create_builtin";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_rig, "out_rig", fn));
    try {
      return enliven::bridge::AddRigEntry(context, enliven::animation::MakeDefaultCharacterDesc(),
                                          nullptr, fn, out_rig, nullptr);
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
    }
  });
}

enl_result enl_rig_create_from_file(enl_context* context, const char* path, enl_rig* out_rig) {
  return enliven::bridge::Guarded(context, "enl_rig_create_from_file", [&]() -> enl_result {
    enl_rig_desc desc{};
    desc.path = path;
    return enliven::bridge::CreateRig(context, &desc, out_rig, nullptr, "enl_rig_create_from_file");
  });
}

enl_result enl_rig_create(enl_context* context, const enl_rig_desc* desc, enl_rig* out_rig,
                          enl_mapping_error* out_error) {
  return enliven::bridge::Guarded(context, "enl_rig_create", [&]() -> enl_result {
    return enliven::bridge::CreateRig(context, desc, out_rig, out_error, "enl_rig_create");
  });
}

enl_result enl_rig_destroy(enl_context* context, enl_rig rig) {
  return enliven::bridge::Guarded(context, "enl_rig_destroy", [&]() -> enl_result {
    constexpr const char* fn = "enl_rig_destroy";
    ENL_TRY(CheckContext(context, fn));
    if (!context->FindRig(rig))
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: rig handle 0x%08x is not alive", fn, rig.id);
    context->RemoveRig(rig);
    return ENL_OK;
  });
}

enl_result enl_rig_get_counts(const enl_context* context, enl_rig rig, uint32_t* out_morph_count,
                              uint32_t* out_bone_count) {
  return enliven::bridge::Guarded(context, "enl_rig_get_counts", [&]() -> enl_result {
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
  });
}

enl_result enl_rig_get_info(const enl_context* context, enl_rig rig, enl_rig_info* out_info) {
  return enliven::bridge::Guarded(context, "enl_rig_get_info", [&]() -> enl_result {
    constexpr const char* fn = "enl_rig_get_info";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_info, "out_info", fn));
    const auto* entry = context->FindRig(rig);
    if (!entry)
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: rig handle 0x%08x is not alive", fn, rig.id);
    const auto& e = **entry;
    enl_rig_info info{};
    info.format = static_cast<int32_t>(e.rig.source().format);
    info.facing_source = static_cast<int32_t>(e.facing.source);
    for (int k = 0; k < 3; ++k) {
      info.forward[k] = e.facing.forward[k];
      info.up[k] = e.facing.up[k];
    }
    info.bone_count = static_cast<uint32_t>(e.rig.bones().size());
    info.morph_count = static_cast<uint32_t>(e.rig.morph_names().size());
    info.expression_count = static_cast<uint32_t>(e.rig.source().expressions.size());
    info.binding_count = static_cast<uint32_t>(e.report.size());
    *out_info = info;
    return ENL_OK;
  });
}

enl_result enl_rig_get_bone(const enl_context* context, enl_rig rig, uint32_t index,
                            enl_rig_bone* out_bone) {
  return enliven::bridge::Guarded(context, "enl_rig_get_bone", [&]() -> enl_result {
    constexpr const char* fn = "enl_rig_get_bone";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_bone, "out_bone", fn));
    const auto* entry = context->FindRig(rig);
    if (!entry)
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: rig handle 0x%08x is not alive", fn, rig.id);
    const auto& e = **entry;
    const auto bones = e.rig.bones();
    if (index >= bones.size())
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: index %u is not below the bone count %zu", fn,
                  index, bones.size());
    const enliven::animation::Bone& b = bones[index];
    enl_rig_bone out{};
    out.name = b.name.c_str();
    // The role names are string literals (channels.cpp), so their storage is static.
    out.role = "";
    for (int r = 0; r < enliven::animation::kBoneRoleCount; ++r)
      if (e.binding.bone[r] == static_cast<int32_t>(index)) {
        out.role = enliven::animation::BoneRoleName(static_cast<enliven::animation::BoneRole>(r)).data();
        break;
      }
    out.parent = b.parent;
    out.driven_index = -1;
    for (size_t k = 0; k < e.driven_bones.size(); ++k)
      if (e.driven_bones[k] == static_cast<int32_t>(index)) out.driven_index = static_cast<int32_t>(k);
    const enliven::animation::Transform& t = b.rest;
    for (int k = 0; k < 3; ++k) {
      out.translation[k] = t.translation[k];
      out.scale[k] = t.scale[k];
    }
    out.rotation[0] = t.rotation.x;
    out.rotation[1] = t.rotation.y;
    out.rotation[2] = t.rotation.z;
    out.rotation[3] = t.rotation.w;
    *out_bone = out;
    return ENL_OK;
  });
}

enl_result enl_rig_get_binding_entry(const enl_context* context, enl_rig rig, uint32_t index,
                                     enl_binding_entry* out_entry) {
  return enliven::bridge::Guarded(context, "enl_rig_get_binding_entry", [&]() -> enl_result {
    constexpr const char* fn = "enl_rig_get_binding_entry";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_entry, "out_entry", fn));
    const auto* entry = context->FindRig(rig);
    if (!entry)
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: rig handle 0x%08x is not alive", fn, rig.id);
    const auto& report = (*entry)->report;
    if (index >= report.size())
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: index %u is not below the entry count %zu", fn,
                  index, report.size());
    const enliven::runtime::BindingReportEntry& r = report[index];
    out_entry->kind = static_cast<int32_t>(r.kind);
    out_entry->channel = r.channel.c_str();
    out_entry->bound_to = r.bound_to.c_str();
    out_entry->source = r.source.c_str();
    out_entry->note = r.note.c_str();
    return ENL_OK;
  });
}

enl_result enl_rig_get_binding_report(const enl_context* context, enl_rig rig,
                                      const char** out_text) {
  return enliven::bridge::Guarded(context, "enl_rig_get_binding_report", [&]() -> enl_result {
    constexpr const char* fn = "enl_rig_get_binding_report";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_text, "out_text", fn));
    const auto* entry = context->FindRig(rig);
    if (!entry)
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: rig handle 0x%08x is not alive", fn, rig.id);
    *out_text = (*entry)->report_text.c_str();
    return ENL_OK;
  });
}

}  // extern "C"
