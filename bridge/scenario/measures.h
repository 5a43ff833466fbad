// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Measures of a recorded character (trace.h), computed only from the pose the C API
// returned and what the scenario told the character: what a person watching the rendered
// character would see. docs/scenarios.md lists each one and how it is computed.

#include <string>
#include <vector>

#include "trace.h"

namespace enliven::scenario {

/// Which measure, with its parameters. `name` is one of MeasureNames().
struct MeasureSpec {
  std::string name;     ///< e.g. "weight", "blinks_per_minute", "head_yaw_deg".
  std::string channel;  ///< "weight": a morph name; "bone": "ROLE_OR_BONE.CHANNEL" with
                        ///< CHANNEL one of rotX rotY rotZ (degrees, offset from rest, as
                        ///< expressions read them), posX posY posZ, scaleX scaleY scaleZ.
  std::string emotion;  ///< "emotion_score": an enl_emotion_name().
  int side = -1;        ///< Eyes and hands: 0 left, 1 right, -1 both (mean / either).
  double threshold = 0; ///< 0 means the measure's default: "gaze_on_target" degrees (5);
                        ///< blinks and winks, lid closure (0.5); "perclos", lid closure
                        ///< (0.8); saccades, eye speed in degrees/s (50).
};

/// What kind of value a measure gives over a window.
enum class MeasureKind {
  kPerFrame,  ///< One value per frame (channels, angles): reduced by min/max/mean.
  kPerEvent,  ///< One value per event (each blink's closing time, each saccade's
              ///< amplitude): reduced by min/max/mean/count.
  kScalar     ///< One value for the window (rates, fractions).
};

struct MeasureInfo {
  const char* name;
  MeasureKind kind;
  const char* unit;      ///< "", "deg", "1/min", "ms", ...
  const char* needs;     ///< Which parameter it needs: "", "channel", "emotion", ...
  const char* summary;   ///< One line for docs and --help.
};

/// Every measure known, in documentation order.
const std::vector<MeasureInfo>& MeasureNames();
/// The entry of `name`, or null.
const MeasureInfo* FindMeasure(const std::string& name);

/// Time window [from, to] in seconds of character time; to < 0 means the end.
struct Window {
  double from = 0;
  double to = -1;
};

/// The values of `spec` over `window`: per frame, per event or one scalar (MeasureKind).
/// `frame_times` receives the time of each value (frames: the frame time; events: when the
/// event started; scalar: the window's start) when not null. False with `*error` when the
/// measure cannot be taken on this rig (e.g. no eye bones for eye angles, an unknown morph)
/// or the window holds no frames.
bool Measure(const CharacterTrace& trace, const MeasureSpec& spec, const Window& window,
             std::vector<double>* values, std::vector<double>* value_times,
             std::string* error);

/// Per-frame values of a kPerFrame measure over the whole trace (for traces and plots).
bool MeasureSeries(const CharacterTrace& trace, const MeasureSpec& spec,
                   std::vector<double>* values, std::string* error);

/// Invariants: properties that must hold on every frame of a window.
struct InvariantInfo {
  const char* name;
  const char* summary;
};
const std::vector<InvariantInfo>& InvariantNames();
const InvariantInfo* FindInvariant(const std::string& name);

/// Checks invariant `name` over `window`. True when it holds; otherwise `*violation` says
/// where and by how much (e.g. "t=12.35 s: head turned 412 deg/s, limit 200"). False with a
/// non-empty `*error` (and violation empty) when it cannot be checked on this trace.
bool CheckInvariant(const CharacterTrace& trace, const std::string& name, const Window& window,
                    std::string* violation, std::string* error);

}  // namespace enliven::scenario
