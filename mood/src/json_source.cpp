// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// JSON source positions (json_source.h): a structural walk over text nlohmann accepted.
#include "enliven/mood/json_source.h"

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_set>

namespace enliven::mood {
namespace json_source {

std::string EscapePointerToken(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  for (const char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

void LineColumn(std::string_view text, size_t offset, int* line, int* column) {
  offset = std::min(offset, text.size());
  int l = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++l;
      line_start = i + 1;
    }
  }
  *line = l;
  *column = static_cast<int>(offset - line_start) + 1;
}

// A recursive walk over JSON text with comments. It trusts nlohmann for the full syntax
// and only follows the structure; it stops (returns false) at the first thing it does not
// expect, or on reaching `stop`, and then remembers the pointer it was in.
class Scanner {
 public:
  Scanner(std::string_view text, size_t stop, JsonIndex* index)
      : text_(text), stop_(stop), index_(index) {
    // nlohmann skips a UTF-8 byte order mark.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
  }

  void Run() {
    std::string pointer;
    ParseValue(pointer, JsonIndex::kNone, 0);
  }
  const std::string& stop_path() const { return stop_path_; }

 private:
  // Deeper than any profile; a pathological text just leaves the rest unindexed.
  static constexpr int kMaxDepth = 256;

  bool At(char c) const { return pos_ < text_.size() && text_[pos_] == c; }

  bool Stop(const std::string& pointer) {
    if (!stopped_) {
      stopped_ = true;
      stop_path_ = pointer;
    }
    return false;
  }
  bool PastStop() const { return pos_ >= stop_ || pos_ >= text_.size(); }

  void SkipSpace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        const size_t end = text_.find("*/", pos_ + 2);
        pos_ = end == std::string_view::npos ? text_.size() : end + 2;
      } else {
        return;
      }
    }
  }

  // At a '"': moves past the closing quote and returns the decoded string.
  bool ReadString(std::string* out) {
    const size_t start = pos_++;
    bool escaped = false;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      if (text_[pos_] == '\\') {
        escaped = true;
        ++pos_;
      }
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    ++pos_;
    if (pos_ > stop_) return false;
    const std::string_view raw = text_.substr(start, pos_ - start);
    if (!escaped) {
      out->assign(raw.substr(1, raw.size() - 2));
      return true;
    }
    const auto decoded = nlohmann::json::parse(raw, nullptr, false);
    if (!decoded.is_string()) return false;
    *out = decoded.get<std::string>();
    return true;
  }

  bool ParseValue(std::string& pointer, size_t key_offset, int depth) {
    SkipSpace();
    if (PastStop() || depth > kMaxDepth) return Stop(pointer);
    if (index_ != nullptr) index_->entries_.emplace(pointer, JsonIndex::Entry{key_offset, pos_});
    const char c = text_[pos_];
    if (c == '{') return ParseObject(pointer, depth);
    if (c == '[') return ParseArray(pointer, depth);
    if (c == '"') {
      std::string ignored;
      return ReadString(&ignored) ? true : Stop(pointer);
    }
    // A number or a literal: nlohmann checked it; it ends at a delimiter.
    const size_t start = pos_;
    while (pos_ < text_.size() && std::strchr(",]}: \t\r\n/\"{[", text_[pos_]) == nullptr) ++pos_;
    if (pos_ == start || pos_ > stop_) return Stop(pointer);
    return true;
  }

  bool ParseObject(std::string& pointer, int depth) {
    ++pos_;
    std::unordered_set<std::string> keys;
    SkipSpace();
    if (PastStop()) return Stop(pointer);
    if (At('}')) {
      ++pos_;
      return true;
    }
    while (true) {
      SkipSpace();
      if (PastStop() || !At('"')) return Stop(pointer);
      const size_t key_offset = pos_;
      std::string key;
      if (!ReadString(&key)) return Stop(pointer);
      const size_t length = pointer.size();
      pointer += '/';
      pointer += EscapePointerToken(key);
      if (!keys.insert(key).second && index_ != nullptr && !index_->has_duplicate_) {
        index_->has_duplicate_ = true;
        index_->duplicate_pointer_ = pointer;
        const auto first = index_->entries_.find(pointer);
        index_->duplicate_first_ = first != index_->entries_.end() ? first->second.key : 0;
        index_->duplicate_second_ = key_offset;
      }
      SkipSpace();
      if (PastStop() || !At(':')) {
        pointer.resize(length);
        return Stop(pointer);
      }
      ++pos_;
      if (!ParseValue(pointer, key_offset, depth + 1)) return false;
      pointer.resize(length);
      SkipSpace();
      if (PastStop()) return Stop(pointer);
      if (At(',')) {
        ++pos_;
        continue;
      }
      if (At('}')) {
        ++pos_;
        return true;
      }
      return Stop(pointer);
    }
  }

  bool ParseArray(std::string& pointer, int depth) {
    ++pos_;
    SkipSpace();
    if (PastStop()) return Stop(pointer);
    if (At(']')) {
      ++pos_;
      return true;
    }
    for (size_t i = 0;; ++i) {
      const size_t length = pointer.size();
      pointer += '/';
      pointer += std::to_string(i);
      if (!ParseValue(pointer, JsonIndex::kNone, depth + 1)) return false;
      pointer.resize(length);
      SkipSpace();
      if (PastStop()) return Stop(pointer);
      if (At(',')) {
        ++pos_;
        continue;
      }
      if (At(']')) {
        ++pos_;
        return true;
      }
      return Stop(pointer);
    }
  }

  std::string_view text_;
  size_t pos_ = 0;
  size_t stop_;
  JsonIndex* index_;
  bool stopped_ = false;
  std::string stop_path_;
};

JsonIndex::JsonIndex(std::string_view text) {
  Scanner scanner(text, JsonIndex::kNone, this);
  scanner.Run();
}

const JsonIndex::Entry* JsonIndex::Find(const std::string& pointer) const {
  const auto it = entries_.find(pointer);
  return it != entries_.end() ? &it->second : nullptr;
}

size_t JsonIndex::OffsetOf(const std::string& pointer, size_t fallback) const {
  const Entry* e = Find(pointer);
  if (!e) return fallback;
  return e->key != kNone ? e->key : e->value;
}

size_t QuotedOffset(std::string_view text, std::string_view message) {
  const size_t open = message.find('\''), close = message.rfind('\'');
  if (open == std::string_view::npos || close <= open) return 0;
  const size_t at = text.find(message.substr(open + 1, close - open - 1));
  return at == std::string_view::npos ? 0 : at;
}

bool JsonIndex::FirstDuplicate(std::string* pointer, size_t* first_key, size_t* second_key) const {
  if (!has_duplicate_) return false;
  *pointer = duplicate_pointer_;
  *first_key = duplicate_first_;
  *second_key = duplicate_second_;
  return true;
}

std::string JsonIndex::PathAt(std::string_view text, size_t offset) {
  Scanner scanner(text, offset, nullptr);
  scanner.Run();
  return scanner.stop_path();
}

}  // namespace json_source

}  // namespace enliven::mood
