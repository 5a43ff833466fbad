// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/expressions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "support/allocation_counter.h"

namespace enliven::animation {
namespace {

// Appends rather than `"o" + std::to_string(i)`, on which GCC 12 gives a false -Wrestrict.
std::string OutputName(size_t i) {
  std::string name = "o";
  name += std::to_string(i);
  return name;
}

// A small stand-in for the bridge's channel space: bone channels, a morph, read-only state.
ExpressionChannelSpace MakeSpace() {
  ExpressionChannelSpace space;
  for (const char* name :
       {"leftLowerArm.rotX", "leftBiceps.scale", "leftBiceps.sy", "jaw.rotX", "jawOpen", "chest.ty",
        "head.rotZ", "a.rotX", "b.scale", "c.tx", "x", "y"})
    space.Add(name, true);
  space.Add("time", false);
  space.Add("breath.rate", false);
  space.Add("breath.lung", false);
  for (size_t i = 0; i < 60; ++i) space.Add(OutputName(i), true);
  return space;
}

std::shared_ptr<const ExpressionSet> CompileOrFail(const std::vector<ExpressionDef>& defs,
                                                   const ExpressionChannelSpace& space) {
  ExpressionError error;
  auto set = ExpressionSet::Compile(defs, space, &error);
  EXPECT_NE(set, nullptr) << error.ToString();
  return set;
}

ExpressionError CompileError(const std::vector<ExpressionDef>& defs,
                             const ExpressionChannelSpace& space) {
  ExpressionError error;
  EXPECT_EQ(ExpressionSet::Compile(defs, space, &error), nullptr);
  return error;
}

// One character: fills the named inputs, evaluates, returns the named output.
float EvaluateOne(const std::shared_ptr<const ExpressionSet>& set,
                  const ExpressionChannelSpace& space,
                  const std::vector<std::pair<const char*, float>>& inputs, const char* output) {
  ExpressionEvaluator evaluator(set, 1);
  for (const auto& [name, value] : inputs) {
    std::span<double> column = evaluator.input(space.Find(name));
    EXPECT_EQ(column.size(), 1u) << name << " is not an input of the set";
    if (!column.empty()) column[0] = value;
  }
  evaluator.Evaluate(1);
  std::span<const float> out = evaluator.output(space.Find(output));
  EXPECT_EQ(out.size(), 1u) << output << " is not an output of the set";
  return out.empty() ? std::numeric_limits<float>::quiet_NaN() : out[0];
}

const ExpressionDef kBiceps{"leftBiceps.scale", "leftLowerArm.rotX / 240 + 1", 1.0f, 1.5f};

TEST(ExpressionChannelSpace, IdsAreDenseAndNamesUnique) {
  ExpressionChannelSpace space;
  EXPECT_EQ(space.Add("a.rotX", true), 0);
  EXPECT_EQ(space.Add("time", false), 1);
  EXPECT_EQ(space.Add("a.rotX", false), 0);
  EXPECT_EQ(space.size(), 2u);
  EXPECT_EQ(space.Find("time"), 1);
  EXPECT_EQ(space.Find("nope"), -1);
  EXPECT_TRUE(space.writable(0));
  EXPECT_FALSE(space.writable(1));
  EXPECT_EQ(space.name(1), "time");
}

TEST(ExpressionSet, BicepsFollowsElbowWithinLimits) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({kBiceps}, space);
  ASSERT_NE(set, nullptr);
  const int32_t elbow = space.Find("leftLowerArm.rotX");
  const int32_t biceps = space.Find("leftBiceps.scale");
  ASSERT_EQ(set->inputs().size(), 1u);
  EXPECT_EQ(set->inputs()[0], elbow);
  ASSERT_EQ(set->outputs().size(), 1u);
  EXPECT_EQ(set->outputs()[0], biceps);

