// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// What the importer reads of VRM 0.x (`VRM`) and VRM 1.0 (`VRMC_vrm`): humanoid map,
// expressions and look-at, from the shared models and from small hand-written files.
#include <gtest/gtest.h>

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "enliven/animation/gltf_io.h"
#include "support/assets.h"

namespace enliven::animation {
namespace {

std::span<const uint8_t> Bytes(const std::string& text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

RigDesc LoadFile(const std::filesystem::path& path) {
  RigDesc desc;
  std::string error;
  EXPECT_TRUE(LoadRigDescFromGltfFile(path.string(), &desc, &error)) << error;
  return desc;
}

RigDesc LoadText(const std::string& text) {
  RigDesc desc;
  std::string error;
  EXPECT_TRUE(LoadRigDescFromGltfMemory(Bytes(text), &desc, &error)) << error;
  return desc;
}

std::string Humanoid(const RigSource& source, const std::string& role) {
  for (const HumanoidBone& h : source.humanoid)
    if (h.role == role) return h.bone;
  return {};
}

const RigExpression* Expression(const RigSource& source, const std::string& name) {
  for (const RigExpression& e : source.expressions)
    if (e.name == name) return &e;
  return nullptr;
}

bool HasNoteWith(const RigSource& source, const std::string& fragment) {
  return std::any_of(source.notes.begin(), source.notes.end(), [&](const std::string& note) {
    return note.find(fragment) != std::string::npos;
  });
}

// Every humanoid bone and every bound morph names something the rig has.
void ExpectBindsResolve(const RigDesc& desc) {
  for (const HumanoidBone& h : desc.source.humanoid)
    EXPECT_TRUE(std::any_of(desc.bones.begin(), desc.bones.end(),
                            [&](const Bone& b) { return b.name == h.bone; }))
        << h.role << " -> " << h.bone;
  for (const RigExpression& e : desc.source.expressions)
    for (const MorphBind& bind : e.binds)
      EXPECT_NE(std::find(desc.morph_names.begin(), desc.morph_names.end(), bind.morph),
                desc.morph_names.end())
          << e.name << " -> " << bind.morph;
}

void ExpectMap(const LookAtRangeMap& map, float input_max_deg, float output_scale,
               const char* what) {
  EXPECT_FLOAT_EQ(map.input_max_deg, input_max_deg) << what;
  EXPECT_FLOAT_EQ(map.output_scale, output_scale) << what;
}

// ---------------------------------------------------------------------------------------
// Shared models.

TEST(VrmImportAssets, GodetteIsVrm0WithHumanoidGroupsAndBlendShapeLookAt) {
  ENLIVEN_ASSETS(dir);
  const RigDesc desc = LoadFile(test::Asset(dir, "Godette_vrm/Godette_vrm_v4.vrm"));
  const RigSource& s = desc.source;
  EXPECT_EQ(s.format, RigFormat::kVrm0);
  EXPECT_EQ(s.humanoid.size(), 45u);
  EXPECT_EQ(Humanoid(s, "chest"), "chest_Armature");
  EXPECT_EQ(Humanoid(s, "neck"), "neck_Armature");
  EXPECT_EQ(Humanoid(s, "head"), "head_Armature");
  EXPECT_EQ(Humanoid(s, "leftIndexProximal"), "Finger.l_Armature");
  // 0.x thumbProximal / Intermediate / Distal are 1.0's thumbMetacarpal / Proximal / Distal.
  EXPECT_EQ(Humanoid(s, "leftThumbMetacarpal"), "thumb.1.l_Armature");
  EXPECT_EQ(Humanoid(s, "leftThumbProximal"), "thumb.2.l_Armature");
  EXPECT_EQ(Humanoid(s, "rightThumbDistal"), "thumb.3.r_Armature");
  EXPECT_EQ(Humanoid(s, "leftThumbIntermediate"), "");

  ASSERT_EQ(s.expressions.size(), 17u);
  for (const char* name :
       {"neutral", "aa", "ih", "ou", "ee", "oh", "blink", "happy", "angry", "sad", "relaxed",
        "lookUp", "lookDown", "lookLeft", "lookRight", "blinkLeft", "blinkRight"}) {
    const RigExpression* e = Expression(s, name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_TRUE(e->preset) << name;
    const bool binary = std::string(name) == "blinkLeft" || std::string(name) == "blinkRight";
    EXPECT_EQ(e->is_binary, binary) << name;
    EXPECT_EQ(e->override_blink, ExpressionOverride::kNone) << name;
  }
  // Joy: oh at 50 and look_up at 25 percent in the file.
  const RigExpression* happy = Expression(s, "happy");
  ASSERT_EQ(happy->binds.size(), 2u);
  EXPECT_EQ(happy->binds[0].morph, "oh");
  EXPECT_FLOAT_EQ(happy->binds[0].weight, 0.5f);
  EXPECT_EQ(happy->binds[1].morph, "look_up");
  EXPECT_FLOAT_EQ(happy->binds[1].weight, 0.25f);
  EXPECT_EQ(Expression(s, "blink")->binds.size(), 2u);
  EXPECT_TRUE(Expression(s, "neutral")->binds.empty());
  ExpectBindsResolve(desc);

  EXPECT_EQ(s.look_at.type, LookAtType::kExpression);
  ASSERT_TRUE(s.look_at.has_offset);
  EXPECT_FLOAT_EQ(s.look_at.offset_from_head.x, 0.0f);
  EXPECT_FLOAT_EQ(s.look_at.offset_from_head.y, 0.146f);
  EXPECT_FLOAT_EQ(s.look_at.offset_from_head.z, 0.122f);
  ExpectMap(s.look_at.horizontal_inner, 90.0f, 10.0f, "horizontal inner");
  ExpectMap(s.look_at.horizontal_outer, 90.0f, 7.1f, "horizontal outer");
  ExpectMap(s.look_at.vertical_down, 90.0f, 3.9f, "vertical down");
  ExpectMap(s.look_at.vertical_up, 90.0f, 2.9f, "vertical up");
  EXPECT_TRUE(HasNoteWith(s, "look-at curves are not kept"));
}

TEST(VrmImportAssets, DebugRobotIsVrm1WithEyesPresetsAndBoneLookAt) {
  ENLIVEN_ASSETS(dir);
  const RigDesc desc = LoadFile(test::Asset(dir, "debug_robot_vrm/debug_robot.vrm"));
  const RigSource& s = desc.source;
  EXPECT_EQ(s.format, RigFormat::kVrm1);
  EXPECT_EQ(s.humanoid.size(), 53u);
  EXPECT_EQ(Humanoid(s, "leftEye"), "eye.L");
  EXPECT_EQ(Humanoid(s, "rightEye"), "eye.R");
  EXPECT_EQ(Humanoid(s, "head"), "head");
  EXPECT_EQ(Humanoid(s, "leftThumbMetacarpal"), "thumb_proximal.L");  // 1.0 names kept as is
  ExpectBindsResolve(desc);
  // All 18 presets, none binding a morph (the robot has none).
  ASSERT_EQ(s.expressions.size(), 18u);
  for (const RigExpression& e : s.expressions) {
    EXPECT_TRUE(e.preset) << e.name;
    EXPECT_TRUE(e.binds.empty()) << e.name;
    EXPECT_FALSE(e.is_binary) << e.name;
  }
  for (const char* name : {"happy", "sad", "relaxed", "surprised", "aa", "blinkLeft", "lookUp"})
    EXPECT_NE(Expression(s, name), nullptr) << name;
  EXPECT_EQ(s.look_at.type, LookAtType::kBone);
  ASSERT_TRUE(s.look_at.has_offset);
  // offsetFromHeadBone in the file: [0.029999999329447746, 0.03541666641831398, 0.0].
  EXPECT_FLOAT_EQ(s.look_at.offset_from_head.x, 0.03f);
  EXPECT_FLOAT_EQ(s.look_at.offset_from_head.y, 0.03541666641831398f);
  EXPECT_FLOAT_EQ(s.look_at.offset_from_head.z, 0.0f);
  for (const LookAtRangeMap* map : {&s.look_at.horizontal_inner, &s.look_at.horizontal_outer,
                                    &s.look_at.vertical_down, &s.look_at.vertical_up})
    ExpectMap(*map, 90.0f, 10.0f, "range map");
}

// The two samples' UPSTREAM_README.md: in "Overrides" happy is binary and blends the blink;
// in "Overridden" blink is binary and happy (not binary) blends it. Both bind only texture
// transforms, which Enliven does not read: the expressions are kept with no binds.
TEST(VrmImportAssets, IsBinaryOverridesSample) {
  ENLIVEN_ASSETS(dir);
  const RigDesc desc = LoadFile(test::Asset(
      dir, "VRMC_vrm_expressions_isBinary_Overrides/VRMC_vrm_expressions_isBinary_Overrides.vrm"));
  const RigSource& s = desc.source;
  EXPECT_EQ(s.format, RigFormat::kVrm1);
  ASSERT_EQ(s.expressions.size(), 2u);
  const RigExpression* happy = Expression(s, "happy");
  const RigExpression* blink = Expression(s, "blink");
  ASSERT_TRUE(happy && blink);
  EXPECT_TRUE(happy->is_binary);
  EXPECT_EQ(happy->override_blink, ExpressionOverride::kBlend);
  EXPECT_EQ(happy->override_look_at, ExpressionOverride::kNone);
  EXPECT_EQ(happy->override_mouth, ExpressionOverride::kNone);
  EXPECT_FALSE(blink->is_binary);
  EXPECT_EQ(blink->override_blink, ExpressionOverride::kNone);
  EXPECT_TRUE(happy->binds.empty() && blink->binds.empty());
  EXPECT_EQ(s.look_at.type, LookAtType::kExpression);
  EXPECT_EQ(s.humanoid.size(), 22u);
}

TEST(VrmImportAssets, IsBinaryOverriddenSample) {
  ENLIVEN_ASSETS(dir);
  const RigDesc desc = LoadFile(test::Asset(
      dir,
      "VRMC_vrm_expressions_isBinary_Overridden/VRMC_vrm_expressions_isBinary_Overridden.vrm"));
  const RigSource& s = desc.source;
  ASSERT_EQ(s.expressions.size(), 2u);
  const RigExpression* happy = Expression(s, "happy");
  const RigExpression* blink = Expression(s, "blink");
  ASSERT_TRUE(happy && blink);
  EXPECT_FALSE(happy->is_binary);
  EXPECT_EQ(happy->override_blink, ExpressionOverride::kBlend);
  EXPECT_TRUE(blink->is_binary);
  EXPECT_EQ(blink->override_blink, ExpressionOverride::kNone);
}

TEST(VrmImportAssets, PlainGltfHasNoVrmData) {
  ENLIVEN_ASSETS(dir);
  const RigDesc desc = LoadFile(test::Asset(dir, "RobotExpressive/RobotExpressive.glb"));
  EXPECT_EQ(desc.source.format, RigFormat::kGltf);
  EXPECT_TRUE(desc.source.humanoid.empty());
  EXPECT_TRUE(desc.source.expressions.empty());
  EXPECT_EQ(desc.source.look_at.type, LookAtType::kNone);
  EXPECT_TRUE(desc.source.notes.empty());
}

// ---------------------------------------------------------------------------------------
// Hand-written files: conversions, node -> mesh binds, and members of the wrong type.

TEST(VrmImport, Vrm1BindsGoThroughTheNodesMeshAndOverridesAreRead) {
  // Two nodes named "b": the second becomes "b_2", and the humanoid follows the node.
  const RigDesc desc = LoadText(R"({
    "asset": {"version": "2.0"}, "extensionsUsed": ["VRMC_vrm"],
    "accessors": [{"componentType": 5126, "count": 1, "type": "VEC3"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0},
                                "targets": [{"POSITION": 0}, {"POSITION": 0}]}],
                "extras": {"targetNames": ["smile", "frown"]}}],
    "nodes": [{"name": "root", "children": [1, 2]}, {"name": "b"}, {"name": "b", "mesh": 0}],
    "scenes": [{"nodes": [0]}],
    "extensions": {"VRMC_vrm": {
      "specVersion": "1.0",
      "humanoid": {"humanBones": {"hips": {"node": 0}, "head": {"node": 2},
                                  "neck": {"node": 99}, "spine": {"node": "1"}}},
      "expressions": {
        "preset": {"happy": {"morphTargetBinds": [{"node": 2, "index": 0, "weight": 0.8},
                                                  {"node": 2, "index": 5, "weight": 1},
                                                  {"node": 1, "index": 0, "weight": 1}],
                             "overrideBlink": "block", "overrideMouth": "blend",
                             "overrideLookAt": "sideways"}},
        "custom": {"pout": {"morphTargetBinds": [{"node": 2, "index": 1, "weight": 3}],
                            "isBinary": true},
                   "broken": 7}},
      "lookAt": {"type": "bone", "offsetFromHeadBone": [0, 0.05],
                 "rangeMapVerticalUp": {"inputMaxValue": 45, "outputScale": "ten"}}}}})");
  const RigSource& s = desc.source;
  EXPECT_EQ(s.format, RigFormat::kVrm1);
  ASSERT_EQ(s.humanoid.size(), 2u);
  EXPECT_EQ(Humanoid(s, "hips"), "root");
  EXPECT_EQ(Humanoid(s, "head"), "b_2");
  EXPECT_TRUE(HasNoteWith(s, "humanoid.humanBones.neck is node 99, which is not a bone"));
  EXPECT_TRUE(HasNoteWith(s, "humanoid.humanBones.spine.node is not a number"));

