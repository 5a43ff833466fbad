// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Saccadic gaze wander: with no attention target the eyes jump between fixations as
// people's do. Eyes only (the head and the look-at come later; a look-away saccade is
// flagged so a head controller can follow it). One SaccadeState per character, in a flat
// array the caller owns; SaccadeJob advances any contiguous range of them.
//
// Gaze is a yaw/pitch offset from straight ahead in the eyes' neutral (head) space, the
// same convention as look_at.h: yaw > 0 towards the character's left, pitch > 0 up.
//
// Model (numbers from shared/HUMAN_DATA.md sections 2-3):
// - Amplitude: Eyes Alive (Lee, Badler & Badler 2002) P(A) ~ exp(-A / 6.9 deg), sampled by
//   inverse CDF on [min, max] (truncated exactly, not clamped).
// - Direction: 8 bins with Eyes Alive's shares (normalised), plus uniform jitter in a bin.
// - Duration: the main sequence D = d0 + k A (Eyes Alive: 25 ms + 2.4 ms/deg), with a
//   minimum-jerk position profile 10s^3 - 15s^4 + 6s^5 (peak speed 1.875 A / D).
// - Fixation: log-normal, mean from the `saccades_per_min` drive, CV `fixation_cv`.
// - Range: the displacement is a great-circle step of amplitude A from the current gaze.
//   A component that would leave the comfortable range is mirrored (the yaw and/or pitch
//   part of the direction flips), which keeps the amplitude; what still lies outside is
//   clamped to the range (rare: only large vertical steps in the 35 deg pitch band). The
//   amplitude used for the duration is the one actually travelled.
// Onsets are placed inside the step where they fall, and every draw happens at an event,
// never per frame: the same seed gives the same saccades at any frame rate.

#include <cstdint>
#include <span>

#include "enliven/animation/random.h"

