// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/breathing.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "enliven/animation/simd_lanes.h"

namespace enliven::animation {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kMinRate = 4.0f;
constexpr float kMaxRate = 40.0f;
constexpr float kMaxDepth = 3.0f;
// Per-breath draws are clamped so that one extreme Box-Muller tail cannot make a breath
// that stops or that passes for a sigh: ordinary breaths stay below 1.6x the mean volume
// (~3 sd at CV 0.15), sighs are >= 2x.
constexpr float kMinPeriodScale = 0.5f;
constexpr float kMaxPeriodScale = 2.0f;
constexpr float kMinDepthScale = 0.4f;
constexpr float kMaxDepthScale = 1.6f;

// A NaN drive falls back to the default rather than poisoning the phase forever.
float ClampFinite(float x, float lo, float hi, float fallback) {
  return std::isfinite(x) ? std::clamp(x, lo, hi) : std::clamp(fallback, lo, hi);
}

// sin^2(pi x / 2), x in [0, 1]: the half-cosine 0.5 - 0.5 cos(pi x) of each half breath.
// Past x = 1/2 it is 1 - sin^2(pi (1 - x) / 2), so sin is only needed up to pi / 4, where
// its Taylor series to a^9 is within 2e-9 (below float rounding), and both ends are exact
// (0 at x = 0, 1 at x = 1). cosf was most of this job.
float HalfCosineRise(float x) {
  const float y = std::min(x, 1.0f - x);
  const float a = (0.5f * kPi) * y;
  const float a2 = a * a;
  const float s =
      a * (1.0f - a2 * (1.0f / 6.0f -
                        a2 * (1.0f / 120.0f - a2 * (1.0f / 5040.0f - a2 * (1.0f / 362880.0f)))));
  const float s2 = s * s;
  return x > 0.5f ? 1.0f - s2 : s2;
}

// BreathingWaveform with the reciprocals of the inspiratory and expiratory fractions
// given. The fall mirrors the rise: 0.5 + 0.5 cos(pi (u - ti) / te) is the rise at
// (1 - u) / te. Below ti the rise's argument is < 1 and the fall's > 1, and above ti the
// other way round, so the smaller one picks the half without a branch (one that the
// phases of a crowd would make unpredictable).
float Waveform(float phase, float inv_ti, float inv_te) {
  const float u = std::clamp(phase, 0.0f, 1.0f);
  return HalfCosineRise(std::min(u * inv_ti, (1.0f - u) * inv_te));
}

// The same two functions on lanes across characters (simd_lanes.h): the same float
// operations in the same order, so every lane gives the scalar bits. std::min(x, y) is
// "y < x ? y : x", which Select spells out.
template <class L>
L MinOf(L x, L y) {
  return Select(y < x, y, x);
}

template <class L>
L HalfCosineRiseLanes(L x) {
  const L one = L::Set(1.0f);
  const L y = MinOf(x, one - x);
  const L a = L::Set(0.5f * kPi) * y;
  const L a2 = a * a;
  const L s =
      a * (one - a2 * (L::Set(1.0f / 6.0f) -
                       a2 * (L::Set(1.0f / 120.0f) -
                             a2 * (L::Set(1.0f / 5040.0f) - a2 * L::Set(1.0f / 362880.0f)))));
  const L s2 = s * s;
  return Select(x > L::Set(0.5f), one - s2, s2);
}

template <class L>
L WaveformLanes(L phase, L inv_ti, L inv_te) {
  const L u = Clamp(phase, L::Set(0.0f), L::Set(1.0f));
  return HalfCosineRiseLanes(MinOf(u * inv_ti, (L::Set(1.0f) - u) * inv_te));
}

// What the pose takes of one breath at a time, for a run of characters: their phases in
// the breath (float), depth x this breath's volume, and effective rates.
struct BreathColumns {
  static constexpr int kMax = 64;
  float phase[kMax];
  float amplitude[kMax];
  float rate[kMax];
};

static_assert(sizeof(BreathingOutput) == 8 * sizeof(float));

// Lane l of the eight columns is output l's eight floats (for the first `count` lanes).
[[maybe_unused]] inline void StoreRows(const simd::F1 (&col)[8], int count, BreathingOutput* out) {
  if (count < 1) return;
  float row[8];
  for (int f = 0; f < 8; ++f) row[f] = col[f].v;
  std::memcpy(out, row, sizeof(row));
}
#if defined(__SSE2__)
// Two 4x4 transposes: the first four fields and the last four of four outputs.
inline void StoreRows(const simd::F4 (&col)[8], int count, BreathingOutput* out) {
  __m128 lo[4] = {col[0].v, col[1].v, col[2].v, col[3].v};
  __m128 hi[4] = {col[4].v, col[5].v, col[6].v, col[7].v};
  _MM_TRANSPOSE4_PS(lo[0], lo[1], lo[2], lo[3]);
  _MM_TRANSPOSE4_PS(hi[0], hi[1], hi[2], hi[3]);
  for (int l = 0; l < count; ++l) {
    auto* f = reinterpret_cast<float*>(&out[l]);
    _mm_storeu_ps(f, lo[l]);
    _mm_storeu_ps(f + 4, hi[l]);
  }
}
#endif

// The outputs of characters [0, n) of `c` (n <= kMax), W at a time. The columns are padded
// to whole vectors by the caller, so every character takes the same instructions (its bits
// do not depend on where it falls in a run).
template <class L>
void WriteOutputs(const BreathColumns& c, int n, const BreathingParams& p, float inv_ti,
                  float inv_te, BreathingOutput* out) {
  constexpr int W = L::kWidth;
  const L one = L::Set(1.0f);
  const L gain[3] = {L::Set(p.breastbone_scale_gain[0]), L::Set(p.breastbone_scale_gain[1]),
                     L::Set(p.breastbone_scale_gain[2])};
  const L pitch = L::Set(-p.chest_extension_rad);
  const L lift = L::Set(p.shoulder_lift_m);
  const L vti = L::Set(inv_ti), vte = L::Set(inv_te);
  for (int k = 0; k < n; k += W) {
    const L phase = L::Load(c.phase + k);
    const L lung = WaveformLanes(phase, vti, vte);
    const L a = L::Load(c.amplitude + k) * lung;
    // BreathingOutput's eight floats, in its order, one column each.
    const L col[8] = {one + gain[0] * a,
                      one + gain[1] * a,
                      one + gain[2] * a,
                      pitch * a,
                      lift * a,
                      phase,
                      L::Load(c.rate + k),
                      lung};
    StoreRows(col, std::min(W, n - k), out + k);
  }
}

// Draws the breath that starts now, at `rate_per_min`.
void DrawBreath(BreathingState& s, const BreathingParams& p, float rate_per_min) {
  // Sighs are a per-breath hazard: probability = sighs per hour / breaths per hour, so the
  // count per hour stays right whatever the rate does.
  const float sighs_per_hour = std::max(p.sighs_per_hour, 0.0f);
  const float p_sigh = std::min(sighs_per_hour / (rate_per_min * 60.0f), 1.0f);
  const float sigh_period = std::max(p.sigh_period_scale, 1.0f);
  // Sighs are longer breaths; shorten every period by the mean excess so that the long-run
  // rate still equals the drive (at the defaults the correction is 0.6 %).
  const float norm = 1.0f / (1.0f + p_sigh * (sigh_period - 1.0f));
  float period = std::clamp(s.rng.LogNormalMeanCv(1.0f, std::max(p.period_cv, 0.0f)),
                            kMinPeriodScale, kMaxPeriodScale);
  float depth = std::clamp(s.rng.LogNormalMeanCv(1.0f, std::max(p.depth_cv, 0.0f)), kMinDepthScale,
                           kMaxDepthScale);
  // Both draws are made every breath so that the stream does not depend on sighs.
  const float u_sigh = s.rng.Uniform();
  const float sigh_depth = s.rng.Uniform(p.sigh_depth_min, p.sigh_depth_max);
  s.sigh = u_sigh < p_sigh ? 1u : 0u;
  if (s.sigh) {
    period *= sigh_period;
    depth = std::max(sigh_depth, 1.0f);
    s.sigh_count += 1;
  }
  s.period_scale = period * norm;
  s.depth_scale = depth;
  s.breath_count += 1;
}

}  // namespace

