// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Profiles: the data that maps a character's affect (AffectState) onto its face channels
// (the ARKit morph channels) and onto the drives of the animation controllers (blink rate,
// breathing, gaze, grip...). A profile is edited as JSON (or built as a ProfileDesc),
// compiled once into an immutable Profile of flat arrays, and evaluated per frame by
// ProfileJob, which allocates nothing, looks up no names and calls nothing virtual.
//
// The model. Each output (every face channel and every ProfileDrive) has a base value and
// a list of terms. A term is a weighted sum of inputs (ProfileInput) fed through a Curve.
// Starting from the base, the terms are folded in the order listed: "add" adds the term's
// value, "max" raises the output to it (value = max(value, term)). The result is clamped
// to the output's range: [0, 1] for face channels, the documented range for each drive.
//
//   output = clamp(fold(base, term_1, term_2, ...), min, max)
//   term_k = curve_k(sum_i weight_ki * input_i)
//
// Inputs are read from AffectState: fatigue and pain in [0, 1], pleasure, arousal and
// dominance as the EFFECTIVE PAD (mood plus the emotions' push, in [-1, 1]), and the eight
// emotion intensities in [0, 1]. A non-finite input reads as 0; inputs are clamped to their
// ranges first.
//
// Blink override (VRM 1.0, vrm-c/vrm-specification VRMC_vrm-1.0/expressions.md, "Procedural
// override"). Any face channel may carry an overrideBlink mode, as a VRM expression does:
//   none   the channel does not touch the procedural blink;
//   block  while the channel's weight is > 0 the procedural blink is suppressed fully;
//   blend  the channel suppresses the blink by its weight.
// Each eye has its own suppression: a channel whose name ends in Left counts for the
// character's left eye only, one ending in Right for the right eye, any other for both.
// Per eye, blink_suppression = 1 if any of its "block" channels is > 0, else saturate(sum
// of its "blend" channels' weights). This is the spec's `factor = 1.0 - saturate(value)`
// with `SetBlinkWeight(blinkWeight * factor)`, and three-vrm's overrideBlinkAmount (1 for
// an active block, the weight for blend, summed and saturated), taken per eye because
// ARKit's channels are per eye where VRM's expressions are whole-face: a symmetric pair
// (eyeSquintLeft and eyeSquintRight at 0.5) suppresses each eye's blink by half, not both
// fully. The consumer multiplies each eye's procedural closure by (1 - its suppression).
// The weights are the clamped outputs of this profile (after overrides).
// The eyelid_baseline drive is not a face channel and takes no override: the blink
// controller closes from that resting lid, so nothing closes twice. The lid a character
// shows between blinks is max(face[eyeBlink*], drive[eyelid_baseline]).
//
// JSON format (version 1). Comments (// and /* */) are allowed; unknown keys, duplicate
// keys, unknown names, wrong types and out-of-range values are errors with a line, a
// column and a JSON pointer, never silently ignored.
//
//   {
//     "enliven_profile": 1,              // required: the format version, 1
//     "name": "example",                 // optional
//     "outputs": {                       // optional; an output not listed keeps its default
//       "mouthSmileLeft": {              // a face channel (ARKit name) or a drive name
//         "base": 0,                     // optional, default: the output's default
//         "terms": [                     // optional
//           {
//             "inputs": {"joy": 1.0},    // required, >= 1 input, weights finite
//             "curve": [                 // required, 1..16 keys, x strictly increasing
//               {"x": 0, "y": 0, "interpolation": "hermite", "out_tangent": 1.2},
//               {"x": 1, "y": 0.8, "in_tangent": 0.4}
//             ],
//             "combine": "add"           // optional: "add" (default) or "max"
//           },
//           {"inputs": {"pleasure": 1}, "curve": [[0, 0], [1, 0.15]], "combine": "add"}
//         ]
//       },
//       "breathing_rate": {"base": 12, "terms": [{"inputs": {"arousal": 1, "pain": 0.5},
//                                               "curve": [[0, 0], [1, 8]]}]}
//     },
//     "blink_override": {"eyeSquintLeft": "blend", "eyeSquintRight": "blend"}  // optional
//   }
//
// A curve key is either the long form {"x", "y", "interpolation", "in_tangent",
// "out_tangent"} (x and y required; interpolation "constant", "linear" (default) or
// "hermite"; tangents are slopes dy/dx, default 0) or the short form [x, y] (a linear key);
// the forms may be mixed. A key's interpolation shapes the segment that STARTS at that key
// (as CurveKey, Unreal's FRichCurveKey), so it is an error on the last key. Below the first
// key a curve holds the first y, above the last key the last y (see curve.h).
//
// Error positions: `line` and `column` are 1-based, the column counted in bytes; they point
// at the offending key for unknown or duplicate keys and names, and at the offending value
// otherwise (at the object's '{' for a missing key). `key` is the JSON pointer of that
// place, e.g. "/outputs/mouthSmileLeft/terms/0/curve/1/x" ("" for the document itself).
// A syntax error takes nlohmann's position (the last character it read, as its own message
// says) and the pointer of the value or object being read there.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "enliven/animation/channels.h"
#include "enliven/mood/affect.h"
#include "enliven/mood/curve.h"

