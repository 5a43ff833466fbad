// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Invariants: properties every frame of a window must have, checked on the recorded pose
// (the header's promises, and the gaze's limits as docs/gaze.md states them). A violation
// says where (the worst or first frame) and by how much.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "measures_internal.h"
#include "pose_fk.h"

namespace enliven::scenario {
namespace {

using namespace internal;

// Head-chain and eye speeds may pass the desc's caps by this much, for the motion the caps
// do not govern: the idle noise on the head (about 1.5 deg at 0.3 Hz: a few deg/s), the
// eyes' counter-rotation against it, and the per-eye aim and vergence added after the
// coordination job (docs/gaze.md). Measured on the built-in character through target jumps,
// a bird at 8 m/s and a target circling the head at 30 to 144 fps: the head at 201 deg/s
// for its 200 cap, the eyes at 540 for their 500 (the gaze tests allow 550-560).
constexpr double kSpeedFactor = 1.1;
constexpr double kSpeedSlackDegS = 20.0;
// The head may pass its limits by this much: the idle noise rides on a head held at its
// limit (0.3 x 1.5 deg while tracking, 1.5 deg while wandering), with room to spare.
constexpr double kLimitToleranceDeg = 3.0;
// A saccade that leaves a reached target and ends farther than this from it is a wander
// (or look-away) saccade; the same 5 deg as gaze_on_target's default, above the eyes'
// landing error on a target (under 0.5 deg, docs/gaze.md) and below nearly every wander
// saccade's amplitude (0.5-25 deg, most above 5: HUMAN_DATA 2).
constexpr double kWanderSaccadeDeg = 5.0;
// No head turns this far between two frames: at the 200 deg/s cap even a 0.1 s frame
// (the longest step Enliven integrates) moves it 20 deg; a flip across the back does.
constexpr double kFlipDeg = 30.0;
// |q| within this of 1 (the fuzz targets' tolerance, tests/fuzz/fuzz_common.h).
constexpr double kUnitTolerance = 1e-3;

std::string At(const CharacterTrace& t, size_t i) {
  char text[64];
  std::snprintf(text, sizeof(text), "t=%.3f s (frame %zu)", t.frames[i].time, i);
  return text;
}

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", v);
  return text;
}

// The first bad frame and how many there are.
struct Bad {
  size_t count = 0;
  std::string first;
  void Add(const std::string& what) {
    if (count++ == 0) first = what;
  }
  bool Report(std::string* violation) const {
    if (count == 0) return true;
    if (violation) *violation = first + (count > 1 ? " (" + std::to_string(count) + " in all)" : "");
    return false;
  }
};

bool NoNan(const CharacterTrace& t, const Span& w, std::string* violation, std::string*) {
  Bad bad;
  for (size_t i = w.first; i <= w.last; ++i) {
    const Frame& f = t.frames[i];
    for (size_t m = 0; m < f.weights.size(); ++m)
      if (!std::isfinite(f.weights[m]))
        bad.Add(At(t, i) + ": weight '" +
                (m < t.rig.morph_names.size() ? t.rig.morph_names[m] : std::to_string(m)) +
                "' is " + Num(f.weights[m]));
    for (const enl_bone_pose& p : f.bones) {
      const float* v[3] = {p.translation, p.rotation, p.scale};
      const int count[3] = {3, 4, 3};
      const char* names[3] = {"translation", "rotation", "scale"};
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < count[c]; ++k)
          if (!std::isfinite(v[c][k]))
            bad.Add(At(t, i) + ": bone '" +
                    (p.bone_index < t.rig.bones.size() ? t.rig.bones[p.bone_index].name
                                                       : std::to_string(p.bone_index)) +
                    "' " + names[c] + "[" + std::to_string(k) + "] is " + Num(v[c][k]));
    }
  }
  return bad.Report(violation);
}

bool WeightsInRange(const CharacterTrace& t, const Span& w, std::string* violation, std::string*) {
  Bad bad;
  for (size_t i = w.first; i <= w.last; ++i) {
    const Frame& f = t.frames[i];
    for (size_t m = 0; m < f.weights.size(); ++m)
      if (!(f.weights[m] >= 0.0f && f.weights[m] <= 1.0f))
        bad.Add(At(t, i) + ": weight '" +
                (m < t.rig.morph_names.size() ? t.rig.morph_names[m] : std::to_string(m)) +
                "' is " + Num(f.weights[m]) + ", outside [0, 1]");
  }
  return bad.Report(violation);
}