  const float rot_x[] = {0.0f, 120.0f, 60.0f, -30.0f, 200.0f};
  const float expected[] = {1.0f, 1.5f, 1.25f, 1.0f, 1.5f};  // the last two clamped
  ExpressionEvaluator evaluator(set, 5);
  std::span<double> in = evaluator.input(elbow);
  ASSERT_EQ(in.size(), 5u);
  std::copy(std::begin(rot_x), std::end(rot_x), in.begin());
  evaluator.Evaluate(5);
  std::span<const float> out = evaluator.output(biceps);
  ASSERT_EQ(out.size(), 5u);
  for (size_t i = 0; i < 5; ++i) EXPECT_NEAR(out[i], expected[i], 1e-6f) << "rotX " << rot_x[i];
}

TEST(ExpressionEvaluator, ThousandCharactersGetTheirOwnResults) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({kBiceps}, space);
  ASSERT_NE(set, nullptr);
  constexpr size_t kCount = 1000;
  ExpressionEvaluator evaluator(set, kCount);
  std::span<double> in = evaluator.input(space.Find("leftLowerArm.rotX"));
  for (size_t i = 0; i < kCount; ++i) in[i] = -20.0f + 0.15f * static_cast<float>(i);
  evaluator.Evaluate(kCount);
  std::span<const float> out = evaluator.output(space.Find("leftBiceps.scale"));
  for (size_t i = 0; i < kCount; ++i) {
    const double expected = std::clamp(static_cast<double>(in[i]) / 240.0 + 1.0, 1.0, 1.5);
    ASSERT_NEAR(out[i], expected, 1e-6) << "character " << i;
  }
}

TEST(ExpressionEvaluator, EvaluatesOnlyTheCountedCharacters) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({{"y", "x + 1"}}, space);
  ASSERT_NE(set, nullptr);
  ExpressionEvaluator evaluator(set, 4);
  std::span<double> in = evaluator.input(space.Find("x"));
  for (double& v : in) v = 1.0;
  evaluator.Evaluate(2);
  std::span<const float> out = evaluator.output(space.Find("y"));
  EXPECT_EQ(out[0], 2.0f);
  EXPECT_EQ(out[1], 2.0f);
  EXPECT_EQ(out[2], 0.0f);
  EXPECT_EQ(out[3], 0.0f);
  evaluator.Evaluate(100);  // more than the capacity: clipped to it, not out of bounds
  EXPECT_EQ(out[3], 2.0f);
}

TEST(ExpressionEvaluator, OnlySetChannelsHaveColumns) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({kBiceps}, space);
  ASSERT_NE(set, nullptr);
  ExpressionEvaluator evaluator(set, 8);
  EXPECT_TRUE(evaluator.input(space.Find("leftBiceps.scale")).empty());  // an output
  EXPECT_TRUE(evaluator.input(space.Find("time")).empty());
  EXPECT_TRUE(evaluator.input(-1).empty());
  EXPECT_TRUE(evaluator.input(100000).empty());
  EXPECT_TRUE(evaluator.output(space.Find("leftLowerArm.rotX")).empty());
  EXPECT_EQ(evaluator.capacity(), 8u);
}

TEST(ExpressionSet, ChainRunsInDependencyOrderWhateverTheGivenOrder) {
  const ExpressionChannelSpace space = MakeSpace();
  // b reads a's output and is given first; a must still run first.
  auto set =
      CompileOrFail({{"b.scale", "a.rotX * 2"}, {"a.rotX", "x + 1"}, {"y", "b.scale - 1"}}, space);
  ASSERT_NE(set, nullptr);
  ASSERT_EQ(set->outputs().size(), 3u);
  EXPECT_EQ(set->outputs()[0], space.Find("a.rotX"));
  EXPECT_EQ(set->outputs()[1], space.Find("b.scale"));
  EXPECT_EQ(set->outputs()[2], space.Find("y"));
  ASSERT_EQ(set->inputs().size(), 1u);  // a.rotX and b.scale are written inside the set
  EXPECT_EQ(set->inputs()[0], space.Find("x"));

  ExpressionEvaluator evaluator(set, 2);
  std::span<double> x = evaluator.input(space.Find("x"));
  x[0] = 3.0f;
  x[1] = -1.0f;
  evaluator.Evaluate(2);
  EXPECT_EQ(evaluator.output(space.Find("a.rotX"))[0], 4.0f);
  EXPECT_EQ(evaluator.output(space.Find("b.scale"))[0], 8.0f);
  EXPECT_EQ(evaluator.output(space.Find("y"))[0], 7.0f);
  EXPECT_EQ(evaluator.output(space.Find("y"))[1], -1.0f);
}

