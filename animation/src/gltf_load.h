// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The importer's first half: bytes to a checked tinygltf::Model (container, JSON, version,
// indices, EXT_meshopt_compression decoded). The second half, in gltf_import.cpp, reads bones,
// morphs and VRM data from it. Private; tests reach it to compare decoded buffers.

#include <tiny_gltf.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "enliven/animation/gltf_io.h"

namespace enliven::animation::gltf {

/// Why a load failed: the kind and a message without the file's name (the caller adds it).
struct Failure {
  GltfErrorKind kind = GltfErrorKind::kInvalid;
  std::string message;
};

/// Parses `bytes` (GLB or JSON) into `out`. `base_dir` is where external URIs are resolved;
/// null refuses them (memory loads). `notes` receives what RigSource::notes should say
/// (extensions noted or decoded). May throw std::bad_alloc; the public loaders catch it.
std::optional<Failure> LoadModel(std::span<const uint8_t> bytes, const std::string* base_dir,
                                 tinygltf::Model* out, std::vector<std::string>* notes);

}  // namespace enliven::animation::gltf
