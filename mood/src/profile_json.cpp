// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Profile JSON: nlohmann-json parses (with comments), this file checks every key against
// the format in profile.h, and JsonIndex turns a JSON pointer back into a line and column.
#include "enliven/mood/json_source.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_set>
#include <vector>

#include "enliven/mood/profile.h"

namespace enliven::mood {

namespace {

using Json = nlohmann::ordered_json;
using json_source::EscapePointerToken;
using json_source::JsonIndex;

// Appended: GCC 12 gives a false -Wrestrict on "literal" + std::string.
std::string Quoted(std::string_view s) {
  std::string q;
  q.reserve(s.size() + 2);
  q += '"';
  q += s;
  q += '"';
  return q;
}

size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// " (did you mean "x"?)" for the closest candidate within a third of the name's length.
template <typename Names>
std::string Suggest(std::string_view name, const Names& candidates) {
  std::string_view best;
  size_t best_distance = std::numeric_limits<size_t>::max();
  for (const auto& candidate : candidates) {
    const std::string_view c = candidate;
    const size_t d = EditDistance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  const size_t limit = std::max<size_t>(2, name.size() / 3);
  return best_distance <= limit ? " (did you mean " + Quoted(best) + "?)" : std::string();
}

std::vector<std::string_view> OutputNames() {
  std::vector<std::string_view> names;
  for (int o = 0; o < kProfileOutputCount; ++o) names.push_back(ProfileOutputName(o));
  return names;
}

std::vector<std::string_view> InputNames() {
  std::vector<std::string_view> names;
  for (int i = 0; i < kProfileInputCount; ++i)
    names.push_back(ProfileInputName(static_cast<ProfileInput>(i)));
  return names;
}

const char* TypeName(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    default:
      return "a number";
  }
}

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

class Loader {
 public:
  Loader(std::string_view text, std::string_view file, const JsonIndex& index, ProfileError* error)
      : text_(text), file_(file), index_(index), error_(error) {}

  // Reports an error at `pointer`: at its key when `at_key` (and it has one), else at its
  // value. A pointer the index lacks falls back to its nearest indexed parent.
  bool Fail(const std::string& pointer, bool at_key, const std::string& message) {
    if (error_ == nullptr) return false;
    size_t offset = 0;
    std::string p = pointer;
    while (true) {
      if (const JsonIndex::Entry* e = index_.Find(p)) {
        offset = at_key && e->key != JsonIndex::kNone ? e->key : e->value;
        break;
      }
      if (p.empty()) break;
      p.resize(p.rfind('/'));
      at_key = false;
    }
    error_->file = std::string(file_);
    json_source::LineColumn(text_, offset, &error_->line, &error_->column);
    error_->key = pointer;
    error_->message = message;
    return false;
  }

  bool Read(const Json& doc, ProfileDesc* desc) {
    if (!doc.is_object())
      return Fail("", false, std::string("a profile is an object, not ") + TypeName(doc));
    const auto version = doc.find("enliven_profile");
    if (version == doc.end())
      return Fail("", false, "missing \"enliven_profile\": 1 (not an Enliven profile?)");
    if (!version->is_number() || version->is_number_float() || version->get<double>() != 1.0) {
      return Fail("/enliven_profile", false,
                  "\"enliven_profile\" must be 1, the only version this build reads");
    }
    static constexpr std::array<std::string_view, 4> kTopKeys = {"enliven_profile", "name",
                                                                 "outputs", "blink_override"};
    for (const auto& item : doc.items()) {
      const std::string& key = item.key();
      const std::string pointer = "/" + EscapePointerToken(key);
      if (key == "enliven_profile") continue;
      if (key == "name") {
        if (!item.value().is_string())
          return Fail(pointer, false,
                      "\"name\" must be a string, not " + std::string(TypeName(item.value())));
        desc->name = item.value().get<std::string>();
      } else if (key == "outputs") {
        if (!ReadOutputs(item.value(), pointer, desc)) return false;
      } else if (key == "blink_override") {
        if (!ReadBlinkOverride(item.value(), pointer, desc)) return false;
      } else {
        return Fail(pointer, true,
                    "unknown key " + Quoted(key) + " at the top level" + Suggest(key, kTopKeys) +
                        "; expected enliven_profile, name, outputs or blink_override");
      }
    }
    return true;
  }

