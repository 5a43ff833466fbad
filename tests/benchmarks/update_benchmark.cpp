// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Per-character cost of the per-frame layer (AI state -> drives -> blink, breathing, grip,
// idle noise, gaze -> pose, and channel expressions where set), single thread, on the
// built-in character; and the look-at solve alone, for comparison with the full gaze.
// The "per_character" counter (seconds, SI-prefixed) is the figure the docs quote.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "enliven/animation/look_at.h"
#include "enliven/runtime/look_at_batch.h"
#include "enliven/enliven.h"
#include "per_character.h"

namespace {

using enliven::bench::SetTimePerCharacter;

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
BENCHMARK(BM_ContextUpdate)->Arg(1)->Arg(100)->Arg(10000)->Arg(100000);

// The whole frame with every character tracking its own moving attention target (set
// each frame through the C API, as a game would): the full gaze system at work, look-at
// solve, tracker, eye-head job, per-eye aim and vergence. Without targets (above) the gaze
// runs as wander.
void BM_ContextUpdateTracking(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  Crowd crowd(n);
  float t = 0.0f;
  for (auto _ : state) {
    t += 1.0f / 60.0f;
    for (uint32_t i = 0; i < n; ++i) {
      const float a = 0.5f * t + 0.001f * static_cast<float>(i);
      const float p[3] = {2.0f * std::sin(a), 1.7f, 2.0f * std::cos(a)};
      enl_character_set_attention_target(crowd.ctx, crowd.chars[i], p);
    }
    enl_context_update(crowd.ctx, 1.0f / 60.0f);
    benchmark::ClobberMemory();
  }
  SetTimePerCharacter(state, n);
}
BENCHMARK(BM_ContextUpdateTracking)->Arg(1)->Arg(100)->Arg(10000);

// The whole frame with every character's mood in motion (the AI moves an emotion each
// frame, so every profile is re-evaluated every frame: the mood layer's worst case).
void BM_ContextUpdateMoodChanging(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  Crowd crowd(n);
  int frame = 0;
  for (auto _ : state) {
    const float joy = 0.5f + 0.5f * std::sin(0.05f * static_cast<float>(++frame));
    for (uint32_t i = 0; i < n; ++i)
      enl_character_set_emotion(crowd.ctx, crowd.chars[i], ENL_EMOTION_JOY, joy);
    enl_context_update(crowd.ctx, 1.0f / 60.0f);
    benchmark::ClobberMemory();
  }
  SetTimePerCharacter(state, n);
}
BENCHMARK(BM_ContextUpdateMoodChanging)->Arg(1)->Arg(100)->Arg(10000);

// The look-at solve alone (animation::SolveLookAtYawPitch, what the gaze calls once per
// tracking character per frame), over as many targets.
void BM_LookAtSolveOnly(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  std::vector<enliven::animation::LookAtYawPitchInput> in(n);
  for (uint32_t i = 0; i < n; ++i) {
    const float a = 0.001f * static_cast<float>(i);
    in[i].parent_world[3] = glm::vec4(0.0f, 1.26f, 0.0f, 1.0f);
    in[i].head_position = glm::vec3(0.0f, 1.65f, 0.09f);
    in[i].target = glm::vec3(2.0f * std::sin(a), 1.7f, 2.0f * std::cos(a));
  }
  float sink = 0.0f;
  for (auto _ : state) {
    for (uint32_t i = 0; i < n; ++i) sink += enliven::animation::SolveLookAtYawPitch(in[i]).yaw;
    benchmark::DoNotOptimize(sink);
  }
  SetTimePerCharacter(state, n);
}
BENCHMARK(BM_LookAtSolveOnly)->Arg(1)->Arg(100)->Arg(10000);

// The batched look-at (enliven/runtime/look_at_batch.h): the same solve with limits and
// the eye-head split, for as many heads in columns, 8 at a time on AVX2.
void BM_LookAtBatch(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  std::vector<float> in[11], out[8];
  for (auto& c : in) c.assign(n, 0.0f);
  for (auto& c : out) c.assign(n, 0.0f);
  std::vector<uint8_t> flags(n);
  for (uint32_t i = 0; i < n; ++i) {
    const float a = 0.001f * static_cast<float>(i);
    in[0][i] = 1.0f;  // parent at rest
    in[5][i] = 1.65f, in[6][i] = 0.09f;
    in[7][i] = 2.0f * std::sin(a), in[8][i] = 1.7f, in[9][i] = 2.0f * std::cos(a);
  }
  enliven::runtime::LookAtBatch b;
  b.count = n;
  for (int k = 0; k < 4; ++k) b.parent_rotation[k] = in[k].data();
  for (int k = 0; k < 3; ++k) b.head_position[k] = in[4 + k].data(), b.target[k] = in[7 + k].data();
  b.fallback_yaw = in[10].data();
  b.head_yaw = out[0].data(), b.head_pitch = out[1].data();
  b.eye_yaw = out[2].data(), b.eye_pitch = out[3].data();
  for (int k = 0; k < 4; ++k) b.head_rotation[k] = out[4 + k].data();
  b.flags = flags.data();
  const enliven::runtime::LookAtBatchSettings settings;
  for (auto _ : state) {
    enliven::runtime::SolveLookAtBatch(settings, b);
    benchmark::ClobberMemory();
  }
  SetTimePerCharacter(state, n);
}
BENCHMARK(BM_LookAtBatch)->Arg(100)->Arg(10000);

// The same with a handful of channel expressions on every character (and an engine-fed
// forearm for the biceps drivers to read).
void BM_ContextUpdateWithExpressions(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  Crowd crowd(n);
  enl_expression_desc d[4] = {};
  d[0] = {"leftBiceps.scale", "leftLowerArm.rotX / 240 + 1", 1.0f, 1.5f, 1};
  d[1] = {"rightBiceps.scale", "rightLowerArm.rotX / 240 + 1", 1.0f, 1.5f, 1};
  d[2] = {"jawOpen", "0.05 * breath.lung", 0.0f, 1.0f, 1};
  d[3] = {"browDownLeft", "smoothstep(0.5, 1, grip.left) * 0.3", 0.0f, 1.0f, 1};
  enl_expressions set{};
  enl_expressions_create(crowd.ctx, d, 4, &set, nullptr);
  for (enl_character c : crowd.chars) enl_character_set_expressions(crowd.ctx, c, set);
  for (auto _ : state) {
    enl_context_update(crowd.ctx, 1.0f / 60.0f);
    benchmark::ClobberMemory();
  }
  SetTimePerCharacter(state, n);
}
BENCHMARK(BM_ContextUpdateWithExpressions)->Arg(1)->Arg(100)->Arg(10000);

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
