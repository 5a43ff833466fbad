// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/binding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "bone_names.h"

namespace enliven::animation {
namespace {

using names::ParsedName;
using names::Side;
using R = BoneRole;

int Idx(BoneRole r) { return static_cast<int>(r); }

// A spelling of a role's core, after side and prefixes are taken out. `bare`: only without
// a number (RobotExpressive's "Palm1.L".."Palm3.L" are per-finger palm bones, not the hand).
struct Alias {
  std::string_view core;
  bool bare = false;
};

// Per-role aliases, best first. Sources of the conventions: Mixamo and Ready Player Me
// (Hips, Spine, Spine1, Spine2, LeftShoulder, LeftArm, LeftForeArm, LeftHand...), VRoid
// (J_Bip_C_Chest, J_Bip_C_UpperChest, J_Adj_L_FaceEye...), Blender (shoulder.L, upper_arm.L,
// forearm.L, eye.L), Unreal (pelvis, clavicle_l, upperarm_l, lowerarm_l, FACIAL_L_Eye),
// Unity's humanoid display names ("Left Upper Arm"), RobotExpressive (Abdomen, Torso).
constexpr Alias kRoot[] = {{"root"}};
constexpr Alias kHips[] = {{"hips"}, {"hip"}, {"pelvis"}};
constexpr Alias kSpine[] = {{"spine"}, {"abdomen"}};
constexpr Alias kChest[] = {{"chest"}, {"torso"}, {"upperchest"}, {"thorax"}};
constexpr Alias kBreastbone[] = {{"breastbone"}, {"sternum"}};
constexpr Alias kNeck[] = {{"neck"}};
constexpr Alias kHead[] = {{"head"}};
constexpr Alias kJaw[] = {{"jaw"}, {"facialjaw"}, {"jawbone"}, {"lowerjaw"}};
constexpr Alias kEye[] = {{"eye"}, {"faceeye"}, {"facialeye"}, {"eyeball"}};
constexpr Alias kShoulder[] = {{"shoulder"}, {"clavicle"}, {"collar"}, {"collarbone"}};
// "arm" is Mixamo's upper arm; RobotExpressive has both UpperArm.L and a helper Arm.L.
constexpr Alias kUpperArm[] = {{"upperarm"}, {"arm"}, {"uparm"}};
constexpr Alias kBiceps[] = {{"biceps"}, {"bicep"}};
constexpr Alias kLowerArm[] = {{"lowerarm"}, {"forearm"}, {"lowarm"}};
constexpr Alias kHand[] = {{"hand"}, {"wrist"}, {"palm", true}};

std::span<const Alias> AliasesOf(BoneRole r) {
  switch (r) {
    case R::kRoot:
      return kRoot;
    case R::kHips:
      return kHips;
    case R::kSpine:
      return kSpine;
    case R::kChest:
      return kChest;
    case R::kBreastbone:
      return kBreastbone;
    case R::kNeck:
      return kNeck;
    case R::kHead:
      return kHead;
    case R::kJaw:
      return kJaw;
    case R::kLeftEye:
    case R::kRightEye:
      return kEye;
    case R::kLeftShoulder:
    case R::kRightShoulder:
      return kShoulder;
    case R::kLeftUpperArm:
    case R::kRightUpperArm:
      return kUpperArm;
    case R::kLeftBiceps:
    case R::kRightBiceps:
      return kBiceps;
    case R::kLeftLowerArm:
    case R::kRightLowerArm:
      return kLowerArm;
    case R::kLeftHand:
    case R::kRightHand:
      return kHand;
    default:
      return {};
  }
}

Side SideOf(BoneRole r) {
  const std::string_view name = BoneRoleName(r);
  if (name.starts_with("left")) return Side::kLeft;
  if (name.starts_with("right")) return Side::kRight;
  return Side::kNone;
}

// The role a role's bone normally hangs under; a name match must lie below the nearest
// bound one (so RobotExpressive's second "Torso", a mesh node under "Body", is not the
// chest, and a hand-named mesh node outside the arm is not the hand).
std::optional<BoneRole> ParentRole(BoneRole r) {
  const bool left = SideOf(r) == Side::kLeft;
  switch (r) {
    case R::kRoot:
      return std::nullopt;
    case R::kHips:
      return R::kRoot;
    case R::kSpine:
      return R::kHips;
    case R::kChest:
      return R::kSpine;
    case R::kBreastbone:
    case R::kNeck:
      return R::kChest;
    case R::kLeftShoulder:
    case R::kRightShoulder:
      return R::kChest;
    case R::kHead:
      return R::kNeck;
    case R::kJaw:
    case R::kLeftEye:
    case R::kRightEye:
      return R::kHead;
    case R::kLeftUpperArm:
    case R::kRightUpperArm:
      return left ? R::kLeftShoulder : R::kRightShoulder;
    case R::kLeftBiceps:
    case R::kRightBiceps:
    case R::kLeftLowerArm:
    case R::kRightLowerArm:
      return left ? R::kLeftUpperArm : R::kRightUpperArm;
    case R::kLeftHand:
    case R::kRightHand:
      return left ? R::kLeftLowerArm : R::kRightLowerArm;
    default:
      return left ? R::kLeftHand : R::kRightHand;  // The fingers.
  }
}

// Fingers as grip numbers them: thumb 0, index 1, middle 2, ring 3, little 4; joints base
// to tip 0..2 (the thumb's are metacarpal, proximal, distal as in VRM 1.0).
constexpr int kFingers = 5;
constexpr int kJoints = 3;
constexpr BoneRole kFingerRole[2][kFingers][kJoints] = {
    {{R::kLeftThumbMetacarpal, R::kLeftThumbProximal, R::kLeftThumbDistal},
     {R::kLeftIndexProximal, R::kLeftIndexIntermediate, R::kLeftIndexDistal},
     {R::kLeftMiddleProximal, R::kLeftMiddleIntermediate, R::kLeftMiddleDistal},
     {R::kLeftRingProximal, R::kLeftRingIntermediate, R::kLeftRingDistal},
     {R::kLeftLittleProximal, R::kLeftLittleIntermediate, R::kLeftLittleDistal}},
    {{R::kRightThumbMetacarpal, R::kRightThumbProximal, R::kRightThumbDistal},
     {R::kRightIndexProximal, R::kRightIndexIntermediate, R::kRightIndexDistal},
     {R::kRightMiddleProximal, R::kRightMiddleIntermediate, R::kRightMiddleDistal},
     {R::kRightRingProximal, R::kRightRingIntermediate, R::kRightRingDistal},
     {R::kRightLittleProximal, R::kRightLittleIntermediate, R::kRightLittleDistal}}};

// The fingers are the last roles, left then right (channels.h).
static_assert(static_cast<int>(R::kRightLittleDistal) == kBoneRoleCount - 1);
bool IsFingerRole(BoneRole r) { return r >= R::kLeftThumbMetacarpal; }

// Which finger a parsed name is, or -1: one finger word, and otherwise only words that say
// "finger" or name a phalanx ("LeftHandIndex1", "f_index.01.L", "index_01_l",
// "Left Thumb Proximal", "J_Bip_L_Little1"). A metacarpal of a finger other than the thumb
// (Unreal 5's index_metacarpal_l) is no role.
int FingerOf(const ParsedName& n) {
  int finger = -1;
  bool metacarpal = false;
  for (const std::string& w : n.words) {
    int f = -1;
    if (w == "thumb") f = 0;
    if (w == "index" || w == "pointer") f = 1;
    if (w == "middle" || w == "mid") f = 2;
    if (w == "ring") f = 3;
    if (w == "little" || w == "pinky" || w == "pinkie") f = 4;
    if (f >= 0) {
      if (finger >= 0) return -1;
      finger = f;
      continue;
    }
    if (w == "metacarpal") {
      metacarpal = true;
      continue;
    }
    if (w == "hand" || w == "finger" || w == "fingers" || w == "f" || w == "proximal" ||
        w == "intermediate" || w == "distal")
      continue;
    return -1;
  }
  if (metacarpal && finger != 0) return -1;
  return finger;
}

// Eye-like words that are not the eye ("LeftEyelid", "eyebrow_l").
bool NamesAnEye(const std::string& core) {
  if (core.find("eye") == std::string::npos) return false;
  for (std::string_view not_eye : {"lid", "brow", "lash", "blink", "socket", "target"})
    if (core.find(not_eye) != std::string::npos) return false;
  return true;
}

class BoneBinder {
 public:
  BoneBinder(const Rig& rig, const BindOverrides& overrides, RigBinding* out)
      : rig_(rig),
        bones_(rig.bones()),
        out_(*out),
        taken_(bones_.size(), false),
        fixed_{},
        depth_(bones_.size(), 0) {
    parsed_.reserve(bones_.size());
    for (size_t i = 0; i < bones_.size(); ++i) {
      parsed_.push_back(names::ParseName(bones_[i].name));
      // Parents come first (Rig::Build), so a parent's depth is known.
      if (bones_[i].parent >= 0) depth_[i] = depth_[static_cast<size_t>(bones_[i].parent)] + 1;
    }
    names::DropRigWideWords(&parsed_);
    out_.bone.fill(-1);
    out_.bone_source.fill(BindSource::kNone);
    ApplyOverrides(overrides);
  }

