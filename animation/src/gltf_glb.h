// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The binary glTF container (glTF 2.0 spec, section 4.4 "GLB File Format Specification"),
// shared by the importer (to read the JSON chunk before tinygltf does) and the exporter.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace enliven::animation::gltf {

inline constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF" read as little-endian uint32
inline constexpr uint32_t kGlbVersion = 2;
inline constexpr uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
inline constexpr uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"
inline constexpr size_t kGlbHeaderSize = 12;           // magic, version, total length
inline constexpr size_t kGlbChunkHeaderSize = 8;       // chunk length, chunk type

inline uint32_t ReadU32(std::span<const uint8_t> bytes, size_t offset) {
  return static_cast<uint32_t>(bytes[offset]) | static_cast<uint32_t>(bytes[offset + 1]) << 8 |
         static_cast<uint32_t>(bytes[offset + 2]) << 16 |
         static_cast<uint32_t>(bytes[offset + 3]) << 24;
}

/// Key in a node's extras that marks the root the exporter adds above a rig's several root
/// bones (a skin needs a common root); the importer does not make that node a bone.
inline constexpr const char* kSyntheticRootMarker = "enliven_synthetic_root";

/// True when `bytes` start with the GLB magic (the content decides, not the extension).
inline bool IsGlb(std::span<const uint8_t> bytes) {
  return bytes.size() >= 4 && ReadU32(bytes, 0) == kGlbMagic;
}

/// The JSON chunk of a GLB, or nothing when the container is truncated or malformed.
inline std::optional<std::string_view> GlbJsonChunk(std::span<const uint8_t> bytes) {
  if (bytes.size() < kGlbHeaderSize + kGlbChunkHeaderSize || !IsGlb(bytes)) return std::nullopt;
  const size_t length = ReadU32(bytes, kGlbHeaderSize);
  if (ReadU32(bytes, kGlbHeaderSize + 4) != kGlbChunkJson) return std::nullopt;
  const size_t begin = kGlbHeaderSize + kGlbChunkHeaderSize;
  if (length > bytes.size() - begin) return std::nullopt;
  return std::string_view(reinterpret_cast<const char*>(bytes.data() + begin), length);
}

inline void AppendU32(std::vector<uint8_t>* out, size_t value) {
  const auto v = static_cast<uint32_t>(value);
  for (int shift = 0; shift < 32; shift += 8) out->push_back(static_cast<uint8_t>(v >> shift & 0xFF));
}

/// The GLB file (spec 4.4): header, the JSON chunk padded with spaces, and the BIN chunk
/// padded with zeros when `write_bin`, every chunk a multiple of 4 bytes. Empty when the
/// file would not fit the container's 32-bit length (the caller says what was too big).
inline std::vector<uint8_t> AssembleGlb(std::string text, std::vector<uint8_t> bin, bool write_bin) {
  while (text.size() % 4 != 0) text.push_back(' ');
  while (write_bin && bin.size() % 4 != 0) bin.push_back(0);
  const size_t total = kGlbHeaderSize + kGlbChunkHeaderSize + text.size() +
                       (write_bin ? kGlbChunkHeaderSize + bin.size() : 0);
  if (total > 0xFFFFFFFFu) return {};
  std::vector<uint8_t> glb;
  glb.reserve(total);
  AppendU32(&glb, kGlbMagic);
  AppendU32(&glb, kGlbVersion);
  AppendU32(&glb, total);
  AppendU32(&glb, text.size());
  AppendU32(&glb, kGlbChunkJson);
  glb.insert(glb.end(), text.begin(), text.end());
  if (write_bin) {
    AppendU32(&glb, bin.size());
    AppendU32(&glb, kGlbChunkBin);
    glb.insert(glb.end(), bin.begin(), bin.end());
  }
  return glb;
}

/// Writes a finished file (a .glb the exporter made in memory) to `path`, replacing it.
inline bool WriteFileBytes(std::span<const uint8_t> bytes, const std::string& path,
                           std::string* error) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (file)
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  if (!file) {
    if (error) *error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace enliven::animation::gltf
