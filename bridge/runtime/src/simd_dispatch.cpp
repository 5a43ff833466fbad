// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "simd_dispatch.h"

#include <cstdlib>
#include <cstring>

namespace enliven::runtime {

bool UseAvx2Lanes() {
#if defined(ENLIVEN_GAZE_AVX2)
  static const bool use = [] {
    const char* forced = std::getenv("ENLIVEN_SIMD");
    if (forced != nullptr && std::strcmp(forced, "sse2") == 0) return false;
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return use;
#else
  return false;
#endif
}

}  // namespace enliven::runtime
