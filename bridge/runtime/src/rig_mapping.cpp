// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Resolving a mapping against a rig: overrides, automatic binding, the face retarget for
// rigs without ARKit targets, and the binding report.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <sstream>

#include "enliven/mood/json_source.h"
#include "enliven/runtime/rig_mapping.h"

namespace enliven::runtime {
namespace {

using animation::BindSource;
using animation::BoneRole;
using animation::MorphChannel;
using Entry = BindingReportEntry;

std::string Lower(std::string_view s) {
  std::string out;
  for (char c : s)
    if (std::isalnum(static_cast<unsigned char>(c)))
      out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  return out;
}

const char* SourceName(BindSource s) {
  switch (s) {
    case BindSource::kNone: return "";
    case BindSource::kExact: return "exact name";
    case BindSource::kHumanoid: return "VRM humanoid";
    case BindSource::kName: return "name";
    case BindSource::kStructure: return "hierarchy";
    case BindSource::kMapping: return "mapping";
  }
  return "";
}

// Names a morph or expression may carry for an emotion (lower case, letters only), for
// rigs that have such targets instead of ARKit's (RobotExpressive's Angry, Sad, ...).
struct EmotionNames {
  mood::Emotion emotion;
  const char* names[4];
};
constexpr EmotionNames kEmotionNames[] = {
    {mood::Emotion::kJoy, {"joy", "happy", "happiness", "smile"}},
    {mood::Emotion::kSadness, {"sad", "sadness", "sorrow", nullptr}},
    {mood::Emotion::kAnger, {"angry", "anger", "mad", nullptr}},
    {mood::Emotion::kFear, {"fear", "afraid", "scared", "fearful"}},
    {mood::Emotion::kSurprise, {"surprised", "surprise", "shock", "shocked"}},
    {mood::Emotion::kDisgust, {"disgust", "disgusted", nullptr, nullptr}},
    {mood::Emotion::kContempt, {"contempt", nullptr, nullptr, nullptr}},
    {mood::Emotion::kRelief, {"relief", "relaxed", "relieved", "fun"}},
};

// VRM 1.0 groups for the override rules.
ExpressionGroup GroupOf(const std::string& name) {
  if (name == "blink" || name == "blinkLeft" || name == "blinkRight") return ExpressionGroup::kBlink;
  if (name == "lookUp" || name == "lookDown" || name == "lookLeft" || name == "lookRight")
    return ExpressionGroup::kLookAt;
  if (name == "aa" || name == "ih" || name == "ou" || name == "ee" || name == "oh")
    return ExpressionGroup::kMouth;
  return ExpressionGroup::kOther;
}

class Compiler {
 public:
  Compiler(const animation::Rig& rig, const RigMappingDesc* mapping, CompiledRigMapping* out,
           MappingError* error)
      : rig_(rig), mapping_(mapping), out_(out), error_(error) {}

  bool Run() {
    animation::BindOverrides overrides;
    if (mapping_ && !ResolveNames(&overrides)) return false;
    out_->binding = animation::BindRig(rig_, overrides);
    out_->facing = mapping_ && mapping_->facing ? *mapping_->facing
                                                 : animation::DetectFacing(rig_, out_->binding);
    MakeExpressions();
    if (mapping_ && !MapOutputs()) return false;
    if (!mapping_ || mapping_->auto_expressions) AutoOutputs();
    FinishRetarget();
    Report();
    return true;
  }

 private:
  bool Fail(const std::string& pointer, const std::string& message) {
    if (error_) {
      error_->file = mapping_->file;
      error_->key = pointer;
      error_->message = message;
      error_->line = error_->column = 0;
      const mood::json_source::JsonIndex index(mapping_->text);
      if (const auto* e = index.Find(pointer))
        mood::json_source::LineColumn(mapping_->text, e->key != index.kNone ? e->key : e->value,
                                      &error_->line, &error_->column);
    }
    return false;
  }

