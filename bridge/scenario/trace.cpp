// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "trace.h"

#include <iterator>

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

void FrameInputs::SetState(int32_t state, float value) {
  float* fields[] = {&fatigue, &pain, &pleasure, &arousal, &dominance};
  if (state >= 0 && state < static_cast<int32_t>(std::size(fields))) *fields[state] = value;
}

bool CaptureFrame(const enl_context* context, enl_character character, const RigInfo& rig,
                  Frame* out, std::string* error) {
  out->weights.resize(rig.morph_names.size());
  out->bones.resize(rig.driven.size());
  const auto count = [](const auto& v) { return static_cast<uint32_t>(v.size()); };
  const char* failed = nullptr;
  if (enl_character_get_time(context, character, &out->time) != ENL_OK) failed = "enl_character_get_time";
  else if (!out->weights.empty() &&
           enl_character_get_morph_weights(context, character, out->weights.data(), count(out->weights)) != ENL_OK)
    failed = "enl_character_get_morph_weights";
  else if (!out->bones.empty() &&
           enl_character_get_bone_poses(context, character, ENL_BONE_SPACE_LOCAL, out->bones.data(),
                                        count(out->bones)) != ENL_OK)
    failed = "enl_character_get_bone_poses";
  else if (enl_character_get_gaze(context, character, &out->gaze) != ENL_OK)
    failed = "enl_character_get_gaze";
  if (!failed) return true;
  *error = failed;
  *error += ": ";
  *error += enl_last_error();
  return false;
}

const CharacterTrace* Trace::Find(const std::string& id) const {
  for (const CharacterTrace& c : characters)
    if (c.id == id) return &c;
  return nullptr;
}

}  // namespace enliven::scenario
