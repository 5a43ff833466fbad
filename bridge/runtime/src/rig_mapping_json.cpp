// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Mapping JSON: nlohmann-json parses (with comments); this file checks the format of
// docs/bring_your_own_character.md; json_source.h gives errors their line and column.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "enliven/mood/json_source.h"
#include "enliven/runtime/pose_math.h"
#include "enliven/runtime/rig_mapping.h"

namespace enliven::runtime {
namespace {

using Json = nlohmann::json;
using mood::json_source::EscapePointerToken;
using mood::json_source::JsonIndex;

class Parser {
 public:
  Parser(std::string_view text, std::string_view file, MappingError* error)
      : text_(text), file_(file), error_(error) {}

  bool Run(RigMappingDesc* out) {
    Json doc;
    try {
      doc = Json::parse(text_, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
    } catch (const Json::parse_error& e) {
      // e.byte counts the characters read, the offending one included.
      return FailAt(e.byte > 0 ? e.byte - 1 : 0, JsonIndex::PathAt(text_, e.byte > 0 ? e.byte - 1 : 0),
                    "JSON syntax error: " + std::string(e.what()));
    } catch (const Json::out_of_range& e) {
      // A number past a double's range (error 406): point at the number it quotes.
      const size_t at = mood::json_source::QuotedOffset(text_, e.what());
      return FailAt(at, JsonIndex::PathAt(text_, at), std::string("JSON number out of range: ") + e.what());
    }
    index_.emplace(text_);
    if (!doc.is_object()) return Fail("", "a mapping is a JSON object");
    std::string dup;
    size_t first = 0, second = 0;
    if (index_->FirstDuplicate(&dup, &first, &second)) return FailAt(second, dup, "key given twice");
    for (const auto& item : doc.items()) {
      const std::string& key = item.key();
      std::string at = "/";
      at += EscapePointerToken(key);
      if (key == "bones") {
        if (!ReadNames(item.value(), at, &out->bones)) return false;
      } else if (key == "morphs") {
        if (!ReadNames(item.value(), at, &out->morphs)) return false;
      } else if (key == "facing") {
        if (!ReadFacing(item.value(), at, out)) return false;
      } else if (key == "outputs") {
        if (!ReadOutputs(item.value(), at, &out->outputs)) return false;
      } else if (key == "auto_expressions") {
        if (!item.value().is_boolean()) return Fail(at, "auto_expressions is true or false");
        out->auto_expressions = item.value().get<bool>();
      } else if (key == "comment" || key == "$schema") {
        // Free text, for people.
      } else {
        return Fail(at, "unknown key \"" + key +
                            "\"; a mapping has bones, morphs, facing, outputs, auto_expressions");
      }
    }
    out->text = std::string(text_);
    out->file = std::string(file_);
    return true;
  }

 private:
  bool Fail(const std::string& pointer, const std::string& message) {
    return FailAt(index_ ? index_->OffsetOf(pointer) : 0, pointer, message);
  }
  bool FailAt(size_t offset, const std::string& pointer, const std::string& message) {
    if (error_) {
      error_->file = std::string(file_);
      mood::json_source::LineColumn(text_, offset, &error_->line, &error_->column);
      error_->key = pointer;
      error_->message = message;
    }
    return false;
  }

  bool ReadNames(const Json& v, const std::string& at, std::vector<RigMappingDesc::Name>* out) {
    if (!v.is_object()) return Fail(at, "expected an object of \"enliven name\": \"rig name\"");
    for (const auto& item : v.items()) {
      RigMappingDesc::Name n;
      n.key = item.key();
      n.pointer = at + "/" + EscapePointerToken(item.key());
      if (item.value().is_null()) {
        n.unbind = true;
      } else if (item.value().is_string() && !item.value().get_ref<const std::string&>().empty()) {
        n.value = item.value().get<std::string>();
      } else {
        return Fail(n.pointer, "expected the rig's name as a non-empty string, or null to leave it unbound");
      }
      out->push_back(std::move(n));
    }
    return true;
  }

  bool ReadVector(const Json& v, const std::string& at, glm::vec3* out) {
    if (!v.is_array() || v.size() != 3) return Fail(at, "expected [x, y, z]");
    for (int k = 0; k < 3; ++k) {
      if (!v[static_cast<size_t>(k)].is_number())
        return Fail(at + "/" + std::to_string(k), "expected a number");
      (*out)[k] = v[static_cast<size_t>(k)].get<float>();
      if (!std::isfinite((*out)[k])) return Fail(at + "/" + std::to_string(k), "not finite");
    }
    return true;
  }

  bool ReadFacing(const Json& v, const std::string& at, RigMappingDesc* out) {
    animation::RigFacing f;
    f.source = animation::FacingSource::kOverride;
    if (v.is_string()) {  // "+z", "-z", "+x", "-x"
      const std::string s = v.get<std::string>();
      const glm::vec3 axes[4] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}};
      const char* names[4] = {"+z", "-z", "+x", "-x"};
      bool found = false;
      for (int k = 0; k < 4; ++k)
        if (s == names[k]) f.forward = axes[k], found = true;
      if (!found) return Fail(at, "facing is \"+z\", \"-z\", \"+x\", \"-x\" or {\"forward\": [..], \"up\": [..]}");
    } else if (v.is_object()) {
      for (const auto& item : v.items()) {
        const std::string k = item.key(), p = at + "/" + EscapePointerToken(k);
        if (k == "forward") {
          if (!ReadVector(item.value(), p, &f.forward)) return false;
        } else if (k == "up") {
          if (!ReadVector(item.value(), p, &f.up)) return false;
        } else {
          return Fail(p, "unknown key \"" + k + "\"; facing has forward and up");
        }
      }
    } else {
      return Fail(at, "facing is \"+z\", \"-z\", \"+x\", \"-x\" or {\"forward\": [..], \"up\": [..]}");
    }
    if (!UnitDirection(f.forward, &f.forward) || !UnitDirection(f.up, &f.up))
      return Fail(at, "forward and up must not be zero");
    if (std::abs(glm::dot(f.forward, f.up)) > 1.7e-3f)
      return Fail(at, "forward and up are not perpendicular");
    f.up = glm::normalize(f.up - glm::dot(f.up, f.forward) * f.forward);
    out->facing = f;
    return true;
  }

