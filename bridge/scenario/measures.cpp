// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The table of measures, the window, and the face and input measures. Every measure is
// computed from the recorded frames only (what the C API returned and what the scenario
// told the character), never from Enliven's internal state: eye_measures.cpp (lids, blinks,
// gaze, saccades), body_measures.cpp (breathing, grip), invariants.cpp.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "measures_internal.h"

namespace enliven::scenario {
namespace internal {

bool Fail(std::string* error, const std::string& text) {
  if (error) *error = text;
  return false;
}

const char* SideName(int side) { return side == 0 ? "left" : side == 1 ? "right" : "both"; }

namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The emotion named `name` (enl_emotion_name, any case), or -1.
int FindEmotion(const std::string& name) {
  for (int e = 0; e < ENL_EMOTION_COUNT; ++e)
    if (Lower(name) == enl_emotion_name(e)) return e;
  return -1;
}

// Facial prototypes as ARKit channels: HUMAN_DATA 5's EMFACS action units through its ARKit
// table (the same sets as tests/bridge/mood_test.cpp and tests/mood/default_profile_test.cpp).
// Relief has none (it is not one of the FACS basic emotions; the default profile's faint
// smile is a judgement, docs/mood.md).
struct Prototype {
  int emotion;
  std::vector<const char*> channels;
};
const std::vector<Prototype>& Prototypes() {
  static const std::vector<Prototype> table = {
      // Happiness: AU6 + AU12.
      {ENL_EMOTION_JOY, {"cheekSquintLeft", "cheekSquintRight", "mouthSmileLeft", "mouthSmileRight"}},
      // Sadness: AU1 + AU4 + AU15.
      {ENL_EMOTION_SADNESS,
       {"browInnerUp", "browDownLeft", "browDownRight", "mouthFrownLeft", "mouthFrownRight"}},
      // Anger: AU4 + AU5 + AU7 + AU23 (mouthPress, AU23/24).
      {ENL_EMOTION_ANGER,
       {"browDownLeft", "browDownRight", "eyeWideLeft", "eyeWideRight", "eyeSquintLeft",
        "eyeSquintRight", "mouthPressLeft", "mouthPressRight"}},
      // Fear: AU1 + AU2 + AU4 + AU5 + AU20 + AU26.
      {ENL_EMOTION_FEAR,
       {"browInnerUp", "browOuterUpLeft", "browOuterUpRight", "browDownLeft", "browDownRight",
        "eyeWideLeft", "eyeWideRight", "mouthStretchLeft", "mouthStretchRight", "jawOpen"}},
      // Surprise: AU1 + AU2 + AU5B + AU26.
      {ENL_EMOTION_SURPRISE,
       {"browInnerUp", "browOuterUpLeft", "browOuterUpRight", "eyeWideLeft", "eyeWideRight",
        "jawOpen"}},
      // Disgust: AU9 + AU15 + AU16.
      {ENL_EMOTION_DISGUST,
       {"noseSneerLeft", "noseSneerRight", "mouthFrownLeft", "mouthFrownRight",
        "mouthLowerDownLeft", "mouthLowerDownRight"}},
      // Contempt: R12A + R14A, one side (Enliven shows it on the left).
      {ENL_EMOTION_CONTEMPT, {"mouthSmileLeft", "mouthDimpleLeft"}},
  };
  return table;
}

// The rig morphs of an emotion's prototype, or false with the reason.
bool PrototypeMorphs(const CharacterTrace& t, const MeasureSpec& s, std::vector<int32_t>* morphs,
                     std::string* error) {
  if (s.emotion.empty()) return Fail(error, s.name + " needs an emotion (joy, sadness, ...)");
  const int e = FindEmotion(s.emotion);
  if (e < 0)
    return Fail(error, std::string("unknown emotion '") + s.emotion +
                           "' (joy, sadness, anger, fear, surprise, disgust, contempt)");
  const Prototype* p = nullptr;
  for (const Prototype& q : Prototypes())
    if (q.emotion == e) p = &q;
  if (!p)
    return Fail(error, std::string(enl_emotion_name(e)) +
                           " has no facial prototype (not a FACS basic emotion)");
  morphs->clear();
  for (const char* c : p->channels) {
    const int32_t m = t.rig.FindFace(c);
    if (m < 0)
      return Fail(error, std::string("the rig binds no ") + std::string(c) + " morph, which " +
                             enl_emotion_name(e) + "'s prototype needs");
    morphs->push_back(m);
  }
  return true;
}

// A frame's weight `m`, as a double (0 when a short frame lacks it: checked up front).
double W(const Frame& f, int32_t m) { return static_cast<double>(f.weights[static_cast<size_t>(m)]); }

bool CheckWeightCounts(const CharacterTrace& t, std::string* error) {
  for (size_t i = 0; i < t.frames.size(); ++i)
    if (t.frames[i].weights.size() != t.rig.morph_names.size())
      return Fail(error, std::string("frame ") + std::to_string(i) + " has " +
                             std::to_string(t.frames[i].weights.size()) + " weights, the rig " +
                             std::to_string(t.rig.morph_names.size()) + " morphs");
  return true;
}

}  // namespace

bool WeightSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  if (s.channel.empty()) return Fail(error, "weight needs a channel: a morph name");
  int32_t m = t.rig.FindMorph(s.channel);
  if (m < 0) m = t.rig.FindFace(s.channel);
  if (m < 0)
    return Fail(error, std::string("the rig has no morph target '") + s.channel +
                           "' (neither the rig's own name nor an ARKit channel it binds)");
  if (!CheckWeightCounts(t, error)) return false;
  out->values.resize(t.frames.size());
  for (size_t i = 0; i < t.frames.size(); ++i) out->values[i] = W(t.frames[i], m);
  return true;
}

