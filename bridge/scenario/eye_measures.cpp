// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The eyes as the pose shows them: lid closure, blinks and winks (their times interpolated
// between frames, so 30 and 144 fps agree), PERCLOS, the head's and the eyes' angles from
// forward kinematics, the gaze's error on the target, and saccades.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "measures_internal.h"
#include "pose_fk.h"

namespace enliven::scenario::internal {
namespace {

double Threshold(const MeasureSpec& s, double fallback) { return s.threshold > 0 ? s.threshold : fallback; }

// Time at which the segment (t0, v0) - (t1, v1) crosses `level` (linear between frames).
double Cross(double t0, double v0, double t1, double v1, double level) {
  return v1 == v0 ? t1 : t0 + (t1 - t0) * (level - v0) / (v1 - v0);
}

bool EyeClosure(const CharacterTrace& t, int eye, std::vector<double>* out, std::string* error) {
  const LidMorph& lid = t.rig.lids[eye];
  if (lid.morph < 0 || static_cast<size_t>(lid.morph) >= t.rig.morph_names.size())
    return Fail(error, std::string("the rig shows no blink on the ") + SideName(eye) +
                           " eye: it binds no eyeBlink" + (eye == 0 ? "Left" : "Right") +
                           " morph and its binding report names no blink expression moving a morph");
  const double full = lid.full > 0.0f ? lid.full : 1.0;
  out->resize(t.frames.size());
  for (size_t i = 0; i < t.frames.size(); ++i) {
    const Frame& f = t.frames[i];
    if (f.weights.size() <= static_cast<size_t>(lid.morph))
      return Fail(error, std::string("frame ") + std::to_string(i) + " has too few weights for the lid morph");
    (*out)[i] = std::clamp(static_cast<double>(f.weights[static_cast<size_t>(lid.morph)]) / full, 0.0, 1.0);
  }
  return true;
}

// One closure of the lids past the threshold, and (when `timed`) its shape in time.
struct LidEvent {
  size_t a = 0, b = 0;  // first and last frame at or above the threshold
  double cross = 0;     // when the signal rose past the threshold (interpolated)
  bool timed = false;
  double start = 0, end = 0, close_s = 0, reopen_s = 0;
  double time() const { return timed ? start : cross; }
};

// Runs of `signal` >= thr that rise past it after the first frame and fall back before
// the last: a closure seen both closing and reopening.
std::vector<LidEvent> Runs(const std::vector<double>& times, const std::vector<double>& signal,
                           double thr) {
  std::vector<LidEvent> out;
  const size_t n = signal.size();
  for (size_t i = 1; i < n; ++i) {
    if (!(signal[i - 1] < thr && signal[i] >= thr)) continue;
    size_t b = i;
    while (b + 1 < n && signal[b + 1] >= thr) ++b;
    if (b + 1 >= n) break;  // still closed at the end of the trace
    LidEvent e;
    e.a = i;
    e.b = b;
    e.cross = Cross(times[i - 1], signal[i - 1], times[i], signal[i], thr);
    out.push_back(e);
    i = b;
  }
  return out;
}

// The 10 % and 90 % crossings of a closure's rise and fall on `m` (the closure whose shape
// is timed), relative to the lowest closure in the 0.3 s before (after frame `lo`) and in
// the 0.6 s after (before frame `hi`): sampled frames, linear in between, so a closure
// sampled at 30 fps times like one at 144 fps. The 10-90 % times are divided by 0.8, and the
// start and end extended by an eighth of them: exact for a lid moving at constant speed.
void TimeEvent(const std::vector<double>& times, const std::vector<double>& m, size_t lo, size_t hi,
               LidEvent* e) {
  size_t peak = e->a;
  for (size_t k = e->a; k <= e->b; ++k)
    if (m[k] > m[peak]) peak = k;
  size_t j0 = e->a;
  while (j0 > lo && times[e->a] - times[j0 - 1] <= 0.3) --j0;
  size_t ib = j0;
  for (size_t k = j0; k <= e->a; ++k)
    if (m[k] < m[ib]) ib = k;
  const double amp = m[peak] - m[ib];
  if (!(amp > 1e-6)) return;
  const double up10 = m[ib] + 0.1 * amp, up90 = m[ib] + 0.9 * amp;
  size_t k10 = 0;
  for (size_t k = peak; k > ib; --k)
    if (m[k - 1] < up10 && m[k] >= up10) {
      k10 = k;
      break;
    }
  if (k10 == 0) return;
  size_t k90 = k10;
  while (k90 < peak && m[k90] < up90) ++k90;
  const double t10 = Cross(times[k10 - 1], m[k10 - 1], times[k10], m[k10], up10);
  // m[k90 - 1] < up90: it is below up10 when k90 == k10, else below up90 by the search.
  const double t90 = Cross(times[k90 - 1], m[k90 - 1], times[k90], m[k90], up90);

  size_t j1 = e->b;
  while (j1 < hi && times[j1 + 1] - times[e->b] <= 0.6) ++j1;
  size_t ia = e->b;
  for (size_t k = e->b; k <= j1; ++k)
    if (m[k] < m[ia]) ia = k;
  const double amp2 = m[peak] - m[ia];
  if (!(amp2 > 1e-6)) return;
  const double down90 = m[ia] + 0.9 * amp2, down10 = m[ia] + 0.1 * amp2;
  // The last frame at or above 90 % (m[peak] is), then the first under 10 % after it
  // (m[ia] is): both crossings lie between the peak and the lowest closure after it.
  size_t kd = ia;
  while (kd > peak && m[kd] < down90) --kd;
  size_t kd10 = kd + 1;
  while (kd10 < ia && m[kd10] >= down10) ++kd10;
  const double td90 = Cross(times[kd], m[kd], times[kd + 1], m[kd + 1], down90);
  const double td10 = Cross(times[kd10 - 1], m[kd10 - 1], times[kd10], m[kd10], down10);
  e->close_s = (t90 - t10) / 0.8;
  e->reopen_s = (td10 - td90) / 0.8;
  e->start = t10 - 0.125 * (t90 - t10);
  e->end = td10 + 0.125 * (td10 - td90);
  e->timed = true;
}

void TimeEvents(const std::vector<double>& times, const std::vector<double>& shape,
                std::vector<LidEvent>* events) {
  for (size_t k = 0; k < events->size(); ++k) {
    const size_t lo = k > 0 ? (*events)[k - 1].b + 1 : 0;
    const size_t hi = k + 1 < events->size() ? (*events)[k + 1].a - 1 : shape.size() - 1;
    TimeEvent(times, shape, lo, hi, &(*events)[k]);
  }
}

std::vector<double> Times(const CharacterTrace& t) {
  std::vector<double> times(t.frames.size());
  for (size_t i = 0; i < t.frames.size(); ++i) times[i] = t.frames[i].time;
  return times;
}

// Blinks: both eyes (side -1: min(left, right) past the threshold, timed on their mean),
// or one eye's closures (side 0, 1: winks included).
bool Blinks(const CharacterTrace& t, const MeasureSpec& s, std::vector<LidEvent>* out,
            std::string* error) {
  const double thr = Threshold(s, kBlinkClosure);
  std::vector<double> signal, shape;
  if (s.side < 0) {
    std::vector<double> l, r;
    if (!EyeClosures(t, &l, &r, error)) return false;
    signal.resize(l.size());
    shape.resize(l.size());
    for (size_t i = 0; i < l.size(); ++i) {
      signal[i] = std::min(l[i], r[i]);
      shape[i] = 0.5 * (l[i] + r[i]);
    }
  } else {
    if (!EyeClosure(t, s.side, &signal, error)) return false;
    shape = signal;
  }
  const std::vector<double> times = Times(t);
  *out = Runs(times, signal, thr);
  TimeEvents(times, shape, out);
  return true;
}

enum class BlinkValue { kClose, kReopen, kDuration };

bool BlinkEvents(const CharacterTrace& t, const MeasureSpec& s, BlinkValue which,
                 std::vector<Event>* out, std::string* error) {
  std::vector<LidEvent> blinks;
  if (!Blinks(t, s, &blinks, error)) return false;
  out->clear();
  for (const LidEvent& b : blinks) {
    if (!b.timed) continue;
    const double v = which == BlinkValue::kClose    ? b.close_s
                     : which == BlinkValue::kReopen ? b.reopen_s
                                                    : b.end - b.start;
    out->push_back({b.start, 1000.0 * v});
  }
  return true;
}

double SpanSeconds(const CharacterTrace& t, const Span& w) {
  return t.frames[w.last].time - t.frames[w.first].time;
}

bool NeedDuration(const CharacterTrace& t, const Span& w, const char* what, std::string* error) {
  if (SpanSeconds(t, w) > 0) return true;
  return Fail(error, std::string(what) + " needs a window longer than one frame");
}

bool InSpan(const CharacterTrace& t, const Span& w, double time) {
  return time >= t.frames[w.first].time && time <= t.frames[w.last].time;
}

}  // namespace

bool EyeClosures(const CharacterTrace& t, std::vector<double>* left, std::vector<double>* right,
                 std::string* error) {
  return EyeClosure(t, 0, left, error) && EyeClosure(t, 1, right, error);
}

bool LidSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  if (s.side >= 0) return EyeClosure(t, s.side, &out->values, error);
  std::vector<double> l, r;
  if (!EyeClosures(t, &l, &r, error)) return false;
  out->values.resize(l.size());
  for (size_t i = 0; i < l.size(); ++i) out->values[i] = 0.5 * (l[i] + r[i]);
  return true;
}

