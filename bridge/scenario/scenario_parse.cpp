// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Scenario JSON: nlohmann-json parses (with comments); this file checks the format of
// docs/scenarios.md key by key; json_source.h gives errors their line and column.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <system_error>

#include "enliven/mood/json_source.h"
#include "scenario.h"

namespace enliven::scenario {
namespace {

using Json = nlohmann::json;
using mood::json_source::EscapePointerToken;
using mood::json_source::JsonIndex;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxDuration = 24.0 * 3600.0;  // a day of play: the soak's length

std::string Child(const std::string& at, const std::string& key) {
  std::string s = at;
  s += '/';
  s += EscapePointerToken(key);
  return s;
}
std::string Child(const std::string& at, size_t index) {
  std::string s = at;
  s += '/';
  s += std::to_string(index);
  return s;
}

// "a, b, c" from a list of names, for "expected one of" messages.
std::string Join(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) s += ", ";
    s += names[i];
  }
  return s;
}

struct NamedValue {
  const char* name;
  int32_t value;
};
constexpr NamedValue kStates[] = {{"fatigue", ENL_STATE_FATIGUE},   {"pain", ENL_STATE_PAIN},
                                  {"pleasure", ENL_STATE_PLEASURE}, {"arousal", ENL_STATE_AROUSAL},
                                  {"dominance", ENL_STATE_DOMINANCE}};
constexpr NamedValue kModes[] = {{"idle", ENL_CONVERSATION_IDLE},
                                 {"listening", ENL_CONVERSATION_LISTENING},
                                 {"speaking", ENL_CONVERSATION_SPEAKING}};
constexpr NamedValue kLods[] = {{"full", ENL_LOD_FULL},
                                {"no_fingers", ENL_LOD_NO_FINGERS},
                                {"face_only", ENL_LOD_FACE_ONLY},
                                {"off_screen", ENL_LOD_OFF_SCREEN}};
constexpr NamedValue kEyeOutputs[] = {{"auto", ENL_EYE_OUTPUT_AUTO},
                                      {"bones", ENL_EYE_OUTPUT_BONES},
                                      {"morphs", ENL_EYE_OUTPUT_MORPHS},
                                      {"both", ENL_EYE_OUTPUT_BOTH}};
constexpr NamedValue kSides[] = {{"left", 0}, {"right", 1}};

