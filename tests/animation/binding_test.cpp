// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/binding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "enliven/animation/gltf_io.h"
#include "support/assets.h"

namespace enliven::animation {
namespace {

using R = BoneRole;
using S = BindSource;

// A rig written in code as (name, parent name, translation in the parent's space).
class RigBuilder {
 public:
  RigBuilder& Add(const std::string& name, const std::string& parent,
                  glm::vec3 translation = glm::vec3(0.0f, 0.1f, 0.0f)) {
    Bone b;
    b.name = name;
    b.parent = -1;
    for (size_t i = 0; i < desc_.bones.size(); ++i)
      if (desc_.bones[i].name == parent) b.parent = static_cast<int32_t>(i);
    EXPECT_TRUE(parent.empty() || b.parent >= 0) << name << ": no parent " << parent;
    b.rest.translation = translation;
    desc_.bones.push_back(std::move(b));
    return *this;
  }
  RigDesc& desc() { return desc_; }
  Rig Build() {
    Rig rig;
    std::string error;
    EXPECT_TRUE(Rig::Build(desc_, &rig, &error)) << error;
    return rig;
  }

 private:
  RigDesc desc_;
};

using Expected = std::map<BoneRole, std::pair<std::string, BindSource>>;

// Every role in `want` binds to that bone by that source; every other role is unbound;
// no bone has two roles.
void ExpectBinding(const Rig& rig, const RigBinding& b, const Expected& want) {
  std::set<int32_t> used;
  for (int r = 0; r < kBoneRoleCount; ++r) {
    const auto role = static_cast<BoneRole>(r);
    const int32_t got = b.bone[static_cast<size_t>(r)];
    const std::string got_name = got >= 0 ? rig.bones()[static_cast<size_t>(got)].name : "<none>";
    const auto it = want.find(role);
    if (it == want.end()) {
      EXPECT_EQ(got, -1) << BoneRoleName(role) << " bound to " << got_name;
      EXPECT_EQ(b.bone_source[static_cast<size_t>(r)], S::kNone) << BoneRoleName(role);
      continue;
    }
    EXPECT_EQ(got_name, it->second.first) << BoneRoleName(role);
    EXPECT_EQ(b.bone_source[static_cast<size_t>(r)], it->second.second) << BoneRoleName(role);
    if (got >= 0) {
      EXPECT_TRUE(used.insert(got).second) << got_name << " has two roles";
    }
  }
}

const char* kFingerNames[5] = {"Thumb", "Index", "Middle", "Ring", "Little"};
BoneRole Finger(bool left, int finger, int joint) {
  // Roles are laid out thumb, index, middle, ring, little, three joints each, per side.
  const int base = static_cast<int>(left ? R::kLeftThumbMetacarpal : R::kRightThumbMetacarpal);
  return static_cast<BoneRole>(base + finger * 3 + joint);
}

// Expected finger bindings, name(side, finger, joint 0..2) for joints 0..joints-1.
template <typename NameFn>
void ExpectFingers(Expected* e, int joints, NameFn name) {
  for (bool left : {true, false})
    for (int f = 0; f < 5; ++f)
      for (int j = 0; j < joints; ++j) (*e)[Finger(left, f, j)] = {name(left, f, j), S::kName};
}

// ---- Mixamo and Ready Player Me -----------------------------------------------------

Rig MixamoRig(const std::string& p) {
  RigBuilder rb;
  rb.Add(p + "Hips", "", {0, 1.0f, 0})
      .Add(p + "Spine", p + "Hips")
      .Add(p + "Spine1", p + "Spine")
      .Add(p + "Spine2", p + "Spine1")
      .Add(p + "Neck", p + "Spine2")
      .Add(p + "Head", p + "Neck")
      .Add(p + "HeadTop_End", p + "Head")
      .Add(p + "LeftEye", p + "Head", {0.03f, 0.05f, 0.08f})
      .Add(p + "RightEye", p + "Head", {-0.03f, 0.05f, 0.08f});
  for (const std::string side : {"Left", "Right"}) {
    const float x = side == "Left" ? 1.0f : -1.0f;
    rb.Add(p + side + "Shoulder", p + "Spine2", {0.05f * x, 0.1f, 0})
        .Add(p + side + "Arm", p + side + "Shoulder", {0.1f * x, 0, 0})
        .Add(p + side + "ForeArm", p + side + "Arm", {0.25f * x, 0, 0})
        .Add(p + side + "Hand", p + side + "ForeArm", {0.25f * x, 0, 0});
    for (const std::string f : {"Thumb", "Index", "Middle", "Ring", "Pinky"}) {
      std::string parent = p + side + "Hand";
      for (int j = 1; j <= 4; ++j) {
        const std::string name = p + side + "Hand" + f + std::to_string(j);
        rb.Add(name, parent, {0.03f * x, 0, 0});
        parent = name;
      }
    }
    rb.Add(p + side + "UpLeg", p + "Hips", {0.1f * x, -0.05f, 0})
        .Add(p + side + "Leg", p + side + "UpLeg", {0, -0.45f, 0})
        .Add(p + side + "Foot", p + side + "Leg", {0, -0.45f, 0})
        .Add(p + side + "ToeBase", p + side + "Foot", {0, -0.05f, 0.1f})
        .Add(p + side + "Toe_End", p + side + "ToeBase", {0, 0, 0.05f});
  }
  return rb.Build();
}

Expected MixamoExpected(const std::string& p) {
  Expected e = {
      {R::kHips, {p + "Hips", S::kName}},         {R::kSpine, {p + "Spine", S::kName}},
      {R::kChest, {p + "Spine2", S::kStructure}},  // Mixamo has no chest: the neck's parent.
      {R::kNeck, {p + "Neck", S::kName}},         {R::kHead, {p + "Head", S::kName}},
      {R::kLeftEye, {p + "LeftEye", S::kName}},   {R::kRightEye, {p + "RightEye", S::kName}},
  };
  for (const std::string side : {"Left", "Right"}) {
    const bool left = side == "Left";
    e[left ? R::kLeftShoulder : R::kRightShoulder] = {p + side + "Shoulder", S::kName};
    e[left ? R::kLeftUpperArm : R::kRightUpperArm] = {p + side + "Arm", S::kName};
    e[left ? R::kLeftLowerArm : R::kRightLowerArm] = {p + side + "ForeArm", S::kName};
    e[left ? R::kLeftHand : R::kRightHand] = {p + side + "Hand", S::kName};
  }
  // Thumb 1, 2, 3 -> metacarpal, proximal, distal; fingers 1..3; 4 (the tip end) unbound.
  const char* mixamo[5] = {"Thumb", "Index", "Middle", "Ring", "Pinky"};
  ExpectFingers(&e, 3, [&](bool left, int f, int j) {
    return p + (left ? "Left" : "Right") + "Hand" + mixamo[f] + std::to_string(j + 1);
  });
  return e;
}

class MixamoPrefix : public ::testing::TestWithParam<const char*> {};

TEST_P(MixamoPrefix, BindsEveryRoleMixamoHas) {
  const Rig rig = MixamoRig(GetParam());
  ExpectBinding(rig, BindRig(rig), MixamoExpected(GetParam()));
}

// "" is Ready Player Me's spelling (Mixamo's names without the namespace).
INSTANTIATE_TEST_SUITE_P(Binding, MixamoPrefix,
                         ::testing::Values("mixamorig:", "mixamorig1:", "mixamorig_", ""));

// ---- VRoid ------------------------------------------------------------------------------

TEST(Binding, VRoidNames) {
  RigBuilder rb;
  rb.Add("Root", "")
      .Add("J_Bip_C_Hips", "Root")
      .Add("J_Bip_C_Spine", "J_Bip_C_Hips")
      .Add("J_Bip_C_Chest", "J_Bip_C_Spine")
      .Add("J_Bip_C_UpperChest", "J_Bip_C_Chest")
      .Add("J_Sec_L_Bust1", "J_Bip_C_Chest")
      .Add("J_Bip_C_Neck", "J_Bip_C_UpperChest")
      .Add("J_Bip_C_Head", "J_Bip_C_Neck")
      .Add("J_Adj_L_FaceEye", "J_Bip_C_Head")
      .Add("J_Adj_R_FaceEye", "J_Bip_C_Head");
  const char* vroid[5] = {"Thumb", "Index", "Middle", "Ring", "Little"};
  for (const std::string s : {"L", "R"}) {
    rb.Add("J_Bip_" + s + "_Shoulder", "J_Bip_C_UpperChest")
        .Add("J_Bip_" + s + "_UpperArm", "J_Bip_" + s + "_Shoulder")
        .Add("J_Bip_" + s + "_LowerArm", "J_Bip_" + s + "_UpperArm")
        .Add("J_Bip_" + s + "_Hand", "J_Bip_" + s + "_LowerArm");
    for (const char* f : vroid) {
      std::string parent = "J_Bip_" + s + "_Hand";
      for (int j = 1; j <= 3; ++j) {
        const std::string name = "J_Bip_" + s + "_" + f + std::to_string(j);
        rb.Add(name, parent);
        parent = name;
      }
    }
    rb.Add("J_Bip_" + s + "_UpperLeg", "J_Bip_C_Hips");
  }
  const Rig rig = rb.Build();
  Expected e = {
      {R::kRoot, {"Root", S::kName}},
      {R::kHips, {"J_Bip_C_Hips", S::kName}},
      {R::kSpine, {"J_Bip_C_Spine", S::kName}},
      {R::kChest, {"J_Bip_C_Chest", S::kName}},
      {R::kNeck, {"J_Bip_C_Neck", S::kName}},
      {R::kHead, {"J_Bip_C_Head", S::kName}},
      {R::kLeftEye, {"J_Adj_L_FaceEye", S::kName}},
      {R::kRightEye, {"J_Adj_R_FaceEye", S::kName}},
  };
  for (const std::string s : {"L", "R"}) {
    const bool left = s == "L";
    e[left ? R::kLeftShoulder : R::kRightShoulder] = {"J_Bip_" + s + "_Shoulder", S::kName};
    e[left ? R::kLeftUpperArm : R::kRightUpperArm] = {"J_Bip_" + s + "_UpperArm", S::kName};
    e[left ? R::kLeftLowerArm : R::kRightLowerArm] = {"J_Bip_" + s + "_LowerArm", S::kName};
    e[left ? R::kLeftHand : R::kRightHand] = {"J_Bip_" + s + "_Hand", S::kName};
  }
  ExpectFingers(&e, 3, [&](bool left, int f, int j) {
    return std::string("J_Bip_") + (left ? "L_" : "R_") + vroid[f] + std::to_string(j + 1);
  });
  ExpectBinding(rig, BindRig(rig), e);
}

// ---- Blender ----------------------------------------------------------------------------

// Rigify's metarig: "spine" is the pelvis, spine.001... the spine; a palm bone per finger.
TEST(Binding, BlenderRigifyNames) {
  RigBuilder rb;
  rb.Add("spine", "")
      .Add("spine.001", "spine")
      .Add("spine.002", "spine.001")
      .Add("spine.003", "spine.002")
      .Add("neck", "spine.003")
      .Add("head", "neck")
      .Add("eye.L", "head")
      .Add("eye.R", "head")
      .Add("jaw", "head")
      .Add("breast.L", "spine.003")
      .Add("breast.R", "spine.003");
  const char* blender[5] = {"thumb", "f_index", "f_middle", "f_ring", "f_pinky"};
  for (const std::string s : {"L", "R"}) {
    rb.Add("shoulder." + s, "spine.003")
        .Add("upper_arm." + s, "shoulder." + s)
        .Add("forearm." + s, "upper_arm." + s)
        .Add("hand." + s, "forearm." + s);
    for (int f = 0; f < 5; ++f) {
      std::string parent = "hand." + s;
      if (f > 0) {
        rb.Add("palm.0" + std::to_string(f) + "." + s, parent);
        parent = "palm.0" + std::to_string(f) + "." + s;
      }
      for (int j = 1; j <= 3; ++j) {
        const std::string name = std::string(blender[f]) + ".0" + std::to_string(j) + "." + s;
        rb.Add(name, parent);
        parent = name;
      }
    }
    rb.Add("thigh." + s, "spine");
  }
  const Rig rig = rb.Build();
  Expected e = {
      {R::kHips, {"spine", S::kName}},           {R::kSpine, {"spine.001", S::kName}},
      {R::kChest, {"spine.003", S::kStructure}}, {R::kNeck, {"neck", S::kExact}},
      {R::kHead, {"head", S::kExact}},           {R::kJaw, {"jaw", S::kExact}},
      {R::kLeftEye, {"eye.L", S::kName}},        {R::kRightEye, {"eye.R", S::kName}},
  };
  for (const std::string s : {"L", "R"}) {
    const bool left = s == "L";
    e[left ? R::kLeftShoulder : R::kRightShoulder] = {"shoulder." + s, S::kName};
    e[left ? R::kLeftUpperArm : R::kRightUpperArm] = {"upper_arm." + s, S::kName};
    e[left ? R::kLeftLowerArm : R::kRightLowerArm] = {"forearm." + s, S::kName};
    e[left ? R::kLeftHand : R::kRightHand] = {"hand." + s, S::kName};
  }
  ExpectFingers(&e, 3, [&](bool left, int f, int j) {
    return std::string(blender[f]) + ".0" + std::to_string(j + 1) + (left ? ".L" : ".R");
  });
  ExpectBinding(rig, BindRig(rig), e);
}

// The metarig as rigify makes it: no neck or head by name, the spine chain runs on
// (spine.004, .005 neck, spine.006 head), the eyes under a face bone.
TEST(Binding, BlenderRigifyMetarigChain) {
  RigBuilder rb;
  rb.Add("spine", "");
  for (int i = 1; i <= 6; ++i)
    rb.Add("spine.00" + std::to_string(i),
           i == 1 ? std::string("spine") : "spine.00" + std::to_string(i - 1));
  rb.Add("face", "spine.006").Add("eye.L", "face").Add("eye.R", "face").Add("jaw", "face");
  for (const std::string s : {"L", "R"}) {
    rb.Add("shoulder." + s, "spine.003")
        .Add("upper_arm." + s, "shoulder." + s)
        .Add("forearm." + s, "upper_arm." + s)
        .Add("hand." + s, "forearm." + s);
  }
  const Rig rig = rb.Build();
  ExpectBinding(rig, BindRig(rig),
                {{R::kHips, {"spine", S::kName}},
                 {R::kSpine, {"spine.001", S::kName}},
                 {R::kChest, {"spine.003", S::kStructure}},  // Where the shoulders hang.
                 {R::kNeck, {"spine.004", S::kStructure}},
                 {R::kHead, {"spine.006", S::kStructure}},
                 {R::kJaw, {"jaw", S::kExact}},
                 {R::kLeftEye, {"eye.L", S::kName}},
                 {R::kRightEye, {"eye.R", S::kName}},
                 {R::kLeftShoulder, {"shoulder.L", S::kName}},
                 {R::kRightShoulder, {"shoulder.R", S::kName}},
                 {R::kLeftUpperArm, {"upper_arm.L", S::kName}},
                 {R::kRightUpperArm, {"upper_arm.R", S::kName}},
                 {R::kLeftLowerArm, {"forearm.L", S::kName}},
                 {R::kRightLowerArm, {"forearm.R", S::kName}},
                 {R::kLeftHand, {"hand.L", S::kName}},
                 {R::kRightHand, {"hand.R", S::kName}}});
}

// A plain Blender armature, and the eye spellings people use.
class EyeSpelling : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(EyeSpelling, BindsBothEyes) {
  RigBuilder rb;
  rb.Add("Hips", "")
      .Add("Spine", "Hips")
      .Add("Chest", "Spine")
      .Add("Neck", "Chest")
      .Add("Head", "Neck")
      .Add(GetParam().first, "Head")
      .Add(GetParam().second, "Head")
      .Add("Eyelid_L", "Head")
      .Add("shoulder.L", "Chest")
      .Add("upper_arm.L", "shoulder.L")
      .Add("forearm.L", "upper_arm.L")
      .Add("hand.L", "forearm.L");
  const Rig rig = rb.Build();
  ExpectBinding(rig, BindRig(rig),
                {{R::kHips, {"Hips", S::kName}},
                 {R::kSpine, {"Spine", S::kName}},
                 {R::kChest, {"Chest", S::kName}},
                 {R::kNeck, {"Neck", S::kName}},
                 {R::kHead, {"Head", S::kName}},
                 {R::kLeftEye, {GetParam().first, S::kName}},
                 {R::kRightEye, {GetParam().second, S::kName}},
                 {R::kLeftShoulder, {"shoulder.L", S::kName}},
                 {R::kLeftUpperArm, {"upper_arm.L", S::kName}},
                 {R::kLeftLowerArm, {"forearm.L", S::kName}},
                 {R::kLeftHand, {"hand.L", S::kName}}});
}

INSTANTIATE_TEST_SUITE_P(
    Binding, EyeSpelling,
    ::testing::Values(std::pair{"eye.L", "eye.R"}, std::pair{"Eye_L", "Eye_R"},
                      std::pair{"eye_L", "eye_R"}, std::pair{"eyeLeft", "eyeRight"},
                      std::pair{"EyeLeft", "EyeRight"}, std::pair{"LeftEye", "RightEye"},
                      std::pair{"L_Eye", "R_Eye"}, std::pair{"Eye l", "Eye r"}));

TEST(Binding, EyeFoundBelowTheHeadByItsWord) {
  RigBuilder rb;
  rb.Add("Hips", "").Add("Neck", "Hips").Add("Head", "Neck");
  rb.Add("LeftEyeball_jnt", "Head").Add("RightEyeball_jnt", "Head").Add("LeftEyeBrow", "Head");
  const Rig rig = rb.Build();
  ExpectBinding(rig, BindRig(rig),
                {{R::kHips, {"Hips", S::kName}},
                 {R::kNeck, {"Neck", S::kName}},
                 {R::kHead, {"Head", S::kName}},
                 {R::kLeftEye, {"LeftEyeball_jnt", S::kStructure}},
                 {R::kRightEye, {"RightEyeball_jnt", S::kStructure}}});
}

// Blender's leaf bones ("_end") and other helpers take no role, even where a name rule
// would otherwise accept them.
// Blender appends the armature's name to every bone on some exports (Godette:
// "head_Armature", "upper_arm.l_Armature"); such a word on most bones says nothing about
// their roles.
TEST(Binding, AWordOnEveryBoneIsNotPartOfItsName) {
  RigBuilder rb;
  rb.Add("pelvis_Armature", "")
      .Add("tummy_Armature", "pelvis_Armature")
      .Add("chest_Armature", "tummy_Armature")
      .Add("neck_Armature", "chest_Armature")
      .Add("head_Armature", "neck_Armature");
  for (const std::string s : {"l", "r"}) {
    rb.Add("shoulder." + s + "_Armature", "chest_Armature")
        .Add("upper_arm." + s + "_Armature", "shoulder." + s + "_Armature")
        .Add("lowerarm." + s + "_Armature", "upper_arm." + s + "_Armature")
        .Add("hand." + s + "_Armature", "lowerarm." + s + "_Armature");
  }
  const Rig rig = rb.Build();
  const Expected want = {
      {R::kHips, {"pelvis_Armature", S::kName}},
      {R::kSpine, {"tummy_Armature", S::kStructure}},
      {R::kChest, {"chest_Armature", S::kName}},
      {R::kNeck, {"neck_Armature", S::kName}},
      {R::kHead, {"head_Armature", S::kName}},
      {R::kLeftShoulder, {"shoulder.l_Armature", S::kName}},
      {R::kRightShoulder, {"shoulder.r_Armature", S::kName}},
      {R::kLeftUpperArm, {"upper_arm.l_Armature", S::kName}},
      {R::kRightUpperArm, {"upper_arm.r_Armature", S::kName}},
      {R::kLeftLowerArm, {"lowerarm.l_Armature", S::kName}},
      {R::kRightLowerArm, {"lowerarm.r_Armature", S::kName}},
      {R::kLeftHand, {"hand.l_Armature", S::kName}},
      {R::kRightHand, {"hand.r_Armature", S::kName}},
  };
  ExpectBinding(rig, BindRig(rig), want);
}

TEST(Binding, EndBonesTakeNoRole) {
  RigBuilder rb;
  rb.Add("Hips", "").Add("Neck", "Hips").Add("Head", "Neck");
  rb.Add("LeftEye_end", "Head").Add("RightEye_end", "Head");
  const Rig rig = rb.Build();
  ExpectBinding(rig, BindRig(rig),
                {{R::kHips, {"Hips", S::kName}},
                 {R::kNeck, {"Neck", S::kName}},
                 {R::kHead, {"Head", S::kName}}});
}

// ---- Unreal -----------------------------------------------------------------------------

TEST(Binding, UnrealMannequinNames) {
  RigBuilder rb;
  rb.Add("root", "")
      .Add("pelvis", "root")
      .Add("spine_01", "pelvis")
      .Add("spine_02", "spine_01")
      .Add("spine_03", "spine_02")
      .Add("spine_04", "spine_03")
      .Add("spine_05", "spine_04")
      .Add("neck_01", "spine_05")
      .Add("neck_02", "neck_01")
      .Add("head", "neck_02")
      .Add("FACIAL_C_FacialRoot", "head")
      .Add("FACIAL_C_Jaw", "FACIAL_C_FacialRoot")
      .Add("FACIAL_L_Eye", "FACIAL_C_FacialRoot")
      .Add("FACIAL_R_Eye", "FACIAL_C_FacialRoot")
      .Add("ik_hand_root", "root")
      .Add("ik_hand_gun", "ik_hand_root");
  const char* ue[5] = {"thumb", "index", "middle", "ring", "pinky"};
  for (const std::string s : {"l", "r"}) {
    rb.Add("clavicle_" + s, "spine_05")
        .Add("upperarm_" + s, "clavicle_" + s)
        .Add("upperarm_twist_01_" + s, "upperarm_" + s)
        .Add("lowerarm_" + s, "upperarm_" + s)
        .Add("lowerarm_twist_01_" + s, "lowerarm_" + s)
        .Add("hand_" + s, "lowerarm_" + s)
        .Add("ik_hand_" + s, "ik_hand_gun");
    for (int f = 0; f < 5; ++f) {
      std::string parent = "hand_" + s;
      if (f > 0) {  // UE5's metacarpals are no role.
        rb.Add(std::string(ue[f]) + "_metacarpal_" + s, parent);
        parent = std::string(ue[f]) + "_metacarpal_" + s;
      }
      for (int j = 1; j <= 3; ++j) {
        const std::string name = std::string(ue[f]) + "_0" + std::to_string(j) + "_" + s;
        rb.Add(name, parent);
        parent = name;
      }
    }
    rb.Add("thigh_" + s, "pelvis").Add("calf_" + s, "thigh_" + s).Add("foot_" + s, "calf_" + s);
  }
  const Rig rig = rb.Build();
  Expected e = {
      {R::kRoot, {"root", S::kExact}},
      {R::kHips, {"pelvis", S::kName}},
      {R::kSpine, {"spine_01", S::kName}},
      {R::kChest, {"spine_05", S::kStructure}},
      {R::kNeck, {"neck_01", S::kName}},
      {R::kHead, {"head", S::kExact}},
      {R::kJaw, {"FACIAL_C_Jaw", S::kName}},
      {R::kLeftEye, {"FACIAL_L_Eye", S::kName}},
      {R::kRightEye, {"FACIAL_R_Eye", S::kName}},
  };
  for (const std::string s : {"l", "r"}) {
    const bool left = s == "l";
    e[left ? R::kLeftShoulder : R::kRightShoulder] = {"clavicle_" + s, S::kName};
    e[left ? R::kLeftUpperArm : R::kRightUpperArm] = {"upperarm_" + s, S::kName};
    e[left ? R::kLeftLowerArm : R::kRightLowerArm] = {"lowerarm_" + s, S::kName};
    e[left ? R::kLeftHand : R::kRightHand] = {"hand_" + s, S::kName};
  }
  ExpectFingers(&e, 3, [&](bool left, int f, int j) {
    return std::string(ue[f]) + "_0" + std::to_string(j + 1) + (left ? "_l" : "_r");
  });
  ExpectBinding(rig, BindRig(rig), e);
}

// ---- Unity humanoid display names -------------------------------------------------------

class UnityNames : public ::testing::TestWithParam<const char*> {};

TEST_P(UnityNames, BindWithTheThumbShiftedToVrm1) {
  const std::string sep = GetParam();
  auto n = [&](std::initializer_list<std::string> words) {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
    return out;
  };
  RigBuilder rb;
  rb.Add("Hips", "")
      .Add("Spine", "Hips")
      .Add("Chest", "Spine")
      .Add(n({"Upper", "Chest"}), "Chest")
      .Add("Neck", n({"Upper", "Chest"}))
      .Add("Head", "Neck")
      .Add("Jaw", "Head")
      .Add(n({"Left", "Eye"}), "Head")
      .Add(n({"Right", "Eye"}), "Head");
  const char* unity_joint[3] = {"Proximal", "Intermediate", "Distal"};
  for (const std::string side : {"Left", "Right"}) {
    rb.Add(n({side, "Shoulder"}), n({"Upper", "Chest"}))
        .Add(n({side, "Upper", "Arm"}), n({side, "Shoulder"}))
        .Add(n({side, "Lower", "Arm"}), n({side, "Upper", "Arm"}))
        .Add(n({side, "Hand"}), n({side, "Lower", "Arm"}));
    for (const char* f : kFingerNames) {
      std::string parent = n({side, "Hand"});
      for (const char* j : unity_joint) {
        const std::string name = n({side, f, j});
        rb.Add(name, parent);
        parent = name;
      }
    }
  }
  const Rig rig = rb.Build();
  Expected e = {
      {R::kHips, {"Hips", S::kName}},
      {R::kSpine, {"Spine", S::kName}},
      {R::kChest, {"Chest", S::kName}},
      {R::kNeck, {"Neck", S::kName}},
      {R::kHead, {"Head", S::kName}},
      {R::kJaw, {"Jaw", S::kName}},
      {R::kLeftEye, {n({"Left", "Eye"}), S::kName}},
      {R::kRightEye, {n({"Right", "Eye"}), S::kName}},
  };
  for (const std::string side : {"Left", "Right"}) {
    const bool left = side == "Left";
    e[left ? R::kLeftShoulder : R::kRightShoulder] = {n({side, "Shoulder"}), S::kName};
    e[left ? R::kLeftUpperArm : R::kRightUpperArm] = {n({side, "Upper", "Arm"}), S::kName};
    e[left ? R::kLeftLowerArm : R::kRightLowerArm] = {n({side, "Lower", "Arm"}), S::kName};
    e[left ? R::kLeftHand : R::kRightHand] = {n({side, "Hand"}), S::kName};
  }
  // Unity's (and VRM 0.x's) thumb proximal is VRM 1.0's thumb metacarpal.
  ExpectFingers(&e, 3, [&](bool left, int f, int j) {
    return n({left ? "Left" : "Right", kFingerNames[f], unity_joint[j]});
  });
  ExpectBinding(rig, BindRig(rig), e);
}

INSTANTIATE_TEST_SUITE_P(Binding, UnityNames, ::testing::Values(" ", ""));

// ---- RobotExpressive and the Fox (names as in their files) ------------------------------

TEST(Binding, RobotExpressiveNames) {
  RigBuilder rb;
  rb.Add("Bone", "")
      .Add("Body", "Bone")
      .Add("Torso", "Body")  // A second node of that name, outside the spine.
      .Add("Hips", "Body")
      .Add("Abdomen", "Hips")
      .Add("Torso_10", "Abdomen")
      .Add("Neck", "Torso_10")
      .Add("Head", "Neck")
      .Add("Head_13", "Head")
      .Add("Head_end", "Head");
  for (const std::string s : {"L", "R"}) {
    rb.Add("Shoulder." + s, "Torso_10")
        .Add("UpperArm." + s, "Shoulder." + s)
        .Add("Arm." + s, "UpperArm." + s)
        .Add("LowerArm." + s, "UpperArm." + s)
        .Add("Palm2." + s, "LowerArm." + s)
        .Add("Middle1." + s, "Palm2." + s)
        .Add("Middle2." + s, "Middle1." + s)
        .Add("Middle2." + s + "_end", "Middle2." + s)
        .Add("Thumb." + s, "LowerArm." + s)
        .Add("Thumb2." + s, "Thumb." + s)
        .Add("Palm1." + s, "LowerArm." + s)
        .Add("Index." + s, "Palm1." + s)
        .Add("Index2." + s, "Index." + s)
        .Add("Palm3." + s, "LowerArm." + s)
        .Add("Ring1." + s, "Palm3." + s)
        .Add("Ring2." + s, "Ring1." + s)
        .Add("UpperLeg." + s, "Body")
        .Add("PoleTarget." + s, "Bone")
        .Add("Foot." + s, "Bone");
  }
  const Rig rig = rb.Build();
  Expected e = {
      {R::kHips, {"Hips", S::kName}},      {R::kSpine, {"Abdomen", S::kName}},
      {R::kChest, {"Torso_10", S::kName}}, {R::kNeck, {"Neck", S::kName}},
      {R::kHead, {"Head", S::kName}},
  };
  for (const std::string s : {"L", "R"}) {
    const bool left = s == "L";
    e[left ? R::kLeftShoulder : R::kRightShoulder] = {"Shoulder." + s, S::kName};
    e[left ? R::kLeftUpperArm : R::kRightUpperArm] = {"UpperArm." + s, S::kName};
    e[left ? R::kLeftLowerArm : R::kRightLowerArm] = {"LowerArm." + s, S::kName};
    // No hand bone: the middle finger's palm.
    e[left ? R::kLeftHand : R::kRightHand] = {"Palm2." + s, S::kStructure};
    e[Finger(left, 0, 0)] = {"Thumb." + s, S::kName};
    e[Finger(left, 0, 1)] = {"Thumb2." + s, S::kName};
    e[Finger(left, 1, 0)] = {"Index." + s, S::kName};
    e[Finger(left, 1, 1)] = {"Index2." + s, S::kName};
    e[Finger(left, 2, 0)] = {"Middle1." + s, S::kName};
    e[Finger(left, 2, 1)] = {"Middle2." + s, S::kName};
    e[Finger(left, 3, 0)] = {"Ring1." + s, S::kName};
    e[Finger(left, 3, 1)] = {"Ring2." + s, S::kName};
  }
  ExpectBinding(rig, BindRig(rig), e);
}

TEST(Binding, FoxBindsWhatAQuadrupedHas) {
  RigBuilder rb;
  rb.Add("_rootJoint", "")
      .Add("b_Root_00", "_rootJoint")
      .Add("b_Hip_01", "b_Root_00")
      .Add("b_Spine01_02", "b_Hip_01")
      .Add("b_Spine02_03", "b_Spine01_02")
      .Add("b_Neck_04", "b_Spine02_03")
      .Add("b_Head_05", "b_Neck_04")
      .Add("b_RightUpperArm_06", "b_Spine02_03")
      .Add("b_RightForeArm_07", "b_RightUpperArm_06")
      .Add("b_RightHand_08", "b_RightForeArm_07")
      .Add("b_LeftUpperArm_09", "b_Spine02_03")
      .Add("b_LeftForeArm_010", "b_LeftUpperArm_09")
      .Add("b_LeftHand_011", "b_LeftForeArm_010")
      .Add("b_Tail01_012", "b_Hip_01")
      .Add("b_LeftLeg01_015", "b_Hip_01")
      .Add("b_LeftFoot01_017", "b_LeftLeg01_015");
  const Rig rig = rb.Build();
  ExpectBinding(rig, BindRig(rig),
                {{R::kRoot, {"b_Root_00", S::kName}},
                 {R::kHips, {"b_Hip_01", S::kName}},
                 {R::kSpine, {"b_Spine01_02", S::kName}},
                 {R::kChest, {"b_Spine02_03", S::kStructure}},
                 {R::kNeck, {"b_Neck_04", S::kName}},
                 {R::kHead, {"b_Head_05", S::kName}},
                 {R::kLeftUpperArm, {"b_LeftUpperArm_09", S::kName}},
                 {R::kRightUpperArm, {"b_RightUpperArm_06", S::kName}},
                 {R::kLeftLowerArm, {"b_LeftForeArm_010", S::kName}},
                 {R::kRightLowerArm, {"b_RightForeArm_07", S::kName}},
                 {R::kLeftHand, {"b_LeftHand_011", S::kName}},
                 {R::kRightHand, {"b_RightHand_08", S::kName}}});
}

// ---- Structure, precedence, overrides ---------------------------------------------------

TEST(Binding, SpineAndChestFromTheHierarchyWhenUnnamed) {
  RigBuilder rb;
  rb.Add("Hips", "").Add("lower_back", "Hips").Add("upper_back", "lower_back");
  rb.Add("Neck", "upper_back").Add("Head", "Neck");
  const Rig rig = rb.Build();
  ExpectBinding(rig, BindRig(rig),
                {{R::kHips, {"Hips", S::kName}},
                 {R::kSpine, {"lower_back", S::kStructure}},
                 {R::kChest, {"upper_back", S::kStructure}},
                 {R::kNeck, {"Neck", S::kName}},
                 {R::kHead, {"Head", S::kName}}});
}

TEST(Binding, ExactNamesAreExact) {
  RigBuilder rb;
  rb.Add("hips", "").Add("spine", "hips").Add("chest", "spine").Add("neck", "chest");
  rb.Add("head", "neck").Add("leftEye", "head").Add("leftRingProximal", "head");
  const Rig rig = rb.Build();
  ExpectBinding(rig, BindRig(rig),
                {{R::kHips, {"hips", S::kExact}},
                 {R::kSpine, {"spine", S::kExact}},
                 {R::kChest, {"chest", S::kExact}},
                 {R::kNeck, {"neck", S::kExact}},
                 {R::kHead, {"head", S::kExact}},
                 {R::kLeftEye, {"leftEye", S::kExact}},
                 {R::kLeftRingProximal, {"leftRingProximal", S::kExact}}});
}

TEST(Binding, VrmHumanoidComesBeforeNames) {
  RigBuilder rb;
  rb.Add("Hips", "").Add("pelvis_custom", "Hips").Add("Spine", "pelvis_custom");
  rb.Add("Spine1", "Spine").Add("Neck", "Spine1").Add("Head", "Neck").Add("LeftEye", "Head");
  rb.desc().source.format = RigFormat::kVrm1;
  rb.desc().source.humanoid = {{"hips", "pelvis_custom"},
                               {"upperChest", "Spine1"},
                               {"head", "Head"},
                               {"leftUpperLeg", "Hips"},  // Not an Enliven role.
                               {"rightEye", "no_such_bone"}};
  const Rig rig = rb.Build();
  ExpectBinding(rig, BindRig(rig),
                {{R::kHips, {"pelvis_custom", S::kHumanoid}},
                 {R::kSpine, {"Spine", S::kName}},
                 {R::kChest, {"Spine1", S::kHumanoid}},  // upperChest, as there is no chest.
                 {R::kNeck, {"Neck", S::kName}},
                 {R::kHead, {"Head", S::kHumanoid}},
                 {R::kLeftEye, {"LeftEye", S::kName}}});
}

TEST(Binding, HumanoidChestWinsOverUpperChest) {
  RigBuilder rb;
  rb.Add("a", "").Add("b", "a").Add("c", "b");
  rb.desc().source.humanoid = {{"upperChest", "c"}, {"chest", "b"}, {"hips", "a"}};
  const Rig rig = rb.Build();
  ExpectBinding(rig, BindRig(rig),
                {{R::kHips, {"a", S::kHumanoid}}, {R::kChest, {"b", S::kHumanoid}}});
}

TEST(Binding, OverridesWin) {
  const Rig rig = MixamoRig("mixamorig:");
  BindOverrides o;
  o.bone[static_cast<size_t>(R::kHead)] = kBindNone;
  o.bone[static_cast<size_t>(R::kLeftEye)] = rig.FindBone("mixamorig:HeadTop_End");
  o.bone[static_cast<size_t>(R::kRightHand)] = 100000;  // Out of range: unbound.
  Expected e = MixamoExpected("mixamorig:");
  e[R::kHead] = {"<none>", S::kNone};
  e[R::kLeftEye] = {"mixamorig:HeadTop_End", S::kMapping};
  e[R::kRightHand] = {"<none>", S::kNone};
  ExpectBinding(rig, BindRig(rig, o), e);
}

// ---- Face channels ----------------------------------------------------------------------

TEST(Binding, ArkitSpellings) {
  RigBuilder rb;
  rb.Add("Head", "");
  rb.desc().morph_names = {"Angry",
                           "eyeBlink_L",
                           "eyeBlinkLeft",
                           "EyeBlinkRight",
                           "eye_wide_left",
                           "blendShape1.eyeWideRight",
                           "blendShape.jawOpen",
                           "ARKit_mouthSmileLeft",
                           "MOUTHSMILE_R",
                           "browinnerup",
                           "Fcl_EYE_Close_L",
                           "mouthLeft"};
  const Rig rig = rb.Build();
  BindOverrides o;
  o.morph[static_cast<size_t>(MorphChannel::kTongueOut)] = 0;  // "Angry", by a mapping.
  o.morph[static_cast<size_t>(MorphChannel::kMouthLeft)] = kBindNone;
  const RigBinding b = BindRig(rig, o);
  const std::map<MorphChannel, std::pair<std::string, BindSource>> want = {
      {MorphChannel::kEyeBlinkLeft, {"eyeBlinkLeft", S::kExact}},
      {MorphChannel::kEyeBlinkRight, {"EyeBlinkRight", S::kName}},
      {MorphChannel::kEyeWideLeft, {"eye_wide_left", S::kName}},
      {MorphChannel::kEyeWideRight, {"blendShape1.eyeWideRight", S::kName}},
      {MorphChannel::kJawOpen, {"blendShape.jawOpen", S::kName}},
      {MorphChannel::kMouthSmileLeft, {"ARKit_mouthSmileLeft", S::kName}},
      {MorphChannel::kMouthSmileRight, {"MOUTHSMILE_R", S::kName}},
      {MorphChannel::kBrowInnerUp, {"browinnerup", S::kName}},
      {MorphChannel::kTongueOut, {"Angry", S::kMapping}},
  };
  for (int c = 0; c < kMorphChannelCount; ++c) {
    const auto channel = static_cast<MorphChannel>(c);
    const int32_t got = b.morph[static_cast<size_t>(c)];
    const std::string got_name = got >= 0 ? rig.morph_names()[static_cast<size_t>(got)] : "<none>";
    const auto it = want.find(channel);
    EXPECT_EQ(got_name, it == want.end() ? "<none>" : it->second.first)
        << MorphChannelName(channel);
    EXPECT_EQ(b.morph_source[static_cast<size_t>(c)],
              it == want.end() ? S::kNone : it->second.second)
        << MorphChannelName(channel);
  }
}

// ---- Facing -----------------------------------------------------------------------------

// A T-pose facing +Z: its left (+X) is where glTF puts it.
RigBuilder PlainHumanoid() {
  RigBuilder rb;
  rb.Add("Root", "")
      .Add("Hips", "Root", {0, 1.0f, 0})
      .Add("Spine", "Hips", {0, 0.2f, 0})
      .Add("Chest", "Spine", {0, 0.2f, 0})
      .Add("Neck", "Chest", {0, 0.2f, 0})
      .Add("Head", "Neck", {0, 0.1f, 0});
  for (const std::string s : {"L", "R"}) {
    const float x = s == "L" ? 1.0f : -1.0f;
    rb.Add("shoulder." + s, "Chest", {0.05f * x, 0.15f, 0})
        .Add("upper_arm." + s, "shoulder." + s, {0.1f * x, 0, 0})
        .Add("forearm." + s, "upper_arm." + s, {0.25f * x, 0, 0})
        .Add("hand." + s, "forearm." + s, {0.25f * x, 0, 0})
        .Add("thigh." + s, "Hips", {0.1f * x, 0, 0})
        .Add("foot." + s, "thigh." + s, {0, -0.9f, 0});
  }
  return rb;
}

void ExpectVec(glm::vec3 got, glm::vec3 want, const char* what) {
  EXPECT_NEAR(got.x, want.x, 1e-4f) << what;
  EXPECT_NEAR(got.y, want.y, 1e-4f) << what;
  EXPECT_NEAR(got.z, want.z, 1e-4f) << what;
}

TEST(Facing, GltfRigFacesPlusZ) {
  RigBuilder rb = PlainHumanoid();
  rb.desc().source.format = RigFormat::kGltf;
  const Rig rig = rb.Build();
  const RigFacing f = DetectFacing(rig, BindRig(rig));
  EXPECT_EQ(f.source, FacingSource::kGeometry);
  ExpectVec(f.forward, {0, 0, 1}, "forward");
  ExpectVec(f.up, {0, 1, 0}, "up");
}

TEST(Facing, TurnedAtTheRootFacesMinusZ) {
  RigBuilder rb = PlainHumanoid();
  rb.desc().bones[0].rest.rotation = glm::angleAxis(3.14159265f, glm::vec3(0, 1, 0));
  const Rig rig = rb.Build();
  const RigFacing f = DetectFacing(rig, BindRig(rig));
  EXPECT_EQ(f.source, FacingSource::kGeometry);
  ExpectVec(f.forward, {0, 0, -1}, "forward");
  ExpectVec(f.up, {0, 1, 0}, "up");
}

TEST(Facing, VrmRuleWithoutGeometry) {
  RigBuilder rb;
  rb.Add("Hips", "").Add("Head", "Hips");
  rb.desc().source.format = RigFormat::kVrm0;
  const Rig vrm0 = rb.Build();
  RigFacing f = DetectFacing(vrm0, BindRig(vrm0));
  EXPECT_EQ(f.source, FacingSource::kVrm);
  ExpectVec(f.forward, {0, 0, -1}, "VRM 0.x forward");
  rb.desc().source.format = RigFormat::kVrm1;
  const Rig vrm1 = rb.Build();
  f = DetectFacing(vrm1, BindRig(vrm1));
  EXPECT_EQ(f.source, FacingSource::kVrm);
  ExpectVec(f.forward, {0, 0, 1}, "VRM 1.0 forward");
  rb.desc().source.format = RigFormat::kGltf;
  const Rig gltf = rb.Build();
  f = DetectFacing(gltf, BindRig(gltf));
  EXPECT_EQ(f.source, FacingSource::kDefault);
  ExpectVec(f.forward, {0, 0, 1}, "default forward");
}

// A VRM 0.x that was turned to face +Z (as some converters do): the geometry is believed.
TEST(Facing, GeometryWinsOverTheVrmRule) {
  RigBuilder rb = PlainHumanoid();
  rb.desc().source.format = RigFormat::kVrm0;
  const Rig rig = rb.Build();
  const RigFacing f = DetectFacing(rig, BindRig(rig));
  EXPECT_EQ(f.source, FacingSource::kGeometry);
  ExpectVec(f.forward, {0, 0, 1}, "forward");
}

// Mixamo through Blender: an armature at 0.01 scale, turned -90 deg about X (Z-up bones in
// a Y-up file). Bones laid out Z-up, character's front -Y, so in model space it faces +Z.
TEST(Facing, ScaledAndTurnedArmature) {
  RigBuilder rb;
  rb.Add("Armature", "")
      .Add("mixamorig:Hips", "Armature", {0, 0, 100.0f})
      .Add("mixamorig:Spine", "mixamorig:Hips", {0, 0, 20.0f})
      .Add("mixamorig:Neck", "mixamorig:Spine", {0, 0, 40.0f})
      .Add("mixamorig:Head", "mixamorig:Neck", {0, 0, 10.0f})
      .Add("mixamorig:LeftShoulder", "mixamorig:Spine", {5.0f, 0, 35.0f})
      .Add("mixamorig:RightShoulder", "mixamorig:Spine", {-5.0f, 0, 35.0f})
      .Add("mixamorig:LeftArm", "mixamorig:LeftShoulder", {10.0f, 0, 0})
      .Add("mixamorig:RightArm", "mixamorig:RightShoulder", {-10.0f, 0, 0});
  rb.desc().bones[0].rest.scale = glm::vec3(0.01f);
  rb.desc().bones[0].rest.rotation = glm::angleAxis(-1.5707963f, glm::vec3(1, 0, 0));
  const Rig rig = rb.Build();
  const RigFacing f = DetectFacing(rig, BindRig(rig));
  EXPECT_EQ(f.source, FacingSource::kGeometry);
  ExpectVec(f.forward, {0, 0, 1}, "forward");
  ExpectVec(f.up, {0, 1, 0}, "up");
  EXPECT_NEAR(glm::dot(f.forward, f.up), 0.0f, 1e-5f);
}

TEST(Facing, APostureDoesNotTiltTheFacing) {
  RigBuilder rb = PlainHumanoid();
  rb.desc().bones[5].rest.translation = {0, 0.1f, 0.1f};  // The head leans forward 8 deg.
  const Rig rig = rb.Build();
  const RigFacing f = DetectFacing(rig, BindRig(rig));
  EXPECT_EQ(f.source, FacingSource::kGeometry);
  // Within 20 deg of the model axes the facing is the axes: a stoop is not a facing.
  EXPECT_EQ(f.forward, glm::vec3(0, 0, 1));
  EXPECT_EQ(f.up, glm::vec3(0, 1, 0));
}

TEST(Facing, ARigTurnedOffTheAxesKeepsItsExactFacing) {
  RigBuilder rb = PlainHumanoid();
  // The whole rig turned 40 deg about +Y at its root.
  rb.desc().bones[0].rest.rotation = glm::angleAxis(glm::radians(40.0f), glm::vec3(0, 1, 0));
  const Rig rig = rb.Build();
  const RigFacing f = DetectFacing(rig, BindRig(rig));
  EXPECT_EQ(f.source, FacingSource::kGeometry);
  EXPECT_NEAR(f.forward.x, std::sin(glm::radians(40.0f)), 1e-4f);
  EXPECT_NEAR(f.forward.z, std::cos(glm::radians(40.0f)), 1e-4f);
  EXPECT_NEAR(glm::dot(f.forward, f.up), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(f.up), 1.0f, 1e-5f);
}

// ---- A real file ------------------------------------------------------------------------

TEST(Binding, RobotExpressiveFile) {
  ENLIVEN_ASSETS(assets);
  RigDesc desc;
  std::string error;
  ASSERT_TRUE(LoadRigDescFromGltfFile(
      test::Asset(assets, "RobotExpressive/RobotExpressive.glb").string(), &desc, &error))
      << error;
  Rig rig;
  ASSERT_TRUE(Rig::Build(std::move(desc), &rig, &error)) << error;
  const RigBinding b = BindRig(rig);
  auto bound = [&](BoneRole r) {
    const int32_t i = b.bone[static_cast<size_t>(r)];
    return i >= 0 ? rig.bones()[static_cast<size_t>(i)].name : std::string("<none>");
  };
  EXPECT_EQ(bound(R::kHips), "Hips");
  EXPECT_EQ(bound(R::kSpine), "Abdomen");
  EXPECT_EQ(bound(R::kNeck), "Neck");
  EXPECT_EQ(bound(R::kHead), "Head");
  // The chest is the joint "Torso" under Abdomen, whatever name the importer gave it.
  const int32_t chest = b.bone[static_cast<size_t>(R::kChest)];
  ASSERT_GE(chest, 0);
  EXPECT_EQ(rig.bones()[static_cast<size_t>(chest)].parent, rig.FindBone("Abdomen"));
  for (const std::string s : {"L", "R"}) {
    const bool left = s == "L";
    EXPECT_EQ(bound(left ? R::kLeftShoulder : R::kRightShoulder), "Shoulder." + s);
    EXPECT_EQ(bound(left ? R::kLeftUpperArm : R::kRightUpperArm), "UpperArm." + s);
    EXPECT_EQ(bound(left ? R::kLeftLowerArm : R::kRightLowerArm), "LowerArm." + s);
    EXPECT_EQ(bound(left ? R::kLeftHand : R::kRightHand), "Palm2." + s);
    EXPECT_EQ(bound(Finger(left, 0, 0)), "Thumb." + s);
    EXPECT_EQ(bound(Finger(left, 0, 1)), "Thumb2." + s);
    EXPECT_EQ(bound(Finger(left, 1, 0)), "Index." + s);
    EXPECT_EQ(bound(Finger(left, 1, 1)), "Index2." + s);
    EXPECT_EQ(bound(Finger(left, 2, 0)), "Middle1." + s);
    EXPECT_EQ(bound(Finger(left, 2, 1)), "Middle2." + s);
    EXPECT_EQ(bound(Finger(left, 3, 0)), "Ring1." + s);
    EXPECT_EQ(bound(Finger(left, 3, 1)), "Ring2." + s);
    EXPECT_EQ(bound(Finger(left, 4, 0)), "<none>");
  }
  // Its morphs (Angry, Surprised, Sad) are not ARKit's: nothing binds.
  for (int c = 0; c < kMorphChannelCount; ++c) EXPECT_EQ(b.morph[static_cast<size_t>(c)], -1);
  // three.js shows it facing the camera: +Z, through its armature's turn and 100x scale.
  const RigFacing f = DetectFacing(rig, b);
  EXPECT_EQ(f.source, FacingSource::kGeometry);
  EXPECT_GT(f.forward.z, 0.95f);
  EXPECT_GT(f.up.y, 0.95f);
}

// A quadruped: its head is ahead of its hips, not above them, so up stays +Y and the fox
// faces where it walks (+Z in the file).
TEST(Binding, FoxFile) {
  ENLIVEN_ASSETS(assets);
  RigDesc desc;
  std::string error;
  ASSERT_TRUE(LoadRigDescFromGltfFile(test::Asset(assets, "Fox/Fox.glb").string(), &desc, &error))
      << error;
  Rig rig;
  ASSERT_TRUE(Rig::Build(std::move(desc), &rig, &error)) << error;
  const RigBinding b = BindRig(rig);
  auto bound = [&](BoneRole r) {
    const int32_t i = b.bone[static_cast<size_t>(r)];
    return i >= 0 ? rig.bones()[static_cast<size_t>(i)].name : std::string("<none>");
  };
  EXPECT_EQ(bound(R::kHips), "b_Hip_01");
  EXPECT_EQ(bound(R::kSpine), "b_Spine01_02");
  EXPECT_EQ(bound(R::kChest), "b_Spine02_03");
  EXPECT_EQ(bound(R::kNeck), "b_Neck_04");
  EXPECT_EQ(bound(R::kHead), "b_Head_05");
  EXPECT_EQ(bound(R::kLeftHand), "b_LeftHand_011");
  const RigFacing f = DetectFacing(rig, b);
  EXPECT_EQ(f.source, FacingSource::kGeometry);
  EXPECT_GT(f.forward.z, 0.99f);
  EXPECT_GT(f.up.y, 0.99f);
}

}  // namespace
}  // namespace enliven::animation