bool BoneSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  static const char* const kComponents[] = {"rotX", "rotY",   "rotZ",   "posX",  "posY",
                                            "posZ", "scaleX", "scaleY", "scaleZ"};
  const size_t dot = s.channel.rfind('.');
  if (dot == std::string::npos || dot == 0)
    return Fail(error, "bone needs a channel ROLE_OR_BONE.rotX|rotY|rotZ|posX|posY|posZ|scaleX|"
                       "scaleY|scaleZ, not '" + s.channel + "'");
  const std::string who = s.channel.substr(0, dot), what = s.channel.substr(dot + 1);
  int component = -1;
  for (int c = 0; c < 9; ++c)
    if (what == kComponents[c]) component = c;
  if (component < 0)
    return Fail(error, std::string("unknown bone channel '") + what +
                           "' (rotX rotY rotZ posX posY posZ scaleX scaleY scaleZ)");
  // A role first (bone names may contain dots: the channel is split at the last one).
  int32_t bone = t.rig.FindRole(who);
  if (bone < 0)
    for (size_t b = 0; b < t.rig.bones.size(); ++b)
      if (t.rig.bones[b].name == who) bone = static_cast<int32_t>(b);
  if (bone < 0) return Fail(error, std::string("the rig has no role nor bone named '") + who + "'");
  const RigBone& rb = t.rig.bones[static_cast<size_t>(bone)];
  const glm::quat rest_r(rb.rotation[3], rb.rotation[0], rb.rotation[1], rb.rotation[2]);
  out->values.resize(t.frames.size());
  for (size_t i = 0; i < t.frames.size(); ++i) {
    // The bone's local transform: the frame's pose where driven, else rest (offset 0).
    const enl_bone_pose* pose = nullptr;
    for (const enl_bone_pose& p : t.frames[i].bones)
      if (p.bone_index == static_cast<uint32_t>(bone)) pose = &p;
    double v = component >= 6 ? 1.0 : 0.0;
    if (pose) {
      // The offset from rest as the C API's OFFSET space and the channel expressions define
      // it (bridge/runtime/src/expression_channels.cpp): rotation rest^-1 * local read as glm's XYZ
      // Euler angles in degrees, translation local - rest, scale local / rest.
      if (component < 3) {
        const glm::quat local(pose->rotation[3], pose->rotation[0], pose->rotation[1],
                              pose->rotation[2]);
        const glm::vec3 euler = glm::eulerAngles(glm::normalize(glm::inverse(rest_r) * local));
        v = static_cast<double>(euler[component]) * 57.29577951308232;
      } else if (component < 6) {
        v = static_cast<double>(pose->translation[component - 3]) - rb.translation[component - 3];
      } else {
        const double rest = rb.scale[component - 6];
        v = rest != 0.0 ? pose->scale[component - 6] / rest : NAN;
      }
    }
    out->values[i] = v;
  }
  return true;
}

