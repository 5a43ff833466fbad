// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Source positions for the JSON file loaders (profiles, rig mappings): nlohmann-json 3.11
// keeps none, so the loaders find them themselves. JsonIndex walks the text once (strings
// with escapes, comments, nested values) and records where every key and value starts, by
// JSON pointer. Offline only: it allocates.

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>

namespace enliven::mood::json_source {

/// One JSON pointer token (RFC 6901): '~' -> "~0", '/' -> "~1".
std::string EscapePointerToken(std::string_view token);

/// 1-based line and column (in bytes) of a byte offset; the end of the text counts.
void LineColumn(std::string_view text, size_t offset, int* line, int* column);

/// nlohmann-json's error 406 (a number past a double's range) carries no position, but its
/// message quotes the number: the offset of the quoted text's first occurrence in `text`,
/// or 0 when there is none.
size_t QuotedOffset(std::string_view text, std::string_view message);

class JsonIndex {
 public:
  static constexpr size_t kNone = static_cast<size_t>(-1);
  struct Entry {
    size_t key = kNone;  ///< Offset of the member's key (its opening quote); kNone for the
                         ///< root and array elements.
    size_t value = 0;    ///< Offset of the value's first character.
  };

  /// Indexes `text`, which nlohmann has already accepted (with comments). The walk stops
  /// at anything unexpected, so a bad text gives a partial index, never a crash.
  explicit JsonIndex(std::string_view text);

  /// The entry of `pointer` ("" for the root), or null.
  const Entry* Find(const std::string& pointer) const;

  /// Where a message about `pointer` points: its key (an object member) or else its value;
  /// `fallback` when the pointer is not in the text.
  size_t OffsetOf(const std::string& pointer, size_t fallback = 0) const;

  /// The first key (in text order) that repeats one before it in the same object: its
  /// pointer and the offsets of both occurrences. False if none.
  bool FirstDuplicate(std::string* pointer, size_t* first_key, size_t* second_key) const;

  /// For a syntax error at `offset`: the pointer of the innermost value or container
  /// being read there ("" at the top level).
  static std::string PathAt(std::string_view text, size_t offset);

 private:
  std::unordered_map<std::string, Entry> entries_;
  bool has_duplicate_ = false;
  std::string duplicate_pointer_;
  size_t duplicate_first_ = 0, duplicate_second_ = 0;
  friend class Scanner;
};

}  // namespace enliven::mood::json_source
