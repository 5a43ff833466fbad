// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// ReadRigInfo: a character's rig as the public C API describes it (morph names, bones with
// their rest transforms, roles and pose slots, the facing, the face binding and which morphs
// show the blink), so that the measures can pose the whole skeleton and read the face.

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "trace.h"

namespace enliven::scenario {
namespace {

bool Check(enl_result r, const char* call, std::string* error) {
  if (r == ENL_OK) return true;
  if (error) *error = std::string(call).append(": ").append(enl_last_error());
  return false;
}

// The inputs of a driven-output report entry: its bound_to, "a + b + c".
std::vector<std::string> SplitInputs(const std::string& bound_to) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= bound_to.size()) {
    const size_t plus = bound_to.find(" + ", start);
    const size_t end = plus == std::string::npos ? bound_to.size() : plus;
    if (end > start) out.push_back(bound_to.substr(start, end - start));
    if (plus == std::string::npos) break;
    start = plus + 3;
  }
  return out;
}

struct MovedMorph {
  int32_t morph;
  float weight;
};

// The morphs a driven expression moves, from its report note "moves a (1), b (0.5)"
// (bridge/runtime/src/rig_mapping.cpp). Names the rig does not have are skipped.
std::vector<MovedMorph> ParseMoves(const RigInfo& rig, const std::string& note) {
  std::vector<MovedMorph> out;
  const std::string prefix = "moves ";
  if (note.rfind(prefix, 0) != 0) return out;
  size_t start = prefix.size();
  while (start < note.size()) {
    size_t close = note.find("), ", start);
    const bool last = close == std::string::npos;
    if (last) close = note.rfind(')');
    if (close == std::string::npos || close < start) break;
    const std::string item = note.substr(start, close - start);  // "name (w"
    const size_t open = item.rfind(" (");
    if (open != std::string::npos) {
      const int32_t m = rig.FindMorph(item.substr(0, open));
      char* end = nullptr;
      const std::string w = item.substr(open + 2);
      const float weight = std::strtof(w.c_str(), &end);
      if (m >= 0 && end && *end == '\0' && weight > 0.0f) out.push_back({m, weight});
    }
    if (last) break;
    start = close + 3;
  }
  return out;
}

// One driven output of the report: what feeds it and which morphs it moves.
struct Driven {
  std::string name;                  // "expression blink", "morph Fcl_EYE_Close"
  std::vector<std::string> inputs;   // "blink", "eyeBlinkLeft", ...
  std::vector<MovedMorph> moves;
};

bool Only(const Driven& d, const char* input) {
  return d.inputs.size() == 1 && d.inputs[0] == input;
}

// Which morph shows eye `e`'s closure when the rig binds no eyeBlink morph, in order of
// how directly it shows it:
//  1. a morph driven by that eye's eyeBlink channel alone, or moved by an expression that is;
//  2. a morph moved both by the expression fed the shared closure ("blink", min(L, R)) and
//     by the one fed that eye's excess ("blinkLeftOnly"): together they are that eye's
//     closure (a VRM's blink and blinkLeft presets);
//  3. the first morph moved by the shared-closure expression: both eyes' common closure
//     (a wink then does not show).
LidMorph FindLidMorph(const std::vector<Driven>& driven, int e) {
  const char* channel = e == 0 ? "eyeBlinkLeft" : "eyeBlinkRight";
  const char* excess = e == 0 ? "blinkLeftOnly" : "blinkRightOnly";
  for (const Driven& d : driven)
    if (Only(d, channel) && !d.moves.empty())
      return {d.moves[0].morph, d.moves[0].weight, d.name + " <- " + channel};
  for (const Driven& shared : driven) {
    if (!Only(shared, "blink")) continue;
    for (const Driven& own : driven) {
      if (!Only(own, excess)) continue;
      for (const MovedMorph& a : shared.moves)
        for (const MovedMorph& b : own.moves)
          if (a.morph == b.morph) return {a.morph, a.weight, shared.name + " + " + own.name};
    }
  }
  for (const Driven& shared : driven)
    if (Only(shared, "blink") && !shared.moves.empty())
      return {shared.moves[0].morph, shared.moves[0].weight, shared.name + " (both eyes)"};
  return {};
}

}  // namespace

