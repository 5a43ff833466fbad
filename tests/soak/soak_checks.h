// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The soak's long-run checks (docs/testing.md, "Soak"), kept apart from the script that
// drives the contexts: which channels of a rig Enliven animates all the time (blinks,
// breathing, the head), the watch that no such channel stays still for a window, the
// pose figures of the first and the last simulated hour and the test that they agree.
// Everything is read from the pose the C API returns; nothing here calls into a context
// per frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "enliven/enliven.h"

namespace enliven::soak {

/// A rotation as x, y, z, w (the C API's order).
struct Quat {
  double x = 0, y = 0, z = 0, w = 1;
};

/// The channels of one rig the soak's long-run checks read, resolved through the C API
/// from its binding report and bones (built when the rig's first character is made: morph
/// names come from a character).
struct RigChannels {
  bool resolved = false;
  /// Each eye's closure morph: the eyeBlinkLeft/Right face channel, else the first morph
  /// of the rig's own blinkLeft/blinkRight expression (VRM presets). -1: not shown.
  int32_t blink[2] = {-1, -1};
  /// The breathing bone (a driven slot): the breastbone, whose scale only breathing moves,
  /// else the chest (breathing pitches it; idle noise turns it too). -1: neither is bound.
  int32_t breath = -1;
  bool breath_is_breastbone = false;
  float breastbone_rest_scale[3] = {1, 1, 1};
  /// The head (a driven slot), -1 when unbound, and what its yaw is measured in: the chain
  /// from the neck's parent down to the head (each bone's driven slot, -1 at rest, and its
  /// rest rotation), and the rig's facing in the neck parent's frame.
  int32_t head = -1;
  struct ChainBone {
    int32_t slot;
    Quat rest;
  };
  std::vector<ChainBone> chain;
  double forward[3] = {0, 0, 1}, up[3] = {0, 1, 0};
  std::vector<std::string> morph_names;

  bool WatchesAnything() const {
    return blink[0] >= 0 || blink[1] >= 0 || breath >= 0 || head >= 0;
  }
};

/// Resolves `out` for `rig`, on which `character` lives (context A's handles).
bool ResolveRigChannels(const enl_context* context, enl_rig rig, enl_character character,
                        RigChannels* out, std::string* error);

/// The head chain's yaw in degrees (> 0 towards the character's left, as enl_gaze_state's
/// head_yaw_deg) from LOCAL poses: the rig's forward turned by the chain's rotation from
/// rest, about the rig's up, both in the neck parent's frame.
double HeadYawDeg(const RigChannels& rig, const enl_bone_pose* poses);

// ---- No channel stuck -------------------------------------------------------------------

enum WatchedChannel : int { kBlinkLeft, kBlinkRight, kBreath, kHead, kWatchedCount };
const char* WatchedChannelName(int channel);

/// One character's watch: each channel's value when it last moved (by more than its
/// epsilon), and when. A channel is stuck when it has not moved for `window` simulated
/// seconds while not excused: the sliding-window form of "moves within every window".
struct StuckWatch {
  float ref[kWatchedCount][4] = {};
  double since[kWatchedCount] = {};
  bool started = false;
};

/// The per-component change a channel must exceed to count as moving. Weights: 1e-4 is
/// far below any blink (a closure passes 0.5) and above float noise. Bones: a quaternion
/// component or a scale of 1e-5 is ~0.001 degree or 0.001 %, below the smallest motion the
/// script leaves running (idle noise at 0.02 of its default, breathing at depth 0.01: the
/// excusal thresholds in soak.cpp), far above rounding.
constexpr float kWeightEpsilon = 1e-4f;
constexpr float kBoneEpsilon = 1e-5f;

/// Reads a channel's current components (1 for a weight, 3 for a scale, 4 for a rotation)
/// into `out`; returns how many, 0 when the rig does not bind it.
int ReadChannel(const RigChannels& rig, int channel, const float* weights,
                const enl_bone_pose* poses, float out[4]);

// ---- First and last hour -----------------------------------------------------------------

/// A figure's two hours: mean, its standard error, the clusters behind each.
struct HourComparison {
  std::string name;
  double mean[2] = {}, se[2] = {};
  int clusters[2] = {};
  double t = 0, df = 0, bound = 0;
  bool tested = false, differs = false;
};

/// The pose figures of the first and the last simulated hour of a run of at least 2 h,
/// gathered per cluster: every character's frames in one 5-minute block (per rig for a
/// rig's morph weights). The hours' means are ratio estimators (sum over clusters /
/// exposure) and their variances the cluster (batch-means) variance. Clusters are blocks
/// of time across the whole crowd, not per character: the context-wide settings the script
/// changes (gaze and affect descs, profile reloads) move every character at once, and per
/// character clusters of the same minutes then pass for independent when they are not
/// (measured: |head yaw| gave t = 6.1 between two hours of one stationary run that way).
class HourStats {
 public:
  /// Block length: several times what the script holds a state for (a character lives
  /// ~3.7 min between recreations, keeps a blink rate or an override for 1-2 min; descs
  /// change every ~45 s, profiles every 15-90 s), so neighbouring blocks are close to
  /// independent, and 12 of them an hour leave Student's t enough degrees of freedom.
  static constexpr double kBlockSeconds = 300.0;
  static constexpr int kBlocksPerHour = 12;
  /// An hour needs this many blocks with data for its variance to mean something.
  static constexpr int kMinClusters = 8;