// The gaze desc's fields by name, as enliven.h spells them.
struct GazeField {
  const char* name;
  float enl_gaze_desc::*field;
};
constexpr GazeField kGazeFields[] = {
    {"head_yaw_limit_deg", &enl_gaze_desc::head_yaw_limit_deg},
    {"head_pitch_up_limit_deg", &enl_gaze_desc::head_pitch_up_limit_deg},
    {"head_pitch_down_limit_deg", &enl_gaze_desc::head_pitch_down_limit_deg},
    {"eye_yaw_limit_deg", &enl_gaze_desc::eye_yaw_limit_deg},
    {"eye_pitch_up_limit_deg", &enl_gaze_desc::eye_pitch_up_limit_deg},
    {"eye_pitch_down_limit_deg", &enl_gaze_desc::eye_pitch_down_limit_deg},
    {"eyes_only_deg", &enl_gaze_desc::eyes_only_deg},
    {"eye_speed_deg_s", &enl_gaze_desc::eye_speed_deg_s},
    {"head_yaw_speed_deg_s", &enl_gaze_desc::head_yaw_speed_deg_s},
    {"head_pitch_speed_deg_s", &enl_gaze_desc::head_pitch_speed_deg_s},
    {"neck_share", &enl_gaze_desc::neck_share},
    {"vergence_speed_deg_s", &enl_gaze_desc::vergence_speed_deg_s},
    {"shift_blink_threshold_deg", &enl_gaze_desc::shift_blink_threshold_deg},
    {"shift_blink_probability", &enl_gaze_desc::shift_blink_probability},
    {"tracking_noise_scale", &enl_gaze_desc::tracking_noise_scale},
    {"lid_follow_down", &enl_gaze_desc::lid_follow_down},
    {"lid_follow_up", &enl_gaze_desc::lid_follow_up},
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& file, const ParseOptions& options,
         ScenarioError* error)
      : text_(text), file_(file), options_(options), error_(error) {
    const std::filesystem::path p(file);
    folder_ = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  }

  bool Run(Scenario* out) {
    out_ = out;
    Json doc;
    try {
      doc = Json::parse(text_, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
    } catch (const Json::parse_error& e) {
      // e.byte counts the characters read, the offending one included.
      const size_t at = e.byte > 0 ? e.byte - 1 : 0;
      return FailAt(at, JsonIndex::PathAt(text_, at), "JSON syntax error: " + std::string(e.what()));
    } catch (const Json::out_of_range& e) {
      // A number past a double's range (error 406): point at the number it quotes.
      const size_t at = mood::json_source::QuotedOffset(text_, e.what());
      return FailAt(at, JsonIndex::PathAt(text_, at), std::string("JSON number out of range: ") + e.what());
    } catch (const Json::exception& e) {
      return FailAt(0, "", "JSON error: " + std::string(e.what()));
    }
    index_.emplace(text_);
    if (!doc.is_object()) return Fail("", "a scenario is a JSON object");
    std::string dup;
    size_t first = 0, second = 0;
    if (index_->FirstDuplicate(&dup, &first, &second)) return FailAt(second, dup, "key given twice");
    out->file = file_;
    out->name = std::filesystem::path(file_).stem().string();

    // Characters first: the timeline and the expectations name them.
    const Json* characters = nullptr;
    const Json* timeline = nullptr;
    const Json* expect = nullptr;
    const Json* profiles = nullptr;
    bool has_duration = false;
    for (const auto& item : doc.items()) {
      const std::string& key = item.key();
      const std::string at = Child("", key);
      const Json& v = item.value();
      if (key == "name" || key == "about") {
        if (!v.is_string()) return Fail(at, key + " is a string");
        (key == "name" ? out->name : out->about) = v.get<std::string>();
      } else if (key == "comment" || key == "$schema") {
        // Free text, for people.
      } else if (key == "duration") {
        if (!Number(v, at, 0.001, kMaxDuration, &out->duration)) return false;
        has_duration = true;
      } else if (key == "fps") {
        if (!Number(v, at, 1.0, 1000.0, &out->fps)) return false;
      } else if (key == "dt") {
        if (!ReadDtCycle(v, at)) return false;
      } else if (key == "dt_random") {
        if (!ReadDtRandom(v, at)) return false;
      } else if (key == "hitches") {
        if (!ReadHitches(v, at)) return false;
      } else if (key == "gaze") {
        if (!ReadGaze(v, at)) return false;
      } else if (key == "profiles") {
        profiles = &v;
      } else if (key == "characters") {
        characters = &v;
      } else if (key == "timeline") {
        timeline = &v;
      } else if (key == "expect") {
        expect = &v;
      } else {
        return Fail(at, "unknown key \"" + key +
                            "\"; a scenario has name, about, duration, fps, dt, dt_random, "
                            "hitches, gaze, profiles, characters, timeline, expect");
      }
    }
    if (!has_duration) return Fail("", "a scenario needs \"duration\" (seconds)");
    if (!out->dt_cycle.empty() && out->dt_random_max > 0)
      return Fail("/dt_random", "give either dt or dt_random, not both");
    if (profiles && !ReadProfiles(*profiles, "/profiles")) return false;
    if (!characters) return Fail("", "a scenario needs \"characters\"");
    if (!ReadCharacters(*characters, "/characters")) return false;
    if (timeline && !ReadTimeline(*timeline, "/timeline")) return false;
    if (expect && !ReadExpectations(*expect, "/expect")) return false;
    std::stable_sort(out->timeline.begin(), out->timeline.end(),
                     [](const Event& a, const Event& b) { return a.at < b.at; });
    return true;
  }

 private:
  // ---- Errors ----------------------------------------------------------------------
  bool Fail(const std::string& pointer, const std::string& message) {
    return FailAt(index_ ? index_->OffsetOf(pointer) : 0, pointer, message);
  }
  bool FailAt(size_t offset, const std::string& pointer, const std::string& message) {
    if (error_) {
      error_->file = file_;
      mood::json_source::LineColumn(text_, offset, &error_->line, &error_->column);
      error_->key = pointer;
      error_->message = message;
    }
    return false;
  }

  // ---- Values ----------------------------------------------------------------------
  bool Number(const Json& v, const std::string& at, double lo, double hi, double* out) {
    if (!v.is_number()) return Fail(at, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) {
      char range[96];
      std::snprintf(range, sizeof range, "%g is outside [%g, %g]", x, lo, hi);
      return Fail(at, range);
    }
    *out = x;
    return true;
  }
  bool Float(const Json& v, const std::string& at, double lo, double hi, float* out) {
    double x = 0;
    if (!Number(v, at, lo, hi, &x)) return false;
    *out = static_cast<float>(x);
    return true;
  }
  template <size_t N>
  bool Floats(const Json& v, const std::string& at, double lo, double hi,
              std::array<float, N>* out) {
    if (!v.is_array() || v.size() != N) return Fail(at, "expected an array of " + std::to_string(N) + " numbers");
    for (size_t k = 0; k < N; ++k)
      if (!Float(v[k], Child(at, k), lo, hi, &(*out)[k])) return false;
    return true;
  }
  bool String(const Json& v, const std::string& at, std::string* out) {
    if (!v.is_string() || v.get_ref<const std::string&>().empty())
      return Fail(at, "expected a non-empty string");
    *out = v.get<std::string>();
    return true;
  }
  template <size_t N>
  bool Named(const Json& v, const std::string& at, const NamedValue (&table)[N], int32_t* out) {
    std::vector<std::string> names;
    for (const NamedValue& n : table) names.emplace_back(n.name);
    if (v.is_string()) {
      for (const NamedValue& n : table)
        if (v.get_ref<const std::string&>() == n.name) return *out = n.value, true;
    }
    return Fail(at, "expected one of " + Join(names));
  }
  bool Emotion(const std::string& name, const std::string& at, int32_t* out) {
    std::vector<std::string> names;
    for (int32_t e = 0; e < ENL_EMOTION_COUNT; ++e) {
      names.emplace_back(enl_emotion_name(e));
      if (name == enl_emotion_name(e)) return *out = e, true;
    }
    return Fail(at, "unknown emotion \"" + name + "\"; expected one of " + Join(names));
  }

  // A path in the file: "builtin", ${ENLIVEN_ASSETS}/..., absolute, or relative to the
  // scenario's folder.
  bool Path(const Json& v, const std::string& at, std::string* out) {
    std::string s;
    if (!String(v, at, &s)) return false;
    static constexpr std::string_view kAssets = "${ENLIVEN_ASSETS}";
    if (s.compare(0, kAssets.size(), kAssets) == 0) {
      out_->needs_assets = true;
      // Without an assets folder the path stays as written: the runner skips the scenario.
      *out = options_.assets_dir.empty() ? s : options_.assets_dir + s.substr(kAssets.size());
      return true;
    }
    const std::filesystem::path p(s);
    *out = p.is_absolute() ? s : (folder_ / p).lexically_normal().string();
    return true;
  }
  bool Source(const Json& v, const std::string& at, JsonSource* out) {
    if (v.is_string()) return Path(v, at, &out->path);
    if (v.is_object()) {
      out->text = v.dump();
      return true;
    }
    return Fail(at, "expected a file name or the JSON object itself");
  }

  // ---- Top level -------------------------------------------------------------------
  bool ReadDtCycle(const Json& v, const std::string& at) {
    if (!v.is_array() || v.empty()) return Fail(at, "dt is a non-empty array of frame times (seconds)");
    for (size_t i = 0; i < v.size(); ++i) {
      float dt = 0;
      if (!Float(v[i], Child(at, i), 0.0, ENL_MAX_DT, &dt)) return false;
      out_->dt_cycle.push_back(dt);
    }
    if (*std::max_element(out_->dt_cycle.begin(), out_->dt_cycle.end()) <= 0.0f)
      return Fail(at, "dt needs a frame time above 0, or time never advances");
    return true;
  }
  bool ReadDtRandom(const Json& v, const std::string& at) {
    if (!v.is_object()) return Fail(at, "dt_random is {\"min\": s, \"max\": s, \"seed\": n}");
    for (const auto& item : v.items()) {
      const std::string p = Child(at, item.key());
      if (item.key() == "min") {
        if (!Float(item.value(), p, 0.0001, ENL_MAX_DT, &out_->dt_random_min)) return false;
      } else if (item.key() == "max") {
        if (!Float(item.value(), p, 0.0001, ENL_MAX_DT, &out_->dt_random_max)) return false;
      } else if (item.key() == "seed") {
        if (!item.value().is_number_unsigned()) return Fail(p, "expected an unsigned integer");
        out_->dt_seed = item.value().get<uint64_t>();
      } else {
        return Fail(p, "unknown key \"" + item.key() + "\"; dt_random has min, max, seed");
      }
    }
    if (out_->dt_random_max <= 0 || out_->dt_random_min > out_->dt_random_max)
      return Fail(at, "dt_random needs 0 < min <= max");
    return true;
  }
  bool ReadHitches(const Json& v, const std::string& at) {
    if (!v.is_array()) return Fail(at, "hitches is an array of {\"at\": s, \"dt\": s}");
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string p = Child(at, i);
      if (!v[i].is_object() || !v[i].contains("at") || !v[i].contains("dt") || v[i].size() != 2)
        return Fail(p, "a hitch is {\"at\": seconds, \"dt\": seconds}");
      Scenario::Hitch h{};
      if (!Number(v[i]["at"], Child(p, "at"), 0.0, kMaxDuration, &h.at)) return false;
      if (!Float(v[i]["dt"], Child(p, "dt"), 0.0001, ENL_MAX_DT, &h.dt)) return false;
      out_->hitches.push_back(h);
    }
    return true;
  }
  bool ReadGaze(const Json& v, const std::string& at) {
    if (!v.is_object()) return Fail(at, "gaze is an object of enl_gaze_desc fields");
    enl_gaze_desc desc = ENL_GAZE_DESC_DEFAULT;
    for (const auto& item : v.items()) {
      const std::string p = Child(at, item.key());
      const GazeField* field = nullptr;
      for (const GazeField& f : kGazeFields)
        if (item.key() == f.name) field = &f;
      if (!field) {
        std::vector<std::string> names;
        for (const GazeField& f : kGazeFields) names.emplace_back(f.name);
        return Fail(p, "unknown gaze field \"" + item.key() + "\"; expected one of " + Join(names));
      }
      // The C API checks each field's own limits when the run starts.
      if (!Float(item.value(), p, -1e6, 1e6, &(desc.*(field->field)))) return false;
    }
    out_->gaze = desc;
    return true;
  }
  bool ReadProfiles(const Json& v, const std::string& at) {
    if (!v.is_object()) return Fail(at, "profiles is an object: name -> file or profile JSON");
    for (const auto& item : v.items()) {
      JsonSource s;
      if (!Source(item.value(), Child(at, item.key()), &s)) return false;
      out_->profiles.emplace_back(item.key(), std::move(s));
    }
    return true;
  }
  bool ProfileName(const Json& v, const std::string& at, std::string* out) {
    if (v.is_null()) return out->clear(), true;  // the built-in profile
    if (!String(v, at, out)) return false;
    for (const auto& p : out_->profiles)
      if (p.first == *out) return true;
    return Fail(at, "no profile \"" + *out + "\" in /profiles");
  }

  // ---- Characters ------------------------------------------------------------------
  bool ReadCharacters(const Json& v, const std::string& at) {
    if (!v.is_array() || v.empty()) return Fail(at, "characters is a non-empty array");
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string p = Child(at, i);
      if (!v[i].is_object()) return Fail(p, "a character is an object");
      CharacterSpec c;
      c.id = "npc" + std::to_string(i);
      for (const auto& item : v[i].items()) {
        const std::string& key = item.key();
        const std::string q = Child(p, key);
        const Json& x = item.value();
        if (key == "id") {
          if (!String(x, q, &c.id)) return false;
          // '*' ends a "who" pattern; . [ ] , separate trace column names.
          if (c.id.find_first_of("*.[],") != std::string::npos)
            return Fail(q, "an id may not hold * . [ ] or ,");
        } else if (key == "model") {
          if (x.is_string() && x.get_ref<const std::string&>() == "builtin") c.model = "builtin";
          else if (!Path(x, q, &c.model)) return false;
        } else if (key == "mapping") {
          if (!Path(x, q, &c.mapping)) return false;
        } else if (key == "profile") {
          if (!ProfileName(x, q, &c.profile)) return false;
        } else if (key == "expressions") {
          if (!Source(x, q, &c.expressions)) return false;
        } else if (key == "seed") {
          if (!x.is_number_unsigned() || x.get<uint64_t>() == 0) return Fail(q, "expected an integer above 0");
          c.seed = x.get<uint64_t>();
        } else if (key == "blink_rate") {
          if (!Float(x, q, 0.0, 60.0, &c.blink_rate)) return false;
        } else if (key == "position") {
          if (!Floats(x, q, -1e6, 1e6, &c.position)) return false;
        } else if (key == "yaw_deg") {
          if (!Float(x, q, -360.0, 360.0, &c.yaw_deg)) return false;
        } else if (key == "scale") {
          if (!Float(x, q, 0.001, 1000.0, &c.scale)) return false;
        } else if (key == "eye_output") {
          if (!Named(x, q, kEyeOutputs, &c.eye_output)) return false;
        } else if (key == "comment") {
        } else {
          return Fail(q, "unknown key \"" + key +
                             "\"; a character has id, model, mapping, profile, expressions, seed, "
                             "blink_rate, position, yaw_deg, scale, eye_output");
        }
      }
      if (out_->Find(c.id)) return Fail(Child(p, "id"), "id \"" + c.id + "\" is given twice");
      out_->characters.push_back(std::move(c));
    }
    return true;
  }

  bool Who(const Json& v, const std::string& at, std::vector<std::string>* out) {
    if (v.is_string() && v.get_ref<const std::string&>() == "*") {
      for (const CharacterSpec& c : out_->characters) out->push_back(c.id);
      return true;
    }
    std::vector<std::string> ids;
    // An id, or "guard_*": every character whose id starts with "guard_" (a crowd's groups).
    auto add = [&](const std::string& name, const std::string& where) {
      if (!name.ends_with('*')) {
        if (!out_->Find(name)) return Fail(where, "no character \"" + name + "\"");
        ids.push_back(name);
        return true;
      }
      const std::string prefix = name.substr(0, name.size() - 1);
      const size_t before = ids.size();
      for (const CharacterSpec& c : out_->characters)
        if (c.id.starts_with(prefix)) ids.push_back(c.id);
      if (ids.size() == before) return Fail(where, "no character id starts with \"" + prefix + "\"");
      return true;
    };
    if (v.is_string()) {
      if (!add(v.get<std::string>(), at)) return false;
    } else if (v.is_array() && !v.empty()) {
      for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_string()) return Fail(Child(at, i), "expected a character id");
        if (!add(v[i].get<std::string>(), Child(at, i))) return false;
      }
    } else {
      return Fail(at, "who is a character id, an id prefix ending in *, an array of them, or \"*\"");
    }
    *out = std::move(ids);
    return true;
  }
  // The "who" of an entry: given, or the only character.
  bool DefaultWho(const Json& entry, const std::string& at, std::vector<std::string>* out) {
    if (entry.contains("who")) return Who(entry["who"], Child(at, "who"), out);
    if (out_->characters.size() != 1)
      return Fail(at, "say \"who\": the scenario has several characters");
    out->push_back(out_->characters[0].id);
    return true;
  }

  // ---- Timeline --------------------------------------------------------------------
  bool ReadTimeline(const Json& v, const std::string& at) {
    if (!v.is_array()) return Fail(at, "timeline is an array of events");
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string p = Child(at, i);
      if (!v[i].is_object()) return Fail(p, "an event is an object");
      Event e;
      e.pointer = p;
      if (!v[i].contains("at")) return Fail(p, "an event needs \"at\" (seconds)");
      if (!Number(v[i]["at"], Child(p, "at"), 0.0, out_->duration, &e.at)) return false;
      // A reload changes a profile, for every character on it: it names no one.
      if (v[i].contains("reload_profile")) {
        if (v[i].contains("who"))
          return Fail(Child(p, "who"), "a reload changes the profile for every character on it: no \"who\"");
      } else if (!DefaultWho(v[i], p, &e.who)) {
        return false;
      }
      std::string action;
      for (const auto& item : v[i].items()) {
        const std::string& key = item.key();
        if (key == "at" || key == "who" || key == "comment") continue;
        if (IsModifier(key)) continue;
        if (!action.empty())
          return Fail(Child(p, key), "one action per event: this one already has \"" + action + "\"");
        action = key;
        if (!ReadAction(key, item.value(), Child(p, key), v[i], p, &e)) return false;
      }
      if (action.empty()) return Fail(p, "the event has no action (state, emotion, target, ...)");
      for (const auto& item : v[i].items())
        if (IsModifier(item.key()) && !ModifierFits(item.key(), e.kind))
          return Fail(Child(p, item.key()), "\"" + item.key() + "\" does not go with \"" + action + "\"");
      out_->timeline.push_back(std::move(e));
    }
    return true;
  }
  static bool IsModifier(const std::string& key) {
    return key == "space" || key == "file" || key == "json" || key == "expect_error";
  }
  static bool ModifierFits(const std::string& key, Event::Kind kind) {
    if (key == "space") return kind == Event::Kind::kBones;
    return kind == Event::Kind::kReloadProfile;
  }

  bool PerHand(const Json& v, const std::string& at, bool allow_null,
               std::vector<std::pair<int32_t, float>>* out) {
    if (!v.is_object() || v.empty()) return Fail(at, "expected {\"left\": value, \"right\": value}");
    for (const auto& item : v.items()) {
      const std::string q = Child(at, item.key());
      int32_t hand = 0;
      if (!Named(Json(item.key()), q, kSides, &hand)) return false;
      float value = -1.0f;  // -1: release (hold only)
      if (!(allow_null && item.value().is_null()) && !Float(item.value(), q, 0.0, 1.0, &value))
        return false;
      out->emplace_back(hand, value);
    }
    return true;
  }

  bool ReadAction(const std::string& key, const Json& v, const std::string& at, const Json& event,
                  const std::string& event_at, Event* e) {
    using K = Event::Kind;
    if (key == "state") {
      e->kind = K::kState;
      if (!v.is_object() || v.empty()) return Fail(at, "state is {\"fatigue\": 0..1, \"pain\": 0..1, \"pleasure\"/\"arousal\"/\"dominance\": -1..1}");
      for (const auto& item : v.items()) {
        const std::string q = Child(at, item.key());
        int32_t s = 0;
        if (!Named(Json(item.key()), q, kStates, &s)) return false;
        const double lo = s == ENL_STATE_FATIGUE || s == ENL_STATE_PAIN ? 0.0 : -1.0;
        float x = 0;
        if (!Float(item.value(), q, lo, 1.0, &x)) return false;
        e->values.emplace_back(s, x);
      }
    } else if (key == "emotion") {
      e->kind = K::kEmotion;
      if (!v.is_object() || v.empty()) return Fail(at, "emotion is {\"joy\": 0..1, ...}");
      for (const auto& item : v.items()) {
        const std::string q = Child(at, item.key());
        int32_t em = 0;
        float x = 0;
        if (!Emotion(item.key(), q, &em) || !Float(item.value(), q, 0.0, 1.0, &x)) return false;
        e->values.emplace_back(em, x);
      }
    } else if (key == "conversation") {
      e->kind = K::kConversation;
      if (!Named(v, at, kModes, &e->mode)) return false;
    } else if (key == "lod") {
      e->kind = K::kLod;
      if (!Named(v, at, kLods, &e->mode)) return false;
    } else if (key == "target") {
      return ReadTarget(v, at, e);
    } else if (key == "blink") {
      e->kind = K::kBlink;
      if (!v.is_boolean() || !v.get<bool>()) return Fail(at, "blink is true");
    } else if (key == "wink") {
      e->kind = K::kWink;
      e->a = 0.25f;
      if (v.is_string()) return Named(v, at, kSides, &e->mode);
      if (!v.is_object() || !v.contains("eye")) return Fail(at, "wink is \"left\", \"right\" or {\"eye\": ..., \"hold_s\": s}");
      for (const auto& item : v.items()) {
        const std::string q = Child(at, item.key());
        if (item.key() == "eye") {
          if (!Named(item.value(), q, kSides, &e->mode)) return false;
        } else if (item.key() == "hold_s") {
          if (!Float(item.value(), q, 0.0, 60.0, &e->a)) return false;
        } else {
          return Fail(q, "unknown key \"" + item.key() + "\"; a wink has eye, hold_s");
        }
      }
    } else if (key == "bones") {
      if (v.is_null()) {
        e->kind = K::kClearBones;
        return true;
      }
      e->kind = K::kBones;
      if (event.contains("space")) {
        static constexpr NamedValue kSpaces[] = {{"local", ENL_BONE_SPACE_LOCAL},
                                                 {"offset", ENL_BONE_SPACE_OFFSET}};
        if (!Named(event["space"], Child(event_at, "space"), kSpaces, &e->space)) return false;
      }
      return ReadBones(v, at, e);
    } else if (key == "grip") {
      e->kind = K::kGrip;
      return PerHand(v, at, false, &e->values);
    } else if (key == "hold") {
      e->kind = K::kHold;
      return PerHand(v, at, true, &e->values);
    } else if (key == "breathing") {
      e->kind = K::kBreathing;
      e->b = 1.0f;
      return Pair(v, at, "rate", 0.0, 60.0, &e->a, "depth", 0.0, 3.0, &e->b, true);
    } else if (key == "blink_rate") {
      e->kind = K::kBlinkRate;
      return Float(v, at, 0.0, 60.0, &e->a);
    } else if (key == "wander") {
      e->kind = K::kWander;
      e->a = 60.0f;
      e->b = 1.0f;
      return Pair(v, at, "saccades_per_minute", 0.0, 240.0, &e->a, "amplitude", 0.0, 2.0, &e->b, false);
    } else if (key == "idle_noise") {
      e->kind = K::kIdleNoise;
      e->a = 1.0f;
      e->b = 1.0f;
      return Pair(v, at, "amplitude", 0.0, 5.0, &e->a, "frequency", 0.1, 5.0, &e->b, false);
    } else if (key == "profile") {
      e->kind = K::kProfile;
      return ProfileName(v, at, &e->profile);
    } else if (key == "reload_profile") {
      e->kind = K::kReloadProfile;
      if (!ProfileName(v, at, &e->profile)) return false;
      if (e->profile.empty()) return Fail(at, "the built-in profile cannot be reloaded; name one of /profiles");
      const bool file = event.contains("file"), json = event.contains("json");
      if (file == json) return Fail(event_at, "a reload takes either \"file\" or \"json\"");
      if (file && !Path(event["file"], Child(event_at, "file"), &e->source.path)) return false;
      if (json) {
        const Json& j = event["json"];
        // A string is the text itself (so a test can give broken JSON); an object is dumped.
        e->source.text = j.is_string() ? j.get<std::string>() : j.dump();
      }
      if (event.contains("expect_error")) {
        const Json& x = event["expect_error"];
        if (x.is_boolean()) {
          e->expect_error = x.get<bool>();
        } else if (x.is_string() && !x.get_ref<const std::string&>().empty()) {
          e->expect_error = true;
          e->expect_error_text = x.get<std::string>();
        } else {
          return Fail(Child(event_at, "expect_error"), "expect_error is true, false or a text the error must hold");
        }
      }
    } else if (key == "place") {
      e->kind = K::kPlace;
      if (!v.is_object()) return Fail(at, "place is {\"position\": [x, y, z], \"yaw_deg\": deg}");
      for (const auto& item : v.items()) {
        const std::string q = Child(at, item.key());
        if (item.key() == "position") {
          if (!Floats(item.value(), q, -1e6, 1e6, &e->point)) return false;
        } else if (item.key() == "yaw_deg") {
          if (!Float(item.value(), q, -360.0, 360.0, &e->a)) return false;
        } else {
          return Fail(q, "unknown key \"" + item.key() + "\"; place has position, yaw_deg");
        }
      }
    } else {
      return Fail(at, "unknown action \"" + key +
                          "\"; an event has one of state, emotion, conversation, target, blink, "
                          "wink, bones, grip, hold, breathing, blink_rate, wander, idle_noise, lod, "
                          "profile, reload_profile, place");
    }
    return true;
  }

  bool Pair(const Json& v, const std::string& at, const char* ka, double alo, double ahi, float* a,
            const char* kb, double blo, double bhi, float* b, bool a_required) {
    if (!v.is_object()) return Fail(at, std::string("expected {\"") + ka + "\": ..., \"" + kb + "\": ...}");
    bool has_a = false;
    for (const auto& item : v.items()) {
      const std::string q = Child(at, item.key());
      if (item.key() == ka) {
        if (!Float(item.value(), q, alo, ahi, a)) return false;
        has_a = true;
      } else if (item.key() == kb) {
        if (!Float(item.value(), q, blo, bhi, b)) return false;
      } else {
        return Fail(q, "unknown key \"" + item.key() + "\"; expected " + ka + ", " + kb);
      }
    }
    if (a_required && !has_a) return Fail(at, std::string("needs \"") + ka + "\"");
    return true;
  }

  bool ReadTarget(const Json& v, const std::string& at, Event* e) {
    if (v.is_null()) {
      e->kind = Event::Kind::kClearTarget;
      return true;
    }
    e->kind = Event::Kind::kTarget;
    if (v.is_array()) return Floats(v, at, -1e6, 1e6, &e->point);
    if (!v.is_object())
      return Fail(at, "target is [x, y, z], {\"path\": [[t, x, y, z], ...]}, {\"character\": id}, "
                      "{\"distance\": m, \"yaw_deg\": deg, \"pitch_deg\": deg} or null");
    for (const auto& item : v.items()) {
      const std::string q = Child(at, item.key());
      if (item.key() == "character") {
        if (!String(item.value(), q, &e->target_character)) return false;
        if (!out_->Find(e->target_character)) return Fail(q, "no character \"" + e->target_character + "\"");
      } else if (item.key() == "path") {
        const Json& path = item.value();
        if (!path.is_array() || path.empty()) return Fail(q, "a path is [[t, x, y, z], ...]");
        for (size_t i = 0; i < path.size(); ++i) {
          std::array<float, 4> point{};
          if (!Floats(path[i], Child(q, i), -1e6, 1e6, &point)) return false;
          if (point[0] < 0 || (!e->path.empty() && point[0] <= e->path.back().t))
            return Fail(Child(q, i), "path times start at 0 or later and increase");
          e->path.push_back({point[0], {point[1], point[2], point[3]}});
        }
      } else if (item.key() == "within") {
        if (!Float(item.value(), q, 0.01, 1e6, &e->within)) return false;
      } else if (item.key() == "loop") {
        if (!item.value().is_boolean()) return Fail(q, "loop is true or false");
        e->loop = item.value().get<bool>();
      } else if (item.key() == "distance") {
        e->relative_target = true;
        if (!Float(item.value(), q, 0.01, 1e6, &e->a)) return false;
      } else if (item.key() == "yaw_deg") {
        e->relative_target = true;
        if (!Float(item.value(), q, -180.0, 180.0, &e->b)) return false;
      } else if (item.key() == "pitch_deg") {
        e->relative_target = true;
        if (!Float(item.value(), q, -90.0, 90.0, &e->c)) return false;
      } else {
        return Fail(q, "unknown key \"" + item.key() +
                           "\"; a target has path and loop, character, within, or distance, yaw_deg and pitch_deg");
      }
    }
    if (e->relative_target) {
      if (e->a <= 0) return Fail(at, "a target relative to the character needs \"distance\" (metres)");
      if (!e->path.empty() || !e->target_character.empty() || e->loop || e->within > 0)
        return Fail(at, "a relative target (distance, yaw_deg, pitch_deg) takes no path, character or within");
      return true;
    }
    if (e->path.empty() == e->target_character.empty())
      return Fail(at, "a moving target has either \"path\" or \"character\"");
    if (e->loop && e->path.size() < 2) return Fail(at, "a looping path needs two points or more");
    return true;
  }

  bool ReadBones(const Json& v, const std::string& at, Event* e) {
    if (!v.is_object() || v.empty()) return Fail(at, "bones is {\"BONE\": {\"rotation_deg\": [x, y, z]}, ...} or null");
    for (const auto& item : v.items()) {
      const std::string q = Child(at, item.key());
      if (!item.value().is_object()) return Fail(q, "a bone pose has translation, rotation or rotation_deg, scale");
      BoneInput b;
      b.bone = item.key();
      bool rotated = false;
      for (const auto& f : item.value().items()) {
        const std::string r = Child(q, f.key());
        if (f.key() == "translation") {
          if (!Floats(f.value(), r, -1e6, 1e6, &b.translation)) return false;
        } else if (f.key() == "scale") {
          if (!Floats(f.value(), r, -1e6, 1e6, &b.scale)) return false;
        } else if (f.key() == "rotation" || f.key() == "rotation_deg") {
          if (rotated) return Fail(r, "give rotation or rotation_deg, not both");
          rotated = true;
          if (f.key() == "rotation") {
            if (!Floats(f.value(), r, -1e6, 1e6, &b.rotation)) return false;
          } else {
            std::array<float, 3> deg{};
            if (!Floats(f.value(), r, -3600.0, 3600.0, &deg)) return false;
            b.rotation = EulerXyzDeg(deg);
          }
        } else {
          return Fail(r, "unknown key \"" + f.key() + "\"; a bone pose has translation, rotation, rotation_deg, scale");
        }
      }
      e->bones.push_back(b);
    }
    return true;
  }

  // Rotation about X, then Y, then Z (the parent's axes): q = qz * qy * qx.
  static std::array<float, 4> EulerXyzDeg(const std::array<float, 3>& deg) {
    double h[3];
    for (int k = 0; k < 3; ++k) h[k] = deg[static_cast<size_t>(k)] * kPi / 360.0;
    const double cx = std::cos(h[0]), sx = std::sin(h[0]), cy = std::cos(h[1]), sy = std::sin(h[1]),
                 cz = std::cos(h[2]), sz = std::sin(h[2]);
    // (x, y, z, w) of qz * qy * qx.
    return {static_cast<float>(sx * cy * cz - cx * sy * sz), static_cast<float>(cx * sy * cz + sx * cy * sz),
            static_cast<float>(cx * cy * sz - sx * sy * cz), static_cast<float>(cx * cy * cz + sx * sy * sz)};
  }

  // ---- Expectations ----------------------------------------------------------------
  bool ReadWindow(const Json& entry, const std::string& at, Window* w) {
    if (entry.contains("from") && !Number(entry["from"], Child(at, "from"), 0.0, out_->duration, &w->from))
      return false;
    if (entry.contains("to") && !Number(entry["to"], Child(at, "to"), 0.0, out_->duration, &w->to))
      return false;
    if (w->to >= 0 && w->to <= w->from) return Fail(at, "the window needs from < to");
    return true;
  }

  bool ReadExpectations(const Json& v, const std::string& at) {
    if (!v.is_array()) return Fail(at, "expect is an array of expectations");
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string p = Child(at, i);
      const Json& x = v[i];
      if (!x.is_object()) return Fail(p, "an expectation is an object");
      std::vector<std::string> who;
      if (!DefaultWho(x, p, &who)) return false;
      Expectation base;
      base.pointer = p;
      if (!ReadWindow(x, p, &base.window)) return false;
      const bool is_measure = x.contains("measure"), is_invariant = x.contains("invariant");
      if (is_measure == is_invariant) return Fail(p, "an expectation has either \"measure\" or \"invariant\"");
      for (const auto& item : x.items()) {
        const std::string& key = item.key();
        const std::string q = Child(p, key);
        const Json& y = item.value();
        if (key == "who" || key == "from" || key == "to" || key == "comment") continue;
        if (key == "why") {
          if (!String(y, q, &base.note)) return false;
        } else if (key == "invariant") {
          base.invariant = true;
          if (!String(y, q, &base.invariant_name)) return false;
          if (!FindInvariant(base.invariant_name)) {
            std::vector<std::string> names;
            for (const InvariantInfo& n : InvariantNames()) names.emplace_back(n.name);
            return Fail(q, "unknown invariant \"" + base.invariant_name + "\"; expected one of " + Join(names));
          }
        } else if (key == "measure") {
          if (!String(y, q, &base.measure.name)) return false;
          if (!FindMeasure(base.measure.name)) {
            std::vector<std::string> names;
            for (const MeasureInfo& n : MeasureNames()) names.emplace_back(n.name);
            return Fail(q, "unknown measure \"" + base.measure.name + "\"; expected one of " + Join(names));
          }
        } else if (key == "channel") {
          if (!String(y, q, &base.measure.channel)) return false;
        } else if (key == "emotion") {
          int32_t em = 0;
          if (!String(y, q, &base.measure.emotion) || !Emotion(base.measure.emotion, q, &em)) return false;
        } else if (key == "side") {
          static constexpr NamedValue kBoth[] = {{"left", 0}, {"right", 1}, {"both", -1}};
          int32_t side = -1;
          if (!Named(y, q, kBoth, &side)) return false;
          base.measure.side = side;
        } else if (key == "threshold") {
          if (!Number(y, q, 0.0, 1e6, &base.measure.threshold)) return false;
        } else if (key == "stat") {
          static constexpr NamedValue kStats[] = {{"min", 0}, {"max", 1}, {"mean", 2}, {"count", 3}};
          int32_t s = 0;
          if (!Named(y, q, kStats, &s)) return false;
          base.stat = y.get<std::string>();
        } else if (key == "min" || key == "max") {
          if (!y.is_number() || !std::isfinite(y.get<double>())) return Fail(q, "expected a number");
          (key == "min" ? base.min : base.max) = y.get<double>();
        } else if (key == "relative_to") {
          base.relative = true;
          if (!ReadRelative(y, q, &base)) return false;
        } else if (key == "compare") {
          static constexpr NamedValue kCompare[] = {{"ratio", 1}, {"difference", 0}};
          int32_t c = 1;
          if (!Named(y, q, kCompare, &c)) return false;
          base.ratio = c == 1;
        } else {
          return Fail(q, "unknown key \"" + key +
                             "\"; an expectation has who, from, to, measure or invariant, channel, "
                             "emotion, side, threshold, stat, min, max, relative_to, compare, why");
        }
      }
      if (!base.invariant && !CheckMeasure(x, p, &base)) return false;
      if (base.invariant && (base.min || base.max || base.relative))
        return Fail(p, "an invariant takes no min, max or relative_to");
      if (x.contains("compare") && !base.relative) return Fail(Child(p, "compare"), "compare needs relative_to");
      for (const std::string& id : who) {
        Expectation e = base;
        e.who = id;
        if (e.relative && e.relative_who.empty()) e.relative_who = id;
        out_->expectations.push_back(std::move(e));
      }
    }
    return true;
  }

  bool ReadRelative(const Json& y, const std::string& q, Expectation* e) {
    if (y.is_string()) {
      e->relative_who = y.get<std::string>();
      if (!out_->Find(e->relative_who)) return Fail(q, "no character \"" + e->relative_who + "\"");
      e->relative_window = e->window;
      return true;
    }
    if (!y.is_object()) return Fail(q, "relative_to is a character id or {\"who\": id, \"from\": s, \"to\": s}");
    for (const auto& item : y.items()) {
      const std::string r = Child(q, item.key());
      if (item.key() == "who") {
        if (!String(item.value(), r, &e->relative_who)) return false;
        if (!out_->Find(e->relative_who)) return Fail(r, "no character \"" + e->relative_who + "\"");
      } else if (item.key() != "from" && item.key() != "to") {
        return Fail(r, "unknown key \"" + item.key() + "\"; relative_to has who, from, to");
      }
    }
    return ReadWindow(y, q, &e->relative_window);
  }

  bool CheckMeasure(const Json& x, const std::string& p, Expectation* e) {
    const MeasureInfo* info = FindMeasure(e->measure.name);
    const std::string needs = info->needs;
    if (needs.find("channel") != std::string::npos && e->measure.channel.empty())
      return Fail(p, "measure \"" + e->measure.name + "\" needs \"channel\"");
    if (needs.find("emotion") != std::string::npos && e->measure.emotion.empty())
      return Fail(p, "measure \"" + e->measure.name + "\" needs \"emotion\"");
    if (info->kind == MeasureKind::kScalar && x.contains("stat"))
      return Fail(Child(p, "stat"), "measure \"" + e->measure.name + "\" is one value per window: no stat");
    if (info->kind == MeasureKind::kPerFrame && e->stat == "count")
      return Fail(Child(p, "stat"), "count is for event measures (blinks, saccades)");
    if (!e->min && !e->max) return Fail(p, "an expectation needs \"min\", \"max\" or both");
    if (e->min && e->max && *e->min > *e->max) return Fail(p, "min is above max");
    return true;
  }

  std::string_view text_;
  std::string file_;
  const ParseOptions& options_;
  ScenarioError* error_;
  std::filesystem::path folder_;
  std::optional<JsonIndex> index_;
  Scenario* out_ = nullptr;
};

}  // namespace

