// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/look_at_batch.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "look_at_batch_pass.h"
#include "simd_dispatch.h"

namespace enliven::runtime {

#if defined(ENLIVEN_GAZE_AVX2)
// look_at_batch_avx2.cpp
void SolveLookAtBatchAvx2(const look_at_pass::Constants& c, const LookAtBatch& b);
#endif

namespace {

bool Finite(float x) { return std::isfinite(x); }

// The settings checked and turned into the pass's constants; false if one is invalid.
bool MakeConstants(const LookAtBatchSettings& s, look_at_pass::Constants* c) {
  const animation::GazeParams& g = s.gaze;
  const bool eyes_ok = Finite(g.eye_yaw_limit) && g.eye_yaw_limit > 0.0f &&
                       Finite(g.eye_pitch_up_limit) && g.eye_pitch_up_limit > 0.0f &&
                       Finite(g.eye_pitch_down_limit) && g.eye_pitch_down_limit > 0.0f;
  const bool split_ok = Finite(g.eyes_only_amplitude) && g.eyes_only_amplitude >= 0.0f &&
                        Finite(g.eye_settle_offset) && g.eye_settle_offset >= 0.0f &&
                        g.eye_settle_offset <= g.eyes_only_amplitude;
  if (!s.axes.Validate() || !s.limits.Validate() || !eyes_ok || !split_ok ||
      !Finite(s.min_distance) || !(s.min_distance > 0.0f))
    return false;
  const glm::vec3 side = s.axes.Side();
  for (int k = 0; k < 3; ++k) {
    c->forward[k] = s.axes.forward[k];
    c->up[k] = s.axes.up[k];
    c->side[k] = side[k];
  }
  c->yaw_min = s.limits.yaw_min;
  c->yaw_max = s.limits.yaw_max;
  c->pitch_up = s.limits.pitch_up;
  c->pitch_down = s.limits.pitch_down;
  c->eye_yaw = g.eye_yaw_limit;
  c->eye_up = g.eye_pitch_up_limit;
  c->eye_down = g.eye_pitch_down_limit;
  c->eyes_only = g.eyes_only_amplitude;
  c->settle = g.eye_settle_offset;
  c->min_distance = s.min_distance;
  return true;
}

bool ColumnsOk(const LookAtBatch& b) {
  if (b.count == 0) return true;
  for (const float* p : b.parent_rotation)
    if (p == nullptr) return false;
  for (int k = 0; k < 3; ++k)
    if (b.head_position[k] == nullptr || b.target[k] == nullptr) return false;
  for (const float* p : b.head_rotation)
    if (p == nullptr) return false;
  return b.head_yaw != nullptr && b.head_pitch != nullptr && b.eye_yaw != nullptr &&
         b.eye_pitch != nullptr && b.flags != nullptr;
}

}  // namespace

bool SolveLookAtBatchOn(int width, const LookAtBatchSettings& settings, const LookAtBatch& batch) {
  look_at_pass::Constants c{};
  if (!ColumnsOk(batch) || !MakeConstants(settings, &c)) return false;
  switch (width) {
    case 1:
      look_at_pass::Batch<simd::F1>(c, batch);
      return true;
#if defined(__SSE2__)
    case 4:
      look_at_pass::Batch<simd::F4>(c, batch);
      return true;
#endif
#if defined(ENLIVEN_GAZE_AVX2)
    case 8:
      if (!UseAvx2Lanes()) return false;
      SolveLookAtBatchAvx2(c, batch);
      return true;
#endif
    default:
      return false;
  }
}

bool SolveLookAtBatch(const LookAtBatchSettings& settings, const LookAtBatch& batch) {
#if defined(__SSE2__)
  const int widest = UseAvx2Lanes() ? 8 : 4;
#else
  const int widest = 1;
#endif
  return SolveLookAtBatchOn(widest, settings, batch);
}

}  // namespace enliven::runtime
