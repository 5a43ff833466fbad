// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The built-in character as a runtime rig, for the runtime's tests.

#include <gtest/gtest.h>

#include <memory>

#include "enliven/animation/default_character.h"
#include "enliven/runtime/runtime.h"

namespace enliven::test {

inline std::shared_ptr<const runtime::RigEntry> BuiltInRig(const runtime::Hooks* hooks) {
  runtime::RigEntryError error;
  auto rig = runtime::BuildRigEntry(animation::MakeDefaultCharacterDesc(), nullptr, hooks, &error,
                                    nullptr);
  EXPECT_TRUE(rig) << error.message;
  return rig;
}

}  // namespace enliven::test