  ASSERT_EQ(s.expressions.size(), 2u);
  const RigExpression* happy = Expression(s, "happy");
  ASSERT_NE(happy, nullptr);
  EXPECT_TRUE(happy->preset);
  ASSERT_EQ(happy->binds.size(), 1u);
  EXPECT_EQ(happy->binds[0].morph, "smile");
  EXPECT_FLOAT_EQ(happy->binds[0].weight, 0.8f);
  EXPECT_EQ(happy->override_blink, ExpressionOverride::kBlock);
  EXPECT_EQ(happy->override_mouth, ExpressionOverride::kBlend);
  EXPECT_EQ(happy->override_look_at, ExpressionOverride::kNone);
  EXPECT_TRUE(HasNoteWith(s, "overrideLookAt 'sideways' is not none, block or blend"));
  EXPECT_TRUE(HasNoteWith(s, "morphTargetBinds[1] names target 5 of node 2"));
  EXPECT_TRUE(HasNoteWith(s, "morphTargetBinds[2] names target 0 of node 1"));
  const RigExpression* pout = Expression(s, "pout");
  ASSERT_NE(pout, nullptr);
  EXPECT_FALSE(pout->preset);
  EXPECT_TRUE(pout->is_binary);
  ASSERT_EQ(pout->binds.size(), 1u);
  EXPECT_EQ(pout->binds[0].morph, "frown");
  EXPECT_FLOAT_EQ(pout->binds[0].weight, 1.0f) << "weights are clamped to [0, 1]";
  EXPECT_TRUE(HasNoteWith(s, "expressions.custom.broken is not an object"));

