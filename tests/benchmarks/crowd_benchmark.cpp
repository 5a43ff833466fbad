// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The crowd figures of docs/performance.md: the frame per level of detail, per stage, on
// two threads, allocations per frame (counted by replacing the global allocator, so a
// plain `new` in an update shows too) and bytes of state per character.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

#include "context.h"  // the pool behind the C API, for the per-stage breakdown
#include "enliven/enliven.h"
#include "per_character.h"

namespace {

using enliven::bench::SetTimePerCharacter;

std::atomic<uint64_t> g_allocations{0};

}  // namespace

// Every allocation of the process, counted (the benchmark library's own happen outside
// the timed loops).
void* operator new(size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }

namespace {

// Live bytes through the context's allocator hooks.
struct CountingHeap {
  int64_t live = 0;
  static void* Alloc(size_t size, void* user) {
    auto* h = static_cast<CountingHeap*>(user);
    // The size rides in front of the block, 16 bytes to keep the alignment.
    auto* p = static_cast<unsigned char*>(std::aligned_alloc(16, (size + 16 + 15) / 16 * 16));
    if (!p) return nullptr;
    *reinterpret_cast<size_t*>(p) = size;
    h->live += static_cast<int64_t>(size);
    return p + 16;
  }
  static void Free(void* ptr, void* user) {
    if (!ptr) return;
    auto* p = static_cast<unsigned char*>(ptr) - 16;
    static_cast<CountingHeap*>(user)->live -= static_cast<int64_t>(*reinterpret_cast<size_t*>(p));
    std::free(p);
  }
};

struct Crowd {
  CountingHeap heap;
  enl_context* ctx = nullptr;
  std::vector<enl_character> chars;
  enl_rig rig{};
  int64_t bytes_per_character = 0;
  explicit Crowd(uint32_t n, int32_t lod = ENL_LOD_FULL) {
    enl_context_desc desc{};
    desc.max_characters = n;
    desc.allocator = {&CountingHeap::Alloc, &CountingHeap::Free, &heap};
    enl_context_create(&desc, &ctx);
    enl_rig_create_builtin(ctx, &rig);
    const int64_t before = heap.live;
    for (uint32_t i = 0; i < n; ++i) {
      enl_character_desc cd{};
      cd.rig = rig;
      cd.seed = i + 1;
      enl_character c{};
      enl_character_create(ctx, &cd, &c);
      enl_character_set_lod(ctx, c, lod);
      chars.push_back(c);
    }
    // The arrays were reserved for n characters when the context was made; their share
    // is in `before`, less the context's fixed tables (measured with one character).
    bytes_per_character = (heap.live - before) / n + ReservedPerCharacter();
    for (int f = 0; f < 120; ++f) enl_context_update(ctx, 1.0f / 60.0f);
  }
  ~Crowd() { enl_context_destroy(ctx); }

  // Bytes the context reserves per character of max_characters: the growth from 1000 to
  // 2000 characters of capacity, per character.
  static int64_t ReservedPerCharacter() {
    auto reserved = [](uint32_t max) {
      CountingHeap h;
      enl_context_desc d{};
      d.max_characters = max;
      d.allocator = {&CountingHeap::Alloc, &CountingHeap::Free, &h};
      enl_context* c = nullptr;
      enl_context_create(&d, &c);
      const int64_t bytes = h.live;
      enl_context_destroy(c);
      return bytes;
    };
    return (reserved(2000) - reserved(1000)) / 1000;
  }
};

// The frame at each level of detail (ENL_LOD_*: 0 full, 1 no fingers, 2 face only, 3 off
// screen), wandering; with the allocations per frame and the state per character.
void BM_Lod(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(1));
  Crowd crowd(n, static_cast<int32_t>(state.range(0)));
  // Counted over frames of their own, outside the timed loop (whose start and end are
  // the benchmark library's and may allocate).
  constexpr int kCountedFrames = 60;
  const uint64_t allocations = g_allocations.load();
  for (int f = 0; f < kCountedFrames; ++f) enl_context_update(crowd.ctx, 1.0f / 60.0f);
  state.counters["allocs_per_frame"] =
      static_cast<double>(g_allocations.load() - allocations) / kCountedFrames;
  for (auto _ : state) {
    enl_context_update(crowd.ctx, 1.0f / 60.0f);
    benchmark::ClobberMemory();
  }
  state.counters["state_bytes"] = static_cast<double>(crowd.bytes_per_character);
  SetTimePerCharacter(state, n);
}
BENCHMARK(BM_Lod)->ArgsProduct({{0, 1, 2, 3}, {10000}})->Args({0, 100000})->Args({3, 100000});

