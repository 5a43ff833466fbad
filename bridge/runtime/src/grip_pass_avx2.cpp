// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The grip pass on 8 lanes, built with -mavx2 (CMakeLists.txt) and called only when the
// CPU has AVX2 (grip_pass.cpp), as gaze_pose_pass_avx2.cpp.
#include "grip_pass.h"

namespace enliven::runtime {

void RunGripBlockAvx2(GripBlock& b, const animation::grip_layout::Shape& c, const uint8_t* due) {
  grip_pass::Block<simd::F8>(b, c, due);
}

}  // namespace enliven::runtime
