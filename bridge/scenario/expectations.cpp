// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "expectations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace enliven::scenario {
namespace {

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string WindowText(const Window& w) {
  std::string s = "[";
  s += Number(w.from);
  s += ", ";
  s += w.to < 0 ? std::string("end") : Number(w.to);
  s += " s]";
  return s;
}

// "blinks_per_minute", "weight[eyeBlinkLeft] max", "eye_yaw_deg[left] mean"...
std::string MeasureText(const Expectation& e) {
  std::string s = e.measure.name;
  std::string param = e.measure.channel.empty() ? e.measure.emotion : e.measure.channel;
  if (param.empty() && e.measure.side >= 0) param = e.measure.side == 0 ? "left" : "right";
  if (!param.empty()) {
    s += '[';
    s += param;
    s += ']';
  }
  const MeasureInfo* info = FindMeasure(e.measure.name);
  if (info && info->kind != MeasureKind::kScalar) {
    s += ' ';
    s += e.stat;
  }
  return s;
}

std::string Expected(const Expectation& e) {
  std::string s = "expected ";
  if (e.min && e.max) {
    s += Number(*e.min);
    s += " .. ";
    s += Number(*e.max);
  } else if (e.min) {
    s += ">= ";
    s += Number(*e.min);
  } else {
    s += "<= ";
    s += Number(*e.max);
  }
  return s;
}

bool Reduce(const std::vector<double>& values, const MeasureInfo& info, const std::string& stat,
            double* out, std::string* error) {
  if (info.kind == MeasureKind::kScalar) {
    if (values.empty()) return *error = "no value", false;
    *out = values.front();
    return true;
  }
  if (stat == "count") {
    *out = static_cast<double>(values.size());
    return true;
  }
  if (values.empty()) {
    *error = info.kind == MeasureKind::kPerEvent ? "no events in the window" : "no frames in the window";
    return false;
  }
  if (stat == "min") {
    *out = *std::min_element(values.begin(), values.end());
  } else if (stat == "max") {
    *out = *std::max_element(values.begin(), values.end());
  } else {
    double sum = 0;
    for (double v : values) sum += v;
    *out = sum / static_cast<double>(values.size());
  }
  return true;
}

bool One(const Trace& trace, const std::string& who, const Expectation& e, const Window& window,
         double* value, std::string* error) {
  const CharacterTrace* c = trace.Find(who);
  if (!c) return *error = "no character \"" + who + "\" in the run", false;
  const MeasureInfo* info = FindMeasure(e.measure.name);
  if (!info) return *error = "unknown measure", false;
  std::vector<double> values;
  if (!Measure(*c, e.measure, window, &values, nullptr, error)) return false;
  return Reduce(values, *info, e.stat, value, error);
}

}  // namespace

bool MeasureExpectation(const Trace& trace, const Expectation& e, double* value, std::string* error) {
  double a = 0;
  if (!One(trace, e.who, e, e.window, &a, error)) return false;
  if (!e.relative) {
    *value = a;
    return true;
  }
  double b = 0;
  std::string other_error;
  if (!One(trace, e.relative_who, e, e.relative_window, &b, &other_error)) {
    *error = "the reference (" + e.relative_who + " " + WindowText(e.relative_window) + "): " + other_error;
    return false;
  }
  if (e.ratio) {
    if (b == 0) {
      *error = "the reference is 0: no ratio (compare as a difference)";
      return false;
    }
    *value = a / b;
  } else {
    *value = a - b;
  }
  return true;
}

std::vector<ExpectationResult> CheckExpectations(const Scenario& scenario, const RunResult& run) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : scenario.expectations) {
    ExpectationResult r;
    r.expectation = &e;
    std::string head = e.who;
    head += ' ';
    std::string error;
    if (e.invariant) {
      head += e.invariant_name;
      head += ' ';
      head += WindowText(e.window);
      std::string violation;
      const CharacterTrace* c = run.trace.Find(e.who);
      r.passed = c && CheckInvariant(*c, e.invariant_name, e.window, &violation, &error);
      if (!c) error = "no character in the run";
      if (r.passed) {
        r.line = "PASS " + head;
      } else {
        r.line = "FAIL " + head + ": " + (error.empty() ? violation : "cannot check: " + error);
      }
    } else {
      head += MeasureText(e);
      if (e.relative) {
        head += e.ratio ? " / " : " - ";
        head += e.relative_who;
        if (e.relative_window.from != e.window.from || e.relative_window.to != e.window.to) {
          head += ' ';
          head += WindowText(e.relative_window);
        }
      }
      head += ' ';
      head += WindowText(e.window);
      if (MeasureExpectation(run.trace, e, &r.value, &error)) {
        r.measured = true;
        r.passed = std::isfinite(r.value) && (!e.min || r.value >= *e.min) && (!e.max || r.value <= *e.max);
        r.line = std::string(r.passed ? "PASS " : "FAIL ") + head + ": " + Number(r.value) + " (" + Expected(e) + ")";
      } else {
        r.line = "FAIL " + head + ": cannot measure: " + error;
      }
    }
    if (!r.passed && !e.note.empty()) r.line += "; why: " + e.note;
    results.push_back(std::move(r));
  }
  for (const EventFailure& f : run.event_failures) {
    ExpectationResult r;
    r.line = "FAIL event " + f.pointer + " at " + Number(f.at) + " s (" + f.who + "): " + f.message;
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace enliven::scenario