bool ReadRigInfo(const enl_context* context, enl_rig rig, enl_character character,
                 RigInfo* out, std::string* error) {
  RigInfo info;
  enl_rig_info ri{};
  if (!Check(enl_rig_get_info(context, rig, &ri), "enl_rig_get_info", error)) return false;
  for (int k = 0; k < 3; ++k) {
    info.forward[k] = ri.forward[k];
    info.up[k] = ri.up[k];
  }

  uint32_t morph_count = 0;
  if (!Check(enl_character_get_morph_count(context, character, &morph_count),
             "enl_character_get_morph_count", error))
    return false;
  for (uint32_t m = 0; m < morph_count; ++m) {
    const char* name = nullptr;
    if (!Check(enl_character_get_morph_name(context, character, m, &name),
               "enl_character_get_morph_name", error))
      return false;
    info.morph_names.emplace_back(name);
  }

  for (uint32_t b = 0; b < ri.bone_count; ++b) {
    enl_rig_bone bone{};
    if (!Check(enl_rig_get_bone(context, rig, b, &bone), "enl_rig_get_bone", error)) return false;
    RigBone out_bone;
    out_bone.name = bone.name;
    out_bone.role = bone.role;
    out_bone.parent = bone.parent;
    out_bone.driven_index = bone.driven_index;
    std::memcpy(out_bone.translation, bone.translation, sizeof(out_bone.translation));
    std::memcpy(out_bone.rotation, bone.rotation, sizeof(out_bone.rotation));
    std::memcpy(out_bone.scale, bone.scale, sizeof(out_bone.scale));
    info.bones.push_back(std::move(out_bone));
  }

  // The pose slots: each driven bone's slot, checked against the character's own names (a
  // character made on another rig than `rig` is refused here).
  uint32_t slots = 0;
  if (!Check(enl_character_get_bone_count(context, character, &slots),
             "enl_character_get_bone_count", error))
    return false;
  info.driven.assign(slots, -1);
  for (size_t b = 0; b < info.bones.size(); ++b) {
    const int32_t slot = info.bones[b].driven_index;
    if (slot >= 0 && static_cast<uint32_t>(slot) < slots) info.driven[static_cast<size_t>(slot)] = static_cast<int32_t>(b);
  }
  for (uint32_t k = 0; k < slots; ++k) {
    const char* name = nullptr;
    if (!Check(enl_character_get_bone_name(context, character, k, &name),
               "enl_character_get_bone_name", error))
      return false;
    const int32_t b = info.driven[k];
    if (b < 0 || info.bones[static_cast<size_t>(b)].name != name) {
      if (error)
        *error = std::string("the character's pose slot ").append(std::to_string(k))
                     .append(" (bone '").append(name).append("') is not the rig's: was the character made on this rig?");
      return false;
    }
  }

  // The binding report: the ARKit channels bound, and what drives the rig's own morphs and
  // expressions (for rigs that show the blink without eyeBlink morphs).
  std::vector<Driven> driven;
  for (uint32_t i = 0; i < ri.binding_count; ++i) {
    enl_binding_entry e{};
    if (!Check(enl_rig_get_binding_entry(context, rig, i, &e), "enl_rig_get_binding_entry", error))
      return false;
    if (e.kind == ENL_BINDING_FACE && *e.bound_to) {
      const int32_t m = info.FindMorph(e.bound_to);
      if (m >= 0) info.face.push_back({e.channel, m});
    } else if (e.kind == ENL_BINDING_EXPRESSION && *e.bound_to) {
      Driven d;
      d.name = e.channel;
      d.inputs = SplitInputs(e.bound_to);
      const std::string target = e.channel;
      if (target.rfind("morph ", 0) == 0) {
        const int32_t m = info.FindMorph(target.substr(6));
        if (m >= 0) d.moves.push_back({m, 1.0f});
      } else {
        d.moves = ParseMoves(info, e.note);
      }
      driven.push_back(std::move(d));
    }
  }
  for (int e = 0; e < 2; ++e) {
    const char* channel = e == 0 ? "eyeBlinkLeft" : "eyeBlinkRight";
    const int32_t m = info.FindFace(channel);
    info.lids[e] = m >= 0 ? LidMorph{m, 1.0f, channel} : FindLidMorph(driven, e);
  }
  *out = std::move(info);
  return true;
}

}  // namespace enliven::scenario