bool BlinkCloseEvents(const CharacterTrace& t, const MeasureSpec& s, std::vector<Event>* out,
                      std::string* error) {
  return BlinkEvents(t, s, BlinkValue::kClose, out, error);
}
bool BlinkReopenEvents(const CharacterTrace& t, const MeasureSpec& s, std::vector<Event>* out,
                       std::string* error) {
  return BlinkEvents(t, s, BlinkValue::kReopen, out, error);
}
bool BlinkDurationEvents(const CharacterTrace& t, const MeasureSpec& s, std::vector<Event>* out,
                         std::string* error) {
  return BlinkEvents(t, s, BlinkValue::kDuration, out, error);
}

bool BlinkRate(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
               std::string* error) {
  if (!NeedDuration(t, w, "blinks_per_minute", error)) return false;
  std::vector<LidEvent> blinks;
  if (!Blinks(t, s, &blinks, error)) return false;
  int count = 0;
  for (const LidEvent& b : blinks) count += InSpan(t, w, b.time());
  *out = 60.0 * count / SpanSeconds(t, w);
  return true;
}

bool WinkCount(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
               std::string* error) {
  std::vector<double> lid[2];
  if (!EyeClosures(t, &lid[0], &lid[1], error)) return false;
  std::vector<double> either(lid[0].size());
  for (size_t i = 0; i < either.size(); ++i) either[i] = std::max(lid[0][i], lid[1][i]);
  const std::vector<LidEvent> runs = Runs(Times(t), either, Threshold(s, kBlinkClosure));
  int count = 0;
  for (const LidEvent& r : runs) {
    double peak[2] = {0, 0};
    for (size_t k = r.a; k <= r.b; ++k)
      for (int e = 0; e < 2; ++e) peak[e] = std::max(peak[e], lid[e][k]);
    const int eye = peak[0] >= peak[1] ? 0 : 1;
    if (peak[1 - eye] >= kWinkOtherOpen) continue;
    if (s.side >= 0 && eye != s.side) continue;
    count += InSpan(t, w, r.cross);
  }
  *out = count;
  return true;
}

