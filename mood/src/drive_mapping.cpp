// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/mood/drive_mapping.h"

#include <algorithm>

namespace enliven::mood {

bool DriveMappingJob::Validate() const {
  return base.size() == state.size() && blink.size() == state.size();
}

bool DriveMappingJob::Run() const {
  if (!Validate()) return false;
  for (size_t i = 0; i < state.size(); ++i) {
    const int mode = std::min(static_cast<int>(state[i].mode), kConversationModeCount - 1);
    blink[i].rate_per_min = base[i].blink_rate_per_min * kBlinkRateFactor[mode];
    blink[i].reopen_scale = 1.0f;
  }
  return true;
}

}  // namespace enliven::mood
