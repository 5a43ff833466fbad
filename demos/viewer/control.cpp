// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "control.h"

#include <cstdio>

#include "enliven/enliven.h"

namespace viewer {
namespace {

using nlohmann::json;

bool ReadFloat(const json& v, const std::string& key, double lo, double hi, float* out, std::string* error) {
  if (!v.is_number()) {
    *error = key + ": a number is needed";
    return false;
  }
  const double x = v.get<double>();
  if (!(x >= lo && x <= hi)) {
    char text[96];
    std::snprintf(text, sizeof text, ": %g is outside [%g, %g]", x, lo, hi);
    *error = key + text;
    return false;
  }
  *out = static_cast<float>(x);
  return true;
}

bool ReadBool(const json& v, const std::string& key, bool* out, std::string* error) {
  if (!v.is_boolean()) {
    *error = key + ": true or false";
    return false;
  }
  *out = v.get<bool>();
  return true;
}

bool ReadTarget(const json& v, ControlRequest* out, std::string* error) {
  out->set_target = true;
  if (v.is_null()) {
    out->target.reset();
    return true;
  }
  // World space in metres; the bound keeps every squared distance the C API takes finite.
  constexpr double kMax = 1e6;
  std::array<float, 3> p{};
  if (!v.is_array() || v.size() != 3) {
    *error = "target: [x, y, z] in metres, world space, or null";
    return false;
  }
  for (size_t k = 0; k < 3; ++k)
    if (!ReadFloat(v[k], "target[" + std::to_string(k) + "]", -kMax, kMax, &p[k], error)) return false;
  out->target = p;
  return true;
}

bool ReadEmotions(const json& v, ControlRequest* out, std::string* error) {
  if (!v.is_object()) {
    *error = "emotions: an object {\"joy\": 0.5, ...} is needed";
    return false;
  }
  for (const auto& [name, intensity] : v.items()) {
    int e = 0;
    while (e < ENL_EMOTION_COUNT && name != enl_emotion_name(e)) ++e;
    if (e == ENL_EMOTION_COUNT) {
      *error = "emotions: unknown emotion \"" + name + "\"";
      return false;
    }
    float x = 0;
    if (!ReadFloat(intensity, "emotions." + name, 0, 1, &x, error)) return false;
    out->emotions.emplace_back(e, x);
  }
  return true;
}

}  // namespace

bool ParseControl(const json& body, ControlRequest* out, std::string* error) {
  *out = ControlRequest{};
  if (!body.is_object() || !body.contains("id") || !body["id"].is_string()) {
    *error = "a control needs {\"id\": \"<character>\", ...}";
    return false;
  }
  for (const auto& [key, value] : body.items()) {
    if (key == "id") {
      out->id = value.get<std::string>();
      continue;
    }
    int state = 0;
    while (state < 5 && key != kStateNames[state]) ++state;
    if (state < 5) {
      float x = 0;
      if (!ReadFloat(value, key, state < 2 ? 0.0 : -1.0, 1.0, &x, error)) return false;
      out->state[state] = x;
    } else if (key == "emotions") {
      if (!ReadEmotions(value, out, error)) return false;
    } else if (key == "conversation") {
      int mode = 0;
      while (mode < 3 && !(value.is_string() && value.get<std::string>() == kConversationNames[mode])) ++mode;
      if (mode == 3) {
        *error = "conversation: idle, listening or speaking";
        return false;
      }
      out->conversation = mode;
    } else if (key == "lod") {
      if (!value.is_number_integer() || value.get<int64_t>() < ENL_LOD_FULL ||
          value.get<int64_t>() > ENL_LOD_OFF_SCREEN) {
        *error = "lod: 0..3 (full, no fingers, face only, off screen)";
        return false;
      }
      out->lod = value.get<int>();
    } else if (key == "target") {
      if (!ReadTarget(value, out, error)) return false;
    } else if (key == "blink") {
      if (!ReadBool(value, key, &out->blink, error)) return false;
    } else if (key == "still") {
      if (!ReadBool(value, key, &out->still, error)) return false;
    } else {
      *error = "unknown control \"" + key + "\"";
      return false;
    }
  }
  return true;
}

}  // namespace viewer
