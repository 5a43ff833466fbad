// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Files of the scenario tests: an output path of the running test's own, a whole file read.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace enliven::scenario::test {

/// <build>/tests/output/scenario/TESTNAME + suffix: one file per test, since ctest runs
/// this binary's tests in parallel processes.
inline std::string OutputPath(const std::string& suffix) {
  const std::filesystem::path dir = std::filesystem::path(ENLIVEN_TEST_OUTPUT_DIR) / "scenario";
  std::filesystem::create_directories(dir);
  std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  name.append(suffix);
  return (dir / name).string();
}

/// The whole file ("" when it cannot be read).
inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace enliven::scenario::test