bool Perclos(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
             std::string* error) {
  if (!NeedDuration(t, w, "perclos", error)) return false;
  Series lid;
  if (!LidSeries(t, s, &lid, error)) return false;
  const double thr = Threshold(s, kPerclosClosure);
  double closed = 0, total = 0;
  // Frame i stands for the time since frame i - 1.
  for (size_t i = w.first + 1; i <= w.last; ++i) {
    const double dt = t.frames[i].time - t.frames[i - 1].time;
    if (!(dt > 0)) continue;
    total += dt;
    if (lid.values[i] >= thr) closed += dt;
  }
  *out = closed / total;
  return true;
}

// ---- The gaze ----------------------------------------------------------------------------

bool ComputeGaze(const CharacterTrace& t, GazeTrace* g, std::string* error) {
  const RigInfo& rig = t.rig;
  const int32_t head = rig.FindRole("head"), neck = rig.FindRole("neck");
  const int32_t eye[2] = {rig.FindRole("leftEye"), rig.FindRole("rightEye")};
  *g = GazeTrace{};
  g->has_head = head >= 0;
  g->has_eyes = g->has_head && eye[0] >= 0 && eye[1] >= 0;
  if (!g->has_head) return true;
  // The neck's parent: the frame enl_gaze_state measures in (the root when it is a root).
  const int32_t chain = neck >= 0 ? neck : head;
  const int32_t parent = rig.bones[static_cast<size_t>(chain)].parent;
  const PoseFk fk(rig, {head, parent, g->has_eyes ? eye[0] : -1, g->has_eyes ? eye[1] : -1});
  const size_t n = t.frames.size();
  g->head_yaw.resize(n);
  g->head_pitch.resize(n);
  g->head_dir.resize(n);
  if (g->has_eyes) {
    g->gaze_yaw.resize(n);
    g->gaze_pitch.resize(n);
    g->target_error.resize(n);
    g->target_yaw.resize(n);
    g->target_pitch.resize(n);
    g->gaze_origin.resize(n);
    g->gaze_dir.resize(n);
    for (int e = 0; e < 2; ++e) {
      g->eye_in_head[e].resize(n);
      g->eye_yaw[e].resize(n);
      g->eye_pitch[e].resize(n);
    }
  }
  std::vector<glm::dmat4> world;
  for (size_t i = 0; i < n; ++i) {
    const Frame& f = t.frames[i];
    std::string why;
    if (!fk.Solve(f, &world, &why)) return Fail(error, std::string("frame ") + std::to_string(i) + ": " + why);
    const Axes ref = parent >= 0 ? fk.BoneAxes(world, parent) : fk.RootAxes(f);
    const Axes h = fk.BoneAxes(world, head);
    YawPitchDeg(ref, h.forward, &g->head_yaw[i], &g->head_pitch[i]);
    g->head_dir[i] = glm::dvec3(glm::dot(h.forward, ref.left), glm::dot(h.forward, ref.up),
                                glm::dot(h.forward, ref.forward));
    if (!g->has_eyes) continue;
    glm::dvec3 sum(0.0);
    for (int e = 0; e < 2; ++e) {
      const glm::dvec3 d = fk.BoneAxes(world, eye[e]).forward;
      sum += d;
      g->eye_in_head[e][i] = glm::dvec3(glm::dot(d, h.left), glm::dot(d, h.up), glm::dot(d, h.forward));
      YawPitchDeg(h, d, &g->eye_yaw[e][i], &g->eye_pitch[e][i]);
    }
    const glm::dvec3 gaze = glm::length(sum) > 0 ? glm::normalize(sum) : h.forward;
    YawPitchDeg(ref, gaze, &g->gaze_yaw[i], &g->gaze_pitch[i]);
    const glm::dvec3 origin = 0.5 * (PoseFk::Position(world, eye[0]) + PoseFk::Position(world, eye[1]));
    g->gaze_origin[i] = origin;
    g->gaze_dir[i] = gaze;
    g->target_error[i] = g->target_yaw[i] = g->target_pitch[i] = NAN;
    if (f.inputs.has_target) {
      const glm::dvec3 target(f.inputs.target[0], f.inputs.target[1], f.inputs.target[2]);
      g->target_error[i] = AngleDeg(gaze, target - origin);
      YawPitchDeg(ref, target - origin, &g->target_yaw[i], &g->target_pitch[i]);
    }
  }
  return true;
}

