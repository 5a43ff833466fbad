// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Bad input to every C API function returns an error code and a message, never a crash;
// handles, buffers and hooks behave as the header says.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <iterator>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "support/character_fixture.h"

namespace enliven::test {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

#define EXPECT_FAILS(call, code)                                              \
  do {                                                                        \
    EXPECT_EQ((call), (code));                                                \
    EXPECT_STRNE(enl_last_error(), "") << "no message for " #call;            \
  } while (0)

TEST(CApi, VersionAndResultStrings) {
  EXPECT_EQ(enl_version(), static_cast<uint32_t>(ENL_VERSION));
  EXPECT_STREQ(enl_version_string(), "0.1.0");
  for (int r = 0; r < ENL_RESULT_COUNT_; ++r)
    EXPECT_STRNE(enl_result_string(static_cast<enl_result>(r)), "unknown result");
  EXPECT_STREQ(enl_result_string(BadEnum<enl_result>(999)), "unknown result");
  EXPECT_STREQ(enl_result_string(BadEnum<enl_result>(-1)), "unknown result");
}

TEST(CApi, ContextCreateRejectsBadArguments) {
  EXPECT_FAILS(enl_context_create(nullptr, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  enl_context* ctx = nullptr;
  enl_context_desc desc{};
  desc.allocator.alloc = [](size_t n, void*) { return std::malloc(n); };
  EXPECT_FAILS(enl_context_create(&desc, &ctx), ENL_ERROR_INVALID_ARGUMENT);
  desc = {};
  desc.max_characters = 1u << 21;
  EXPECT_FAILS(enl_context_create(&desc, &ctx), ENL_ERROR_INVALID_ARGUMENT);
  desc = {};
  desc.max_rigs = 70000;
  EXPECT_FAILS(enl_context_create(&desc, &ctx), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(ctx, nullptr);
  ASSERT_EQ(enl_context_create(nullptr, &ctx), ENL_OK);  // NULL desc: defaults
  enl_context_destroy(ctx);
  enl_context_destroy(nullptr);  // no-op
}

TEST(CApi, FailingAllocatorReportsOutOfMemory) {
  enl_context_desc desc{};
  desc.allocator.alloc = [](size_t, void*) -> void* { return nullptr; };
  desc.allocator.free = [](void*, void*) {};
  enl_context* ctx = nullptr;
  EXPECT_FAILS(enl_context_create(&desc, &ctx), ENL_ERROR_OUT_OF_MEMORY);
}

// The header's limits are the ones the code enforces.
TEST(CApi, ContextLimitsAreTheDocumentedOnes) {
  enl_context* ctx = nullptr;
  enl_context_desc desc{};
  desc.max_characters = 1048575;  // [Limit: 1..1048575]
  desc.max_rigs = 65535;          // [Limit: 1..65535]
  ASSERT_EQ(enl_context_create(&desc, &ctx), ENL_OK) << enl_last_error();
  enl_context_destroy(ctx);
  ctx = nullptr;
  desc.max_characters = 1048576;
  EXPECT_FAILS(enl_context_create(&desc, &ctx), ENL_ERROR_INVALID_ARGUMENT);
  desc.max_characters = 0;
  desc.max_rigs = 65536;
  EXPECT_FAILS(enl_context_create(&desc, &ctx), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(ctx, nullptr);
}

struct LogRecord {
  int calls = 0;
  enl_log_level level = ENL_LOG_INFO;
  std::string message;
};

void RecordLog(enl_log_level level, const char* message, void* user_data) {
  auto* r = static_cast<LogRecord*>(user_data);
  ++r->calls;
  r->level = level;
  r->message = message;
}

TEST(CApi, ErrorsReachTheLoggerButNeverFromUpdates) {
  LogRecord log;
  enl_context_desc desc{};
  desc.logger = {&RecordLog, &log};
  // A context that cannot be made logs through its desc's logger.
  desc.max_rigs = 70000;
  enl_context* ctx = nullptr;
  ASSERT_EQ(enl_context_create(&desc, &ctx), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(log.calls, 1);
  EXPECT_EQ(log.message, enl_last_error());
  desc.max_rigs = 0;
  ASSERT_EQ(enl_context_create(&desc, &ctx), ENL_OK);
  EXPECT_EQ(log.calls, 1);  // success logs nothing
  enl_rig rig{};
  EXPECT_EQ(enl_rig_create_from_file(ctx, "/nonexistent/x.glb", &rig), ENL_ERROR_IO);
  EXPECT_EQ(log.calls, 2);
  EXPECT_EQ(log.level, ENL_LOG_ERROR);
  EXPECT_EQ(log.message, enl_last_error());
  EXPECT_NE(log.message.find("/nonexistent/x.glb"), std::string::npos);
  ASSERT_EQ(enl_rig_create_builtin(ctx, &rig), ENL_OK);
  enl_character_desc cd{};
  cd.rig = rig;
  enl_character c{};
  ASSERT_EQ(enl_character_create(ctx, &cd, &c), ENL_OK);
  EXPECT_EQ(log.calls, 2);
  // A query and a setter that fail log.
  EXPECT_EQ(enl_character_get_morph_count(ctx, c, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(log.calls, 3);
  EXPECT_EQ(log.message, enl_last_error());
  EXPECT_EQ(enl_character_set_blink_rate(ctx, c, -1.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(log.calls, 4);
  EXPECT_EQ(enl_character_destroy(ctx, enl_character{0}), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(log.calls, 5);
  // Failing updates set the last error only.
  EXPECT_EQ(enl_context_update(ctx, -1.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_character_update(ctx, c, -1.0f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_context_update_range(ctx, 0, 5, 0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_update_characters(ctx, &c, 1, kNan), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(log.calls, 5);
  enl_context_destroy(ctx);
}

// enl_update_characters refused for CAPACITY (8 updates of the context already running)
// must leave every listed character as it was, not stop half-way. Eight threads keep
// updating their own ranges; the batch lists other characters.
TEST(CApi, BatchUpdateRefusedForCapacityChangesNothing) {
  constexpr uint32_t kRange = 20, kThreads = 8, kListed = 40;
  CharacterFixture f(kThreads * kRange + kListed);
  for (uint32_t k = 0; k < kThreads * kRange; ++k) f.Create(k + 1);
  std::vector<enl_character> listed;
  for (uint32_t k = 0; k < kListed; ++k) listed.push_back(f.Create(1000 + k));
  std::atomic<bool> stop{false};
  std::vector<std::thread> threads;
  for (uint32_t t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      while (!stop.load(std::memory_order_relaxed))
        enl_context_update_range(f.context(), t * kRange, kRange, 0.01f);
    });
  int refused = 0, half_done = 0;
  std::vector<double> before(kListed), after(kListed);
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (refused < 50 && std::chrono::steady_clock::now() < end) {
    for (uint32_t k = 0; k < kListed; ++k) enl_character_get_time(f.context(), listed[k], &before[k]);
    const enl_result r = enl_update_characters(f.context(), listed.data(), kListed, 0.01f);
    for (uint32_t k = 0; k < kListed; ++k) enl_character_get_time(f.context(), listed[k], &after[k]);
    uint32_t changed = 0;
    for (uint32_t k = 0; k < kListed; ++k) changed += after[k] != before[k];
    if (r == ENL_ERROR_CAPACITY) {
      ++refused;
      half_done += changed != 0;
    } else {
      EXPECT_EQ(r, ENL_OK);
      EXPECT_EQ(changed, kListed);
    }
  }
  stop = true;
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(half_done, 0) << "of " << refused << " refused batches";
  if (refused == 0) GTEST_SKIP() << "the threads never held all 8 update slots at once";
}

class CApiCharacter : public ::testing::Test {
 protected:
  CharacterFixture f;
  enl_character c = f.Create(1);
  enl_context* ctx = f.context();
  enl_character dead{};

  void SetUp() override {
    dead = f.Create(2);
    ASSERT_EQ(enl_character_destroy(ctx, dead), ENL_OK);
  }
};

TEST_F(CApiCharacter, RigFunctionsRejectBadInput) {
  enl_rig rig{};
  EXPECT_FAILS(enl_rig_create_builtin(nullptr, &rig), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_create_builtin(ctx, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_create_from_file(nullptr, "x.glb", &rig), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_create_from_file(ctx, nullptr, &rig), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_create_from_file(ctx, "x.glb", nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_create_from_file(ctx, "/nonexistent/x.glb", &rig), ENL_ERROR_IO);
  EXPECT_NE(std::string(enl_last_error()).find("/nonexistent/x.glb"), std::string::npos);
  const std::string garbage = std::string(ENLIVEN_TEST_OUTPUT_DIR) + "/garbage.glb";
  if (std::FILE* fp = std::fopen(garbage.c_str(), "wb")) {
    std::fputs("this is not a gltf file", fp);
    std::fclose(fp);
  }
  EXPECT_FAILS(enl_rig_create_from_file(ctx, garbage.c_str(), &rig), ENL_ERROR_INVALID_DATA);
  const std::string meshopt = std::string(ENLIVEN_TEST_OUTPUT_DIR) + "/meshopt.gltf";
  if (std::FILE* fp = std::fopen(meshopt.c_str(), "wb")) {
    std::fputs(R"({"asset": {"version": "2.0"}, "extensionsUsed": ["EXT_meshopt_compression"],
                  "extensionsRequired": ["EXT_meshopt_compression"], "nodes": [{"name": "a"}]})",
               fp);
    std::fclose(fp);
  }
  // A required extension never stops a rig from binding (binding needs nodes and names).
  EXPECT_EQ(enl_rig_create_from_file(ctx, meshopt.c_str(), &rig), ENL_OK) << enl_last_error();
  EXPECT_EQ(enl_rig_destroy(ctx, rig), ENL_OK);
  EXPECT_FAILS(enl_rig_destroy(nullptr, f.rig()), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_destroy(ctx, enl_rig{0}), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_rig_destroy(ctx, enl_rig{12345}), ENL_ERROR_INVALID_HANDLE);
  uint32_t m = 0, b = 0;
  EXPECT_FAILS(enl_rig_get_counts(nullptr, f.rig(), &m, &b), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_get_counts(ctx, f.rig(), nullptr, &b), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_get_counts(ctx, f.rig(), &m, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_get_counts(ctx, enl_rig{0}, &m, &b), ENL_ERROR_INVALID_HANDLE);
  ASSERT_EQ(enl_rig_get_counts(ctx, f.rig(), &m, &b), ENL_OK);
  EXPECT_GE(m, 52u);
  EXPECT_GE(b, 38u);  // one per bone role
  enl_rig_bone bone{};
  EXPECT_FAILS(enl_rig_get_bone(nullptr, f.rig(), 0, &bone), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_get_bone(ctx, f.rig(), 0, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_get_bone(ctx, enl_rig{0}, 0, &bone), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_rig_get_bone(ctx, enl_rig{12345}, 0, &bone), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_rig_get_bone(ctx, f.rig(), b, &bone), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_rig_get_bone(ctx, f.rig(), 0xFFFFFFFFu, &bone), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bone.name, nullptr);  // nothing written on failure
  enl_rig gone{};
  ASSERT_EQ(enl_rig_create_builtin(ctx, &gone), ENL_OK);
  ASSERT_EQ(enl_rig_destroy(ctx, gone), ENL_OK);
  EXPECT_FAILS(enl_rig_get_bone(ctx, gone, 0, &bone), ENL_ERROR_INVALID_HANDLE);
}

TEST_F(CApiCharacter, DestroyedRigKeepsItsCharactersAlive) {
  enl_rig rig{};
  ASSERT_EQ(enl_rig_create_builtin(ctx, &rig), ENL_OK);
  enl_character_desc desc{};
  desc.rig = rig;
  enl_character ch{};
  ASSERT_EQ(enl_character_create(ctx, &desc, &ch), ENL_OK);
  ASSERT_EQ(enl_rig_destroy(ctx, rig), ENL_OK);
  EXPECT_FAILS(enl_rig_destroy(ctx, rig), ENL_ERROR_INVALID_HANDLE);  // stale
  EXPECT_FAILS(enl_character_create(ctx, &desc, &ch), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_update(ctx, ch, 0.1f), ENL_OK);
  const char* name = nullptr;
  EXPECT_EQ(enl_character_get_morph_name(ctx, ch, 0, &name), ENL_OK);
  EXPECT_STREQ(name, "eyeBlinkLeft");
}

TEST_F(CApiCharacter, CreateRejectsBadInput) {
  enl_character out{};
  enl_character_desc desc{};
  desc.rig = f.rig();
  EXPECT_FAILS(enl_character_create(nullptr, &desc, &out), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_create(ctx, nullptr, &out), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_create(ctx, &desc, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  desc.rig = enl_rig{0};
  EXPECT_FAILS(enl_character_create(ctx, &desc, &out), ENL_ERROR_INVALID_HANDLE);
  desc.rig = f.rig();
  for (float bad : {-1.0f, kNan, kInf, 61.0f}) {
    desc.blink_rate_per_min = bad;
    EXPECT_FAILS(enl_character_create(ctx, &desc, &out), ENL_ERROR_INVALID_ARGUMENT);
  }
}

TEST_F(CApiCharacter, CapacityIsEnforced) {
  CharacterFixture small(2);
  small.Create(1);
  small.Create(2);
  enl_character_desc desc{};
  desc.rig = small.rig();
  enl_character out{};
  EXPECT_FAILS(enl_character_create(small.context(), &desc, &out), ENL_ERROR_CAPACITY);
}

TEST_F(CApiCharacter, UpdatesRejectBadDtAndHandles) {
  for (float bad : {-0.001f, kNan, kInf, -kInf, ENL_MAX_DT + 1.0f}) {
    EXPECT_FAILS(enl_character_update(ctx, c, bad), ENL_ERROR_INVALID_ARGUMENT);
    EXPECT_FAILS(enl_context_update(ctx, bad), ENL_ERROR_INVALID_ARGUMENT);
    EXPECT_FAILS(enl_context_update_range(ctx, 0, 1, bad), ENL_ERROR_INVALID_ARGUMENT);
    EXPECT_FAILS(enl_update_characters(ctx, &c, 1, bad), ENL_ERROR_INVALID_ARGUMENT);
  }
  EXPECT_FAILS(enl_character_update(nullptr, c, 0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_update(ctx, dead, 0.1f), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_character_update(ctx, enl_character{0}, 0.1f), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_character_update(ctx, enl_character{0xFFFFFFFFu}, 0.1f),
               ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_context_update(nullptr, 0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_context_update_range(nullptr, 0, 1, 0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_context_update_range(ctx, 0, 2, 0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_context_update_range(ctx, 2, 0, 0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_context_update_range(ctx, 0xFFFFFFFFu, 2, 0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_context_update_range(ctx, 1, 0, 0.1f), ENL_OK);
  EXPECT_FAILS(enl_update_characters(nullptr, &c, 1, 0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_update_characters(ctx, nullptr, 1, 0.1f), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_update_characters(ctx, nullptr, 0, 0.1f), ENL_OK);
  // One bad handle in a batch: nothing is updated.
  const enl_character both[2] = {c, dead};
  double t0 = 0, t1 = 0;
  enl_character_get_time(ctx, c, &t0);
  EXPECT_FAILS(enl_update_characters(ctx, both, 2, 0.1f), ENL_ERROR_INVALID_HANDLE);
  enl_character_get_time(ctx, c, &t1);
  EXPECT_EQ(t0, t1);
  EXPECT_EQ(enl_character_update(ctx, c, ENL_MAX_DT), ENL_OK);  // the limit itself is fine
}

TEST_F(CApiCharacter, PoseQueriesRejectBadInput) {
  uint32_t n = 0;
  const char* name = nullptr;
  float w[64];
  enl_bone_pose bones[64];
  double t = 0;
  EXPECT_FAILS(enl_character_get_morph_count(nullptr, c, &n), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_morph_count(ctx, c, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_morph_count(ctx, dead, &n), ENL_ERROR_INVALID_HANDLE);
  ASSERT_EQ(enl_character_get_morph_count(ctx, c, &n), ENL_OK);
  EXPECT_FAILS(enl_character_get_morph_name(nullptr, c, 0, &name), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_morph_name(ctx, c, 0, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_morph_name(ctx, c, n, &name), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_morph_name(ctx, dead, 0, &name), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_character_get_morph_weights(nullptr, c, w, 64), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_morph_weights(ctx, c, nullptr, 64), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_morph_weights(ctx, c, w, n - 1), ENL_ERROR_BUFFER_TOO_SMALL);
  EXPECT_FAILS(enl_character_get_morph_weights(ctx, dead, w, 64), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_character_get_bone_count(nullptr, c, &n), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_bone_count(ctx, c, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_bone_count(ctx, dead, &n), ENL_ERROR_INVALID_HANDLE);
  ASSERT_EQ(enl_character_get_bone_count(ctx, c, &n), ENL_OK);
  ASSERT_GT(n, 0u);
  EXPECT_FAILS(enl_character_get_bone_name(nullptr, c, 0, &name), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_bone_name(ctx, c, 0, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_bone_name(ctx, c, n, &name), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_bone_name(ctx, dead, 0, &name), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_character_get_bone_poses(nullptr, c, ENL_BONE_SPACE_LOCAL, bones, 64),
               ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_bone_poses(ctx, c, ENL_BONE_SPACE_LOCAL, nullptr, 64),
               ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_bone_poses(ctx, c, ENL_BONE_SPACE_LOCAL, bones, n - 1),
               ENL_ERROR_BUFFER_TOO_SMALL);
  EXPECT_FAILS(enl_character_get_bone_poses(ctx, c, BadEnum<enl_bone_space>(7), bones, 64),
               ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_bone_poses(ctx, dead, ENL_BONE_SPACE_LOCAL, bones, 64),
               ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_character_get_time(nullptr, c, &t), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_time(ctx, c, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_get_time(ctx, dead, &t), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_context_get_character_count(nullptr, &n), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_context_get_character_count(ctx, nullptr), ENL_ERROR_INVALID_ARGUMENT);
}

TEST_F(CApiCharacter, BlinkAndStateCallsRejectBadInput) {
  EXPECT_FAILS(enl_character_request_blink(nullptr, c), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_request_blink(ctx, dead), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_character_request_wink(nullptr, c, ENL_EYE_LEFT, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_request_wink(ctx, dead, ENL_EYE_LEFT, 1), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_character_request_wink(ctx, c, BadEnum<enl_eye>(2), 1),
               ENL_ERROR_INVALID_ARGUMENT);
  for (float bad : {-1.0f, kNan, kInf, 61.0f})
    EXPECT_FAILS(enl_character_request_wink(ctx, c, ENL_EYE_RIGHT, bad), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_set_blink_rate(nullptr, c, 10), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_set_blink_rate(ctx, dead, 10), ENL_ERROR_INVALID_HANDLE);
  for (float bad : {-1.0f, kNan, kInf, 61.0f})
    EXPECT_FAILS(enl_character_set_blink_rate(ctx, c, bad), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_set_conversation_mode(nullptr, c, ENL_CONVERSATION_IDLE),
               ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_set_conversation_mode(ctx, dead, ENL_CONVERSATION_IDLE),
               ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_character_set_conversation_mode(ctx, c, BadEnum<enl_conversation_mode>(3)),
               ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_destroy(nullptr, c), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_character_destroy(ctx, dead), ENL_ERROR_INVALID_HANDLE);
}

TEST_F(CApiCharacter, RecorderRejectsBadInput) {
  enl_recorder* rec = nullptr;
  uint32_t n = 0;
  EXPECT_FAILS(enl_recorder_create(nullptr, c, &rec), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_recorder_create(ctx, c, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_recorder_create(ctx, dead, &rec), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_recorder_capture(nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_recorder_get_frame_count(nullptr, &n), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_recorder_write_glb(nullptr, "x.glb"), ENL_ERROR_INVALID_ARGUMENT);
  enl_recorder_destroy(nullptr);
  const enl_character temp = f.Create(9);
  ASSERT_EQ(enl_recorder_create(ctx, temp, &rec), ENL_OK);
  EXPECT_FAILS(enl_recorder_get_frame_count(rec, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_recorder_write_glb(rec, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_recorder_write_glb(rec, "/nonexistent-dir/x.glb"), ENL_ERROR_IO);
  ASSERT_EQ(enl_character_destroy(ctx, temp), ENL_OK);
  EXPECT_FAILS(enl_recorder_capture(rec), ENL_ERROR_INVALID_HANDLE);
  enl_recorder_destroy(rec);
}

TEST(CApiHandles, DestroySwapsButOtherHandlesStayValid) {
  CharacterFixture f;
  std::vector<enl_character> chars;
  for (uint64_t s = 1; s <= 5; ++s) chars.push_back(f.Create(s));
  for (int i = 0; i < 120; ++i) enl_context_update(f.context(), 1.0f / 60.0f);
  const std::vector<float> last = f.Weights(chars[4]);
  double t4 = 0;
  enl_character_get_time(f.context(), chars[4], &t4);
  ASSERT_EQ(enl_character_destroy(f.context(), chars[1]), ENL_OK);
  EXPECT_EQ(f.Weights(chars[4]), last);  // moved into the hole, same pose
  double t = 0;
  EXPECT_EQ(enl_character_get_time(f.context(), chars[4], &t), ENL_OK);
  EXPECT_EQ(t, t4);
  uint32_t n = 0;
  enl_context_get_character_count(f.context(), &n);
  EXPECT_EQ(n, 4u);
  // The freed slot is reused with a new generation: the old handle stays dead.
  const enl_character again = f.Create(77);
  EXPECT_NE(again.id, chars[1].id);
  EXPECT_EQ(enl_character_update(f.context(), chars[1], 0.1f), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_update(f.context(), again, 0.1f), ENL_OK);
}

// A rig written by the test, whose driven bones all have a rest translation, rotation and
// scale that are not identity, so that LOCAL = rest * OFFSET can be checked on every
// component against the test's own composition. Names are Enliven's role names.
struct RestBone {
  const char* name;
  float t[3], r[4], s[3];
  int parent;
};
constexpr RestBone kRestBones[] = {
    {"hips", {0.0f, 1.0f, 0.02f}, {0.0f, 0.0871557f, 0.0f, 0.9961947f}, {1.1f, 0.9f, 1.05f}, -1},
    {"spine", {0.0f, 0.12f, 0.01f}, {0.0499792f, 0.0f, 0.0f, 0.9987503f}, {0.95f, 1.05f, 1.1f}, 0},
    {"chest", {0.01f, 0.15f, -0.01f}, {0.0f, 0.0f, 0.0499792f, 0.9987503f}, {1.05f, 1.1f, 0.9f}, 1},
    {"breastbone", {0.0f, 0.05f, 0.1f}, {0.0f, 0.0871557f, 0.0f, 0.9961947f}, {1.2f, 0.8f, 1.1f}, 2},
    {"leftShoulder", {0.05f, 0.12f, 0.0f}, {0.0f, 0.0f, 0.258819f, 0.9659258f}, {0.9f, 1.1f, 1.2f}, 2},
    {"rightShoulder", {-0.05f, 0.12f, 0.0f}, {0.0f, 0.0f, -0.258819f, 0.9659258f}, {1.1f, 1.2f, 0.9f}, 2},
    {"neck", {0.0f, 0.18f, 0.0f}, {-0.0871557f, 0.0f, 0.0f, 0.9961947f}, {1.05f, 0.95f, 1.0f}, 2},
    {"head", {0.0f, 0.095f, 0.01f}, {0.0f, 0.1305262f, 0.0f, 0.9914449f}, {0.9f, 1.1f, 1.05f}, 6},
};

std::string WriteRestRig() {
  std::string nodes;
  for (size_t i = 0; i < std::size(kRestBones); ++i) {
    const RestBone& b = kRestBones[i];
    std::string children;
    for (size_t k = 0; k < std::size(kRestBones); ++k)
      if (kRestBones[k].parent == static_cast<int>(i)) {
        if (!children.empty()) children += ',';
        children += std::to_string(k);
      }
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  R"(%s{"name":"%s","translation":[%.9g,%.9g,%.9g],"rotation":[%.9g,%.9g,%.9g,%.9g],)"
                  R"("scale":[%.9g,%.9g,%.9g]%s%s%s})",
                  i ? "," : "", b.name, b.t[0], b.t[1], b.t[2], b.r[0], b.r[1], b.r[2], b.r[3],
                  b.s[0], b.s[1], b.s[2], children.empty() ? "" : R"(,"children":[)",
                  children.c_str(), children.empty() ? "" : "]");
    nodes += buf;
  }
  const std::string path = std::string(ENLIVEN_TEST_OUTPUT_DIR) + "/rest_rig.gltf";
  std::FILE* fp = std::fopen(path.c_str(), "wb");
  EXPECT_NE(fp, nullptr);
  if (fp) {
    std::fprintf(fp, R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[%s]})",
                 nodes.c_str());
    std::fclose(fp);
  }
  return path;
}

TEST(CApiPose, WeightsStayInRangeAndLocalIsRestTimesOffset) {
  CharacterFixture f;
  enl_rig rig{};
  ASSERT_EQ(enl_rig_create_from_file(f.context(), WriteRestRig().c_str(), &rig), ENL_OK)
      << enl_last_error();
  const enl_character c = f.CreateOn(rig, 3);
  // Anger and a target, so that the chest, shoulders, neck and head all move.
  ASSERT_EQ(enl_character_set_emotion(f.context(), c, ENL_EMOTION_ANGER, 1.0f), ENL_OK);
  const float target[3] = {1.0f, 1.8f, 1.5f};
  ASSERT_EQ(enl_character_set_attention_target(f.context(), c, target), ENL_OK);
  uint32_t nb = 0;
  ASSERT_EQ(enl_character_get_bone_count(f.context(), c, &nb), ENL_OK);
  std::vector<enl_bone_pose> local(nb), offset(nb);
  std::vector<int> checked(std::size(kRestBones), 0);
  float moved_t = 0.0f, moved_r = 0.0f, moved_s = 0.0f;
  for (int i = 0; i < 600; ++i) {
    ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / 60.0f), ENL_OK);
    for (float w : f.Weights(c)) {
      ASSERT_GE(w, 0.0f);
      ASSERT_LE(w, 1.0f);
    }
    if (i % 10 != 9) continue;
    ASSERT_EQ(enl_character_get_bone_poses(f.context(), c, ENL_BONE_SPACE_LOCAL, local.data(), nb),
              ENL_OK);
    ASSERT_EQ(
        enl_character_get_bone_poses(f.context(), c, ENL_BONE_SPACE_OFFSET, offset.data(), nb),
        ENL_OK);
    for (uint32_t b = 0; b < nb; ++b) {
      ASSERT_EQ(local[b].bone_index, offset[b].bone_index);
      const char* name = nullptr;
      ASSERT_EQ(enl_character_get_bone_name(f.context(), c, b, &name), ENL_OK);
      size_t k = 0;
      while (k < std::size(kRestBones) && std::string(kRestBones[k].name) != name) ++k;
      ASSERT_LT(k, std::size(kRestBones)) << name;
      ++checked[k];
      const RestBone& rest = kRestBones[k];
      const enl_bone_pose& o = offset[b];
      const enl_bone_pose& l = local[b];
      // rest * offset: translation added, rotation applied after rest (Hamilton product
      // rest.r * offset.r, (x, y, z, w)), scale multiplied.
      const float* p = rest.r;
      const float* q = o.rotation;
      const float r[4] = {p[3] * q[0] + p[0] * q[3] + p[1] * q[2] - p[2] * q[1],
                          p[3] * q[1] - p[0] * q[2] + p[1] * q[3] + p[2] * q[0],
                          p[3] * q[2] + p[0] * q[1] - p[1] * q[0] + p[2] * q[3],
                          p[3] * q[3] - p[0] * q[0] - p[1] * q[1] - p[2] * q[2]};
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(l.translation[a], rest.t[a] + o.translation[a], 1e-6f) << name;
        EXPECT_NEAR(l.scale[a], rest.s[a] * o.scale[a], 1e-6f) << name;
        moved_t = std::max(moved_t, std::fabs(o.translation[a]));
        moved_s = std::max(moved_s, std::fabs(o.scale[a] - 1.0f));
      }
      for (int a = 0; a < 4; ++a) EXPECT_NEAR(l.rotation[a], r[a], 1e-6f) << name;
      moved_r = std::max(moved_r, std::fabs(o.rotation[3] - 1.0f));
    }
  }
  for (size_t k = 0; k < std::size(kRestBones); ++k) {
    if (std::string(kRestBones[k].name) != "hips" && std::string(kRestBones[k].name) != "spine") {
      EXPECT_GT(checked[k], 0) << kRestBones[k].name << " is not driven";
    }
  }
  // The offsets were not identity, so every component of the composition was exercised.
  EXPECT_GT(moved_t, 1e-4f);
  EXPECT_GT(moved_r, 1e-5f);
  EXPECT_GT(moved_s, 1e-3f);
}

// The whole skeleton as an engine poses it from the C API alone: every bone of
// enl_rig_get_bone at its rest transform, the driven ones at their LOCAL pose. Model space.
std::vector<glm::mat4> PoseSkeleton(const enl_context* ctx, enl_rig rig,
                                    const std::vector<enl_bone_pose>& local) {
  uint32_t morphs = 0, n = 0;
  EXPECT_EQ(enl_rig_get_counts(ctx, rig, &morphs, &n), ENL_OK);
  std::vector<glm::mat4> m(n);
  for (uint32_t i = 0; i < n; ++i) {
    enl_rig_bone b{};
    EXPECT_EQ(enl_rig_get_bone(ctx, rig, i, &b), ENL_OK) << enl_last_error();
    const float* t = b.translation;
    const float* r = b.rotation;
    const float* s = b.scale;
    if (b.driven_index >= 0) {
      const enl_bone_pose& p = local[static_cast<size_t>(b.driven_index)];
      t = p.translation;
      r = p.rotation;
      s = p.scale;
    }
    const glm::mat4 l = glm::translate(glm::mat4(1.0f), glm::vec3(t[0], t[1], t[2])) *
                        glm::mat4_cast(glm::quat(r[3], r[0], r[1], r[2])) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(s[0], s[1], s[2]));
    m[i] = b.parent < 0 ? l : m[static_cast<size_t>(b.parent)] * l;
  }
  return m;
}

// enl_rig_get_bone says what the file says: each bone's name, parent and rest transform as
// written (translation, rotation x y z w, scale), the role bound to it, and its slot in the
// character's pose.
TEST(CApiRigBones, EachBoneIsAsTheFileWroteIt) {
  CharacterFixture f;
  enl_rig rig{};
  ASSERT_EQ(enl_rig_create_from_file(f.context(), WriteRestRig().c_str(), &rig), ENL_OK)
      << enl_last_error();
  const enl_character c = f.CreateOn(rig, 3);
  uint32_t morphs = 0, n = 0, driven = 0;
  ASSERT_EQ(enl_rig_get_counts(f.context(), rig, &morphs, &n), ENL_OK);
  ASSERT_EQ(enl_character_get_bone_count(f.context(), c, &driven), ENL_OK);
  ASSERT_EQ(n, std::size(kRestBones));
  std::vector<int> slot_seen(driven, 0);
  for (uint32_t i = 0; i < n; ++i) {
    enl_rig_bone b{};
    ASSERT_EQ(enl_rig_get_bone(f.context(), rig, i, &b), ENL_OK) << enl_last_error();
    size_t k = 0;
    while (k < std::size(kRestBones) && std::string(kRestBones[k].name) != b.name) ++k;
    ASSERT_LT(k, std::size(kRestBones)) << b.name;
    const RestBone& rest = kRestBones[k];
    EXPECT_STREQ(b.role, rest.name);  // the file uses Enliven's role names
    EXPECT_LT(b.parent, static_cast<int32_t>(i)) << b.name;
    if (rest.parent < 0) {
      EXPECT_EQ(b.parent, -1) << b.name;
    } else {
      enl_rig_bone parent{};
      ASSERT_EQ(enl_rig_get_bone(f.context(), rig, static_cast<uint32_t>(b.parent), &parent), ENL_OK);
      EXPECT_STREQ(parent.name, kRestBones[rest.parent].name) << b.name;
    }
    for (int a = 0; a < 3; ++a) {
      EXPECT_FLOAT_EQ(b.translation[a], rest.t[a]) << b.name;
      EXPECT_FLOAT_EQ(b.scale[a], rest.s[a]) << b.name;
    }
    for (int a = 0; a < 4; ++a) EXPECT_NEAR(b.rotation[a], rest.r[a], 1e-6f) << b.name;
    ASSERT_GE(b.driven_index, 0) << b.name << ": every role bound is driven";
    ASSERT_LT(b.driven_index, static_cast<int32_t>(driven));
    const char* name = nullptr;
    ASSERT_EQ(enl_character_get_bone_name(f.context(), c, static_cast<uint32_t>(b.driven_index), &name),
              ENL_OK);
    EXPECT_STREQ(name, b.name);
    ++slot_seen[static_cast<size_t>(b.driven_index)];
  }
  for (uint32_t k = 0; k < driven; ++k) EXPECT_EQ(slot_seen[k], 1) << "pose slot " << k;
}

// An engine posing the built-in skeleton from enl_rig_get_bone (rest where Enliven does not
// drive, LOCAL where it does) puts the eyes where Enliven aims them from: with the head
// turned towards a target, the gaze origin is the midpoint of the two eye bones.
TEST(CApiRigBones, PosingTheSkeletonPutsTheEyesWhereTheGazeStarts) {
  CharacterFixture f;
  const enl_character c = f.Create(5);
  const float target[3] = {1.2f, 1.9f, 1.0f};  // well to the left and above: head and neck turn
  ASSERT_EQ(enl_character_set_attention_target(f.context(), c, target), ENL_OK);
  for (int i = 0; i < 120; ++i) ASSERT_EQ(enl_character_update(f.context(), c, 1.0f / 60.0f), ENL_OK);
  uint32_t morphs = 0, n = 0, driven = 0;
  ASSERT_EQ(enl_rig_get_counts(f.context(), f.rig(), &morphs, &n), ENL_OK);
  ASSERT_EQ(enl_character_get_bone_count(f.context(), c, &driven), ENL_OK);
  int32_t head = -1, eye[2] = {-1, -1};
  std::vector<int> slot_seen(driven, 0);
  for (uint32_t i = 0; i < n; ++i) {
    enl_rig_bone b{};
    ASSERT_EQ(enl_rig_get_bone(f.context(), f.rig(), i, &b), ENL_OK);
    ASSERT_NE(b.name, nullptr);
    ASSERT_NE(b.role, nullptr);
    EXPECT_LT(b.parent, static_cast<int32_t>(i)) << b.name << ": parents come first";
    if (std::string(b.role) == "head") head = static_cast<int32_t>(i);
    if (std::string(b.role) == "leftEye") eye[0] = static_cast<int32_t>(i);
    if (std::string(b.role) == "rightEye") eye[1] = static_cast<int32_t>(i);
    if (b.driven_index >= 0) {
      const char* name = nullptr;
      ASSERT_EQ(enl_character_get_bone_name(f.context(), c, static_cast<uint32_t>(b.driven_index), &name),
                ENL_OK);
      EXPECT_STREQ(name, b.name);
      ++slot_seen[static_cast<size_t>(b.driven_index)];
    } else {
      EXPECT_STREQ(b.role, "") << b.name << ": a bone with a role is driven";
    }
  }
  for (uint32_t k = 0; k < driven; ++k) EXPECT_EQ(slot_seen[k], 1) << "pose slot " << k;
  ASSERT_GE(head, 0);
  ASSERT_GE(eye[0], 0);
  ASSERT_GE(eye[1], 0);
  enl_rig_bone hb{};
  ASSERT_EQ(enl_rig_get_bone(f.context(), f.rig(), static_cast<uint32_t>(head), &hb), ENL_OK);
  EXPECT_STREQ(hb.name, "head");

  const std::vector<glm::mat4> m = PoseSkeleton(f.context(), f.rig(), f.Bones(c, ENL_BONE_SPACE_LOCAL));
  const glm::vec3 mid = 0.5f * (glm::vec3(m[static_cast<size_t>(eye[0])][3]) +
                                glm::vec3(m[static_cast<size_t>(eye[1])][3]));
  enl_gaze_state g{};
  ASSERT_EQ(enl_character_get_gaze(f.context(), c, &g), ENL_OK);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(mid[a], g.origin[a], 1e-4f) << "axis " << a;
  // And the head did turn (its +Z is the built-in rig's facing): the check was not at rest.
  const glm::vec3 forward = glm::normalize(glm::vec3(m[static_cast<size_t>(head)][2]));
  EXPECT_GT(std::atan2(forward.x, forward.z) * 57.29578f, 15.0f);
}

}  // namespace
}  // namespace enliven::test
