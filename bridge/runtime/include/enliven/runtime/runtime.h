// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Enliven's per-frame runtime for C++ engines: everything the C API does per frame,
// without the C API. Link `Enliven::runtime` (CMake target enliven_runtime, from
// add_subdirectory of this tree) and include this header.
//
//   enliven::runtime::Hooks hooks;                      // {} = malloc/free
//   enliven::runtime::RigEntryError error;
//   auto rig = enliven::runtime::BuildRigEntry(std::move(desc), /*mapping=*/nullptr, &hooks,
//                                              &error, /*warning=*/nullptr);
//   enliven::runtime::CharacterPool pool(&hooks, /*capacity=*/10000);
//   const uint32_t id = pool.Create({rig, /*seed=*/42});  // 0: full
//   const uint32_t i = pool.Resolve(id);                 // dense index; moves on Destroy
//   pool.mood().targets(i).fatigue = 0.8f;                // the AI's state
//   pool.gaze().input(i).target = {0.0f, 1.6f, 2.0f};     // an attention target
//   pool.gaze().input(i).has_target = 1;
//   pool.Update(0, pool.size(), dt);                      // one frame, any slice, any thread
//   const PoseBuffers& pose = pool.pose(i);               // weights + driven-bone offsets
//
// What the C API adds over this is the checking (every argument, every handle, no
// exception past the boundary), handles with generations instead of dense indices, and
// the bulk reads in an engine's channel order. The runtime trusts its caller: a value
// out of range is the caller's bug here, where the C API would refuse it. Its types may
// change between minor releases; the C API's layout does not.
//
// The pieces, each in its own header:
// - rig_entry.h       a rig as its characters use it, built from an animation::RigDesc
// - rig_mapping.h     mapping files (bone and morph names, facing, expression rules)
// - character_pool.h  the characters, their per-frame stages and levels of detail
// - pose_buffers.h    what a frame writes per character
// - mood_stage.h, gaze_stage.h, body_pose.h, face_retarget.h, expression_channels.h:
//                     the stages, whose per-character inputs the pool hands out
// - allocator.h       the game's allocator hooks, used for all of the runtime's memory

#include "enliven/runtime/allocator.h"
#include "enliven/runtime/character_pool.h"
#include "enliven/runtime/pose_buffers.h"
#include "enliven/runtime/rig_entry.h"
#include "enliven/runtime/rig_mapping.h"
