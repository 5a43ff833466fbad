// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/mood/profile.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "enliven/mood/json_source.h"

namespace enliven::mood {
namespace {

using animation::kMorphChannelCount;

constexpr std::array<std::string_view, kProfileInputCount> kInputNames = {
    "fatigue", "pain", "pleasure", "arousal", "dominance", "joy",   "sadness",
    "anger",   "fear", "surprise", "disgust", "contempt",  "relief"};

struct DriveInfo {
  std::string_view name;
  float base, lo, hi;
};
constexpr DriveInfo kDrives[kProfileDriveCount] = {
#define ENLIVEN_X(id, name, base, lo, hi) {name, base, lo, hi},
    ENLIVEN_PROFILE_DRIVES(ENLIVEN_X)
#undef ENLIVEN_X
};

// Input ranges, by ProfileInput: fatigue and pain [0, 1], PAD [-1, 1], emotions [0, 1].
constexpr float InputMin(int i) { return i >= 2 && i <= 4 ? -1.0f : 0.0f; }

bool ValidOutput(int output) { return output >= 0 && output < kProfileOutputCount; }

bool Fail(ProfileError* error, std::string key, std::string message) {
  if (error != nullptr) {
    error->file.clear();
    error->line = 0;
    error->column = 0;
    error->key = std::move(key);
    error->message = std::move(message);
  }
  return false;
}

std::string OutputPointer(int output) {
  return "/outputs/" + json_source::EscapePointerToken(ProfileOutputName(output));
}

std::string Number(float v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", static_cast<double>(v));
  return text;
}

bool SameKey(const CurveKey& a, const CurveKey& b) {
  return a.x == b.x && a.y == b.y && a.in_tangent == b.in_tangent &&
         a.out_tangent == b.out_tangent && a.interpolation == b.interpolation;
}

}  // namespace

std::string_view ProfileInputName(ProfileInput input) {
  const auto i = static_cast<size_t>(input);
  return i < kInputNames.size() ? kInputNames[i] : std::string_view{};
}

std::optional<ProfileInput> FindProfileInput(std::string_view name) {
  for (size_t i = 0; i < kInputNames.size(); ++i)
    if (kInputNames[i] == name) return static_cast<ProfileInput>(i);
  return std::nullopt;
}

std::string_view ProfileDriveName(ProfileDrive drive) {
  const int i = static_cast<int>(drive);
  return i >= 0 && i < kProfileDriveCount ? kDrives[i].name : std::string_view{};
}

std::string_view ProfileOutputName(int output) {
  if (output >= 0 && output < kMorphChannelCount)
    return animation::MorphChannelName(static_cast<animation::MorphChannel>(output));
  if (ValidOutput(output)) return kDrives[output - kMorphChannelCount].name;
  return {};
}

std::optional<ProfileDrive> FindProfileDrive(std::string_view name) {
  for (int i = 0; i < kProfileDriveCount; ++i)
    if (kDrives[i].name == name) return static_cast<ProfileDrive>(i);
  return std::nullopt;
}

std::optional<int> FindProfileOutput(std::string_view name) {
  if (const auto channel = animation::FindMorphChannel(name)) return ProfileOutputIndex(*channel);
  if (const auto drive = FindProfileDrive(name)) return ProfileOutputIndex(*drive);
  return std::nullopt;
}

float ProfileOutputDefault(int output) {
  return output >= kMorphChannelCount && ValidOutput(output)
             ? kDrives[output - kMorphChannelCount].base
             : 0.0f;
}
float ProfileOutputMin(int output) {
  return output >= kMorphChannelCount && ValidOutput(output)
             ? kDrives[output - kMorphChannelCount].lo
             : 0.0f;
}
float ProfileOutputMax(int output) {
  if (output >= 0 && output < kMorphChannelCount) return 1.0f;
  return ValidOutput(output) ? kDrives[output - kMorphChannelCount].hi : 0.0f;
}

std::string FormatProfileError(const ProfileError& error) {
  // Appended piece by piece: GCC 12 gives a false -Wrestrict on "literal" + std::string.
  std::string s = error.file.empty() ? "<profile>" : error.file;
  s += ':';
  s += std::to_string(error.line);
  s += ':';
  s += std::to_string(error.column);
  s += ": ";
  if (!error.key.empty()) {
    s += error.key;
    s += ": ";
  }
  s += error.message;
  return s;
}

// ---- Description ------------------------------------------------------------------------

ProfileDesc::ProfileDesc() {
  for (int o = 0; o < kProfileOutputCount; ++o) outputs[o].base = ProfileOutputDefault(o);
}

bool operator==(const ProfileTermDesc& a, const ProfileTermDesc& b) {
  return a.combine == b.combine && a.inputs == b.inputs &&
         std::equal(a.curve.begin(), a.curve.end(), b.curve.begin(), b.curve.end(), SameKey);
}
bool operator==(const ProfileOutputDesc& a, const ProfileOutputDesc& b) {
  return a.base == b.base && a.terms == b.terms;
}
bool operator==(const ProfileDesc& a, const ProfileDesc& b) {
  return a.name == b.name &&
         std::equal(std::begin(a.outputs), std::end(a.outputs), std::begin(b.outputs)) &&
         std::equal(std::begin(a.blink_override), std::end(a.blink_override),
                    std::begin(b.blink_override));
}

// ---- Compile ----------------------------------------------------------------------------

Profile::Profile() {
  for (int o = 0; o < kProfileOutputCount; ++o) {
    base_[o] = ProfileOutputDefault(o);
    min_[o] = ProfileOutputMin(o);
    max_[o] = ProfileOutputMax(o);
  }
  std::fill(std::begin(term_begin_), std::end(term_begin_), uint16_t{0});
}

bool Profile::Compile(const ProfileDesc& desc, Profile* out, ProfileError* error) {
  Profile p;
  p.desc_ = desc;
  size_t total_terms = 0;
  for (const ProfileOutputDesc& o : desc.outputs) total_terms += o.terms.size();
  if (total_terms > static_cast<size_t>(kMaxProfileTerms)) {
    return Fail(
        error, "/outputs",
        std::to_string(total_terms) + " terms, at most " + std::to_string(kMaxProfileTerms));
  }
  p.terms_.reserve(total_terms);
  p.curves_.reserve(total_terms);
  for (int o = 0; o < kProfileOutputCount; ++o) {
    const ProfileOutputDesc& od = desc.outputs[o];
    const std::string where = OutputPointer(o);
    if (!(od.base >= p.min_[o] && od.base <= p.max_[o])) {
      return Fail(error, where + "/base",
                  "base " + Number(od.base) + " is outside " + std::string(ProfileOutputName(o)) +
                      "'s range [" + Number(p.min_[o]) + ", " + Number(p.max_[o]) + "]");
    }
    p.base_[o] = od.base;
    p.term_begin_[o] = static_cast<uint16_t>(p.terms_.size());
    for (size_t t = 0; t < od.terms.size(); ++t) {
      const ProfileTermDesc& td = od.terms[t];
      const std::string term_where = where + "/terms/" + std::to_string(t);
      if (td.inputs.empty())
        return Fail(error, term_where + "/inputs", "a term needs 1 input or more");
      bool seen[kProfileInputCount] = {};
      for (const ProfileInputWeight& iw : td.inputs) {
        const int i = static_cast<int>(iw.input);
        if (i < 0 || i >= kProfileInputCount)
          return Fail(error, term_where + "/inputs", "input " + std::to_string(i) + " is unknown");
        const std::string input_where =
            term_where + "/inputs/" + json_source::EscapePointerToken(kInputNames[i]);
        if (seen[i]) return Fail(error, input_where, "input listed twice");
        seen[i] = true;
        if (!std::isfinite(iw.weight))
          return Fail(error, input_where, "weight " + Number(iw.weight) + " is not finite");
      }
      if (td.combine != ProfileCombine::kAdd && td.combine != ProfileCombine::kMax)
        return Fail(error, term_where + "/combine", "combine is neither add nor max");
      Curve curve;
      CurveError curve_error;
      if (!Curve::Compile(td.curve, &curve, &curve_error)) {
        std::string key = term_where + "/curve";
        if (curve_error.key >= 0) key += "/" + std::to_string(curve_error.key);
        return Fail(error, key, curve_error.message);
      }
      Term term;
      term.output = static_cast<uint16_t>(o);
      term.combine = static_cast<uint8_t>(td.combine);
      term.input_count = static_cast<uint8_t>(td.inputs.size());
      term.first_input = static_cast<uint16_t>(p.inputs_.size());
      if (p.inputs_.size() + td.inputs.size() > std::numeric_limits<uint16_t>::max())
        return Fail(error, term_where + "/inputs", "too many inputs in the profile");
      for (const ProfileInputWeight& iw : td.inputs)
        p.inputs_.push_back({static_cast<uint8_t>(iw.input), iw.weight});
      p.terms_.push_back(term);
      p.curves_.push_back(curve);
    }
  }
  p.term_begin_[kProfileOutputCount] = static_cast<uint16_t>(p.terms_.size());
  for (int c = 0; c < kMorphChannelCount; ++c) {
    const std::string_view name = animation::MorphChannelName(static_cast<animation::MorphChannel>(c));
    const uint8_t eyes = name.ends_with("Left") ? 1 : name.ends_with("Right") ? 2 : 3;
    const Profile::OverrideChannel channel{static_cast<uint16_t>(c), eyes};
    switch (desc.blink_override[c]) {
      case BlinkOverride::kNone:
        break;
      case BlinkOverride::kBlock:
        p.block_channels_.push_back(channel);
        break;
      case BlinkOverride::kBlend:
        p.blend_channels_.push_back(channel);
        break;
      default:
        return Fail(error,
                    "/blink_override/" + json_source::EscapePointerToken(ProfileOutputName(c)),
                    "blink override is none, block or blend");
    }
  }
  *out = std::move(p);
  return true;
}

int Profile::TermIndex(int output, int i) const {
  if (!ValidOutput(output) || i < 0) return -1;
  const int t = term_begin_[output] + i;
  return t < term_begin_[output + 1] ? t : -1;
}

int Profile::TermOutput(int term) const {
  return term >= 0 && term < term_count() ? terms_[static_cast<size_t>(term)].output : -1;
}

float Profile::base(int output) const { return ValidOutput(output) ? base_[output] : 0.0f; }

// ---- Overrides --------------------------------------------------------------------------

bool ProfileOverrides::SetBase(int output, float value) {
  if (!ValidOutput(output) || !std::isfinite(value)) return false;
  for (int i = 0; i < base_count; ++i) {
    if (base[i].output == output) {
      base[i].value = value;
      return true;
    }
  }
  if (base_count >= kMaxProfileBaseOverrides) return false;
  base[base_count++] = {static_cast<uint16_t>(output), value};
  return true;
}

bool ProfileOverrides::SetCurve(int term, const Curve& c) {
  if (term < 0 || term >= kMaxProfileTerms) return false;
  for (int i = 0; i < curve_count; ++i) {
    if (curve[i].term == term) {
      curve[i].curve = c;
      return true;
    }
  }
  if (curve_count >= kMaxProfileCurveOverrides) return false;
  curve[curve_count].term = static_cast<uint16_t>(term);
  curve[curve_count].curve = c;
  ++curve_count;
  return true;
}

// ---- Job --------------------------------------------------------------------------------

bool ProfileJob::Validate() const {
  if (profile == nullptr || outputs.size() != states.size()) return false;
  if (!overrides.empty() && overrides.size() != states.size()) return false;
  for (const ProfileOverrides* o : overrides) {
    if (o == nullptr) continue;
    if (o->base_count < 0 || o->base_count > kMaxProfileBaseOverrides || o->curve_count < 0 ||
        o->curve_count > kMaxProfileCurveOverrides)
      return false;
    for (int i = 0; i < o->base_count; ++i)
      if (!ValidOutput(o->base[i].output) || !std::isfinite(o->base[i].value)) return false;
    for (int i = 0; i < o->curve_count; ++i)
      if (o->curve[i].term >= profile->term_count()) return false;
  }
  return true;
}

bool ProfileJob::Run() const {
  if (!Validate()) return false;
  const Profile& p = *profile;
  const size_t term_count = p.terms_.size();
  const Profile::Term* terms = p.terms_.data();
  const Profile::Input* weights = p.inputs_.data();
  const Curve* curves = p.curves_.data();
  // The inputs of state s, finite and in their ranges.
  const auto inputs_of = [&](size_t s, float* in) {
    const AffectState& st = states[s];
    in[0] = st.fatigue;
    in[1] = st.pain;
    in[2] = st.effective_pleasure;
    in[3] = st.effective_arousal;
    in[4] = st.effective_dominance;
    for (int e = 0; e < kEmotionCount; ++e) in[5 + e] = st.emotion[e];
    for (int i = 0; i < kProfileInputCount; ++i) {
      const float v = std::isfinite(in[i]) ? in[i] : 0.0f;
      in[i] = std::clamp(v, InputMin(i), 1.0f);
    }
  };
  // The summed outputs (value[o * stride]) clamped into outputs[s], and the lids' blink
  // suppression from them.
  const auto finish = [&](const float* value, size_t stride, size_t s) {
    ProfileOutput& result = outputs[s];
    // Selects, not std::clamp, so that an inf - inf (huge weights on both sides) cannot
    // leave a NaN: it fails the first compare and takes the minimum, as fmax/fmin would
    // (which GCC calls in libm: a fifth of the evaluation).
    const auto clamped = [&](int o) {
      const float v = value[o * stride] > p.min_[o] ? value[o * stride] : p.min_[o];
      return v < p.max_[o] ? v : p.max_[o];
    };
    for (int c = 0; c < kMorphChannelCount; ++c) result.face[c] = clamped(c);
    for (int d = 0; d < kProfileDriveCount; ++d) result.drive[d] = clamped(kMorphChannelCount + d);
    for (int e = 0; e < 2; ++e) {
      const unsigned eye = 1u << e;
      float blend = 0.0f;
      for (const Profile::OverrideChannel& o : p.blend_channels_)
        if (o.eyes & eye) blend += result.face[o.channel];
      bool blocked = false;
      for (const Profile::OverrideChannel& o : p.block_channels_)
        blocked = blocked || ((o.eyes & eye) && result.face[o.channel] > 0.0f);
      result.blink_suppression[e] = blocked ? 1.0f : std::min(blend, 1.0f);
    }
  };
  const auto combine = [](uint8_t how, float out, float y) {
    return how == static_cast<uint8_t>(ProfileCombine::kMax) ? std::max(out, y) : out + y;
  };

  size_t s = 0;
#if defined(__SSE2__)
  // Four characters without overrides at a time: each term's inputs, curve and combine
  // across them (Curve::Evaluate4), in the same operations and order as one at a time, so
  // a character's output does not depend on its neighbours. std::max(out, y) is
  // out < y ? y : out, which is maxps(y, out) (it returns out when the compare fails).
  constexpr size_t kLanes = 4;
  const auto plain = [&](size_t k) { return overrides.empty() || overrides[k] == nullptr; };
  while (s + kLanes <= states.size()) {
    bool all_plain = true;
    for (size_t l = 0; l < kLanes; ++l) all_plain = all_plain && plain(s + l);
    if (!all_plain) break;
    alignas(16) float lanes[kProfileInputCount][kLanes];
    for (size_t l = 0; l < kLanes; ++l) {
      float one[kProfileInputCount];
      inputs_of(s + l, one);
      for (int i = 0; i < kProfileInputCount; ++i) lanes[i][l] = one[i];
    }
    __m128 in[kProfileInputCount];
    for (int i = 0; i < kProfileInputCount; ++i) in[i] = _mm_load_ps(lanes[i]);
    __m128 value[kProfileOutputCount];
    for (int o = 0; o < kProfileOutputCount; ++o) value[o] = _mm_set1_ps(p.base_[o]);
    for (size_t t = 0; t < term_count; ++t) {
      const Profile::Term& term = terms[t];
      __m128 x = _mm_setzero_ps();
      for (int k = 0; k < term.input_count; ++k) {
        const Profile::Input& w = weights[term.first_input + k];
        x = _mm_add_ps(x, _mm_mul_ps(_mm_set1_ps(w.weight), in[w.input]));
      }
      alignas(16) float xs[kLanes], ys[kLanes];
      _mm_store_ps(xs, x);
      curves[t].Evaluate4(xs, ys);
      const __m128 y = _mm_load_ps(ys);
      __m128& out = value[term.output];
      out = term.combine == static_cast<uint8_t>(ProfileCombine::kMax) ? _mm_max_ps(y, out)
                                                                       : _mm_add_ps(out, y);
    }
    alignas(16) float summed[kProfileOutputCount][kLanes];
    for (int o = 0; o < kProfileOutputCount; ++o) _mm_store_ps(summed[o], value[o]);
    for (size_t l = 0; l < kLanes; ++l) finish(&summed[0][l], kLanes, s + l);
    s += kLanes;
  }
#endif

  // The rest (and characters with overrides) one at a time.
  for (; s < states.size(); ++s) {
    const ProfileOverrides* ov = overrides.empty() ? nullptr : overrides[s];
    float in[kProfileInputCount];
    inputs_of(s, in);
    float value[kProfileOutputCount];
    std::memcpy(value, p.base_, sizeof(value));
    if (ov != nullptr)
      for (int i = 0; i < ov->base_count; ++i) value[ov->base[i].output] = ov->base[i].value;
    const bool curve_overrides = ov != nullptr && ov->curve_count > 0;
    for (size_t t = 0; t < term_count; ++t) {
      const Profile::Term& term = terms[t];
      float x = 0.0f;
      for (int k = 0; k < term.input_count; ++k) {
        const Profile::Input& w = weights[term.first_input + k];
        x += w.weight * in[w.input];
      }
      const Curve* curve = &curves[t];
      if (curve_overrides) {
        for (int i = 0; i < ov->curve_count; ++i)
          if (ov->curve[i].term == t) curve = &ov->curve[i].curve;
      }
      value[term.output] = combine(term.combine, value[term.output], curve->Evaluate(x));
    }
    finish(value, 1, s);
  }
  return true;
}

}  // namespace enliven::mood
