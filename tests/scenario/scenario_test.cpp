// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The scenario format and runner: positioned errors, every suite file parses, the runner
// plays the timeline as written (measured from what it recorded through the C API), and
// expectations fail when what they measure is not there.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "expectations.h"
#include "runner.h"
#include "scenario.h"
#include "scenario/test_files.h"

namespace enliven::scenario {
namespace {

using test::ReadAll;

Scenario Parse(const std::string& text, ScenarioError* error, bool* ok,
               const std::string& file = "dir/s.json") {
  Scenario s;
  *ok = ParseScenario(text, file, ParseOptions{"/assets"}, &s, error);
  return s;
}

Scenario MustParse(const std::string& text) {
  ScenarioError error;
  bool ok = false;
  Scenario s = Parse(text, &error, &ok);
  EXPECT_TRUE(ok) << FormatScenarioError(error);
  return s;
}

ScenarioError MustFail(const std::string& text) {
  ScenarioError error;
  bool ok = true;
  Parse(text, &error, &ok);
  EXPECT_FALSE(ok) << text;
  return error;
}

TEST(ScenarioFormat, ReadsWhatTheFileSays) {
  const Scenario s = MustParse(R"({
    // comments are allowed
    "about": "a test", "duration": 12.5, "fps": 30,
    "hitches": [{"at": 3, "dt": 1.5}],
    "gaze": {"head_yaw_limit_deg": 45},
    "profiles": {"p": "profiles/p.json"},
    "characters": [
      {"id": "a", "seed": 3, "position": [1, 0, 2], "yaw_deg": 90, "profile": "p"},
      {"id": "b", "model": "${ENLIVEN_ASSETS}/Robot/robot.glb", "mapping": "m.json"}],
    "timeline": [
      {"at": 5, "who": "a", "target": {"path": [[0, 0, 1, 2], [1, 1, 1, 2]], "loop": true}},
      {"at": 1, "who": "*", "state": {"fatigue": 0.5, "pleasure": -0.2}},
      {"at": 2, "who": "b", "wink": {"eye": "right", "hold_s": 0.5}},
      {"at": 3, "who": "a", "bones": {"leftLowerArm": {"rotation_deg": [90, 0, 0]}}, "space": "local"}],
    "expect": [
      {"who": "*", "from": 2, "to": 10, "measure": "blinks_per_minute", "min": 8, "max": 21},
      {"who": "a", "measure": "weight", "channel": "jawOpen", "stat": "max", "max": 0.1,
       "relative_to": {"who": "b", "from": 0, "to": 2}, "compare": "difference"},
      {"who": "b", "invariant": "no_nan"}]
  })");
  EXPECT_EQ(s.about, "a test");
  EXPECT_EQ(s.duration, 12.5);
  EXPECT_EQ(s.fps, 30);
  ASSERT_EQ(s.hitches.size(), 1u);
  EXPECT_FLOAT_EQ(s.hitches[0].dt, 1.5f);
  ASSERT_TRUE(s.gaze);
  EXPECT_EQ(s.gaze->head_yaw_limit_deg, 45.0f);
  EXPECT_EQ(s.gaze->eye_yaw_limit_deg, 35.0f) << "unnamed fields keep their defaults";
  ASSERT_EQ(s.profiles.size(), 1u);
  EXPECT_EQ(s.profiles[0].second.path, "dir/profiles/p.json") << "relative to the scenario";
  ASSERT_EQ(s.characters.size(), 2u);
  EXPECT_EQ(s.characters[0].model, "builtin");
  EXPECT_EQ(s.characters[0].position[2], 2.0f);
  EXPECT_EQ(s.characters[1].model, "/assets/Robot/robot.glb");
  EXPECT_EQ(s.characters[1].mapping, "dir/m.json");
  EXPECT_TRUE(s.needs_assets);
  // The timeline is sorted by time; "*" names every character.
  ASSERT_EQ(s.timeline.size(), 4u);
  EXPECT_EQ(s.timeline[0].kind, Event::Kind::kState);
  EXPECT_EQ(s.timeline[0].who.size(), 2u);
  EXPECT_EQ(s.timeline[1].kind, Event::Kind::kWink);
  EXPECT_EQ(s.timeline[1].mode, ENL_EYE_RIGHT);
  EXPECT_EQ(s.timeline[2].kind, Event::Kind::kBones);
  EXPECT_EQ(s.timeline[2].space, ENL_BONE_SPACE_LOCAL);
  // 90 degrees about X.
  EXPECT_NEAR(s.timeline[2].bones[0].rotation[0], std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(s.timeline[2].bones[0].rotation[3], std::sqrt(0.5f), 1e-6f);
  EXPECT_EQ(s.timeline[3].kind, Event::Kind::kTarget);
  EXPECT_TRUE(s.timeline[3].loop);
  EXPECT_EQ(s.timeline[3].path.size(), 2u);
  // "who": "*" makes one expectation per character.
  ASSERT_EQ(s.expectations.size(), 4u);
  EXPECT_EQ(s.expectations[1].who, "b");
  EXPECT_TRUE(s.expectations[2].relative);
  EXPECT_FALSE(s.expectations[2].ratio);
  EXPECT_EQ(s.expectations[2].relative_who, "b");
  EXPECT_EQ(s.expectations[2].relative_window.to, 2.0);
  EXPECT_TRUE(s.expectations[3].invariant);
}

TEST(ScenarioFormat, ErrorsNameLineColumnAndKey) {
  struct Case {
    const char* text;
    int line, column;
    const char* key;
    const char* message;
  };
  const Case cases[] = {
      {"{\"duration\": 5,\n \"characters\": [{\"id\": \"a\"}],\n \"timeline\": [{\"at\": 1, \"emotion\": {\"joyy\": 1}}]}",
       3, 37, "/timeline/0/emotion/joyy", "unknown emotion"},
      {"{\"duration\": 5, \"characters\": [{\"id\": \"a\"}], \"expect\": [{\"measure\": \"blinkz\", \"min\": 1}]}", 1, 58,
       "/expect/0/measure", "unknown measure"},
      {"{\"duration\": 5,\n  \"characters\": [{\"id\": \"a\", \"colour\": 1}]}", 2, 30, "/characters/0/colour",
       "unknown key"},
      {"{\"duration\": 5, \"characters\": [{\"id\": \"a\"}],\n \"timeline\": [{\"at\": 9, \"blink\": true}]}", 2, 16,
       "/timeline/0/at", "outside [0, 5]"},
      {"{\"duration\": 5, \"characters\": [{\"id\": \"a\"}, {\"id\": \"b\"}],\n \"timeline\": [{\"at\": 1, \"blink\": true}]}",
       2, 15, "/timeline/0", "say \"who\""},
      {"{\"duration\": 5, \"characters\": [{\"id\": \"a\"}], \"timeline\": [{\"at\": 1, \"who\": \"c\", \"blink\": true}]}",
       1, 69, "/timeline/0/who", "no character \"c\""},
      {"{\"duration\": 5, \"characters\": [{\"id\": \"a\"}], \"expect\": [{\"measure\": \"perclos\"}]}", 1, 57,
       "/expect/0", "needs \"min\", \"max\""},
      {"{\"duration\": 5, \"characters\": [{\"id\": \"a\"}], \"expect\": [{\"measure\": \"weight\", \"max\": 1}]}", 1, 57,
       "/expect/0", "needs \"channel\""},
      {"{\"duration\": 5, \"characters\": [{\"id\": \"a\"}], \"timeline\": [{\"at\": 1, \"blink\": true, \"wink\": \"left\"}]}",
       1, 84, "/timeline/0/wink", "one action per event"},
      {"{\"duration\": 5, \"characters\": [{\"id\": \"a\"}, {\"id\": \"a\"}]}", 1, 46, "/characters/1/id",
       "given twice"},
      {"{\"duration\": 5, \"duration\": 6, \"characters\": [{\"id\": \"a\"}]}", 1, 17, "/duration", "key given twice"},
      {"{\"duration\": 5,\n \"characters\": [{\"id\": \"a\",}]}", 2, 28, "/characters/0", "JSON syntax error"},
      {"{\"characters\": [{\"id\": \"a\"}]}", 1, 1, "", "needs \"duration\""},
      // A number past a double's range: nlohmann gives no position, the error still has one.
      {"{\"characters\": [{\"id\": \"a\"}],\n \"duration\": 1e999}", 2, 14, "/duration",
       "JSON number out of range"},
  };
  for (const Case& c : cases) {
    const ScenarioError e = MustFail(c.text);
    EXPECT_EQ(e.file, "dir/s.json");
    EXPECT_EQ(e.line, c.line) << c.text << "\n" << FormatScenarioError(e);
    EXPECT_EQ(e.column, c.column) << c.text << "\n" << FormatScenarioError(e);
    EXPECT_EQ(e.key, c.key) << FormatScenarioError(e);
    EXPECT_NE(e.message.find(c.message), std::string::npos) << FormatScenarioError(e);
  }
}

// A crowd's groups by id prefix, and the awareness radius of a moving target.
TEST(ScenarioFormat, WhoPrefixesAndWithinRadius) {
  const Scenario s = MustParse(R"({"duration": 5,
    "characters": [{"id": "near_1"}, {"id": "near_2"}, {"id": "far_1"}],
    "timeline": [
      {"at": 1, "who": "near_*", "target": {"character": "far_1", "within": 4.5}},
      {"at": 1, "who": ["far_*", "near_1"], "blink": true}],
    "expect": [{"who": "near_*", "measure": "blinks_per_minute", "min": 1}]})");
  ASSERT_EQ(s.timeline.size(), 2u);
  EXPECT_EQ(s.timeline[0].who, (std::vector<std::string>{"near_1", "near_2"}));
  EXPECT_FLOAT_EQ(s.timeline[0].within, 4.5f);
  EXPECT_EQ(s.timeline[1].who, (std::vector<std::string>{"far_1", "near_1"}));
  ASSERT_EQ(s.expectations.size(), 2u) << "one per character the prefix names";
  EXPECT_EQ(s.expectations[1].who, "near_2");

