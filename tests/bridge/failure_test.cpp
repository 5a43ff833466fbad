// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// No exception crosses the C API: every kind of call is run with its 1st, 2nd, ...
// allocation failing, and must return an error, leave the context as it was and usable,
// and never terminate the process. Two ways to fail: the context's allocator hook returns
// NULL (Enliven's own containers throw std::bad_alloc inside the call), or the global
// operator new throws (anything on the global heap: the built-in mesh, tinygltf, muParser,
// recorders). The global sweep is not run on the JSON readers: nlohmann-json allocates in
// its destructors, where any failure terminates whatever the caller does
// (json_value::destroy); docs/testing.md says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "enliven/enliven.h"
#include "support/allocation_counter.h"
#include "support/assets.h"

namespace enliven::test {
namespace {

// Failing allocation n for n = 1, 2, ... up to 48, then in growing steps: a glTF load makes
// thousands of allocations and each retry parses the file again.
size_t NextN(size_t n) { return n < 48 ? n + 1 : n + n / 6; }

// The hook allocator's own countdown: 0 means never fail.
thread_local size_t t_hook_countdown = 0;
thread_local bool t_hook_failed = false;

void* HookAlloc(size_t size, void*) {
  if (t_hook_countdown != 0 && --t_hook_countdown == 0) {
    t_hook_failed = true;
    return nullptr;
  }
  return std::malloc(size);
}
void HookFree(void* p, void*) { std::free(p); }

enum class Inject { kHooks, kGlobalHeap };

/// Calls `call` with each chosen allocation failing until one run needs fewer allocations
/// than the failing index (it then succeeds). Every failed run must return an error;
/// `check` then verifies that the context is unharmed. Returns the failed runs.
int SweepFailures(Inject inject, const char* what, const std::function<enl_result()>& call,
                  const std::function<void()>& check) {
  int failures = 0;
  for (size_t n = 1; n < 200000; n = NextN(n)) {
    enl_result r;
    bool failed;
    if (inject == Inject::kGlobalHeap) {
      FailAllocation fail(n);
      r = call();
      failed = fail.failed();
    } else {
      t_hook_failed = false;
      t_hook_countdown = n;
      r = call();
      t_hook_countdown = 0;
      failed = t_hook_failed;
    }
    if (!failed) {
      EXPECT_EQ(r, ENL_OK) << what << ": " << enl_last_error();
      return failures;
    }
    ++failures;
    EXPECT_NE(r, ENL_OK) << what << " succeeded although allocation " << n << " failed";
    if (r == ENL_OK) return failures;
    EXPECT_NE(std::string(enl_last_error()), "") << what;
    check();
  }
  ADD_FAILURE() << what << " never succeeded";
  return failures;
}

class Harness {
 public:
  Harness() {
    enl_context_desc desc0{};
    desc0.allocator = {&HookAlloc, &HookFree, nullptr};
    EXPECT_EQ(enl_context_create(&desc0, &context_), ENL_OK);
    EXPECT_EQ(enl_rig_create_builtin(context_, &rig_), ENL_OK);
    enl_character_desc desc{};
    desc.rig = rig_;
    desc.seed = 1;
    EXPECT_EQ(enl_character_create(context_, &desc, &npc_), ENL_OK);
  }
  ~Harness() { enl_context_destroy(context_); }
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  /// The context still updates and its character's pose is finite, and nothing was added.
  void Check(uint32_t characters = 1) const {
    EXPECT_EQ(enl_context_update(context_, 1.0f / 60.0f), ENL_OK);
    uint32_t count = 0;
    EXPECT_EQ(enl_context_get_character_count(context_, &count), ENL_OK);
    EXPECT_EQ(count, characters);
    uint32_t morphs = 0;
    EXPECT_EQ(enl_character_get_morph_count(context_, npc_, &morphs), ENL_OK);
    float w[64];
    ASSERT_LE(morphs, 64u);
    EXPECT_EQ(enl_character_get_morph_weights(context_, npc_, w, morphs), ENL_OK);
    for (uint32_t k = 0; k < morphs; ++k) EXPECT_TRUE(std::isfinite(w[k]));
  }

