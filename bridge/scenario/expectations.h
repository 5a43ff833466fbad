// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Checks a run against its scenario's expectations and says, one line each, what was
// measured and what was expected.

#include <string>
#include <vector>

#include "runner.h"
#include "scenario.h"

namespace enliven::scenario {

struct ExpectationResult {
  const Expectation* expectation = nullptr;  ///< Null for an event failure.
  bool passed = false;
  double value = 0;      ///< The measured value (measures), when measured.
  bool measured = false;
  std::string line;      ///< "PASS guard blinks_per_minute [10, 120 s]: 17.2 (expected 8 .. 30)".
};

/// Every expectation of `scenario` on `run`, then one failed result per event failure.
std::vector<ExpectationResult> CheckExpectations(const Scenario& scenario, const RunResult& run);

/// The value of `e`'s measure (its stat over its window, or its ratio/difference with the
/// other one). False with `*error` when it cannot be taken.
bool MeasureExpectation(const Trace& trace, const Expectation& e, double* value, std::string* error);

}  // namespace enliven::scenario