  const char* two = R"({"duration": 5, "characters": [{"id": "a"}, {"id": "b"}],)";
  struct Case {
    std::string text;
    const char* key;
    const char* message;
  };
  const Case cases[] = {
      {std::string(two) + R"( "timeline": [{"at": 1, "who": "c_*", "blink": true}]})",
       "/timeline/0/who", "no character id starts with \"c_\""},
      {std::string(two) + R"( "timeline": [{"at": 1, "who": ["a", "z*"], "blink": true}]})",
       "/timeline/0/who/1", "no character id starts with \"z\""},
      {std::string(two) + R"( "timeline": [{"at": 1, "who": "a", "target": {"character": "b", "within": 0}}]})",
       "/timeline/0/target/within", "outside"},
      {std::string(two) + R"( "timeline": [{"at": 1, "who": "a", "target": {"distance": 2, "within": 3}}]})",
       "/timeline/0/target", "takes no path, character or within"},
      {R"({"duration": 5, "characters": [{"id": "a*"}]})", "/characters/0/id", "may not hold *"},
  };
  for (const Case& c : cases) {
    const ScenarioError e = MustFail(c.text);
    EXPECT_EQ(e.key, c.key) << FormatScenarioError(e);
    EXPECT_NE(e.message.find(c.message), std::string::npos) << FormatScenarioError(e);
    EXPECT_GT(e.line, 0);
  }
}

TEST(ScenarioFormat, AFolderOrAMissingFileIsAClearError) {
  Scenario s;
  ScenarioError e;
  EXPECT_FALSE(LoadScenarioFile(ENLIVEN_SOURCE_DIR "/tests/scenarios", {}, &s, &e));
  EXPECT_NE(e.message.find("is a directory"), std::string::npos) << e.message;
  EXPECT_FALSE(LoadScenarioFile(ENLIVEN_SOURCE_DIR "/tests/scenarios/no_such.json", {}, &s, &e));
  EXPECT_NE(e.message.find("cannot be read"), std::string::npos) << e.message;
}

// Every scenario of the suite parses, says where its figures come from, has a check and is
// listed in docs/scenarios.md.
TEST(ScenarioFormat, EverySuiteFileParses) {
  const std::string doc = ReadAll(ENLIVEN_SOURCE_DIR "/docs/scenarios.md");
  ASSERT_FALSE(doc.empty());
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ENLIVEN_SOURCE_DIR "/tests/scenarios")) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    Scenario s;
    ScenarioError e;
    ASSERT_TRUE(LoadScenarioFile(entry.path().string(), ParseOptions{"/assets"}, &s, &e))
        << FormatScenarioError(e);
    EXPECT_FALSE(s.about.empty()) << entry.path();
    EXPECT_FALSE(s.expectations.empty()) << entry.path();
    std::string quoted = "`";
    quoted.append(entry.path().filename().string()).append("`");
    EXPECT_NE(doc.find(quoted), std::string::npos)
        << entry.path() << " is not in docs/scenarios.md's suite table";
  }
  EXPECT_GE(files, 30);
}

