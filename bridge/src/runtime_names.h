// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The runtime's names that the C shim uses, declared in the shim's namespace so each shim
// file reads as before. The dependency goes one way: the shim includes the runtime, never
// the reverse.

#include "enliven/enliven.h"
#include "enliven/runtime/allocator.h"
#include "enliven/runtime/character_pool.h"
#include "enliven/runtime/rig_entry.h"
#include "enliven/runtime/rig_mapping.h"

namespace enliven::bridge {

using runtime::BindingReportEntry;
using runtime::CharacterPool;
using runtime::CharacterSetup;
using runtime::FormatMappingError;
using runtime::GazeInput;
using runtime::GazeSettings;
using runtime::HookAllocator;
using runtime::Hooks;
using runtime::kLodCount;
using runtime::LoadRigMappingFile;
using runtime::Lod;
using runtime::MappingError;
using runtime::ParseRigMapping;
using runtime::PoseBuffers;
using runtime::RigEntry;
using runtime::RigMappingDesc;

/// The runtime's allocator hooks from the C API's (the same three fields).
inline Hooks HooksOf(const enl_allocator& a) { return Hooks{{a.alloc, a.free, a.user_data}}; }

}  // namespace enliven::bridge