bool UnitRotations(const CharacterTrace& t, const Span& w, std::string* violation, std::string*) {
  Bad bad;
  for (size_t i = w.first; i <= w.last; ++i)
    for (const enl_bone_pose& p : t.frames[i].bones) {
      const float* q = p.rotation;
      const double len = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] +
                                   double(q[3]) * q[3]);
      if (!(std::fabs(len - 1.0) <= kUnitTolerance))
        bad.Add(At(t, i) + ": bone '" +
                (p.bone_index < t.rig.bones.size() ? t.rig.bones[p.bone_index].name
                                                   : std::to_string(p.bone_index)) +
                "' has a rotation of length " + Num(len));
    }
  return bad.Report(violation);
}

double Wrap(double deg) {
  while (deg > 180) deg -= 360;
  while (deg <= -180) deg += 360;
  return deg;
}

bool JointSpeeds(const CharacterTrace& t, const Span& w, std::string* violation, std::string* error) {
  GazeTrace g;
  if (!ComputeGaze(t, &g, error) || !NeedHead(g, error)) return false;
  const enl_gaze_desc& d = t.gaze_desc;
  struct Joint {
    const char* name;
    double limit;
  };
  const Joint joints[4] = {{"head yaw", d.head_yaw_speed_deg_s},
                           {"head pitch", d.head_pitch_speed_deg_s},
                           {"left eye", d.eye_speed_deg_s},
                           {"right eye", d.eye_speed_deg_s}};
  double worst = 0;  // speed / allowed
  size_t worst_frame = 0, over = 0;
  int worst_joint = 0;
  double worst_speed = 0;
  for (size_t i = w.first + 1; i <= w.last; ++i) {
    const double dt = t.frames[i].time - t.frames[i - 1].time;
    if (!(dt > 0)) continue;
    double speed[4] = {std::fabs(Wrap(g.head_yaw[i] - g.head_yaw[i - 1])) / dt,
                       std::fabs(g.head_pitch[i] - g.head_pitch[i - 1]) / dt, 0, 0};
    const int joint_count = g.has_eyes ? 4 : 2;
    for (int e = 0; g.has_eyes && e < 2; ++e)
      speed[2 + e] = AngleDeg(g.eye_in_head[e][i - 1], g.eye_in_head[e][i]) / dt;
    bool frame_over = false;
    for (int j = 0; j < joint_count; ++j) {
      const double allowed = joints[j].limit * kSpeedFactor + kSpeedSlackDegS;
      const double ratio = speed[j] / allowed;
      if (!(ratio <= 1.0)) frame_over = true;
      if (!(ratio <= worst)) {
        worst = std::isfinite(ratio) ? ratio : 1e300;
        worst_frame = i;
        worst_joint = j;
        worst_speed = speed[j];
      }
    }
    over += frame_over;
  }
  if (over == 0) return true;
  const Joint& j = joints[worst_joint];
  if (violation)
    *violation = At(t, worst_frame) + ": " + j.name + " moved at " + Num(worst_speed) +
                 " deg/s, allowed " + Num(j.limit * kSpeedFactor + kSpeedSlackDegS) + " (limit " +
                 Num(j.limit) + " x " + Num(kSpeedFactor) + " + " + Num(kSpeedSlackDegS) +
                 " deg/s for the idle noise); " + std::to_string(over) + " frame(s) over";
  return false;
}

