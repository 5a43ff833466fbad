// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// pose_math.h's shortcuts against glm's general forms.
#include "enliven/runtime/pose_math.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace enliven::test {
namespace {

// A world matrix without scale is inverted by its transpose; one with scale (a character
// scaled 2x, an armature scaled per axis) by glm's inverse: both give the point back.
TEST(PoseMath, InverseTransformPointUndoesTheTransform) {
  const glm::vec3 p(0.3f, 1.7f, -2.5f);
  const glm::mat4 rigid = glm::translate(glm::mat4(1.0f), glm::vec3(4.0f, 0.5f, -7.0f)) *
                          glm::mat4_cast(glm::angleAxis(0.8f, glm::normalize(glm::vec3(1, 3, -2))));
  for (const glm::mat4& m : {rigid, rigid * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)),
                             rigid * glm::scale(glm::mat4(1.0f), glm::vec3(0.1f, 0.2f, 0.1f))}) {
    const glm::vec3 world = glm::vec3(m * glm::vec4(p, 1.0f));
    const glm::vec3 back = runtime::InverseTransformPoint(m, world);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], p[k], 2e-5f);
  }
}

}  // namespace
}  // namespace enliven::test