  void Run() {
    BindHumanoid();
    BindExact();
    BindNames();
    BindStructure();
  }

 private:
  int32_t BoneOf(BoneRole r) const { return out_.bone[Idx(r)]; }
  bool Open(BoneRole r) const { return !fixed_[Idx(r)] && BoneOf(r) < 0; }
  int32_t Parent(int32_t b) const { return bones_[static_cast<size_t>(b)].parent; }

  bool Take(BoneRole r, int32_t b, BindSource source) {
    if (!Open(r) || b < 0 || taken_[static_cast<size_t>(b)]) return false;
    out_.bone[Idx(r)] = b;
    out_.bone_source[Idx(r)] = source;
    taken_[static_cast<size_t>(b)] = true;
    return true;
  }

  bool IsUnder(int32_t b, int32_t ancestor) const {
    for (int32_t p = Parent(b); p >= 0; p = Parent(p))
      if (p == ancestor) return true;
    return false;
  }

  // The bone of the nearest bound role above `r`, -1 if none is bound.
  int32_t BoundAncestor(BoneRole r) const {
    for (std::optional<BoneRole> p = ParentRole(r); p; p = ParentRole(*p))
      if (BoneOf(*p) >= 0) return BoneOf(*p);
    return -1;
  }

  // A bone a name stage may give to `r`: free, not a helper, on the right side and below
  // the nearest bound role above it.
  bool Eligible(size_t i, Side side, int32_t ancestor) const {
    const ParsedName& n = parsed_[i];
    if (taken_[i] || n.excluded || n.side != side) return false;
    return ancestor < 0 || IsUnder(static_cast<int32_t>(i), ancestor);
  }