namespace enliven::mood {

// ---- Inputs -----------------------------------------------------------------------------

/// What a term reads from AffectState. Pleasure, arousal and dominance are the effective
/// PAD (AffectState::effective_*); the emotions follow Emotion's order.
enum class ProfileInput : uint8_t {
  kFatigue,    ///< "fatigue", [0, 1]
  kPain,       ///< "pain", [0, 1]
  kPleasure,   ///< "pleasure", effective, [-1, 1]
  kArousal,    ///< "arousal", effective, [-1, 1]
  kDominance,  ///< "dominance", effective, [-1, 1]
  kJoy,        ///< "joy" and the other emotions, [0, 1]
  kSadness,
  kAnger,
  kFear,
  kSurprise,
  kDisgust,
  kContempt,
  kRelief,
  kCount
};
inline constexpr int kProfileInputCount = static_cast<int>(ProfileInput::kCount);
static_assert(kProfileInputCount == 5 + kEmotionCount);

/// "fatigue", "pain", "pleasure", "arousal", "dominance", then the EmotionName()s;
/// "" for anything else.
std::string_view ProfileInputName(ProfileInput input);
/// Exact-name inverse of ProfileInputName.
std::optional<ProfileInput> FindProfileInput(std::string_view name);

// ---- Outputs ----------------------------------------------------------------------------

// X-macro: id, JSON name, default base, range min, range max. The defaults are the neutral
// drive (what an output not listed in a profile keeps); the ranges follow the limits of the
// animation drives each one feeds.
//   blink_rate_scale: multiplies the base blink rate (BlinkDrives 0..60/min over 15/min).
//   eyelid_baseline: resting eyeBlink closure (droopy lids), 0 open .. 1 shut.
//   blink_reopen_scale: multiplies the reopen time, > 1 reopens slower (BlinkDrives 0.5..4).
//   long_closure_per_min: closures > 0.5 s per minute (drowsiness; PERCLOS).
//   breathing_rate: breaths per minute (BreathingDrives 4..40). Default 12, quiet rest at
//     the bottom of the adult 12-20 range (HUMAN_DATA 4: 13.2/min, frequency CV 21 %).
//   breathing_depth: multiplies the tidal amplitude (BreathingDrives 0..3).
//   saccade_rate_scale: multiplies the saccade rate (SaccadeDrives 0..240/min over 60/min).
//   saccade_amplitude_scale: multiplies wander amplitudes (SaccadeDrives 0..2).
//   gaze_pitch_offset_deg: added to the gaze pitch, degrees, + = up (tired looks down).
//   head_noise_scale, face_noise_scale: multiply the idle noise (IdleNoiseDrives 0..5).
//   grip_tension: hand tension, 0 relaxed .. 1 fist (GripDrives).
#define ENLIVEN_PROFILE_DRIVES(X)                                       \
  X(BlinkRateScale, "blink_rate_scale", 1.0f, 0.0f, 4.0f)               \
  X(EyelidBaseline, "eyelid_baseline", 0.0f, 0.0f, 1.0f)                \
  X(BlinkReopenScale, "blink_reopen_scale", 1.0f, 0.5f, 4.0f)           \
  X(LongClosurePerMin, "long_closure_per_min", 0.0f, 0.0f, 30.0f)       \
  X(BreathingRate, "breathing_rate", 12.0f, 4.0f, 40.0f)                \
  X(BreathingDepth, "breathing_depth", 1.0f, 0.0f, 3.0f)                \
  X(SaccadeRateScale, "saccade_rate_scale", 1.0f, 0.0f, 4.0f)           \
  X(SaccadeAmplitudeScale, "saccade_amplitude_scale", 1.0f, 0.0f, 2.0f) \
  X(GazePitchOffsetDeg, "gaze_pitch_offset_deg", 0.0f, -30.0f, 30.0f)   \
  X(HeadNoiseScale, "head_noise_scale", 1.0f, 0.0f, 5.0f)               \
  X(FaceNoiseScale, "face_noise_scale", 1.0f, 0.0f, 5.0f)               \
  X(GripTension, "grip_tension", 0.2f, 0.0f, 1.0f)

// clang-format off
enum class ProfileDrive : uint8_t {
#define ENLIVEN_X(id, name, base, lo, hi) k##id,
  ENLIVEN_PROFILE_DRIVES(ENLIVEN_X)
#undef ENLIVEN_X
  kCount
};
// clang-format on
inline constexpr int kProfileDriveCount = static_cast<int>(ProfileDrive::kCount);

/// One index space for every output: the face channels first (by MorphChannel), then the
/// drives (by ProfileDrive).
inline constexpr int kProfileOutputCount = animation::kMorphChannelCount + kProfileDriveCount;
constexpr int ProfileOutputIndex(animation::MorphChannel channel) {
  return static_cast<int>(channel);
}
constexpr int ProfileOutputIndex(ProfileDrive drive) {
  return animation::kMorphChannelCount + static_cast<int>(drive);
}

/// The JSON name of an output (the ARKit name or the drive name); "" if out of range.
std::string_view ProfileOutputName(int output);
std::string_view ProfileDriveName(ProfileDrive drive);
/// Exact-name inverse of ProfileOutputName.
std::optional<int> FindProfileOutput(std::string_view name);
std::optional<ProfileDrive> FindProfileDrive(std::string_view name);
/// The output's default base, and its range (face channels: 0, [0, 1]). 0 if out of range.
float ProfileOutputDefault(int output);
float ProfileOutputMin(int output);
float ProfileOutputMax(int output);

// ---- Editable description ---------------------------------------------------------------

enum class ProfileCombine : uint8_t {
  kAdd,  ///< value += term
  kMax,  ///< value = max(value, term)
};

/// VRM 1.0's overrideBlink modes (see the header comment).
enum class BlinkOverride : uint8_t { kNone, kBlock, kBlend };

struct ProfileInputWeight {
  ProfileInput input = ProfileInput::kFatigue;
  float weight = 1.0f;  ///< [Limit: finite]
  bool operator==(const ProfileInputWeight&) const = default;
};

struct ProfileTermDesc {
  std::vector<ProfileInputWeight> inputs;  ///< 1..kProfileInputCount, each input once.
  std::vector<CurveKey> curve;             ///< 1..kMaxCurveKeys keys (curve.h's rules).
  ProfileCombine combine = ProfileCombine::kAdd;
};

struct ProfileOutputDesc {
  float base = 0.0f;  ///< [Limit: the output's range]
  std::vector<ProfileTermDesc> terms;
};

/// A profile as edited: what the JSON holds, one entry per output. Building one by hand
/// (a tool, a test) is the same as writing the JSON.
struct ProfileDesc {
  ProfileDesc();  ///< Every output at its default base, no terms, no blink overrides.
  std::string name;
  ProfileOutputDesc outputs[kProfileOutputCount];                    ///< By ProfileOutputIndex.
  BlinkOverride blink_override[animation::kMorphChannelCount] = {};  ///< By MorphChannel.
};
bool operator==(const ProfileTermDesc& a, const ProfileTermDesc& b);
bool operator==(const ProfileOutputDesc& a, const ProfileOutputDesc& b);
bool operator==(const ProfileDesc& a, const ProfileDesc& b);

/// Most terms in one profile (term indices are 16-bit).
inline constexpr int kMaxProfileTerms = 4096;

/// Why a profile was refused. Loading is offline, so this may allocate.
struct ProfileError {
  std::string file;     ///< As given to the loader ("" for Profile::Compile).
  int line = 0;         ///< 1-based; 0 when unknown (Profile::Compile has no text).
  int column = 0;       ///< 1-based, in bytes; 0 when unknown.
  std::string key;      ///< JSON pointer, e.g. "/outputs/jawOpen/terms/0/curve/1/x".
  std::string message;  ///< One line, e.g. "unknown input \"joyy\" (did you mean \"joy\"?)".
};
/// "file:line:column: key: message", for logs.
std::string FormatProfileError(const ProfileError& error);

// ---- Runtime ----------------------------------------------------------------------------

/// A compiled profile: immutable, shared by any number of characters (by pointer).
/// Copyable and movable; the default profile is the empty one (every output at its
/// default, no terms).
class Profile {
 public:
  Profile();

