// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The body as the pose shows it: the chest's breathing (its rate and I:E ratio) and the
// hands' grip.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "measures_internal.h"
#include "pose_fk.h"

namespace enliven::scenario::internal {
namespace {

// The frame's pose of rig bone `bone` (its driven slot first, else a search), or null.
const enl_bone_pose* PoseOf(const Frame& f, const RigBone& rb, int32_t bone) {
  const int32_t slot = rb.driven_index;
  if (slot >= 0 && static_cast<size_t>(slot) < f.bones.size() &&
      f.bones[static_cast<size_t>(slot)].bone_index == static_cast<uint32_t>(bone))
    return &f.bones[static_cast<size_t>(slot)];
  for (const enl_bone_pose& p : f.bones)
    if (p.bone_index == static_cast<uint32_t>(bone)) return &p;
  return nullptr;
}

int32_t DrivenRole(const RigInfo& rig, const char* role) {
  const int32_t b = rig.FindRole(role);
  return b >= 0 && rig.bones[static_cast<size_t>(b)].driven_index >= 0 ? b : -1;
}

// ---- Breaths ---------------------------------------------------------------------------

// The breathing's shape is smoothed over +-0.1 s: well inside the shortest phase that
// matters (an inhalation at 40 breaths/min, TI/TT 0.37: 0.55 s), and long enough to average
// out frame-to-frame jitter.
constexpr double kSmoothHalfWidthS = 0.1;
// Peaks and troughs count when the signal has moved back by this share of its 5-95 %
// range: the idle noise on the chest is a few percent of a breath; a shallow breath is half
// an ordinary one (depth CV 0.15, HUMAN_DATA 4).
constexpr double kHysteresisShare = 0.25;

struct Breaths {
  std::vector<double> troughs, peaks;  // times, interleaved in time
};

// Where the parabola through three samples peaks (or bottoms), clamped to them.
double Vertex(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double a0 = x0 - x1, a2 = x2 - x1;  // relative to the middle sample
  const double d0 = y0 - y1, d2 = y2 - y1;
  const double den = a0 * a2 * (a0 - a2);
  if (den == 0) return x1;
  const double a = (a2 * d0 - a0 * d2) / den;  // y = a x^2 + b x (+ y1), x from x1
  const double b = (a0 * a0 * d2 - a2 * a2 * d0) / den;
  if (a == 0) return x1;
  return std::clamp(x1 - b / (2 * a), x0, x2);
}

bool FindBreaths(const CharacterTrace& t, const MeasureSpec& s, const Span& w, Breaths* out,
                 std::string* error) {
  Series series;
  if (!BreathSeries(t, s, &series, error)) return false;
  const size_t n = w.last - w.first + 1;
  std::vector<double> time(n), raw(n), sm(n);
  for (size_t k = 0; k < n; ++k) {
    time[k] = t.frames[w.first + k].time;
    raw[k] = series.values[w.first + k];
  }
  // Centred moving average (two pointers over a prefix sum, for any frame times).
  std::vector<double> prefix(n + 1, 0.0);
  for (size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + raw[k];
  size_t lo = 0, hi = 0;
  for (size_t k = 0; k < n; ++k) {
    while (time[k] - time[lo] > kSmoothHalfWidthS) ++lo;
    while (hi + 1 < n && time[hi + 1] - time[k] <= kSmoothHalfWidthS) ++hi;
    sm[k] = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi + 1 - lo);
  }
  std::vector<double> sorted = sm;
  std::sort(sorted.begin(), sorted.end());
  const double range = sorted[static_cast<size_t>(0.95 * static_cast<double>(n - 1))] -
                       sorted[static_cast<size_t>(0.05 * static_cast<double>(n - 1))];
  if (!(range > 1e-12)) return Fail(error, "the breath signal does not move in the window");
  const double h = kHysteresisShare * range;
  // Alternating extremes: a peak once the signal has fallen h below the highest value since
  // the last trough, a trough once it has risen h above the lowest since the last peak.
  enum class Mode { kUnknown, kRising, kFalling } mode = Mode::kUnknown;
  size_t imax = 0, imin = 0;
  std::vector<std::pair<size_t, bool>> extremes;  // frame, is a peak
  for (size_t k = 0; k < n; ++k) {
    const double v = sm[k];
    if (mode != Mode::kFalling && v > sm[imax]) imax = k;
    if (mode != Mode::kRising && v < sm[imin]) imin = k;
    if (mode != Mode::kFalling && v <= sm[imax] - h) {
      extremes.push_back({imax, true});
      mode = Mode::kFalling;
      imin = k;
    } else if (mode != Mode::kRising && v >= sm[imin] + h) {
      extremes.push_back({imin, false});
      mode = Mode::kRising;
      imax = k;
    }
  }
  out->troughs.clear();
  out->peaks.clear();
  for (const auto& [ks, peak] : extremes) {
    // The smoothing found the extreme; the recorded signal places it. (A moving average
    // moves an asymmetric extreme towards its flatter side: by 0.03 s at 15/min and I:E
    // 1:2, which would read I:E 1.08 x too long.)
    size_t k = ks;
    for (size_t j = ks; j > 0 && time[ks] - time[j - 1] <= kSmoothHalfWidthS; --j)
      if (peak ? raw[j - 1] > raw[k] : raw[j - 1] < raw[k]) k = j - 1;
    for (size_t j = ks + 1; j < n && time[j] - time[ks] <= kSmoothHalfWidthS; ++j)
      if (peak ? raw[j] > raw[k] : raw[j] < raw[k]) k = j;
    if (k == 0 || k + 1 >= n) continue;  // at the window's edge: not known to be an extreme
    const double at = Vertex(time[k - 1], raw[k - 1], time[k], raw[k], time[k + 1], raw[k + 1]);
    (peak ? out->peaks : out->troughs).push_back(at);
  }
  if (out->troughs.size() < 2)
    return Fail(error, "fewer than two breaths (breath signal troughs) in the window");
  return true;
}

}  // namespace

bool BreathSeries(const CharacterTrace& t, const MeasureSpec&, Series* out, std::string* error) {
  const RigInfo& rig = t.rig;
  const size_t n = t.frames.size();
  out->values.assign(n, 0.0);
  // 1. The breastbone's swell (breathing alone moves it: bridge/runtime/src/body_pose.cpp).
  if (const int32_t bb = DrivenRole(rig, "breastbone"); bb >= 0) {
    const RigBone& rb = rig.bones[static_cast<size_t>(bb)];
    for (size_t i = 0; i < n; ++i) {
      const enl_bone_pose* p = PoseOf(t.frames[i], rb, bb);
      if (!p) continue;
      double sum = 0;
      for (int k = 0; k < 3; ++k) sum += rb.scale[k] != 0.0f ? p->scale[k] / rb.scale[k] : 1.0;
      out->values[i] = sum / 3.0 - 1.0;
    }
    return true;
  }
  // 2. The shoulders' lift (only breathing translates them; the idle noise turns them).
  const int32_t shoulders[2] = {DrivenRole(rig, "leftShoulder"), DrivenRole(rig, "rightShoulder")};
  if (shoulders[0] >= 0 || shoulders[1] >= 0) {
    for (size_t i = 0; i < n; ++i) {
      double sum = 0;
      int count = 0;
      for (int32_t b : shoulders) {
        if (b < 0) continue;
        const RigBone& rb = rig.bones[static_cast<size_t>(b)];
        const enl_bone_pose* p = PoseOf(t.frames[i], rb, b);
        if (!p) continue;
        sum += glm::length(glm::dvec3(p->translation[0] - rb.translation[0],
                                      p->translation[1] - rb.translation[1],
                                      p->translation[2] - rb.translation[2]));
        ++count;
      }
      out->values[i] = count ? sum / count : 0.0;
    }
    return true;
  }
  // 3. The chest's extension: its forward's pitch in its parent's facing.
  if (const int32_t chest = DrivenRole(rig, "chest"); chest >= 0) {
    const int32_t parent = rig.bones[static_cast<size_t>(chest)].parent;
    const PoseFk fk(rig, {chest, parent});
    std::vector<glm::dmat4> world;
    for (size_t i = 0; i < n; ++i) {
      std::string why;
      if (!fk.Solve(t.frames[i], &world, &why))
        return Fail(error, std::string("frame ") + std::to_string(i) + ": " + why);
      const Axes ref = parent >= 0 ? fk.BoneAxes(world, parent) : fk.RootAxes(t.frames[i]);
      double yaw = 0;
      YawPitchDeg(ref, fk.BoneAxes(world, chest).forward, &yaw, &out->values[i]);
    }
    return true;
  }
  return Fail(error, "the rig shows no breathing: it drives no breastbone, shoulder or chest bone");
}

bool BreathRate(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
                std::string* error) {
  Breaths b;
  if (!FindBreaths(t, s, w, &b, error)) return false;
  *out = 60.0 * static_cast<double>(b.troughs.size() - 1) / (b.troughs.back() - b.troughs.front());
  return true;
}

bool IeRatio(const CharacterTrace& t, const MeasureSpec& s, const Span& w, double* out,
             std::string* error) {
  Breaths b;
  if (!FindBreaths(t, s, w, &b, error)) return false;
  double inhale = 0, exhale = 0;
  size_t p = 0;
  for (size_t k = 0; k + 1 < b.troughs.size(); ++k) {
    while (p < b.peaks.size() && b.peaks[p] <= b.troughs[k]) ++p;
    if (p >= b.peaks.size() || b.peaks[p] >= b.troughs[k + 1]) continue;
    inhale += b.peaks[p] - b.troughs[k];
    exhale += b.troughs[k + 1] - b.peaks[p];
  }
  if (!(exhale > 0)) return Fail(error, "no complete breath (trough, peak, trough) in the window");
  *out = inhale / exhale;
  return true;
}

// ---- Grip ------------------------------------------------------------------------------

bool GripSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  static const char* const kFingers[] = {"Thumb", "Index", "Middle", "Ring", "Little"};
  static const char* const kThumbJoints[] = {"Metacarpal", "Proximal", "Distal"};
  static const char* const kFingerJoints[] = {"Proximal", "Intermediate", "Distal"};
  std::vector<int32_t> joints;
  for (int hand = 0; hand < 2; ++hand) {
    if (s.side >= 0 && hand != s.side) continue;
    for (int f = 0; f < 5; ++f)
      for (int j = 0; j < 3; ++j) {
        const std::string role = std::string(hand == 0 ? "left" : "right") + kFingers[f] +
                                 (f == 0 ? kThumbJoints[j] : kFingerJoints[j]);
        const int32_t b = DrivenRole(t.rig, role.c_str());
        if (b >= 0) joints.push_back(b);
      }
  }
  if (joints.empty())
    return Fail(error, std::string("the rig drives no finger joints on the ") +
                           (s.side == 0 ? "left hand" : s.side == 1 ? "right hand" : "hands"));
  out->values.assign(t.frames.size(), 0.0);
  for (size_t i = 0; i < t.frames.size(); ++i) {
    double sum = 0;
    for (int32_t b : joints) {
      const RigBone& rb = t.rig.bones[static_cast<size_t>(b)];
      const enl_bone_pose* p = PoseOf(t.frames[i], rb, b);
      if (!p) continue;  // counted at rest
      // The angle of rest^-1 * local: for unit quaternions its w is their dot product.
      const glm::dquat rest(rb.rotation[3], rb.rotation[0], rb.rotation[1], rb.rotation[2]);
      const glm::dquat local(p->rotation[3], p->rotation[0], p->rotation[1], p->rotation[2]);
      const double w = std::fabs(glm::dot(glm::normalize(rest), glm::normalize(local)));
      sum += 2.0 * std::acos(std::min(w, 1.0)) * kRadToDeg;
    }
    out->values[i] = sum / static_cast<double>(joints.size());
  }
  return true;
}

}  // namespace enliven::scenario::internal