  void ApplyOverrides(const BindOverrides& overrides) {
    const auto count = static_cast<int32_t>(bones_.size());
    for (int r = 0; r < kBoneRoleCount; ++r) {
      const int32_t o = overrides.bone[static_cast<size_t>(r)];
      if (o == kBindAuto) continue;
      fixed_[static_cast<size_t>(r)] = true;
      // An index past the rig's bones leaves the role unbound rather than out of range.
      if (o < 0 || o >= count) continue;
      out_.bone[static_cast<size_t>(r)] = o;
      out_.bone_source[static_cast<size_t>(r)] = BindSource::kMapping;
      taken_[static_cast<size_t>(o)] = true;
    }
  }

  // VRM's role names are Enliven's; its upperChest is Enliven's chest when the file names
  // no chest.
  void BindHumanoid() {
    std::array<int32_t, kBoneRoleCount> from_file;
    from_file.fill(-1);
    int32_t upper_chest = -1;
    for (const HumanoidBone& h : rig_.source().humanoid) {
      const int32_t b = rig_.FindBone(h.bone);
      if (b < 0) continue;
      if (h.role == "upperChest") upper_chest = b;
      if (const std::optional<BoneRole> role = FindBoneRole(h.role)) from_file[Idx(*role)] = b;
    }
    if (from_file[Idx(R::kChest)] < 0) from_file[Idx(R::kChest)] = upper_chest;
    for (int r = 0; r < kBoneRoleCount; ++r)
      Take(static_cast<BoneRole>(r), from_file[static_cast<size_t>(r)], BindSource::kHumanoid);
  }