 private:
  bool ExpectObject(const Json& v, const std::string& pointer, const char* what) {
    if (v.is_object()) return true;
    return Fail(pointer, false, std::string(what) + " must be an object, not " + TypeName(v));
  }

  // A number that fits a float.
  bool ReadFloat(const Json& v, const std::string& pointer, const char* what, float* out) {
    if (!v.is_number())
      return Fail(pointer, false, std::string(what) + " must be a number, not " + TypeName(v));
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::abs(d) > std::numeric_limits<float>::max())
      return Fail(pointer, false,
                  std::string(what) + " " + Number(d) + " is out of the float range");
    *out = static_cast<float>(d);
    return true;
  }

  bool ReadOutputs(const Json& outputs, const std::string& pointer, ProfileDesc* desc) {
    if (!ExpectObject(outputs, pointer, "\"outputs\"")) return false;
    for (const auto& item : outputs.items()) {
      const std::string& name = item.key();
      const std::string at = pointer + "/" + EscapePointerToken(name);
      const auto output = FindProfileOutput(name);
      if (!output) {
        return Fail(at, true,
                    "unknown output " + Quoted(name) + Suggest(name, OutputNames()) +
                        "; outputs are the ARKit face channels and the profile drives");
      }
      if (!ReadOutput(item.value(), at, *output, &desc->outputs[*output])) return false;
    }
    return true;
  }

  bool ReadOutput(const Json& v, const std::string& pointer, int output, ProfileOutputDesc* out) {
    if (!ExpectObject(v, pointer, "an output")) return false;
    for (const auto& item : v.items()) {
      const std::string& key = item.key();
      const std::string at = pointer + "/" + EscapePointerToken(key);
      if (key == "base") {
        if (!ReadFloat(item.value(), at, "\"base\"", &out->base)) return false;
        const float lo = ProfileOutputMin(output), hi = ProfileOutputMax(output);
        if (!(out->base >= lo && out->base <= hi)) {
          return Fail(at, false,
                      "base " + Number(out->base) + " is outside " +
                          std::string(ProfileOutputName(output)) + "'s range [" + Number(lo) +
                          ", " + Number(hi) + "]");
        }
      } else if (key == "terms") {
        if (!item.value().is_array())
          return Fail(at, false,
                      "\"terms\" must be an array, not " + std::string(TypeName(item.value())));
        out->terms.clear();
        for (size_t t = 0; t < item.value().size(); ++t) {
          ProfileTermDesc term;
          if (!ReadTerm(item.value()[t], at + "/" + std::to_string(t), &term)) return false;
          out->terms.push_back(std::move(term));
        }
      } else {
        static constexpr std::array<std::string_view, 2> kKeys = {"base", "terms"};
        return Fail(at, true,
                    "unknown key " + Quoted(key) + " in an output" + Suggest(key, kKeys) +
                        "; expected base or terms");
      }
    }
    return true;
  }

  bool ReadTerm(const Json& v, const std::string& pointer, ProfileTermDesc* term) {
    if (!ExpectObject(v, pointer, "a term")) return false;
    for (const auto& item : v.items()) {
      const std::string& key = item.key();
      const std::string at = pointer + "/" + EscapePointerToken(key);
      if (key == "inputs") {
        if (!ReadInputs(item.value(), at, term)) return false;
      } else if (key == "curve") {
        if (!ReadCurve(item.value(), at, &term->curve)) return false;
      } else if (key == "combine") {
        const Json& c = item.value();
        if (c == "add") {
          term->combine = ProfileCombine::kAdd;
        } else if (c == "max") {
          term->combine = ProfileCombine::kMax;
        } else {
          return Fail(at, false,
                      "\"combine\" must be \"add\" or \"max\", not " +
                          (c.is_string() ? Quoted(c.get<std::string>()) : TypeName(c)));
        }
      } else {
        static constexpr std::array<std::string_view, 3> kKeys = {"inputs", "curve", "combine"};
        return Fail(at, true,
                    "unknown key " + Quoted(key) + " in a term" + Suggest(key, kKeys) +
                        "; expected inputs, curve or combine");
      }
    }
    if (!v.contains("inputs")) return Fail(pointer, false, "a term needs \"inputs\"");
    if (!v.contains("curve")) return Fail(pointer, false, "a term needs a \"curve\"");
    return true;
  }