  /// Checks `desc` and compiles it into `out`. On failure returns false, leaves `out`
  /// untouched and fills `error` (may be null), whose key is the JSON pointer of the
  /// offending entry as it would be in the JSON.
  static bool Compile(const ProfileDesc& desc, Profile* out, ProfileError* error);

  const ProfileDesc& desc() const { return desc_; }
  const std::string& name() const { return desc_.name; }
  int term_count() const { return static_cast<int>(terms_.size()); }
  /// Global index of term `i` of `output` (for ProfileOverrides::SetCurve); -1 if none.
  int TermIndex(int output, int i) const;
  /// Which output term `term` writes; -1 if out of range.
  int TermOutput(int term) const;
  float base(int output) const;

 private:
  friend struct ProfileJob;
  struct Term {
    uint16_t output;
    uint8_t combine;  // ProfileCombine
    uint8_t input_count;
    uint16_t first_input;  // into inputs_
  };
  struct Input {
    uint8_t input;  // ProfileInput
    float weight;
  };
  ProfileDesc desc_;
  float base_[kProfileOutputCount];
  float min_[kProfileOutputCount];
  float max_[kProfileOutputCount];
  uint16_t term_begin_[kProfileOutputCount + 1];  // terms_ of output o: [begin[o], begin[o+1])
  std::vector<Term> terms_;
  std::vector<Input> inputs_;
  std::vector<Curve> curves_;  // by term
  struct OverrideChannel {
    uint16_t channel;  // MorphChannel
    uint8_t eyes;      // bit 0 the left eye, bit 1 the right
  };
  std::vector<OverrideChannel> block_channels_;
  std::vector<OverrideChannel> blend_channels_;
};

/// Per-character replacements of single entries of a shared profile: an output's base
/// value, or a term's curve. Fixed capacity, plain data: one per character, owned by the
/// caller and handed to ProfileJob by pointer. Setting an entry that is already set
/// replaces it. ProfileJob folds that character's terms from the overriding base, and
/// evaluates an overridden term with its new curve (its inputs and combine stay). Indices
/// are the profile's, so rebuild the overrides after loading a different profile.
inline constexpr int kMaxProfileBaseOverrides = 8;
inline constexpr int kMaxProfileCurveOverrides = 4;
struct ProfileOverrides {
  struct Base {
    uint16_t output;  ///< ProfileOutputIndex.
    float value;      ///< Finite; the output is still clamped to its range.
  };
  struct TermCurve {
    uint16_t term;  ///< Profile::TermIndex.
    Curve curve;
  };
  Base base[kMaxProfileBaseOverrides];
  TermCurve curve[kMaxProfileCurveOverrides];
  int base_count = 0;
  int curve_count = 0;

