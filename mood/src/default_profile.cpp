// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The built-in profile. It is plain profile JSON, loaded by the same loader as any file
// (tests/mood/default_profile_test.cpp checks what it does), so the sources travel with
// the numbers as comments. "HUMAN_DATA n" is a section of shared/HUMAN_DATA.md.
#include <new>
#include <string_view>

#include "enliven/mood/profile.h"

namespace enliven::mood {
namespace {

constexpr std::string_view kDefaultProfileJson = R"json(
// Enliven's default profile.
//
// Face: FACS action units on the ARKit channels (HUMAN_DATA 5: the emotion prototypes and
// the ARKit -> AU table). An AU's intensity is weight x 5 (HUMAN_DATA 5), so the FACS
// intensity letters read A trace 0.2, B slight 0.4, C marked 0.6, D severe 0.8, E max 1.
// An emotion at 1 shows its prototype at about C-D; the letter per AU is judgement unless a
// source is given.
//
// Blending. Per face channel, the emotion and pain terms come first and combine with "max":
// FACS scores one intensity per action unit, so two emotions that both use AU4 contract the
// brow lowerer once, as hard as the stronger asks. Adding them would reach the clamp at once
// (pain browDown 1 + anger 0.7) and lose the gradation. Different AUs still mix freely,
// channel by channel, which is how blends read (fear + surprise shows both brow sets).
// The tonic layers (fatigue, the mood's pleasure) come last and "add": they persist under
// whatever emotion is active, so a tired face keeps its droop when it also frowns.
// Drives "add" throughout (independent causes of faster breathing or a tighter grip add
// up, then the drive's range clamps), except eyelid_baseline: the lid rests at one height,
// the max of what fatigue and pain ask.
//
// The mood terms read the EFFECTIVE pleasure/arousal/dominance, which every emotion also
// pushes (AffectState; ALMA's layering), so e.g. fear raises arousal-driven drives too.
{
  "enliven_profile": 1,
  "name": "default",
  "outputs": {
    // ---- AU1 inner brow raiser: sadness 1+4+15, fear 1+2+4+5+20+26, surprise 1+2+5B+26.
    "browInnerUp": {"terms": [
      {"inputs": {"sadness": 1}, "curve": [[0, 0], [1, 0.6]], "combine": "max"},   // C
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.7]], "combine": "max"},      // C-D
      {"inputs": {"surprise": 1}, "curve": [[0, 0], [1, 0.6]], "combine": "max"},  // C
      // Tired faces are read as sadder (Sundelin 2013, Sleep 36:1355): a little AU1.
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, 0.2]], "combine": "add"}
    ]},
    // ---- AU2 outer brow raiser: fear, surprise.
    "browOuterUpLeft": {"terms": [
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"},
      {"inputs": {"surprise": 1}, "curve": [[0, 0], [1, 0.6]], "combine": "max"}
    ]},
    "browOuterUpRight": {"terms": [
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"},
      {"inputs": {"surprise": 1}, "curve": [[0, 0], [1, 0.6]], "combine": "max"}
    ]},
    // ---- AU4 brow lowerer: anger (D), sadness and fear (secondary, B-), pain.
    // Pain: PSPI = AU4 + max(AU6, AU7) + max(AU9, AU10) + AU43, 0..16 (Prkachin & Solomon
    // 2008, Pain 139:267). AffectState defines pain 1 as PSPI 16 of 16, so each PSPI term
    // reaches its maximum at pain 1: AU4, AU7 and AU10 at weight 1 (AU 5), AU43 shut.
    "browDownLeft": {"terms": [
      {"inputs": {"anger": 1}, "curve": [[0, 0], [1, 0.7]], "combine": "max"},
      {"inputs": {"sadness": 1}, "curve": [[0, 0], [1, 0.3]], "combine": "max"},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.3]], "combine": "max"},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 1.0]], "combine": "max"},
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, 0.1]], "combine": "add"}  // a little
    ]},
    "browDownRight": {"terms": [
      {"inputs": {"anger": 1}, "curve": [[0, 0], [1, 0.7]], "combine": "max"},
      {"inputs": {"sadness": 1}, "curve": [[0, 0], [1, 0.3]], "combine": "max"},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.3]], "combine": "max"},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 1.0]], "combine": "max"},
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, 0.1]], "combine": "add"}
    ]},
    // ---- AU5 upper lid raiser: anger (B), fear (C-D), surprise (5B: slight, B).
    "eyeWideLeft": {"terms": [
      {"inputs": {"anger": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.7]], "combine": "max"},
      {"inputs": {"surprise": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"}
    ]},
    "eyeWideRight": {"terms": [
      {"inputs": {"anger": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.7]], "combine": "max"},
      {"inputs": {"surprise": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"}
    ]},
    // ---- AU6 cheek raiser: joy 6+12 (the Duchenne smile), pain (PSPI: max(AU6, AU7), so
    // AU7 carries the score and AU6 may stay below it).
    "cheekSquintLeft": {"terms": [
      {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.45]], "combine": "max"},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 0.8]], "combine": "max"}
    ]},
    "cheekSquintRight": {"terms": [
      {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 0.45]], "combine": "max"},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 0.8]], "combine": "max"}
    ]},
    // ---- AU7 lid tightener: anger (B), pain (AU 5 at pain 1).
    "eyeSquintLeft": {"terms": [
      {"inputs": {"anger": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 1.0]], "combine": "max"}
    ]},
    "eyeSquintRight": {"terms": [
      {"inputs": {"anger": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 1.0]], "combine": "max"}
    ]},
    // ---- AU9 nose wrinkler: disgust 9+15+16 (C), pain (PSPI max(AU9, AU10): AU10 scores).
    "noseSneerLeft": {"terms": [
      {"inputs": {"disgust": 1}, "curve": [[0, 0], [1, 0.6]], "combine": "max"},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 0.8]], "combine": "max"}
    ]},
    "noseSneerRight": {"terms": [
      {"inputs": {"disgust": 1}, "curve": [[0, 0], [1, 0.6]], "combine": "max"},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 0.8]], "combine": "max"}
    ]},
    // ---- AU10 upper lip raiser: pain (AU 5 at pain 1).
    "mouthUpperUpLeft": {"terms": [
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 1.0]], "combine": "max"}
    ]},
    "mouthUpperUpRight": {"terms": [
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 1.0]], "combine": "max"}
    ]},
    // ---- AU12 lip corner puller: joy (D, 0.8, with an ease-out so that a little joy
    // already shows: y = 1.2 x - 0.4 x^2), relief (a small smile, judgement), contempt
    // (R12A+R14A, one side only: the left, so mouthSmileRight has no contempt term).
    // Then the mood: +/-0.15 at pleasure +/-1 (judgement; no published transfer function,
    // HUMAN_DATA 6).
    "mouthSmileLeft": {"terms": [
      {"inputs": {"joy": 1}, "curve": [
        {"x": 0, "y": 0, "interpolation": "hermite", "out_tangent": 1.2},
        {"x": 1, "y": 0.8, "in_tangent": 0.4}], "combine": "max"},
      {"inputs": {"relief": 1}, "curve": [[0, 0], [1, 0.25]], "combine": "max"},
      {"inputs": {"contempt": 1}, "curve": [[0, 0], [1, 0.3]], "combine": "max"},  // A-B
      {"inputs": {"pleasure": 1}, "curve": [[0, 0], [1, 0.15]], "combine": "add"}
    ]},
    "mouthSmileRight": {"terms": [
      {"inputs": {"joy": 1}, "curve": [
        {"x": 0, "y": 0, "interpolation": "hermite", "out_tangent": 1.2},
        {"x": 1, "y": 0.8, "in_tangent": 0.4}], "combine": "max"},
      {"inputs": {"relief": 1}, "curve": [[0, 0], [1, 0.25]], "combine": "max"},
      {"inputs": {"pleasure": 1}, "curve": [[0, 0], [1, 0.15]], "combine": "add"}
    ]},
    // ---- AU14 dimpler: contempt, one side (B, the signature of contempt).
    "mouthDimpleLeft": {"terms": [
      {"inputs": {"contempt": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"}
    ]},
    // ---- AU15 lip corner depressor: sadness (C-), disgust (B), then tonic layers:
    // drooping mouth corners when tired (Sundelin 2013) and the mood's displeasure.
    "mouthFrownLeft": {"terms": [
      {"inputs": {"sadness": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"},
      {"inputs": {"disgust": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"},
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, 0.15]], "combine": "add"},
      {"inputs": {"pleasure": -1}, "curve": [[0, 0], [1, 0.15]], "combine": "add"}
    ]},
    "mouthFrownRight": {"terms": [
      {"inputs": {"sadness": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"},
      {"inputs": {"disgust": 1}, "curve": [[0, 0], [1, 0.4]], "combine": "max"},
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, 0.15]], "combine": "add"},
      {"inputs": {"pleasure": -1}, "curve": [[0, 0], [1, 0.15]], "combine": "add"}
    ]},
    // ---- AU16 lower lip depressor: disgust (B-).
    "mouthLowerDownLeft": {"terms": [
      {"inputs": {"disgust": 1}, "curve": [[0, 0], [1, 0.3]], "combine": "max"}
    ]},
    "mouthLowerDownRight": {"terms": [
      {"inputs": {"disgust": 1}, "curve": [[0, 0], [1, 0.3]], "combine": "max"}
    ]},
    // ---- AU20 lip stretcher: fear (C-).
    "mouthStretchLeft": {"terms": [
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"}
    ]},
    "mouthStretchRight": {"terms": [
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"}
    ]},
    // ---- AU23 lip tightener: anger 4+5+7+23. ARKit has no AU23 channel; mouthPress (AU24,
    // lip presser, HUMAN_DATA 5) is the nearest (C-).
    "mouthPressLeft": {"terms": [
      {"inputs": {"anger": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"}
    ]},
    "mouthPressRight": {"terms": [
      {"inputs": {"anger": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"}
    ]},
    // ---- AU26 jaw drop: fear (B-), surprise (C-).
    "jawOpen": {"terms": [
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.3]], "combine": "max"},
      {"inputs": {"surprise": 1}, "curve": [[0, 0], [1, 0.5]], "combine": "max"}
    ]},

    // ================================ drives ================================
    // Blink rate: rises with sleep loss (Eur Neurol 2003;50:176; Barbato 2007, HUMAN_DATA 1),
    // x1.5 at fatigue 1 (judgement on the size). State anxiety correlates with blink rate
    // (r = .42), yet fear films lowered it most (Tomashin 2025, PLOS One): +0.3 at arousal
    // 1 and -0.25 at fear 1, sizes judgement, so fear nets about -0.07 (its arousal 0.6).
    "blink_rate_scale": {"base": 1, "terms": [
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, 0.5]]},
      {"inputs": {"arousal": 1}, "curve": [[0, 0], [1, 0.3]]},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, -0.25]]}
    ]},
    // Resting lid: hanging lids when tired (Sundelin 2013), 0.35 at fatigue 1, open enough
    // to read as droopy and not asleep (judgement). Pain closes the eyes (AU43 in PSPI);
    // 0.9 at pain 1, over HUMAN_DATA 5's 0.8 "closed" threshold, so the score counts it.
    "eyelid_baseline": {"base": 0, "terms": [
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, 0.35]], "combine": "max"},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [0.5, 0.1], [1, 0.9]], "combine": "max"}
    ]},
    // Reopening time rises with fatigue (Caffier 2003, EJAP 89:319); twice as slow at
    // fatigue 1 (judgement; the blink drive allows 0.5..4).
    "blink_reopen_scale": {"base": 1, "terms": [
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, 1.0]]}
    ]},
    // Closures > 0.5 s: 0.2 % of blinks when alert (Ousler 2014), about none; their share
    // rises with fatigue (Caffier 2003). PERCLOS (P80, the share of a minute with the eyes
    // >= 80 % closed) passes the proposed 10 % threshold at the first 1 s microsleep
    // (VSS 2012, HUMAN_DATA 1). 6/min of >= 1 s closures hold the eyes shut >= 6 s a minute:
    // 10 % on their own, before the blinks' own share. Low until fatigue is high.
    "long_closure_per_min": {"base": 0, "terms": [
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [0.5, 0.3], [0.8, 1.5], [1, 6]]}
    ]},
    // Breathing: 12/min at calm rest, the bottom of the adult 12-20 range (HUMAN_DATA 4:
    // rest 13.2/min with a 21 % frequency CV). Anxiety raises the rate (Kato 2017; Masaoka
    // & Homma): 20 at arousal 1, 10 at -1 (judgement). Pain and exhaustion (read as
    // physical: breathless) also reach 20 (judgement). Together they add, clamped at 40;
    // maximal exercise is 36 +- 9 (Blackie 1991).
    "breathing_rate": {"base": 12, "terms": [
      {"inputs": {"arousal": 1}, "curve": [[-1, -2], [0, 0], [1, 8]]},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 8]]},
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, 8]]}
    ]},
    // Depth: sighs (>= 2x tidal volume) bring relief (Vlemincx 2010) and come with low
    // valence (HUMAN_DATA 6): relief and sadness deepen the breath. Anxiety shortens
    // inspiration and expiration (Kato 2017) and pain guards it: shallower. Sizes judgement.
    "breathing_depth": {"base": 1, "terms": [
      {"inputs": {"relief": 1}, "curve": [[0, 0], [1, 0.5]]},
      {"inputs": {"sadness": 1}, "curve": [[0, 0], [1, 0.3]]},
      {"inputs": {"arousal": 1}, "curve": [[0, 0], [1, -0.2]]},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, -0.3]]}
    ]},
    // Saccades: the anxious scan more (arousal, fear), the tired less. Judgement: no
    // source in HUMAN_DATA gives a size.
    "saccade_rate_scale": {"base": 1, "terms": [
      {"inputs": {"arousal": 1}, "curve": [[-1, -0.3], [0, 0], [1, 0.5]]},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.5]]},
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, -0.4]]}
    ]},
    "saccade_amplitude_scale": {"base": 1, "terms": [
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.3]]},
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, -0.3]]}
    ]},
    // Gaze pitch, degrees: the tired look down (-10 at fatigue 1), so do the sad (-8) and
    // the submissive (-5 at dominance -1). Judgement.
    "gaze_pitch_offset_deg": {"base": 0, "terms": [
      {"inputs": {"fatigue": 1}, "curve": [[0, 0], [1, -10]]},
      {"inputs": {"sadness": 1}, "curve": [[0, 0], [1, -8]]},
      {"inputs": {"dominance": 1}, "curve": [[-1, -5], [0, 0]]}
    ]},
    // Idle noise: livelier when aroused, stiller when calm; fear trembles, pain winces.
    // Judgement.
    "head_noise_scale": {"base": 1, "terms": [
      {"inputs": {"arousal": 1}, "curve": [[-1, -0.3], [0, 0], [1, 0.5]]},
      {"inputs": {"fear": 1}, "curve": [[0, 0], [1, 0.5]]}
    ]},
    "face_noise_scale": {"base": 1, "terms": [
      {"inputs": {"arousal": 1}, "curve": [[-1, -0.3], [0, 0], [1, 0.6]]},
      {"inputs": {"pain": 1}, "curve": [[0, 0], [1, 0.5]]}
    ]},
    // Grip: 0.2 at rest (the grip controller's default). Anger, fear and pain clench: one
    // weighted sum, so together they saturate at the curve's end instead of stacking
    // (anger 1 alone: 0.2 + 0.55 + its arousal 0.59 x 0.1 = 0.81). Relief and calm (low
    // arousal) loosen. Judgement.
    "grip_tension": {"base": 0.2, "terms": [
      {"inputs": {"anger": 1, "fear": 0.7, "pain": 0.9}, "curve": [[0, 0], [1, 0.55]]},
      {"inputs": {"arousal": 1}, "curve": [[-1, -0.1], [0, 0], [1, 0.1]]},
      {"inputs": {"relief": 1}, "curve": [[0, 0], [1, -0.15]]}
    ]}
  },
  // VRM 1.0 overrideBlink (expressions.md, "Procedural override"), per eye: a lid
  // tightener (AU7, anger and pain) already closes part of that eye, so its blink closes
  // only the rest of the way and the lid does not close twice (VRM's "eyes close twice"
  // example). "blend", not "block": block stops every blink while the weight is > 0 at
  // all, and an emotion that decays exponentially (AffectJob) stays above 0 long after it
  // stops showing. Not listed: cheekSquint (AU6 raises the cheek, the lid stays open, and
  // a smiling person blinks as often as anyone), and eyeBlink itself (the mood's lid is
  // already the resting lid that the blink closes from, character_pool.cpp's WriteFace).
  "blink_override": {"eyeSquintLeft": "blend", "eyeSquintRight": "blend"}
}
)json";

}  // namespace

std::string_view DefaultProfileJson() { return kDefaultProfileJson; }

const Profile& DefaultProfile() {
  // Parsed once. The tests prove the text loads, so a failure here is the allocator's:
  // throw, so that the static is initialised again on the next call, instead of keeping
  // an empty profile (a blank face) for the rest of the process.
  static const Profile profile = [] {
    Profile p;
    if (!LoadProfileFromJson(kDefaultProfileJson, "default_profile.cpp", &p, nullptr))
      throw std::bad_alloc();
    return p;
  }();
  return profile;
}

}  // namespace enliven::mood
