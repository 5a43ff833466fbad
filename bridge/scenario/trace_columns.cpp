// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "trace_columns.h"

#include <cstdlib>

#include "measures.h"

namespace enliven::scenario {
namespace {

// "who.measure[param]" or "who.input.x" -> who and a spec.
bool ParseColumn(const std::string& column, std::string* who, MeasureSpec* spec, std::string* error) {
  const size_t dot = column.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == column.size()) {
    *error = "column \"" + column + "\" is not CHARACTER.MEASURE";
    return false;
  }
  *who = column.substr(0, dot);
  std::string rest = column.substr(dot + 1);
  std::string param;
  const size_t open = rest.find('[');
  if (open != std::string::npos) {
    if (rest.back() != ']' || open + 2 == rest.size()) {
      *error = "column \"" + column + "\": a parameter is written [PARAM] at the end";
      return false;
    }
    param = rest.substr(open + 1, rest.size() - open - 2);
    rest.resize(open);
  }
  if (rest.compare(0, 6, "input.") == 0) {  // "input.fatigue", "input.emotion[joy]"
    spec->name = "input";
    spec->channel = rest == "input.emotion" ? param : rest.substr(6);
    return true;
  }
  spec->name = rest;
  const MeasureInfo* info = FindMeasure(rest);
  if (!info) {
    *error = "column \"" + column + "\": unknown measure \"" + rest + "\"";
    return false;
  }
  if (info->kind != MeasureKind::kPerFrame) {
    *error = "column \"" + column + "\": " + rest + " is not measured per frame (a trace column is)";
    return false;
  }
  const std::string needs = info->needs;
  if (param.empty()) {
    if (needs.find("channel") != std::string::npos || needs.find("emotion") != std::string::npos) {
      *error = "column \"" + column + "\": " + rest + " needs a [" + needs + "]";
      return false;
    }
  } else if (needs.find("channel") != std::string::npos) {
    spec->channel = param;
  } else if (needs.find("emotion") != std::string::npos) {
    spec->emotion = param;
  } else if (param == "left" || param == "right" || param == "both") {
    spec->side = param == "left" ? 0 : param == "right" ? 1 : -1;
  } else {
    char* end = nullptr;
    spec->threshold = std::strtod(param.c_str(), &end);
    if (end == param.c_str() || *end != '\0') {
      *error = "column \"" + column + "\": unknown parameter \"" + param + "\"";
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<std::string> DefaultColumns(const Trace& trace) {
  std::vector<std::string> columns;
  for (const CharacterTrace& c : trace.characters)
    for (const char* m : {"eyelid_closure[left]", "eyelid_closure[right]", "breath_signal", "head_yaw_deg",
                          "head_pitch_deg", "eye_yaw_deg", "eye_pitch_deg", "pspi", "input.fatigue",
                          "input.pain", "input.pleasure", "input.arousal", "input.target"})
      columns.push_back(c.id + "." + m);
  return columns;
}

bool BuildTraceTable(const Trace& trace, const std::vector<std::string>& columns,
                     const std::string& title, TraceTable* out, std::string* error) {
  *out = TraceTable{};
  out->title = title;
  if (trace.characters.empty() || trace.characters.front().frames.empty()) {
    *error = "the run recorded no frames";
    return false;
  }
  for (const Frame& f : trace.characters.front().frames) out->time.push_back(f.time);
  // The default columns are what a plot would want; a rig that cannot show one (no eye
  // bones, no blink, no ARKit face for PSPI) simply goes without it.
  const bool defaults = columns.empty();
  const std::vector<std::string> wanted = defaults ? DefaultColumns(trace) : columns;
  for (const std::string& column : wanted) {
    std::string who;
    MeasureSpec spec;
    if (!ParseColumn(column, &who, &spec, error)) return false;
    std::vector<const CharacterTrace*> targets;
    if (who == "*") {
      for (const CharacterTrace& c : trace.characters) targets.push_back(&c);
    } else if (const CharacterTrace* c = trace.Find(who)) {
      targets.push_back(c);
    } else {
      *error = "column \"" + column + "\": no character \"" + who + "\"";
      return false;
    }
    for (const CharacterTrace* c : targets) {
      TraceColumn col;
      col.name = who == "*" ? c->id + column.substr(1) : column;
      std::string measure_error;
      if (!MeasureSeries(*c, spec, &col.values, &measure_error)) {
        if (defaults) continue;
        *error = "column \"" + col.name + "\": " + measure_error;
        return false;
      }
      if (spec.name == "head_yaw_deg")
        col.limits = {-c->gaze_desc.head_yaw_limit_deg, c->gaze_desc.head_yaw_limit_deg};
      if (spec.name == "head_pitch_deg")
        col.limits = {-c->gaze_desc.head_pitch_down_limit_deg, c->gaze_desc.head_pitch_up_limit_deg};
      out->columns.push_back(std::move(col));
    }
  }
  return true;
}

}  // namespace enliven::scenario