bool HeadLimits(const CharacterTrace& t, const Span& w, std::string* violation, std::string* error) {
  GazeTrace g;
  if (!ComputeGaze(t, &g, error) || !NeedHead(g, error)) return false;
  const enl_gaze_desc& d = t.gaze_desc;
  double worst = 0;
  size_t worst_frame = 0, over = 0;
  std::string what;
  for (size_t i = w.first; i <= w.last; ++i) {
    const double yaw_over = std::fabs(g.head_yaw[i]) - d.head_yaw_limit_deg;
    const double pitch_over = g.head_pitch[i] >= 0 ? g.head_pitch[i] - d.head_pitch_up_limit_deg
                                                   : -g.head_pitch[i] - d.head_pitch_down_limit_deg;
    const double excess = std::max(yaw_over, pitch_over);
    if (excess > kLimitToleranceDeg) ++over;
    if (excess > worst) {
      worst = excess;
      worst_frame = i;
      what = yaw_over >= pitch_over
                 ? "head yaw " + Num(g.head_yaw[i]) + " deg, limit +-" + Num(d.head_yaw_limit_deg)
                 : "head pitch " + Num(g.head_pitch[i]) + " deg, limits +" +
                       Num(d.head_pitch_up_limit_deg) + "/-" + Num(d.head_pitch_down_limit_deg);
    }
  }
  if (over == 0) return true;
  if (violation)
    *violation = At(t, worst_frame) + ": " + what + " (tolerance " + Num(kLimitToleranceDeg) +
                 " deg); " + std::to_string(over) + " frame(s) over";
  return false;
}

bool NoWanderWhileTarget(const CharacterTrace& t, const Span& w, std::string* violation,
                         std::string* error) {
  GazeTrace g;
  if (!ComputeGaze(t, &g, error) || !NeedEyes(g, error)) return false;
  // In reach: the target's direction from the eyes, in the neck parent's facing, within the
  // head's limits plus the eyes' (the gaze desc's); a target past them is let go of, and the
  // gaze turning away from it then is no wander.
  const enl_gaze_desc& d = t.gaze_desc;
  auto in_reach = [&](size_t i) {
    return t.frames[i].inputs.has_target &&
           std::fabs(g.target_yaw[i]) <= d.head_yaw_limit_deg + d.eye_yaw_limit_deg &&
           g.target_pitch[i] <= d.head_pitch_up_limit_deg + d.eye_pitch_up_limit_deg &&
           g.target_pitch[i] >= -(d.head_pitch_down_limit_deg + d.eye_pitch_down_limit_deg);
  };
  // Reached: from the first frame the gaze is within kOnTargetDeg of the target, until the
  // target is cleared or leaves the reach.
  std::vector<uint8_t> reached(t.frames.size(), 0);
  bool on = false;
  for (size_t i = 0; i < t.frames.size(); ++i) {
    if (!in_reach(i)) on = false;
    else if (g.target_error[i] <= kOnTargetDeg) on = true;
    reached[i] = on;
  }
  auto idle_target = [&](size_t i) {
    return in_reach(i) && t.frames[i].inputs.conversation == ENL_CONVERSATION_IDLE;
  };
  Bad bad;
  for (const Saccade& s : DetectSaccades(t, EyeInHead(g, -1), kSaccadeSpeedDegS)) {
    if (s.start < w.first || s.end > w.last) continue;
    if (!reached[s.start] || !idle_target(s.start) || !idle_target(s.end)) continue;
    const Frame& end = t.frames[s.end];
    const glm::dvec3 to_target =
        glm::dvec3(end.inputs.target[0], end.inputs.target[1], end.inputs.target[2]) - g.gaze_origin[s.end];
    const double after = g.target_error[s.end];
    // Where the eyes were before the saccade, seen against the target as it is at its end: a
    // saccade that moves towards a moved target (a catch-up, a jump) is not a wander.
    const double before = AngleDeg(g.gaze_dir[s.start], to_target);
    if (after > kWanderSaccadeDeg && after > before)
      bad.Add(At(t, s.start) + ": a saccade of " + Num(s.amplitude_deg) + " deg left the target, " +
              "ending " + Num(after) + " deg from it (limit " + Num(kWanderSaccadeDeg) + ")");
  }
  return bad.Report(violation);
}

bool NoFlip(const CharacterTrace& t, const Span& w, std::string* violation, std::string* error) {
  GazeTrace g;
  if (!ComputeGaze(t, &g, error) || !NeedHead(g, error)) return false;
  double worst = 0;
  size_t worst_frame = 0, over = 0;
  for (size_t i = w.first + 1; i <= w.last; ++i) {
    const double turn = AngleDeg(g.head_dir[i - 1], g.head_dir[i]);
    if (turn > kFlipDeg) ++over;
    if (turn > worst) {
      worst = turn;
      worst_frame = i;
    }
  }
  if (over == 0) return true;
  if (violation)
    *violation = At(t, worst_frame) + ": the head turned " + Num(worst) + " deg in one frame (yaw " +
                 Num(g.head_yaw[worst_frame - 1]) + " -> " + Num(g.head_yaw[worst_frame]) +
                 " deg, limit " + Num(kFlipDeg) + "); " + std::to_string(over) + " frame(s) over";
  return false;
}

