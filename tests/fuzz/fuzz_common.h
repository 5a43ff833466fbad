// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Shared by the libFuzzer targets: checks that abort (so libFuzzer reports them) when a
// pose read back through the C API breaks the header's promises.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "enliven/enliven.h"

namespace enliven::fuzz {

[[noreturn]] inline void Violation(const char* what, double value) {
  std::fprintf(stderr, "fuzz: contract violated: %s (%g)\n", what, value);
  std::abort();
}

/// Weights in [0, 1], finite (enl_character_get_morph_weights).
inline void CheckWeights(const float* w, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i)
    if (!(w[i] >= 0.0f && w[i] <= 1.0f)) Violation("morph weight outside [0, 1]", w[i]);
}

/// Finite transforms and unit rotations (enl_bone_pose.rotation is a unit quaternion).
inline void CheckBonePoses(const enl_bone_pose* p, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) {
    const float* q = p[i].rotation;
    const double len = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] +
                                 double(q[2]) * q[2] + double(q[3]) * q[3]);
    if (!(std::fabs(len - 1.0) < 1e-3)) Violation("bone rotation not unit", len);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[i].translation[k])) Violation("bone translation", p[i].translation[k]);
      if (!std::isfinite(p[i].scale[k])) Violation("bone scale", p[i].scale[k]);
    }
  }
}

/// Reads the character's whole pose in both spaces and checks it.
inline void ReadAndCheckPose(enl_context* ctx, enl_character c) {
  uint32_t n = 0;
  if (enl_character_get_morph_count(ctx, c, &n) == ENL_OK) {
    std::vector<float> w(n);
    if (enl_character_get_morph_weights(ctx, c, w.data(), n) == ENL_OK) CheckWeights(w.data(), n);
  }
  uint32_t b = 0;
  if (enl_character_get_bone_count(ctx, c, &b) == ENL_OK) {
    std::vector<enl_bone_pose> p(b);
    for (int32_t space : {ENL_BONE_SPACE_LOCAL, ENL_BONE_SPACE_OFFSET})
      if (enl_character_get_bone_poses(ctx, c, space, p.data(), b) == ENL_OK)
        CheckBonePoses(p.data(), b);
  }
}

}  // namespace enliven::fuzz
