// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Fills the fuzz targets' corpora in the build folder: the hand-written seeds of
// tests/fuzz/seeds/<target>/, the built-in profile JSON, the built-in character as a .glb,
// and the third-party models of ENLIVEN_ASSETS_DIR (never copied into the repository).
// A file already in a corpus is left as it is, so a corpus grown by earlier runs is kept.
//   make_seeds OUT_DIR SEEDS_DIR [ASSETS_DIR]

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "enliven/animation/default_character.h"
#include "enliven/animation/gltf_io.h"
#include "enliven/enliven.h"

namespace fs = std::filesystem;

namespace {

constexpr const char* kTargets[] = {"fuzz_gltf", "fuzz_profile", "fuzz_mapping",
                                    "fuzz_expressions", "fuzz_api"};

bool Write(const fs::path& path, const void* data, size_t size) {
  if (fs::exists(path)) return true;
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  return static_cast<bool>(out);
}

void CopyInto(const fs::path& from, const fs::path& dir) {
  std::error_code ec;
  fs::copy_file(from, dir / from.filename(), fs::copy_options::skip_existing, ec);
  if (ec) std::fprintf(stderr, "make_seeds: %s: %s\n", from.c_str(), ec.message().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: make_seeds OUT_DIR SEEDS_DIR [ASSETS_DIR]\n");
    return 2;
  }
  const fs::path out = argv[1], seeds = argv[2];
  for (const char* t : kTargets) {
    fs::create_directories(out / t);
    if (fs::is_directory(seeds / t))
      for (const auto& e : fs::directory_iterator(seeds / t))
        if (e.is_regular_file()) CopyInto(e.path(), out / t);
  }
  const std::string profile = enl_builtin_profile_json();
  bool ok = Write(out / "fuzz_profile" / "builtin_profile.json", profile.data(), profile.size());

  enliven::animation::Rig rig;
  std::string error;
  std::vector<uint8_t> glb;
  if (!enliven::animation::Rig::Build(enliven::animation::MakeDefaultCharacterDesc(), &rig,
                                      &error) ||
      !enliven::animation::WriteGlbMemory(rig, nullptr, &glb, &error)) {
    std::fprintf(stderr, "make_seeds: built-in character: %s\n", error.c_str());
    return 1;
  }
  ok = Write(out / "fuzz_gltf" / "builtin_character.glb", glb.data(), glb.size()) && ok;

  if (argc > 3 && argv[3][0] != '\0') {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(argv[3], ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const fs::path& p = it->path();
      const std::string ext = p.extension().string();
      if (it->is_regular_file() && (ext == ".glb" || ext == ".gltf" || ext == ".vrm"))
        CopyInto(p, out / "fuzz_gltf");
    }
    if (ec) std::fprintf(stderr, "make_seeds: %s: %s\n", argv[3], ec.message().c_str());
  }
  return ok ? 0 : 1;
}