bool NeedHead(const GazeTrace& g, std::string* error) {
  return g.has_head || Fail(error, "the rig binds no head bone: the head's angles cannot be measured");
}

bool NeedEyes(const GazeTrace& g, std::string* error) {
  return g.has_eyes ||
         Fail(error, g.has_head ? "the rig has no eye bones (leftEye and rightEye): the eyes' "
                                  "direction cannot be measured from the pose"
                                : "the rig binds no head bone: the eyes cannot be measured in it");
}

std::vector<glm::dvec3> EyeInHead(const GazeTrace& g, int side) {
  if (side >= 0) return g.eye_in_head[side];
  std::vector<glm::dvec3> out(g.eye_in_head[0].size());
  for (size_t i = 0; i < out.size(); ++i) {
    const glm::dvec3 sum = g.eye_in_head[0][i] + g.eye_in_head[1][i];
    out[i] = glm::length(sum) > 0 ? glm::normalize(sum) : g.eye_in_head[0][i];
  }
  return out;
}

std::vector<Saccade> DetectSaccades(const CharacterTrace& t, const std::vector<glm::dvec3>& dirs,
                                    double threshold_deg_s) {
  // A run of frames faster than a fifth of the threshold that holds at least one frame
  // faster than the threshold: the hysteresis keeps a saccade's slow first and last frames
  // (at 30 fps a small one's tail can fall in a frame of its own), while fixations, the
  // eyes' counter-rotation against the head's idle noise and vergence stay below it.
  const double low = 0.2 * threshold_deg_s;
  std::vector<Saccade> out;
  bool in = false, fast = false;
  Saccade s;
  size_t previous = 0;  // the last frame with a time after the one before it
  for (size_t i = 1; i < dirs.size(); ++i) {
    const double dt = t.frames[i].time - t.frames[previous].time;
    if (!(dt > 0)) continue;  // a re-evaluation (dt 0) neither moves nor breaks a run
    const double speed = AngleDeg(dirs[previous], dirs[i]) / dt;
    if (speed > low) {
      if (!in) {
        s = Saccade{};
        s.start = previous;
        in = true;
        fast = false;
      }
      s.end = i;
      s.peak_speed_deg_s = std::max(s.peak_speed_deg_s, speed);
      fast = fast || speed > threshold_deg_s;
    } else if (in) {
      if (fast) {
        s.amplitude_deg = AngleDeg(dirs[s.start], dirs[s.end]);
        out.push_back(s);
      }
      in = false;
    }
    previous = i;
  }
  // A saccade still in flight at the end of the trace is left out (its end is unknown).
  return out;
}

