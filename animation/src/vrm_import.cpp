// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "vrm_import.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace enliven::animation::gltf {
namespace {

using tinygltf::Value;

// A hostile file could repeat one wrong member a million times; past this many notes the
// rest are counted in one line.
constexpr size_t kMaxTypeNotes = 16;

// Reads one extension's JSON, collecting what it had to skip.
class Reader {
 public:
  Reader(std::string prefix, std::vector<std::string>* notes)
      : prefix_(std::move(prefix)), notes_(notes) {}
  ~Reader() {
    if (skipped_ > kMaxTypeNotes)
      notes_->push_back(prefix_ + ": " + std::to_string(skipped_ - kMaxTypeNotes) +
                        " more members skipped");
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  void Skip(const std::string& path, const std::string& why) {
    if (++skipped_ <= kMaxTypeNotes) notes_->push_back(prefix_ + ": " + path + " " + why);
  }

  // The member `key` of `object` when it exists and has the wanted kind; a member of another
  // kind is noted (an absent one is not: VRM leaves most members optional).
  const Value* Object(const Value& object, const std::string& key, const std::string& path) {
    return Typed(object, key, path, &Value::IsObject, "is not an object");
  }
  const Value* Array(const Value& object, const std::string& key, const std::string& path) {
    return Typed(object, key, path, &Value::IsArray, "is not an array");
  }
  std::optional<std::string> String(const Value& object, const std::string& key,
                                    const std::string& path) {
    const Value* v = Typed(object, key, path, &Value::IsString, "is not a string");
    return v ? std::optional<std::string>(v->Get<std::string>()) : std::nullopt;
  }
  std::optional<bool> Bool(const Value& object, const std::string& key, const std::string& path) {
    const Value* v = Typed(object, key, path, &Value::IsBool, "is not a boolean");
    return v ? std::optional<bool>(v->Get<bool>()) : std::nullopt;
  }
  std::optional<double> Number(const Value& object, const std::string& key,
                               const std::string& path) {
    const Value* v = Typed(object, key, path, &Value::IsNumber, "is not a number");
    if (!v) return std::nullopt;
    const double d = v->GetNumberAsDouble();
    if (!std::isfinite(d)) {
      Skip(Join(path, key), "is not finite");
      return std::nullopt;
    }
    return d;
  }
  // A glTF index: an integral number >= 0 (the range is the caller's to check).
  std::optional<int> Index(const Value& object, const std::string& key, const std::string& path) {
    const std::optional<double> d = Number(object, key, path);
    if (!d) return std::nullopt;
    if (*d < 0.0 || *d > 2147483647.0 || std::floor(*d) != *d) {
      Skip(Join(path, key), "is not an index");
      return std::nullopt;
    }
    return static_cast<int>(*d);
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  const Value* Typed(const Value& object, const std::string& key, const std::string& path,
                     bool (Value::*is)() const, const char* why) {
    if (!object.IsObject() || !object.Has(key)) return nullptr;
    const Value& v = object.Get(key);
    if (!(v.*is)()) {
      Skip(Join(path, key), why);
      return nullptr;
    }
    return &v;
  }

  std::string prefix_;
  std::vector<std::string>* notes_;
  size_t skipped_ = 0;
};

// What the reading needs of the model: node index -> bone name and node -> mesh.
struct Lookup {
  const tinygltf::Model& model;
  std::unordered_map<int, std::string> bone_of_node;
  const std::vector<std::vector<std::string>>& mesh_targets;

  // The rig morph name of target `index` of mesh `mesh`, or nothing.
  std::optional<std::string> Morph(int mesh, int index) const {
    if (mesh < 0 || static_cast<size_t>(mesh) >= mesh_targets.size()) return std::nullopt;
    const std::vector<std::string>& targets = mesh_targets[mesh];
    if (index < 0 || static_cast<size_t>(index) >= targets.size()) return std::nullopt;
    return targets[index];
  }
};

void AddHumanoidBone(const Lookup& lookup, Reader& reader, std::string role, int node,
                     const std::string& path, std::unordered_set<std::string>* roles,
                     RigSource* source) {
  const auto bone = lookup.bone_of_node.find(node);
  if (bone == lookup.bone_of_node.end()) {
    reader.Skip(path, "is node " + std::to_string(node) + ", which is not a bone of the rig");
    return;
  }
  if (!roles->insert(role).second) {
    reader.Skip(path, "repeats the role '" + role + "'");
    return;
  }
  source->humanoid.push_back({std::move(role), bone->second});
}

void AddExpression(Reader& reader, RigExpression expression, const std::string& path,
                   std::unordered_set<std::string>* names, RigSource* source) {
  if (!names->insert(expression.name).second) {
    reader.Skip(path, "repeats the expression name '" + expression.name + "'");
    return;
  }
  source->expressions.push_back(std::move(expression));
}

// ---------------------------------------------------------------------------------------
// VRM 0.x (specification/0.0/README.md; schema vrm.humanoid.bone.schema.json,
// vrm.blendshape.group.schema.json, vrm.firstperson.schema.json).

// 0.x's thumb chain starts one joint later in name than 1.0's: its thumbProximal is the
// metacarpal (VRM 1.0 humanoid.md, "Changes from VRM 0.x").
std::string Vrm0Role(const std::string& role) {
  static const std::unordered_map<std::string, std::string> kThumbs = {
      {"leftThumbProximal", "leftThumbMetacarpal"},
      {"leftThumbIntermediate", "leftThumbProximal"},
      {"rightThumbProximal", "rightThumbMetacarpal"},
      {"rightThumbIntermediate", "rightThumbProximal"},
  };
  const auto it = kThumbs.find(role);
  return it == kThumbs.end() ? role : it->second;
}

// VRM 0.x presetName -> VRM 1.0 preset name; "" for unknown (then the group is custom).
std::string Vrm0Preset(const std::string& preset) {
  static const std::unordered_map<std::string, std::string> kPresets = {
      {"neutral", "neutral"},
      {"a", "aa"},
      {"i", "ih"},
      {"u", "ou"},
      {"e", "ee"},
      {"o", "oh"},
      {"blink", "blink"},
      {"joy", "happy"},
      {"angry", "angry"},
      {"sorrow", "sad"},
      {"fun", "relaxed"},
      {"surprised", "surprised"},
      {"lookup", "lookUp"},
      {"lookdown", "lookDown"},
      {"lookleft", "lookLeft"},
      {"lookright", "lookRight"},
      {"blink_l", "blinkLeft"},
      {"blink_r", "blinkRight"},
  };
  const auto it = kPresets.find(preset);
  return it == kPresets.end() ? std::string() : it->second;
}

LookAtRangeMap Vrm0RangeMap(Reader& reader, const Value& map, const std::string& path,
                            bool* has_curve) {
  LookAtRangeMap out;
  if (const auto x = reader.Number(map, "xRange", path)) out.input_max_deg = static_cast<float>(*x);
  if (const auto y = reader.Number(map, "yRange", path)) out.output_scale = static_cast<float>(*y);
  if (map.Has("curve")) *has_curve = true;
  return out;
}

void ReadVrm0(const Value& vrm, const Lookup& lookup, RigSource* source) {
  Reader reader("VRM", &source->notes);
  if (const Value* humanoid = reader.Object(vrm, "humanoid", "")) {
    if (const Value* bones = reader.Array(*humanoid, "humanBones", "humanoid")) {
      std::unordered_set<std::string> roles;
      for (size_t i = 0; i < bones->ArrayLen(); ++i) {
        const Value& entry = bones->Get(static_cast<int>(i));
        const std::string path = "humanoid.humanBones[" + std::to_string(i) + "]";
        const std::optional<std::string> role = reader.String(entry, "bone", path);
        const std::optional<int> node = reader.Index(entry, "node", path);
        if (!role || !node) {
          if (entry.IsObject() && (!entry.Has("bone") || !entry.Has("node")))
            reader.Skip(path, "lacks bone or node");
          else if (!entry.IsObject())
            reader.Skip(path, "is not an object");
          continue;
        }
        AddHumanoidBone(lookup, reader, Vrm0Role(*role), *node, path, &roles, source);
      }
    }
  }

  if (const Value* master = reader.Object(vrm, "blendShapeMaster", "")) {
    if (const Value* groups = reader.Array(*master, "blendShapeGroups", "blendShapeMaster")) {
      std::unordered_set<std::string> names;
      for (size_t g = 0; g < groups->ArrayLen(); ++g) {
        const Value& group = groups->Get(static_cast<int>(g));
        const std::string path = "blendShapeMaster.blendShapeGroups[" + std::to_string(g) + "]";
        if (!group.IsObject()) {
          reader.Skip(path, "is not an object");
          continue;
        }
        RigExpression e;
        const std::string preset = reader.String(group, "presetName", path).value_or("");
        e.name = Vrm0Preset(preset);
        e.preset = !e.name.empty();
        if (!e.preset) e.name = reader.String(group, "name", path).value_or("");
        if (e.name.empty()) {
          reader.Skip(path, "has neither a known presetName nor a name");
          continue;
        }
        e.is_binary = reader.Bool(group, "isBinary", path).value_or(false);
        if (const Value* binds = reader.Array(group, "binds", path)) {
          for (size_t b = 0; b < binds->ArrayLen(); ++b) {
            const Value& bind = binds->Get(static_cast<int>(b));
            const std::string bind_path = path + ".binds[" + std::to_string(b) + "]";
            const std::optional<int> mesh = reader.Index(bind, "mesh", bind_path);
            const std::optional<int> index = reader.Index(bind, "index", bind_path);
            if (!mesh || !index) {
              reader.Skip(bind_path, "lacks a mesh or index");
              continue;
            }
            const std::optional<std::string> morph = lookup.Morph(*mesh, *index);
            if (!morph) {
              reader.Skip(bind_path, "names target " + std::to_string(*index) + " of mesh " +
                                         std::to_string(*mesh) + ", which does not exist");
              continue;
            }
            // 0.x weights are percent (vrm.blendshape.bind.schema.json: 0..100).
            const double weight = reader.Number(bind, "weight", bind_path).value_or(100.0);
            e.binds.push_back({*morph, static_cast<float>(std::clamp(weight / 100.0, 0.0, 1.0))});
          }
        }
        AddExpression(reader, std::move(e), path, &names, source);
      }
    }
  }

  if (const Value* first_person = reader.Object(vrm, "firstPerson", "")) {
    RigLookAt& look_at = source->look_at;
    const std::string type =
        reader.String(*first_person, "lookAtTypeName", "firstPerson").value_or("");
    if (type == "Bone")
      look_at.type = LookAtType::kBone;
    else if (type == "BlendShape")
      look_at.type = LookAtType::kExpression;
    else if (!type.empty())
      reader.Skip("firstPerson.lookAtTypeName", "'" + type + "' is unknown");
    if (const Value* offset =
            reader.Object(*first_person, "firstPersonBoneOffset", "firstPerson")) {
      const std::string path = "firstPerson.firstPersonBoneOffset";
      const auto x = reader.Number(*offset, "x", path);
      const auto y = reader.Number(*offset, "y", path);
      const auto z = reader.Number(*offset, "z", path);
      if (x && y && z) {
        look_at.has_offset = true;
        look_at.offset_from_head =
            glm::vec3(static_cast<float>(*x), static_cast<float>(*y), static_cast<float>(*z));
      }
    }
    // The 0.x offset is relative to firstPersonBone, which is meant to be the head; say so
    // when it is another bone, since RigLookAt's offset is taken from the head.
    if (const auto node = reader.Index(*first_person, "firstPersonBone", "firstPerson")) {
      const auto bone = lookup.bone_of_node.find(*node);
      const auto head = std::find_if(source->humanoid.begin(), source->humanoid.end(),
                                     [](const HumanoidBone& h) { return h.role == "head"; });
      if (bone != lookup.bone_of_node.end() && head != source->humanoid.end() &&
          bone->second != head->bone)
        source->notes.push_back("VRM: firstPerson.firstPersonBone is '" + bone->second +
                                "', not the humanoid head '" + head->bone +
                                "'; the look-at offset is relative to it");
    }
    bool has_curve = false;
    const std::pair<const char*, LookAtRangeMap*> maps[] = {
        {"lookAtHorizontalInner", &look_at.horizontal_inner},
        {"lookAtHorizontalOuter", &look_at.horizontal_outer},
        {"lookAtVerticalDown", &look_at.vertical_down},
        {"lookAtVerticalUp", &look_at.vertical_up},
    };
    for (const auto& [key, map] : maps)
      if (const Value* v = reader.Object(*first_person, key, "firstPerson"))
        *map = Vrm0RangeMap(reader, *v, std::string("firstPerson.") + key, &has_curve);
    if (has_curve)
      source->notes.push_back(
          "VRM: look-at curves are not kept; the range maps are linear, as in VRM 1.0");
  }
}

// ---------------------------------------------------------------------------------------
// VRM 1.0 (specification/VRMC_vrm-1.0: humanoid.md, expressions.md, lookAt.md).

ExpressionOverride Override(Reader& reader, const Value& expression, const char* key,
                            const std::string& path) {
  const std::optional<std::string> v = reader.String(expression, key, path);
  if (!v || *v == "none") return ExpressionOverride::kNone;
  if (*v == "block") return ExpressionOverride::kBlock;
  if (*v == "blend") return ExpressionOverride::kBlend;
  reader.Skip(Reader::Join(path, key), "'" + *v + "' is not none, block or blend");
  return ExpressionOverride::kNone;
}

RigExpression Vrm1Expression(Reader& reader, const Lookup& lookup, const std::string& name,
                             bool preset, const Value& expression, const std::string& path) {
  RigExpression e;
  e.name = name;
  e.preset = preset;
  e.is_binary = reader.Bool(expression, "isBinary", path).value_or(false);
  e.override_blink = Override(reader, expression, "overrideBlink", path);
  e.override_look_at = Override(reader, expression, "overrideLookAt", path);
  e.override_mouth = Override(reader, expression, "overrideMouth", path);
  if (const Value* binds = reader.Array(expression, "morphTargetBinds", path)) {
    for (size_t b = 0; b < binds->ArrayLen(); ++b) {
      const Value& bind = binds->Get(static_cast<int>(b));
      const std::string bind_path = path + ".morphTargetBinds[" + std::to_string(b) + "]";
      const std::optional<int> node = reader.Index(bind, "node", bind_path);
      const std::optional<int> index = reader.Index(bind, "index", bind_path);
      if (!node || !index) {
        reader.Skip(bind_path, "lacks a node or index");
        continue;
      }
      // 1.0 binds name a node; its mesh holds the target.
      const int mesh = static_cast<size_t>(*node) < lookup.model.nodes.size()
                           ? lookup.model.nodes[*node].mesh
                           : -1;
      const std::optional<std::string> morph = lookup.Morph(mesh, *index);
      if (!morph) {
        reader.Skip(bind_path, "names target " + std::to_string(*index) + " of node " +
                                   std::to_string(*node) + ", which has no such target");
        continue;
      }
      const double weight = reader.Number(bind, "weight", bind_path).value_or(1.0);
      e.binds.push_back({*morph, static_cast<float>(std::clamp(weight, 0.0, 1.0))});
    }
  }
  return e;
}

void ReadVrm1(const Value& vrm, const Lookup& lookup, RigSource* source) {
  Reader reader("VRMC_vrm", &source->notes);
  if (const Value* humanoid = reader.Object(vrm, "humanoid", "")) {
    if (const Value* bones = reader.Object(*humanoid, "humanBones", "humanoid")) {
      std::unordered_set<std::string> roles;
      for (const auto& [role, entry] : bones->Get<Value::Object>()) {
        const std::string path = "humanoid.humanBones." + role;
        const std::optional<int> node = reader.Index(entry, "node", path);
        if (!node) {
          if (!entry.IsObject() || !entry.Has("node")) reader.Skip(path, "has no node");
          continue;
        }
        AddHumanoidBone(lookup, reader, role, *node, path, &roles, source);
      }
    }
  }

  if (const Value* expressions = reader.Object(vrm, "expressions", "")) {
    std::unordered_set<std::string> names;
    for (const bool preset : {true, false}) {
      const char* group = preset ? "preset" : "custom";
      const Value* map = reader.Object(*expressions, group, "expressions");
      if (!map) continue;
      for (const auto& [name, expression] : map->Get<Value::Object>()) {
        const std::string path = std::string("expressions.") + group + "." + name;
        if (!expression.IsObject()) {
          reader.Skip(path, "is not an object");
          continue;
        }
        AddExpression(reader, Vrm1Expression(reader, lookup, name, preset, expression, path), path,
                      &names, source);
      }
    }
  }

  if (const Value* look = reader.Object(vrm, "lookAt", "")) {
    RigLookAt& look_at = source->look_at;
    const std::string type = reader.String(*look, "type", "lookAt").value_or("");
    if (type == "bone")
      look_at.type = LookAtType::kBone;
    else if (type == "expression")
      look_at.type = LookAtType::kExpression;
    else if (!type.empty())
      reader.Skip("lookAt.type", "'" + type + "' is unknown");
    if (const Value* offset = reader.Array(*look, "offsetFromHeadBone", "lookAt")) {
      float xyz[3] = {0.0f, 0.0f, 0.0f};
      bool ok = offset->ArrayLen() == 3;
      for (int i = 0; ok && i < 3; ++i) {
        const Value& v = offset->Get(i);
        ok = v.IsNumber() && std::isfinite(v.GetNumberAsDouble());
        if (ok) xyz[i] = static_cast<float>(v.GetNumberAsDouble());
      }
      if (ok) {
        look_at.has_offset = true;
        look_at.offset_from_head = glm::vec3(xyz[0], xyz[1], xyz[2]);
      } else {
        reader.Skip("lookAt.offsetFromHeadBone", "is not three finite numbers");
      }
    }
    const std::pair<const char*, LookAtRangeMap*> maps[] = {
        {"rangeMapHorizontalInner", &look_at.horizontal_inner},
        {"rangeMapHorizontalOuter", &look_at.horizontal_outer},
        {"rangeMapVerticalDown", &look_at.vertical_down},
        {"rangeMapVerticalUp", &look_at.vertical_up},
    };
    for (const auto& [key, map] : maps) {
      const Value* v = reader.Object(*look, key, "lookAt");
      if (!v) continue;
      const std::string path = std::string("lookAt.") + key;
      if (const auto in = reader.Number(*v, "inputMaxValue", path))
        map->input_max_deg = static_cast<float>(*in);
      if (const auto out = reader.Number(*v, "outputScale", path))
        map->output_scale = static_cast<float>(*out);
    }
  }
}

}  // namespace

void ReadVrm(const tinygltf::Model& model, const std::vector<Bone>& bones,
             const std::vector<std::vector<std::string>>& mesh_targets, RigSource* source) {
  const auto vrm1 = model.extensions.find("VRMC_vrm");
  const auto vrm0 = model.extensions.find("VRM");
  if (vrm1 == model.extensions.end() && vrm0 == model.extensions.end()) return;
  Lookup lookup{model, {}, mesh_targets};
  for (const Bone& bone : bones)
    if (bone.node >= 0) lookup.bone_of_node.emplace(bone.node, bone.name);
  if (vrm1 != model.extensions.end()) {
    source->format = RigFormat::kVrm1;
    if (vrm0 != model.extensions.end())
      source->notes.push_back("the file has both VRMC_vrm (1.0) and VRM (0.x); read 1.0");
    if (!vrm1->second.IsObject()) {
      source->notes.push_back("VRMC_vrm: the extension is not an object; nothing read");
      return;
    }
    ReadVrm1(vrm1->second, lookup, source);
  } else {
    source->format = RigFormat::kVrm0;
    if (!vrm0->second.IsObject()) {
      source->notes.push_back("VRM: the extension is not an object; nothing read");
      return;
    }
    ReadVrm0(vrm0->second, lookup, source);
  }
}

}  // namespace enliven::animation::gltf
