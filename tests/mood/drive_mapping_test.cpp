// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/mood/drive_mapping.h"

#include <gtest/gtest.h>

#include <vector>

namespace enliven::mood {
namespace {

TEST(DriveMapping, SpeakingRaisesTheBlinkRateAsInConversation) {
  std::vector<AiState> state(3);
  state[1].mode = ConversationMode::kListening;
  state[2].mode = ConversationMode::kSpeaking;
  std::vector<BaseDrives> base(3);
  std::vector<animation::BlinkDrives> out(3);
  ASSERT_TRUE((DriveMappingJob{state, base, out}.Run()));
  EXPECT_FLOAT_EQ(out[0].rate_per_min, 15.0f);
  EXPECT_FLOAT_EQ(out[1].rate_per_min, 15.0f);
  EXPECT_NEAR(out[2].rate_per_min, 15.0f * 26.0f / 17.0f, 1e-4f);  // Bentivoglio 1997
}

TEST(DriveMapping, RefusesMismatchedSpans) {
  std::vector<AiState> state(3);
  std::vector<BaseDrives> base(2);
  std::vector<animation::BlinkDrives> out(3);
  EXPECT_FALSE((DriveMappingJob{state, base, out}.Run()));
}

}  // namespace
}  // namespace enliven::mood
