// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Which lanes the runtime's passes run on: the AVX2 units (built with -mavx2, CMake's
// ENLIVEN_AVX2) when this CPU has AVX2, else SSE2. Asked once: a CPU does not change
// under a running program. ENLIVEN_SIMD=sse2 in the environment keeps the 4-lane path on
// an AVX2 machine (to measure it, or to compare). Every width gives the same bits.

namespace enliven::runtime {

/// True when the AVX2 units are built and this CPU runs them.
bool UseAvx2Lanes();

}  // namespace enliven::runtime
