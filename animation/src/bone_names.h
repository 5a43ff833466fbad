// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Bone and morph names taken apart for binding (offline, once per rig). A name is split
// into lower-case words at separators, case changes and digits; a namespace prefix, the
// side marker and the exporters' own prefixes are taken out, so that "mixamorig:LeftArm",
// "J_Bip_L_UpperArm", "upper_arm.L", "upperarm_l" and "Left Upper Arm" all become a side
// and a core ("arm", "upperarm"...) that per-role alias lists are compared against.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace enliven::animation::names {

enum class Side : uint8_t { kNone = 0, kLeft, kRight };

struct ParsedName {
  Side side = Side::kNone;
  /// The words left after side, prefixes and numbers are taken out, in order.
  std::vector<std::string> words;
  /// The words joined without separators ("upperarm"); what aliases are compared against.
  std::string core;
  /// The numbers, as spelt ("01", "001", "4"), in order.
  std::vector<std::string> numbers;
  /// A helper or end bone that no role should take: an end or tip leaf ("HeadTop_End"),
  /// IK, twist, control or secondary (VRoid J_Sec_) bones, or two different sides.
  bool excluded = false;
};

/// Splits "mixamorig:LeftHandIndex1" into {left, [hand, index], "handindex", ["1"]}.
ParsedName ParseName(std::string_view name);

/// Takes out of every name a word that the exporter put on at least half of a rig's bones
/// as their first or last word: Blender's armature suffix ("head_Armature",
/// "upper_arm.l_Armature"), a character's name prefix ("Robot_Head"). Such a word says
/// nothing about a bone's role and would hide every name from the alias lists.
void DropRigWideWords(std::vector<ParsedName>* names);

/// "eyeBlinkLeft", "eyeBlink_L", "EyeBlinkLeft", "eye_blink_left", "blendShape1.eyeBlinkLeft"
/// and "ARKit_eyeBlinkLeft" all give "eyeblink|left": the morph's words without a mesh or
/// exporter prefix, the side spelt out. "" when nothing is left.
std::string MorphKey(std::string_view name);

}  // namespace enliven::animation::names
