// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "idle_noise_pass.h"

#include <algorithm>

#include "simd_dispatch.h"

namespace enliven::runtime {

namespace layout = animation::idle_noise_layout;

#if defined(ENLIVEN_GAZE_AVX2)
// idle_noise_pass_avx2.cpp
void RunNoiseBlockAvx2(const IdleNoiseBlock& b, IdleNoiseRows& rows, const layout::Shape& c,
                       const NoiseFrame& f, bool any_due);
#endif

void SetNoiseLane(const animation::IdleNoiseState& state, IdleNoiseBlock& b,
                  IdleNoiseRows& rows, int lane) {
  static const IdleNoiseBlock kRest;
  static const IdleNoiseRows kRestRows;
  CopyNoiseLane(kRest, kRestRows, 0, b, rows, lane);
  b.s[lane] = state.s;
  b.key[lane] = state.key;
  for (int ch = 0; ch < layout::kLanes; ++ch) b.phase[ch][lane] = state.phase[ch];
  for (int g = 0; g < IdleNoiseBlock::kGroups; ++g) {
    b.cell[g][lane] = state.hashes[g].cell;
    for (int k = 0; k < 3; ++k) {
      b.hash[g][k][0][lane] = static_cast<uint32_t>(state.hashes[g].h[k]);
      b.hash[g][k][1][lane] = static_cast<uint32_t>(state.hashes[g].h[k] >> 32);
    }
  }
}

animation::IdleNoiseState NoiseLane(const IdleNoiseBlock& b, int lane) {
  animation::IdleNoiseState state;
  state.s = b.s[lane];
  state.key = b.key[lane];
  for (int ch = 0; ch < layout::kLanes; ++ch) state.phase[ch] = b.phase[ch][lane];
  for (int g = 0; g < IdleNoiseBlock::kGroups; ++g) {
    state.hashes[g].cell = b.cell[g][lane];
    for (int k = 0; k < 3; ++k) {
      state.hashes[g].h[k] =
          uint64_t{b.hash[g][k][0][lane]} | uint64_t{b.hash[g][k][1][lane]} << 32;
    }
  }
  return state;
}

void CopyNoiseLane(const IdleNoiseBlock& a, const IdleNoiseRows& ra, int from,
                   IdleNoiseBlock& b, IdleNoiseRows& rb, int to) {
  b.s[to] = a.s[from];
  b.key[to] = a.key[from];
  for (int ch = 0; ch < layout::kLanes; ++ch) b.phase[ch][to] = a.phase[ch][from];
  for (int g = 0; g < IdleNoiseBlock::kGroups; ++g) {
    b.cell[g][to] = a.cell[g][from];
    b.t0[g][to] = a.t0[g][from];
    for (int k = 0; k < 3; ++k)
      for (int half = 0; half < 2; ++half) b.hash[g][k][half][to] = a.hash[g][k][half][from];
  }
  b.amplitude[to] = a.amplitude[from];
  b.face_amplitude[to] = a.face_amplitude[from];
  for (int r = 0; r < kNoiseRows; ++r) {
    rb.to[r][to] = ra.to[r][from];
    rb.now[r][to] = ra.now[r][from];
  }
}

void AdvanceNoiseLane(IdleNoiseBlock& b, int lane, const layout::Shape& c,
                      const animation::IdleNoiseDrives& d, float dt) {
  // IdleNoiseJob::Run up to its first AddGradientNoise, for one character.
  const float step = std::min(dt, animation::kIdleNoiseMaxStep);
  const layout::Drives drive = layout::ReadDrives(d);
  b.amplitude[lane] = drive.amplitude;
  b.face_amplitude[lane] = drive.face_amplitude;
  double& s = b.s[lane];
  s += double{step} * c.base_hz * drive.frequency * layout::kCellsPerCycle;
  // Group g read at x cells.
  auto group = [&](int g, uint64_t stream, double x) {
    const animation::NoiseCell at = animation::SplitNoiseCell(x);
    b.t0[g][lane] = at.t;
    noise_lanes::MoveCache(b.cell[g][lane], b.hash[g], lane, b.key[lane], stream, at.cell);
  };
  group(layout::kHeadGroup, layout::kHeadStream, s);
  group(layout::kBodyGroup, layout::kBodyStream, s * c.body_ratio);
  for (uint32_t o = 1; o < c.octaves; ++o)
    group(static_cast<int>(1 + o), layout::kHeadStream + o, s * static_cast<double>(1u << o));
}

void RunNoiseBlock(const IdleNoiseBlock& b, IdleNoiseRows& rows, const layout::Shape& c,
                   const NoiseFrame& f, bool any_due) {
#if defined(ENLIVEN_GAZE_AVX2)
  if (UseAvx2Lanes()) {
    RunNoiseBlockAvx2(b, rows, c, f, any_due);
    return;
  }
#endif
#if defined(__SSE2__)
  noise_pass::FrameBlock<simd::F4>(b, rows, c, f, any_due);
#else
  noise_pass::FrameBlock<simd::F1>(b, rows, c, f, any_due);
#endif
}

void RunNoiseLanes(IdleNoiseBlock& b, IdleNoiseRows& rows, int lo, int hi,
                   const layout::Shape& c, const NoiseFrame& f) {
  // On a copy of these lanes alone; the others run at rest there, and are dropped.
  IdleNoiseBlock loose;
  IdleNoiseRows loose_rows;
  NoiseFrame mine;
  bool any_due = false;
  for (int l = lo; l < hi; ++l) {
    CopyNoiseLane(b, rows, l, loose, loose_rows, l);
    mine.due[l] = f.due[l];
    mine.share[l] = f.share[l];
    any_due = any_due || f.due[l] != 0;
  }
  RunNoiseBlock(loose, loose_rows, c, mine, any_due);
  for (int l = lo; l < hi; ++l) CopyNoiseLane(loose, loose_rows, l, b, rows, l);
}

bool RunNoiseBlockOn(int width, const IdleNoiseBlock& b, IdleNoiseRows& rows,
                     const layout::Shape& c, const NoiseFrame& f, bool any_due) {
  switch (width) {
    case 1:
      noise_pass::FrameBlock<simd::F1>(b, rows, c, f, any_due);
      return true;
#if defined(__SSE2__)
    case 4:
      noise_pass::FrameBlock<simd::F4>(b, rows, c, f, any_due);
      return true;
#endif
#if defined(ENLIVEN_GAZE_AVX2)
    case 8:
      if (!UseAvx2Lanes()) return false;
      RunNoiseBlockAvx2(b, rows, c, f, any_due);
      return true;
#endif
    default:
      return false;
  }
}

}  // namespace enliven::runtime
