// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/rig.h"

#include <gtest/gtest.h>

namespace enliven::animation {
namespace {

RigDesc TwoBones() {
  RigDesc d;
  d.name = "two";
  d.bones.push_back({"child", 1, {}});
  d.bones.push_back({"root", -1, {}});
  d.morph_names = {"a", "b"};
  return d;
}

TEST(Rig, SortsParentsFirst) {
  Rig rig;
  std::string error;
  ASSERT_TRUE(Rig::Build(TwoBones(), &rig, &error)) << error;
  ASSERT_EQ(rig.bones().size(), 2u);
  EXPECT_EQ(rig.bones()[0].name, "root");
  EXPECT_EQ(rig.bones()[1].parent, 0);
  EXPECT_EQ(rig.FindBone("child"), 1);
  EXPECT_EQ(rig.FindMorph("b"), 1);
  EXPECT_EQ(rig.FindMorph("c"), -1);
}

TEST(Rig, RefusesDuplicateBoneNames) {
  RigDesc d = TwoBones();
  d.bones[0].name = "root";
  Rig rig;
  std::string error;
  EXPECT_FALSE(Rig::Build(d, &rig, &error));
  EXPECT_NE(error.find("duplicate"), std::string::npos);
}

TEST(Rig, RefusesCycles) {
  RigDesc d = TwoBones();
  d.bones[1].parent = 0;
  Rig rig;
  std::string error;
  EXPECT_FALSE(Rig::Build(d, &rig, &error));
  EXPECT_NE(error.find("cycle"), std::string::npos);
}

TEST(Rig, RefusesBadParentAndTransform) {
  Rig rig;
  std::string error;
  RigDesc d = TwoBones();
  d.bones[0].parent = 7;
  EXPECT_FALSE(Rig::Build(d, &rig, &error));
  d = TwoBones();
  d.bones[0].rest.rotation = glm::quat(2.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_FALSE(Rig::Build(d, &rig, &error));
  d = TwoBones();
  d.morph_names = {"a", "a"};
  EXPECT_FALSE(Rig::Build(d, &rig, &error));
}

}  // namespace
}  // namespace enliven::animation
