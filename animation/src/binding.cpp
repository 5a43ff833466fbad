// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/binding.h"

#include <cctype>
#include <string>
#include <string_view>

namespace enliven::animation {
namespace {

// Lower-cased, without a namespace prefix, with a side suffix spelt "left"/"right", so
// "mixamorig:Head" -> "head" and "eyeBlink_L" -> "eyeblinkleft".
std::string Normalize(std::string_view name) {
  const size_t cut = name.find_last_of(":|");
  if (cut != std::string_view::npos) name.remove_prefix(cut + 1);
  std::string out;
  out.reserve(name.size() + 5);
  for (char c : name) out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  auto ends_with = [&](std::string_view s) {
    return out.size() > s.size() && out.compare(out.size() - s.size(), s.size(), s) == 0;
  };
  if (ends_with("_l") || ends_with(".l")) {
    out.resize(out.size() - 2);
    out += "left";
  } else if (ends_with("_r") || ends_with(".r")) {
    out.resize(out.size() - 2);
    out += "right";
  }
  return out;
}

template <typename Names>
int32_t Match(std::string_view wanted, const Names& names) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == wanted) return static_cast<int32_t>(i);
  const std::string key = Normalize(wanted);
  for (size_t i = 0; i < names.size(); ++i)
    if (Normalize(names[i]) == key) return static_cast<int32_t>(i);
  return -1;
}

struct BoneNames {
  std::span<const Bone> bones;
  size_t size() const { return bones.size(); }
  std::string_view operator[](size_t i) const { return bones[i].name; }
};

}  // namespace

RigBinding BindRig(const Rig& rig) {
  RigBinding b;
  for (int c = 0; c < kMorphChannelCount; ++c)
    b.morph[c] = Match(MorphChannelName(static_cast<MorphChannel>(c)), rig.morph_names());
  const BoneNames bones{rig.bones()};
  for (int r = 0; r < kBoneRoleCount; ++r)
    b.bone[r] = Match(BoneRoleName(static_cast<BoneRole>(r)), bones);
  return b;
}

}  // namespace enliven::animation
