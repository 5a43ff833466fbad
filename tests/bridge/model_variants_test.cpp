// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT

// The derived variants of the shared third-party models (tests/support/model_variants.h) are
// what they claim to be: a scaled armature keeps every joint where it was and the skinned and
// rigid geometry unchanged, facing -Z mirrors the model through the Y axis, and gltfpack keeps
// the bones a character needs. The real-rig tests build on these variants.

#include "support/model_variants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/assets.h"
#include "support/model_fk.h"

namespace enliven::test {
namespace {

struct ModelCase {
  const char* label;                        // for test names and output files
  const char* relative;                     // inside the assets folder
  std::vector<const char*> head_neck_arms;  // node names gltfpack must keep; empty: unnamed joints
};

std::ostream& operator<<(std::ostream& os, const ModelCase& m) { return os << m.label; }

const std::vector<ModelCase>& Models() {
  static const std::vector<ModelCase> models = {
      {"RobotExpressive",
       "RobotExpressive/RobotExpressive.glb",
       {"Head", "Neck", "UpperArm.L", "UpperArm.R", "LowerArm.L", "LowerArm.R"}},
      {"Godette",
       "Godette_vrm/Godette_vrm_v4.vrm",
       {"head_Armature", "neck_Armature", "upper_arm.l_Armature", "upper_arm.r_Armature",
        "lowerarm.l_Armature", "lowerarm.r_Armature"}},
      {"CesiumMan", "CesiumMan/CesiumMan.glb", {}},
      {"Fox",
       "Fox/Fox.glb",
       {"b_Head_05", "b_Neck_04", "b_LeftUpperArm_09", "b_RightUpperArm_06", "b_LeftForeArm_010",
        "b_RightForeArm_07"}},
      {"DebugRobot",
       "debug_robot_vrm/debug_robot.vrm",
       {"head", "neck", "upper_arm.L", "upper_arm.R", "lower_arm.L", "lower_arm.R"}},
      // .gltf inputs: embedded data URIs, and an external .bin.
      {"SimpleSkin", "SimpleSkin/SimpleSkin.gltf", {}},
      {"AnimatedMorphSphere", "AnimatedMorphSphere/AnimatedMorphSphere.gltf", {}},
  };
  return models;
}

// The largest extent of the rest skeleton: tolerances are relative to it, so that a model in
// centimetres and one in metres are held to the same standard.
float ModelSize(const std::vector<glm::mat4>& rest) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::mat4& m : rest) {
    lo = glm::min(lo, glm::vec3(m[3]));
    hi = glm::max(hi, glm::vec3(m[3]));
  }
  const glm::vec3 extent = hi - lo;
  return std::max({extent.x, extent.y, extent.z, 1e-6f});
}

std::string ParentName(const animation::Rig& rig, int32_t bone) {
  const int32_t parent = rig.bones()[static_cast<size_t>(bone)].parent;
  return parent < 0 ? std::string() : rig.bones()[static_cast<size_t>(parent)].name;
}

std::string Fmt(float s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(s));
  return text;
}

// The error lines of a validator report ("  error CODE at POINTER: ..."), as "CODE POINTER".
std::set<std::string> ErrorKeys(const std::string& output) {
  std::set<std::string> keys;
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("  error ", 0) != 0) continue;
    keys.insert(line.substr(0, line.find(':')));
  }
  return keys;
}

// The variant has no validator error that the original lacks.
void ExpectNoNewValidatorErrors(const std::string& original, const std::string& variant) {
  // The original's report is asked once per run (node starts in about a second).
  static std::map<std::string, ValidatorReport> originals;
  if (!originals.count(original)) originals[original] = RunGltfValidator(original);
  const ValidatorReport& before = originals[original];
  if (!before.ran) {
    std::printf("[ note ] glTF validator not configured: %s not validated\n", variant.c_str());
    return;
  }
  const ValidatorReport after = RunGltfValidator(variant);
  ASSERT_TRUE(after.ran) << after.output;
  const std::set<std::string> old_errors = ErrorKeys(before.output);
  for (const std::string& key : ErrorKeys(after.output))
    EXPECT_TRUE(old_errors.count(key)) << variant << ": new validator " << key;
  EXPECT_LE(after.num_errors, before.num_errors) << after.output.substr(0, 2000);
}

