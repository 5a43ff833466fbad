// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// EXT_meshopt_compression (glTF vendor extension, KhronosGroup/glTF
// extensions/2.0/Vendor/EXT_meshopt_compression/README.md): bufferViews whose bytes are
// stored compressed in another buffer and decoded into a "fallback" buffer that the file
// leaves without data. Private to the importer.

#include <tiny_gltf.h>

#include <cstddef>
#include <string>
#include <vector>

namespace enliven::animation::gltf {

/// Decodes every compressed bufferView whose target buffer is marked in `decode_into`
/// (the fallback buffers the importer gave tinygltf as zeros) into that buffer, so that its
/// accessors read as if the file were uncompressed. Views aimed at a buffer the file did give
/// data for are left alone (that data is the uncompressed copy). Returns false with a message
/// naming the bufferView when the extension's fields or the compressed bytes are malformed.
/// `decoded`, when non-null, receives the number of views decoded.
bool DecodeMeshoptBufferViews(tinygltf::Model* model, const std::vector<bool>& decode_into,
                              std::string* error, size_t* decoded);

}  // namespace enliven::animation::gltf
