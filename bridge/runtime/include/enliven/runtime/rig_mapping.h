// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Rig mappings: what a mapping file (docs/bring_your_own_character.md) says on top of the
// automatic binding — custom bone and morph names, the facing, and how Enliven's emotions
// and face channels drive a rig's own morphs and expressions — and the binding report that
// says what bound to what. Offline: parsed and compiled once per rig, may allocate.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "enliven/animation/binding.h"
#include "enliven/animation/rig.h"
#include "enliven/mood/curve.h"
#include "enliven/runtime/face_retarget.h"

namespace enliven::runtime {

/// Why a mapping was refused: where, and what.
struct MappingError {
  std::string file;  ///< As given ("mapping" for text without a file name).
  int line = 0;      ///< 1-based; 0 when the text is not the problem.
  int column = 0;
  std::string key;  ///< JSON pointer, e.g. "/outputs/Angry/from/0/input".
  std::string message;
};
/// "file:line:column: key: message".
std::string FormatMappingError(const MappingError& error);

/// A parsed mapping file, names not yet checked against a rig.
struct RigMappingDesc {
  struct Name {
    std::string key;    ///< Enliven's role or channel name.
    std::string value;  ///< The rig's bone or morph; "" with unbind.
    bool unbind = false;
    std::string pointer;
  };
  struct Term {
    std::string input;  ///< A RetargetSource name.
    float weight = 1.0f;
    std::vector<mood::CurveKey> curve;  ///< Empty: the input as it is.
    std::string pointer;
  };
  struct Output {
    std::string target;  ///< A rig morph, else an expression of the file.
    bool expression_only = false;  ///< Written "expression:NAME".
    bool combine_max = false;
    std::vector<Term> terms;
    std::string pointer;
  };
  std::vector<Name> bones;
  std::vector<Name> morphs;
  std::optional<animation::RigFacing> facing;
  std::vector<Output> outputs;
  /// Drive a VRM's presets and morphs named after emotions automatically.
  bool auto_expressions = true;
  std::string text;  ///< The source text, for the positions of later errors.
  std::string file;
};

/// Parses mapping JSON (comments allowed). Unknown keys are refused with suggestions.
bool ParseRigMapping(std::string_view text, std::string_view file, RigMappingDesc* out,
                     MappingError* error);
/// Reads and parses a mapping file; a directory or unreadable file is an I/O error
/// (`io_error` set true).
bool LoadRigMappingFile(const std::string& path, RigMappingDesc* out, MappingError* error,
                        bool* io_error);

/// One line of a binding report.
struct BindingReportEntry {
  enum class Kind : uint8_t { kBone, kFace, kExpression, kGaze, kFacing, kScale, kNote };
  Kind kind = Kind::kNote;
  std::string channel;   ///< Enliven's role or channel, or the driven expression/morph.
  std::string bound_to;  ///< The rig's bone, morph or source; "" when missing.
  std::string source;    ///< How it was found ("name", "VRM humanoid", "mapping"...).
  std::string note;      ///< What Enliven does about it, when something is missing; for a
                         ///< driven expression, the morphs it moves ("moves a (1), b (0.5)").
};

/// A rig's mapping resolved against it: what the character runtime uses.
struct CompiledRigMapping {
  animation::RigBinding binding;
  animation::RigFacing facing;
  FaceRetarget retarget;
  std::vector<BindingReportEntry> report;
};

/// Binds `rig` with `mapping` (null: none): names checked against the rig, automatic
/// binding for the rest, automatic expression driving where the rig lacks ARKit targets,
/// and the report. Errors name the mapping's key and position.
bool CompileRigMapping(const animation::Rig& rig, const RigMappingDesc* mapping,
                       CompiledRigMapping* out, MappingError* error);

/// The report as text, one line per entry, for logs and the command line.
std::string FormatBindingReport(const animation::Rig& rig,
                                const std::vector<BindingReportEntry>& report);

}  // namespace enliven::runtime