  bool ReadInputs(const Json& v, const std::string& pointer, ProfileTermDesc* term) {
    if (!ExpectObject(v, pointer, "\"inputs\"")) return false;
    if (v.empty()) return Fail(pointer, false, "\"inputs\" needs 1 input or more");
    for (const auto& item : v.items()) {
      const std::string& name = item.key();
      const std::string at = pointer + "/" + EscapePointerToken(name);
      const auto input = FindProfileInput(name);
      if (!input) {
        return Fail(at, true,
                    "unknown input " + Quoted(name) + Suggest(name, InputNames()) +
                        "; inputs are fatigue, pain, pleasure, arousal, dominance and the "
                        "emotions");
      }
      ProfileInputWeight w;
      w.input = *input;
      if (!ReadFloat(item.value(), at, "a weight", &w.weight)) return false;
      term->inputs.push_back(w);
    }
    return true;
  }

  bool ReadCurve(const Json& v, const std::string& pointer, std::vector<CurveKey>* keys) {
    if (!v.is_array()) {
      return Fail(pointer, false,
                  "a curve is an array of keys, [x, y] or {\"x\": .., \"y\": ..}, not " +
                      std::string(TypeName(v)));
    }
    if (v.empty() || v.size() > static_cast<size_t>(kMaxCurveKeys)) {
      return Fail(pointer, false,
                  "a curve needs 1 to " + std::to_string(kMaxCurveKeys) + " keys, not " +
                      std::to_string(v.size()));
    }
    keys->clear();
    std::vector<bool> short_form;
    for (size_t k = 0; k < v.size(); ++k) {
      const Json& key = v[k];
      const std::string at = pointer + "/" + std::to_string(k);
      CurveKey ck;
      if (key.is_array()) {
        if (key.size() != 2)
          return Fail(at, false,
                      "a short key is [x, y], not " + std::to_string(key.size()) + " values");
        if (!ReadFloat(key[0], at + "/0", "x", &ck.x)) return false;
        if (!ReadFloat(key[1], at + "/1", "y", &ck.y)) return false;
        short_form.push_back(true);
      } else if (key.is_object()) {
        if (!ReadLongKey(key, at, k + 1 == v.size(), &ck)) return false;
        short_form.push_back(false);
      } else {
        return Fail(at, false,
                    "a key is [x, y] or {\"x\": .., \"y\": ..}, not " + std::string(TypeName(key)));
      }
      keys->push_back(ck);
    }
    Curve compiled;
    CurveError error;
    if (!Curve::Compile(*keys, &compiled, &error)) {
      std::string at = pointer;
      if (error.key >= 0) {
        const auto k = static_cast<size_t>(error.key);
        at += "/" + std::to_string(k);
        if (error.kind == CurveErrorKind::kNotIncreasing) at += short_form[k] ? "/0" : "/x";
      }
      return Fail(at, false, "bad curve: " + error.message);
    }
    return true;
  }

  bool ReadLongKey(const Json& v, const std::string& pointer, bool last, CurveKey* key) {
    for (const auto& item : v.items()) {
      const std::string& name = item.key();
      const std::string at = pointer + "/" + EscapePointerToken(name);
      if (name == "x") {
        if (!ReadFloat(item.value(), at, "x", &key->x)) return false;
      } else if (name == "y") {
        if (!ReadFloat(item.value(), at, "y", &key->y)) return false;
      } else if (name == "in_tangent") {
        if (!ReadFloat(item.value(), at, "in_tangent", &key->in_tangent)) return false;
      } else if (name == "out_tangent") {
        if (!ReadFloat(item.value(), at, "out_tangent", &key->out_tangent)) return false;
      } else if (name == "interpolation") {
        const Json& i = item.value();
        if (i == "constant") {
          key->interpolation = CurveInterpolation::kConstant;
        } else if (i == "linear") {
          key->interpolation = CurveInterpolation::kLinear;
        } else if (i == "hermite") {
          key->interpolation = CurveInterpolation::kHermite;
        } else {
          return Fail(at, false,
                      "\"interpolation\" must be \"constant\", \"linear\" or \"hermite\", not " +
                          (i.is_string() ? Quoted(i.get<std::string>()) : TypeName(i)));
        }
        if (last) {
          return Fail(at, true,
                      "the last key starts no segment: put \"interpolation\" on the key where "
                      "the segment starts");
        }
      } else {
        static constexpr std::array<std::string_view, 5> kKeys = {"x", "y", "interpolation",
                                                                  "in_tangent", "out_tangent"};
        return Fail(at, true,
                    "unknown key " + Quoted(name) + " in a curve key" + Suggest(name, kKeys) +
                        "; expected x, y, interpolation, in_tangent or out_tangent");
      }
    }
    if (!v.contains("x")) return Fail(pointer, false, "a curve key needs \"x\"");
    if (!v.contains("y")) return Fail(pointer, false, "a curve key needs \"y\"");
    return true;
  }