// Every demo scene parses, has expectations, holds several characters and is in
// docs/scenarios.md's "Scenes" table.
TEST(ScenarioFormat, EveryDemoSceneParses) {
  const std::string doc = ReadAll(ENLIVEN_SOURCE_DIR "/docs/scenarios.md");
  const size_t scenes = doc.find("## Scenes");
  ASSERT_NE(scenes, std::string::npos);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ENLIVEN_SOURCE_DIR "/demos/scenes")) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    Scenario s;
    ScenarioError e;
    ASSERT_TRUE(LoadScenarioFile(entry.path().string(), ParseOptions{"/assets"}, &s, &e))
        << FormatScenarioError(e);
    EXPECT_FALSE(s.expectations.empty()) << entry.path();
    EXPECT_GE(s.characters.size(), 3u) << entry.path();
    // (append, not "`" + string: GCC 12's -Wrestrict misfires on the latter)
    const std::string quoted = std::string("`").append(entry.path().filename().string()).append("`");
    EXPECT_NE(doc.find(quoted, scenes), std::string::npos)
        << entry.path() << " is not in docs/scenarios.md's Scenes table";
  }
  EXPECT_GE(files, 3);
}

// docs/scenarios.md's tables are `enliven scenario --list-measures`: every measure and
// invariant the parser knows is documented there.
TEST(ScenarioFormat, EveryMeasureIsDocumented) {
  const std::string doc = ReadAll(ENLIVEN_SOURCE_DIR "/docs/scenarios.md");
  for (const MeasureInfo& m : MeasureNames())
    EXPECT_NE(doc.find(std::string("| `").append(m.name).append("` |")), std::string::npos) << m.name;
  for (const InvariantInfo& i : InvariantNames())
    EXPECT_NE(doc.find(std::string("| `").append(i.name).append("` |")), std::string::npos) << i.name;
}

