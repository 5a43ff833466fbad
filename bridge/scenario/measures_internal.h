// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Shared by the measure files (measures.cpp: the table and the face; eye_measures.cpp: lids,
// blinks, gaze and saccades; body_measures.cpp: breathing and grip; invariants.cpp). Not
// part of measures.h: what the runner and the tools use is Measure(), MeasureSeries() and
// CheckInvariant().

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "measures.h"

namespace enliven::scenario::internal {

// Defaults of MeasureSpec::threshold, and fixed thresholds (measures.cpp's summaries and
// docs/scenarios.md say where each comes from).
inline constexpr double kBlinkClosure = 0.5;       ///< A lid past half closed: a blink.
inline constexpr double kWinkOtherOpen = 0.3;      ///< A wink's other eye stays under this.
inline constexpr double kPerclosClosure = 0.8;     ///< P80 (Wierwille 1994).
inline constexpr double kSaccadeSpeedDegS = 50.0;  ///< Eye-in-head speed of a saccade.
inline constexpr double kOnTargetDeg = 5.0;        ///< gaze_on_target's default.

/// Frames [first, last] (inclusive) of a window.
struct Span {
  size_t first = 0, last = 0;
};

/// Per-frame values over a whole trace. present[i] == 0 where frame i has no value (e.g.
/// gaze_target_error_deg without a target); `present` empty: every frame has one.
struct Series {
  std::vector<double> values;
  std::vector<uint8_t> present;
  bool Has(size_t i) const { return present.empty() || present[i] != 0; }
};

/// One event (a blink, a saccade): when it started and its value.
struct Event {
  double time = 0;
  double value = 0;
};

/// The frames of window `w`; false with `*error` when it holds none.
bool FindSpan(const CharacterTrace& t, const Window& w, Span* span, std::string* error);

/// `*error` = text (when error is not null); returns false.
bool Fail(std::string* error, const std::string& text);
/// Eye or hand name for messages: "left", "right", "both".
const char* SideName(int side);

// ---- Per-frame series (whole trace) ---------------------------------------------------

bool WeightSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool BoneSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool InputSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool EmotionScoreSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out,
                        std::string* error);
bool EmotionMarginSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out,
                         std::string* error);
bool PspiSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool LidSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool HeadYawSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool HeadPitchSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool GazeYawSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool GazePitchSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool EyeYawSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool EyePitchSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool TargetErrorSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out,
                       std::string* error);
bool BreathSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);
bool GripSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error);

// ---- Events (whole trace; Measure keeps those starting in the window) ------------------

bool BlinkCloseEvents(const CharacterTrace& t, const MeasureSpec& s, std::vector<Event>* out,
                      std::string* error);
bool BlinkReopenEvents(const CharacterTrace& t, const MeasureSpec& s, std::vector<Event>* out,
                       std::string* error);
bool BlinkDurationEvents(const CharacterTrace& t, const MeasureSpec& s, std::vector<Event>* out,
                         std::string* error);
bool SaccadeAmplitudeEvents(const CharacterTrace& t, const MeasureSpec& s,
                            std::vector<Event>* out, std::string* error);
bool SaccadePeakSpeedEvents(const CharacterTrace& t, const MeasureSpec& s,
                            std::vector<Event>* out, std::string* error);

// ---- Scalars over a window's frames ---------------------------------------------------

bool BlinkRate(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
               std::string* error);
bool WinkCount(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
               std::string* error);
bool Perclos(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
             std::string* error);
bool BreathRate(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
                std::string* error);
bool IeRatio(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
             std::string* error);
bool SaccadeRate(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
                 std::string* error);
bool GazeOnTarget(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
                  std::string* error);

// ---- The eyelids (eye_measures.cpp) ----------------------------------------------------

/// Each eye's closure per frame in [0, 1]: its lid morph's weight over the weight at full
/// closure (RigInfo::lids). False with `*error` when the rig shows no blink.
bool EyeClosures(const CharacterTrace& t, std::vector<double>* left, std::vector<double>* right,
                 std::string* error);

// ---- The gaze from forward kinematics (eye_measures.cpp), for the invariants too --------

struct GazeTrace {
  bool has_head = false;  ///< The rig binds a head.
  bool has_eyes = false;  ///< It binds both eyes.
  /// Per frame, degrees, in the facing of the neck's parent (enl_gaze_state's frame).
  std::vector<double> head_yaw, head_pitch, gaze_yaw, gaze_pitch;
  /// The head's forward in the neck parent's axes (left, up, forward components).
  std::vector<glm::dvec3> head_dir;
  /// Each eye's direction in the head's axes (left, up, forward), and its yaw and pitch.
  std::vector<glm::dvec3> eye_in_head[2];
  std::vector<double> eye_yaw[2], eye_pitch[2];
  /// The gaze ray in world space: from the midpoint of the eye bones along the mean of
  /// their forwards.
  std::vector<glm::dvec3> gaze_origin, gaze_dir;
  /// Degrees between the gaze ray and the direction from its origin to the target; NaN
  /// without a target.
  std::vector<double> target_error;
  /// Yaw and pitch of the direction from the gaze's origin to the target, in the neck
  /// parent's facing; NaN without a target.
  std::vector<double> target_yaw, target_pitch;
};

/// Poses every frame of `t` (pose_fk.h) and measures the head and, when the rig has both
/// eye bones, the eyes. False with `*error` only when a frame cannot be posed.
bool ComputeGaze(const CharacterTrace& t, GazeTrace* out, std::string* error);
/// "the rig binds no head bone ..." / "... no eye bones ..." errors.
bool NeedHead(const GazeTrace& g, std::string* error);
bool NeedEyes(const GazeTrace& g, std::string* error);

/// The eyes' direction in the head per frame: one eye, or (side -1) the two eyes' mean.
std::vector<glm::dvec3> EyeInHead(const GazeTrace& g, int side);

/// One saccade: a run of consecutive frames whose eye-in-head angular speed (the angle
/// between a frame's direction and the previous one's, over the time between them) exceeds
/// a fifth of the threshold, with at least one frame above the threshold. `start` is the
/// frame before the run (where the eye set off), `end` its last frame.
struct Saccade {
  size_t start = 0, end = 0;
  double amplitude_deg = 0;   ///< Angle between the directions at start and end.
  double peak_speed_deg_s = 0;
};
std::vector<Saccade> DetectSaccades(const CharacterTrace& t, const std::vector<glm::dvec3>& dirs,
                                    double threshold_deg_s);

}  // namespace enliven::scenario::internal