bool InputSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out, std::string* error) {
  const std::string c = Lower(s.channel);
  const int emotion = FindEmotion(c);
  const char* const kNames[] = {"fatigue", "pain", "pleasure", "arousal", "dominance", "target",
                                "conversation"};
  int which = -1;
  for (int k = 0; k < 7; ++k)
    if (c == kNames[k]) which = k;
  if (which < 0 && emotion < 0)
    return Fail(error, std::string("unknown input '") + s.channel +
                           "' (fatigue pain pleasure arousal dominance target conversation, or an "
                           "emotion: joy sadness anger fear surprise disgust contempt relief)");
  out->values.resize(t.frames.size());
  for (size_t i = 0; i < t.frames.size(); ++i) {
    const FrameInputs& in = t.frames[i].inputs;
    const float v[7] = {in.fatigue, in.pain, in.pleasure, in.arousal, in.dominance,
                        in.has_target ? 1.0f : 0.0f, static_cast<float>(in.conversation)};
    out->values[i] = emotion >= 0 ? in.emotion[emotion] : v[which];
  }
  return true;
}

bool EmotionScoreSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out,
                        std::string* error) {
  std::vector<int32_t> morphs;
  if (!PrototypeMorphs(t, s, &morphs, error) || !CheckWeightCounts(t, error)) return false;
  out->values.resize(t.frames.size());
  for (size_t i = 0; i < t.frames.size(); ++i) {
    double sum = 0;
    for (int32_t m : morphs) sum += W(t.frames[i], m);
    out->values[i] = sum / static_cast<double>(morphs.size());
  }
  return true;
}

bool EmotionMarginSeries(const CharacterTrace& t, const MeasureSpec& s, Series* out,
                         std::string* error) {
  std::vector<int32_t> morphs;
  if (!PrototypeMorphs(t, s, &morphs, error) || !CheckWeightCounts(t, error)) return false;
  // The other face channels: every ARKit channel the rig binds but the prototype's, the
  // blinks and the gaze's (eyeBlink*, eyeLook*), which show the lids and eyes, not the
  // emotion.
  std::vector<int32_t> others;
  for (const FaceChannel& f : t.rig.face) {
    if (f.channel.rfind("eyeBlink", 0) == 0 || f.channel.rfind("eyeLook", 0) == 0) continue;
    if (std::find(morphs.begin(), morphs.end(), f.morph) == morphs.end()) others.push_back(f.morph);
  }
  out->values.resize(t.frames.size());
  for (size_t i = 0; i < t.frames.size(); ++i) {
    double lowest = 1e300, highest = 0;
    for (int32_t m : morphs) lowest = std::min(lowest, W(t.frames[i], m));
    for (int32_t m : others) highest = std::max(highest, W(t.frames[i], m));
    out->values[i] = lowest - highest;
  }
  return true;
}

bool PspiSeries(const CharacterTrace& t, const MeasureSpec&, Series* out, std::string* error) {
  // PSPI = AU4 + max(AU6, AU7) + max(AU9, AU10) + AU43 (Prkachin & Solomon 2008), each AU
  // 5 x its ARKit weight (HUMAN_DATA 5; both sides averaged), AU43 (eyes closed) 0 or 1.
  const char* const kChannels[10] = {"browDownLeft",    "browDownRight",    "cheekSquintLeft",
                                     "cheekSquintRight", "eyeSquintLeft",   "eyeSquintRight",
                                     "noseSneerLeft",   "noseSneerRight",   "mouthUpperUpLeft",
                                     "mouthUpperUpRight"};
  int32_t m[10];
  for (int k = 0; k < 10; ++k) {
    m[k] = t.rig.FindFace(kChannels[k]);
    if (m[k] < 0)
      return Fail(error, std::string("pspi needs the ARKit channel ") + kChannels[k] +
                             ", which the rig does not bind");
  }
  if (!CheckWeightCounts(t, error)) return false;
  std::vector<double> lid[2];
  if (!EyeClosures(t, &lid[0], &lid[1], error)) return false;
  out->values.resize(t.frames.size());
  for (size_t i = 0; i < t.frames.size(); ++i) {
    const Frame& f = t.frames[i];
    auto au = [&](int k) { return 2.5 * (W(f, m[k]) + W(f, m[k + 1])); };
    const double au43 = lid[0][i] >= kPerclosClosure && lid[1][i] >= kPerclosClosure ? 1.0 : 0.0;
    out->values[i] = au(0) + std::max(au(2), au(4)) + std::max(au(6), au(8)) + au43;
  }
  return true;
}