  bool ReadCurve(const Json& v, const std::string& at, std::vector<mood::CurveKey>* keys) {
    if (!v.is_array() || v.empty() || v.size() > static_cast<size_t>(mood::kMaxCurveKeys))
      return Fail(at, "a curve is an array of 1 to " + std::to_string(mood::kMaxCurveKeys) +
                          " keys [x, y]");
    for (size_t k = 0; k < v.size(); ++k) {
      const std::string p = at + "/" + std::to_string(k);
      if (!v[k].is_array() || v[k].size() != 2 || !v[k][0].is_number() || !v[k][1].is_number())
        return Fail(p, "a key is [x, y]");
      mood::CurveKey key;
      key.x = v[k][0].get<float>();
      key.y = v[k][1].get<float>();
      keys->push_back(key);
    }
    mood::Curve compiled;
    mood::CurveError error;
    if (!mood::Curve::Compile(*keys, &compiled, &error))
      return Fail(error.key >= 0 ? at + "/" + std::to_string(error.key) : at,
                  "bad curve: " + error.message);
    return true;
  }

  bool ReadTerm(const Json& v, const std::string& at, RigMappingDesc::Term* t) {
    t->pointer = at;
    if (v.is_string()) {
      t->input = v.get<std::string>();
      return true;
    }
    if (!v.is_object()) return Fail(at, "a term is an input name or {\"input\": .., \"weight\": .., \"curve\": ..}");
    for (const auto& item : v.items()) {
      const std::string k = item.key(), p = at + "/" + EscapePointerToken(k);
      if (k == "input") {
        if (!item.value().is_string()) return Fail(p, "expected an input name");
        t->input = item.value().get<std::string>();
        t->pointer = p;
      } else if (k == "weight") {
        if (!item.value().is_number()) return Fail(p, "expected a number");
        t->weight = item.value().get<float>();
        if (!std::isfinite(t->weight) || std::abs(t->weight) > 100.0f)
          return Fail(p, "weight must be finite, within [-100, 100]");
      } else if (k == "curve") {
        if (!ReadCurve(item.value(), p, &t->curve)) return false;
      } else {
        return Fail(p, "unknown key \"" + k + "\"; a term has input, weight, curve");
      }
    }
    if (t->input.empty()) return Fail(at, "a term needs an \"input\"");
    return true;
  }