float BreathingWaveform(float phase, float inspiratory_fraction) {
  const float ti = std::clamp(inspiratory_fraction, 0.2f, 0.8f);
  return Waveform(phase, 1.0f / ti, 1.0f / (1.0f - ti));
}

BreathingState MakeBreathingState(uint64_t seed, const BreathingParams& params) {
  BreathingState s;
  // Stream 0xB4EA7 is the breathing controller's (blink has 0xB1).
  s.rng = Random::Make(seed, 0xB4EA7);
  s.phase = double{s.rng.Uniform()};
  DrawBreath(s, params, BreathingDrives{}.rate_per_min);
  // The first breath is an ordinary one whatever it drew: a crowd must not open on sighs.
  if (s.sigh) {
    s.sigh = 0;
    s.sigh_count = 0;
    s.period_scale = 1.0f;
    s.depth_scale = 1.0f;
  }
  s.breath_count = 0;
  s.rate_per_min = BreathingDrives{}.rate_per_min / s.period_scale;
  return s;
}

BreathingCycle CurrentBreathingCycle(const BreathingState& state) {
  return {static_cast<float>(state.phase), state.rate_per_min, state.sigh != 0};
}

bool BreathingJob::Validate() const {
  const size_t n = states.size();
  return params != nullptr && std::isfinite(dt) && dt >= 0.0f && drives.size() == n &&
         outputs.size() == n;
}