  /// `morphs[r]`: rig r's morph count; `rig_names[r]`: its name.
  HourStats(double seconds, const std::vector<uint32_t>& morphs,
            const std::vector<std::string>& rig_names);

  /// Figure ids: 0 blinks/min, 1 breaths/min, 2 |head yaw| in degrees, then each rig's morphs.
  enum Figure : int { kBlinksPerMin, kBreathsPerMin, kHeadYaw, kFirstWeight };

  /// Which hour `t` is in: 0, 1 or -1 (neither).
  int HourOf(double t) const;

  /// One character's checked frame at time t (its pose after the update), `elapsed`
  /// simulated seconds after its previous one (or its creation). Blinks and breaths
  /// counted at this frame; `yaw_deg` NaN when the rig has no head.
  struct Sample {
    uint32_t rig;
    double t, elapsed;
    bool shows_blinks, shows_breaths;
    int blinks, breaths;
    double yaw_deg;
    const float* weights;
    uint32_t morphs;
  };
  /// Never allocates.
  void Add(const Sample& s);

  /// Compares the hours, each figure with Welch's t on the cluster means, against one
  /// bound for the whole family (Bonferroni, `alpha` overall). Weights identical in both
  /// hours with no variance (morphs Enliven does not drive) are left out.
  std::vector<HourComparison> Compare(double alpha) const;
  std::string FigureName(int figure) const;
  /// The morph names, for reports (given as rigs are resolved).
  void SetMorphNames(uint32_t rig, const std::vector<std::string>& names) {
    morph_names_[rig] = names;
  }

 private:
  struct Cluster {
    double sum = 0, n = 0;
  };

  double seconds_;
  std::vector<uint32_t> first_weight_;  // per rig: the figure id of its morph 0
  std::vector<std::string> rig_names_;
  std::vector<std::vector<std::string>> morph_names_;
  int figures_ = 0;
  std::vector<Cluster> clusters_[2];  // [hour][block * figures + figure]
};

/// One-sided upper quantile of the standard normal: z with P(Z > z) = p.
double NormalUpperQuantile(double p);
/// Student's t upper quantile from the normal one: the Cornish-Fisher expansion to 1/df^4
/// (Abramowitz and Stegun 26.7.5). Checked against the exact quantile at the tails used
/// here (p = 0.001 / 2m, m up to 75 figures): within 1 % for df >= 7.
double StudentUpperQuantile(double p, double df);

}  // namespace enliven::soak
