// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// A scenario (docs/scenarios.md): characters, a timeline of what the game's AI tells them,
// and expectations on what their pose then does. Parsed from JSON with comments; every
// error names the file, line, column and JSON pointer of the entry, like profiles.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "measures.h"

namespace enliven::scenario {

/// Where a scenario was refused.
struct ScenarioError {
  std::string file;
  int line = 0;    ///< 1-based; 0 when the text was not the problem (unreadable file).
  int column = 0;  ///< 1-based, bytes.
  std::string key; ///< JSON pointer, e.g. "/timeline/3/target".
  std::string message;
};
/// "file:line:column: key: message".
std::string FormatScenarioError(const ScenarioError& e);

/// A JSON document given inline or by file (profiles, expressions).
struct JsonSource {
  std::string path;  ///< Resolved path, or "".
  std::string text;  ///< Inline JSON text, when path is "".
  bool empty() const { return path.empty() && text.empty(); }
};

struct CharacterSpec {
  std::string id;
  std::string model = "builtin";  ///< "builtin" or a resolved path.
  std::string mapping;            ///< Resolved path or "".
  std::string profile;            ///< Name in Scenario::profiles, or "" (built-in).
  JsonSource expressions;
  uint64_t seed = 0;              ///< 0: the context's default.
  float blink_rate = 0;           ///< 0: default.
  std::array<float, 3> position{0, 0, 0};
  float yaw_deg = 0;              ///< About +Y, world space.
  float scale = 1;
  int32_t eye_output = ENL_EYE_OUTPUT_AUTO;
};

/// One bone pose fed as the engine's (enl_character_set_input_bones).
struct BoneInput {
  std::string bone;  ///< Role ("leftLowerArm") or the rig's bone name.
  std::array<float, 3> translation{0, 0, 0};
  std::array<float, 4> rotation{0, 0, 0, 1};
  std::array<float, 3> scale{1, 1, 1};
};

/// A point of a target path: time after the event, position.
struct PathPoint {
  double t = 0;
  std::array<float, 3> p{0, 0, 0};
};

/// What the AI tells characters at a time. Exactly one action per event.
struct Event {
  enum class Kind {
    kState,         ///< values: ENL_STATE_* -> value
    kEmotion,       ///< values: emotion -> intensity
    kConversation,  ///< mode
    kTarget,        ///< point, path or character
    kClearTarget,
    kBlink,
    kWink,          ///< eye, hold
    kBones,         ///< bones, space
    kClearBones,
    kGrip,          ///< per hand: tension
    kHold,          ///< per hand: holding, tension
    kBreathing,     ///< rate, depth
    kBlinkRate,     ///< rate
    kWander,        ///< saccades per minute, amplitude
    kIdleNoise,     ///< amplitude, frequency
    kProfile,       ///< profile name ("" = built-in)
    kReloadProfile, ///< profile name, source, expect_error
    kPlace,         ///< position, yaw
    kLod,           ///< mode: ENL_LOD_*
  };
  double at = 0;
  std::string pointer;            ///< Where it is in the file ("/timeline/3").
  Kind kind = Kind::kState;
  std::vector<std::string> who;   ///< Character ids (every one for "*").
  std::vector<std::pair<int32_t, float>> values;  ///< state or emotion, grip per hand.
  int32_t mode = 0;               ///< Conversation mode; wink eye; hold: holding; lod.
  float a = 0, b = 0;             ///< Wink hold; breathing rate/depth; wander; noise; hold tension.
  std::array<float, 3> point{0, 0, 0};
  std::vector<PathPoint> path;    ///< Target path (linear between points, held after).
  bool loop = false;              ///< The path repeats.
  std::string target_character;   ///< Target onto another character's eyes.
  /// A moving target (path or character) is attended only while it is within this many
  /// metres of the character's eyes, and cleared beyond (0: at any distance).
  float within = 0;
  /// A target placed from the character's own eyes and facing when the event happens:
  /// `a` metres away, `b` degrees to its left, `c` degrees up.
  bool relative_target = false;
  float c = 0;
  std::vector<BoneInput> bones;
  int32_t space = ENL_BONE_SPACE_OFFSET;
  std::string profile;            ///< kProfile, kReloadProfile.
  JsonSource source;              ///< kReloadProfile.
  bool expect_error = false;      ///< kReloadProfile: the reload must be refused.
  std::string expect_error_text;  ///< ...with this in the message.
};

/// A check on the run.
struct Expectation {
  std::string pointer;             ///< "/expect/4".
  std::string who;
  Window window;
  bool invariant = false;
  std::string invariant_name;      ///< When invariant.
  MeasureSpec measure;             ///< When not.
  std::string stat = "mean";       ///< min, max, mean, count (frame and event measures).
  std::optional<double> min, max;
  /// Compared with another character or window: the value is this one's ratio to (or
  /// difference from) that one's.
  bool relative = false;
  std::string relative_who;
  Window relative_window;
  bool ratio = true;               ///< false: difference.
  std::string note;                ///< The "why" given in the file, printed on failure.
};

struct Scenario {
  std::string file;                ///< As given.
  std::string name;
  std::string about;
  double duration = 0;             ///< Seconds.
  double fps = 60;
  std::vector<float> dt_cycle;     ///< Frame times cycled; empty: 1 / fps.
  float dt_random_min = 0, dt_random_max = 0;  ///< Random frame times when max > 0.
  uint64_t dt_seed = 1;
  struct Hitch {
    double at;
    float dt;
  };
  std::vector<Hitch> hitches;
  std::optional<enl_gaze_desc> gaze;
  std::vector<std::pair<std::string, JsonSource>> profiles;
  std::vector<CharacterSpec> characters;
  std::vector<Event> timeline;     ///< Sorted by `at` (stable).
  std::vector<Expectation> expectations;
  bool needs_assets = false;       ///< A path uses ${ENLIVEN_ASSETS}.

  const CharacterSpec* Find(const std::string& id) const;
};

/// Where ${ENLIVEN_ASSETS} points (the third-party models); "" when unknown.
struct ParseOptions {
  std::string assets_dir;
};

/// Parses scenario `text` read from `file` (relative paths in it are relative to the
/// file's folder). False with `*error`.
bool ParseScenario(std::string_view text, const std::string& file, const ParseOptions& options,
                   Scenario* out, ScenarioError* error);

/// Reads and parses a scenario file.
bool LoadScenarioFile(const std::string& path, const ParseOptions& options, Scenario* out,
                      ScenarioError* error);

}  // namespace enliven::scenario
