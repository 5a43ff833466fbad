// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Procedural breathing: the breastbone swells, the chest extends a little and the shoulders
// rise on each inhale. One BreathingState per character, in a flat array the caller owns;
// BreathingJob advances any contiguous range of them. Numbers are from
// shared/HUMAN_DATA.md section 4 (and 9 for the formula this replaces).
//
// Why not the classic `scale = sin(DEG2RAD(frame * 1.2)) / 4 + 1.25`:
// - it counts frames, so its rate depends on the frame rate: 1.2 deg/frame is a 300-frame
//   period, 10 s at 30 fps = 6 breaths/min (half the resting 13.2/min), 12/min only at 60 fps
//   and 29/min at 144 fps;
// - it swings the scale between 1.0 and 1.5, a 50 % chest; the real rib cage moves 3-5 mm
//   (De Groote 1997), a few percent of a chest;
// - a sine spends as long breathing in as out, while people breathe in faster (TI/TT 0.37);
// - every breath is identical, where real ones vary by ~10 % and a sigh comes every ~6 min.
// Here a time-based phase drives an asymmetric waveform, redrawn each breath.

#include <cstdint>
#include <span>

#include "enliven/animation/random.h"

namespace enliven::animation {

/// Shape of the breathing. Defaults follow HUMAN_DATA section 4.
struct BreathingParams {
  /// Inspiratory time / total cycle time. Front Physiol 2019 (PMC6549521): TI 1.7 s of a
  /// 4.6 s cycle, TI/TT 0.37, I:E about 1:1.65. [Limit: 0.2..0.8]
  float inspiratory_fraction = 0.37f;
  /// Breath-to-breath coefficient of variation of the cycle period (same paper: 0.10).
  float period_cv = 0.10f;
  /// Breath-to-breath coefficient of variation of the tidal volume (same paper: 0.15).
  float depth_cv = 0.15f;
  /// Sighs (breaths of >= 2x tidal volume) per hour at rest: 9-10/h (HUMAN_DATA 4). The
  /// mood layer raises it for boredom or relief (13.7/h watching TV, 19.3/h reading).
  float sighs_per_hour = 9.5f;
  /// Volume of a sigh relative to a mean tidal breath, drawn per sigh in [min, max].
  float sigh_depth_min = 2.0f;
  float sigh_depth_max = 2.5f;
  /// A sigh takes this many ordinary periods (a deep breath is a slow breath).
  float sigh_period_scale = 1.5f;
  /// Breastbone bone scale gain (x lateral, y vertical, z forward) for a mean tidal breath
  /// at depth 1, in bone space: z +4 %, y +1.5 %, x +1 %. Skin bound 0.1-0.2 m in front
  /// of the bone then moves 4-8 mm forward: visible on a game character, and the same
  /// order as the 3-5 mm ventral and 1-2 mm lateral rib cage motion of De Groote 1997.
  float breastbone_scale_gain[3] = {0.010f, 0.015f, 0.040f};
  /// Chest extension at the peak of a mean tidal breath: ~1 degree (the sternum lifts as
  /// the ribs rotate up). Written to BreathingOutput::chest_pitch_rad with the sign of an
  /// extension in a +Y up, +Z forward rig (negative about +X).
  float chest_extension_rad = 0.0174533f;
  /// Shoulder raise at the peak of a mean tidal breath: 3 mm (rib cage 3-5 mm cranial,
  /// De Groote 1997), in metres along the shoulder's parent +Y.
  float shoulder_lift_m = 0.003f;
  /// Time constant with which the depth drive is followed, so that a changed depth
  /// swells or settles the chest instead of popping it.
  float depth_response_s = 0.5f;
};

/// Per-frame inputs that the mood layer (or the game) sets per character.
struct BreathingDrives {
  /// Mean breaths per minute. Rest 13.2/min (Front Physiol 2019); maximal exercise 36+-9
  /// (Blackie 1991). Changing it never makes the phase jump. [Limit: 4..40]
  float rate_per_min = 13.2f;
  /// Multiplies every amplitude (a deeper or shallower breath). [Limit: 0..3]
  float depth = 1.0f;
};

/// Persistent per-character breathing state. Plain data: copy it to snapshot a character.
struct BreathingState {
  Random rng;
  /// Phase in the current breath in [0, 1), 0 = start of inhalation. A double, so that a
  /// 1 ms step still advances it exactly enough after days of play.
  double phase = 0.0;
  /// This breath's period in units of the mean period 60 / rate (jitter, sigh).
  float period_scale = 1.0f;
  /// This breath's volume in units of the mean tidal volume (jitter, sigh).
  float depth_scale = 1.0f;
  /// Smoothed depth drive (negative until the first Run, which snaps to the drive).
  float depth = -1.0f;
  /// Effective rate of the current breath at the last Run, breaths per minute.
  float rate_per_min = 13.2f;
  uint32_t sigh = 0;          ///< 1 while the current breath is a sigh.
  uint32_t breath_count = 0;  ///< Breaths started so far (wraps).
  uint32_t sigh_count = 0;    ///< Sighs started so far (wraps).
};

/// One character's breathing pose offsets for this frame.
struct BreathingOutput {
  float breastbone_scale[3] = {1.0f, 1.0f, 1.0f};  ///< x, y, z scale of the breastbone
                                                   ///< bone, 1 at rest (end of exhale).
  float chest_pitch_rad = 0.0f;  ///< Chest rotation about X in parent space; negative =
                                 ///< extension (sternum up) in a +Y up, +Z forward rig.
  float shoulder_lift_m = 0.0f;  ///< Raise of both shoulders along parent +Y, metres.
  float phase = 0.0f;            ///< [0, 1), 0 = start of inhalation.
  float rate_per_min = 0.0f;     ///< Effective rate of this breath, with its jitter.
  float lung = 0.0f;             ///< Waveform in [0, 1] (0 empty, 1 end of inhale),
                                 ///< before depth; a sigh's extra volume is in the pose.
};

/// Initial state for a character: its own stream, a random phase (so that a crowd created
/// together does not breathe in step) and a first breath drawn like any other.
BreathingState MakeBreathingState(uint64_t seed, const BreathingParams& params);

/// Where a character is in its breathing, for the API (the same values as the last output).
struct BreathingCycle {
  float phase = 0.0f;         ///< [0, 1), 0 = start of inhalation.
  float rate_per_min = 0.0f;  ///< Effective rate of the current breath.
  bool sigh = false;          ///< The current breath is a sigh.
};
BreathingCycle CurrentBreathingCycle(const BreathingState& state);

/// The longest step the controller integrates at once. A longer frame (a hitch) advances
/// the breath by this much only, so a stall never skips a breath in one frame.
inline constexpr float kBreathingMaxStep = 0.1f;

/// Advances `states` by `dt` and writes one BreathingOutput per state.
struct BreathingJob {
  float dt = 0.0f;                          ///< Seconds. [Limit: >= 0, finite]
  const BreathingParams* params = nullptr;  ///< Shared by the range.
  std::span<const BreathingDrives> drives;  ///< One per state.
  std::span<BreathingState> states;
  std::span<BreathingOutput> outputs;  ///< One per state.

  bool Validate() const;
  /// Returns false (and does nothing) when Validate() fails. Never allocates.
  bool Run() const;
};

/// Lung volume in [0, 1] at `phase` in [0, 1): a half-cosine rise over the inspiratory
/// fraction and a half-cosine fall over the rest. Both halves have zero slope at the
/// peak and at the trough, so the curve is C1 everywhere (exposed for tests and tools).
float BreathingWaveform(float phase, float inspiratory_fraction);

}  // namespace enliven::animation
