// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "trace_csv.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace enliven::scenario {
namespace {

constexpr std::string_view kTitlePrefix = "# enliven trace:";
constexpr std::string_view kLimitsPrefix = "# limits ";

// std::to_chars and std::from_chars: the same text whatever the process's locale.
void AppendNumber(std::string* out, double v, int digits) {
  if (std::isnan(v)) {
    out->append("nan");  // never "-nan": gnuplot and spreadsheets read "nan"
    return;
  }
  char buffer[64];
  const auto r =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, digits);
  out->append(buffer, r.ptr);
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The whole field must be the number; "nan" and "inf" are numbers, "" and "1x" are not.
bool ParseNumber(std::string_view field, double* v) {
  field = Trim(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const auto r = std::from_chars(field.data(), field.data() + field.size(), *v);
  return r.ec == std::errc() && r.ptr == field.data() + field.size();
}

std::vector<std::string_view> Split(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  for (;;) {
    const size_t end = line.find(separator, start);
    fields.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

// "PATH:LINE: what", the form compilers use, so editors jump to the line.
std::string At(const std::string& path, size_t line, const std::string& what) {
  std::string s = path;
  s.append(":").append(std::to_string(line)).append(": ").append(what);
  return s;
}

std::string Quoted(std::string_view s) {
  std::string q = "'";
  q.append(s).append("'");
  return q;
}

bool Fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

// Reads through stdio so that a folder or an unreadable file fails with the OS's reason.
bool ReadFile(const std::string& path, std::string* contents, std::string* error) {
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return Fail(error, "cannot read " + path + ": " + std::strerror(errno));
  char buffer[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) contents->append(buffer, n);
  const bool failed = std::ferror(file) != 0;
  const int reason = errno;
  std::fclose(file);
  if (failed) return Fail(error, "cannot read " + path + ": " + std::strerror(reason));
  return true;
}

}  // namespace

const TraceColumn* TraceTable::Find(const std::string& name) const {
  for (const TraceColumn& c : columns)
    if (c.name == name) return &c;
  return nullptr;
}

bool WriteTraceCsv(const std::string& path, const TraceTable& table, std::string* error) {
  for (const TraceColumn& c : table.columns) {
    if (c.name.empty() || c.name.find_first_of(",\r\n") != std::string::npos)
      return Fail(error, "trace column " + Quoted(c.name) +
                             ": a name must be non-empty, without commas or line breaks");
    if (c.values.size() != table.time.size())
      return Fail(error, "trace column " + Quoted(c.name) + " has " +
                             std::to_string(c.values.size()) + " values for " +
                             std::to_string(table.time.size()) + " rows");
  }
  std::string text;
  if (!table.title.empty()) {
    std::string title = table.title;
    for (char& ch : title)
      if (ch == '\n' || ch == '\r') ch = ' ';
    text.append(kTitlePrefix).append(" ").append(title).append("\n");
  }
  for (const TraceColumn& c : table.columns) {
    if (c.limits.empty()) continue;
    text.append(kLimitsPrefix).append(c.name);
    for (double v : c.limits) {
      text.append(" ");
      AppendNumber(&text, v, 6);
    }
    text.append("\n");
  }
  text.append("time_s");
  for (const TraceColumn& c : table.columns) text.append(",").append(c.name);
  text.append("\n");
  for (size_t row = 0; row < table.time.size(); ++row) {
    // Time gets 10 digits: 6 would merge frames 1/60 s apart after 1000 s.
    AppendNumber(&text, table.time[row], 10);
    for (const TraceColumn& c : table.columns) {
      text.append(",");
      AppendNumber(&text, c.values[row], 6);
    }
    text.append("\n");
  }

  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return Fail(error, "cannot write " + path + ": " + std::strerror(errno));
  bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  int reason = errno;
  if (std::fclose(file) != 0 && written) {  // a full disk often shows only here
    written = false;
    reason = errno;
  }
  if (!written) return Fail(error, "cannot write " + path + ": " + std::strerror(reason));
  return true;
}

bool ReadTraceCsv(const std::string& path, TraceTable* out, std::string* error) {
  std::string contents;
  if (!ReadFile(path, &contents, error)) return false;
  TraceTable table;
  struct PendingLimits {
    size_t line;
    std::string column;
    std::vector<double> values;
  };
  std::vector<PendingLimits> limits;  // resolved once the header names the columns
  bool have_header = false;
  size_t blank_line = 0;  // a blank line is only allowed at the end
  const std::string_view all = contents;
  size_t line = 0;
  for (size_t start = 0; start < all.size();) {
    ++line;
    const size_t end = std::min(all.find('\n', start), all.size());
    std::string_view text = all.substr(start, end - start);
    start = end + 1;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (Trim(text).empty()) {
      if (!blank_line) blank_line = line;
      continue;
    }
    if (blank_line) return Fail(error, At(path, blank_line, "empty line inside the trace"));
    if (text.front() == '#') {
      if (text.substr(0, kTitlePrefix.size()) == kTitlePrefix) {
        table.title = std::string(Trim(text.substr(kTitlePrefix.size())));
      } else if (text.substr(0, kLimitsPrefix.size()) == kLimitsPrefix) {
        std::vector<std::string_view> words;
        for (std::string_view w : Split(text.substr(kLimitsPrefix.size()), ' '))
          if (!Trim(w).empty()) words.push_back(Trim(w));
        if (words.size() < 2)
          return Fail(error, At(path, line, "'# limits' needs a column and at least one value"));
        PendingLimits p{line, std::string(words[0]), {}};
        for (size_t k = 1; k < words.size(); ++k) {
          double v = 0;
          if (!ParseNumber(words[k], &v) || std::isnan(v))
            return Fail(error, At(path, line,
                                  "limit " + Quoted(words[k]) + " of " + Quoted(words[0]) +
                                      " is not a number"));
          p.values.push_back(v);
        }
        limits.push_back(std::move(p));
      }
      continue;  // other comments are notes for people
    }
    const std::vector<std::string_view> fields = Split(text, ',');
    if (!have_header) {
      if (fields[0] != "time_s")
        return Fail(error,
                    At(path, line, "the header must start with time_s, not " + Quoted(fields[0])));
      for (size_t k = 1; k < fields.size(); ++k) {
        if (fields[k].empty())
          return Fail(error, At(path, line, "column " + std::to_string(k + 1) + " has no name"));
        if (table.Find(std::string(fields[k])))
          return Fail(error, At(path, line, "column " + Quoted(fields[k]) + " appears twice"));
        table.columns.push_back({std::string(fields[k]), {}, {}});
      }
      have_header = true;
      continue;
    }
    if (fields.size() != table.columns.size() + 1)
      return Fail(error, At(path, line,
                            std::to_string(fields.size()) + " fields, the header has " +
                                std::to_string(table.columns.size() + 1)));
    double t = 0;
    if (!ParseNumber(fields[0], &t) || !std::isfinite(t))
      return Fail(error, At(path, line, "time_s " + Quoted(fields[0]) + " is not a finite number"));
    table.time.push_back(t);
    for (size_t k = 1; k < fields.size(); ++k) {
      double v = 0;
      if (!ParseNumber(fields[k], &v))
        return Fail(error, At(path, line,
                              Quoted(table.columns[k - 1].name) + ": " + Quoted(fields[k]) +
                                  " is not a number"));
      table.columns[k - 1].values.push_back(v);
    }
  }
  if (!have_header) return Fail(error, path + ": no header line (time_s,...)");
  for (const PendingLimits& p : limits) {
    TraceColumn* column = nullptr;
    for (TraceColumn& c : table.columns)
      if (c.name == p.column) column = &c;
    if (!column)
      return Fail(
          error, At(path, p.line, "'# limits' of " + Quoted(p.column) + ", which is not a column"));
    column->limits.insert(column->limits.end(), p.values.begin(), p.values.end());
  }
  *out = std::move(table);
  return true;
}

}  // namespace enliven::scenario