  void BindExact() {
    // Before exact names, as rigify's pelvis is called "spine", Enliven's spine role name.
    if (Open(R::kHips) && BestByAlias(R::kHips) < 0)
      Take(R::kHips, BlenderSpineRoot(), BindSource::kName);
    for (int r = 0; r < kBoneRoleCount; ++r) {
      const auto role = static_cast<BoneRole>(r);
      Take(role, rig_.FindBone(BoneRoleName(role)), BindSource::kExact);
    }
  }

  // Roles in role order, so where two roles could take one bone the earlier role wins.
  void BindNames() {
    for (int r = 0; r < kBoneRoleCount; ++r) {
      const auto role = static_cast<BoneRole>(r);
      if (!Open(role)) continue;
      if (IsFingerRole(role)) continue;
      Take(role, BestByAlias(role), BindSource::kName);
    }
    for (int hand = 0; hand < 2; ++hand)
      for (int finger = 0; finger < kFingers; ++finger) BindFingerChain(hand, finger);
  }

  int32_t BestByAlias(BoneRole role) const {
    const std::span<const Alias> aliases = AliasesOf(role);
    const Side side = SideOf(role);
    const int32_t ancestor = BoundAncestor(role);
    int32_t best = -1;
    std::tuple<size_t, int, size_t> best_key{};
    for (size_t i = 0; i < bones_.size(); ++i) {
      const ParsedName& n = parsed_[i];
      size_t a = 0;
      while (a < aliases.size() &&
             (n.core != aliases[a].core || (aliases[a].bare && !n.numbers.empty())))
        ++a;
      if (a == aliases.size() || !Eligible(i, side, ancestor)) continue;
      // Best alias, then nearest the root ("spine_01" before "spine_02", "Head" before its
      // duplicate child "Head_13"), then file order.
      const std::tuple<size_t, int, size_t> key{a, depth_[i], i};
      if (best < 0 || key < best_key) {
        best = static_cast<int32_t>(i);
        best_key = key;
      }
    }
    return best;
  }

  // Blender's rigify metarig has no hips bone: its chain is spine (the pelvis), spine.001,
  // spine.002... Only with Blender's three-digit numbering, so that Mixamo's Spine/Spine1
  // never makes its spine the hips.
  int32_t BlenderSpineRoot() const {
    for (size_t c = 0; c < bones_.size(); ++c) {
      const int32_t p = bones_[c].parent;
      if (p < 0 || parsed_[c].core != "spine" || parsed_[c].numbers.size() != 1 ||
          parsed_[c].numbers[0].size() != 3)
        continue;
      const ParsedName& n = parsed_[static_cast<size_t>(p)];
      if (!taken_[static_cast<size_t>(p)] && !n.excluded && n.core == "spine" && n.numbers.empty())
        return p;
    }
    return -1;
  }

  // A finger's named joints in chain order (root to tip) go to its three roles in order:
  // Mixamo's 1..4 and VRoid's 1..3 alike, the 4th (Mixamo's tip end) left unbound; a
  // finger with two joints (RobotExpressive) binds its first two roles. Only when none of
  // the finger's roles is bound already, so an earlier stage's joints are never shifted.
  void BindFingerChain(int hand, int finger) {
    const BoneRole* roles = kFingerRole[hand][finger];
    for (int j = 0; j < kJoints; ++j)
      if (!Open(roles[j])) return;
    const Side side = hand == 0 ? Side::kLeft : Side::kRight;
    const int32_t ancestor = BoundAncestor(roles[0]);
    std::vector<size_t> chain;
    for (size_t i = 0; i < bones_.size(); ++i)
      if (Eligible(i, side, ancestor) && FingerOf(parsed_[i]) == finger) chain.push_back(i);
    std::stable_sort(chain.begin(), chain.end(),
                     [&](size_t a, size_t b) { return depth_[a] < depth_[b]; });
    for (size_t j = 0; j < chain.size() && j < static_cast<size_t>(kJoints); ++j)
      Take(roles[j], static_cast<int32_t>(chain[j]), BindSource::kName);
  }