namespace enliven::animation {

inline constexpr float kSaccadeDegToRad = 0.017453292519943295f;

/// Direction bins, in SaccadeParams::direction_share order (character's own left/right).
enum class SaccadeDirection : uint8_t {
  kLeft = 0,  ///< +yaw
  kUpLeft,
  kUp,  ///< +pitch
  kUpRight,
  kRight,  ///< -yaw
  kDownRight,
  kDown,  ///< -pitch
  kDownLeft,
};

/// Shape of the wander. Shared by a range of characters. Angles in radians.
struct SaccadeParams {
  /// Decay of the amplitude distribution exp(-A / decay) (Eyes Alive: 6.9 deg [S]).
  float amplitude_decay = 6.9f * kSaccadeDegToRad;
  /// Smallest wander saccade. Below ~0.5 deg lie fixational movements (microsaccades
  /// are <~1 deg, HUMAN_DATA 2), which this controller does not model. [Limit: >= 0]
  float min_amplitude = 0.5f * kSaccadeDegToRad;
  /// Largest wander saccade (the truncation of the exponential). Freedman & Sparks: shifts
  /// < 20 deg need no head; 25 deg keeps the eyes alone. [Limit: > min_amplitude]
  float max_amplitude = 25.0f * kSaccadeDegToRad;
  /// Shares of the 8 direction bins, in SaccadeDirection order; normalised at use. Eyes
  /// Alive [S]: down ~20, up 18, left 17, right 16 %, diagonals 6-8 % each (here the
  /// remaining 29 % split evenly). SmartBody's bins agree (right 15.54, up 17.69, down
  /// 20.38 %, PRIOR_ART [SB]).
  float direction_share[8] = {17.0f, 7.25f, 18.0f, 7.25f, 16.0f, 7.25f, 20.0f, 7.25f};
  /// Uniform jitter of the direction inside its bin, +-this. [Limit: 0..22.5 deg]
  float direction_jitter = 5.0f * kSaccadeDegToRad;
  /// Main sequence D = duration_base_s + duration_per_rad_s * A (Eyes Alive: 25 ms +
  /// 2.4 ms/deg [S]; the literature range is 20-30 ms + 2-2.7 ms/deg).
  float duration_base_s = 0.025f;                         ///< [Limit: >= 0.001 s]
  float duration_per_rad_s = 0.0024f / kSaccadeDegToRad;  ///< [Limit: >= 0]
  /// CV of the log-normal fixation (judgement: intervals in idle gaze are clearly
  /// variable; blink intervals have CV ~0.6). [Limit: 0..2]
  float fixation_cv = 0.5f;
  /// No fixation is shorter (the saccadic refractory period). [Limit: >= 0.01 s]
  float min_fixation_s = 0.1f;
  /// Comfortable wander range. Inside LaValle's comfortable eye range (yaw +-35, pitch
  /// +20/-25 deg, HUMAN_DATA 3) with a margin for the look-at to add to.
  float yaw_limit = 25.0f * kSaccadeDegToRad;         ///< +-this. [Limit: > 0]
  float pitch_up_limit = 15.0f * kSaccadeDegToRad;    ///< [Limit: > 0]
  float pitch_down_limit = 20.0f * kSaccadeDegToRad;  ///< Magnitude. [Limit: > 0]
  /// Share of saccades that are look-aways: a larger shift that would bring the head
  /// (judgement: an occasional event, ~1 in 20 saccades, ~3 per minute at the defaults).
  float look_away_share = 0.05f;                             ///< [Limit: 0..1]
  float look_away_min_amplitude = 20.0f * kSaccadeDegToRad;  ///< Drawn uniformly in
  float look_away_max_amplitude = 40.0f * kSaccadeDegToRad;  ///< [min, max].
  /// Range of a look-away (the eye-in-head target the head later shares; the oculomotor
  /// range is +-55 deg, Guitton & Volle 1987).
  float look_away_yaw_limit = 45.0f * kSaccadeDegToRad;
  float look_away_pitch_up_limit = 20.0f * kSaccadeDegToRad;
  float look_away_pitch_down_limit = 25.0f * kSaccadeDegToRad;
};

/// Per-frame inputs that the mood layer (or the game) sets per character. A NaN drive
/// takes its default.
struct SaccadeDrives {
  /// Mean saccades per minute (onset to onset). Default 60: one every ~1 s, a judgement
  /// for idle conversational gaze between Eyes Alive's aversion bouts (0.43-0.93 s) and
  /// its mutual-gaze bouts (3.1-7.9 s); 3-4/s (180-240) is reading or scanning
  /// (Richardson & Spivey 2004). [Limit: 0..240]
  float saccades_per_min = 60.0f;
  /// Multiplies every wander amplitude (not look-aways). [Limit: 0..2]
  float amplitude_scale = 1.0f;
  /// 1 while an attention target exists: no new saccade starts (a saccade in flight
  /// finishes) and the fixation clock stops. >= 0.5 counts as 1. [Limit: 0..1]
  float suppress = 0.0f;
};

/// Persistent per-character saccade state. Plain data: copy it to snapshot a character.
///
/// Saccades are events scheduled on the controller's own clock: the state keeps when the
/// current saccade started and when the next one is due, not a countdown rewritten every
/// frame. During a fixation a frame advances the clock and compares it with the next
/// onset; only a new rate (or suppression) reschedules it.
struct SaccadeState {
  Random rng;
  double clock = 0.0;    ///< Seconds this state has run (its steps' sum).
  double started = 0.0;  ///< Clock at the current (or last) saccade's onset.
  /// Clock of the next onset: +inf during a saccade and while the fixation clock stops.
  double next_at = 0.0;
  /// Fixation left in mean fixations (so a rate change is smooth), as counted when the
  /// fixation was drawn or last rescheduled (floats: they change only at those events).
  float until_next = 1.0f;
  /// Mean fixation, s, that next_at was scheduled with: 0 while the clock stops
  /// (suppressed, rate 0), < 0 before the first Run.
  float mean_fixation_s = -1.0f;
  float duration_s = 0.0f;  ///< Of the current (or last) saccade.
  float amplitude = 0.0f;   ///< Great-circle angle of the current (or last) saccade, rad.
  float from_yaw = 0.0f;    ///< Gaze where the current saccade started (or the fixation).
  float from_pitch = 0.0f;
  float to_yaw = 0.0f;  ///< Where it lands (equal to from_* when fixating).
  float to_pitch = 0.0f;
  uint32_t saccade_count = 0;  ///< Saccades started so far (wraps).
  uint8_t in_saccade = 0;
  uint8_t look_away = 0;  ///< The last saccade was a look-away.
};

/// One character's gaze for this frame.
struct SaccadeOutput {
  float yaw_rad = 0.0f;         ///< Gaze offset from straight ahead, head space (+ = left).
  float pitch_rad = 0.0f;       ///< (+ = up).
  float velocity_deg_s = 0.0f;  ///< Angular speed of the gaze at the end of the step.
  uint32_t saccade_count = 0;   ///< Saccades started so far (wraps).
  uint8_t in_saccade = 0;       ///< A saccade is in flight at the end of the step.
  /// The most recent saccade was a look-away; stays 1 during the fixation after it, until
  /// the next saccade starts (a head controller follows while it is 1).
  uint8_t look_away = 0;
};

/// Initial state: straight ahead, its own stream (0x5ACC), and a first fixation drawn and
/// uniformly thinned so that a crowd created together does not saccade together.
SaccadeState MakeSaccadeState(uint64_t seed, const SaccadeParams& params);

/// The longest step integrated at once (a hitch does not catch up missed saccades).
inline constexpr float kSaccadeMaxStep = 0.1f;

/// Advances `states` by `dt` and writes one SaccadeOutput per state.
struct SaccadeJob {
  float dt = 0.0f;                        ///< Seconds. [Limit: >= 0, finite]
  const SaccadeParams* params = nullptr;  ///< Shared by the range.
  std::span<const SaccadeDrives> drives;  ///< One per state.
  std::span<SaccadeState> states;
  std::span<SaccadeOutput> outputs;  ///< One per state.

  bool Validate() const;
  /// Returns false (and does nothing) when Validate() fails. Never allocates or throws.
  bool Run() const;
};

/// Main-sequence duration of a saccade of amplitude `amplitude` rad (exposed for tests).
float SaccadeDuration(const SaccadeParams& params, float amplitude);

/// Mean of the truncated amplitude distribution on [min_amplitude, max_amplitude], rad.
float SaccadeMeanAmplitude(const SaccadeParams& params);

}  // namespace enliven::animation