RunResult MustRun(const Scenario& s) {
  RunResult run;
  std::string error;
  EXPECT_TRUE(RunScenario(s, {}, &run, &error)) << error;
  return run;
}

TEST(ScenarioRunner, PlaysFrameTimesAndHitchesAsWritten) {
  const Scenario s = MustParse(R"({"duration": 1, "dt": [0.01, 0.03], "hitches": [{"at": 0.5, "dt": 0.25}],
    "characters": [{"id": "a"}]})");
  const RunResult run = MustRun(s);
  const auto& frames = run.trace.characters.at(0).frames;
  ASSERT_GT(frames.size(), 10u);
  EXPECT_EQ(frames[0].dt, 0.0f) << "frame 0 is the pose before the first update";
  EXPECT_FLOAT_EQ(frames[1].dt, 0.01f);
  EXPECT_FLOAT_EQ(frames[2].dt, 0.03f);
  int hitches = 0;
  for (const Frame& f : frames) hitches += f.dt == 0.25f;
  EXPECT_EQ(hitches, 1);
  EXPECT_GE(frames.back().time, 1.0 - 1e-6);
  EXPECT_LT(frames.back().time, 1.0 + 0.25);
  // The time the C API reports is the sum of the dts.
  double sum = 0;
  for (const Frame& f : frames) sum += f.dt;
  EXPECT_NEAR(frames.back().time, sum, 1e-5);
}

