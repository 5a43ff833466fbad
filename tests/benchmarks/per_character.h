// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <benchmark/benchmark.h>

#include <cstdint>

namespace enliven::bench {

/// Seconds per character update, as the "per_character" counter (SI-prefixed in the
/// report: "23.4n" = 23.4 ns), the figure docs/performance.md quotes.
inline void SetTimePerCharacter(benchmark::State& state, uint32_t n) {
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["per_character"] = benchmark::Counter(
      static_cast<double>(n),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace enliven::bench
