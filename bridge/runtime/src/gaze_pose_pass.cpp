// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "gaze_pose_pass.h"

#include "simd_dispatch.h"

namespace enliven::runtime {

#if defined(ENLIVEN_GAZE_AVX2)
// gaze_pose_pass_avx2.cpp
void RunGazePosePassAvx2(GazePoseBlock& b, GazeEyeBlock& e, const GazePoseConstants& c);
#endif

void RunGazePosePass(GazePoseBlock& b, GazeEyeBlock& e, const GazePoseConstants& c) {
#if defined(ENLIVEN_GAZE_AVX2)
  if (UseAvx2Lanes()) {
    RunGazePosePassAvx2(b, e, c);
    return;
  }
#endif
#if defined(__SSE2__)
  gaze_pass::Block<simd::F4>(b, e, c);
#else
  gaze_pass::Block<simd::F1>(b, e, c);
#endif
}

bool RunGazePosePassOn(int width, GazePoseBlock& b, GazeEyeBlock& e, const GazePoseConstants& c) {
  switch (width) {
    case 1:
      gaze_pass::Block<simd::F1>(b, e, c);
      return true;
#if defined(__SSE2__)
    case 4:
      gaze_pass::Block<simd::F4>(b, e, c);
      return true;
#endif
#if defined(ENLIVEN_GAZE_AVX2)
    case 8:
      if (!UseAvx2Lanes()) return false;
      RunGazePosePassAvx2(b, e, c);
      return true;
#endif
    default:
      return false;
  }
}

}  // namespace enliven::runtime
