// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The gaze pose pass on 8 lanes, built with -mavx2 (CMakeLists.txt) and called only when
// the CPU has AVX2 (gaze_pose_pass.cpp). Only the 8-lane instantiation lives here, so no
// AVX code leaks into the functions the rest of the program shares.
#include "gaze_pose_pass.h"

namespace enliven::runtime {

void RunGazePosePassAvx2(GazePoseBlock& b, GazeEyeBlock& e, const GazePoseConstants& c) {
  gaze_pass::Block<simd::F8>(b, e, c);
}

}  // namespace enliven::runtime
