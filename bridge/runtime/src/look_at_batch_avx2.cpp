// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The batched look-at on 8 lanes, built with -mavx2 (CMakeLists.txt) and called only when
// the CPU has AVX2 (simd_dispatch.h), like gaze_pose_pass_avx2.cpp.
#include "look_at_batch_pass.h"

namespace enliven::runtime {

void SolveLookAtBatchAvx2(const look_at_pass::Constants& c, const LookAtBatch& b) {
  look_at_pass::Batch<simd::F8>(c, b);
}

}  // namespace enliven::runtime