TEST(ExpressionSet, LimitedValueIsWhatLaterExpressionsRead) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({{"a.rotX", "x", 0.0f, 10.0f}, {"y", "a.rotX * 2"}}, space);
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(EvaluateOne(set, space, {{"x", 50.0f}}, "y"), 20.0f);
}

TEST(ExpressionSet, RefusesTwoCycleWithItsPath) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error =
      CompileError({{"y", "x"}, {"a.rotX", "b.scale + 1"}, {"b.scale", "a.rotX / 2"}}, space);
  EXPECT_EQ(error.index, -1);
  EXPECT_EQ(error.expression, "a.rotX -> b.scale -> a.rotX");
  EXPECT_NE(error.message.find("cycle"), std::string::npos) << error.message;
  EXPECT_NE(error.message.find("1, 2"), std::string::npos) << error.message;
}

TEST(ExpressionSet, RefusesThreeCycleWithItsPath) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error =
      CompileError({{"a.rotX", "b.scale"}, {"b.scale", "c.tx"}, {"c.tx", "a.rotX + x"}}, space);
  EXPECT_EQ(error.index, -1);
  EXPECT_EQ(error.expression, "a.rotX -> b.scale -> c.tx -> a.rotX");
  EXPECT_NE(error.ToString().find("a.rotX -> b.scale -> c.tx -> a.rotX"), std::string::npos);
}

TEST(ExpressionSet, RefusesExpressionReadingItsOwnOutput) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error = CompileError({{"a.rotX", "a.rotX + 1"}}, space);
  EXPECT_EQ(error.index, -1);
  EXPECT_EQ(error.expression, "a.rotX -> a.rotX");
  EXPECT_NE(error.message.find("own output"), std::string::npos) << error.message;
}

TEST(ExpressionSet, RefusesUnknownChannelAtItsPosition) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error = CompileError({kBiceps, {"y", "a.rotX + 2 * b.scal"}}, space);
  EXPECT_EQ(error.index, 1);
  EXPECT_EQ(error.expression, "a.rotX + 2 * b.scal");
  EXPECT_EQ(error.position, 13);
  EXPECT_NE(error.message.find("'b.scal'"), std::string::npos) << error.message;
}

TEST(ExpressionSet, RefusesReadOnlyOutput) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error = CompileError({{"time", "x * 2"}}, space);
  EXPECT_EQ(error.index, 0);
  EXPECT_NE(error.message.find("read-only"), std::string::npos) << error.message;
}

TEST(ExpressionSet, ReadOnlyChannelsCanBeRead) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({{"y", "breath.rate * time"}}, space);
  ASSERT_NE(set, nullptr);
  EXPECT_FLOAT_EQ(EvaluateOne(set, space, {{"breath.rate", 0.25f}, {"time", 8.0f}}, "y"), 2.0f);
}

TEST(ExpressionSet, RefusesUnknownOutput) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error = CompileError({{"rightBiceps.scale", "x"}}, space);
  EXPECT_EQ(error.index, 0);
  EXPECT_NE(error.message.find("'rightBiceps.scale'"), std::string::npos) << error.message;
}

TEST(ExpressionSet, RefusesTwoExpressionsWritingOneChannel) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error = CompileError({{"y", "x"}, {"y", "x * 2"}}, space);
  EXPECT_EQ(error.index, 1);
  EXPECT_NE(error.message.find("already written by expression 0"), std::string::npos)
      << error.message;
}

TEST(ExpressionSet, RefusesMinAboveMax) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error = CompileError({{"y", "x", 2.0f, 1.0f}}, space);
  EXPECT_EQ(error.index, 0);
  EXPECT_NE(error.message.find("greater than max"), std::string::npos) << error.message;
}

TEST(ExpressionSet, RefusesAssignmentInsideAnExpression) {
  // muParser's '=' would write the named channel; only the output may be written.
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error = CompileError({{"y", "x = 3"}}, space);
  EXPECT_EQ(error.position, 2);
  EXPECT_NE(error.message.find("'=='"), std::string::npos) << error.message;
  EXPECT_NE(CompileOrFail({{"y", "x == 3 || x <= 1 || x >= 5 || x != 2"}}, space), nullptr);
}

TEST(ExpressionSet, RefusesSeveralResults) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error = CompileError({{"y", "x, 2"}}, space);
  EXPECT_EQ(error.position, 1);
}