std::string FormatScenarioError(const ScenarioError& e) {
  std::string s = e.file;
  if (e.line > 0) {
    s += ':';
    s += std::to_string(e.line);
    s += ':';
    s += std::to_string(e.column);
  }
  s += ": ";
  if (!e.key.empty()) {
    s += e.key;
    s += ": ";
  }
  s += e.message;
  return s;
}

const CharacterSpec* Scenario::Find(const std::string& id) const {
  for (const CharacterSpec& c : characters)
    if (c.id == id) return &c;
  return nullptr;
}

bool ParseScenario(std::string_view text, const std::string& file, const ParseOptions& options,
                   Scenario* out, ScenarioError* error) {
  *out = Scenario{};
  Parser parser(text, file, options, error);
  try {
    return parser.Run(out);
  } catch (const std::exception& e) {  // nlohmann's type errors: a bug here, never a crash
    if (error) *error = {file, 0, 0, "", std::string("internal error: ") + e.what()};
    return false;
  }
}

bool LoadScenarioFile(const std::string& path, const ParseOptions& options, Scenario* out,
                      ScenarioError* error) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (error) *error = {path, 0, 0, "", "is a directory, not a scenario file"};
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = {path, 0, 0, "", std::string("cannot be read: ") + std::strerror(errno)};
    return false;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    if (error) *error = {path, 0, 0, "", "read error"};
    return false;
  }
  return ParseScenario(text, path, options, out, error);
}

}  // namespace enliven::scenario
