// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The character's affect: what the AI asked for (AffectTargets) and the smoothed state
// the face and body read (AffectState). The AI may set targets at any time and jump them
// anywhere; AffectJob moves the state towards them with first-order dynamics, so nothing
// pops. Numbers are from shared/HUMAN_DATA.md section 6 where it has them, and marked as
// judgement where it does not.

#include <cstdint>
#include <span>
#include <string_view>

namespace enliven::mood {

enum class Emotion : uint8_t {
  kJoy,
  kSadness,
  kAnger,
  kFear,
  kSurprise,
  kDisgust,
  kContempt,
  kRelief,
  kCount
};
inline constexpr int kEmotionCount = static_cast<int>(Emotion::kCount);

/// "joy", "sadness", "anger", "fear", "surprise", "disgust", "contempt", "relief";
/// "unknown" for anything else.
const char* EmotionName(Emotion emotion);
/// Case-insensitive inverse of EmotionName. Returns false (and leaves `out`) if unknown.
bool EmotionFromName(std::string_view name, Emotion* out);

/// Each emotion's place in PAD space (pleasure, arousal, dominance), in [-1, 1].
inline constexpr float kEmotionPad[kEmotionCount][3] = {
    {0.40f, 0.20f, 0.10f},     // joy: ALMA Table 2 "joy" (Gebhard 2005).
    {-0.63f, -0.27f, -0.33f},  // sadness: Russell & Mehrabian 1977 "sad" (P, A as in
                               // HUMAN_DATA 6; D from R&M's table, not in HUMAN_DATA).
    {-0.51f, 0.59f, 0.25f},    // anger: ALMA Table 2.
    {-0.64f, 0.60f, -0.43f},   // fear: ALMA Table 2.
    {0.40f, 0.67f, -0.13f},    // surprise: R&M 1977 "surprised" (D from R&M, as sadness).
    {-0.60f, 0.35f, 0.11f},    // disgust: R&M 1977 "disgust" (D from R&M, as sadness).
    // contempt: judgement; neither table lists it. The values are ALMA Table 2's
    // "reproach" (as recalled, not in HUMAN_DATA: check against the paper), which lies in
    // ALMA's -,-,+ "disdainful" octant: displeased, calm, superior, as contempt looks.
    {-0.30f, -0.10f, 0.40f},
    {0.20f, -0.30f, 0.40f},  // relief: ALMA Table 2.
};

/// What the AI set for one character. Out-of-range values are clamped; a NaN field
/// means "keep the current value" (the smoothed state stops where it is).
struct AffectTargets {
  float fatigue = 0.0f;    ///< 0 rested, 1 exhausted. [Limit: 0..1]
  float pain = 0.0f;       ///< 0 none, 1 worst (PSPI 16 of 16, HUMAN_DATA 5). [Limit: 0..1]
  float pleasure = 0.0f;   ///< Mood P. [Limit: -1..1]
  float arousal = 0.0f;    ///< Mood A. [Limit: -1..1]
  float dominance = 0.0f;  ///< Mood D. [Limit: -1..1]
  float emotion[kEmotionCount] = {};  ///< Intensity, by Emotion. [Limit: 0..1]
};

/// The smoothed affect of one character, written by AffectJob. Plain data.
struct AffectState {
  float fatigue = 0.0f;               ///< [0, 1]
  float pain = 0.0f;                  ///< [0, 1]
  float pleasure = 0.0f;              ///< Mood P, [-1, 1].
  float arousal = 0.0f;               ///< Mood A, [-1, 1].
  float dominance = 0.0f;             ///< Mood D, [-1, 1].
  float emotion[kEmotionCount] = {};  ///< Intensity, by Emotion, [0, 1].
  /// What the curves read: effective = clamp(mood + sum_e emotion[e] * kEmotionPad[e],
  /// -1, 1) per axis, from the smoothed values. Emotions push the mood (ALMA's layering)
  /// while they last; the sum saturates rather than normalises, so two emotions pulling
  /// the same way read stronger than one.
  float effective_pleasure = 0.0f;
  float effective_arousal = 0.0f;
  float effective_dominance = 0.0f;
};

/// The dynamics. Each value follows x += (target - x) * (1 - exp(-dt / tau)), with the
/// rise tau when target > x and the fall tau otherwise: exact for a held target, so the
/// trajectory does not depend on the frame rate. A step is then limited to max_speed * dt.
/// Where the step rounds away (in float a lag stalls short of its target: 1e-4 short for
/// fatigue at 60 fps) the value goes the rest of the way, still within max_speed * dt, so
/// it arrives and the character can be seen as settled (AffectSettled).
/// The time constants are judgement (HUMAN_DATA has none); a value covers 63 % of the
/// way in tau, 95 % in 3 tau and 99 % in 4.6 tau.
struct AffectParams {
  /// Emotions rise in a fraction of a second: 92 % at 0.5 s, 99 % at 1 s. [Limit: 0..3600 s]
  float emotion_rise_s = 0.2f;
  /// An emotion left alone fades: 37 % after 3 s, 5 % after 9 s, 1 % after 14 s, so a
  /// flash of anger is visibly over within a line of dialogue. [Limit: 0..3600 s]
  float emotion_decay_s = 3.0f;
  /// Mood (P, A, D) is the slow undertone: 8 s, well over the emotion decay so an emotion
  /// always reads above the mood it leaves, and 95 % settled in 24 s, within one
  /// exchange of dialogue. Used both ways. [Limit: 0..3600 s]
  float mood_s = 8.0f;
  /// Pain arrives as a flinch (fastest of all) and leaves slowly. [Limit: 0..3600 s]
  float pain_rise_s = 0.1f;
  float pain_fall_s = 2.0f;  ///< [Limit: 0..3600 s]
  /// Fatigue builds and clears over about a minute (95 % in 3 min). [Limit: 0..3600 s]
  float fatigue_rise_s = 60.0f;
  float fatigue_fall_s = 60.0f;  ///< [Limit: 0..3600 s]
  /// Per-value speed limits, units per second. Each is 1.2x the fastest speed its default
  /// tau can reach (full range / tau), so at the defaults they never bite, and a tau tuned
  /// shorter still cannot pop: e.g. an emotion never goes 0 to 1 in under 1/6 s.
  /// [Limit: > 0, finite]
  float emotion_max_speed = 6.0f;   ///< 1.2 * 1 / 0.2 s.
  float mood_max_speed = 0.3f;      ///< 1.2 * 2 / 8 s (the range -1..1 is 2 wide).
  float pain_max_speed = 12.0f;     ///< 1.2 * 1 / 0.1 s.
  float fatigue_max_speed = 0.02f;  ///< 1.2 * 1 / 60 s.

  bool Validate() const;
};

/// The longest step integrated at once: a longer frame (a hitch) advances 0.1 s only.
inline constexpr float kAffectMaxStep = 0.1f;

/// A state already at `targets` (clamped; NaN fields read as 0), for a character that
/// enters the scene angry rather than turning angry in front of the player.
AffectState MakeAffectState(const AffectTargets& targets);

/// True when AffectJob would leave `state` bit for bit as it is, whatever dt: every value
/// is at its target (and finite, within its range). The runtime then skips the character
/// (work only when something changes).
bool AffectSettled(const AffectTargets& targets, const AffectState& state);

/// Moves each state towards its targets by dt and updates its effective PAD. A state
/// value that is not finite (a corrupt state) restarts from 0.
struct AffectJob {
  float dt = 0.0f;  ///< Seconds, clamped to kAffectMaxStep. [Limit: >= 0, finite]
  const AffectParams* params = nullptr;    ///< Shared by the range; must Validate().
  std::span<const AffectTargets> targets;  ///< One per state.
  std::span<AffectState> states;

  bool Validate() const;
  /// Returns false (and touches nothing) when Validate() fails. Never allocates.
  bool Run() const;
};

}  // namespace enliven::mood