std::string CaseName(const ::testing::TestParamInfo<ModelCase>& param) { return param.param.label; }

// The first node of that name in scene order (RobotExpressive has a bone and a mesh "Head";
// parents come first, so the bone wins), or nullptr.
const NodeRest* FindNode(const std::vector<NodeRest>& nodes, const std::string& name) {
  for (const NodeRest& n : nodes)
    if (n.name == name) return &n;
  return nullptr;
}
const NodeRest* FindNode(const std::vector<NodeRest>& nodes, int index) {
  for (const NodeRest& n : nodes)
    if (n.index == index) return &n;
  return nullptr;
}

class ModelVariantTest : public ::testing::TestWithParam<ModelCase> {};

// --- invalid inputs --------------------------------------------------------------------------

TEST(ModelVariants, RefuseANonPositiveOrNonFiniteScale) {
  ENLIVEN_ASSETS(dir);
  const std::string original = Asset(dir, "Fox/Fox.glb").string();
  for (const float s : {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::infinity()}) {
    std::string error;
    EXPECT_EQ(MakeScaledVariant(original, s, "bad_scale.glb", &error), "") << s;
    EXPECT_NE(error.find("scale"), std::string::npos) << error;
  }
}

TEST(ModelVariants, RefuseAMissingFile) {
  std::string error;
  EXPECT_EQ(MakeScaledVariant("no_such_model.glb", 0.01f, "missing.glb", &error), "");
  EXPECT_NE(error.find("no_such_model.glb"), std::string::npos) << error;
  error.clear();
  EXPECT_EQ(MakeFacingBackVariant("no_such_model.glb", "missing.glb", &error), "");
  EXPECT_NE(error.find("no_such_model.glb"), std::string::npos) << error;
}

TEST(ModelVariants, RefuseAFileThatAlreadyHasTheRootsName) {
  ENLIVEN_ASSETS(dir);
  std::string error;
  const std::string once =
      MakeFacingBackVariant(Asset(dir, "Fox/Fox.glb").string(), "fox_back_once.glb", &error);
  ASSERT_FALSE(once.empty()) << error;
  EXPECT_EQ(MakeFacingBackVariant(once, "fox_back_twice.glb", &error), "");
  EXPECT_NE(error.find("FacingBack"), std::string::npos) << error;
}

TEST(ModelVariants, ReportAFailingGltfpack) {
  ENLIVEN_ASSETS(dir);
  if (GltfpackExecutable().empty()) GTEST_SKIP() << "gltfpack not found";
  std::string error;
  EXPECT_EQ(MakeGltfpackVariant(Asset(dir, "Fox/Fox.glb").string(), "-no-such-option",
                                "fox_bad_option.glb", &error),
            "");
  EXPECT_NE(error.find("gltfpack failed"), std::string::npos) << error;
}

// --- (a) armature scale ---------------------------------------------------------------------

class ScaledVariantTest : public ModelVariantTest {};

