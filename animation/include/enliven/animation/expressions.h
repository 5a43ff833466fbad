// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Channel expressions ("drivers"): user formulas that link one channel to others, as in
// the classic `leftBiceps.scale = leftLowerArm.rotX / 240 + 1`. Parsed and checked once
// (muParser, Debian's libmuparser-dev), ordered by dependency, then evaluated every frame
// over many characters at once without allocation. docs/expressions.md is the reference.
//
// Channels are named scalars. The bridge defines which exist (ExpressionChannelSpace):
// for a bone role "<role>.rotX|rotY|rotZ" (degrees, parent space, XYZ Euler of the local
// offset from rest), "<role>.tx|ty|tz" (metres), "<role>.scale" (uniform, written to all
// three axes), "<role>.sx|sy|sz"; ARKit morph channels by name ("jawOpen"); drives and
// state ("breath.rate", "time"). Some channels are read-only (time, drives).

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace enliven::animation {

/// The channels an expression may name, with a dense id each. Built once by the caller.
class ExpressionChannelSpace {
 public:
  /// Adds a channel; returns its id. Names are unique; a repeated name returns the old id.
  int32_t Add(std::string name, bool writable);
  /// The id of a name, or -1.
  int32_t Find(std::string_view name) const;
  const std::string& name(int32_t id) const { return names_[static_cast<size_t>(id)]; }
  bool writable(int32_t id) const { return writable_[static_cast<size_t>(id)] != 0; }
  size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::vector<uint8_t> writable_;
};

/// One user expression: `output = expression`, with the output clamped to [min, max]
/// (degree-of-freedom limits: a biceps never shrinks below 1 nor grows past its maximum).
struct ExpressionDef {
  std::string output;      ///< A writable channel name, e.g. "leftBiceps.scale".
  std::string expression;  ///< e.g. "leftLowerArm.rotX / 240 + 1".
  float min = -3.4e38f;
  float max = 3.4e38f;
};

/// Why a set of expressions was refused. Nothing of a refused set is applied.
struct ExpressionError {
  int32_t index = -1;      ///< Which ExpressionDef (-1: the set as a whole, e.g. a cycle).
  std::string expression;  ///< Its text (or the cycle, "a -> b -> a").
  int32_t position = -1;   ///< 0-based character offset in `expression`, -1 if none.
  std::string message;     ///< What is wrong and what was expected there.
  /// One line for logs: "expression 2 'a.rotX +' at 8: unexpected end of expression, ...".
  /// A set-wide error reads "expression set 'a.rotX -> b.scale -> a.rotX': cycle ...".
  std::string ToString() const;
};

/// A compiled, immutable set of expressions. Share it between characters and threads.
class ExpressionSet {
 public:
  /// Parses and checks every definition against `space` (unknown names, read-only or
  /// unknown outputs, two expressions writing one channel, syntax, min > max), orders
  /// them so that each runs after the expressions that write its inputs, and refuses
  /// cycles. On failure returns null and fills `error`.
  static std::shared_ptr<const ExpressionSet> Compile(std::span<const ExpressionDef> defs,
                                                      const ExpressionChannelSpace& space,
                                                      ExpressionError* error);

  /// Parses a JSON document: {"expressions": [{"output": "...", "expression": "...",
  /// "min": 1, "max": 1.5}, ...]}. Unknown keys are errors. JSON syntax errors report the
  /// byte position (index -1).
  static std::shared_ptr<const ExpressionSet> CompileJson(std::string_view json,
                                                          const ExpressionChannelSpace& space,
                                                          ExpressionError* error);

  /// Channel ids read by the set and not written by an earlier expression of it: the
  /// caller fills these columns before Evaluate.
  std::span<const int32_t> inputs() const { return inputs_; }
  /// Channel ids written, in evaluation order: the caller reads these columns after.
  std::span<const int32_t> outputs() const { return outputs_; }
  size_t size() const { return outputs_.size(); }

  struct Impl;  // the checked programs; defined in expressions.cpp
  ~ExpressionSet();

 private:
  friend class ExpressionEvaluator;
  ExpressionSet();  // only Compile builds sets, so that every set is a checked one
  std::vector<int32_t> inputs_, outputs_;
  std::vector<ExpressionDef> defs_;  // in evaluation order
  std::unique_ptr<Impl> impl_;
};

/// Per-thread evaluation state for one set: its own muParser parsers, bound to its own
/// per-channel slots, and columns for up to `capacity` characters (double inputs, float outputs). Built outside the
/// frame (allocates); Evaluate never allocates, throws, locks or starts threads.
class ExpressionEvaluator {
 public:
  ExpressionEvaluator(std::shared_ptr<const ExpressionSet> set, size_t capacity);
  ~ExpressionEvaluator();
  ExpressionEvaluator(const ExpressionEvaluator&) = delete;
  ExpressionEvaluator& operator=(const ExpressionEvaluator&) = delete;

  /// The input column of channel `id` (one value per character, `count` used), to fill.
  /// Only ids in set->inputs() have a column; others return an empty span. Double, so that
  /// the `time` channel stays exact to well under a frame after days of play.
  std::span<double> input(int32_t id);
  /// The output column of channel `id` after Evaluate (only ids in set->outputs()).
  std::span<const float> output(int32_t id) const;

  /// Evaluates every expression, in order, for characters [0, count) of the columns.
  /// A count above capacity is clipped to it. Results are clamped to each expression's [min, max];
  /// a NaN result becomes the clamped 0.
  void Evaluate(size_t count);

  const ExpressionSet& set() const { return *set_; }
  size_t capacity() const { return capacity_; }

 private:
  struct State;
  std::shared_ptr<const ExpressionSet> set_;
  size_t capacity_;
  std::unique_ptr<State> state_;
};

}  // namespace enliven::animation
