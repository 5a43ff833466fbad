// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The batched look-at (enliven/runtime/look_at_batch.h) on any floats: settings, then up
// to 64 heads. Every width this machine has must give the same bits, and whatever the
// input (NaN, infinities, huge or zero quaternions, targets at the pivot), a batch that is
// solved must give finite angles within their limits, unit rotations and known flags.
// Input: 16 floats of settings (forward, up, yaw min/max, pitch up/down, eye yaw/up/down,
// eyes-only amplitude, settle offset, min distance), then 11 floats per head (parent
// rotation w x y z, head xyz, target xyz, fallback yaw), little-endian.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "enliven/runtime/look_at_batch.h"
#include "fuzz_common.h"

namespace {

using enliven::fuzz::Violation;
using enliven::runtime::LookAtBatch;

struct Columns {
  std::vector<float> in[11], out[8];
  std::vector<uint8_t> flags;
  explicit Columns(size_t n) : flags(n, 0xEE) {
    for (auto& c : in) c.assign(n, 0.0f);
    for (auto& c : out) c.assign(n, -7.0f);
  }
  LookAtBatch Batch(bool with_fallback) {
    LookAtBatch b;
    b.count = static_cast<uint32_t>(flags.size());
    for (int k = 0; k < 4; ++k)
      b.parent_rotation[k] = in[k].data(), b.head_rotation[k] = out[4 + k].data();
    for (int k = 0; k < 3; ++k)
      b.head_position[k] = in[4 + k].data(), b.target[k] = in[7 + k].data();
    b.fallback_yaw = with_fallback ? in[10].data() : nullptr;
    b.head_yaw = out[0].data(), b.head_pitch = out[1].data();
    b.eye_yaw = out[2].data(), b.eye_pitch = out[3].data();
    b.flags = flags.data();
    return b;
  }
};

// Solves `ref`'s heads with `s` on every width and checks what they give.
void Check(const enliven::runtime::LookAtBatchSettings& s, Columns ref, bool with_fallback) {
  const size_t heads = ref.flags.size();
  const bool solved = enliven::runtime::SolveLookAtBatchOn(1, s, ref.Batch(with_fallback));
  for (int width : {4, 8}) {
    Columns other = ref;
    for (auto& c : other.out) c.assign(heads, -7.0f);
    other.flags.assign(heads, 0xEE);
    const bool ran = enliven::runtime::SolveLookAtBatchOn(width, s, other.Batch(with_fallback));
    if (!ran) continue;  // a width this machine lacks (or refused: then width 1 must have too)
    if (!solved) Violation("a width solved what width 1 refused", width);
    for (int k = 0; k < 8 && heads > 0; ++k)
      if (std::memcmp(other.out[k].data(), ref.out[k].data(), heads * 4) != 0)
        Violation("lane widths differ", width);
    if (other.flags != ref.flags) Violation("lane widths' flags differ", width);
  }
  if (!solved) {
    for (uint8_t fl : ref.flags)
      if (fl != 0xEE) Violation("a refused batch wrote its flags", fl);
    return;
  }
  for (size_t i = 0; i < heads; ++i) {
    const float hy = ref.out[0][i], hp = ref.out[1][i], ey = ref.out[2][i], ep = ref.out[3][i];
    if (!(hy >= s.limits.yaw_min && hy <= s.limits.yaw_max))
      Violation("head yaw off its limits", hy);
    if (!(hp >= -s.limits.pitch_down && hp <= s.limits.pitch_up))
      Violation("head pitch off its limits", hp);
    if (!(std::fabs(ey) <= s.gaze.eye_yaw_limit)) Violation("eye yaw off its range", ey);
    if (!(ep >= -s.gaze.eye_pitch_down_limit && ep <= s.gaze.eye_pitch_up_limit))
      Violation("eye pitch off its range", ep);
    double n = 0.0;
    for (int k = 4; k < 8; ++k) n += double(ref.out[k][i]) * ref.out[k][i];
    if (!(std::fabs(std::sqrt(n) - 1.0) < 1e-3)) Violation("head rotation not unit", n);
    if (ref.flags[i] > 15) Violation("unknown flags", ref.flags[i]);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  constexpr size_t kSettings = 16, kPerHead = 11, kMaxHeads = 64;
  if (size < kSettings * 4) return 0;
  std::vector<float> f(size / 4);
  std::memcpy(f.data(), data, f.size() * 4);
  enliven::runtime::LookAtBatchSettings s;
  s.axes.forward = glm::vec3(f[0], f[1], f[2]);
  s.axes.up = glm::vec3(f[3], f[4], f[5]);
  s.limits = {f[6], f[7], f[8], f[9]};
  s.gaze.eye_yaw_limit = f[10], s.gaze.eye_pitch_up_limit = f[11],
  s.gaze.eye_pitch_down_limit = f[12];
  s.gaze.eyes_only_amplitude = f[13], s.gaze.eye_settle_offset = f[14];
  s.min_distance = f[15];
  const size_t heads = std::min((f.size() - kSettings) / kPerHead, kMaxHeads);
  Columns ref(heads);
  for (size_t i = 0; i < heads; ++i)
    for (size_t k = 0; k < kPerHead; ++k) ref.in[k][i] = f[kSettings + i * kPerHead + k];
  const bool with_fallback = size % 2 == 0;
  Check(s, ref, with_fallback);
  // The same heads with the default settings, so that inputs whose settings are refused
  // (most random ones) still exercise the solve.
  Check(enliven::runtime::LookAtBatchSettings{}, ref, with_fallback);
  return 0;
}
