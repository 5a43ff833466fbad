// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Per-character cost of the per-frame layer, single thread, on the built-in character.
// The "per_character" counter (seconds, SI-prefixed) is the figure the docs quote.
#include <benchmark/benchmark.h>

#include <vector>

#include "enliven/enliven.h"

namespace {

// Seconds per character update; the report prints it with an SI prefix ("23.4n" = 23.4 ns).
void SetTimePerCharacter(benchmark::State& state, uint32_t n) {
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["per_character"] = benchmark::Counter(
      static_cast<double>(n),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

struct Crowd {
  enl_context* ctx = nullptr;
  std::vector<enl_character> chars;
  explicit Crowd(uint32_t n) {
    enl_context_desc desc{};
    desc.max_characters = n;
    enl_context_create(&desc, &ctx);
    enl_rig rig{};
    enl_rig_create_builtin(ctx, &rig);
    for (uint32_t i = 0; i < n; ++i) {
      enl_character_desc cd{};
      cd.rig = rig;
      cd.seed = i + 1;
      enl_character c{};
      enl_character_create(ctx, &cd, &c);
      chars.push_back(c);
    }
    // Warm up past the first blinks so the steady state is measured.
    for (int f = 0; f < 120; ++f) enl_context_update(ctx, 1.0f / 60.0f);
  }
  ~Crowd() { enl_context_destroy(ctx); }
};

// The whole frame for every character in one call.
void BM_ContextUpdate(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  Crowd crowd(n);
  for (auto _ : state) {
    enl_context_update(crowd.ctx, 1.0f / 60.0f);
    benchmark::ClobberMemory();
  }
  SetTimePerCharacter(state, n);
}
BENCHMARK(BM_ContextUpdate)->Arg(1)->Arg(100)->Arg(10000);

// One call per character through its handle (the convenient, slower path).
void BM_CharacterUpdateEach(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  Crowd crowd(n);
  for (auto _ : state) {
    for (enl_character c : crowd.chars) enl_character_update(crowd.ctx, c, 1.0f / 60.0f);
    benchmark::ClobberMemory();
  }
  SetTimePerCharacter(state, n);
}
BENCHMARK(BM_CharacterUpdateEach)->Arg(1)->Arg(100)->Arg(10000);

// The frame plus copying every character's 52 weights out, as an engine must.
void BM_UpdateAndReadWeights(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  Crowd crowd(n);
  std::vector<float> out(64 * static_cast<size_t>(n));
  for (auto _ : state) {
    enl_context_update(crowd.ctx, 1.0f / 60.0f);
    for (uint32_t i = 0; i < n; ++i)
      enl_character_get_morph_weights(crowd.ctx, crowd.chars[i], out.data() + 64 * i, 64);
    benchmark::ClobberMemory();
  }
  SetTimePerCharacter(state, n);
}
BENCHMARK(BM_UpdateAndReadWeights)->Arg(1)->Arg(100)->Arg(10000);

}  // namespace

BENCHMARK_MAIN();
