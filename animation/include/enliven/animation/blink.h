// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Procedural blinking (docs/blinking.md has the model, its numbers and their sources).
// Writes eyeBlinkLeft / eyeBlinkRight. One BlinkState per character, in a flat array the
// caller owns; BlinkJob advances any contiguous range of them.

#include <cstdint>
#include <span>

#include "enliven/animation/random.h"

namespace enliven::animation {

/// Shape of the blinks. Defaults follow shared/HUMAN_DATA.md section 1.
struct BlinkParams {
  float interval_cv = 0.6f;        ///< CV of the inter-blink interval (Garcia 2011: 3.1/5.2).
  float close_min_s = 0.060f;      ///< Lid down-phase, drawn per blink in [min, max]:
  float close_max_s = 0.095f;      ///< spontaneous blinks close in ~66 ms (search-coil data).
  float hold_min_s = 0.006f;       ///< Full closure lasts ~8 ms.
  float hold_max_s = 0.020f;
  float reopen_ratio_min = 1.8f;   ///< Reopen time / close time: lids reopen about 2x slower
  float reopen_ratio_max = 2.4f;   ///< than they close (Trutoiu 2011).
  float partial_share = 0.53f;     ///< Share of partial blinks (Ousler 2014: 52.9 %).
  float partial_min = 0.45f;       ///< Peak lid closure of a partial blink, drawn in [min, max].
  float partial_max = 0.85f;
  float eye_offset_min_s = 0.002f; ///< One eye lags the other by [min, max], random side
  float eye_offset_max_s = 0.006f; ///< (Second Life uses 5 ms; under one 144 fps frame).
  /// Hold of a long closure, drawn in [min, max]: the ~1 s microsleeps at which PERCLOS
  /// passes 10 % (VSS 2012, HUMAN_DATA 1); judgement on the spread.
  float long_hold_min_s = 1.0f;
  float long_hold_max_s = 1.6f;
};

/// Per-frame inputs that the mood layer (or the game) sets per character.
struct BlinkDrives {
  float rate_per_min = 15.0f;  ///< Mean spontaneous blinks per minute. [Limit: 0..60]
  float reopen_scale = 1.0f;   ///< Multiplies reopen time (drowsiness). [Limit: 0.5..4]
  /// Long closures per minute (drowsiness: closures over 0.5 s are 0.2 % of blinks at
  /// rest, Ousler 2014, and their share rises with fatigue, Caffier 2003). Each is one of
  /// the spontaneous blinks, fully closed and held for BlinkParams' long hold, so it is
  /// capped at the blink rate. 0 draws nothing extra. [Limit: 0..60]
  float long_closure_per_min = 0.0f;
};

/// Persistent per-character blink state. Plain data: copy it to snapshot a character.
///
/// Blinks are events scheduled on the controller's own clock: the state keeps when the
/// current blink and winks started and when the next spontaneous blink is due, not timers
/// rewritten every frame. Between blinks a frame advances the clock, compares it with those
/// times and writes open lids; only a new rate reschedules the next onset.
struct BlinkState {
  // Times are doubles so that tiny steps (1 us) still advance them exactly enough.
  Random rng;
  double clock = 0.0;                     ///< Seconds this state has run (its steps' sum).
  double started = -1e6;                  ///< Clock at the current blink's onset (none: long ago).
  double wink_started[2] = {-1e6, -1e6};  ///< Clock at the start of eye 0/1's wink.
  /// Clock at which the next spontaneous blink is due at the current rate (+inf at rate 0).
  double next_at = 0.0;
  /// Time to the next spontaneous blink in mean intervals, as counted at the last onset or
  /// rate change (the scheduling keeps it across a rate of 0). A float: it is counted down
  /// only at those events, not every frame.
  float until_next = 1.0f;
  float rate_per_min = -1.0f;  ///< The rate next_at was scheduled at (< 0: not yet run).
  float close_s = 0.08f;
  float hold_s = 0.01f;
  float reopen_s = 0.16f;
  float amplitude = 1.0f;
  float offset_s[2] = {0.0f, 0.0f};  ///< Per-eye start delay of the current blink.
  float wink_hold_s[2] = {0.0f, 0.0f};
  uint32_t pending = 0;              ///< A requested blink waits for the current one.
  uint32_t blink_count = 0;          ///< Blinks started so far (wraps).
};

enum class Eye : uint8_t { kLeft = 0, kRight = 1 };

/// Initial state for a character: its own stream and a first interval drawn so that
/// characters created together do not blink together.
BlinkState MakeBlinkState(uint64_t seed, const BlinkParams& params);

/// Asks for a full blink now (or right after the one in progress).
void RequestBlink(BlinkState& state);
/// Closes one eye, holds it closed for `hold_s` seconds, then reopens it. A wink that is
/// still closing or closed is extended; one that is reopening closes again smoothly.
void RequestWink(BlinkState& state, const BlinkParams& params, Eye eye, float hold_s);

/// The longest step the controller integrates at once. A longer frame (a hitch, a
/// breakpoint) advances it by this much only: a blink in progress finishes over the next
/// frames instead of popping, and missed blinks are not caught up.
inline constexpr float kBlinkMaxStep = 0.1f;

/// Advances `states` by `dt` and writes each eye's lid closure in [0, 1].
struct BlinkJob {
  float dt = 0.0f;                          ///< Seconds. [Limit: >= 0, finite]
  const BlinkParams* params = nullptr;      ///< Shared by the range.
  std::span<const BlinkDrives> drives;      ///< One per state.
  std::span<BlinkState> states;
  std::span<float> out_left;                ///< eyeBlinkLeft weight per state.
  std::span<float> out_right;               ///< eyeBlinkRight weight per state.

  bool Validate() const;
  /// Returns false (and does nothing) when Validate() fails. Never allocates.
  bool Run() const;
};

/// Lid closure of one eye for a blink `t` seconds old (exposed for tests and tools).
float BlinkCurve(float t, float close_s, float hold_s, float reopen_s);

}  // namespace enliven::animation
