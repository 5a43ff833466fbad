// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The saccade job's contract, then its statistics, measured from the output gaze only:
// saccades are found in the trajectory, not read from the state. The generator holds the
// gaze exactly still between saccades (no drift or microsaccades), so a saccade is a run
// of frames in which the gaze moves at all. A velocity threshold such as 30 deg/s would
// cut the slow start and end of the minimum-jerk profile (biasing durations short) and
// would miss sub-degree saccades at 30 fps, where one frame is longer than the saccade.
#include "enliven/animation/saccades.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

namespace enliven::animation {
namespace {

constexpr double kDeg = 57.29577951308232;

// Field by field (the struct has padding, which memcmp would read).
bool SameBits(const SaccadeOutput* a, const SaccadeOutput* b, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (std::memcmp(&a[i].yaw_rad, &b[i].yaw_rad, 4) != 0 ||
        std::memcmp(&a[i].pitch_rad, &b[i].pitch_rad, 4) != 0 ||
        std::memcmp(&a[i].velocity_deg_s, &b[i].velocity_deg_s, 4) != 0 ||
        a[i].saccade_count != b[i].saccade_count || a[i].in_saccade != b[i].in_saccade ||
        a[i].look_away != b[i].look_away)
      return false;
  }
  return true;
}

struct Batch {
  SaccadeParams params;
  std::vector<SaccadeDrives> drives = std::vector<SaccadeDrives>(4);
  std::vector<SaccadeState> states;
  std::vector<SaccadeOutput> outputs = std::vector<SaccadeOutput>(4);
  Batch() {
    for (uint64_t i = 0; i < 4; ++i) states.push_back(MakeSaccadeState(i + 1, params));
    for (SaccadeOutput& o : outputs) o.yaw_rad = -1.0f;
  }
  SaccadeJob Job(float dt) {
    SaccadeJob job;
    job.dt = dt;
    job.params = &params;
    job.drives = drives;
    job.states = states;
    job.outputs = outputs;
    return job;
  }
};

TEST(SaccadeJob, RefusesMissingParams) {
  Batch b;
  SaccadeJob job = b.Job(0.016f);
  job.params = nullptr;
  EXPECT_FALSE(job.Validate());
  EXPECT_FALSE(job.Run());
  EXPECT_EQ(b.outputs[0].yaw_rad, -1.0f);
}

TEST(SaccadeJob, RefusesBadDt) {
  Batch b;
  for (float dt :
       {-0.1f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    EXPECT_FALSE(b.Job(dt).Run());
    EXPECT_EQ(b.outputs[0].yaw_rad, -1.0f);
    EXPECT_EQ(b.states[0].until_next, MakeSaccadeState(1, b.params).until_next);
  }
}

TEST(SaccadeJob, RefusesMismatchedSpans) {
  Batch b;
  SaccadeJob job = b.Job(0.016f);
  job.outputs = std::span<SaccadeOutput>(b.outputs.data(), 3);
  EXPECT_FALSE(job.Run());
  job = b.Job(0.016f);
  job.drives = std::span<const SaccadeDrives>(b.drives.data(), 2);
  EXPECT_FALSE(job.Run());
  for (const SaccadeOutput& o : b.outputs) EXPECT_EQ(o.yaw_rad, -1.0f);
  EXPECT_TRUE(b.Job(0.016f).Run());
  EXPECT_NE(b.outputs[0].yaw_rad, -1.0f);
}

TEST(SaccadeJob, EmptyRangeAndZeroDtAreFine) {
  SaccadeParams p;
  SaccadeJob job;
  job.params = &p;
  EXPECT_TRUE(job.Run());
  Batch b;
  EXPECT_TRUE(b.Job(0.0f).Run());
  EXPECT_EQ(b.outputs[0].yaw_rad, 0.0f);
  EXPECT_EQ(b.outputs[0].saccade_count, 0u);
}

// ---------------------------------------------------------------------------------------

double Angle(double y0, double p0, double y1, double p1) {
  const double a = std::sin(0.5 * (p1 - p0)), c = std::sin(0.5 * (y1 - y0));
  return 2.0 * std::asin(std::sqrt(a * a + std::cos(p0) * std::cos(p1) * c * c));
}

struct Detected {
  double amplitude_deg;
  double duration_s;  // (moving frames - 1) * dt: unbiased for a random onset phase
  double onset_s;     // start of the first moving frame
  double dyaw, dpitch;
  bool look_away;
};

struct Recording {
  std::vector<Detected> saccades;
  std::vector<SaccadeOutput> frames;  // every frame, every character interleaved
  double max_yaw = 0.0, max_pitch = -1.0, min_pitch = 1.0;
  double seconds = 0.0;
  int characters = 0;
  bool onset_while_suppressed = false;
  int moving_while_suppressed = 0;
  uint32_t final_count = 0;
};

using SuppressFn = bool (*)(double t);

Recording Record(const SaccadeParams& params, SaccadeDrives drives, float fps, double seconds,
                 int characters = 4, uint64_t seed0 = 1, SuppressFn suppress = nullptr,
                 bool keep_frames = false) {
  Recording r;
  r.seconds = seconds;
  r.characters = characters;
  const auto n = static_cast<size_t>(characters);
  std::vector<SaccadeState> states;
  for (size_t c = 0; c < n; ++c) states.push_back(MakeSaccadeState(seed0 + c, params));
  std::vector<SaccadeDrives> d(n, drives);
  std::vector<SaccadeOutput> out(n), prev(n);
  std::vector<int> moving(n, 0);
  std::vector<SaccadeOutput> start(n);
  std::vector<double> onset(n, 0.0);
  SaccadeJob job;
  job.dt = 1.0f / fps;
  job.params = &params;
  job.drives = d;
  job.states = states;
  job.outputs = out;
  const auto frames = static_cast<long>(seconds * fps);
  for (long f = 0; f < frames; ++f) {
    const double t0 = static_cast<double>(f) / fps;
    const bool sup = suppress != nullptr && suppress(t0);
    for (auto& x : d) x.suppress = sup ? 1.0f : 0.0f;
    EXPECT_TRUE(job.Run());
    for (size_t c = 0; c < n; ++c) {
      const SaccadeOutput& o = out[c];
      if (keep_frames) r.frames.push_back(o);
      r.max_yaw = std::max(r.max_yaw, std::fabs(double{o.yaw_rad}));
      r.max_pitch = std::max(r.max_pitch, double{o.pitch_rad});
      r.min_pitch = std::min(r.min_pitch, double{o.pitch_rad});
      const bool moved = o.yaw_rad != prev[c].yaw_rad || o.pitch_rad != prev[c].pitch_rad;
      if (moved) {
        if (moving[c] == 0) {
          start[c] = prev[c];
          onset[c] = t0;
          if (sup) r.onset_while_suppressed = true;
        }
        if (sup) ++r.moving_while_suppressed;
        ++moving[c];
      } else if (moving[c] > 0) {
        const SaccadeOutput& end = prev[c];
        Detected s;
        s.amplitude_deg =
            kDeg * Angle(start[c].yaw_rad, start[c].pitch_rad, end.yaw_rad, end.pitch_rad);
        s.duration_s = (moving[c] - 1) / double{fps};
        s.onset_s = onset[c];
        s.dyaw = (double{end.yaw_rad} - start[c].yaw_rad) * std::cos(double{end.pitch_rad});
        s.dpitch = double{end.pitch_rad} - start[c].pitch_rad;
        s.look_away = end.look_away != 0;
        r.saccades.push_back(s);
        moving[c] = 0;
      }
      prev[c] = o;
    }
  }
  for (const SaccadeOutput& o : out) r.final_count += o.saccade_count;
  return r;
}

SaccadeParams NoLookAways() {
  SaccadeParams p;
  p.look_away_share = 0.0f;
  return p;
}

// Model CDF of the truncated shifted exponential (what the generator claims to follow).
double ModelCdf(const SaccadeParams& p, double a_deg) {
  const double tau = p.amplitude_decay * kDeg, lo = p.min_amplitude * kDeg;
  const double span = p.max_amplitude * kDeg - lo;
  if (a_deg <= lo) return 0.0;
  return (1.0 - std::exp(-(a_deg - lo) / tau)) / (1.0 - std::exp(-span / tau));
}

double ShareBelow(const std::vector<Detected>& v, double a) {
  double k = 0;
  for (const Detected& s : v) k += s.amplitude_deg < a ? 1 : 0;
  return k / static_cast<double>(v.size());
}

double MeanAmplitude(const std::vector<Detected>& v) {
  double m = 0;
  for (const Detected& s : v) m += s.amplitude_deg;
  return m / static_cast<double>(v.size());
}

TEST(SaccadeStats, AmplitudesFollowEyesAlive) {
  const SaccadeParams p = NoLookAways();
  const Recording r = Record(p, {}, 144.0f, 1500.0);
  ASSERT_GT(r.saccades.size(), 4000u);
  const double model_mean = SaccadeMeanAmplitude(p) * kDeg;
  const double mean = MeanAmplitude(r.saccades);
  std::printf("saccades %zu, mean amplitude %.3f deg (model %.3f)\n", r.saccades.size(), mean,
              model_mean);
  EXPECT_NEAR(mean, model_mean, 0.15 * model_mean);
  for (double a : {5.0, 10.0, 15.0}) {
    const double got = ShareBelow(r.saccades, a), want = ModelCdf(p, a);
    std::printf("share < %2.0f deg: %.3f (model %.3f)\n", a, got, want);
    EXPECT_NEAR(got, want, 0.15 * want);
  }
  // The truncation holds: nothing above the max (plus rounding).
  for (const Detected& s : r.saccades) EXPECT_LE(s.amplitude_deg, 25.01);
}

// The detector of the brief, a 30 deg/s velocity threshold on the frame-to-frame gaze at
// 144 fps: it misses the smallest saccades (a 0.5 deg one peaks near 36 deg/s), so its
// statistics sit slightly above the model's but still within 15 %.
TEST(SaccadeStats, VelocityThresholdDetectorAgrees) {
  const SaccadeParams p = NoLookAways();
  const float fps = 144.0f;
  SaccadeDrives d;
  std::vector<SaccadeState> states = {MakeSaccadeState(21, p), MakeSaccadeState(22, p)};
  std::vector<SaccadeDrives> drives(2, d);
  std::vector<SaccadeOutput> out(2), prev(2), start(2);
  std::vector<bool> fast(2, false);
  std::vector<double> amplitudes;
  SaccadeJob job;
  job.dt = 1.0f / fps;
  job.params = &p;
  job.drives = drives;
  job.states = states;
  job.outputs = out;
  for (long f = 0; f < static_cast<long>(1500 * fps); ++f) {
    ASSERT_TRUE(job.Run());
    for (size_t c = 0; c < 2; ++c) {
      const double speed =
          kDeg * Angle(prev[c].yaw_rad, prev[c].pitch_rad, out[c].yaw_rad, out[c].pitch_rad) * fps;
      if (!fast[c] && speed > 30.0) {
        fast[c] = true;
        start[c] = prev[c];
      } else if (fast[c] && speed <= 30.0) {
        fast[c] = false;
        amplitudes.push_back(
            kDeg * Angle(start[c].yaw_rad, start[c].pitch_rad, out[c].yaw_rad, out[c].pitch_rad));
      }
      prev[c] = out[c];
    }
  }
  ASSERT_GT(amplitudes.size(), 2500u);
  double mean = 0, below5 = 0;
  for (double a : amplitudes) {
    mean += a;
    below5 += a < 5.0 ? 1 : 0;
  }
  mean /= static_cast<double>(amplitudes.size());
  below5 /= static_cast<double>(amplitudes.size());
  std::printf("30 deg/s detector: %zu saccades, mean %.3f deg, share < 5 deg %.3f\n",
              amplitudes.size(), mean, below5);
  const double model_mean = SaccadeMeanAmplitude(p) * kDeg;
  EXPECT_NEAR(mean, model_mean, 0.15 * model_mean);
  EXPECT_NEAR(below5, ModelCdf(p, 5.0), 0.15 * ModelCdf(p, 5.0));
}

TEST(SaccadeStats, DurationsFollowTheMainSequence) {
  const SaccadeParams p = NoLookAways();
  const Recording r = Record(p, {}, 144.0f, 1500.0);
  // Least squares D = d0 + k A.
  double n = 0, sa = 0, sd = 0, saa = 0, sad = 0;
  for (const Detected& s : r.saccades) {
    n += 1;
    sa += s.amplitude_deg;
    sd += s.duration_s;
    saa += s.amplitude_deg * s.amplitude_deg;
    sad += s.amplitude_deg * s.duration_s;
  }
  const double k = (n * sad - sa * sd) / (n * saa - sa * sa);
  const double d0 = (sd - k * sa) / n;
  std::printf("fit: D = %.2f ms + %.3f ms/deg (model 25 + 2.4)\n", d0 * 1e3, k * 1e3);
  EXPECT_NEAR(k, 0.0024, 0.15 * 0.0024);
  EXPECT_NEAR(d0, 0.025, 0.15 * 0.025);
  // Binned means against the line, too.
  for (double lo : {0.0, 5.0, 10.0, 15.0}) {
    double m = 0, a = 0, c = 0;
    for (const Detected& s : r.saccades) {
      if (s.amplitude_deg < lo || s.amplitude_deg >= lo + 5.0) continue;
      m += s.duration_s;
      a += s.amplitude_deg;
      c += 1;
    }
    ASSERT_GT(c, 50);
    const double want = 0.025 + 0.0024 * a / c;
    EXPECT_NEAR(m / c, want, 0.15 * want) << "bin " << lo;
  }
}

TEST(SaccadeStats, DirectionsAreMostlyHorizontalAndVertical) {
  const SaccadeParams p = NoLookAways();
  const Recording r = Record(p, {}, 144.0f, 1000.0);
  double bins[8] = {};
  for (const Detected& s : r.saccades) {
    double a = std::atan2(s.dpitch, s.dyaw) * kDeg;  // 0 = +yaw (left), 90 = up
    if (a < 0) a += 360.0;
    bins[static_cast<int>(std::floor((a + 22.5) / 45.0)) % 8] += 1;
  }
  const auto total = static_cast<double>(r.saccades.size());
  const double cardinal = (bins[0] + bins[2] + bins[4] + bins[6]) / total;
  std::printf("shares: L %.3f UL %.3f U %.3f UR %.3f R %.3f DR %.3f D %.3f DL %.3f\n",
              bins[0] / total, bins[1] / total, bins[2] / total, bins[3] / total, bins[4] / total,
              bins[5] / total, bins[6] / total, bins[7] / total);
  EXPECT_GT(cardinal, 0.60);
  EXPECT_NEAR(cardinal, 0.71, 0.05);  // Eyes Alive: 20 + 18 + 17 + 16 %
  for (int c = 0; c < 8; c += 2)
    for (int g = 1; g < 8; g += 2) EXPECT_GT(bins[c], bins[g]) << c << " vs " << g;
  // Horizontal left/right near even (mirroring at the yaw limits keeps them symmetric).
  EXPECT_NEAR(bins[0] / total, 0.165, 0.03);
  EXPECT_NEAR(bins[4] / total, 0.165, 0.03);
}

TEST(SaccadeStats, GazeStaysInTheComfortableRange) {
  const SaccadeParams p = NoLookAways();
  SaccadeDrives big;
  big.amplitude_scale = 2.0f;  // the hardest case for the range
  for (const SaccadeDrives& d : {SaccadeDrives{}, big}) {
    const Recording r = Record(p, d, 60.0f, 600.0);
    EXPECT_LE(r.max_yaw, p.yaw_limit + 1e-6);
    EXPECT_LE(r.max_pitch, p.pitch_up_limit + 1e-6);
    EXPECT_GE(r.min_pitch, -p.pitch_down_limit - 1e-6);
    // And it does use the range rather than sitting in the middle.
    EXPECT_GT(r.max_yaw, 0.8 * p.yaw_limit);
  }
}

TEST(SaccadeStats, RateFollowsTheDrive) {
  const SaccadeParams p = NoLookAways();
  for (float rate : {20.0f, 60.0f, 150.0f}) {
    SaccadeDrives d;
    d.saccades_per_min = rate;
    const Recording r = Record(p, d, 60.0f, 300.0);
    const double per_min = static_cast<double>(r.saccades.size()) / (r.seconds / 60.0) / 4.0;
    std::printf("drive %.0f/min: measured %.1f/min\n", double{rate}, per_min);
    EXPECT_NEAR(per_min, rate, 0.1 * rate);
  }
  SaccadeDrives off;
  off.saccades_per_min = 0.0f;
  EXPECT_EQ(Record(p, off, 60.0f, 60.0).saccades.size(), 0u);
}

// A saccade is scheduled at the rate in force; a new rate reschedules it, keeping the part
// of the fixation already counted. A rate switched between 30 and 90/min every 0.7 s
// (shorter than most fixations at 30/min) must give the onset rate of its two mean
// fixations: fixations use up one mean fixation each at 1/f1 or 1/f2 per second, half
// the time each, while the eyes are not in a saccade. (A schedule that restarted the
// fixation at each change would give far fewer saccades.)
TEST(SaccadeStats, ARateThatKeepsChangingGivesTheRateOfItsMeanFixations) {
  const SaccadeParams p = NoLookAways();
  constexpr int kCharacters = 4;
  std::vector<SaccadeDrives> drives(kCharacters);
  std::vector<SaccadeState> states;
  for (uint64_t c = 0; c < kCharacters; ++c) states.push_back(MakeSaccadeState(70 + c, p));
  std::vector<SaccadeOutput> out(kCharacters);
  const float rates[2] = {30.0f, 90.0f};
  const double minutes = 40.0;
  const int frames = static_cast<int>(minutes * 60.0 * 60.0);
  for (int f = 0; f < frames; ++f) {
    for (SaccadeDrives& d : drives) d.saccades_per_min = rates[(f / 42) % 2];
    ASSERT_TRUE((SaccadeJob{1.0f / 60.0f, &p, drives, states, out}).Run());
  }
  double onsets = 0.0;
  for (const SaccadeOutput& o : out) onsets += o.saccade_count;
  const double per_min = onsets / kCharacters / minutes;
  const double saccade_s = SaccadeDuration(p, SaccadeMeanAmplitude(p));
  double used_per_s = 0.0;  // mean fixations used up per second of fixating
  for (float r : rates)
    used_per_s += 0.5 / std::max(60.0 / r - saccade_s, double{p.min_fixation_s});
  const double want = 60.0 * used_per_s / (1.0 + used_per_s * saccade_s);
  std::printf("switching rate: measured %.1f/min, model %.1f/min\n", per_min, want);
  EXPECT_NEAR(per_min, want, 0.07 * want);
}

TEST(SaccadeStats, AmplitudeScaleScalesAmplitudes) {
  const SaccadeParams p = NoLookAways();
  SaccadeDrives half;
  half.amplitude_scale = 0.5f;
  const double full = MeanAmplitude(Record(p, {}, 60.0f, 400.0).saccades);
  const double scaled = MeanAmplitude(Record(p, half, 60.0f, 400.0).saccades);
  EXPECT_NEAR(scaled / full, 0.5, 0.05);
}

TEST(SaccadeStats, SameStatisticsAt30And144Fps) {
  const SaccadeParams p = NoLookAways();
  const Recording a = Record(p, {}, 30.0f, 900.0);
  const Recording b = Record(p, {}, 144.0f, 900.0);
  const auto na = static_cast<double>(a.saccades.size());
  const auto nb = static_cast<double>(b.saccades.size());
  std::printf("30 fps: %zu saccades, mean %.3f deg; 144 fps: %zu, mean %.3f deg\n",
              a.saccades.size(), MeanAmplitude(a.saccades), b.saccades.size(),
              MeanAmplitude(b.saccades));
  EXPECT_NEAR(na / nb, 1.0, 0.01);
  EXPECT_NEAR(MeanAmplitude(a.saccades) / MeanAmplitude(b.saccades), 1.0, 0.02);
  for (double x : {2.0, 5.0, 10.0})
    EXPECT_NEAR(ShareBelow(a.saccades, x), ShareBelow(b.saccades, x), 0.01);
  double da = 0, db = 0;
  for (const Detected& s : a.saccades) da += s.duration_s;
  for (const Detected& s : b.saccades) db += s.duration_s;
  EXPECT_NEAR((da / na) / (db / nb), 1.0, 0.05);
}

bool SuppressHalfTheTime(double t) { return std::fmod(t, 10.0) >= 5.0; }

TEST(SaccadeStats, NoSaccadeStartsWhileSuppressed) {
  const SaccadeParams p;  // look-aways on: they are suppressed too
  const Recording r = Record(p, {}, 144.0f, 600.0, 4, 7, SuppressHalfTheTime);
  EXPECT_FALSE(r.onset_while_suppressed);
  // Saccades in flight when the target appeared finished (moving frames under suppress).
  EXPECT_GT(r.moving_while_suppressed, 0);
  // And the wander resumes: about half the saccades of an unsuppressed run.
  const double per_min = static_cast<double>(r.saccades.size()) / 10.0 / 4.0;
  EXPECT_NEAR(per_min, 30.0, 6.0);
}

TEST(SaccadeStats, LookAwaysAreOccasionalLargeAndFlagged) {
  const SaccadeParams p;
  const Recording r = Record(p, {}, 60.0f, 1200.0);
  double away = 0, away_amp = 0;
  for (const Detected& s : r.saccades) {
    if (!s.look_away) continue;
    away += 1;
    away_amp += s.amplitude_deg;
  }
  const double share = away / static_cast<double>(r.saccades.size());
  std::printf("look-aways: share %.3f, mean amplitude %.1f deg\n", share, away_amp / away);
  EXPECT_NEAR(share, p.look_away_share, 0.015);
  EXPECT_GT(away_amp / away, 20.0);  // drawn in 20..40, shortened only at the range edge
  EXPECT_LE(r.max_yaw, p.look_away_yaw_limit + 1e-6);
  EXPECT_LE(r.max_pitch, p.look_away_pitch_up_limit + 1e-6);
  EXPECT_GE(r.min_pitch, -p.look_away_pitch_down_limit - 1e-6);
}

TEST(SaccadeStats, VelocityOutputFollowsTheProfile) {
  const SaccadeParams p = NoLookAways();
  const Recording r = Record(p, {}, 500.0f, 60.0, 1, 3, nullptr, true);
  float peak = 0.0f;
  for (const SaccadeOutput& o : r.frames) {
    if (!o.in_saccade) {
      EXPECT_EQ(o.velocity_deg_s, 0.0f);
    }
    peak = std::max(peak, o.velocity_deg_s);
  }
  // Minimum jerk peaks at 1.875 A / D; a 25 deg saccade (85 ms) at ~550 deg/s.
  EXPECT_GT(peak, 100.0f);
  EXPECT_LT(peak, 600.0f);
}

TEST(SaccadeDeterminism, SameSeedSameBitsOtherSeedsDiffer) {
  const SaccadeParams p;
  const Recording a = Record(p, {}, 60.0f, 120.0, 4, 11, nullptr, true);
  const Recording b = Record(p, {}, 60.0f, 120.0, 4, 11, nullptr, true);
  const Recording c = Record(p, {}, 60.0f, 120.0, 4, 12, nullptr, true);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  EXPECT_TRUE(SameBits(a.frames.data(), b.frames.data(), a.frames.size()));
  size_t differ = 0;
  for (size_t i = 0; i < a.frames.size(); ++i)
    differ += a.frames[i].yaw_rad != c.frames[i].yaw_rad ? 1 : 0;
  EXPECT_GT(differ, a.frames.size() / 2);
}

TEST(SaccadeDeterminism, NanDrivesTakeTheDefaults) {
  const SaccadeParams p;
  SaccadeDrives nan;
  nan.saccades_per_min = std::numeric_limits<float>::quiet_NaN();
  nan.amplitude_scale = std::numeric_limits<float>::quiet_NaN();
  const Recording a = Record(p, {}, 60.0f, 60.0, 2, 5, nullptr, true);
  const Recording b = Record(p, nan, 60.0f, 60.0, 2, 5, nullptr, true);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  EXPECT_TRUE(SameBits(a.frames.data(), b.frames.data(), a.frames.size()));
}

TEST(SaccadeDeterminism, LongFrameIsCappedAtMaxStep) {
  // A 1 s hitch advances 0.1 s: exactly what one 0.1 s step does.
  Batch a, b;
  EXPECT_TRUE(a.Job(1.0f).Run());
  EXPECT_TRUE(b.Job(kSaccadeMaxStep).Run());
  EXPECT_TRUE(SameBits(a.outputs.data(), b.outputs.data(), 4));
}

}  // namespace
}  // namespace enliven::animation