  bool ReadBlinkOverride(const Json& v, const std::string& pointer, ProfileDesc* desc) {
    if (!ExpectObject(v, pointer, "\"blink_override\"")) return false;
    for (const auto& item : v.items()) {
      const std::string& name = item.key();
      const std::string at = pointer + "/" + EscapePointerToken(name);
      const auto channel = animation::FindMorphChannel(name);
      if (!channel) {
        if (FindProfileDrive(name)) {
          return Fail(at, true,
                      Quoted(name) + " is a drive; blink overrides are for face channels");
        }
        std::vector<std::string_view> channels = OutputNames();
        channels.resize(static_cast<size_t>(animation::kMorphChannelCount));
        return Fail(at, true, "unknown face channel " + Quoted(name) + Suggest(name, channels));
      }
      const Json& mode = item.value();
      BlinkOverride& o = desc->blink_override[static_cast<int>(*channel)];
      if (mode == "none") {
        o = BlinkOverride::kNone;
      } else if (mode == "block") {
        o = BlinkOverride::kBlock;
      } else if (mode == "blend") {
        o = BlinkOverride::kBlend;
      } else {
        return Fail(at, false,
                    "a blink override is \"none\", \"block\" or \"blend\", not " +
                        (mode.is_string() ? Quoted(mode.get<std::string>()) : TypeName(mode)));
      }
    }
    return true;
  }

  std::string_view text_;
  std::string_view file_;
  const JsonIndex& index_;
  ProfileError* error_;
};

void SetError(ProfileError* error, std::string_view file, std::string_view text, size_t offset,
              std::string key, std::string message) {
  if (error == nullptr) return;
  error->file = std::string(file);
  if (offset == JsonIndex::kNone) {
    error->line = error->column = 0;
  } else {
    json_source::LineColumn(text, offset, &error->line, &error->column);
  }
  error->key = std::move(key);
  error->message = std::move(message);
}

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line 3, column 5:
// syntax error while parsing ...": keep the part after the position.
std::string SyntaxMessage(const char* what) {
  const std::string_view w = what;
  const size_t column = w.find("column ");
  const size_t colon = column == std::string_view::npos ? w.find(": ") : w.find(": ", column);
  return "JSON syntax error: " +
         std::string(colon == std::string_view::npos ? w : w.substr(colon + 2));
}

// The shortest decimal that reads back as the same float, so that a saved profile shows
// 0.8 rather than 0.800000011920929.
double Shortest(float v) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), v);
  *result.ptr = '\0';
  return std::strtod(text, nullptr);
}

}  // namespace

bool LoadProfileFromJson(std::string_view text, std::string_view file_name_for_errors, Profile* out,
                         ProfileError* error) {
  try {
    Json doc;
    try {
      doc = Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/true,
                        /*ignore_comments=*/true);
    } catch (const Json::parse_error& e) {
      // e.byte counts the characters read, the offending one included.
      const size_t at = e.byte > 0 ? e.byte - 1 : 0;
      SetError(error, file_name_for_errors, text, at, JsonIndex::PathAt(text, at),
               SyntaxMessage(e.what()));
      return false;
    }
    const JsonIndex index(text);
    std::string duplicate;
    size_t first = 0, second = 0;
    if (index.FirstDuplicate(&duplicate, &first, &second)) {
      int line = 0, column = 0;
      json_source::LineColumn(text, first, &line, &column);
      const std::string key = duplicate.substr(duplicate.rfind('/') + 1);
      SetError(error, file_name_for_errors, text, second, duplicate,
               "duplicate key \"" + key + "\" (first at line " + std::to_string(line) +
                   ", column " + std::to_string(column) + ")");
      return false;
    }
    Loader loader(text, file_name_for_errors, index, error);
    ProfileDesc desc;
    if (!loader.Read(doc, &desc)) return false;
    Profile profile;
    ProfileError compile_error;
    if (!Profile::Compile(desc, &profile, &compile_error))
      return loader.Fail(compile_error.key, false, compile_error.message);
    *out = std::move(profile);
    return true;
  } catch (const std::exception& e) {  // bad_alloc, or a nlohmann surprise: never to the caller
    SetError(error, file_name_for_errors, text, JsonIndex::kNone, "",
             std::string("internal error: ") + e.what());
  } catch (...) {
    SetError(error, file_name_for_errors, text, JsonIndex::kNone, "", "internal error");
  }
  return false;
}