TEST(ScenarioRunner, TargetsFollowTheirPathAndTheOtherCharactersEyes) {
  const Scenario s = MustParse(R"({"duration": 3, "fps": 50,
    "characters": [{"id": "a"}, {"id": "b", "position": [0, 0, 2], "yaw_deg": 180}],
    "timeline": [
      {"at": 1, "who": "a", "target": {"path": [[0, 0, 1.6, 1], [1, 2, 1.6, 1]]}},
      {"at": 1, "who": "b", "target": {"character": "a"}},
      {"at": 2.5, "who": "a", "target": null}]})");
  const RunResult run = MustRun(s);
  EXPECT_TRUE(run.event_failures.empty());
  const auto& a = run.trace.characters.at(0).frames;
  const auto& b = run.trace.characters.at(1).frames;
  for (size_t k = 0; k < a.size(); ++k) {
    const double t = a[k].time - a[k].dt;  // the target was set before this frame's update
    // Events happen at the first frame starting within 0.1 ms of their time (runner.cpp).
    if (t < 1.0 - 1e-4) {
      EXPECT_FALSE(a[k].inputs.has_target) << t;
    } else if (t < 2.0) {
      ASSERT_TRUE(a[k].inputs.has_target) << t;
      EXPECT_NEAR(a[k].inputs.target[0], 2.0 * (t - 1.0), 1e-4) << t;
    } else if (t >= 2.5 + 1e-4) {
      EXPECT_FALSE(a[k].inputs.has_target) << t;
    }
    if (k > 0 && t >= 1.0 - 1e-4) {
      // b looks at where a's eyes were reported the frame before.
      ASSERT_TRUE(b[k].inputs.has_target);
      for (int j = 0; j < 3; ++j) EXPECT_EQ(b[k].inputs.target[j], a[k - 1].gaze.origin[j]);
    }
  }
}

// "within": the target is set only while it is within the radius of the character's eyes
// (as the C API reported them), and the head turns only then.
TEST(ScenarioRunner, AWithinTargetIsAttendedOnlyInsideItsRadius) {
  const Scenario s = MustParse(R"({"duration": 12, "fps": 30,
    "characters": [{"id": "a", "seed": 9}],
    "timeline": [{"at": 0, "target": {"path": [[0, 10, 1.6, 1], [10, -10, 1.6, 1]], "within": 3}}]})");
  const RunResult run = MustRun(s);
  EXPECT_TRUE(run.event_failures.empty());
  const auto& frames = run.trace.characters.at(0).frames;
  int inside = 0, outside = 0;
  for (size_t k = 1; k < frames.size(); ++k) {
    const float* eyes = frames[k - 1].gaze.origin;
    const double t = frames[k].time - frames[k].dt;
    const double x = 10.0 - 2.0 * t;  // the path where this frame's update began
    const double d = std::hypot(x - eyes[0], 1.6 - eyes[1], 1.0 - eyes[2]);
    if (std::abs(d - 3.0) < 0.1) continue;  // the frame rounding at the edge
    EXPECT_EQ(frames[k].inputs.has_target, d < 3.0) << "t " << t << " d " << d;
    (d < 3.0 ? inside : outside)++;
  }
  EXPECT_GT(inside, 60);
  EXPECT_GT(outside, 150);
}