struct SyntaxCase {
  const char* expression;
  int32_t position;
  const char* expected;  // a piece of the message
};

TEST(ExpressionSet, SyntaxErrorsGiveZeroBasedPositionAndWhatWasExpected) {
  const ExpressionChannelSpace space = MakeSpace();
  const SyntaxCase cases[] = {
      {"a.rotX +", 8, "unexpected end of expression, expected a value or '('"},
      {"(a.rotX", 7, "missing ')'"},
      {"a.rotX * * 2", 9, "unexpected operator '*'"},
      {"foo(1)", 0, "unknown function 'foo'"},
      {"a.rotX)", 6, "unexpected ')'"},
      {"3 a.rotX", 2, "unexpected channel 'a.rotX'"},
      {"x > 1 ? 2", 6, "':'"},
      {"clamp(x, 1)", 10, "too few arguments for 'clamp'"},
      {"", 0, "empty expression"},
  };
  for (const SyntaxCase& c : cases) {
    const ExpressionError error = CompileError({{"y", "x"}, {"b.scale", c.expression}}, space);
    EXPECT_EQ(error.index, 1) << c.expression;
    EXPECT_EQ(error.expression, c.expression);
    EXPECT_EQ(error.position, c.position) << c.expression << ": " << error.message;
    EXPECT_NE(error.message.find(c.expected), std::string::npos)
        << c.expression << ": " << error.message;
    EXPECT_NE(error.message.find("muParser"), std::string::npos) << error.message;
  }
}

TEST(ExpressionSet, FailureLeavesNothingAndNeedsNoErrorObject) {
  const ExpressionChannelSpace space = MakeSpace();
  const std::vector<ExpressionDef> defs = {kBiceps, {"y", "x +"}};
  EXPECT_EQ(ExpressionSet::Compile(defs, space, nullptr), nullptr);
  EXPECT_EQ(ExpressionSet::CompileJson("{", space, nullptr), nullptr);
}

TEST(ExpressionError, ToStringIsOneLine) {
  const ExpressionChannelSpace space = MakeSpace();
  const ExpressionError error = CompileError({kBiceps, {"y", "a.rotX +"}}, space);
  const std::string line = error.ToString();
  EXPECT_EQ(line.rfind("expression 1 'a.rotX +' at 8: unexpected end of expression", 0), 0u)
      << line;
  EXPECT_EQ(line.find('\n'), std::string::npos);
}

TEST(ExpressionSet, FunctionsOperatorsAndTernary) {
  const ExpressionChannelSpace space = MakeSpace();
  const std::vector<std::pair<const char*, double>> cases = {
      {"clamp(x, 0, 1)", 1.0},
      {"clamp(-x, 0, 1)", 0.0},
      {"smoothstep(0, 4, x)", 0.5},
      {"smoothstep(0, 8, x)", 0.15625},
      {"smoothstep(0, 1, x)", 1.0},
      {"smoothstep(3, 4, x)", 0.0},
      {"lerp(10, 20, x / 8)", 12.5},
      {"min(x, 3, 1)", 1.0},
      {"max(x, -5)", 2.0},
      {"abs(-x)", 2.0},
      {"sin(_pi / 2)", 1.0},
      {"cos(0)", 1.0},
      {"sind(90)", 1.0},
      {"cosd(180)", -1.0},
      {"deg2rad(180)", 3.14159265358979},
      {"rad2deg(_pi / 4)", 45.0},
      {"x > 1", 1.0},
      {"x < 1", 0.0},
      {"x >= 2", 1.0},
      {"x <= 1.5", 0.0},
      {"x == 2", 1.0},
      {"x != 2", 0.0},
      {"x > 1 && x < 3", 1.0},
      {"x > 5 || x < 0", 0.0},
      {"x > 1 ? 10 : 20", 10.0},
      {"x > 3 ? 10 : x > 1 ? 30 : 20", 30.0},
      {"x ^ 3 - 2 * x + .5", 4.5},
      {"-x", -2.0},
      {"-2^2", -4.0},
      {"1e-3 * 1000", 1.0},
      {"sum(1, 2, x)", 5.0},
      {"avg(x, 4)", 3.0},
      {"sign(-x)", -1.0},
      {"rint(2.6)", 3.0},
      {"sqrt(x * 8)", 4.0},
      {"exp(0)", 1.0},
      {"ln(_e)", 1.0},
      {"log2(8)", 3.0},
      {"log10(100)", 2.0},
      {"tan(0)", 0.0},
      {"atan2(1, 1)", 0.785398163397448},
  };
  std::vector<ExpressionDef> defs;
  for (size_t i = 0; i < cases.size(); ++i) defs.push_back({OutputName(i), cases[i].first});
  auto set = CompileOrFail(defs, space);
  ASSERT_NE(set, nullptr);
  ExpressionEvaluator evaluator(set, 1);
  evaluator.input(space.Find("x"))[0] = 2.0f;
  evaluator.Evaluate(1);
  for (size_t i = 0; i < cases.size(); ++i) {
    EXPECT_NEAR(evaluator.output(space.Find(OutputName(i)))[0], cases[i].second, 1e-6)
        << cases[i].first;
  }
}

