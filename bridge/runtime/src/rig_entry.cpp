// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/rig_entry.h"

#include <algorithm>

namespace enliven::runtime {

std::shared_ptr<const RigEntry> BuildRigEntry(animation::RigDesc desc, const RigMappingDesc* mapping,
                                              const Hooks* hooks, RigEntryError* error,
                                              std::string* warning) {
  if (warning) warning->clear();
  auto entry = std::allocate_shared<RigEntry>(HookAllocator<RigEntry>(hooks));
  std::string rig_error;
  if (!animation::Rig::Build(std::move(desc), &entry->rig, &rig_error)) {
    *error = RigEntryError{RigEntryError::Kind::kInvalidRig, std::move(rig_error), {}};
    return nullptr;
  }
  CompiledRigMapping compiled;
  MappingError mapping_error;
  if (!CompileRigMapping(entry->rig, mapping, &compiled, &mapping_error)) {
    *error = RigEntryError{RigEntryError::Kind::kInvalidMapping, FormatMappingError(mapping_error),
                           mapping_error};
    return nullptr;
  }
  entry->binding = compiled.binding;
  entry->facing = compiled.facing;
  entry->retarget = std::move(compiled.retarget);
  entry->report = std::move(compiled.report);
  entry->report_text = FormatBindingReport(entry->rig, entry->report);
  // The driven bones: first those that every frame writes (the shoulders' translations
  // and the rotations of shoulders, chest, neck, head and eyes, then the breastbone's
  // scale), so that their offsets share the fewest cache lines of the pose's arrays; then
  // the rest in role order.
  using animation::BoneRole;
  constexpr BoneRole kEveryFrame[] = {BoneRole::kLeftShoulder, BoneRole::kRightShoulder,
                                      BoneRole::kChest,        BoneRole::kNeck,
                                      BoneRole::kHead,         BoneRole::kLeftEye,
                                      BoneRole::kRightEye,     BoneRole::kBreastbone};
  auto drive = [&](int32_t bone) {
    if (bone >= 0 && std::find(entry->driven_bones.begin(), entry->driven_bones.end(), bone) ==
                         entry->driven_bones.end())
      entry->driven_bones.push_back(bone);
  };
  for (BoneRole role : kEveryFrame) drive(entry->binding.bone[static_cast<int>(role)]);
  for (int32_t bone : entry->binding.bone) drive(bone);
  entry->body = MakeBodyBinding(entry->rig, entry->binding, entry->driven_bones, entry->facing);
  entry->gaze = MakeGazeBinding(entry->rig, entry->binding, entry->driven_bones, entry->facing);
  const auto morph_count = static_cast<int32_t>(entry->rig.morph_names().size());
  for (int c = 0; c < animation::kMorphChannelCount; ++c)
    entry->face_index[c] = entry->binding.morph[c] >= 0 ? entry->binding.morph[c] : morph_count + c;
  using animation::MorphChannel;
  if (warning && entry->binding.morph[static_cast<int>(MorphChannel::kEyeBlinkLeft)] < 0 &&
      entry->retarget.empty()) {
    *warning = "rig '";
    warning->append(entry->rig.name())
        .append("' has no eyeBlinkLeft/eyeBlinkRight morph targets nor blink expressions: its "
                "characters will not show blinks");
  }
  return entry;
}

}  // namespace enliven::runtime