namespace {

enum class Angle { kHeadYaw, kHeadPitch, kGazeYaw, kGazePitch, kEyeYaw, kEyePitch, kTargetError };

bool AngleSeries(const CharacterTrace& t, const MeasureSpec& s, Angle which, Series* out,
                 std::string* error) {
  GazeTrace g;
  if (!ComputeGaze(t, &g, error) || !NeedHead(g, error)) return false;
  switch (which) {
    case Angle::kHeadYaw: out->values = g.head_yaw; return true;
    case Angle::kHeadPitch: out->values = g.head_pitch; return true;
    default: break;
  }
  if (!NeedEyes(g, error)) return false;
  switch (which) {
    case Angle::kGazeYaw: out->values = g.gaze_yaw; return true;
    case Angle::kGazePitch: out->values = g.gaze_pitch; return true;
    case Angle::kEyeYaw:
    case Angle::kEyePitch: {
      const std::vector<double>* v = which == Angle::kEyeYaw ? g.eye_yaw : g.eye_pitch;
      if (s.side >= 0) {
        out->values = v[s.side];
      } else {
        out->values.resize(v[0].size());
        for (size_t i = 0; i < v[0].size(); ++i) out->values[i] = 0.5 * (v[0][i] + v[1][i]);
      }
      return true;
    }
    case Angle::kTargetError: {
      out->values = g.target_error;
      out->present.resize(t.frames.size());
      for (size_t i = 0; i < t.frames.size(); ++i) out->present[i] = t.frames[i].inputs.has_target;
      return true;
    }
    default: return false;
  }
}

bool Saccades(const CharacterTrace& t, const MeasureSpec& s, std::vector<Saccade>* out,
              std::string* error) {
  GazeTrace g;
  if (!ComputeGaze(t, &g, error) || !NeedEyes(g, error)) return false;
  *out = DetectSaccades(t, EyeInHead(g, s.side), Threshold(s, kSaccadeSpeedDegS));
  return true;
}

}  // namespace

