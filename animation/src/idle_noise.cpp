// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/idle_noise.h"

#include <algorithm>
#include <cmath>

#include "enliven/animation/noise.h"
#include "enliven/animation/random.h"

namespace enliven::animation {
namespace {

// 1D gradient noise along time (noise.h), one curve per channel. It is 0 at every lattice
// point and turns once or twice in between: one octave read at 1 cell/s crosses its mean
// 0.75 times a second on long seeded runs, so 0.75 cycles per cell makes
// base_frequency_hz the first octave's measured mean frequency.
constexpr double kCellsPerCycle = 1.0 / 0.75;
// The finer octaves take the trunk's phases (as random, and in other streams); each
// octave past the second moves them on by 1 / golden ratio, so none lines up with another.
constexpr float kOctavePhaseShift = 0.618034f;

// The odd quintic a x + (2.5 - 2a) x^3 + (a - 1.5) x^5: 1 with zero slope at 1, rising
// all the way there (for a <= 1.875), slope a at 0, and below 1 just past 1 too. The
// normalised octave sum is within [-1, 1] by construction (to rounding) and rarely comes
// near +-1, so this lifts the typical motion towards the set amplitude while keeping the
// amplitude a bound, with no flat top. a = 1.71 is the slope 1.5 of the cubic soft clip
// this controller used with GLM's 2D field, times 1.14: the 1D noise has ~12% less RMS,
// and this restores the old typical amplitude (measured on long seeded runs). Plain
// arithmetic, where a clamp would make GCC branch instead of vectorising.
constexpr float kShapeSlope = 1.71f;
float SoftClip(float x) {
  const float x2 = x * x;
  return x * (kShapeSlope + x2 * ((2.5f - 2.0f * kShapeSlope) + x2 * (kShapeSlope - 1.5f)));
}

// max(x, 0), exactly (x + |x| is 2x or 0), without the branch GCC emits for std::max.
float PositivePart(float x) { return 0.5f * (x + std::fabs(x)); }

float ClampFinite(float x, float lo, float hi, float fallback) {
  return std::isfinite(x) ? std::clamp(x, lo, hi) : fallback;
}

// Channels in the order of IdleNoiseState::phase: first those that move at the head's
// speed (head, neck, face), then the slower trunk (chest, shoulders). The first 4 (the
// head, and the brow signal both sides share) sum all octaves; the others, a fraction of
// a degree or a few percent of a weight, read the first octave only: their detail would
// not show, and would cost as much again.
enum Channel : int {
  kHead = 0,
  kBrow = 3,
  kNeck = 4,
  kMouth = 7,
  kBrowLeft = 8,
  kBrowRight = 9,
  kMouthLeft = 10,
  kMouthRight = 11,
  kChest = 12,
  kLeftShoulder = 15,
  kRightShoulder = 18,
};
constexpr int kHeadSpeedChannels = kChest;
constexpr int kDetailChannels = 4;  // one vector
// The trunk's 9 channels padded to whole 4-channel vectors (the last lanes are computed
// and unused): cheaper than a scalar tail, and the phases are padded to match.
constexpr int kBodyLanes = 12;
constexpr int kLanes = kChest + kBodyLanes;
static_assert(kRightShoulder + 3 == kIdleNoiseChannelCount);
static_assert(kLanes == sizeof(IdleNoiseState::phase) / sizeof(float));
static_assert(kHeadSpeedChannels <= kNoiseChannelsPerHash);
static_assert(kBodyLanes <= kNoiseChannelsPerHash);

// Noise streams of a character's key: one per speed group and octave.
constexpr uint64_t kHeadStream = 0;  // + octave
constexpr uint64_t kBodyStream = kIdleNoiseMaxOctaves;

}  // namespace

IdleNoiseState MakeIdleNoiseState(uint64_t seed, const IdleNoiseParams& /*params*/) {
  IdleNoiseState s;
  // Stream 0x1D1E is the idle-noise controller's (blink 0xB1, breathing 0xB4EA7, grip
  // 0x6219). Each character gets its own 64-bit lattice key, so its gradients are
  // unrelated to every other character's.
  Random rng = Random::Make(seed, 0x1D1E);
  const uint64_t hi = rng.NextU32();
  s.key = (hi << 32) | rng.NextU32();
  for (int c = 0; c < kIdleNoiseChannelCount; ++c) s.phase[c] = rng.Uniform();
  return s;
}

bool IdleNoiseJob::Validate() const {
  const size_t n = states.size();
  return params != nullptr && std::isfinite(dt) && dt >= 0.0f && drives.size() == n &&
         outputs.size() == n;
}

bool IdleNoiseJob::Run() const {
  if (!Validate()) return false;
  const IdleNoiseParams& p = *params;
  const float step = std::min(dt, kIdleNoiseMaxStep);
  const uint32_t octaves = std::clamp(p.octaves, 1u, kIdleNoiseMaxOctaves);
  const float gain = std::clamp(p.octave_gain, 0.0f, 1.0f);
  float weights[kIdleNoiseMaxOctaves] = {};
  float weight_sum = 0.0f, weight_sum2 = 0.0f;
  for (uint32_t o = 0; o < octaves; ++o) {
    weights[o] = std::pow(gain, static_cast<float>(o));
    weight_sum += weights[o];
    weight_sum2 += weights[o] * weights[o];
  }
  // The channels that sum all octaves are normalised to [-1, 1]; those that read the
  // first octave only (their detail would not show) are scaled to the same RMS as the
  // octave sum (octaves are independent), so that they keep their typical amplitude.
  float norm[kLanes];
  for (int c = 0; c < kLanes; ++c) {
    norm[c] = c < kDetailChannels ? 1.0f / weight_sum : std::sqrt(weight_sum2) / weight_sum;
  }
  // Each lane's peak (the face's are applied after the left/right mix).
  float peak[kLanes] = {};
  for (int k = 0; k < 3; ++k) {
    peak[kHead + k] = p.head_rad[k];
    peak[kNeck + k] = p.neck_rad[k];
    peak[kChest + k] = p.chest_rad[k];
    peak[kLeftShoulder + k] = p.shoulder_rad[k];
    peak[kRightShoulder + k] = p.shoulder_rad[k];
  }
  for (int c : {kBrow, kMouth, kBrowLeft, kBrowRight, kMouthLeft, kMouthRight}) peak[c] = 1.0f;
  const double body_ratio = std::clamp(double{p.body_frequency_ratio}, 0.05, 20.0);
  const float asym = std::clamp(p.face_asymmetry, 0.0f, 1.0f);
  const double base_hz = std::clamp(double{p.base_frequency_hz}, 0.0, 10.0);
  const float brow_up_peak = std::max(p.brow_inner_up, 0.0f);
  const float brow_down_peak = std::max(p.brow_down, 0.0f);
  const float smile_peak = std::max(p.mouth_smile, 0.0f);

  for (size_t i = 0; i < states.size(); ++i) {
    IdleNoiseState& s = states[i];
    const IdleNoiseDrives& d = drives[i];
    const float amp = ClampFinite(d.amplitude, 0.0f, 5.0f, 1.0f);
    const double freq = ClampFinite(d.frequency_scale, 0.1f, 5.0f, 1.0f);
    s.s += double{step} * base_hz * freq * kCellsPerCycle;

    // First octave of every channel, then the finer octaves (each at double the
    // frequency) of the first kDetailChannels. Each call is one vector loop.
    float sum[kLanes] = {};
    AddGradientNoise<kHeadSpeedChannels>(s.hashes[0], s.key, kHeadStream, s.s, s.phase, 1.0f,
                                         sum);
    AddGradientNoise<kBodyLanes>(s.hashes[1], s.key, kBodyStream, s.s * body_ratio,
                                 s.phase + kChest, 1.0f, sum + kChest);
    // (The finer octaves' phases: see kOctavePhaseShift.)
    float phase[kDetailChannels];
    for (int c = 0; c < kDetailChannels; ++c) phase[c] = s.phase[kChest + c];
    for (uint32_t o = 1; o < octaves; ++o) {
      if (o > 1) {
        for (int c = 0; c < kDetailChannels; ++c) {
          const float u = phase[c] + kOctavePhaseShift;  // >= 0, so truncation is floor
          phase[c] = u - static_cast<float>(static_cast<int>(u));
        }
      }
      AddGradientNoise<kDetailChannels>(s.hashes[1 + o], s.key, kHeadStream + o,
                                        s.s * static_cast<double>(1u << o), phase, weights[o], sum);
    }
    float v[kLanes];
    for (int c = 0; c < kLanes; ++c) v[c] = amp * peak[c] * SoftClip(sum[c] * norm[c]);

    IdleNoiseOutput& out = outputs[i];
    for (int k = 0; k < 3; ++k) {
      out.head_rad[k] = v[kHead + k];
      out.neck_rad[k] = v[kNeck + k];
      out.chest_rad[k] = v[kChest + k];
      out.left_shoulder_rad[k] = v[kLeftShoulder + k];
      out.right_shoulder_rad[k] = v[kRightShoulder + k];
    }
    // One brow and one mouth signal shared by both sides, each side mixing in its own:
    // the brows rise together (inner up) or lower together (down), nearly symmetrically.
    const float brow = v[kBrow];
    const float brow_l = brow + (v[kBrowLeft] - brow) * asym;
    const float brow_r = brow + (v[kBrowRight] - brow) * asym;
    const float mouth = v[kMouth];
    const float mouth_l = mouth + (v[kMouthLeft] - mouth) * asym;
    const float mouth_r = mouth + (v[kMouthRight] - mouth) * asym;
    // (amp is folded into the face lanes already; the face's own multiplier comes here.)
    const float face_amp = ClampFinite(d.face_amplitude, 0.0f, 5.0f, 1.0f);
    auto weight = [face_amp](float face_peak, float x) {
      return std::min(face_amp * face_peak * PositivePart(x), 1.0f);  // all factors >= 0
    };
    out.brow_inner_up = weight(brow_up_peak, brow);
    out.brow_down_left = weight(brow_down_peak, -brow_l);
    out.brow_down_right = weight(brow_down_peak, -brow_r);
    out.mouth_smile_left = weight(smile_peak, mouth_l);
    out.mouth_smile_right = weight(smile_peak, mouth_r);
  }
  return true;
}

}  // namespace enliven::animation
