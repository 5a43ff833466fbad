// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Records a character driven through the public C API into a CharacterTrace, as a scenario
// run does: what the API returned each frame (weights, LOCAL bone poses, the gaze) and what
// the test told the character (its inputs). The measure tests then check the measures on
// real Enliven output.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "enliven/enliven.h"
#include "trace.h"

namespace enliven::scenario::test {

class LiveTrace {
 public:
  LiveTrace(enl_context* context, enl_rig rig, enl_character character, std::string id = "c")
      : context_(context), character_(character) {
    trace_.id = std::move(id);
    std::string error;
    EXPECT_TRUE(ReadRigInfo(context, rig, character, &trace_.rig, &error)) << error;
    EXPECT_EQ(enl_context_get_gaze_desc(context, &trace_.gaze_desc), ENL_OK);
    Capture(0.0f);
  }

  void SetState(int32_t state, float value) {
    ASSERT_EQ(enl_character_set_state(context_, character_, state, value), ENL_OK) << enl_last_error();
    inputs_.SetState(state, value);
  }
  void SetEmotion(int32_t emotion, float value) {
    ASSERT_EQ(enl_character_set_emotion(context_, character_, emotion, value), ENL_OK);
    inputs_.emotion[emotion] = value;
  }
  void SetTarget(const float position[3]) {
    ASSERT_EQ(enl_character_set_attention_target(context_, character_, position), ENL_OK);
    inputs_.has_target = true;
    for (int k = 0; k < 3; ++k) inputs_.target[k] = position[k];
  }
  void ClearTarget() {
    ASSERT_EQ(enl_character_clear_attention_target(context_, character_), ENL_OK);
    inputs_.has_target = false;
  }

  /// Updates the character `seconds` long at `fps`, recording every frame.
  void Run(double seconds, double fps) {
    const int frames = static_cast<int>(std::lround(seconds * fps));
    const auto dt = static_cast<float>(1.0 / fps);
    for (int i = 0; i < frames; ++i) {
      ASSERT_EQ(enl_character_update(context_, character_, dt), ENL_OK) << enl_last_error();
      Capture(dt);
    }
  }

  /// Where the eyes are now (enl_gaze_state origin): to place targets relative to them.
  void EyeOrigin(float out[3]) const {
    enl_gaze_state g{};
    EXPECT_EQ(enl_character_get_gaze(context_, character_, &g), ENL_OK);
    for (int k = 0; k < 3; ++k) out[k] = g.origin[k];
  }

  const CharacterTrace& trace() const { return trace_; }
  double time() const { return trace_.frames.back().time; }

 private:
  // As the runner records a frame (CaptureFrame), with what the test told the character.
  void Capture(float dt) {
    Frame f;
    std::string error;
    EXPECT_TRUE(CaptureFrame(context_, character_, trace_.rig, &f, &error)) << error;
    f.dt = dt;
    f.inputs = inputs_;
    trace_.frames.push_back(std::move(f));
  }

  enl_context* context_;
  enl_character character_;
  FrameInputs inputs_;
  CharacterTrace trace_;
};

}  // namespace enliven::scenario::test