  enl_context* context() const { return context_; }
  enl_rig rig() const { return rig_; }
  enl_character npc() const { return npc_; }

 private:
  enl_context* context_ = nullptr;
  enl_rig rig_{};
  enl_character npc_{};
};

struct Counting {
  int64_t live = 0, total = 0;
};

// Named for the promise as the header states it: the hooks get back everything they gave,
// and no update or query allocates, counted on the real heap (operator new, which the
// library's containers and the standard library use) as well as in the hooks, so that a
// plain `new` in an update cannot go unseen.
TEST(CApi, AllocatorHooksSeeEveryAllocationAndNoneInUpdate) {
  Counting counts;
  enl_context_desc desc{};
  desc.allocator.alloc = [](size_t n, void* u) {
    auto* c = static_cast<Counting*>(u);
    ++c->live;
    ++c->total;
    return std::malloc(n);
  };
  desc.allocator.free = [](void* p, void* u) {
    --static_cast<Counting*>(u)->live;
    std::free(p);
  };
  desc.allocator.user_data = &counts;
  enl_context* ctx = nullptr;
  ASSERT_EQ(enl_context_create(&desc, &ctx), ENL_OK);
  enl_rig rig{};
  ASSERT_EQ(enl_rig_create_builtin(ctx, &rig), ENL_OK);
  std::vector<enl_character> chars(4);
  for (size_t k = 0; k < chars.size(); ++k) {
    enl_character_desc cd{};
    cd.rig = rig;
    cd.seed = k + 1;
    ASSERT_EQ(enl_character_create(ctx, &cd, &chars[k]), ENL_OK);
  }
  // Give the update every stage: expressions, a target, a mood.
  enl_expression_desc e{};
  e.output = "jawOpen";
  e.expression = "0.2 * breath.lung + 0.1 * sin(time)";
  enl_expressions set{};
  ASSERT_EQ(enl_expressions_create(ctx, &e, 1, &set, nullptr), ENL_OK) << enl_last_error();
  ASSERT_EQ(enl_character_set_expressions(ctx, chars[0], set), ENL_OK);
  const float target[3] = {1.0f, 1.6f, 2.0f};
  ASSERT_EQ(enl_character_set_attention_target(ctx, chars[1], target), ENL_OK);
  ASSERT_EQ(enl_character_set_emotion(ctx, chars[2], ENL_EMOTION_ANGER, 1.0f), ENL_OK);
  uint32_t morphs = 0, bones = 0;
  ASSERT_EQ(enl_rig_get_counts(ctx, rig, &morphs, &bones), ENL_OK);
  std::vector<float> w(morphs);
  std::vector<enl_bone_pose> poses(bones);
  // The bulk calls: a channel map over the whole rig (made here: creating it allocates),
  // a read of every character into rows, a set of every input.
  std::vector<int32_t> all_morphs(morphs), all_bones(bones);
  for (uint32_t k = 0; k < morphs; ++k) all_morphs[k] = static_cast<int32_t>(k);
  for (uint32_t k = 0; k < bones; ++k) all_bones[k] = static_cast<int32_t>(k);
  const enl_channel_map_desc map_desc{rig, all_morphs.data(), morphs, all_bones.data(), bones};
  enl_channel_map map{};
  ASSERT_EQ(enl_channel_map_create(ctx, &map_desc, &map), ENL_OK) << enl_last_error();
  std::vector<float> rows_w(chars.size() * morphs), rows_r(chars.size() * 4 * bones),
      rows_t(chars.size() * 3 * bones), rows_s(chars.size() * 3 * bones);
  std::vector<uint32_t> serials(chars.size(), 0);
  std::vector<uint8_t> dirty(chars.size());
  const enl_pose_read read{chars.data(),   static_cast<uint32_t>(chars.size()),
                           map,            ENL_BONE_SPACE_LOCAL,
                           rows_w.data(),  morphs,
                           rows_r.data(),  4 * bones,
                           rows_t.data(),  3 * bones,
                           rows_s.data(),  3 * bones,
                           serials.data(), dirty.data()};
  std::vector<enl_character_input> inputs(chars.size());
  for (size_t k = 0; k < chars.size(); ++k) {
    inputs[k].character = chars[k];
    inputs[k].flags = ENL_INPUT_STATES | ENL_INPUT_EMOTIONS | ENL_INPUT_TARGET |
                      ENL_INPUT_CONVERSATION | ENL_INPUT_LOD;
    inputs[k].target[1] = 1.6f;
    inputs[k].target[2] = 1.0f;
  }
  enl_rig_info info{};
  enl_binding_entry entry{};
  enl_affect affect{}, targets{};
  enl_affect_desc affect_desc{};
  enl_breathing_state breath{};
  enl_gaze_state gaze{};
  enl_eyelid_state lids{};
  enl_gaze_desc gaze_desc{};
  const char* text = nullptr;
  double t = 0;
  uint32_t n = 0;

  const int64_t hooks_before = counts.total;
  CountAllocations heap;
  for (int i = 0; i < 300; ++i) {
    ASSERT_EQ(enl_context_update(ctx, 0.016f), ENL_OK);
    ASSERT_EQ(enl_character_update(ctx, chars[3], 0.016f), ENL_OK);
    ASSERT_EQ(enl_update_characters(ctx, chars.data(), 2, 0.016f), ENL_OK);
    ASSERT_EQ(enl_context_update_range(ctx, 1, 3, 0.016f), ENL_OK);
    for (enl_character c : chars) {
      ASSERT_EQ(enl_character_get_morph_count(ctx, c, &n), ENL_OK);
      ASSERT_EQ(enl_character_get_morph_name(ctx, c, 0, &text), ENL_OK);
      ASSERT_EQ(enl_character_get_morph_weights(ctx, c, w.data(), morphs), ENL_OK);
      ASSERT_EQ(enl_character_get_bone_count(ctx, c, &n), ENL_OK);
      ASSERT_EQ(enl_character_get_bone_name(ctx, c, 0, &text), ENL_OK);
      ASSERT_EQ(enl_character_get_bone_poses(ctx, c, ENL_BONE_SPACE_LOCAL, poses.data(), bones),
                ENL_OK);
      ASSERT_EQ(enl_character_get_bone_poses(ctx, c, ENL_BONE_SPACE_OFFSET, poses.data(), bones),
                ENL_OK);
      ASSERT_EQ(enl_character_get_time(ctx, c, &t), ENL_OK);
      ASSERT_EQ(enl_character_get_affect(ctx, c, &affect, &targets), ENL_OK);
      ASSERT_EQ(enl_character_get_breathing(ctx, c, &breath), ENL_OK);
      ASSERT_EQ(enl_character_get_gaze(ctx, c, &gaze), ENL_OK);
      ASSERT_EQ(enl_character_get_eyelids(ctx, c, &lids), ENL_OK);
    }
    ASSERT_EQ(enl_context_get_character_count(ctx, &n), ENL_OK);
    ASSERT_EQ(enl_context_get_affect_desc(ctx, &affect_desc), ENL_OK);
    ASSERT_EQ(enl_context_get_gaze_desc(ctx, &gaze_desc), ENL_OK);
    ASSERT_EQ(enl_rig_get_counts(ctx, rig, &morphs, &bones), ENL_OK);
    ASSERT_EQ(enl_rig_get_info(ctx, rig, &info), ENL_OK);
    ASSERT_EQ(enl_rig_get_binding_entry(ctx, rig, 0, &entry), ENL_OK);
    ASSERT_EQ(enl_rig_get_binding_report(ctx, rig, &text), ENL_OK);
    ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
    ASSERT_EQ(enl_set_character_inputs(ctx, inputs.data(), static_cast<uint32_t>(inputs.size())),
              ENL_OK);
  }
  EXPECT_EQ(heap.count(), 0u) << "operator new ran during updates or queries";
  EXPECT_EQ(counts.total, hooks_before) << "the hooks were called during updates or queries";
  ASSERT_EQ(enl_expressions_destroy(ctx, set), ENL_OK);
  enl_context_destroy(ctx);  // with the channel map: the context frees it
  EXPECT_EQ(counts.live, 0);  // everything given back
}

TEST(CApiFailure, ContextAndBuiltInRigCreationSurviveEveryAllocationFailure) {
  for (Inject inject : {Inject::kHooks, Inject::kGlobalHeap}) {
    EXPECT_GT(SweepFailures(
                  inject, "enl_context_create",
                  [] {
                    enl_context_desc desc{};
                    desc.allocator = {&HookAlloc, &HookFree, nullptr};
                    enl_context* c = nullptr;
                    const enl_result r = enl_context_create(&desc, &c);
                    enl_context_destroy(c);
                    return r;
                  },
                  [] {}),
              0);
    Harness h;
    EXPECT_GT(SweepFailures(
                  inject, "enl_rig_create_builtin",
                  [&] {
                    enl_rig rig{};
                    const enl_result r = enl_rig_create_builtin(h.context(), &rig);
                    if (r == ENL_OK) enl_rig_destroy(h.context(), rig);
                    return r;
                  },
                  [&] { h.Check(); }),
              0);
  }
}

TEST(CApiFailure, CharactersSurviveEveryAllocationFailure) {
  Harness h;
  EXPECT_GT(SweepFailures(
                Inject::kHooks, "enl_character_create",
                [&] {
                  enl_character_desc desc{};
                  desc.rig = h.rig();
                  enl_character c{};
                  const enl_result r = enl_character_create(h.context(), &desc, &c);
                  if (r == ENL_OK) enl_character_destroy(h.context(), c);
                  return r;
                },
                [&] { h.Check(); }),
            0);
  EXPECT_GT(SweepFailures(
                Inject::kHooks, "enl_character_set_profile_override",
                [&] {
                  const enl_result r = enl_character_set_profile_override(
                      h.context(), h.npc(), "eyelid_baseline", 0.1f);
                  if (r == ENL_OK) enl_character_clear_profile_overrides(h.context(), h.npc());
                  return r;
                },
                [&] { h.Check(); }),
            0);
  // A set that scales a bone the body does not gives the character every bone's
  // translation and scale when it is given (pose_buffers.h); refused, the character goes
  // on without the set.
  enl_expression_desc d{};
  d.output = "leftBiceps.scale";
  d.expression = "1.2";
  enl_expressions set{};
  ASSERT_EQ(enl_expressions_create(h.context(), &d, 1, &set, nullptr), ENL_OK) << enl_last_error();
  auto biceps_scale = [&](enl_character c) {
    uint32_t bones = 0;
    EXPECT_EQ(enl_character_get_bone_count(h.context(), c, &bones), ENL_OK);
    std::vector<enl_bone_pose> poses(bones);
    EXPECT_EQ(
        enl_character_get_bone_poses(h.context(), c, ENL_BONE_SPACE_OFFSET, poses.data(), bones),
        ENL_OK);
    for (uint32_t b = 0; b < bones; ++b) {
      const char* name = nullptr;
      EXPECT_EQ(enl_character_get_bone_name(h.context(), c, b, &name), ENL_OK);
      if (name && std::string(name) == "leftBiceps") return poses[b].scale[0];
    }
    ADD_FAILURE() << "no leftBiceps bone";
    return 0.0f;
  };
  int refused = 0;
  EXPECT_GT(SweepFailures(
                Inject::kHooks, "enl_character_set_expressions",
                [&] {
                  enl_character_desc desc{};
                  desc.rig = h.rig();
                  enl_character c{};
                  enl_result r = enl_character_create(h.context(), &desc, &c);
                  if (r != ENL_OK) return r;
                  r = enl_character_set_expressions(h.context(), c, set);
                  EXPECT_EQ(enl_character_update(h.context(), c, 1.0f / 60.0f), ENL_OK);
                  EXPECT_EQ(biceps_scale(c), r == ENL_OK ? 1.2f : 1.0f) << enl_last_error();
                  if (r == ENL_ERROR_OUT_OF_MEMORY) ++refused;
                  enl_character_destroy(h.context(), c);
                  return r;
                },
                [&] { h.Check(); }),
            0);
  EXPECT_GT(refused, 0) << "giving the set never allocated";
  ASSERT_EQ(enl_expressions_destroy(h.context(), set), ENL_OK);
}

TEST(CApiFailure, ChannelMapsSurviveEveryAllocationFailure) {
  Harness h;
  uint32_t morphs = 0, bones = 0;
  ASSERT_EQ(enl_rig_get_counts(h.context(), h.rig(), &morphs, &bones), ENL_OK);
  const std::vector<int32_t> m(morphs, 0), b(bones, 1);
  const enl_channel_map_desc desc{h.rig(), m.data(), morphs, b.data(), bones};
  // Three maps: the table grows, then a destroyed slot is taken again.
  std::vector<enl_channel_map> made;
  for (int k = 0; k < 3; ++k)
    EXPECT_GT(SweepFailures(
                  Inject::kHooks, "enl_channel_map_create",
                  [&] {
                    enl_channel_map map{};
                    const enl_result r = enl_channel_map_create(h.context(), &desc, &map);
                    if (r == ENL_OK) made.push_back(map);
                    return r;
                  },
                  [&] { h.Check(); }),
              0);
  ASSERT_EQ(made.size(), 3u);
  ASSERT_EQ(enl_channel_map_destroy(h.context(), made[1]), ENL_OK);
  EXPECT_GT(SweepFailures(
                Inject::kHooks, "enl_channel_map_create (reused slot)",
                [&] {
                  enl_channel_map map{};
                  const enl_result r = enl_channel_map_create(h.context(), &desc, &map);
                  if (r == ENL_OK) made[1] = map;
                  return r;
                },
                [&] { h.Check(); }),
            0);
  for (enl_channel_map map : made) EXPECT_EQ(enl_channel_map_destroy(h.context(), map), ENL_OK);
}

TEST(CApiFailure, FileRigsAndMappingsSurviveEveryAllocationFailure) {
  ENLIVEN_ASSETS(dir);
  Harness h;
  const std::string path = Asset(dir, "RobotExpressive/RobotExpressive.glb").string();
  EXPECT_GT(SweepFailures(
                Inject::kHooks, "enl_rig_create",
                [&] {
                  enl_rig_desc desc{};
                  desc.path = path.c_str();
                  desc.mapping_json = R"({"outputs": {"Sad": {"from": "joy", "curve": [[0, 0], [1, 1]]}}})";
                  enl_rig rig{};
                  const enl_result r = enl_rig_create(h.context(), &desc, &rig, nullptr);
                  if (r == ENL_OK) enl_rig_destroy(h.context(), rig);
                  return r;
                },
                [&] { h.Check(); }),
            0);
}

TEST(CApiFailure, ExpressionsSurviveEveryAllocationFailure) {
  Harness h;
  EXPECT_GT(SweepFailures(
                Inject::kGlobalHeap, "enl_expressions_create",
                [&] {
                  enl_expression_desc d{};
                  d.output = "leftBiceps.scale";
                  d.expression = "leftLowerArm.rotX / 240 + 1";
                  enl_expressions e{};
                  const enl_result r = enl_expressions_create(h.context(), &d, 1, &e, nullptr);
                  if (r == ENL_OK) enl_expressions_destroy(h.context(), e);
                  return r;
                },
                [&] { h.Check(); }),
            0);
  // Profiles live on the global heap and are read by nlohmann-json: their failures are
  // the parser's (checked in the profile tests); here, that a context whose profile table
  // is full or whose JSON is bad stays usable is enough.
}

TEST(CApiFailure, RecordingSurvivesEveryAllocationFailure) {
  Harness h;
  // (Writing the .glb builds its JSON with nlohmann-json: not swept, see the top.)
  EXPECT_GT(SweepFailures(
                Inject::kGlobalHeap, "enl_recorder_create/capture",
                [&] {
                  enl_recorder* rec = nullptr;
                  enl_result r = enl_recorder_create(h.context(), h.npc(), &rec);
                  for (int f = 0; r == ENL_OK && f < 40; ++f) {
                    enl_context_update(h.context(), 1.0f / 30.0f);
                    r = enl_recorder_capture(rec);
                  }
                  enl_recorder_destroy(rec);
                  return r;
                },
                [&] { h.Check(); }),
            0);
}

}  // namespace
}  // namespace enliven::test