TEST(ExpressionSet, JawOpensFromJawRotation) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({{"jawOpen", "jaw.rotX / 25", 0.0f, 1.0f}}, space);
  ASSERT_NE(set, nullptr);
  EXPECT_FLOAT_EQ(EvaluateOne(set, space, {{"jaw.rotX", 0.0f}}, "jawOpen"), 0.0f);
  EXPECT_FLOAT_EQ(EvaluateOne(set, space, {{"jaw.rotX", 12.5f}}, "jawOpen"), 0.5f);
  EXPECT_FLOAT_EQ(EvaluateOne(set, space, {{"jaw.rotX", 40.0f}}, "jawOpen"), 1.0f);
  EXPECT_FLOAT_EQ(EvaluateOne(set, space, {{"jaw.rotX", -5.0f}}, "jawOpen"), 0.0f);
}

TEST(ExpressionSet, DocumentedExamplesGiveTheirValues) {
  // docs/expressions.md, section Examples.
  const ExpressionChannelSpace space = MakeSpace();
  auto corrective =
      CompileOrFail({{"leftBiceps.sy",
                      "leftLowerArm.rotX > 90 ? lerp(1, 1.2, (leftLowerArm.rotX - 90) / 60) : 1"}},
                    space);
  ASSERT_NE(corrective, nullptr);
  EXPECT_FLOAT_EQ(EvaluateOne(corrective, space, {{"leftLowerArm.rotX", 45.0f}}, "leftBiceps.sy"),
                  1.0f);
  EXPECT_FLOAT_EQ(EvaluateOne(corrective, space, {{"leftLowerArm.rotX", 120.0f}}, "leftBiceps.sy"),
                  1.1f);

  auto chest = CompileOrFail({{"chest.ty", "0.004 * breath.lung"}}, space);
  ASSERT_NE(chest, nullptr);
  EXPECT_FLOAT_EQ(EvaluateOne(chest, space, {{"breath.lung", 0.5f}}, "chest.ty"), 0.002f);

  auto sway = CompileOrFail({{"head.rotZ", "2 * sind(30 * time)"}}, space);
  ASSERT_NE(sway, nullptr);
  EXPECT_NEAR(EvaluateOne(sway, space, {{"time", 3.0f}}, "head.rotZ"), 2.0f, 1e-6f);
  EXPECT_NEAR(EvaluateOne(sway, space, {{"time", 6.0f}}, "head.rotZ"), 0.0f, 1e-6f);

  auto eased = CompileOrFail({{"jawOpen", "smoothstep(0, 25, jaw.rotX)"}}, space);
  ASSERT_NE(eased, nullptr);
  EXPECT_FLOAT_EQ(EvaluateOne(eased, space, {{"jaw.rotX", 12.5f}}, "jawOpen"), 0.5f);
  EXPECT_FLOAT_EQ(EvaluateOne(eased, space, {{"jaw.rotX", 30.0f}}, "jawOpen"), 1.0f);
}

TEST(ExpressionSet, DocumentedJsonLoads) {
  const ExpressionChannelSpace space = MakeSpace();
  ExpressionError error;
  auto set = ExpressionSet::CompileJson(R"js({
  "expressions": [
    {"output": "leftBiceps.scale", "expression": "leftLowerArm.rotX / 240 + 1",
     "min": 1, "max": 1.5},
    {"output": "jawOpen", "expression": "smoothstep(0, 25, jaw.rotX)"}
  ]
})js",
                                        space, &error);
  ASSERT_NE(set, nullptr) << error.ToString();
  EXPECT_EQ(set->size(), 2u);
}

