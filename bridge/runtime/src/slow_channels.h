// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The body's slow channels: grip and idle noise move at well under 1 Hz (grip 0.05-0.4 Hz,
// noise 0.3 Hz and its octave at 0.6), so computing them 60 times a second is work that
// does not show. They run every kSlowPeriod instead, staggered across characters, and:
// - the idle noise is computed one period ahead and blended linearly towards it every
//   frame, so the head and trunk move as smoothly as before (the error of the blend on a
//   0.6 Hz signal sampled at 15 Hz is about 1 % of its amplitude);
// - the grip holds between runs, and its fingers are only written when it ran; while a
//   grip drive is on its way (a clench, a release, a hold) it runs every frame, so fast
//   hand motion is never stepped.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "enliven/animation/grip.h"
#include "enliven/runtime/grip_columns.h"

namespace enliven::runtime {

/// Default time between two runs of a slow channel: 15 Hz.
inline constexpr float kSlowPeriod = 1.0f / 15.0f;
/// A grip whose smoothed drive is farther than this from its target moves visibly in a
/// period (its response is 0.12 s): it runs every frame until it is this close.
inline constexpr float kGripMovingGap = 0.02f;

/// The grip's smoothed drives (lane `lane` of `b`) are on their way to the game's (or it
/// never ran).
inline bool GripMoving(const animation::GripDrives& d, const GripBlock& b, int lane) {
  if (!b.primed[lane]) return true;
  auto far = [](float target, float now) {
    // A non-finite drive is read as its default by the job; it does not hold it back here.
    return std::isfinite(target) && std::fabs(std::clamp(target, 0.0f, 1.0f) - now) > kGripMovingGap;
  };
  for (int h = 0; h < animation::kGripHandCount; ++h)
    if (far(d.tension[h], b.tension[h][lane]) || far(d.hold[h], b.hold[h][lane]) ||
        far(d.hold_tension[h], b.hold_tension[h][lane]))
      return true;
  return false;
}

/// Calls fn(begin, end) for each run of neighbours in [first, first + count) that are
/// `due` (indexed from first).
template <typename Fn>
void ForEachDueRun(uint32_t first, uint32_t count, const uint8_t* due, Fn fn) {
  uint32_t i = first;
  const uint32_t end = first + count;
  while (i < end) {
    if (!due[i - first]) {
      ++i;
      continue;
    }
    uint32_t j = i + 1;
    while (j < end && due[j - first]) ++j;
    fn(i, j);
    i = j;
  }
}

}  // namespace enliven::runtime