  void BindStructure() {
    const int32_t hips = BoneOf(R::kHips);
    // Spine: the hips' child on the way up to the neck (or head).
    const int32_t top = BoneOf(R::kNeck) >= 0 ? BoneOf(R::kNeck) : BoneOf(R::kHead);
    if (Open(R::kSpine) && hips >= 0 && top >= 0 && IsUnder(top, hips)) {
      int32_t b = top;
      while (Parent(b) != hips) b = Parent(b);
      if (b != top) Take(R::kSpine, b, BindSource::kStructure);
    }
    // Chest: the spine's upper joint, where the neck (else both shoulders) hangs; Mixamo's
    // Spine2, Unreal's spine_05. Not the hips or the spine bone itself.
    if (Open(R::kChest)) {
      int32_t c = -1;
      if (BoneOf(R::kNeck) >= 0) {
        c = Parent(BoneOf(R::kNeck));
      } else if (BoneOf(R::kLeftShoulder) >= 0 && BoneOf(R::kRightShoulder) >= 0 &&
                 Parent(BoneOf(R::kLeftShoulder)) == Parent(BoneOf(R::kRightShoulder))) {
        c = Parent(BoneOf(R::kLeftShoulder));
      }
      const int32_t below = BoneOf(R::kSpine) >= 0 ? BoneOf(R::kSpine) : hips;
      if (c >= 0 && c != hips && c != BoneOf(R::kSpine) && (below < 0 || IsUnder(c, below)))
        Take(R::kChest, c, BindSource::kStructure);
    }
    // Neck and head along a spine chain that goes on past the chest (rigify's metarig:
    // spine.004 and .005 are the neck, spine.006 the head): the neck is the chest's child
    // on the chain, the head the chain's last bone.
    auto spine_child = [&](int32_t b) {
      for (size_t c = 0; c < bones_.size(); ++c)
        if (bones_[c].parent == b && !taken_[c] && parsed_[c].core == "spine")
          return static_cast<int32_t>(c);
      return int32_t{-1};
    };
    if (Open(R::kNeck) && BoneOf(R::kChest) >= 0)
      Take(R::kNeck, spine_child(BoneOf(R::kChest)), BindSource::kStructure);
    if (Open(R::kHead) && BoneOf(R::kNeck) >= 0) {
      int32_t last = -1;
      for (int32_t b = spine_child(BoneOf(R::kNeck)); b >= 0; b = spine_child(b)) last = b;
      Take(R::kHead, last, BindSource::kStructure);
    }
    // Eyes: a bone below the head whose name has "eye" and a side ("LeftEyeball",
    // "eye_joint_L").
    for (BoneRole eye : {R::kLeftEye, R::kRightEye}) {
      if (!Open(eye) || BoneOf(R::kHead) < 0) continue;
      int32_t best = -1;
      for (size_t i = 0; i < bones_.size(); ++i)
        if (Eligible(i, SideOf(eye), BoneOf(R::kHead)) && NamesAnEye(parsed_[i].core) &&
            (best < 0 || depth_[i] < depth_[static_cast<size_t>(best)]))
          best = static_cast<int32_t>(i);
      Take(eye, best, BindSource::kStructure);
    }
    // Hand: where the middle (else index, ring) finger starts, when that is not the lower
    // arm itself; RobotExpressive has no hand bone but a palm per finger.
    for (int hand = 0; hand < 2; ++hand) {
      const BoneRole role = hand == 0 ? R::kLeftHand : R::kRightHand;
      const int32_t lower = BoneOf(hand == 0 ? R::kLeftLowerArm : R::kRightLowerArm);
      if (!Open(role)) continue;
      for (int finger : {2, 1, 3}) {
        const int32_t base = BoneOf(kFingerRole[hand][finger][0]);
        if (base < 0) continue;
        const int32_t p = Parent(base);
        if (p >= 0 && p != lower && (lower < 0 || IsUnder(p, lower)))
          Take(role, p, BindSource::kStructure);
        break;
      }
    }
  }

