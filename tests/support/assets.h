// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Third-party models (shared/assets, see its README.md) and test tools found at configure
// time. A test that needs a model skips only when no assets folder was given at all; once a
// folder is given, a missing file is a failure (so a renamed asset cannot turn a test into a
// silent pass).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#ifndef ENLIVEN_ASSETS_DIR_DEFAULT
#define ENLIVEN_ASSETS_DIR_DEFAULT ""
#endif

namespace enliven::test {

/// The environment variable ENLIVEN_ASSETS_DIR wins over the CMake option; "" when neither.
inline std::string AssetsDirSetting() {
  const char* environment = std::getenv("ENLIVEN_ASSETS_DIR");
  if (environment && *environment) return environment;
  return ENLIVEN_ASSETS_DIR_DEFAULT;
}

/// The environment's value of `name`, else `fallback` (a configure-time default).
inline const char* EnvOrDefault(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

}  // namespace enliven::test

/// Declares `dir` (std::filesystem::path), the assets folder. Skips the test when no folder
/// is configured; fails it when the configured folder does not exist.
#define ENLIVEN_ASSETS(dir)                                                                  \
  const std::string dir##_setting_ = ::enliven::test::AssetsDirSetting();                    \
  if (dir##_setting_.empty())                                                                \
    GTEST_SKIP() << "third-party models not configured: set ENLIVEN_ASSETS_DIR (environment) " \
                    "or the CMake cache variable ENLIVEN_ASSETS_DIR to the shared/assets folder"; \
  const std::filesystem::path dir(dir##_setting_);                                           \
  ASSERT_TRUE(std::filesystem::is_directory(dir))                                            \
      << "ENLIVEN_ASSETS_DIR is set to '" << dir##_setting_ << "', which is not a folder"

namespace enliven::test {
/// `dir / relative`, failing the test (non-fatally) when the file is not there.
inline std::filesystem::path Asset(const std::filesystem::path& dir, const std::string& relative) {
  const std::filesystem::path path = dir / relative;
  if (!std::filesystem::is_regular_file(path))
    ADD_FAILURE() << "the assets folder " << dir << " has no " << relative;
  return path;
}
}  // namespace enliven::test
