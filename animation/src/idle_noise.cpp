// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/idle_noise.h"

#include <algorithm>
#include <cmath>

#include "enliven/animation/idle_noise_layout.h"
#include "enliven/animation/noise.h"
#include "enliven/animation/random.h"

namespace enliven::animation {
namespace {

using namespace idle_noise_layout;  // NOLINT: the job is written in the layout's names

float SoftClip(float x) {
  const float x2 = x * x;
  return x * (kShapeSlope + x2 * (kShapeCubic + x2 * kShapeQuintic));
}

// max(x, 0), exactly (x + |x| is 2x or 0), without the branch GCC emits for std::max.
float PositivePart(float x) { return 0.5f * (x + std::fabs(x)); }

}  // namespace

namespace idle_noise_layout {

Shape MakeShape(const IdleNoiseParams& p) {
  Shape c;
  c.octaves = std::clamp(p.octaves, 1u, kIdleNoiseMaxOctaves);
  const float gain = std::clamp(p.octave_gain, 0.0f, 1.0f);
  float weight_sum = 0.0f, weight_sum2 = 0.0f;
  for (uint32_t o = 0; o < c.octaves; ++o) {
    c.weights[o] = std::pow(gain, static_cast<float>(o));
    weight_sum += c.weights[o];
    weight_sum2 += c.weights[o] * c.weights[o];
  }
  // The channels that sum all octaves are normalised to [-1, 1]; those that read the
  // first octave only (their detail would not show) are scaled to the same RMS as the
  // octave sum (octaves are independent), so that they keep their typical amplitude.
  for (int k = 0; k < kLanes; ++k) {
    c.norm[k] = k < kDetailChannels ? 1.0f / weight_sum : std::sqrt(weight_sum2) / weight_sum;
  }
  // Each lane's peak (the face's are applied after the left/right mix).
  for (int k = 0; k < 3; ++k) {
    c.peak[kHead + k] = p.head_rad[k];
    c.peak[kNeck + k] = p.neck_rad[k];
    c.peak[kChest + k] = p.chest_rad[k];
    c.peak[kLeftShoulder + k] = p.shoulder_rad[k];
    c.peak[kRightShoulder + k] = p.shoulder_rad[k];
  }
  for (int k : {kBrow, kMouth, kBrowLeft, kBrowRight, kMouthLeft, kMouthRight}) c.peak[k] = 1.0f;
  c.body_ratio = std::clamp(double{p.body_frequency_ratio}, 0.05, 20.0);
  c.asym = std::clamp(p.face_asymmetry, 0.0f, 1.0f);
  c.base_hz = std::clamp(double{p.base_frequency_hz}, 0.0, 10.0);
  c.brow_up_peak = std::max(p.brow_inner_up, 0.0f);
  c.brow_down_peak = std::max(p.brow_down, 0.0f);
  c.smile_peak = std::max(p.mouth_smile, 0.0f);
  return c;
}

}  // namespace idle_noise_layout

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
  const Shape shape = MakeShape(*params);
  const float step = std::min(dt, kIdleNoiseMaxStep);
  const uint32_t octaves = shape.octaves;
  const float* weights = shape.weights;
  const float* norm = shape.norm;
  const float* peak = shape.peak;
  const float asym = shape.asym;

  for (size_t i = 0; i < states.size(); ++i) {
    IdleNoiseState& s = states[i];
    const IdleNoiseDrives& d = drives[i];
    const Drives drive = ReadDrives(d);
    const float amp = drive.amplitude;
    const double freq = drive.frequency;
    s.s += double{step} * shape.base_hz * freq * kCellsPerCycle;

    // First octave of every channel, then the finer octaves (each at double the
    // frequency) of the first kDetailChannels. Each call is one vector loop.
    float sum[kLanes] = {};
    AddGradientNoise<kHeadSpeedChannels>(s.hashes[0], s.key, kHeadStream, s.s, s.phase, 1.0f,
                                         sum);
    AddGradientNoise<kBodyLanes>(s.hashes[1], s.key, kBodyStream, s.s * shape.body_ratio,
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
    const float face_amp = drive.face_amplitude;
    auto weight = [face_amp](float face_peak, float x) {
      return std::min(face_amp * face_peak * PositivePart(x), 1.0f);  // all factors >= 0
    };
    out.brow_inner_up = weight(shape.brow_up_peak, brow);
    out.brow_down_left = weight(shape.brow_down_peak, -brow_l);
    out.brow_down_right = weight(shape.brow_down_peak, -brow_r);
    out.mouth_smile_left = weight(shape.smile_peak, mouth_l);
    out.mouth_smile_right = weight(shape.smile_peak, mouth_r);
  }
  return true;
}

}  // namespace enliven::animation
