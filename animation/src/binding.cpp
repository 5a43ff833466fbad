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

RigBinding BindRig(const Rig& rig, const BindOverrides& overrides) {
  RigBinding b;
  auto source = [](int32_t index, std::string_view got, std::string_view wanted) {
    return index < 0 ? BindSource::kNone : got == wanted ? BindSource::kExact : BindSource::kName;
  };
  for (int c = 0; c < kMorphChannelCount; ++c) {
    const std::string_view name = MorphChannelName(static_cast<MorphChannel>(c));
    if (overrides.morph[c] != kBindAuto) {
      b.morph[c] = overrides.morph[c];
      b.morph_source[c] = b.morph[c] < 0 ? BindSource::kNone : BindSource::kMapping;
      continue;
    }
    b.morph[c] = Match(name, rig.morph_names());
    b.morph_source[c] = source(b.morph[c], b.morph[c] < 0 ? "" : rig.morph_names()[b.morph[c]], name);
  }
  const BoneNames bones{rig.bones()};
  for (int r = 0; r < kBoneRoleCount; ++r) {
    const std::string_view name = BoneRoleName(static_cast<BoneRole>(r));
    if (overrides.bone[r] != kBindAuto) {
      b.bone[r] = overrides.bone[r];
      b.bone_source[r] = b.bone[r] < 0 ? BindSource::kNone : BindSource::kMapping;
      continue;
    }
    b.bone[r] = Match(name, bones);
    b.bone_source[r] = source(b.bone[r], b.bone[r] < 0 ? "" : bones[b.bone[r]], name);
  }
  return b;
}

RigFacing DetectFacing(const Rig& rig, const RigBinding&) {
  RigFacing f;
  if (rig.source().format == RigFormat::kVrm0) {
    f.forward = glm::vec3(0.0f, 0.0f, -1.0f);
    f.source = FacingSource::kVrm;
  } else if (rig.source().format == RigFormat::kVrm1) {
    f.source = FacingSource::kVrm;
  }
  return f;
}

}  // namespace enliven::animation