  bool ResolveNames(animation::BindOverrides* overrides) {
    for (const RigMappingDesc::Name& n : mapping_->bones) {
      const auto role = animation::FindBoneRole(n.key);
      if (!role)
        return Fail(n.pointer, "unknown role \"" + n.key +
                                   "\" (roles are VRM 1.0 humanoid names: head, neck, leftEye, "
                                   "chest, leftUpperArm, leftIndexProximal, ...)");
      int32_t bone = animation::kBindNone;
      if (!n.unbind) {
        bone = rig_.FindBone(n.value);
        if (bone < 0) return Fail(n.pointer, "the rig has no bone named \"" + n.value + "\"");
      }
      overrides->bone[static_cast<int>(*role)] = bone;
    }
    for (const RigMappingDesc::Name& n : mapping_->morphs) {
      const auto channel = animation::FindMorphChannel(n.key);
      if (!channel)
        return Fail(n.pointer, "unknown face channel \"" + n.key +
                                   "\" (channels are the 52 ARKit names: eyeBlinkLeft, jawOpen, ...)");
      int32_t morph = animation::kBindNone;
      if (!n.unbind) {
        morph = rig_.FindMorph(n.value);
        if (morph < 0) return Fail(n.pointer, "the rig has no morph target named \"" + n.value + "\"");
      }
      overrides->morph[static_cast<int>(*channel)] = morph;
    }
    return true;
  }

  void MakeExpressions() {
    FaceRetarget& r = out_->retarget;
    for (const animation::RigExpression& e : rig_.source().expressions) {
      if (r.expressions.size() >= static_cast<size_t>(kMaxRetargetExpressions)) {
        notes_.push_back("more than " + std::to_string(kMaxRetargetExpressions) +
                         " expressions: the rest are not driven");
        break;
      }
      FaceRetarget::Expression x;
      x.first_bind = static_cast<uint32_t>(r.binds.size());
      for (const animation::MorphBind& b : e.binds) {
        const int32_t m = rig_.FindMorph(b.morph);
        if (m < 0) continue;
        r.binds.push_back({m, b.weight});
      }
      x.bind_count = static_cast<uint32_t>(r.binds.size()) - x.first_bind;
      x.binary = e.is_binary ? 1 : 0;
      x.group = GroupOf(e.name);
      x.override_blink = static_cast<uint8_t>(e.override_blink);
      x.override_look_at = static_cast<uint8_t>(e.override_look_at);
      x.override_mouth = static_cast<uint8_t>(e.override_mouth);
      r.expressions.push_back(x);
      expression_names_.push_back(e.name);
      expression_binds_.push_back(x.bind_count);
    }
  }

  int32_t FindExpression(const std::string& name) const {
    for (size_t e = 0; e < expression_names_.size(); ++e)
      if (expression_names_[e] == name) return static_cast<int32_t>(e);
    return -1;
  }

  bool Driven(bool expression, int32_t target) const {
    for (const auto& o : outputs_)
      if ((o.output.to_expression != 0) == expression && o.output.target == target) return true;
    return false;
  }

  struct PendingOutput {
    FaceRetarget::Output output;
    std::vector<FaceRetarget::Term> terms;
    std::vector<mood::Curve> curves;  // per term, used where term.curve == 0
    std::vector<std::string> inputs;  // for the report
    std::string source;
  };

  bool MapOutputs() {
    for (const RigMappingDesc::Output& o : mapping_->outputs) {
      PendingOutput p;
      p.source = "mapping";
      int32_t morph = o.expression_only ? -1 : rig_.FindMorph(o.target);
      if (morph >= 0) {
        p.output.target = morph;
      } else {
        const int32_t e = FindExpression(o.target);
        if (e < 0)
          return Fail(o.pointer, "the rig has no morph target or expression named \"" + o.target + "\"");
        p.output.target = e;
        p.output.to_expression = 1;
      }
      p.output.combine_max = o.combine_max ? 1 : 0;
      for (const RigMappingDesc::Term& t : o.terms) {
        FaceRetarget::Term term;
        term.source = FindRetargetSource(t.input);
        if (term.source == kSourceCount)
          return Fail(t.pointer, "unknown input \"" + t.input +
                                     "\" (inputs: the 52 ARKit channels, the emotions joy, sadness, "
                                     "anger, fear, surprise, disgust, contempt, relief, and fatigue, "
                                     "pain, pleasure, arousal, dominance, gazeYaw, gazePitch, blink, "
                                     "blinkLeftOnly, blinkRightOnly)");
        term.weight = t.weight;
        mood::Curve curve;
        if (!t.curve.empty()) {
          mood::Curve::Compile(t.curve, &curve, nullptr);  // checked when parsed
          term.curve = 0;
        }
        p.terms.push_back(term);
        p.curves.push_back(curve);
        p.inputs.push_back(t.input);
      }
      if (Driven(p.output.to_expression != 0, p.output.target))
        return Fail(o.pointer, "\"" + o.target + "\" is mapped twice");
      outputs_.push_back(std::move(p));
    }
    return true;
  }