TEST(ExpressionEvaluator, NaNInputGivesClampedFiniteOutput) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({kBiceps, {"y", "sqrt(-x)"}}, space);
  ASSERT_NE(set, nullptr);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float biceps =
      EvaluateOne(set, space, {{"leftLowerArm.rotX", nan}, {"x", 1.0f}}, "leftBiceps.scale");
  EXPECT_EQ(biceps, 1.0f);  // NaN -> 0, clamped to min 1
  EXPECT_EQ(EvaluateOne(set, space, {{"leftLowerArm.rotX", 0.0f}, {"x", 1.0f}}, "y"), 0.0f);
  const float inf = std::numeric_limits<float>::infinity();
  const float huge = EvaluateOne(set, space, {{"leftLowerArm.rotX", 0.0f}, {"x", -inf}}, "y");
  EXPECT_TRUE(std::isfinite(huge));  // +inf clamped to the default max
}

TEST(ExpressionSet, LoadsJson) {
  const ExpressionChannelSpace space = MakeSpace();
  ExpressionError error;
  auto set = ExpressionSet::CompileJson(R"js({"expressions": [
      {"output": "leftBiceps.scale", "expression": "leftLowerArm.rotX / 240 + 1",
       "min": 1, "max": 1.5},
      {"output": "jawOpen", "expression": "clamp(jaw.rotX / 25, 0, 1)"}
  ]})js",
                                        space, &error);
  ASSERT_NE(set, nullptr) << error.ToString();
  EXPECT_EQ(set->size(), 2u);
  EXPECT_NEAR(EvaluateOne(set, space, {{"leftLowerArm.rotX", 200.0f}, {"jaw.rotX", 5.0f}},
                          "leftBiceps.scale"),
              1.5f, 1e-6f);
  EXPECT_NEAR(
      EvaluateOne(set, space, {{"leftLowerArm.rotX", 60.0f}, {"jaw.rotX", 5.0f}}, "jawOpen"), 0.2f,
      1e-6f);
}

TEST(ExpressionSet, JsonRefusesUnknownTopLevelKey) {
  const ExpressionChannelSpace space = MakeSpace();
  ExpressionError error;
  EXPECT_EQ(ExpressionSet::CompileJson(R"js({"expressions": [], "version": 2})js", space, &error),
            nullptr);
  EXPECT_EQ(error.index, -1);
  EXPECT_NE(error.message.find("'version'"), std::string::npos) << error.message;
}

TEST(ExpressionSet, JsonRefusesUnknownEntryKeyNamingEntry) {
  const ExpressionChannelSpace space = MakeSpace();
  ExpressionError error;
  EXPECT_EQ(ExpressionSet::CompileJson(
                R"js({"expressions": [{"output": "y", "expression": "x"},
                                    {"output": "jawOpen", "expression": "x", "maximum": 1}]})js",
                space, &error),
            nullptr);
  EXPECT_EQ(error.index, 1);
  EXPECT_NE(error.message.find("'maximum'"), std::string::npos) << error.message;
}

TEST(ExpressionSet, JsonRefusesMissingFieldsAndWrongTypes) {
  const ExpressionChannelSpace space = MakeSpace();
  ExpressionError error;
  EXPECT_EQ(
      ExpressionSet::CompileJson(R"js({"expressions": [{"expression": "x"}]})js", space, &error),
      nullptr);
  EXPECT_NE(error.message.find("missing \"output\""), std::string::npos) << error.message;
  EXPECT_EQ(ExpressionSet::CompileJson(R"js({"expressions": [{"output": "y"}]})js", space, &error),
            nullptr);
  EXPECT_NE(error.message.find("missing \"expression\""), std::string::npos) << error.message;
  EXPECT_EQ(ExpressionSet::CompileJson(
                R"js({"expressions": [{"output": "y", "expression": "x", "min": "low"}]})js", space,
                &error),
            nullptr);
  EXPECT_NE(error.message.find("'min' must be a number"), std::string::npos) << error.message;
  EXPECT_EQ(ExpressionSet::CompileJson(R"js({"expressions": {}})js", space, &error), nullptr);
  EXPECT_EQ(ExpressionSet::CompileJson(R"js([1, 2])js", space, &error), nullptr);
}

