// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "enliven/animation/transform.h"

namespace enliven::animation {

/// A character's pose sampled over time, for baking into a file. Offline: it allocates
/// as it grows and is never part of the per-frame update.
struct Recording {
  uint32_t morph_count = 0;           ///< Weights per frame (the rig's morph count).
  std::vector<int32_t> bones;         ///< Rig bone indices whose transforms are recorded.
  std::vector<float> times;           ///< Seconds, strictly increasing, one per frame.
  std::vector<float> weights;         ///< frames x morph_count, frame-major.
  std::vector<Transform> transforms;  ///< frames x bones.size(), frame-major; full local TRS.

  size_t frame_count() const { return times.size(); }
};

}  // namespace enliven::animation