  EXPECT_EQ(s.look_at.type, LookAtType::kBone);
  EXPECT_FALSE(s.look_at.has_offset);
  EXPECT_TRUE(HasNoteWith(s, "offsetFromHeadBone is not three finite numbers"));
  ExpectMap(s.look_at.vertical_up, 45.0f, 1.0f, "vertical up keeps the default scale");
}

TEST(VrmImport, Vrm0PresetsConvertAndUnknownPresetsAreCustom) {
  const RigDesc desc = LoadText(R"({
    "asset": {"version": "2.0"},
    "accessors": [{"componentType": 5126, "count": 1, "type": "VEC3"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0},
                                "targets": [{"POSITION": 0}, {"POSITION": 0}],
                                "extras": {"targetNames": ["A", "Wink"]}}]}],
    "nodes": [{"name": "Head", "mesh": 0}],
    "extensions": {"VRM": {
      "humanoid": {"humanBones": [{"bone": "head", "node": 0},
                                  {"bone": "leftThumbIntermediate", "node": 0},
                                  {"bone": "head", "node": 0}, 42]},
      "blendShapeMaster": {"blendShapeGroups": [
        {"name": "A", "presetName": "a", "binds": [{"mesh": 0, "index": 0, "weight": 60}]},
        {"name": "Wink!", "presetName": "unknown",
         "binds": [{"mesh": 0, "index": 1, "weight": 100}, {"mesh": 3, "index": 0}],
         "isBinary": true},
        {"name": "Happy", "presetName": "joy", "isBinary": "yes"},
        {"name": "Frown"}]},
      "firstPerson": {"firstPersonBone": 0, "firstPersonBoneOffset": {"x": 0, "y": 0.1, "z": -0.05},
                      "lookAtTypeName": "Bone",
                      "lookAtHorizontalOuter": {"xRange": 60, "yRange": 12}}}}})");
  const RigSource& s = desc.source;
  EXPECT_EQ(s.format, RigFormat::kVrm0);
  ASSERT_EQ(s.humanoid.size(), 2u);
  EXPECT_EQ(Humanoid(s, "head"), "Head");
  EXPECT_EQ(Humanoid(s, "leftThumbProximal"), "Head");
  EXPECT_TRUE(HasNoteWith(s, "humanBones[2] repeats the role 'head'"));
  EXPECT_TRUE(HasNoteWith(s, "humanBones[3] is not an object"));

  ASSERT_EQ(s.expressions.size(), 4u);
  const RigExpression* aa = Expression(s, "aa");
  ASSERT_NE(aa, nullptr);
  ASSERT_EQ(aa->binds.size(), 1u);
  EXPECT_EQ(aa->binds[0].morph, "A");
  EXPECT_FLOAT_EQ(aa->binds[0].weight, 0.6f);
  const RigExpression* wink = Expression(s, "Wink!");
  ASSERT_NE(wink, nullptr);
  EXPECT_FALSE(wink->preset);
  EXPECT_TRUE(wink->is_binary);
  ASSERT_EQ(wink->binds.size(), 1u);
  EXPECT_TRUE(HasNoteWith(s, "binds[1] names target 0 of mesh 3, which does not exist"));
  const RigExpression* happy = Expression(s, "happy");
  ASSERT_NE(happy, nullptr);
  EXPECT_FALSE(happy->is_binary);
  EXPECT_TRUE(HasNoteWith(s, "isBinary is not a boolean"));
  ASSERT_NE(Expression(s, "Frown"), nullptr);
  EXPECT_FALSE(Expression(s, "Frown")->preset);

  EXPECT_EQ(s.look_at.type, LookAtType::kBone);
  ASSERT_TRUE(s.look_at.has_offset);
  EXPECT_FLOAT_EQ(s.look_at.offset_from_head.z, -0.05f) << "kept as the file gives it";
  ExpectMap(s.look_at.horizontal_outer, 60.0f, 12.0f, "horizontal outer");
}

TEST(VrmImport, ExtensionOfTheWrongTypeIsNotedNotFatal) {
  const RigDesc desc = LoadText(R"({"asset": {"version": "2.0"}, "nodes": [{"name": "a"}],
      "extensions": {"VRMC_vrm": [1, 2, 3]}})");
  EXPECT_EQ(desc.source.format, RigFormat::kGltf);
  EXPECT_TRUE(HasNoteWith(desc.source, "VRMC_vrm: the extension is not an object"));
  const RigDesc deep = LoadText(R"({"asset": {"version": "2.0"}, "nodes": [{"name": "a"}],
      "extensions": {"VRM": {"humanoid": {"humanBones": {"bone": "hips"}},
                             "blendShapeMaster": [1], "firstPerson": "yes"}}})");
  EXPECT_EQ(deep.source.format, RigFormat::kVrm0);
  EXPECT_TRUE(deep.source.humanoid.empty());
  EXPECT_TRUE(HasNoteWith(deep.source, "humanoid.humanBones is not an array"));
  EXPECT_TRUE(HasNoteWith(deep.source, "blendShapeMaster is not an object"));
}

}  // namespace
}  // namespace enliven::animation