using CheckFn = bool (*)(const CharacterTrace&, const Span&, std::string*, std::string*);

struct InvariantEntry {
  InvariantInfo info;
  CheckFn check;
};

const std::vector<InvariantEntry>& Invariants() {
  static const std::vector<InvariantEntry> table = {
      {{"no_nan", "Every morph weight and every bone pose component (translation, rotation, "
                  "scale) of every frame is finite."},
       NoNan},
      {{"weights_in_range", "Every morph weight of every frame is in [0, 1]."}, WeightsInRange},
      {{"unit_rotations", "Every bone pose rotation is a unit quaternion: its length within "
                          "0.001 of 1."},
       UnitRotations},
      {{"joint_speed_within_limits",
        "Between consecutive frames the head chain's yaw and pitch speed (head_yaw_deg and "
        "head_pitch_deg's change over the time between the frames) and each eye's eye-in-head "
        "angular speed stay within the trace's gaze desc speeds x 1.1 + 20 deg/s (room for the "
        "idle noise, its counter-rotation and the per-eye aim, which the caps do not govern). "
        "The violation names the worst frame. Needs a head bone; the eyes are checked when the "
        "rig has eye bones."},
       JointSpeeds},
      {{"head_within_limits",
        "head_yaw_deg stays within +-head_yaw_limit_deg and head_pitch_deg within "
        "[-head_pitch_down_limit_deg, head_pitch_up_limit_deg] of the trace's gaze desc, plus "
        "3 deg for the idle noise that rides on a head held at its limit. Needs a head bone."},
       HeadLimits},
      {{"no_wander_saccade_while_target",
        "While a target is set within the gaze's reach (its direction from the eyes, in the "
        "neck parent's facing, within the gaze desc's head limits plus eye limits) and the "
        "conversation is idle, once the gaze has reached it (gaze_target_error_deg <= 5), no "
        "saccade (saccade_amplitude_deg's, both eyes' mean, 50 deg/s) ends more than 5 deg "
        "from the target and farther from it than the eyes were before the saccade (so "
        "catching up with a moved target is allowed). Needs eye bones; holds trivially "
        "without a target."},
       NoWanderWhileTarget},
      {{"no_flip",
        "The head's direction (in the neck parent's facing) never turns by more than 30 deg "
        "between consecutive frames: the 200 deg/s cap gives at most 20 deg in Enliven's "
        "longest 0.1 s step, so more is a flip (e.g. across the back at +-180). Needs a head "
        "bone."},
       NoFlip},
  };
  return table;
}

}  // namespace

const std::vector<InvariantInfo>& InvariantNames() {
  static const std::vector<InvariantInfo> names = [] {
    std::vector<InvariantInfo> v;
    for (const InvariantEntry& e : Invariants()) v.push_back(e.info);
    return v;
  }();
  return names;
}

const InvariantInfo* FindInvariant(const std::string& name) {
  for (const InvariantInfo& i : InvariantNames())
    if (name == i.name) return &i;
  return nullptr;
}

bool CheckInvariant(const CharacterTrace& trace, const std::string& name, const Window& window,
                    std::string* violation, std::string* error) {
  if (violation) violation->clear();
  if (error) error->clear();
  const InvariantEntry* entry = nullptr;
  for (const InvariantEntry& e : Invariants())
    if (name == e.info.name) entry = &e;
  if (!entry) {
    if (error) *error = std::string("unknown invariant '") + name + "'";
    return false;
  }
  Span span;
  if (!FindSpan(trace, window, &span, error)) return false;
  std::string why;
  const bool holds = entry->check(trace, span, violation, &why);
  if (!holds && !why.empty()) {
    if (violation) violation->clear();
    if (error) *error = why;
  }
  return holds;
}

}  // namespace enliven::scenario