bool HeadYawSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  return AngleSeries(t, s, Angle::kHeadYaw, out, error);
}
bool HeadPitchSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  return AngleSeries(t, s, Angle::kHeadPitch, out, error);
}
bool GazeYawSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  return AngleSeries(t, s, Angle::kGazeYaw, out, error);
}
bool GazePitchSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  return AngleSeries(t, s, Angle::kGazePitch, out, error);
}
bool EyeYawSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  return AngleSeries(t, s, Angle::kEyeYaw, out, error);
}
bool EyePitchSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  return AngleSeries(t, s, Angle::kEyePitch, out, error);
}
bool TargetErrorSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out,
                       std::string* error) {
  return AngleSeries(t, s, Angle::kTargetError, out, error);
}

bool SaccadeAmplitudeEvents(const CharacterTrace& t, const MeasureSpec& s, std::vector<Event>* out,
                            std::string* error) {
  std::vector<Saccade> saccades;
  if (!Saccades(t, s, &saccades, error)) return false;
  out->clear();
  for (const Saccade& c : saccades) out->push_back({t.frames[c.start].time, c.amplitude_deg});
  return true;
}

bool SaccadePeakSpeedEvents(const CharacterTrace& t, const MeasureSpec& s, std::vector<Event>* out,
                            std::string* error) {
  std::vector<Saccade> saccades;
  if (!Saccades(t, s, &saccades, error)) return false;
  out->clear();
  for (const Saccade& c : saccades) out->push_back({t.frames[c.start].time, c.peak_speed_deg_s});
  return true;
}

bool SaccadeRate(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
                 std::string* error) {
  if (!NeedDuration(t, w, "saccades_per_second", error)) return false;
  std::vector<Saccade> saccades;
  if (!Saccades(t, s, &saccades, error)) return false;
  int count = 0;
  for (const Saccade& c : saccades) count += InSpan(t, w, t.frames[c.start].time);
  *out = count / SpanSeconds(t, w);
  return true;
}

bool GazeOnTarget(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
                  std::string* error) {
  GazeTrace g;
  if (!ComputeGaze(t, &g, error) || !NeedEyes(g, error)) return false;
  const double thr = Threshold(s, kOnTargetDeg);
  double on = 0, total = 0;
  for (size_t i = w.first + 1; i <= w.last; ++i) {
    const double dt = t.frames[i].time - t.frames[i - 1].time;
    if (!(dt > 0) || !t.frames[i].inputs.has_target) continue;
    total += dt;
    if (g.target_error[i] <= thr) on += dt;
  }
  if (!(total > 0)) return Fail(error, "gaze_on_target: no target was set in the window");
  *out = on / total;
  return true;
}

}  // namespace enliven::scenario::internal
