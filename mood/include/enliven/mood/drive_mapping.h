// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <span>

#include "enliven/animation/blink.h"
#include "enliven/mood/ai_state.h"

namespace enliven::mood {

/// Blink-rate factor per conversational mode. Speaking: 26/17, Bentivoglio 1997's
/// conversation vs rest rates (speakers blink more while producing speech, J Nonverbal
/// Behav 2021). Listening: 1, since listeners blink more only when the content is useful.
inline constexpr float kBlinkRateFactor[kConversationModeCount] = {1.0f, 1.0f, 26.0f / 17.0f};

/// Maps each character's AI state and base drives onto the animation controllers' drives.
/// Runs first in the frame; never allocates.
struct DriveMappingJob {
  std::span<const AiState> state;
  std::span<const BaseDrives> base;
  std::span<animation::BlinkDrives> blink;  ///< Written.

  bool Validate() const;
  bool Run() const;
};

}  // namespace enliven::mood