  const Rig& rig_;
  std::span<const animation::Bone> bones_;
  RigBinding& out_;
  std::vector<bool> taken_;
  std::array<bool, kBoneRoleCount> fixed_;
  std::vector<int> depth_;
  std::vector<ParsedName> parsed_;
};

void BindMorphs(const Rig& rig, const BindOverrides& overrides, RigBinding* out) {
  const std::span<const std::string> morphs = rig.morph_names();
  std::vector<bool> taken(morphs.size(), false);
  std::array<bool, kMorphChannelCount> fixed{};
  out->morph.fill(-1);
  out->morph_source.fill(BindSource::kNone);
  auto take = [&](int c, int32_t m, BindSource source) {
    if (fixed[static_cast<size_t>(c)] || out->morph[static_cast<size_t>(c)] >= 0 || m < 0 ||
        taken[static_cast<size_t>(m)])
      return;
    out->morph[static_cast<size_t>(c)] = m;
    out->morph_source[static_cast<size_t>(c)] = source;
    taken[static_cast<size_t>(m)] = true;
  };
  for (int c = 0; c < kMorphChannelCount; ++c) {
    const int32_t o = overrides.morph[static_cast<size_t>(c)];
    if (o == kBindAuto) continue;
    fixed[static_cast<size_t>(c)] = true;
    if (o < 0 || o >= static_cast<int32_t>(morphs.size())) continue;
    out->morph[static_cast<size_t>(c)] = o;
    out->morph_source[static_cast<size_t>(c)] = BindSource::kMapping;
    taken[static_cast<size_t>(o)] = true;
  }
  for (int c = 0; c < kMorphChannelCount; ++c)
    take(c, rig.FindMorph(MorphChannelName(static_cast<MorphChannel>(c))), BindSource::kExact);
  // Only ARKit spellings: a morph whose words are not an ARKit name (RobotExpressive's
  // "Angry", VRoid's "Fcl_EYE_Close_L") stays for a mapping file to bind.
  std::vector<std::string> keys;
  keys.reserve(morphs.size());
  for (const std::string& m : morphs) keys.push_back(names::MorphKey(m));
  for (int c = 0; c < kMorphChannelCount; ++c) {
    const std::string key = names::MorphKey(MorphChannelName(static_cast<MorphChannel>(c)));
    for (size_t m = 0; m < morphs.size(); ++m)
      if (!taken[m] && keys[m] == key) {
        take(c, static_cast<int32_t>(m), BindSource::kName);
        break;
      }
  }
}

glm::vec3 Position(const glm::mat4& m) { return glm::vec3(m[3]); }

// The shallowest bone on `side` whose core is one of `cores` (legs and feet, which have
// no roles but place a rig's left and right as well as its arms do).
int32_t FindSided(const Rig& rig, const std::vector<ParsedName>& parsed,
                  std::initializer_list<std::string_view> cores, Side side) {
  int32_t best = -1;
  size_t best_depth = 0;
  for (size_t i = 0; i < parsed.size(); ++i) {
    if (parsed[i].excluded || parsed[i].side != side) continue;
    if (std::find(cores.begin(), cores.end(), parsed[i].core) == cores.end()) continue;
    size_t depth = 0;
    for (int32_t p = rig.bones()[i].parent; p >= 0; p = rig.bones()[static_cast<size_t>(p)].parent)
      ++depth;
    if (best < 0 || depth < best_depth) {
      best = static_cast<int32_t>(i);
      best_depth = depth;
    }
  }
  return best;
}

}  // namespace

RigBinding BindRig(const Rig& rig, const BindOverrides& overrides) {
  RigBinding b;
  BindMorphs(rig, overrides, &b);
  BoneBinder binder(rig, overrides, &b);
  binder.Run();
  return b;
}

namespace {
// A posture is not a facing: a head carried ahead of the hips, or shoulders a little
// uneven, tilt the measured axes by a few degrees, while exporters put characters on their
// model axes. Within 20 deg of an axis, the axis it is (the built-in character's head sits
// 0.6 deg forward of its hips, which otherwise tilted every gaze by as much).
glm::vec3 SnapToAxis(const glm::vec3& v) {
  constexpr float kCos20 = 0.9396926f;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(v[k]) >= kCos20) {
      glm::vec3 axis(0.0f);
      axis[k] = v[k] > 0.0f ? 1.0f : -1.0f;
      return axis;
    }
  }
  return v;
}
}  // namespace