TEST(ScenarioRunner, RefusedEventsAndWrongReloadOutcomesAreFailures) {
  const Scenario s = MustParse(R"({"duration": 1,
    "profiles": {"p": {"enliven_profile": 1}},
    "characters": [{"id": "a", "profile": "p"}],
    "timeline": [
      {"at": 0.1, "bones": {"noSuchBone": {"rotation_deg": [10, 0, 0]}}},
      {"at": 0.2, "reload_profile": "p", "json": {"enliven_profile": 1}, "expect_error": true},
      {"at": 0.3, "reload_profile": "p", "json": "{ broken", "expect_error": "no such words"},
      {"at": 0.4, "reload_profile": "p", "json": "{ broken", "expect_error": true},
      {"at": 0.5, "reload_profile": "p", "json": {"enliven_profile": 1}}]})");
  const RunResult run = MustRun(s);
  ASSERT_EQ(run.event_failures.size(), 3u);
  EXPECT_EQ(run.event_failures[0].pointer, "/timeline/0");
  EXPECT_NE(run.event_failures[0].message.find("noSuchBone"), std::string::npos);
  EXPECT_NE(run.event_failures[1].message.find("expected to fail, and it loaded"), std::string::npos);
  EXPECT_NE(run.event_failures[2].message.find("does not say \"no such words\""), std::string::npos);
  const auto results = CheckExpectations(s, run);
  ASSERT_EQ(results.size(), 3u);
  for (const auto& r : results) {
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.line.rfind("FAIL event /timeline/", 0), 0u) << r.line;
  }
}

TEST(ScenarioRunner, AModelThatCannotLoadStopsTheRunWithItsReason) {
  const Scenario s = MustParse(R"({"duration": 1, "characters": [{"id": "a", "model": "no/such/model.glb"}]})");
  RunResult run;
  std::string error;
  EXPECT_FALSE(RunScenario(s, {}, &run, &error));
  EXPECT_NE(error.find("character \"a\""), std::string::npos) << error;
  EXPECT_NE(error.find("no/such/model.glb"), std::string::npos) << error;
}

TEST(ScenarioExpectations, PassAndFailOnWhatWasMeasured) {
  // A rested NPC blinks: "at most 1 blink a minute" fails, "8 or more" passes; relative to
  // itself the ratio is exactly 1.
  const Scenario s = MustParse(R"({"duration": 60, "characters": [{"id": "a", "seed": 4}],
    "expect": [
      {"measure": "blinks_per_minute", "max": 1},
      {"measure": "blinks_per_minute", "min": 8},
      {"measure": "blinks_per_minute", "relative_to": "a", "min": 0.999, "max": 1.001},
      {"from": 10, "to": 20, "measure": "weight", "channel": "nope", "stat": "max", "max": 1}]})");
  const RunResult run = MustRun(s);
  const auto results = CheckExpectations(s, run);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_FALSE(results[0].passed) << results[0].line;
  EXPECT_TRUE(results[0].measured);
  EXPECT_GT(results[0].value, 1.0);
  EXPECT_EQ(results[0].line.rfind("FAIL a blinks_per_minute [0, end s]: ", 0), 0u) << results[0].line;
  EXPECT_NE(results[0].line.find("(expected <= 1)"), std::string::npos) << results[0].line;
  EXPECT_TRUE(results[1].passed) << results[1].line;
  EXPECT_EQ(results[1].value, results[0].value);
  EXPECT_TRUE(results[2].passed) << results[2].line;
  EXPECT_FALSE(results[3].passed);
  EXPECT_NE(results[3].line.find("cannot measure"), std::string::npos) << results[3].line;
}

}  // namespace
}  // namespace enliven::scenario