// One stage alone (CharacterPool::RunStageAlone) on the inputs of the frame before: where
// the full frame's time goes.
void BM_Stage(benchmark::State& state) {
  const auto stage = static_cast<enliven::runtime::CharacterPool::Stage>(state.range(0));
  const auto n = static_cast<uint32_t>(state.range(1));
  Crowd crowd(n);
  state.SetLabel(enliven::runtime::CharacterPool::StageName(stage));
  for (auto _ : state) {
    crowd.ctx->characters.RunStageAlone(stage, 0, n, 1.0f / 60.0f);
    benchmark::ClobberMemory();
  }
  SetTimePerCharacter(state, n);
}
// BM_Stage/STAGE/N: each stage alone on N characters; at 100 000 (beyond the caches) it
// shows which stages wait on memory.
BENCHMARK(BM_Stage)->ArgsProduct(
    {benchmark::CreateDenseRange(0, enliven::runtime::CharacterPool::kStageCount - 1, 1),
     {10000, 100000}});

// The frame plus reading every character's 52 weights and its driven bones' rotations in
// one enl_read_poses call through a channel map (the engine's order: here the rig's own),
// as an engine's render thread would. Compare BM_UpdateAndReadWeights (one call per
// character, weights only).
void BM_UpdateAndReadPoses(benchmark::State& state) {
  constexpr uint32_t kN = 10000;
  Crowd crowd(kN);
  uint32_t morphs = 0, driven = 0;
  enl_character_get_morph_count(crowd.ctx, crowd.chars[0], &morphs);
  enl_character_get_bone_count(crowd.ctx, crowd.chars[0], &driven);
  std::vector<int32_t> morph_slots(morphs), bone_slots(driven);
  std::vector<enl_bone_pose> poses(driven);
  enl_character_get_bone_poses(crowd.ctx, crowd.chars[0], ENL_BONE_SPACE_OFFSET, poses.data(), driven);
  for (uint32_t k = 0; k < morphs; ++k) morph_slots[k] = static_cast<int32_t>(k);
  for (uint32_t k = 0; k < driven; ++k) bone_slots[k] = static_cast<int32_t>(poses[k].bone_index);
  enl_channel_map_desc md{};
  md.rig = crowd.rig;
  md.morphs = morph_slots.data();
  md.morph_count = morphs;
  md.bones = bone_slots.data();
  md.bone_count = driven;
  enl_channel_map map{};
  if (enl_channel_map_create(crowd.ctx, &md, &map) != ENL_OK) {
    state.SkipWithError(enl_last_error());
    return;
  }
  std::vector<float> weights(static_cast<size_t>(kN) * morphs);
  std::vector<float> rotations(static_cast<size_t>(kN) * 4 * driven);
  std::vector<uint32_t> serials(kN, 0);
  enl_pose_read read{};
  read.characters = crowd.chars.data();
  read.count = kN;
  read.map = map;
  read.space = ENL_BONE_SPACE_OFFSET;
  read.weights = weights.data();
  read.weight_stride = morphs;
  read.rotations = rotations.data();
  read.rotation_stride = 4 * driven;
  read.serials = serials.data();
  // Arg 1: each slice of 256 read right after its enl_context_update_range, while its
  // pose is still in cache (as one job of a job system would).
  const bool sliced = state.range(0) != 0;
  constexpr uint32_t kSlice = 256;
  for (auto _ : state) {
    if (!sliced) {
      enl_context_update(crowd.ctx, 1.0f / 60.0f);
      enl_read_poses(crowd.ctx, &read);
    } else {
      for (uint32_t first = 0; first < kN; first += kSlice) {
        const uint32_t n = std::min(kSlice, kN - first);
        enl_context_update_range(crowd.ctx, first, n, 1.0f / 60.0f);
        enl_pose_read part = read;
        part.characters += first;  // dense order is creation order here
        part.count = n;
        part.weights += static_cast<size_t>(first) * morphs;
        part.rotations += static_cast<size_t>(first) * 4 * driven;
        part.serials += first;
        enl_read_poses(crowd.ctx, &part);
      }
    }
    benchmark::ClobberMemory();
  }
  SetTimePerCharacter(state, kN);
}
BENCHMARK(BM_UpdateAndReadPoses)->Arg(0)->Arg(1);

// The frame split over `threads` threads with enl_context_update_range (the calling
// thread takes the first range), as an engine's job system would; wall time.
void BM_Threads(benchmark::State& state) {
  const auto threads = static_cast<uint32_t>(state.range(0));
  constexpr uint32_t kN = 10000;
  Crowd crowd(kN);
  std::atomic<bool> stop{false};
  std::barrier start(threads), done(threads);
  auto range = [&](uint32_t t) {
    const uint32_t first = kN * t / threads, last = kN * (t + 1) / threads;
    enl_context_update_range(crowd.ctx, first, last - first, 1.0f / 60.0f);
  };
  std::vector<std::thread> workers;
  for (uint32_t t = 1; t < threads; ++t)
    workers.emplace_back([&, t] {
      for (;;) {
        start.arrive_and_wait();
        if (stop.load()) return;
        range(t);
        done.arrive_and_wait();
      }
    });
  for (auto _ : state) {
    start.arrive_and_wait();
    range(0);
    done.arrive_and_wait();
  }
  stop.store(true);
  start.arrive_and_wait();
  for (std::thread& w : workers) w.join();
  SetTimePerCharacter(state, kN);
}
BENCHMARK(BM_Threads)->Arg(1)->Arg(2)->UseRealTime();

}  // namespace
