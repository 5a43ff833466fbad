// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Blink measurement from a pose trace: eyelid weights sampled each frame, as a viewer of
// the character would see them. Nothing here reads controller state, so the same code
// measures Enliven's output in the tests and in the demo, and any other blink source too.

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <vector>

namespace enliven::animation::metrics {

struct EyeTrace {
  std::vector<double> time;  ///< Character time at each frame (s).
  std::vector<float> left, right;
};

/// One blink of one eye as seen in the trace.
struct EyeBlink {
  double onset = 0.0;   ///< Time the lid passed kOn closure (interpolated).
  double end = 0.0;     ///< Time it fell back under kOn (interpolated).
  double peak_time = 0.0;
  double last_peak_time = 0.0;  ///< Last frame within 2 % of the peak.
  float peak = 0.0f;
  double close() const { return peak_time - onset; }
  double reopen() const { return end - last_peak_time; }
};

inline constexpr float kOn = 0.02f;

inline std::vector<EyeBlink> DetectBlinks(const std::vector<double>& t,
                                          const std::vector<float>& w) {
  std::vector<EyeBlink> out;
  bool in = false;
  EyeBlink b;
  for (size_t i = 1; i < w.size(); ++i) {
    const auto cross = [&] {
      const double a = w[i - 1], c = w[i];
      return t[i - 1] + (t[i] - t[i - 1]) * (kOn - a) / (c - a);
    };
    if (!in && w[i - 1] < kOn && w[i] >= kOn) {
      in = true;
      b = EyeBlink{};
      b.onset = cross();
    }
    if (in) {
      if (w[i] > b.peak) {
        b.peak = w[i];
        b.peak_time = t[i];
      }
      if (w[i] >= 0.98f * b.peak) b.last_peak_time = t[i];
      if (w[i - 1] >= kOn && w[i] < kOn) {
        b.end = cross();
        out.push_back(b);
        in = false;
      }
    }
  }
  return out;
}

struct Stats {
  double mean = 0, sd = 0, skew = 0, median = 0;
  size_t n = 0;
  double cv() const { return sd / mean; }
};

inline Stats Describe(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.size() < 3) return s;
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double m2 = 0, m3 = 0;
  for (double x : v) {
    m2 += (x - s.mean) * (x - s.mean);
    m3 += (x - s.mean) * (x - s.mean) * (x - s.mean);
  }
  m2 /= static_cast<double>(v.size());
  m3 /= static_cast<double>(v.size());
  s.sd = std::sqrt(m2);
  s.skew = m3 / std::pow(m2, 1.5);
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  return s;
}

inline std::vector<double> Intervals(const std::vector<EyeBlink>& blinks) {
  std::vector<double> iv;
  for (size_t i = 1; i < blinks.size(); ++i) iv.push_back(blinks[i].onset - blinks[i - 1].onset);
  return iv;
}

/// |onset left - onset right| for blinks seen in both eyes at about the same time.
inline std::vector<double> EyeOffsets(const std::vector<EyeBlink>& l,
                                      const std::vector<EyeBlink>& r) {
  std::vector<double> out;
  size_t j = 0;
  for (const EyeBlink& b : l) {
    while (j < r.size() && r[j].onset < b.onset - 0.05) ++j;
    if (j < r.size() && std::fabs(r[j].onset - b.onset) < 0.05)
      out.push_back(std::fabs(r[j].onset - b.onset));
  }
  return out;
}

}  // namespace enliven::animation::metrics
