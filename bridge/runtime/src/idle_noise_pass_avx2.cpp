// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The idle noise pass on 8 lanes, built with -mavx2 (CMakeLists.txt) and called only when
// the CPU has AVX2 (idle_noise_pass.cpp), as gaze_pose_pass_avx2.cpp.
#include "idle_noise_pass.h"

namespace enliven::runtime {

void RunNoiseBlockAvx2(const IdleNoiseBlock& b, IdleNoiseRows& rows,
                       const animation::idle_noise_layout::Shape& c, const NoiseFrame& f,
                       bool any_due) {
  noise_pass::FrameBlock<simd::F8>(b, rows, c, f, any_due);
}

}  // namespace enliven::runtime