  void Auto(bool expression, int32_t target, uint16_t source, const mood::Curve* curve,
            const char* why) {
    if (target < 0 || Driven(expression, target)) return;
    PendingOutput p;
    p.output.target = target;
    p.output.to_expression = expression ? 1 : 0;
    FaceRetarget::Term t;
    t.source = source;
    if (curve) t.curve = 0;
    p.terms.push_back(t);
    p.curves.push_back(curve ? *curve : mood::Curve());
    p.inputs.push_back(std::string(RetargetSourceName(source)));
    p.source = why;
    outputs_.push_back(std::move(p));
  }

  bool MorphBound(int32_t morph) const {
    for (int32_t m : out_->binding.morph)
      if (m == morph) return true;
    return false;
  }

  void AutoOutputs() {
    const animation::RigBinding& b = out_->binding;
    auto bound = [&](MorphChannel c) { return b.morph[static_cast<int>(c)] >= 0; };
    // Blinks through VRM's blink expressions when the rig has no eyeBlink morphs: the
    // shared part of the closure on "blink", a wink's excess on blinkLeft/Right.
    if (!bound(MorphChannel::kEyeBlinkLeft) && !bound(MorphChannel::kEyeBlinkRight)) {
      const int32_t both = FindExpression("blink");
      const int32_t left = FindExpression("blinkLeft"), right = FindExpression("blinkRight");
      if (both >= 0) {
        Auto(true, both, kSourceBlink, nullptr, "VRM preset");
        Auto(true, left, kSourceBlinkLeftOnly, nullptr, "VRM preset");
        Auto(true, right, kSourceBlinkRightOnly, nullptr, "VRM preset");
      } else {
        Auto(true, left, kSourceChannel + static_cast<uint16_t>(MorphChannel::kEyeBlinkLeft),
             nullptr, "VRM preset");
        Auto(true, right, kSourceChannel + static_cast<uint16_t>(MorphChannel::kEyeBlinkRight),
             nullptr, "VRM preset");
      }
    }
    // Emotions onto expressions and morphs named for them, when the face has few ARKit
    // targets of its own (else the profile's ARKit face already shows the emotion).
    int expressive = 0;
    for (int c = static_cast<int>(MorphChannel::kBrowDownLeft); c < animation::kMorphChannelCount; ++c)
      if (b.morph[c] >= 0) ++expressive;
    if (expressive < 6) {
      const std::pair<const char*, mood::Emotion> presets[] = {
          {"happy", mood::Emotion::kJoy},        {"angry", mood::Emotion::kAnger},
          {"sad", mood::Emotion::kSadness},      {"surprised", mood::Emotion::kSurprise},
          {"relaxed", mood::Emotion::kRelief}};
      for (const auto& [name, emotion] : presets)
        Auto(true, FindExpression(name), static_cast<uint16_t>(kSourceEmotion + static_cast<int>(emotion)),
             nullptr, "VRM preset");
      for (const EmotionNames& en : kEmotionNames) {
        const auto source = static_cast<uint16_t>(kSourceEmotion + static_cast<int>(en.emotion));
        for (const char* n : en.names) {
          if (!n) continue;
          for (size_t e = 0; e < expression_names_.size(); ++e)
            if (!rig_.source().expressions[e].preset && Lower(expression_names_[e]) == n)
              Auto(true, static_cast<int32_t>(e), source, nullptr, "expression name");
          const auto morphs = rig_.morph_names();
          for (size_t m = 0; m < morphs.size(); ++m)
            if (Lower(morphs[m]) == n && !MorphBound(static_cast<int32_t>(m)))
              Auto(false, static_cast<int32_t>(m), source, nullptr, "morph name");
        }
      }
    }
    // VRM look-at by expressions, through the file's range maps, when there are no eye
    // bones nor eyeLook morphs to turn.
    const animation::RigLookAt& look = rig_.source().look_at;
    const bool eye_bones = b.bone[static_cast<int>(BoneRole::kLeftEye)] >= 0 &&
                           b.bone[static_cast<int>(BoneRole::kRightEye)] >= 0;
    if (look.type == animation::LookAtType::kExpression && !eye_bones &&
        !bound(MorphChannel::kEyeLookOutLeft)) {
      auto ramp = [](const animation::LookAtRangeMap& m, bool negative) {
        const float x = std::max(m.input_max_deg, 1e-3f);
        return negative ? mood::Curve::Linear(-x, m.output_scale, 0.0f, 0.0f)
                        : mood::Curve::Linear(0.0f, 0.0f, x, m.output_scale);
      };
      const mood::Curve left = ramp(look.horizontal_outer, false);
      const mood::Curve right = ramp(look.horizontal_outer, true);
      const mood::Curve up = ramp(look.vertical_up, false);
      const mood::Curve down = ramp(look.vertical_down, true);
      Auto(true, FindExpression("lookLeft"), kSourceGazeYawDeg, &left, "VRM lookAt");
      Auto(true, FindExpression("lookRight"), kSourceGazeYawDeg, &right, "VRM lookAt");
      Auto(true, FindExpression("lookUp"), kSourceGazePitchDeg, &up, "VRM lookAt");
      Auto(true, FindExpression("lookDown"), kSourceGazePitchDeg, &down, "VRM lookAt");
    }
  }