TEST(ExpressionSet, JsonPassesExpressionErrorsThroughWithEntryIndex) {
  const ExpressionChannelSpace space = MakeSpace();
  ExpressionError error;
  EXPECT_EQ(ExpressionSet::CompileJson(
                R"js({"expressions": [{"output": "y", "expression": "x"},
                                    {"output": "jawOpen", "expression": "x * * 2"}]})js",
                space, &error),
            nullptr);
  EXPECT_EQ(error.index, 1);
  EXPECT_EQ(error.position, 4);
}

TEST(ExpressionSet, JsonSyntaxErrorGivesBytePosition) {
  const ExpressionChannelSpace space = MakeSpace();
  const std::string text = R"js({"expressions": [ } ])js";
  ExpressionError error;
  EXPECT_EQ(ExpressionSet::CompileJson(text, space, &error), nullptr);
  EXPECT_EQ(error.index, -1);
  EXPECT_EQ(error.position, static_cast<int32_t>(text.find('}'))) << error.message;
  EXPECT_NE(error.message.find("JSON"), std::string::npos) << error.message;
}

// Fills character i of every input with a value of its own, evaluates `frames` times.
std::vector<float> RunFrames(const std::shared_ptr<const ExpressionSet>& set, size_t count,
                             int frames) {
  ExpressionEvaluator evaluator(set, count);
  std::vector<float> results;
  for (int frame = 0; frame < frames; ++frame) {
    for (int32_t id : set->inputs()) {
      std::span<double> in = evaluator.input(id);
      for (size_t i = 0; i < count; ++i)
        in[i] = std::sin(0.01f * static_cast<float>(i) + 0.1f * static_cast<float>(frame) +
                         static_cast<float>(id)) *
                90.0f;
    }
    evaluator.Evaluate(count);
    for (int32_t id : set->outputs()) {
      std::span<const float> out = evaluator.output(id);
      results.insert(results.end(), out.begin(), out.end());
    }
  }
  return results;
}

TEST(ExpressionEvaluator, TwoEvaluatorsOnTwoThreadsAgreeBitForBit) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({kBiceps,
                            {"jawOpen", "smoothstep(0, 25, jaw.rotX)"},
                            {"y", "leftBiceps.scale * sind(x) + jawOpen"}},
                           space);
  ASSERT_NE(set, nullptr);
  std::vector<float> a, b;
  std::thread ta([&] { a = RunFrames(set, 1000, 50); });
  std::thread tb([&] { b = RunFrames(set, 1000, 50); });
  ta.join();
  tb.join();
  const std::vector<float> serial = RunFrames(set, 1000, 50);
  ASSERT_EQ(a.size(), serial.size());
  ASSERT_EQ(b.size(), serial.size());
  EXPECT_EQ(std::memcmp(a.data(), serial.data(), a.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(b.data(), serial.data(), b.size() * sizeof(float)), 0);
}

TEST(ExpressionEvaluator, EvaluateDoesNotAllocate) {
  const ExpressionChannelSpace space = MakeSpace();
  auto set = CompileOrFail({kBiceps,
                            {"jawOpen", "x > 0 ? smoothstep(0, 25, jaw.rotX) : 0"},
                            {"y", "lerp(leftBiceps.scale, jawOpen, 0.5) + max(x, 1, 2)"},
                            {"b.scale", "x"}},
                           space);
  ASSERT_NE(set, nullptr);
  ExpressionEvaluator evaluator(set, 256);
  for (int32_t id : set->inputs())
    for (double& v : evaluator.input(id)) v = 10.0;
  {
    test::CountAllocations counter;
    evaluator.Evaluate(256);
    evaluator.Evaluate(256);
    EXPECT_EQ(counter.count(), 0u);
  }

  // The counter does count: a compile allocates.
  {
    test::CountAllocations counter;
    auto again = ExpressionSet::Compile(std::vector<ExpressionDef>{kBiceps}, space, nullptr);
    EXPECT_GT(counter.count(), 0u);
  }
}

}  // namespace
}  // namespace enliven::animation