bool FindSpan(const CharacterTrace& t, const Window& w, Span* span, std::string* error) {
  bool any = false;
  for (size_t i = 0; i < t.frames.size(); ++i) {
    const double time = t.frames[i].time;
    if (time < w.from || (w.to >= 0 && time > w.to)) continue;
    if (!any) span->first = i;
    span->last = i;
    any = true;
  }
  if (any) return true;
  char text[160];
  if (t.frames.empty()) return Fail(error, std::string("the trace of '") + t.id + "' has no frames");
  std::snprintf(text, sizeof(text), "no frames in the window [%g, %s] s (the trace spans [%g, %g] s)",
                w.from, w.to < 0 ? "end" : std::to_string(w.to).c_str(), t.frames.front().time,
                t.frames.back().time);
  return Fail(error, text);
}

}  // namespace internal

namespace {

using namespace internal;

using SeriesFn = bool (*)(const CharacterTrace&, const MeasureSpec&, Series*, std::string*);
using EventsFn = bool (*)(const CharacterTrace&, const MeasureSpec&, std::vector<Event>*,
                          std::string*);
using ScalarFn = bool (*)(const CharacterTrace&, const MeasureSpec&, const Span&, double*,
                          std::string*);

struct Entry {
  MeasureInfo info;
  SeriesFn series = nullptr;
  EventsFn events = nullptr;
  ScalarFn scalar = nullptr;
};

constexpr MeasureKind kFrame = MeasureKind::kPerFrame;
constexpr MeasureKind kEvent = MeasureKind::kPerEvent;
constexpr MeasureKind kScalar = MeasureKind::kScalar;

// The summaries are docs/scenarios.md's definitions: say exactly what is computed.
const std::vector<Entry>& Table() {
  static const std::vector<Entry> table = {
      {{"weight", kFrame, "", "channel",
        "Weight of one morph target per frame, [0, 1]. channel: the rig's morph name, or an "
        "ARKit channel the rig binds (e.g. eyeBlinkLeft on a rig that spells it eyeBlink_L)."},
       WeightSeries},
      {{"bone", kFrame, "deg, model units or factor", "channel",
        "A bone's offset from rest per frame, as channel expressions read it. channel: "
        "ROLE_OR_BONE.COMPONENT (a role such as head first, else a bone name; split at the last "
        "dot). rotX rotY rotZ: glm's XYZ Euler angles of rest^-1 * local, degrees; posX posY "
        "posZ: local - rest translation (parent space); scaleX scaleY scaleZ: local / rest "
        "scale. An undriven bone reads 0 (scales 1)."},
       BoneSeries},
      {{"eyelid_closure", kFrame, "", "side",
        "Each eye's lid closure per frame, [0, 1]: its eyeBlinkLeft/Right weight, or on a rig "
        "without those the weight of the morph that the binding report says a blink expression "
        "moves, over its bind weight. side: 0 left, 1 right, -1 the mean of both."},
       LidSeries},
      {{"head_yaw_deg", kFrame, "deg", "",
        "Yaw of the head per frame (neck + head): the rig's facing carried through the head "
        "bone's motion from rest (now * rest_model^-1 * forward), in the facing carried by the "
        "neck's parent (the bone the neck, else the head, hangs from; the root's world "
        "transform when there is none). > 0 towards the character's own left, (-180, 180]. "
        "Needs a head bone."},
       HeadYawSeries},
      {{"head_pitch_deg", kFrame, "deg", "",
        "Pitch of the head per frame, as head_yaw_deg: elevation of the head's forward above "
        "the neck parent's forward-left plane, > 0 up."},
       HeadPitchSeries},
      {{"gaze_yaw_deg", kFrame, "deg", "",
        "Yaw of the gaze per frame (neck + head + eyes): the mean of the two eye bones' "
        "forwards, in the neck parent's facing as head_yaw_deg. Needs both eye bones."},
       GazeYawSeries},
      {{"gaze_pitch_deg", kFrame, "deg", "",
        "Pitch of the gaze per frame, as gaze_yaw_deg, > 0 up. Needs both eye bones."},
       GazePitchSeries},
      {{"eye_yaw_deg", kFrame, "deg", "side",
        "Yaw of an eye in the head per frame: the eye bone's forward in the facing carried by "
        "the head bone, > 0 towards the character's left. side: 0 left, 1 right, -1 the mean "
        "of both. Needs eye bones."},
       EyeYawSeries},
      {{"eye_pitch_deg", kFrame, "deg", "side",
        "Pitch of an eye in the head per frame, as eye_yaw_deg, > 0 up. Needs eye bones."},
       EyePitchSeries},
      {{"gaze_target_error_deg", kFrame, "deg", "",
        "Angle per frame between the gaze ray (from the midpoint of the two eye bones along "
        "the mean of their forwards) and the direction from that point to the attention "
        "target. Frames without a target are left out. Needs both eye bones."},
       TargetErrorSeries},
      {{"breath_signal", kFrame, "see summary", "",
        "The chest's breathing motion per frame, from the first of: the breastbone's scale "
        "offset (mean of its three scale factors over rest, minus 1); the mean length of the "
        "shoulders' translation offsets (their lift, in their parent's units); the chest's "
        "pitch in its parent's facing, degrees (which carries the idle noise too)."},
       BreathSeries},
      {{"grip_curl_deg", kFrame, "deg", "side",
        "Mean flexion per frame of the bound and driven finger joints (thumb, index, middle, "
        "ring, little; metacarpal to distal) of a hand: each joint's angle of rotation from "
        "rest, 2 acos|w| of rest^-1 * local. side: 0 left, 1 right, -1 both hands."},
       GripSeries},
      {{"emotion_score", kFrame, "", "emotion",
        "Mean weight per frame of the emotion's facial prototype, as ARKit channels from "
        "HUMAN_DATA 5's action units: joy AU6+12 (cheekSquint, mouthSmile), sadness AU1+4+15, "
        "anger AU4+5+7+23, fear AU1+2+4+5+20+26, surprise AU1+2+5+26, disgust AU9+15+16, "
        "contempt R12A+R14A (mouthSmileLeft, mouthDimpleLeft). Relief has none. Needs every "
        "channel of the prototype bound."},
       EmotionScoreSeries},
      {{"emotion_margin", kFrame, "", "emotion",
        "Per frame, the weakest channel of the emotion's prototype (emotion_score's sets) "
        "minus the strongest other ARKit channel the rig binds (eyeBlink* and eyeLook* "
        "excluded: they show the lids and the gaze): > 0 when the prototype dominates the "
        "face."},
       EmotionMarginSeries},
      {{"pspi", kFrame, "", "",
        "Prkachin and Solomon Pain Intensity per frame, 0..16: AU4 + max(AU6, AU7) + max(AU9, "
        "AU10) + AU43, each AU 5 x the mean of its left and right ARKit weights (browDown, "
        "cheekSquint, eyeSquint, noseSneer, mouthUpperUp; HUMAN_DATA 5), AU43 1 when both "
        "eyelid_closure values are >= 0.8."},
       PspiSeries},
      {{"input", kFrame, "", "channel",
        "What the scenario told the character at each frame, for plots: channel fatigue, pain, "
        "pleasure, arousal, dominance, target (1 while a target is set, else 0), conversation "
        "(0 idle, 1 listening, 2 speaking), or an emotion name (its target intensity)."},
       InputSeries},

      {{"blink_close_ms", kEvent, "ms", "side, threshold",
        "Closing time of each blink (blinks as blinks_per_minute finds them), from the mean "
        "closure of the two eyes (side -1) or the one eye: the time from 10% to 90% of the "
        "rise from the lowest closure in the 0.3 s before the blink to its peak, "
        "interpolated between frames and divided by 0.8 (so exact for a lid closing at "
        "constant speed). The event's time is its start: the 10% crossing minus an eighth of "
        "the 10-90% time."},
       nullptr, BlinkCloseEvents},
      {{"blink_reopen_ms", kEvent, "ms", "side, threshold",
        "Reopening time of each blink: from 90% to 10% of the fall from the peak to the lowest "
        "closure in the 0.6 s after the blink (before the next one), interpolated, divided by "
        "0.8."},
       nullptr, BlinkReopenEvents},
      {{"blink_duration_ms", kEvent, "ms", "side, threshold",
        "Duration of each blink: from its start (10% rise extended back by an eighth of the "
        "10-90% time) to its end (10% fall extended on by an eighth of the 90-10% time): "
        "closing + time held closed + reopening."},
       nullptr, BlinkDurationEvents},
      {{"saccade_amplitude_deg", kEvent, "deg", "side, threshold",
        "Amplitude of each saccade: a run of consecutive frames whose eye-in-head angular "
        "speed (angle between the eye's direction in the head's facing at a frame and at the "
        "one before, over the time between them) exceeds a fifth of threshold, with at least "
        "one frame above threshold (default 50 deg/s); the angle between the direction at the "
        "frame before the run and at its last frame. side: one eye or (-1) the mean direction "
        "of both. Needs eye bones."},
       nullptr, SaccadeAmplitudeEvents},
      {{"saccade_peak_speed_deg_s", kEvent, "deg/s", "side, threshold",
        "Peak eye-in-head angular speed of each saccade (saccade_amplitude_deg's): the largest "
        "frame-to-frame speed in the run, so a frame's mean speed (at 30 fps a short saccade "
        "reads below its true peak)."},
       nullptr, SaccadePeakSpeedEvents},

      {{"blinks_per_minute", kScalar, "1/min", "side, threshold",
        "Blinks that start in the window per minute of it. A blink: both eyes' closure "
        "(min(left, right); with side 0 or 1 that eye's) rises past threshold (default 0.5, "
        "past half closed: every spontaneous blink including the partial ones, while the lids "
        "lowered by fatigue or a downward gaze stay below) and falls back under it; one that "
        "is closed at the trace's start or end is not counted."},
       nullptr, nullptr, BlinkRate},
      {{"winks", kScalar, "count", "side, threshold",
        "Number of winks that start in the window: one eye's closure rises past threshold "
        "(default 0.5) and falls back while the other eye stays under 0.3. side: winks of "
        "that eye; -1 either."},
       nullptr, nullptr, WinkCount},
      {{"perclos", kScalar, "", "side, threshold",
        "PERCLOS P80 (Wierwille 1994): the fraction of the window's time, frames weighted by "
        "the time since the previous frame, with the eyelid closure (side -1: the mean of both "
        "eyes) at or above threshold (default 0.8)."},
       nullptr, nullptr, Perclos},
      {{"breaths_per_minute", kScalar, "1/min", "",
        "Breathing rate over the window from breath_signal: its peaks and troughs are found "
        "on the signal smoothed by a centred 0.2 s moving average, with a hysteresis of a "
        "quarter of the smoothed signal's 5-95 percentile range (so the idle noise and frame "
        "jitter do not count), then placed on the recorded signal (its extreme within 0.1 s, "
        "refined by a parabola through that frame and its two neighbours); extremes at the "
        "window's edges are dropped. 60 x (troughs - 1) / (time from the first trough to the "
        "last). Needs two troughs in the window."},
       nullptr, nullptr, BreathRate},
      {{"ie_ratio", kScalar, "", "",
        "Inhale time over exhale time (I:E, e.g. 0.6 for 1:1.65) over the window's complete "
        "breaths, from breaths_per_minute's troughs and peaks: the sum of trough-to-peak times "
        "over the sum of peak-to-next-trough times. From the chest (no breastbone or shoulders "
        "driven) its idle noise, of the breath's own size and frequency, biases it."},
       nullptr, nullptr, IeRatio},
      {{"saccades_per_second", kScalar, "1/s", "side, threshold",
        "Saccades (saccade_amplitude_deg's, threshold default 50 deg/s) that start in the "
        "window, per second of it."},
       nullptr, nullptr, SaccadeRate},
      {{"gaze_on_target", kScalar, "", "threshold",
        "Fraction of the window's time with a target set during which gaze_target_error_deg is "
        "at most threshold (default 5 deg); frames weighted by the time since the previous "
        "frame. Needs a target in the window and both eye bones."},
       nullptr, nullptr, GazeOnTarget},
  };
  return table;
}

const Entry* FindEntry(const std::string& name) {
  for (const Entry& e : Table())
    if (name == e.info.name) return &e;
  return nullptr;
}

bool CheckSpec(const MeasureSpec& s, std::string* error) {
  if (s.side < -1 || s.side > 1)
    return Fail(error, s.name + ": side " + std::to_string(s.side) + " is not -1, 0 or 1");
  if (!std::isfinite(s.threshold) || s.threshold < 0)
    return Fail(error, s.name + ": threshold must be finite and >= 0");
  return true;
}

}  // namespace

