// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "grip_pass.h"

#include <algorithm>

#include "simd_dispatch.h"

namespace enliven::runtime {

namespace layout = animation::grip_layout;
using animation::kGripHandCount;

#if defined(ENLIVEN_GAZE_AVX2)
// grip_pass_avx2.cpp
void RunGripBlockAvx2(GripBlock& b, const layout::Shape& c, const uint8_t* due);
#endif

void SetGripLane(const animation::GripState& state, GripBlock& b, int lane) {
  static const GripBlock kRest;
  CopyGripLane(kRest, 0, b, lane);
  b.t[lane] = state.t;
  b.key[lane] = state.key;
  for (int h = 0; h < kGripHandCount; ++h) {
    b.cycle_hz[h][lane] = state.cycle_hz[h];
    b.cycle_phase[h][lane] = state.cycle_phase[h];
    b.wander_phase[h][lane] = state.wander_phase[h];
    b.tension[h][lane] = state.tension[h];
    b.hold[h][lane] = state.hold[h];
    b.hold_tension[h][lane] = state.hold_tension[h];
  }
  for (int ch = 0; ch < layout::kFingerLanes; ++ch)
    b.finger_phase[ch][lane] = state.finger_phase[ch];
  b.primed[lane] = state.primed != 0 ? 1 : 0;
  for (int g = 0; g < GripBlock::kGroups; ++g) {
    b.cell[g][lane] = state.hashes[g].cell;
    for (int k = 0; k < 3; ++k) {
      b.hash[g][k][0][lane] = static_cast<uint32_t>(state.hashes[g].h[k]);
      b.hash[g][k][1][lane] = static_cast<uint32_t>(state.hashes[g].h[k] >> 32);
    }
  }
}

animation::GripState GripLane(const GripBlock& b, int lane) {
  animation::GripState state;
  state.t = b.t[lane];
  state.key = b.key[lane];
  for (int h = 0; h < kGripHandCount; ++h) {
    state.cycle_hz[h] = b.cycle_hz[h][lane];
    state.cycle_phase[h] = b.cycle_phase[h][lane];
    state.wander_phase[h] = b.wander_phase[h][lane];
    state.tension[h] = b.tension[h][lane];
    state.hold[h] = b.hold[h][lane];
    state.hold_tension[h] = b.hold_tension[h][lane];
  }
  for (int ch = 0; ch < layout::kFingerLanes; ++ch)
    state.finger_phase[ch] = b.finger_phase[ch][lane];
  state.primed = b.primed[lane];
  for (int g = 0; g < GripBlock::kGroups; ++g) {
    state.hashes[g].cell = b.cell[g][lane];
    for (int k = 0; k < 3; ++k) {
      state.hashes[g].h[k] =
          uint64_t{b.hash[g][k][0][lane]} | uint64_t{b.hash[g][k][1][lane]} << 32;
    }
  }
  return state;
}

void CopyGripLane(const GripBlock& a, int from, GripBlock& b, int to) {
  b.t[to] = a.t[from];
  b.key[to] = a.key[from];
  for (int h = 0; h < kGripHandCount; ++h) {
    b.cycle_hz[h][to] = a.cycle_hz[h][from];
    b.cycle_phase[h][to] = a.cycle_phase[h][from];
    b.wander_phase[h][to] = a.wander_phase[h][from];
    b.tension[h][to] = a.tension[h][from];
    b.hold[h][to] = a.hold[h][from];
    b.hold_tension[h][to] = a.hold_tension[h][from];
    b.effective_tension[h][to] = a.effective_tension[h][from];
  }
  for (int ch = 0; ch < layout::kFingerLanes; ++ch)
    b.finger_phase[ch][to] = a.finger_phase[ch][from];
  b.primed[to] = a.primed[from];
  for (int g = 0; g < GripBlock::kGroups; ++g) {
    b.cell[g][to] = a.cell[g][from];
    b.t0[g][to] = a.t0[g][from];
    for (int k = 0; k < 3; ++k)
      for (int half = 0; half < 2; ++half) b.hash[g][k][half][to] = a.hash[g][k][half][from];
  }
  for (int r = 0; r < kGripCurls; ++r) {
    b.sin_half[r][to] = a.sin_half[r][from];
    b.cos_half[r][to] = a.cos_half[r][from];
  }
}

void AdvanceGripLane(GripBlock& b, int lane, const layout::Shape& c,
                     const animation::GripDrives& d, float dt) {
  // GripJob::Run up to its first AddGradientNoise, for one character.
  const float step = std::min(dt, animation::kGripMaxStep);
  const float alpha = layout::Alpha(c, step);
  const float a = b.primed[lane] ? alpha : 1.0f;
  for (int h = 0; h < kGripHandCount; ++h) {
    const float tension = layout::ClampFinite(d.tension[h], 0.0f, 1.0f, 0.0f);
    const float hold = layout::ClampFinite(d.hold[h], 0.0f, 1.0f, 0.0f);
    const float hold_tension = layout::ClampFinite(d.hold_tension[h], 0.0f, 1.0f, 0.5f);
    b.tension[h][lane] += (tension - b.tension[h][lane]) * a;
    b.hold[h][lane] += (hold - b.hold[h][lane]) * a;
    b.hold_tension[h][lane] += (hold_tension - b.hold_tension[h][lane]) * a;
  }
  b.primed[lane] = 1;
  double& t = b.t[lane];
  t += double{step};
  auto group = [&](int g, uint64_t stream, double x) {
    const animation::NoiseCell at = animation::SplitNoiseCell(x);
    b.t0[g][lane] = at.t;
    noise_lanes::MoveCache(b.cell[g][lane], b.hash[g], lane, b.key[lane], stream, at.cell);
  };
  group(layout::kFingerGroup, layout::kFingerStream, t * c.finger_rate);
  group(layout::kWanderGroup, layout::kWanderStream, t * c.wander_rate);
  for (int h = 0; h < kGripHandCount; ++h) {
    group(layout::kCycleGroup + h, layout::kCycleStream + static_cast<uint64_t>(h),
          t * double{b.cycle_hz[h][lane]} * layout::kCellsPerCycle + b.cycle_phase[h][lane]);
  }
}

void RunGripBlock(GripBlock& b, const layout::Shape& c, const uint8_t* due) {
#if defined(ENLIVEN_GAZE_AVX2)
  if (UseAvx2Lanes()) {
    RunGripBlockAvx2(b, c, due);
    return;
  }
#endif
#if defined(__SSE2__)
  grip_pass::Block<simd::F4>(b, c, due);
#else
  grip_pass::Block<simd::F1>(b, c, due);
#endif
}

void RunGripLanes(GripBlock& b, int lo, int hi, const layout::Shape& c, const uint8_t* due) {
  // On a copy of these lanes alone; the others run at rest there, and are dropped.
  GripBlock loose;
  uint8_t mine[kGripBlock] = {};
  for (int l = lo; l < hi; ++l) {
    CopyGripLane(b, l, loose, l);
    mine[l] = due[l];
  }
  RunGripBlock(loose, c, mine);
  for (int l = lo; l < hi; ++l) CopyGripLane(loose, l, b, l);
}

bool RunGripBlockOn(int width, GripBlock& b, const layout::Shape& c, const uint8_t* due) {
  switch (width) {
    case 1:
      grip_pass::Block<simd::F1>(b, c, due);
      return true;
#if defined(__SSE2__)
    case 4:
      grip_pass::Block<simd::F4>(b, c, due);
      return true;
#endif
#if defined(ENLIVEN_GAZE_AVX2)
    case 8:
      if (!UseAvx2Lanes()) return false;
      RunGripBlockAvx2(b, c, due);
      return true;
#endif
    default:
      return false;
  }
}

}  // namespace enliven::runtime
