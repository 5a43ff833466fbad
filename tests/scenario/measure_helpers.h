// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Shorthands of the measure tests: a spec by name, a measure's values (failing the test when
// it cannot be taken), its one value, a mean.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "measures.h"

namespace enliven::scenario::test {

inline MeasureSpec Spec(const char* name, int side = -1, double threshold = 0) {
  MeasureSpec s;
  s.name = name;
  s.side = side;
  s.threshold = threshold;
  return s;
}

inline std::vector<double> Values(const CharacterTrace& t, const MeasureSpec& s, Window w = {}) {
  std::vector<double> v;
  std::string error;
  EXPECT_TRUE(Measure(t, s, w, &v, nullptr, &error)) << s.name << ": " << error;
  return v;
}

/// A per-window measure's value (NaN, and a failure, when it gave not exactly one).
inline double Scalar(const CharacterTrace& t, const MeasureSpec& s, Window w = {}) {
  const std::vector<double> v = Values(t, s, w);
  EXPECT_EQ(v.size(), 1u) << s.name;
  return v.size() == 1 ? v[0] : NAN;
}

inline double Mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? NAN : sum / static_cast<double>(v.size());
}

}  // namespace enliven::scenario::test