TEST_P(ScaledVariantTest, KeepsEveryBoneWhereItWas) {
  ENLIVEN_ASSETS(dir);
  const std::string original = Asset(dir, GetParam().relative).string();
  animation::Rig rig;
  std::string error;
  ASSERT_TRUE(LoadModelRig(original, &rig, &error)) << error;
  const std::vector<glm::mat4> rest = rig.RestModelMatrices();
  const float tolerance = 1e-4f * ModelSize(rest);

  for (const float s : {0.01f, 100.0f}) {
    SCOPED_TRACE("s = " + Fmt(s));
    const std::string path = MakeScaledVariant(
        original, s, std::string(GetParam().label) + "_s" + Fmt(s) + ".glb", &error);
    ASSERT_FALSE(path.empty()) << error;
    animation::Rig variant;
    ASSERT_TRUE(LoadModelRig(path, &variant, &error)) << error;
    const std::vector<glm::mat4> variant_rest = variant.RestModelMatrices();

    // The importer makes the new root a bone (it is an ancestor of the joints): one more bone,
    // the only root, and the parent of the original roots. Every other name and parent holds.
    ASSERT_EQ(variant.bones().size(), rig.bones().size() + 1);
    const int32_t armature = variant.FindBone("Armature");
    ASSERT_GE(armature, 0);
    EXPECT_EQ(variant.bones()[static_cast<size_t>(armature)].parent, -1);
    for (size_t b = 0; b < rig.bones().size(); ++b) {
      const std::string& name = rig.bones()[b].name;
      const int32_t v = variant.FindBone(name);
      ASSERT_GE(v, 0) << name;
      const std::string parent = ParentName(rig, static_cast<int32_t>(b));
      EXPECT_EQ(ParentName(variant, v), parent.empty() ? "Armature" : parent) << name;
      const glm::vec3 p = glm::vec3(rest[b][3]);
      const glm::vec3 q = glm::vec3(variant_rest[static_cast<size_t>(v)][3]);
      EXPECT_LE(glm::length(p - q), tolerance)
          << name << " moved from (" << p.x << ", " << p.y << ", " << p.z << ") to (" << q.x << ", "
          << q.y << ", " << q.z << ")";
    }
  }
}

TEST_P(ScaledVariantTest, KeepsSkinnedAndRigidGeometry) {
  ENLIVEN_ASSETS(dir);
  const std::string original = Asset(dir, GetParam().relative).string();
  std::string error;
  std::vector<NodeRest> nodes;
  ASSERT_TRUE(ReadSceneNodeRests(original, &nodes, &error)) << error;
  std::vector<glm::mat4> worlds;
  for (const NodeRest& n : nodes) worlds.push_back(n.world);
  const float size = ModelSize(worlds);
  std::vector<std::vector<glm::mat4>> skinning;
  ASSERT_TRUE(ReadSkinningMatrices(original, &skinning, &error)) << error;

  for (const float s : {0.01f, 100.0f}) {
    SCOPED_TRACE("s = " + Fmt(s));
    const std::string path = MakeScaledVariant(
        original, s, std::string(GetParam().label) + "_s" + Fmt(s) + ".glb", &error);
    ASSERT_FALSE(path.empty()) << error;

    // Skinning matrices (joint world * IBM): the skinned mesh is where it was, at its size.
    std::vector<std::vector<glm::mat4>> variant_skinning;
    ASSERT_TRUE(ReadSkinningMatrices(path, &variant_skinning, &error)) << error;
    ASSERT_EQ(variant_skinning.size(), skinning.size());
    for (size_t k = 0; k < skinning.size(); ++k) {
      ASSERT_EQ(variant_skinning[k].size(), skinning[k].size());
      for (size_t j = 0; j < skinning[k].size(); ++j)
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(variant_skinning[k][j][c][r], skinning[k][j][c][r],
                        (c == 3 ? size : 1.0f) * 1e-4f)
                << "skin " << k << " joint " << j << " [" << c << "][" << r << "]";
    }

    // Rigid meshes (mesh nodes without a skin) keep their whole world matrix; every node of
    // the original keeps its world position (the new root is appended, so indices hold).
    std::vector<NodeRest> variant_nodes;
    ASSERT_TRUE(ReadSceneNodeRests(path, &variant_nodes, &error)) << error;
    ASSERT_EQ(variant_nodes.size(), nodes.size() + 1);
    std::vector<glm::mat4> by_index(variant_nodes.size() + 1);
    for (const NodeRest& n : variant_nodes) by_index[static_cast<size_t>(n.index)] = n.world;
    int rigid_meshes = 0;
    for (const NodeRest& n : nodes) {
      const glm::mat4& w = by_index[static_cast<size_t>(n.index)];
      EXPECT_LE(glm::length(glm::vec3(w[3]) - glm::vec3(n.world[3])), 1e-4f * size)
          << "node " << n.index << " " << n.name;
      if (!n.rigid_mesh) continue;
      ++rigid_meshes;
      for (int c = 0; c < 3; ++c)
        EXPECT_LE(glm::length(glm::vec3(w[c]) - glm::vec3(n.world[c])),
                  1e-4f * glm::length(glm::vec3(n.world[c])))
            << "rigid mesh node " << n.index << " " << n.name << " axis " << c;
    }
    if (std::string(GetParam().label) == "RobotExpressive" ||
        std::string(GetParam().label) == "DebugRobot") {
      EXPECT_GT(rigid_meshes, 0) << "the rigid-mesh check checked nothing";
    }
  }
}

