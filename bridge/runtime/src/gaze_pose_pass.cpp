// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "gaze_pose_pass.h"

#include <cstdlib>
#include <cstring>

namespace enliven::runtime {

#if defined(ENLIVEN_GAZE_AVX2)
void RunGazePosePassAvx2(GazePoseBlock& b, const GazePoseConstants& c);  // gaze_pose_pass_avx2.cpp

namespace {
// Asked once: a CPU does not change under a running program. ENLIVEN_SIMD=sse2 in the
// environment keeps the 4-lane path on an AVX2 machine (to measure it, or to compare).
bool UseAvx2() {
  const char* forced = std::getenv("ENLIVEN_SIMD");
  if (forced != nullptr && std::strcmp(forced, "sse2") == 0) return false;
  return __builtin_cpu_supports("avx2") != 0;
}
const bool kHasAvx2 = UseAvx2();
}  // namespace
#endif

void RunGazePosePass(GazePoseBlock& b, const GazePoseConstants& c) {
#if defined(ENLIVEN_GAZE_AVX2)
  if (kHasAvx2) {
    RunGazePosePassAvx2(b, c);
    return;
  }
#endif
#if defined(__SSE2__)
  gaze_pass::Block<simd::F4>(b, c);
#else
  gaze_pass::Block<simd::F1>(b, c);
#endif
}

bool RunGazePosePassOn(int width, GazePoseBlock& b, const GazePoseConstants& c) {
  switch (width) {
    case 1:
      gaze_pass::Block<simd::F1>(b, c);
      return true;
#if defined(__SSE2__)
    case 4:
      gaze_pass::Block<simd::F4>(b, c);
      return true;
#endif
#if defined(ENLIVEN_GAZE_AVX2)
    case 8:
      if (!kHasAvx2) return false;
      RunGazePosePassAvx2(b, c);
      return true;
#endif
    default:
      return false;
  }
}

}  // namespace enliven::runtime