  void FinishRetarget() {
    FaceRetarget& r = out_->retarget;
    for (PendingOutput& p : outputs_) {
      p.output.first_term = static_cast<uint16_t>(r.terms.size());
      p.output.term_count = static_cast<uint16_t>(p.terms.size());
      for (size_t k = 0; k < p.terms.size(); ++k) {
        FaceRetarget::Term t = p.terms[k];
        if (t.curve >= 0) {
          t.curve = static_cast<int16_t>(r.curves.size());
          r.curves.push_back(p.curves[k]);
        }
        if (t.source == kSourceGazeYawDeg || t.source == kSourceGazePitchDeg) r.reads_gaze = true;
        r.terms.push_back(t);
      }
      r.outputs.push_back(p.output);
    }
    if (r.outputs.empty()) {
      r = FaceRetarget{};  // nothing drives the expressions: no per-frame pass
      return;
    }
    auto reset = [&](int32_t m) {
      if (!MorphBound(m) && std::find(r.reset_morphs.begin(), r.reset_morphs.end(), m) == r.reset_morphs.end())
        r.reset_morphs.push_back(m);
    };
    for (const FaceRetarget::Output& o : r.outputs)
      if (!o.to_expression) reset(o.target);
    for (const FaceRetarget::Bind& bind : r.binds) reset(bind.morph);
  }

  void Add(Entry::Kind kind, std::string channel, std::string bound_to, std::string source,
           std::string note = {}) {
    out_->report.push_back({kind, std::move(channel), std::move(bound_to), std::move(source),
                            std::move(note)});
  }