// Clips keep moving the same: at every key of every translation channel the animated node is
// where the original's is (its parent at rest), and every scale key of a rigid mesh node
// gives it the original's size.
TEST_P(ScaledVariantTest, KeepsEveryAnimationKey) {
  ENLIVEN_ASSETS(dir);
  const std::string original = Asset(dir, GetParam().relative).string();
  std::string error;
  std::vector<NodeRest> nodes;
  ASSERT_TRUE(ReadSceneNodeRests(original, &nodes, &error)) << error;
  std::vector<glm::mat4> worlds;
  for (const NodeRest& n : nodes) worlds.push_back(n.world);
  const float size = ModelSize(worlds);
  std::vector<ChannelSamples> channels;
  ASSERT_TRUE(ReadAnimationChannels(original, &channels, &error)) << error;

  for (const float s : {0.01f, 100.0f}) {
    SCOPED_TRACE("s = " + Fmt(s));
    const std::string path = MakeScaledVariant(
        original, s, std::string(GetParam().label) + "_s" + Fmt(s) + ".glb", &error);
    ASSERT_FALSE(path.empty()) << error;
    std::vector<NodeRest> variant_nodes;
    ASSERT_TRUE(ReadSceneNodeRests(path, &variant_nodes, &error)) << error;
    std::vector<ChannelSamples> variant_channels;
    ASSERT_TRUE(ReadAnimationChannels(path, &variant_channels, &error)) << error;
    ASSERT_EQ(variant_channels.size(), channels.size());
    size_t checked = 0;
    for (size_t c = 0; c < channels.size(); ++c) {
      const ChannelSamples& a = channels[c];
      const ChannelSamples& b = variant_channels[c];
      ASSERT_EQ(b.values.size(), a.values.size());
      const NodeRest* node = FindNode(nodes, a.node);
      const NodeRest* variant_node = FindNode(variant_nodes, a.node);
      if (!node || !variant_node) continue;  // not in the scene
      const NodeRest* parent = FindNode(nodes, node->parent);
      const NodeRest* variant_parent = FindNode(variant_nodes, variant_node->parent);
      const glm::mat4 pw = parent ? parent->world : glm::mat4(1.0f);
      const glm::mat4 vpw = variant_parent ? variant_parent->world : glm::mat4(1.0f);
      for (size_t k = 0; k + 3 <= a.values.size(); k += 3) {
        const glm::vec3 va(a.values[k], a.values[k + 1], a.values[k + 2]);
        const glm::vec3 vb(b.values[k], b.values[k + 1], b.values[k + 2]);
        if (a.path == "translation") {
          EXPECT_LE(glm::length(glm::vec3(vpw * glm::vec4(vb, 1.0f)) -
                                glm::vec3(pw * glm::vec4(va, 1.0f))),
                    1e-4f * size)
              << "animation " << a.animation << " node " << a.node << " key " << k / 3;
          ++checked;
        } else if (a.path == "scale" && node->rigid_mesh) {
          for (int axis = 0; axis < 3; ++axis)
            EXPECT_NEAR(glm::length(glm::vec3(vpw[axis])) * vb[axis],
                        glm::length(glm::vec3(pw[axis])) * va[axis],
                        1e-4f * glm::length(glm::vec3(pw[axis])) * std::abs(va[axis]) + 1e-7f)
                << "animation " << a.animation << " node " << a.node << " key " << k / 3;
          ++checked;
        }
      }
    }
    std::printf("[ note ] %s s=%s: %zu translation/scale keys checked\n", GetParam().label,
                Fmt(s).c_str(), checked);
  }
}

