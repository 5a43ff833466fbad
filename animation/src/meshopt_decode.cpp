// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "meshopt_decode.h"

#include <meshoptimizer.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

namespace enliven::animation::gltf {
namespace {

constexpr const char* kExtension = "EXT_meshopt_compression";

// A non-negative integer member of the extension object, or nothing when absent or not one.
std::optional<size_t> Size(const tinygltf::Value& object, const char* key) {
  if (!object.Has(key)) return std::nullopt;
  const tinygltf::Value& v = object.Get(key);
  if (!v.IsNumber()) return std::nullopt;
  const double d = v.GetNumberAsDouble();
  // 2^53: every larger double is a claim no buffer can honour, and the cast stays exact.
  if (!(d >= 0.0) || d > 9007199254740992.0 || std::floor(d) != d) return std::nullopt;
  return static_cast<size_t>(d);
}

std::string StringMember(const tinygltf::Value& object, const char* key) {
  if (!object.Has(key) || !object.Get(key).IsString()) return {};
  return object.Get(key).Get<std::string>();
}

// True when [offset, offset + length) lies inside a buffer of `size` bytes, without overflow.
bool Inside(size_t offset, size_t length, size_t size) {
  return offset <= size && length <= size - offset;
}

}  // namespace

bool DecodeMeshoptBufferViews(tinygltf::Model* model, const std::vector<bool>& decode_into,
                              std::string* error, size_t* decoded) {
  size_t count_decoded = 0;
  for (size_t v = 0; v < model->bufferViews.size(); ++v) {
    const tinygltf::BufferView& view = model->bufferViews[v];
    const auto ext_it = view.extensions.find(kExtension);
    if (ext_it == view.extensions.end()) continue;
    const std::string where = "bufferView " + std::to_string(v) + " (" + kExtension + ")";
    auto fail = [&](const std::string& why) {
      if (error) *error = where + ": " + why;
      return false;
    };
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model->buffers.size())
      return fail("target buffer " + std::to_string(view.buffer) + " does not exist");
    if (static_cast<size_t>(view.buffer) >= decode_into.size() || !decode_into[view.buffer])
      continue;
    const tinygltf::Value& ext = ext_it->second;
    if (!ext.IsObject()) return fail("the extension is not an object");
    const std::optional<size_t> source = Size(ext, "buffer");
    // byteOffset defaults to 0 (spec); present but not a size is as malformed as the rest.
    const std::optional<size_t> offset =
        ext.Has("byteOffset") ? Size(ext, "byteOffset") : std::optional<size_t>(0);
    const std::optional<size_t> length = Size(ext, "byteLength");
    const std::optional<size_t> stride = Size(ext, "byteStride");
    const std::optional<size_t> count = Size(ext, "count");
    if (!source || !offset || !length || !stride || !count)
      return fail(
          "buffer, byteOffset, byteLength, byteStride and count must be non-negative integers");
    if (*source >= model->buffers.size())
      return fail("source buffer " + std::to_string(*source) + " does not exist");
    const std::vector<unsigned char>& compressed = model->buffers[*source].data;
    if (!Inside(*offset, *length, compressed.size()))
      return fail("compressed bytes [" + std::to_string(*offset) + ", +" + std::to_string(*length) +
                  ") lie outside source buffer " + std::to_string(*source) + " of " +
                  std::to_string(compressed.size()) + " bytes");
    if (*stride == 0 || *count > std::numeric_limits<size_t>::max() / *stride)
      return fail("count x byteStride overflows");
    const size_t out_size = *count * *stride;
    std::vector<unsigned char>& target = model->buffers[view.buffer].data;
    if (out_size > view.byteLength || !Inside(view.byteOffset, out_size, target.size()))
      return fail(std::to_string(*count) + " x " + std::to_string(*stride) +
                  " decoded bytes do not fit the bufferView (" + std::to_string(view.byteLength) +
                  " bytes at " + std::to_string(view.byteOffset) + " in a buffer of " +
                  std::to_string(target.size()) + ")");
    unsigned char* out = target.data() + view.byteOffset;
    const unsigned char* in = compressed.data() + *offset;
    const std::string mode = StringMember(ext, "mode");
    const std::string filter = ext.Has("filter") ? StringMember(ext, "filter") : "NONE";
    int result = -1;
    if (mode == "ATTRIBUTES") {
      // The vertex codec works on 4-byte lanes and at most 256-byte vertices (spec,
      // "Mode 0: attributes").
      if (*stride % 4 != 0 || *stride > 256)
        return fail("ATTRIBUTES needs a byteStride that is a multiple of 4, at most 256");
      result = meshopt_decodeVertexBuffer(out, *count, *stride, in, *length);
      if (result == 0 && filter != "NONE") {
        // Filter strides from the spec's "Filters" section.
        if (filter == "OCTAHEDRAL" && (*stride == 4 || *stride == 8))
          meshopt_decodeFilterOct(out, *count, *stride);
        else if (filter == "QUATERNION" && *stride == 8)
          meshopt_decodeFilterQuat(out, *count, *stride);
        else if (filter == "EXPONENTIAL")
          meshopt_decodeFilterExp(out, *count, *stride);
        else
          return fail("filter '" + filter + "' with byteStride " + std::to_string(*stride) +
                      " is not one the extension defines");
      }
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
      if (*stride != 2 && *stride != 4) return fail(mode + " needs a byteStride of 2 or 4");
      if (filter != "NONE") return fail(mode + " data takes no filter, not '" + filter + "'");
      if (mode == "TRIANGLES") {
        if (*count % 3 != 0) return fail("TRIANGLES needs a count that is a multiple of 3");
        result = meshopt_decodeIndexBuffer(out, *count, *stride, in, *length);
      } else {
        result = meshopt_decodeIndexSequence(out, *count, *stride, in, *length);
      }
    } else {
      return fail("mode '" + mode + "' is not ATTRIBUTES, TRIANGLES or INDICES");
    }
    if (result != 0)
      return fail("the compressed bytes are malformed (meshoptimizer returned " +
                  std::to_string(result) + ")");
    ++count_decoded;
  }
  if (decoded) *decoded = count_decoded;
  return true;
}

}  // namespace enliven::animation::gltf