  void Report() {
    const animation::RigBinding& b = out_->binding;
    const auto bones = rig_.bones();
    const auto morphs = rig_.morph_names();
    auto role_bound = [&](BoneRole r) { return b.bone[static_cast<int>(r)] >= 0; };
    // What a missing role costs, for the roles whose absence shows.
    auto missing_note = [&](BoneRole r) -> std::string {
      switch (r) {
        case BoneRole::kHead: return "no head bone: the gaze cannot turn the head";
        case BoneRole::kNeck: return "no neck bone: the head takes the neck's share of a turn";
        case BoneRole::kLeftEye:
        case BoneRole::kRightEye:
          return out_->binding.morph[static_cast<int>(MorphChannel::kEyeLookOutLeft)] >= 0
                     ? "no eye bones: gaze uses eyeLook* morphs"
                     : rig_.source().look_at.type == animation::LookAtType::kExpression
                           ? "no eye bones: gaze uses the VRM lookAt expressions"
                           : "no eye bones: the eyes' point is placed in front of the head, "
                             "which still turns";
        case BoneRole::kChest: return "no chest: breathing shows on the shoulders only";
        case BoneRole::kLeftShoulder:
        case BoneRole::kRightShoulder: return "no shoulder: breathing does not lift it";
        case BoneRole::kLeftHand:
        case BoneRole::kRightHand: return "no hand: grip not shown on this side";
        default: return {};
      }
    };
    for (int r = 0; r < animation::kBoneRoleCount; ++r) {
      const auto role = static_cast<BoneRole>(r);
      const std::string name(animation::BoneRoleName(role));
      if (b.bone[r] >= 0)
        Add(Entry::Kind::kBone, name, bones[b.bone[r]].name, SourceName(b.bone_source[r]));
      else
        Add(Entry::Kind::kBone, name, "", "", missing_note(role));
    }
    for (int c = 0; c < animation::kMorphChannelCount; ++c) {
      const std::string name(animation::MorphChannelName(static_cast<MorphChannel>(c)));
      if (b.morph[c] >= 0)
        Add(Entry::Kind::kFace, name, morphs[b.morph[c]], SourceName(b.morph_source[c]));
      else
        Add(Entry::Kind::kFace, name, "", "", "no such morph target: not shown");
    }
    for (const PendingOutput& p : outputs_) {
      std::string inputs;
      for (const std::string& in : p.inputs) inputs += (inputs.empty() ? "" : " + ") + in;
      const std::string target = p.output.to_expression
                                     ? "expression " + expression_names_[p.output.target]
                                     : "morph " + morphs[p.output.target];
      Add(Entry::Kind::kExpression, target, inputs, p.source,
          p.output.to_expression ? MovesNote(p.output.target) : std::string());
    }
    for (size_t e = 0; e < expression_names_.size(); ++e)
      if (!Driven(true, static_cast<int32_t>(e)))
        Add(Entry::Kind::kExpression, "expression " + expression_names_[e], "", "",
            expression_binds_[e] == 0 ? "not driven (it moves no morph target)"
                                      : "not driven (no Enliven input maps to it)");
    // The gaze.
    const bool eyes = role_bound(BoneRole::kLeftEye) && role_bound(BoneRole::kRightEye);
    const bool look_morphs = b.morph[static_cast<int>(MorphChannel::kEyeLookOutLeft)] >= 0;
    const bool look_expr = out_->retarget.reads_gaze;
    Add(Entry::Kind::kGaze, "eyes",
        eyes ? "eye bones" : look_morphs ? "eyeLook* morphs" : look_expr ? "VRM lookAt expressions" : "",
        "", eyes || look_morphs || look_expr ? "" : "nothing shows the eyes turn; the head and neck still do");
    // Facing and units.
    const animation::RigFacing& f = out_->facing;
    char dir[96];
    std::snprintf(dir, sizeof(dir), "forward (%.2f, %.2f, %.2f), up (%.2f, %.2f, %.2f)",
                  static_cast<double>(f.forward.x), static_cast<double>(f.forward.y),
                  static_cast<double>(f.forward.z), static_cast<double>(f.up.x),
                  static_cast<double>(f.up.y), static_cast<double>(f.up.z));
    const char* how = f.source == animation::FacingSource::kVrm        ? "VRM rule"
                      : f.source == animation::FacingSource::kGeometry ? "skeleton geometry"
                      : f.source == animation::FacingSource::kOverride ? "mapping"
                                                                       : "default (+Z, glTF)";
    Add(Entry::Kind::kFacing, "facing", dir, how);
    ReportScale();
    for (const std::string& n : rig_.source().notes) Add(Entry::Kind::kNote, "import", "", "", n);
    for (const std::string& n : notes_) Add(Entry::Kind::kNote, "mapping", "", "", n);
  }

  // Which morphs a driven expression moves, with their bind weights, so that a reader of
  // the report (the scenario measures) can tell which morphs show e.g. the blink:
  // "moves blink_left (1), blink_right (1)".
  std::string MovesNote(int32_t expression) const {
    const FaceRetarget& r = out_->retarget;
    if (expression < 0 || static_cast<size_t>(expression) >= r.expressions.size()) return {};
    const FaceRetarget::Expression& x = r.expressions[static_cast<size_t>(expression)];
    if (x.bind_count == 0) return "moves no morph target";
    const auto morphs = rig_.morph_names();
    std::string note = "moves ";
    for (uint32_t k = 0; k < x.bind_count; ++k) {
      const FaceRetarget::Bind& b = r.binds[x.first_bind + k];
      char weight[32];
      std::snprintf(weight, sizeof(weight), " (%g)", static_cast<double>(b.weight));
      if (k > 0) note.append(", ");
      note.append(morphs[static_cast<size_t>(b.morph)]).append(weight);
    }
    return note;
  }

