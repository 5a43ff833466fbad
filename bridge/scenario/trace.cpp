// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "trace.h"

namespace enliven::scenario {

int32_t RigInfo::FindRole(const std::string& role) const {
  for (size_t b = 0; b < bones.size(); ++b)
    if (bones[b].role == role) return static_cast<int32_t>(b);
  return -1;
}

int32_t RigInfo::FindMorph(const std::string& name) const {
  for (size_t m = 0; m < morph_names.size(); ++m)
    if (morph_names[m] == name) return static_cast<int32_t>(m);
  return -1;
}

int32_t RigInfo::FindFace(const std::string& channel) const {
  for (const FaceChannel& f : face)
    if (f.channel == channel) return f.morph;
  return -1;
}

const CharacterTrace* Trace::Find(const std::string& id) const {
  for (const CharacterTrace& c : characters)
    if (c.id == id) return &c;
  return nullptr;
}

}  // namespace enliven::scenario
