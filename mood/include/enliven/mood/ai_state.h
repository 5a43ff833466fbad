// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// What the game AI says about a character. This is the thin start of the mood layer:
// the conversational mode now; fatigue, pain, PAD mood and emotions join it with the
// profile-driven mapping (docs/architecture.md, "where each feature goes").

#include <cstdint>

namespace enliven::mood {

enum class ConversationMode : uint8_t { kIdle = 0, kListening = 1, kSpeaking = 2 };
inline constexpr int kConversationModeCount = 3;

/// The AI's inputs for one character, as last set.
struct AiState {
  ConversationMode mode = ConversationMode::kIdle;
};

/// The character's own tuning of its drives, before the AI state modulates them.
struct BaseDrives {
  /// Mean spontaneous blinks per minute at rest. 15/min: a 4 s mean interval, between
  /// Bentivoglio 1997 (17/min at rest) and Garcia 2011 (5.2 s mean IBI). [Limit: 0..60]
  float blink_rate_per_min = 15.0f;
};

}  // namespace enliven::mood