const std::vector<MeasureInfo>& MeasureNames() {
  static const std::vector<MeasureInfo> names = [] {
    std::vector<MeasureInfo> v;
    for (const Entry& e : Table()) v.push_back(e.info);
    return v;
  }();
  return names;
}

const MeasureInfo* FindMeasure(const std::string& name) {
  for (const MeasureInfo& m : MeasureNames())
    if (name == m.name) return &m;
  return nullptr;
}

bool Measure(const CharacterTrace& trace, const MeasureSpec& spec, const Window& window,
             std::vector<double>* values, std::vector<double>* value_times, std::string* error) {
  const Entry* e = FindEntry(spec.name);
  if (!e) return Fail(error, std::string("unknown measure '") + spec.name + "'");
  if (!CheckSpec(spec, error)) return false;
  Span span;
  if (!FindSpan(trace, window, &span, error)) return false;
  std::vector<double> v, times;
  if (e->series) {
    Series s;
    if (!e->series(trace, spec, &s, error)) return false;
    for (size_t i = span.first; i <= span.last; ++i) {
      if (!s.Has(i)) continue;
      v.push_back(s.values[i]);
      times.push_back(trace.frames[i].time);
    }
    if (v.empty())
      return Fail(error, spec.name + " has no value in the window (e.g. no target was set)");
  } else if (e->events) {
    std::vector<Event> events;
    if (!e->events(trace, spec, &events, error)) return false;
    const double from = trace.frames[span.first].time, to = trace.frames[span.last].time;
    for (const Event& ev : events) {
      if (ev.time < from || ev.time > to) continue;
      v.push_back(ev.value);
      times.push_back(ev.time);
    }
  } else {
    double x = 0;
    if (!e->scalar(trace, spec, span, &x, error)) return false;
    v.push_back(x);
    times.push_back(trace.frames[span.first].time);
  }
  if (values) *values = std::move(v);
  if (value_times) *value_times = std::move(times);
  return true;
}

bool MeasureSeries(const CharacterTrace& trace, const MeasureSpec& spec,
                   std::vector<double>* values, std::string* error) {
  const Entry* e = FindEntry(spec.name);
  if (!e) return Fail(error, std::string("unknown measure '") + spec.name + "'");
  if (!e->series) return Fail(error, spec.name + " is not a per-frame measure");
  if (!CheckSpec(spec, error)) return false;
  Series s;
  if (!e->series(trace, spec, &s, error)) return false;
  // Frames without a value (no target) are NaN, which plots leave as gaps.
  for (size_t i = 0; i < s.values.size(); ++i)
    if (!s.Has(i)) s.values[i] = NAN;
  if (values) *values = std::move(s.values);
  return true;
}

}  // namespace enliven::scenario