bool BreathingJob::Run() const {
  if (!Validate()) return false;
  const BreathingParams& p = *params;
  const float step = std::min(dt, kBreathingMaxStep);
  const float depth_alpha =
      p.depth_response_s > 0.0f ? 1.0f - std::exp(-step / p.depth_response_s) : 1.0f;
  const float ti = std::clamp(p.inspiratory_fraction, 0.2f, 0.8f);
  const float inv_ti = 1.0f / ti;
  const float inv_te = 1.0f / (1.0f - ti);
  // Runs of up to 64: the breath's clock and draws one character at a time (doubles, and
  // a branch taken once a breath), then the pose of the whole run on lanes.
#if defined(__SSE2__)
  using Lanes = simd::F4;
#else
  using Lanes = simd::F1;
#endif
  BreathColumns c;
  for (size_t first = 0; first < states.size(); first += BreathColumns::kMax) {
    const int n = static_cast<int>(std::min<size_t>(BreathColumns::kMax, states.size() - first));
    for (int k = 0; k < n; ++k) {
      BreathingState& s = states[first + k];
      const BreathingDrives& d = drives[first + k];
      const float rate = ClampFinite(d.rate_per_min, kMinRate, kMaxRate, 13.2f);
      const float depth = ClampFinite(d.depth, 0.0f, kMaxDepth, 1.0f);
      s.depth = s.depth < 0.0f ? depth : s.depth + (depth - s.depth) * depth_alpha;

      // The rate scales the phase velocity, never the phase: a new rate changes how fast
      // the chest moves from here on, so it cannot jump.
      s.phase += double{step} * (double{rate} / 60.0) / double{s.period_scale};
      // A step is at most 0.1 s and a breath at least 0.75 s, so this runs at most once;
      // the bound only keeps a corrupt state from spinning.
      for (int r = 0; r < 4 && s.phase >= 1.0; ++r) {
        // The part of the step past the end of the breath runs at the new breath's speed.
        const double over = (s.phase - 1.0) * double{s.period_scale};
        DrawBreath(s, p, rate);
        s.phase = over / double{s.period_scale};
      }
      if (!(s.phase >= 0.0 && s.phase < 1.0)) s.phase = 0.0;
      s.rate_per_min = rate / s.period_scale;

      // Rounding to float may not reach 1 (0.99999994f is the largest float below 1).
      c.phase[k] = std::min(static_cast<float>(s.phase), 0.99999994f);
      c.amplitude[k] = s.depth * s.depth_scale;
      c.rate[k] = s.rate_per_min;
    }
    // The padding lanes repeat the run's last character; their results are dropped.
    const int padded = (n + Lanes::kWidth - 1) / Lanes::kWidth * Lanes::kWidth;
    for (int k = n; k < padded; ++k) {
      c.phase[k] = c.phase[n - 1];
      c.amplitude[k] = c.amplitude[n - 1];
      c.rate[k] = c.rate[n - 1];
    }
    WriteOutputs<Lanes>(c, n, p, inv_ti, inv_te, outputs.data() + first);
  }
  return true;
}

}  // namespace enliven::animation
