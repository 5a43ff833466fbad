// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// A rig from glTF text held in a test (the minimal rigs that fuzz findings reduce to), added
// to a context as enl_rig_create_from_file would after reading the file.

#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <string>

#include "c_api_rig_internal.h"
#include "enliven/animation/gltf_io.h"
#include "enliven/enliven.h"

namespace enliven::test {

/// Loads `gltf`, adds it to `ctx` and returns its handle; fails the test (and returns a null
/// handle) when the text does not load or the rig is refused.
inline enl_rig RigFromGltfText(enl_context* ctx, const std::string& gltf) {
  animation::RigDesc desc;
  std::string error;
  const bool loaded = animation::LoadRigDescFromGltfMemory(
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(gltf.data()), gltf.size()), &desc,
      &error);
  EXPECT_TRUE(loaded) << error;
  enl_rig rig{};
  if (!loaded) return rig;
  EXPECT_EQ(bridge::CreateRigFromDesc(ctx, std::move(desc), nullptr, &rig), ENL_OK)
      << enl_last_error();
  return rig;
}

}  // namespace enliven::test