RigFacing DetectFacing(const Rig& rig, const RigBinding& binding) {
  RigFacing f;
  const RigFormat format = rig.source().format;
  if (format == RigFormat::kVrm0) {
    f.forward = glm::vec3(0.0f, 0.0f, -1.0f);
    f.source = FacingSource::kVrm;
  } else if (format == RigFormat::kVrm1) {
    f.source = FacingSource::kVrm;
  }

  // Geometry: the character's left from its left/right pairs, its up from hips to head.
  // glTF's convention (a character faces +Z, +Y up, its left is +X) makes
  // forward = left x up. Model space carries every ancestor's rest rotation and scale (a
  // Mixamo armature's 0.01), so the pairs are compared where they really are.
  const std::vector<glm::mat4> model = rig.RestModelMatrices();
  std::vector<std::pair<int32_t, int32_t>> pairs;
  auto role_pair = [&](BoneRole l, BoneRole r) {
    pairs.emplace_back(binding.bone[Idx(l)], binding.bone[Idx(r)]);
  };
  role_pair(R::kLeftEye, R::kRightEye);
  role_pair(R::kLeftShoulder, R::kRightShoulder);
  role_pair(R::kLeftUpperArm, R::kRightUpperArm);
  role_pair(R::kLeftHand, R::kRightHand);
  std::vector<ParsedName> parsed;
  parsed.reserve(rig.bones().size());
  for (const animation::Bone& bone : rig.bones()) parsed.push_back(names::ParseName(bone.name));
  names::DropRigWideWords(&parsed);
  for (auto cores : {std::initializer_list<std::string_view>{"upperleg", "upleg", "thigh"},
                     std::initializer_list<std::string_view>{"foot"}})
    pairs.emplace_back(FindSided(rig, parsed, cores, Side::kLeft),
                       FindSided(rig, parsed, cores, Side::kRight));

  glm::vec3 left_sum(0.0f);
  for (const auto& [l, r] : pairs) {
    if (l < 0 || r < 0 || l >= static_cast<int32_t>(model.size()) ||
        r >= static_cast<int32_t>(model.size()))
      continue;
    const glm::vec3 d =
        Position(model[static_cast<size_t>(l)]) - Position(model[static_cast<size_t>(r)]);
    // Each pair votes once whatever its width (eyes are close, hands far apart).
    if (glm::length(d) > 0.0f) left_sum += glm::normalize(d);
  }
  if (glm::length(left_sum) < 1e-3f) return f;
  const glm::vec3 left = glm::normalize(left_sum);

  glm::vec3 up(0.0f, 1.0f, 0.0f);
  const int32_t head = binding.bone[Idx(R::kHead)];
  const int32_t hips = binding.bone[Idx(R::kHips)];
  if (head >= 0 && hips >= 0 && head < static_cast<int32_t>(model.size()) &&
      hips < static_cast<int32_t>(model.size())) {
    const glm::vec3 d =
        Position(model[static_cast<size_t>(head)]) - Position(model[static_cast<size_t>(hips)]);
    // Only for a body that stands up in its file: a quadruped's head is ahead of its hips
    // (the Fox's is 74 deg from +Y), where it would make forward point at the ground.
    // cos 60 deg = 0.5.
    if (glm::length(d) > 0.0f && glm::normalize(d).y > 0.5f) up = glm::normalize(d);
  }
  // An up along the left (a degenerate rig) says nothing about facing.
  if (std::abs(glm::dot(up, left)) > 0.9f) return f;
  f.forward = SnapToAxis(glm::normalize(glm::cross(left, up)));
  f.up = SnapToAxis(glm::normalize(up - f.forward * glm::dot(up, f.forward)));
  f.up = glm::normalize(f.up - f.forward * glm::dot(f.up, f.forward));
  f.source = FacingSource::kGeometry;
  return f;
}

}  // namespace enliven::animation
