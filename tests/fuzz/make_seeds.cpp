// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Fills the fuzz targets' corpora in the build folder: the hand-written seeds of
// tests/fuzz/seeds/<target>/, the built-in profile JSON, the built-in character as a .glb,
// and the third-party models of ENLIVEN_ASSETS_DIR (never copied into the repository).
// A file already in a corpus is left as it is, so a corpus grown by earlier runs is kept.
// Models are seeded slim: their JSON with every buffer replaced by 4 bytes, as a .gltf and
// as a .glb. The importer needs only nodes, skins, names and the VRM extensions, so they
// still load and bind, and at kilobytes rather than megabytes libFuzzer runs them hundreds
// of times faster.
//   make_seeds OUT_DIR SEEDS_DIR [ASSETS_DIR]

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <algorithm>
#include <string>
#include <system_error>
#include <vector>

#include "enliven/animation/default_character.h"
#include "enliven/animation/gltf_io.h"
#include "enliven/enliven.h"
#include "nlohmann/json.hpp"

namespace fs = std::filesystem;

namespace {

constexpr const char* kTargets[] = {"fuzz_gltf", "fuzz_profile", "fuzz_mapping",
                                    "fuzz_expressions", "fuzz_api", "fuzz_scenario", "fuzz_viewer_control",
                                    "fuzz_look_at"};

bool Write(const fs::path& path, const void* data, size_t size) {
  if (fs::exists(path)) return true;
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  return static_cast<bool>(out);
}

std::vector<uint8_t> ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

uint32_t Le32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
void PutLe32(std::vector<uint8_t>* out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out->push_back(static_cast<uint8_t>(v >> (8 * k)));
}

// Writes <stem>.slim.gltf and <stem>.slim.glb from a .glb/.vrm or a .gltf (glTF 2.0
// spec 4.4: 12-byte header, then chunks of length, type, data padded to 4 bytes).
bool WriteSlim(const std::vector<uint8_t>& bytes, const fs::path& dir, const std::string& stem) {
  std::string text;
  if (bytes.size() >= 20 && std::equal(bytes.begin(), bytes.begin() + 4, "glTF")) {
    const uint32_t length = Le32(&bytes[12]);
    if (length > bytes.size() - 20) return false;
    text.assign(bytes.begin() + 20, bytes.begin() + 20 + length);
  } else {
    text.assign(bytes.begin(), bytes.end());
  }
  nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_object()) return false;
  if (doc.contains("buffers") && doc["buffers"].is_array())
    for (auto& b : doc["buffers"]) b = {{"byteLength", 4}, {"uri", "data:application/octet-stream;base64,AAAAAA=="}};
  const std::string gltf = doc.dump();
  bool ok = Write(dir / (stem + ".slim.gltf"), gltf.data(), gltf.size());
  // The .glb: buffer 0 is the BIN chunk (no uri), the others stay data URIs.
  if (doc.contains("buffers") && doc["buffers"].is_array() && !doc["buffers"].empty())
    doc["buffers"][0] = {{"byteLength", 4}};
  std::string json = doc.dump();
  while (json.size() % 4) json.push_back(' ');
  std::vector<uint8_t> glb;
  const uint8_t magic[] = {'g', 'l', 'T', 'F'};
  glb.insert(glb.end(), magic, magic + 4);
  PutLe32(&glb, 2);
  PutLe32(&glb, static_cast<uint32_t>(12 + 8 + json.size() + 8 + 4));
  PutLe32(&glb, static_cast<uint32_t>(json.size()));
  PutLe32(&glb, 0x4E4F534Au);  // "JSON"
  glb.insert(glb.end(), json.begin(), json.end());
  PutLe32(&glb, 4);
  PutLe32(&glb, 0x004E4942u);  // "BIN"
  PutLe32(&glb, 0);
  return Write(dir / (stem + ".slim.glb"), glb.data(), glb.size()) && ok;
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
  // The scenario suite seeds the scenario target: every key of the format, in use.
  const fs::path suite = seeds / ".." / ".." / "scenarios";
  if (fs::is_directory(suite))
    for (const auto& e : fs::directory_iterator(suite))
      if (e.is_regular_file() && e.path().extension() == ".json") CopyInto(e.path(), out / "fuzz_scenario");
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
  ok = WriteSlim(glb, out / "fuzz_gltf", "builtin_character") && ok;

  if (argc > 3 && argv[3][0] != '\0') {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(argv[3], ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const fs::path& p = it->path();
      const std::string ext = p.extension().string();
      if (it->is_regular_file() && (ext == ".glb" || ext == ".gltf" || ext == ".vrm") &&
          !WriteSlim(ReadFile(p), out / "fuzz_gltf", p.stem().string()))
        std::fprintf(stderr, "make_seeds: %s: not a glTF, skipped\n", p.c_str());
    }
    if (ec) std::fprintf(stderr, "make_seeds: %s: %s\n", argv[3], ec.message().c_str());
  }
  return ok ? 0 : 1;
}