  bool ReadOutputs(const Json& v, const std::string& at, std::vector<RigMappingDesc::Output>* out) {
    if (!v.is_object()) return Fail(at, "outputs is an object: \"rig morph or expression\": {\"from\": ..}");
    for (const auto& item : v.items()) {
      RigMappingDesc::Output o;
      o.pointer = at + "/" + EscapePointerToken(item.key());
      o.target = item.key();
      constexpr std::string_view kPrefix = "expression:";
      if (o.target.rfind(kPrefix, 0) == 0) {
        o.target = o.target.substr(kPrefix.size());
        o.expression_only = true;
      }
      if (o.target.empty()) return Fail(o.pointer, "an output needs a target name");
      const Json& body = item.value();
      if (body.is_string() || body.is_array()) {
        if (!ReadFrom(body, o.pointer, &o)) return false;
      } else if (body.is_object()) {
        bool has_from = false;
        float weight = 1.0f;
        for (const auto& f : body.items()) {
          const std::string k = f.key(), p = o.pointer + "/" + EscapePointerToken(k);
          if (k == "from") {
            if (!ReadFrom(f.value(), p, &o)) return false;
            has_from = true;
          } else if (k == "combine") {
            const std::string c = f.value().is_string() ? f.value().get<std::string>() : "";
            if (c != "add" && c != "max") return Fail(p, "combine is \"add\" or \"max\"");
            o.combine_max = c == "max";
          } else if (k == "weight") {
            if (!f.value().is_number()) return Fail(p, "expected a number");
            weight = f.value().get<float>();
            if (!std::isfinite(weight) || std::abs(weight) > 100.0f)
              return Fail(p, "weight must be finite, within [-100, 100]");
          } else if (k == "curve") {
            // A curve for a single-input output.
            std::vector<mood::CurveKey> curve;
            if (!ReadCurve(f.value(), p, &curve)) return false;
            pending_curve_ = std::move(curve);
          } else {
            return Fail(p, "unknown key \"" + k + "\"; an output has from, weight, curve, combine");
          }
        }
        if (!has_from) return Fail(o.pointer, "an output needs \"from\"");
        // weight and curve at the output's level apply to a single "from".
        if (!pending_curve_.empty() || weight != 1.0f) {
          if (o.terms.size() != 1)
            return Fail(o.pointer, "weight and curve next to from take a single input; give each term its own");
          o.terms[0].weight *= weight;
          if (!pending_curve_.empty()) o.terms[0].curve = std::move(pending_curve_);
        }
        pending_curve_.clear();
      } else {
        return Fail(o.pointer, "an output is an input name, a list of terms, or {\"from\": ..}");
      }
      out->push_back(std::move(o));
    }
    return true;
  }

  bool ReadFrom(const Json& v, const std::string& at, RigMappingDesc::Output* o) {
    if (v.is_array()) {
      if (v.empty()) return Fail(at, "from needs at least one term");
      for (size_t k = 0; k < v.size(); ++k) {
        RigMappingDesc::Term t;
        if (!ReadTerm(v[k], at + "/" + std::to_string(k), &t)) return false;
        o->terms.push_back(std::move(t));
      }
      return true;
    }
    RigMappingDesc::Term t;
    if (!ReadTerm(v, at, &t)) return false;
    o->terms.push_back(std::move(t));
    return true;
  }

  std::string_view text_;
  std::string_view file_;
  MappingError* error_;
  std::optional<JsonIndex> index_;
  std::vector<mood::CurveKey> pending_curve_;
};

}  // namespace

std::string FormatMappingError(const MappingError& e) {
  std::ostringstream s;
  s << (e.file.empty() ? "mapping" : e.file);
  if (e.line > 0) s << ":" << e.line << ":" << e.column;
  s << ": ";
  if (!e.key.empty()) s << e.key << ": ";
  s << e.message;
  return s.str();
}

bool ParseRigMapping(std::string_view text, std::string_view file, RigMappingDesc* out,
                     MappingError* error) {
  RigMappingDesc desc;
  Parser parser(text, file.empty() ? std::string_view("mapping") : file, error);
  if (!parser.Run(&desc)) return false;
  *out = std::move(desc);
  return true;
}

bool LoadRigMappingFile(const std::string& path, RigMappingDesc* out, MappingError* error,
                        bool* io_error) {
  *io_error = false;
  auto io_fail = [&](const std::string& message) {
    *io_error = true;
    if (error) *error = MappingError{path, 0, 0, "", message};
    return false;
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return io_fail("is a directory, not a mapping file");
  std::ifstream file(path, std::ios::binary);
  if (!file) return io_fail("cannot be opened");
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) return io_fail("read error");
  return ParseRigMapping(text, path, out, error);
}

}  // namespace enliven::runtime