TEST_P(ScaledVariantTest, AddsNoValidatorError) {
  ENLIVEN_ASSETS(dir);
  const std::string original = Asset(dir, GetParam().relative).string();
  std::string error;
  for (const float s : {0.01f, 100.0f}) {
    SCOPED_TRACE("s = " + Fmt(s));
    const std::string path = MakeScaledVariant(
        original, s, std::string(GetParam().label) + "_s" + Fmt(s) + ".glb", &error);
    ASSERT_FALSE(path.empty()) << error;
    ExpectNoNewValidatorErrors(original, path);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ScaledVariantTest, ::testing::ValuesIn(Models()), CaseName);

// --- (b) facing -Z ---------------------------------------------------------------------------

class FacingBackVariantTest : public ModelVariantTest {};

TEST_P(FacingBackVariantTest, MirrorsEveryBoneThroughTheYAxis) {
  ENLIVEN_ASSETS(dir);
  const std::string original = Asset(dir, GetParam().relative).string();
  animation::Rig rig;
  std::string error;
  ASSERT_TRUE(LoadModelRig(original, &rig, &error)) << error;
  const std::vector<glm::mat4> rest = rig.RestModelMatrices();
  const float tolerance = 1e-4f * ModelSize(rest);

  const std::string path =
      MakeFacingBackVariant(original, std::string(GetParam().label) + "_back.glb", &error);
  ASSERT_FALSE(path.empty()) << error;
  animation::Rig variant;
  ASSERT_TRUE(LoadModelRig(path, &variant, &error)) << error;
  const std::vector<glm::mat4> variant_rest = variant.RestModelMatrices();
  ASSERT_EQ(variant.bones().size(), rig.bones().size() + 1);
  ASSERT_GE(variant.FindBone("FacingBack"), 0);
  for (size_t b = 0; b < rig.bones().size(); ++b) {
    const std::string& name = rig.bones()[b].name;
    const int32_t v = variant.FindBone(name);
    ASSERT_GE(v, 0) << name;
    const glm::vec3 p = glm::vec3(rest[b][3]);
    const glm::vec3 q = glm::vec3(variant_rest[static_cast<size_t>(v)][3]);
    EXPECT_LE(glm::length(glm::vec3(-p.x, p.y, -p.z) - q), tolerance) << name;
  }
  ExpectNoNewValidatorErrors(original, path);
}

INSTANTIATE_TEST_SUITE_P(Models, FacingBackVariantTest, ::testing::ValuesIn(Models()), CaseName);

// --- (c) gltfpack -cc ------------------------------------------------------------------------

class GltfpackVariantTest : public ModelVariantTest {};

TEST_P(GltfpackVariantTest, KeepsHeadNeckAndArmBones) {
  ENLIVEN_ASSETS(dir);
  if (GltfpackExecutable().empty())
    GTEST_SKIP() << "gltfpack not found: install it (CMake finds it) or set ENLIVEN_GLTFPACK";
  const std::string original = Asset(dir, GetParam().relative).string();
  std::string error;
  std::vector<NodeRest> nodes;
  ASSERT_TRUE(ReadSceneNodeRests(original, &nodes, &error)) << error;
  std::vector<glm::mat4> worlds;
  for (const NodeRest& n : nodes) worlds.push_back(n.world);
  const float tolerance = 1e-3f * ModelSize(worlds);  // gltfpack rounds what it quantizes

  for (const std::string options : {"-cc", "-cc -kn"}) {
    SCOPED_TRACE("gltfpack " + options);
    const std::string suffix = options == "-cc" ? "_cc.glb" : "_cc_kn.glb";
    const std::string path =
        MakeGltfpackVariant(original, options, std::string(GetParam().label) + suffix, &error);
    ASSERT_FALSE(path.empty()) << error;
    std::vector<NodeRest> packed;
    ASSERT_TRUE(ReadSceneNodeRests(path, &packed, &error)) << error;

    // What survives, for the record (the compressed file is the input a user would have).
    std::string dropped;
    for (const NodeRest& n : nodes)
      if (!n.name.empty() && !FindNode(packed, n.name)) dropped += " " + n.name;
    std::printf("[ note ] %s gltfpack %s: %zu -> %zu scene nodes; dropped:%s\n", GetParam().label,
                options.c_str(), nodes.size(), packed.size(),
                dropped.empty() ? " none" : dropped.c_str());

    for (const char* name : GetParam().head_neck_arms) {
      const NodeRest* before = FindNode(nodes, name);
      const NodeRest* after = FindNode(packed, name);
      ASSERT_NE(before, nullptr) << name;
      ASSERT_NE(after, nullptr) << name << " was dropped";
      EXPECT_LE(glm::length(glm::vec3(after->world[3]) - glm::vec3(before->world[3])), tolerance)
          << name;
    }
    // Every skin keeps its joints, in order, where they were (CesiumMan's are unnamed). The
    // inverse bind matrices are meshopt-compressed, so only the joints' positions are compared.
    std::vector<std::vector<int>> joints, packed_joints;
    ASSERT_TRUE(ReadSkinJoints(original, &joints, &error)) << error;
    ASSERT_TRUE(ReadSkinJoints(path, &packed_joints, &error)) << error;
    ASSERT_EQ(packed_joints.size(), joints.size());
    for (size_t k = 0; k < joints.size(); ++k) {
      ASSERT_EQ(packed_joints[k].size(), joints[k].size()) << "skin " << k;
      for (size_t j = 0; j < joints[k].size(); ++j) {
        const NodeRest* before = FindNode(nodes, joints[k][j]);
        const NodeRest* after = FindNode(packed, packed_joints[k][j]);
        ASSERT_TRUE(before && after) << "skin " << k << " joint " << j << " is not in the scene";
        EXPECT_LE(glm::length(glm::vec3(after->world[3]) - glm::vec3(before->world[3])), tolerance)
            << "skin " << k << " joint " << j << " " << before->name;
      }
    }

    // The importer does not decode EXT_meshopt_compression: it must refuse the file clearly
    // rather than read empty buffers. (When it learns to, this turns into a bind check.)
    animation::RigDesc desc;
    animation::GltfErrorKind kind = animation::GltfErrorKind::kNone;
    if (animation::LoadRigDescFromGltfFile(path, &desc, &error, &kind)) {
      animation::Rig rig;
      ASSERT_TRUE(animation::Rig::Build(std::move(desc), &rig, &error)) << error;
      for (const char* name : GetParam().head_neck_arms) EXPECT_GE(rig.FindBone(name), 0) << name;
    } else {
      std::printf("[ note ] %s gltfpack %s: the importer refuses it: %s\n", GetParam().label,
                  options.c_str(), error.c_str());
      EXPECT_EQ(kind, animation::GltfErrorKind::kUnsupported) << error;
      EXPECT_NE(error.find("EXT_meshopt_compression"), std::string::npos) << error;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, GltfpackVariantTest, ::testing::ValuesIn(Models()), CaseName);

// --- model_fk.h through the C API ------------------------------------------------------------

// Before any update the character's local poses are the rest pose, so forward kinematics on
// the model's own skeleton must give Rig::RestModelMatrices, and the head must face the given
// rest forward exactly.
TEST(ModelFk, RestPoseIsTheRigsRest) {
  ENLIVEN_ASSETS(dir);
  const std::string path = Asset(dir, "RobotExpressive/RobotExpressive.glb").string();
  enl_context_desc context_desc{};
  enl_context* context = nullptr;
  ASSERT_EQ(enl_context_create(&context_desc, &context), ENL_OK) << enl_last_error();
  enl_rig rig_handle{};
  ASSERT_EQ(enl_rig_create_from_file(context, path.c_str(), &rig_handle), ENL_OK)
      << enl_last_error();
  enl_character_desc desc{};
  desc.rig = rig_handle;
  desc.seed = 7;
  enl_character character{};
  ASSERT_EQ(enl_character_create(context, &desc, &character), ENL_OK) << enl_last_error();

  animation::Rig rig;
  std::string error;
  ASSERT_TRUE(LoadModelRig(path, &rig, &error)) << error;
  const ModelFk fk(rig, context, character);
  ASSERT_FALSE(fk.driven().empty());
  const std::vector<glm::mat4> rest = rig.RestModelMatrices();
  const float tolerance = 1e-4f * ModelSize(rest);
  const std::vector<glm::mat4> solved = fk.Solve();
  ASSERT_EQ(solved.size(), rest.size());
  for (size_t b = 0; b < rest.size(); ++b)
    EXPECT_LE(glm::length(BonePosition(solved, static_cast<int32_t>(b)) - glm::vec3(rest[b][3])),
              tolerance)
        << rig.bones()[b].name;
  const int32_t head = fk.Bone("Head");
  ASSERT_GE(head, 0);
  const glm::vec3 forward = BoneForward(solved, fk.rig(), head, glm::vec3(0, 0, 1));
  EXPECT_NEAR(YawAboutDeg(forward, glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)), 0.0, 1e-3);
  EXPECT_NEAR(YawAboutDeg(glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)), 90.0, 1e-9);
  enl_context_destroy(context);
}

// The scaled variants bind and behave as the original: same seed, same calls, the head ends
// up at the same model-space place facing the same way.
TEST(ModelFk, ScaledVariantsBehaveAsTheOriginal) {
  ENLIVEN_ASSETS(dir);
  const std::string original = Asset(dir, "RobotExpressive/RobotExpressive.glb").string();
  std::string error;
  std::vector<std::string> paths = {original};
  for (const float s : {0.01f, 100.0f}) {
    paths.push_back(MakeScaledVariant(original, s, "RobotExpressive_s" + Fmt(s) + ".glb", &error));
    ASSERT_FALSE(paths.back().empty()) << error;
  }
  std::vector<glm::vec3> head_positions, head_forwards;
  float size = 0.0f;
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    enl_context_desc context_desc{};
    enl_context* context = nullptr;
    ASSERT_EQ(enl_context_create(&context_desc, &context), ENL_OK) << enl_last_error();
    enl_rig rig_handle{};
    ASSERT_EQ(enl_rig_create_from_file(context, path.c_str(), &rig_handle), ENL_OK)
        << enl_last_error();
    enl_character_desc desc{};
    desc.rig = rig_handle;
    desc.seed = 11;
    enl_character character{};
    ASSERT_EQ(enl_character_create(context, &desc, &character), ENL_OK) << enl_last_error();
    const float target[3] = {1.0f, 1.5f, 2.0f};  // model units, to the character's left
    ASSERT_EQ(enl_character_set_attention_target(context, character, target), ENL_OK);
    for (int frame = 0; frame < 180; ++frame)
      ASSERT_EQ(enl_context_update(context, 1.0f / 60.0f), ENL_OK) << enl_last_error();
    animation::Rig rig;
    ASSERT_TRUE(LoadModelRig(path, &rig, &error)) << error;
    if (size == 0.0f) size = ModelSize(rig.RestModelMatrices());
    const ModelFk fk(std::move(rig), context, character);
    const std::vector<glm::mat4> solved = fk.Solve();
    const int32_t head = fk.Bone("Head");
    ASSERT_GE(head, 0);
    head_positions.push_back(BonePosition(solved, head));
    head_forwards.push_back(BoneForward(solved, fk.rig(), head, glm::vec3(0, 0, 1)));
    enl_context_destroy(context);
  }
  for (size_t i = 1; i < paths.size(); ++i) {
    SCOPED_TRACE(paths[i]);
    EXPECT_LE(glm::length(head_positions[i] - head_positions[0]), 1e-3f * size);
    EXPECT_NEAR(YawAboutDeg(head_forwards[i], glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)),
                YawAboutDeg(head_forwards[0], glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)), 0.5);
  }
}

