// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Turns a run into a trace table (trace_csv.h): the columns asked for, named
// CHARACTER.MEASURE[PARAM] ("guard.head_yaw_deg", "guard.weight[eyeBlinkLeft]",
// "*.eye_yaw_deg[left]" for every character, "guard.input.fatigue"), each measured per
// frame (measures.h). The head's angles carry the gaze limits for plots.

#include <string>
#include <vector>

#include "trace.h"
#include "trace_csv.h"

namespace enliven::scenario {

/// What a plot of each character wants to see: eyelids, breathing, head and eye angles,
/// PSPI and its inputs (BuildTraceTable leaves out those its rig cannot show).
std::vector<std::string> DefaultColumns(const Trace& trace);

/// Builds the table of `columns` (empty: DefaultColumns, less those not measurable on the
/// character's rig). False with `*error` naming the column that is malformed, unknown, not
/// per frame, or (when asked for) not measurable on its rig.
bool BuildTraceTable(const Trace& trace, const std::vector<std::string>& columns,
                     const std::string& title, TraceTable* out, std::string* error);

}  // namespace enliven::scenario