bool LoadProfileFromFile(const std::string& path, Profile* out, ProfileError* error) {
  std::string text;
  try {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
      SetError(error, path, {}, JsonIndex::kNone, "", "cannot open the file");
      return false;
    }
    std::ostringstream buffer;
    buffer << file.rdbuf();
    if (file.bad()) {
      SetError(error, path, {}, JsonIndex::kNone, "", "cannot read the file");
      return false;
    }
    text = std::move(buffer).str();
  } catch (const std::exception& e) {
    SetError(error, path, {}, JsonIndex::kNone, "", std::string("internal error: ") + e.what());
    return false;
  }
  return LoadProfileFromJson(text, path, out, error);
}

std::string SaveProfileToJson(const ProfileDesc& desc) {
  Json doc;
  doc["enliven_profile"] = 1;
  doc["name"] = desc.name;
  Json outputs = Json::object();
  for (int o = 0; o < kProfileOutputCount; ++o) {
    const ProfileOutputDesc& od = desc.outputs[o];
    if (od.base == ProfileOutputDefault(o) && od.terms.empty()) continue;
    Json output = Json::object();
    output["base"] = Shortest(od.base);
    if (!od.terms.empty()) {
      Json terms = Json::array();
      for (const ProfileTermDesc& td : od.terms) {
        Json term = Json::object();
        Json inputs = Json::object();
        for (const ProfileInputWeight& w : td.inputs)
          inputs[std::string(ProfileInputName(w.input))] = Shortest(w.weight);
        term["inputs"] = std::move(inputs);
        Json curve = Json::array();
        for (size_t k = 0; k < td.curve.size(); ++k) {
          const CurveKey& key = td.curve[k];
          const bool last = k + 1 == td.curve.size();
          const bool plain = key.in_tangent == 0.0f && key.out_tangent == 0.0f &&
                             (last || key.interpolation == CurveInterpolation::kLinear);
          if (plain) {
            curve.push_back(Json::array({Shortest(key.x), Shortest(key.y)}));
            continue;
          }
          Json long_key = Json::object();
          long_key["x"] = Shortest(key.x);
          long_key["y"] = Shortest(key.y);
          if (!last && key.interpolation != CurveInterpolation::kLinear)
            long_key["interpolation"] =
                key.interpolation == CurveInterpolation::kHermite ? "hermite" : "constant";
          if (key.in_tangent != 0.0f) long_key["in_tangent"] = Shortest(key.in_tangent);
          if (key.out_tangent != 0.0f) long_key["out_tangent"] = Shortest(key.out_tangent);
          curve.push_back(std::move(long_key));
        }
        term["curve"] = std::move(curve);
        if (td.combine == ProfileCombine::kMax) term["combine"] = "max";
        terms.push_back(std::move(term));
      }
      output["terms"] = std::move(terms);
    }
    outputs[std::string(ProfileOutputName(o))] = std::move(output);
  }
  doc["outputs"] = std::move(outputs);
  Json overrides = Json::object();
  for (int c = 0; c < animation::kMorphChannelCount; ++c) {
    const BlinkOverride mode = desc.blink_override[c];
    if (mode == BlinkOverride::kNone) continue;
    overrides[std::string(ProfileOutputName(c))] =
        mode == BlinkOverride::kBlock ? "block" : "blend";
  }
  if (!overrides.empty()) doc["blink_override"] = std::move(overrides);
  return doc.dump(2) + "\n";
}

}  // namespace enliven::mood