// The facing -Z variant behaves as the original turned 180 degrees: with the attention
// target turned too, the head ends up at the turned place and turns as far to its left. Its
// facing is found from the skeleton (nobody tells it).
void ExpectFacingBackBehavesTurned(const std::string& original, const std::string& label,
                                   const char* head_name) {
  std::string error;
  const std::string back = MakeFacingBackVariant(original, label + "_back.glb", &error);
  ASSERT_FALSE(back.empty()) << error;
  struct Run {
    std::string path;
    glm::vec3 forward;  // the model's rest facing in model space
    glm::vec3 target;
  };
  const Run runs[] = {{original, {0, 0, 1}, {1.0f, 1.5f, 2.0f}},
                      {back, {0, 0, -1}, {-1.0f, 1.5f, -2.0f}}};
  glm::vec3 head_position[2], head_forward[2];
  float size = 0.0f;
  for (int r = 0; r < 2; ++r) {
    SCOPED_TRACE(runs[r].path);
    enl_context_desc context_desc{};
    enl_context* context = nullptr;
    ASSERT_EQ(enl_context_create(&context_desc, &context), ENL_OK) << enl_last_error();
    enl_rig rig_handle{};
    ASSERT_EQ(enl_rig_create_from_file(context, runs[r].path.c_str(), &rig_handle), ENL_OK)
        << enl_last_error();
    enl_character_desc desc{};
    desc.rig = rig_handle;
    desc.seed = 11;
    enl_character character{};
    ASSERT_EQ(enl_character_create(context, &desc, &character), ENL_OK) << enl_last_error();
    const float target[3] = {runs[r].target.x, runs[r].target.y, runs[r].target.z};
    ASSERT_EQ(enl_character_set_attention_target(context, character, target), ENL_OK);
    for (int frame = 0; frame < 180; ++frame)
      ASSERT_EQ(enl_context_update(context, 1.0f / 60.0f), ENL_OK) << enl_last_error();
    animation::Rig rig;
    ASSERT_TRUE(LoadModelRig(runs[r].path, &rig, &error)) << error;
    if (size == 0.0f) size = ModelSize(rig.RestModelMatrices());
    const ModelFk fk(std::move(rig), context, character);
    const std::vector<glm::mat4> solved = fk.Solve();
    const int32_t head = fk.Bone(head_name);
    ASSERT_GE(head, 0);
    head_position[r] = BonePosition(solved, head);
    head_forward[r] = BoneForward(solved, fk.rig(), head, runs[r].forward);
    enl_context_destroy(context);
  }
  const glm::vec3 mirrored(-head_position[0].x, head_position[0].y, -head_position[0].z);
  EXPECT_LE(glm::length(head_position[1] - mirrored), 1e-3f * size);
  const double yaw = YawAboutDeg(head_forward[0], glm::vec3(0, 1, 0), runs[0].forward);
  EXPECT_GT(yaw, 1.0) << "the head did not turn toward the target at its left";
  EXPECT_NEAR(YawAboutDeg(head_forward[1], glm::vec3(0, 1, 0), runs[1].forward), yaw, 0.5);
}

// debug_robot has eye bones: the gaze starts from them, wherever the model faces. (This
// failed, 15.5 deg instead of 18.1, while the facing came from a tilted hips-to-head up.)
TEST(ModelFk, FacingBackVariantBehavesTurnedWithEyeBones) {
  ENLIVEN_ASSETS(dir);
  ExpectFacingBackBehavesTurned(Asset(dir, "debug_robot_vrm/debug_robot.vrm").string(),
                                "DebugRobot", "head");
}

// Without eye bones the eyes' point is placed in front of the head along the rig's facing.
// (This failed, 14.8 deg instead of 21.9, while that offset assumed +Z: on a model facing
// -Z, every VRM 0.x, the gaze started from behind the head.)
TEST(ModelFk, FacingBackVariantBehavesTurnedWithoutEyeBones) {
  ENLIVEN_ASSETS(dir);
  ExpectFacingBackBehavesTurned(Asset(dir, "RobotExpressive/RobotExpressive.glb").string(),
                                "RobotExpressive", "Head");
}

}  // namespace
}  // namespace enliven::test
