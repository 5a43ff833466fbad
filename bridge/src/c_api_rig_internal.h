// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Internal, not part of the C API: adds a rig to a context from a description already in
// memory, exactly as enl_rig_create_from_file does after reading the file (build, bind,
// facing, report). For the fuzz targets (tests/fuzz), which must not write every input to
// a file; an application goes through enl_rig_create*.

#include "enliven/animation/rig.h"
#include "enliven/enliven.h"

namespace enliven::runtime {
struct RigMappingDesc;
}  // namespace enliven::runtime

namespace enliven::bridge {

/// `mapping` may be null (automatic binding only), else a parsed mapping (rig_mapping.h)
/// as enl_rig_create's mapping_json gives. Never throws. @return as enl_rig_create
/// (ENL_ERROR_INVALID_DATA when the rig does not build, ENL_ERROR_CAPACITY,
/// ENL_ERROR_OUT_OF_MEMORY).
enl_result CreateRigFromDesc(enl_context* context, animation::RigDesc desc,
                             const runtime::RigMappingDesc* mapping, enl_rig* out_rig);

}  // namespace enliven::bridge