  /// False (and nothing changes) if output is out of range, value is not finite, or the
  /// list is full.
  bool SetBase(int output, float value);
  /// False (and nothing changes) if term < 0 or the list is full. Whether `term` exists in
  /// the profile is checked by ProfileJob::Validate.
  bool SetCurve(int term, const Curve& curve);
  void Clear() { base_count = curve_count = 0; }
};

/// What a profile says for one character, this frame.
struct ProfileOutput {
  float face[animation::kMorphChannelCount];  ///< By MorphChannel, [0, 1].
  float drive[kProfileDriveCount];            ///< By ProfileDrive, each in its range.
  /// By eye (0 the character's left, 1 its right), [0, 1]: multiply that eye's
  /// procedural blink by 1 - this.
  float blink_suppression[2];

  float Face(animation::MorphChannel c) const { return face[static_cast<int>(c)]; }
  float Drive(ProfileDrive d) const { return drive[static_cast<int>(d)]; }
};

/// Evaluates one profile for a range of characters. Never allocates, throws or locks.
struct ProfileJob {
  const Profile* profile = nullptr;     ///< Shared by the range.
  std::span<const AffectState> states;  ///< One per character.
  std::span<ProfileOutput> outputs;     ///< One per state; written.
  /// Empty (no overrides), or one per state, each null (none) or a ProfileOverrides whose
  /// entries exist in `profile`.
  std::span<const ProfileOverrides* const> overrides;

  bool Validate() const;
  /// Returns false (and writes nothing) when Validate() fails.
  bool Run() const;
};

// ---- Loading (profile_json.cpp) ---------------------------------------------------------

/// Parses, checks and compiles a profile. On failure returns false, leaves `out` untouched
/// (a failed hot reload keeps the previous profile) and fills `error` (may be null).
bool LoadProfileFromJson(std::string_view text, std::string_view file_name_for_errors, Profile* out,
                         ProfileError* error);
/// Reads `path` and loads it as LoadProfileFromJson, with `path` as the file name.
bool LoadProfileFromFile(const std::string& path, Profile* out, ProfileError* error);
/// The JSON of `desc` (no comments; outputs at their default base and with no terms are
/// left out). Loading it gives back an equal ProfileDesc.
std::string SaveProfileToJson(const ProfileDesc& desc);

// ---- The built-in profile (default_profile.cpp) -----------------------------------------

/// The built-in profile's JSON, every number with its source in a comment.
std::string_view DefaultProfileJson();
/// DefaultProfileJson() loaded once, on first use (thread-safe). Throws std::bad_alloc if
/// memory runs out while loading; the next call tries again.
const Profile& DefaultProfile();

}  // namespace enliven::mood