  void ReportScale() {
    const std::vector<glm::mat4> model = rig_.RestModelMatrices();
    if (model.empty()) {
      Add(Entry::Kind::kScale, "height", "", "", "no bones");
      return;
    }
    const glm::vec3 up = out_->facing.up;
    float lo = 1e30f, hi = -1e30f;
    for (const glm::mat4& m : model) {
      const float h = glm::dot(glm::vec3(m[3]), up);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
    char text[96];
    std::snprintf(text, sizeof(text), "%.3f model units (metres in glTF) from lowest to highest bone",
                  static_cast<double>(hi - lo));
    Add(Entry::Kind::kScale, "height", text, "");
    // The scale the hierarchy carries above the skeleton (Mixamo's 0.01 armature).
    int32_t hips = out_->binding.bone[static_cast<int>(BoneRole::kHips)];
    if (hips < 0) hips = out_->binding.bone[static_cast<int>(BoneRole::kHead)];
    if (hips >= 0 && rig_.bones()[hips].parent >= 0) {
      const float s = glm::length(glm::vec3(model[rig_.bones()[hips].parent][0]));
      std::snprintf(text, sizeof(text), "%g", static_cast<double>(s));
      Add(Entry::Kind::kScale, "armature scale", text, "rest hierarchy",
          std::abs(s - 1.0f) > 1e-4f ? "distances are converted into each bone's own units" : "");
    }
  }

  const animation::Rig& rig_;
  const RigMappingDesc* mapping_;
  CompiledRigMapping* out_;
  MappingError* error_;
  std::vector<std::string> expression_names_;
  std::vector<uint32_t> expression_binds_;
  std::vector<PendingOutput> outputs_;
  std::vector<std::string> notes_;
};

const char* KindName(BindingReportEntry::Kind k) {
  switch (k) {
    case Entry::Kind::kBone: return "bone";
    case Entry::Kind::kFace: return "face";
    case Entry::Kind::kExpression: return "drive";
    case Entry::Kind::kGaze: return "gaze";
    case Entry::Kind::kFacing: return "facing";
    case Entry::Kind::kScale: return "scale";
    case Entry::Kind::kNote: return "note";
  }
  return "";
}

}  // namespace

bool CompileRigMapping(const animation::Rig& rig, const RigMappingDesc* mapping,
                       CompiledRigMapping* out, MappingError* error) {
  CompiledRigMapping result;
  Compiler compiler(rig, mapping, &result, error);
  if (!compiler.Run()) return false;
  *out = std::move(result);
  return true;
}

std::string FormatBindingReport(const animation::Rig& rig,
                                const std::vector<BindingReportEntry>& report) {
  std::ostringstream s;
  const char* formats[] = {"built in code", "glTF 2.0", "VRM 0.x", "VRM 1.0"};
  s << "rig '" << rig.name() << "': " << formats[static_cast<int>(rig.source().format)] << ", "
    << rig.bones().size() << " bones, " << rig.morph_names().size() << " morph targets, "
    << rig.source().expressions.size() << " expressions\n";
  int bones = 0, bone_total = 0, face = 0;
  for (const Entry& e : report) {
    bone_total += e.kind == Entry::Kind::kBone;
    bones += e.kind == Entry::Kind::kBone && !e.bound_to.empty();
    face += e.kind == Entry::Kind::kFace && !e.bound_to.empty();
  }
  s << "bones: " << bones << " of " << bone_total << " roles bound; face: " << face << " of "
    << animation::kMorphChannelCount << " ARKit channels bound\n";
  for (const Entry& e : report) {
    // Unbound face channels are one summary line above, not 52 lines of "missing".
    if (e.kind == Entry::Kind::kFace && e.bound_to.empty()) continue;
    if (e.kind == Entry::Kind::kBone && e.bound_to.empty() && e.note.empty()) continue;
    s << "  " << KindName(e.kind) << " " << e.channel;
    if (!e.bound_to.empty()) s << " <- " << e.bound_to;
    if (!e.source.empty()) s << " [" << e.source << "]";
    if (!e.note.empty()) s << (e.bound_to.empty() ? ": " : "; ") << e.note;
    s << "\n";
  }
  return s.str();
}

}  // namespace enliven::runtime
