// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The page's control post (POST /api/control), read and checked whole before any of it is
// applied, so that a refused post changes nothing:
//   {"id": "barkeep", "fatigue": 0.5, "pain": 0, "pleasure": -0.2, "arousal": 0,
//    "dominance": 0, "emotions": {"joy": 1}, "conversation": "listening", "lod": 2,
//    "target": [x, y, z] | null, "blink": true, "still": true}
// Every key but "id" is optional. Unknown keys are refused, so a typo in the page shows.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace viewer {

struct ControlRequest {
  std::string id;
  std::optional<float> state[5];                ///< By ENL_STATE_*.
  std::vector<std::pair<int, float>> emotions;  ///< (ENL_EMOTION_*, intensity), in order.
  std::optional<int> conversation;              ///< ENL_CONVERSATION_*.
  std::optional<int> lod;                       ///< ENL_LOD_*.
  bool set_target = false;                      ///< "target" was given...
  std::optional<std::array<float, 3>> target;   ///< ...as a point, or null (clear).
  bool blink = false;
  /// For reproducible stills: no spontaneous blinks, saccades, idle noise or breathing.
  bool still = false;
};

/// The names the post uses, by ENL_STATE_* and ENL_CONVERSATION_*.
inline constexpr const char* kStateNames[5] = {"fatigue", "pain", "pleasure", "arousal", "dominance"};
inline constexpr const char* kConversationNames[3] = {"idle", "listening", "speaking"};

/// False with `*error` (naming the key) when `body` is not a well-formed control post.
bool ParseControl(const nlohmann::json& body, ControlRequest* out, std::string* error);

}  // namespace viewer
