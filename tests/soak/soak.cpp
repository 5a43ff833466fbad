// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The soak (issue 12; docs/testing.md, "Soak"). Characters on the built-in rig (and on rigs
// from files) are driven for a long simulated time by a seeded random game-AI script,
// through the public C API only. The script makes every call twice, once on each of two
// contexts: context A is updated with enl_context_update on the main thread, context B with
// enl_context_update_range over ranges split across worker threads (at a split point that
// changes every frame). On every checked frame each character's morph weights and LOCAL bone
// poses must be bit-identical in A and B, and keep the header's promises: weights finite and
// in [0, 1], rotations unit, translations and scales finite. The first difference or bad
// value stops the run with the character, the time and the channel (exit 1). Heap
// allocations during updates and pose reads are counted, on the global heap and through
// the contexts' allocator hooks, and must be zero.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <barrier>
#include <bit>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "enliven/enliven.h"
#include "support/allocation_counter.h"

namespace {

constexpr float kPi = 3.14159265358979f;
// The rigs from an assets folder (shared/assets, docs/testing.md): the five real rigs the
// real-rig tests bind. A missing one is an error, as in the tests.
constexpr const char* kAssetRigs[] = {
    "RobotExpressive/RobotExpressive.glb", "Godette_vrm/Godette_vrm_v4.vrm",
    "debug_robot_vrm/debug_robot.vrm", "Fox/Fox.glb", "CesiumMan/CesiumMan.glb"};
// A unit quaternion's norm may be off by float rounding; the fuzz targets use the same bound.
constexpr float kUnitTolerance = 1e-3f;

/// The script's random numbers: splitmix64 (Steele, Lea & Flood 2014) with hand-written
/// distributions, so that one seed gives one script with any standard library.
class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// [0, 1), from the top 53 bits.
  double Unit() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// [lo, hi].
  float Uniform(float lo, float hi) {
    return std::min(hi, lo + (hi - lo) * static_cast<float>(Unit()));
  }
  /// [0, n).
  uint32_t Below(uint32_t n) { return static_cast<uint32_t>(Unit() * n); }
  bool Chance(double p) { return Unit() < p; }

 private:
  uint64_t state_;
};

struct Options {
  uint32_t characters = 50;
  double seconds = 60.0;
  int fps = 60;
  uint64_t seed = 1;
  int threads = 2;
  int check_every = 1;
  std::vector<std::string> rigs;
  std::string assets;
  std::string inject;
  double inject_at = -1.0;
  bool quiet = false;
};

/// The contexts' allocator hook: counts the allocations made while `counting` is set.
struct HookCounter {
  std::atomic<bool> counting{false};
  std::atomic<uint64_t> count{0};
};
void* HookAlloc(size_t size, void* user_data) {
  auto* counter = static_cast<HookCounter*>(user_data);
  if (counter->counting.load(std::memory_order_relaxed))
    counter->count.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size);  // glibc: 16-byte aligned on 64-bit targets
}
void HookFree(void* ptr, void*) { std::free(ptr); }

/// Threads that update context B: worker k runs enl_context_update_range over
/// [bounds[k], bounds[k + 1]) while the main thread updates context A.
class RangeWorkers {
 public:
  explicit RangeWorkers(int count)
      : start_(count + 1), done_(count + 1), results_(count), allocations_(count, 0) {
    for (int k = 0; k < count; ++k) threads_.emplace_back([this, k] { Loop(k); });
  }
  ~RangeWorkers() {
    stop_ = true;
    start_.arrive_and_wait();
    for (std::thread& t : threads_) t.join();
  }
  RangeWorkers(const RangeWorkers&) = delete;
  RangeWorkers& operator=(const RangeWorkers&) = delete;

  int count() const { return static_cast<int>(threads_.size()); }
  /// Starts the workers on `context`; `bounds` has count() + 1 entries.
  void Start(enl_context* context, float dt, const std::vector<uint32_t>& bounds) {
    context_ = context;
    dt_ = dt;
    bounds_ = bounds.data();
    start_.arrive_and_wait();
  }
  /// Waits for them; the first result that is not ENL_OK, else ENL_OK.
  enl_result Wait() {
    done_.arrive_and_wait();
    for (enl_result r : results_)
      if (r != ENL_OK) return r;
    return ENL_OK;
  }
  uint64_t allocations() const {
    uint64_t n = 0;
    for (uint64_t a : allocations_) n += a;
    return n;
  }

 private:
  void Loop(int k) {
    for (;;) {
      start_.arrive_and_wait();
      if (stop_) return;
      enliven::test::CountAllocations count;
      results_[k] =
          enl_context_update_range(context_, bounds_[k], bounds_[k + 1] - bounds_[k], dt_);
      allocations_[k] += count.count();
      done_.arrive_and_wait();
    }
  }

  std::barrier<> start_, done_;
  std::vector<enl_result> results_;
  std::vector<uint64_t> allocations_;
  std::vector<std::thread> threads_;
  enl_context* context_ = nullptr;
  float dt_ = 0.0f;
  const uint32_t* bounds_ = nullptr;
  bool stop_ = false;
};

/// One character of the script, with its handle in each context.
struct Slot {
  enl_character c[2] = {};
  uint32_t rig = 0;
  uint64_t seed[2] = {};
  uint32_t morphs = 0, bones = 0;
  std::vector<uint32_t> input_poses;  // pose indices the script feeds as input bones
  float position[3] = {};             // where the world transform put it
  bool moving_target = false;
  float target_phase = 0, target_speed = 0, target_radius = 0, target_height = 0;
  bool alive = true;
};

// Valid profile texts for hot reloads, and texts that must be refused.
std::string SmallProfile(float smile, float breathing) {
  std::string s =
      R"({"enliven_profile": 1, "name": "soak", "outputs": {"mouthSmileLeft": {"base": )";
  s.append(std::to_string(smile));
  s.append(R"(}, "breathing_rate": {"base": )");
  s.append(std::to_string(breathing));
  s.append(R"(, "terms": [{"inputs": {"arousal": 1}, "curve": [[-1, -2], [0, 0], [1, 8]]}]}}})");
  return s;
}
const char* const kBadProfiles[] = {
    "{\"enliven_profile\": 1,\n  \"outptus\": {}}",
    R"({"enliven_profile": 1, "outputs": {"jawOpen": {"base": 2}}})",
    R"({"enliven_profile": 1, "outputs": {"jawOpen": {"terms": [{"inputs": {"joy": 1},
       "curve": [[0.5, 0], [0.2, 1]]}]}}})",
    R"({"enliven_profile": 1, "outputs": {"jawOpen": )",
};

// Per-character overrides: an output and its range (mood/profile.h).
struct OverrideOutput {
  const char* name;
  float lo, hi;
};
constexpr OverrideOutput kOverrides[] = {
    {"mouthSmileLeft", 0, 1}, {"eyelid_baseline", 0, 1},          {"breathing_rate", 4, 40},
    {"grip_tension", 0, 1},   {"gaze_pitch_offset_deg", -30, 30}, {"blink_rate_scale", 0, 4}};

// The expressions every character with a set runs: the forearm fed as an input bone drives
// the biceps, the clock and the breath drive a morph and a bone, and one reads another's
// output (so the set has an order).
const enl_expression_desc kExpressions[] = {
    {"leftBiceps.scale", "leftLowerArm.rotX / 240 + 1", 1.0f, 1.5f, 1},
    {"jawOpen", "0.2 * breath.lung + 0.1 * sin(time)", 0.0f, 1.0f, 1},
    {"head.rotZ", "2 * sind(30 * time)", 0.0f, 0.0f, 0},
    {"mouthSmileRight", "0.3 * grip.left + (head.rotZ > 1 ? 0.1 : 0)", 0.0f, 1.0f, 1},
    {"chest.ty", "0.004 * breath.lung", 0.0f, 0.0f, 0},
};

enum Event : int {
  kState,
  kEmotion,
  kEmotionByName,
  kTargetStill,
  kTargetMoving,
  kTargetClear,
  kConversation,
  kBlink,
  kWink,
  kBlinkRate,
  kGrip,
  kGripHold,
  kInputBones,
  kClearInputBones,
  kExpressionSet,
  kProfile,
  kOverride,
  kClearOverrides,
  kBreathing,
  kIdleNoise,
  kGazeWander,
  kEyeOutput,
  kWorldTransform,
  kRecreate,
  kEventCount
};
// Each kind's name and relative rate; a character draws about kEventsPerSecond of them per
// simulated second.
struct EventKind {
  const char* name;
  double weight;
};
// clang-format off
constexpr EventKind kEvents[kEventCount] = {
    {"state", 6},         {"emotion", 6},           {"emotion_by_name", 1},
    {"target", 2},        {"moving_target", 1.5},   {"clear_target", 2},
    {"conversation", 2},  {"blink", 1.5},           {"wink", 1},
    {"blink_rate", 0.5},  {"grip", 2},              {"grip_hold", 1},
    {"input_bones", 2},   {"clear_input_bones", 0.5}, {"expressions", 1},
    {"profile", 1},       {"override", 1.5},        {"clear_overrides", 0.5},
    {"breathing", 0.7},   {"idle_noise", 0.5},      {"gaze_wander", 0.5},
    {"eye_output", 0.3},  {"world_transform", 0.7}, {"recreate", 0.3}};
// clang-format on
constexpr double kEventsPerSecond = 0.6;

class Soak {
 public:
  explicit Soak(const Options& options)
      : opt_(options),
        script_(options.seed),
        split_(options.seed ^ 0x5EEDull),
        workers_(options.threads) {}
  ~Soak() {
    for (enl_context* c : ctx_) enl_context_destroy(c);
  }
  Soak(const Soak&) = delete;
  Soak& operator=(const Soak&) = delete;

  int Run();

 private:
  bool Setup();
  bool CreateSlot(Slot* s, uint32_t rig, uint64_t seed_a, uint64_t seed_b);
  bool Frame(float dt);
  bool CharacterEvent(Slot& s);
  bool GlobalEvents(float* dt);
  bool Update(float dt_a, float dt_b);
  bool Check();
  bool CheckSlot(size_t index);
  bool Fail(const char* format, ...) __attribute__((format(printf, 2, 3)));

  /// Makes `call(k)` on both contexts (k = 0, 1). Both must return the same result: ENL_OK
  /// when `expect_ok`, else the same refusal.
  template <typename Call>
  bool Both(const char* what, Call&& call, bool expect_ok = true) {
    const enl_result a = call(0);
    const std::string error_a = a != ENL_OK ? enl_last_error() : "";
    const enl_result b = call(1);
    if (a != b)
      return Fail("%s: %s on 1 thread but %s on %d threads (%s)", what, enl_result_string(a),
                  enl_result_string(b), opt_.threads, error_a.c_str());
    if (expect_ok && a != ENL_OK)
      return Fail("%s: %s: %s", what, enl_result_string(a), error_a.c_str());
    if (!expect_ok && a == ENL_OK)
      return Fail("%s: accepted, but it should have been refused", what);
    return true;
  }

  // The rare global events. Each comes at its rate, and once, at a time drawn in the
  // first 20 s, whatever the rate gives: so that a short soak has them all too.
  enum Global : int {
    kHitch,
    kPause,
    kZeroDt,
    kGoodReload,
    kBadReload,
    kProfileAgain,
    kSetRebuild,
    kDescChange,
    kGlobalCount
  };
  bool Due(Global g, double p) {
    if (!scheduled_done_[g] && time_ >= scheduled_at_[g]) {
      scheduled_done_[g] = true;
      return true;
    }
    return script_.Chance(p);
  }

  std::string SlotName(size_t index) const;
  uint64_t NewSeed() {
    // One in eight leaves the seed to the context (derived from its creation count).
    return script_.Chance(0.125) ? 0 : (script_.Next() | 1);
  }

  Options opt_;
  Random script_;  // every call the script makes
  Random split_;   // where context B's ranges split: must not change any result
  RangeWorkers workers_;
  HookCounter hook_[2];
  enl_context* ctx_[2] = {};
  std::vector<std::string> rig_names_;
  std::vector<enl_rig> rigs_[2];
  enl_profile profiles_[2][2] = {};
  enl_expressions expressions_[2] = {};
  std::vector<Slot> slots_;
  uint32_t pending_creations_ = 0;
  double scheduled_at_[kGlobalCount] = {};
  bool scheduled_done_[kGlobalCount] = {};

  // Pose buffers, one set per context, sized for the largest rig.
  std::vector<float> weights_[2];
  std::vector<enl_bone_pose> poses_[2];
  std::vector<uint32_t> bounds_;

  // The clock and what happened.
  int64_t frame_ = 0;
  double time_ = 0.0;
  bool inject_now_ = false;
  bool injected_ = false;
  int64_t hitches_ = 0, zero_frames_ = 0, checked_frames_ = 0;
  uint64_t checked_characters_ = 0, checked_values_ = 0;
  uint64_t events_[kEventCount] = {};
  uint64_t good_reloads_ = 0, bad_reloads_ = 0, desc_changes_ = 0, set_rebuilds_ = 0;
  uint64_t global_allocations_ = 0;
  uint64_t digest_ = 0xCBF29CE484222325ull;  // FNV-1a 64 offset basis
};

bool Soak::Fail(const char* format, ...) {
  char message[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(message, sizeof message, format, args);
  va_end(args);
  std::printf("soak: FAIL at frame %" PRId64 ", t = %.4f s: %s\n", frame_, time_, message);
  std::fflush(stdout);
  return false;
}

std::string Soak::SlotName(size_t index) const {
  const Slot& s = slots_[index];
  char text[160];
  std::snprintf(text, sizeof text, "character %zu (handle %u, rig %s, seed %" PRIu64 "%s)", index,
                s.c[0].id, rig_names_[s.rig].c_str(), s.seed[0],
                s.seed[0] == s.seed[1] ? "" : ", seeded differently in context B");
  return text;
}

bool Soak::Setup() {
  for (int k = 0; k < 2; ++k) {
    enl_context_desc desc{};
    desc.max_characters = opt_.characters + 8;
    desc.allocator = {HookAlloc, HookFree, &hook_[k]};
    if (enl_context_create(&desc, &ctx_[k]) != ENL_OK) return Fail("context: %s", enl_last_error());
  }
  rig_names_.push_back("builtin");
  if (!Both("enl_rig_create_builtin", [&](int k) {
        rigs_[k].emplace_back();
        return enl_rig_create_builtin(ctx_[k], &rigs_[k].back());
      }))
    return false;
  std::vector<std::string> files = opt_.rigs;
  if (!opt_.assets.empty())
    for (const char* relative : kAssetRigs)
      files.push_back((std::filesystem::path(opt_.assets) / relative).string());
  for (const std::string& path : files) {
    rig_names_.push_back(std::filesystem::path(path).stem().string());
    const std::string what = "enl_rig_create_from_file " + path;
    if (!Both(what.c_str(), [&](int k) {
          rigs_[k].emplace_back();
          return enl_rig_create_from_file(ctx_[k], path.c_str(), &rigs_[k].back());
        }))
      return false;
  }
  uint32_t most_morphs = 0, most_bones = 0;
  for (const enl_rig& rig : rigs_[0]) {
    uint32_t morphs = 0, bones = 0;
    enl_rig_get_counts(ctx_[0], rig, &morphs, &bones);
    most_morphs = std::max(most_morphs, morphs);
    most_bones = std::max(most_bones, bones);
  }
  for (int k = 0; k < 2; ++k) {
    weights_[k].resize(std::max(most_morphs, 1u));
    poses_[k].resize(std::max(most_bones, 1u));
  }
  if (!Both("enl_profile_create_from_json", [&](int k) {
        return enl_profile_create_from_json(ctx_[k], enl_builtin_profile_json(), "builtin.json",
                                            &profiles_[k][0], nullptr);
      }))
    return false;
  const std::string small = SmallProfile(0.2f, 14.0f);
  if (!Both("enl_profile_create_from_json", [&](int k) {
        return enl_profile_create_from_json(ctx_[k], small.c_str(), "small.json", &profiles_[k][1],
                                            nullptr);
      }))
    return false;
  if (!Both("enl_expressions_create", [&](int k) {
        return enl_expressions_create(ctx_[k], kExpressions,
                                      static_cast<uint32_t>(std::size(kExpressions)),
                                      &expressions_[k], nullptr);
      }))
    return false;
  for (double& t : scheduled_at_) t = script_.Uniform(1.0f, 20.0f);
  slots_.resize(opt_.characters);
  for (Slot& s : slots_) {
    const uint64_t seed = NewSeed();
    if (!CreateSlot(&s, script_.Below(static_cast<uint32_t>(rigs_[0].size())), seed, seed))
      return false;
  }
  return true;
}

bool Soak::CreateSlot(Slot* s, uint32_t rig, uint64_t seed_a, uint64_t seed_b) {
  *s = Slot{};
  s->rig = rig;
  s->seed[0] = seed_a;
  s->seed[1] = seed_b;
  const float blink_rate = script_.Chance(0.5) ? 0.0f : script_.Uniform(0.0f, 40.0f);
  if (!Both("enl_character_create", [&](int k) {
        enl_character_desc desc{};
        desc.rig = rigs_[k][rig];
        desc.seed = s->seed[k];
        desc.blink_rate_per_min = blink_rate;
        return enl_character_create(ctx_[k], &desc, &s->c[k]);
      }))
    return false;
  uint32_t morphs[2] = {}, bones[2] = {};
  for (int k = 0; k < 2; ++k) {
    enl_character_get_morph_count(ctx_[k], s->c[k], &morphs[k]);
    enl_character_get_bone_count(ctx_[k], s->c[k], &bones[k]);
  }
  if (morphs[0] != morphs[1] || bones[0] != bones[1])
    return Fail("a new character on rig %s has %u/%u morphs and %u/%u bones in the two contexts",
                rig_names_[rig].c_str(), morphs[0], morphs[1], bones[0], bones[1]);
  s->morphs = morphs[0];
  s->bones = bones[0];
  // Input bones: the forearm (which the biceps expression reads, when the rig has one by
  // that name) and two bones chosen at random.
  for (uint32_t b = 0; b < s->bones; ++b) {
    const char* name = nullptr;
    if (enl_character_get_bone_name(ctx_[0], s->c[0], b, &name) == ENL_OK &&
        std::strcmp(name, "leftLowerArm") == 0)
      s->input_poses.push_back(b);
  }
  for (int i = 0; i < 2 && s->bones > 0; ++i) s->input_poses.push_back(script_.Below(s->bones));
  return true;
}

bool Soak::GlobalEvents(float* dt) {
  const float base = 1.0f / static_cast<float>(opt_.fps);
  *dt = base;
  // Frame times wander (a game's dt is never constant); a hitch about every 30 s (a
  // fraction of a second to a few) and a pause of up to half of ENL_MAX_DT about every
  // 10 min; a dt = 0 frame (a re-evaluation) about every 10 s.
  if (script_.Chance(0.2)) *dt = base * script_.Uniform(0.5f, 1.5f);
  const bool pause = Due(kPause, base / 600.0);
  if (pause || Due(kHitch, base / 30.0)) {
    *dt = pause ? script_.Uniform(5.0f, 0.5f * ENL_MAX_DT) : script_.Uniform(0.15f, 3.0f);
    ++hitches_;
  } else if (Due(kZeroDt, base / 10.0)) {
    *dt = 0.0f;
    ++zero_frames_;
  }
  // Hot reloads: a good one about every 15 s, a bad one about every 20 s, each on one of
  // the two shared profiles.
  if (Due(kGoodReload, base / 15.0)) {
    const int p = static_cast<int>(script_.Below(2));
    const std::string json = script_.Chance(0.5)
                                 ? std::string(enl_builtin_profile_json())
                                 : SmallProfile(script_.Uniform(0, 1), script_.Uniform(4, 30));
    if (!Both("enl_profile_reload_from_json (good)", [&](int k) {
          return enl_profile_reload_from_json(ctx_[k], profiles_[k][p], json.c_str(), "reload.json",
                                              nullptr);
        }))
      return false;
    ++good_reloads_;
  }
  if (Due(kBadReload, base / 20.0)) {
    const int p = static_cast<int>(script_.Below(2));
    const char* json = kBadProfiles[script_.Below(static_cast<uint32_t>(std::size(kBadProfiles)))];
    if (!Both(
            "enl_profile_reload_from_json (bad)",
            [&](int k) {
              enl_profile_error error{};
              return enl_profile_reload_from_json(ctx_[k], profiles_[k][p], json, "bad.json",
                                                  &error);
            },
            false))
      return false;
    ++bad_reloads_;
  }
  // About every 90 s: a profile destroyed and made again (its characters fall back to the
  // built-in one), the expression set rebuilt (its characters lose it); every 45 s new
  // context-wide descs.
  if (Due(kProfileAgain, base / 90.0)) {
    const int p = static_cast<int>(script_.Below(2));
    if (!Both("enl_profile_destroy",
              [&](int k) { return enl_profile_destroy(ctx_[k], profiles_[k][p]); }))
      return false;
    const std::string json = SmallProfile(script_.Uniform(0, 1), script_.Uniform(4, 30));
    if (!Both("enl_profile_create_from_json", [&](int k) {
          return enl_profile_create_from_json(ctx_[k], json.c_str(), "again.json", &profiles_[k][p],
                                              nullptr);
        }))
      return false;
  }
  if (Due(kSetRebuild, base / 90.0)) {
    if (!Both("enl_expressions_destroy",
              [&](int k) { return enl_expressions_destroy(ctx_[k], expressions_[k]); }))
      return false;
    const uint32_t count = 1 + script_.Below(static_cast<uint32_t>(std::size(kExpressions)));
    if (!Both("enl_expressions_create", [&](int k) {
          return enl_expressions_create(ctx_[k], kExpressions, count, &expressions_[k], nullptr);
        }))
      return false;
    ++set_rebuilds_;
  }
  if (Due(kDescChange, base / 45.0)) {
    enl_affect_desc affect = ENL_AFFECT_DESC_DEFAULT;
    if (script_.Chance(0.7)) {
      float* fields[] = {&affect.emotion_rise_s, &affect.emotion_decay_s, &affect.mood_s,
                         &affect.pain_rise_s,    &affect.pain_fall_s,     &affect.fatigue_rise_s,
                         &affect.fatigue_fall_s};
      for (float* f : fields) *f = std::exp(script_.Uniform(std::log(0.02f), std::log(300.0f)));
    }
    if (!Both("enl_context_set_affect_desc",
              [&](int k) { return enl_context_set_affect_desc(ctx_[k], &affect); }))
      return false;
    enl_gaze_desc gaze = ENL_GAZE_DESC_DEFAULT;
    if (script_.Chance(0.7)) {
      gaze.head_yaw_limit_deg = script_.Uniform(0, 120);
      gaze.eye_yaw_limit_deg = script_.Uniform(5, 55);
      gaze.eyes_only_deg = script_.Uniform(0, gaze.eye_yaw_limit_deg);
      gaze.eye_speed_deg_s = script_.Uniform(50, 2000);
      gaze.head_yaw_speed_deg_s = script_.Uniform(10, 2000);
      gaze.neck_share = script_.Uniform(0, 1);
      gaze.shift_blink_probability = script_.Uniform(0, 1);
      gaze.lid_follow_down = script_.Uniform(0, 1);
    }
    if (!Both("enl_context_set_gaze_desc",
              [&](int k) { return enl_context_set_gaze_desc(ctx_[k], &gaze); }))
      return false;
    ++desc_changes_;
  }
  return true;
}

bool Soak::CharacterEvent(Slot& s) {
  double total = 0;
  for (const EventKind& kind : kEvents) total += kind.weight;
  double pick = script_.Unit() * total;
  int e = 0;
  while (e < kEventCount - 1 && pick >= kEvents[e].weight) pick -= kEvents[e++].weight;
  ++events_[e];
  switch (static_cast<Event>(e)) {
    case kState: {
      const int32_t state = static_cast<int32_t>(script_.Below(5));
      const float lo = state <= ENL_STATE_PAIN ? 0.0f : -1.0f;
      const float v =
          script_.Chance(0.3) ? (script_.Chance(0.5) ? lo : 1.0f) : script_.Uniform(lo, 1.0f);
      return Both("enl_character_set_state",
                  [&](int k) { return enl_character_set_state(ctx_[k], s.c[k], state, v); });
    }
    case kEmotion: {
      const int32_t emotion = static_cast<int32_t>(script_.Below(ENL_EMOTION_COUNT));
      const float v = script_.Chance(0.4) ? 0.0f : script_.Uniform(0, 1);
      return Both("enl_character_set_emotion",
                  [&](int k) { return enl_character_set_emotion(ctx_[k], s.c[k], emotion, v); });
    }
    case kEmotionByName: {
      const char* name = enl_emotion_name(static_cast<int32_t>(script_.Below(ENL_EMOTION_COUNT)));
      const float v = script_.Uniform(0, 1);
      return Both("enl_character_set_emotion_by_name", [&](int k) {
        return enl_character_set_emotion_by_name(ctx_[k], s.c[k], name, v);
      });
    }
    case kTargetStill:
    case kTargetMoving: {
      // Anywhere around the character, behind its head too, from 0.3 to 5 m away.
      s.moving_target = e == kTargetMoving;
      s.target_phase = script_.Uniform(-kPi, kPi);
      s.target_speed = script_.Uniform(-3, 3);  // rad/s: slow drifts to fast circling
      s.target_radius = script_.Uniform(0.3f, 5.0f);
      s.target_height = script_.Uniform(0.0f, 3.0f);
      const float p[3] = {s.position[0] + s.target_radius * std::sin(s.target_phase),
                          s.position[1] + s.target_height,
                          s.position[2] + s.target_radius * std::cos(s.target_phase)};
      return Both("enl_character_set_attention_target",
                  [&](int k) { return enl_character_set_attention_target(ctx_[k], s.c[k], p); });
    }
    case kTargetClear:
      s.moving_target = false;
      return Both("enl_character_clear_attention_target",
                  [&](int k) { return enl_character_clear_attention_target(ctx_[k], s.c[k]); });
    case kConversation: {
      const int32_t mode = static_cast<int32_t>(script_.Below(3));
      return Both("enl_character_set_conversation_mode", [&](int k) {
        return enl_character_set_conversation_mode(ctx_[k], s.c[k], mode);
      });
    }
    case kBlink:
      return Both("enl_character_request_blink",
                  [&](int k) { return enl_character_request_blink(ctx_[k], s.c[k]); });
    case kWink: {
      const int32_t eye = static_cast<int32_t>(script_.Below(2));
      const float hold = script_.Chance(0.1) ? script_.Uniform(2, 60) : script_.Uniform(0, 1);
      return Both("enl_character_request_wink",
                  [&](int k) { return enl_character_request_wink(ctx_[k], s.c[k], eye, hold); });
    }
    case kBlinkRate: {
      const float rate = script_.Chance(0.1) ? 0.0f : script_.Uniform(0, 60);
      return Both("enl_character_set_blink_rate",
                  [&](int k) { return enl_character_set_blink_rate(ctx_[k], s.c[k], rate); });
    }
    case kGrip: {
      const int32_t hand = static_cast<int32_t>(script_.Below(2));
      const float tension = script_.Uniform(0, 1);
      return Both("enl_character_set_grip",
                  [&](int k) { return enl_character_set_grip(ctx_[k], s.c[k], hand, tension); });
    }
    case kGripHold: {
      const int32_t hand = static_cast<int32_t>(script_.Below(2));
      const int32_t holding = script_.Chance(0.6) ? 1 : 0;
      const float tension = script_.Uniform(0, 1);
      return Both("enl_character_set_grip_hold", [&](int k) {
        return enl_character_set_grip_hold(ctx_[k], s.c[k], hand, holding, tension);
      });
    }
    case kInputBones: {
      // Offsets up to 90 degrees about a random axis (or full local transforms), fed for
      // the expressions to read.
      enl_bone_pose poses[4];
      uint32_t n = 0;
      const int32_t space = script_.Chance(0.5) ? ENL_BONE_SPACE_OFFSET : ENL_BONE_SPACE_LOCAL;
      for (uint32_t index : s.input_poses) {
        if (n == std::size(poses)) break;
        if (enl_character_get_bone_poses(ctx_[0], s.c[0], ENL_BONE_SPACE_LOCAL, poses_[0].data(),
                                         static_cast<uint32_t>(poses_[0].size())) != ENL_OK)
          return Fail("enl_character_get_bone_poses: %s", enl_last_error());
        enl_bone_pose p = poses_[0][index];
        float axis[3] = {script_.Uniform(-1, 1), script_.Uniform(-1, 1), script_.Uniform(-1, 1)};
        const float length = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        const float half = 0.5f * script_.Uniform(0, 0.5f * kPi);
        for (int i = 0; i < 3; ++i)
          p.rotation[i] = length > 1e-3f ? std::sin(half) * axis[i] / length : 0.0f;
        p.rotation[3] = length > 1e-3f ? std::cos(half) : 1.0f;
        if (space == ENL_BONE_SPACE_OFFSET) {
          for (int i = 0; i < 3; ++i) p.translation[i] = script_.Uniform(-0.01f, 0.01f);
          for (int i = 0; i < 3; ++i) p.scale[i] = script_.Uniform(0.9f, 1.1f);
        }
        poses[n++] = p;
      }
      return Both("enl_character_set_input_bones", [&](int k) {
        return enl_character_set_input_bones(ctx_[k], s.c[k], space, poses, n);
      });
    }
    case kClearInputBones:
      return Both("enl_character_clear_input_bones",
                  [&](int k) { return enl_character_clear_input_bones(ctx_[k], s.c[k]); });
    case kExpressionSet: {
      const bool on = script_.Chance(0.7);
      return Both("enl_character_set_expressions", [&](int k) {
        return enl_character_set_expressions(ctx_[k], s.c[k],
                                             on ? expressions_[k] : enl_expressions{0});
      });
    }
    case kProfile: {
      const uint32_t p = script_.Below(3);  // 0: the built-in profile
      return Both("enl_character_set_profile", [&](int k) {
        return enl_character_set_profile(ctx_[k], s.c[k],
                                         p == 0 ? enl_profile{0} : profiles_[k][p - 1]);
      });
    }
    case kOverride: {
      const OverrideOutput& o =
          kOverrides[script_.Below(static_cast<uint32_t>(std::size(kOverrides)))];
      const float v = script_.Uniform(o.lo, o.hi);
      return Both("enl_character_set_profile_override", [&](int k) {
        return enl_character_set_profile_override(ctx_[k], s.c[k], o.name, v);
      });
    }
    case kClearOverrides:
      return Both("enl_character_clear_profile_overrides",
                  [&](int k) { return enl_character_clear_profile_overrides(ctx_[k], s.c[k]); });
    case kBreathing: {
      const float rate = script_.Uniform(4, 40), depth = script_.Uniform(0, 3);
      return Both("enl_character_set_breathing",
                  [&](int k) { return enl_character_set_breathing(ctx_[k], s.c[k], rate, depth); });
    }
    case kIdleNoise: {
      const float amplitude = script_.Uniform(0, 5), frequency = script_.Uniform(0.1f, 5);
      return Both("enl_character_set_idle_noise", [&](int k) {
        return enl_character_set_idle_noise(ctx_[k], s.c[k], amplitude, frequency);
      });
    }
    case kGazeWander: {
      const float rate = script_.Uniform(0, 240), amplitude = script_.Uniform(0, 2);
      return Both("enl_character_set_gaze_wander", [&](int k) {
        return enl_character_set_gaze_wander(ctx_[k], s.c[k], rate, amplitude);
      });
    }
    case kEyeOutput: {
      const int32_t output = static_cast<int32_t>(script_.Below(4));
      return Both("enl_character_set_eye_output",
                  [&](int k) { return enl_character_set_eye_output(ctx_[k], s.c[k], output); });
    }
    case kWorldTransform: {
      // Placed, turned and scaled (0.5x to 2x) in the world; as its root or as the chest
      // the engine posed.
      const float yaw = script_.Uniform(-kPi, kPi), scale = script_.Uniform(0.5f, 2.0f);
      const float c = scale * std::cos(yaw), sn = scale * std::sin(yaw);
      const int32_t space = script_.Chance(0.8) ? ENL_WORLD_ROOT : ENL_WORLD_NECK_PARENT;
      s.position[0] = script_.Uniform(-20, 20);
      s.position[1] = space == ENL_WORLD_ROOT ? 0.0f : 1.4f;
      s.position[2] = script_.Uniform(-20, 20);
      const float m[16] = {
          c, 0, -sn, 0, 0, scale, 0, 0, sn, 0, c, 0, s.position[0], s.position[1], s.position[2],
          1};
      if (space == ENL_WORLD_NECK_PARENT) s.position[1] = 0.0f;
      return Both("enl_character_set_world_transform", [&](int k) {
        return enl_character_set_world_transform(ctx_[k], s.c[k], space, m);
      });
    }
    case kRecreate:
      // Gone now, back in a few frames (possibly on another rig): the dense order of both
      // contexts changes, and must change alike.
      if (!Both("enl_character_destroy",
                [&](int k) { return enl_character_destroy(ctx_[k], s.c[k]); }))
        return false;
      s.alive = false;
      ++pending_creations_;
      return true;
    case kEventCount:
      break;
  }
  return true;
}

bool Soak::Frame(float dt) {
  // Characters come back about a second after they went (per frame, one chance in fps).
  if (pending_creations_ > 0 && script_.Chance(1.0 / opt_.fps)) {
    for (Slot& s : slots_) {
      if (s.alive) continue;
      const uint64_t seed = NewSeed();
      if (!CreateSlot(&s, script_.Below(static_cast<uint32_t>(rigs_[0].size())), seed, seed))
        return false;
      --pending_creations_;
      break;
    }
  }
  if (inject_now_ && opt_.inject == "seed") {
    // Fault injection (a test of the soak itself): the first character is made again with
    // a seed that differs in context B.
    Slot& s = slots_[0];
    if (!s.alive) --pending_creations_;
    if (s.alive && !Both("enl_character_destroy",
                         [&](int k) { return enl_character_destroy(ctx_[k], s.c[k]); }))
      return false;
    const uint64_t seed = script_.Next() | 1;
    if (!CreateSlot(&s, s.rig, seed, seed + 2)) return false;
  }
  const double p_event = kEventsPerSecond * (dt > 0 ? static_cast<double>(dt) : 1.0 / opt_.fps);
  for (Slot& s : slots_) {
    if (!s.alive) continue;
    if (script_.Chance(p_event) && !CharacterEvent(s)) return false;
    if (s.alive && s.moving_target) {
      const float a =
          s.target_phase + s.target_speed * static_cast<float>(std::fmod(time_, 1000.0));
      const float p[3] = {s.position[0] + s.target_radius * std::sin(a),
                          s.position[1] + s.target_height,
                          s.position[2] + s.target_radius * std::cos(a)};
      if (!Both("enl_character_set_attention_target (moving)",
                [&](int k) { return enl_character_set_attention_target(ctx_[k], s.c[k], p); }))
        return false;
    }
  }
  return true;
}

bool Soak::Update(float dt_a, float dt_b) {
  uint32_t counts[2] = {};
  for (int k = 0; k < 2; ++k) enl_context_get_character_count(ctx_[k], &counts[k]);
  if (counts[0] != counts[1])
    return Fail("the contexts hold %u and %u characters", counts[0], counts[1]);
  // Context B in ranges split at random points (empty ranges included).
  const uint32_t n = counts[1];
  bounds_.assign(1, 0);
  for (int k = 1; k < workers_.count(); ++k) bounds_.push_back(split_.Below(n + 1));
  bounds_.push_back(n);
  std::sort(bounds_.begin(), bounds_.end());
  for (HookCounter& h : hook_) h.counting = true;
  workers_.Start(ctx_[1], dt_b, bounds_);
  enl_result a = ENL_OK;
  {
    enliven::test::CountAllocations count;
    a = enl_context_update(ctx_[0], dt_a);
    global_allocations_ += count.count();
  }
  const enl_result b = workers_.Wait();
  for (HookCounter& h : hook_) h.counting = false;
  if (a != ENL_OK)
    return Fail("enl_context_update: %s: %s", enl_result_string(a), enl_last_error());
  if (b != ENL_OK) return Fail("enl_context_update_range: %s", enl_result_string(b));
  return true;
}

bool Soak::CheckSlot(size_t index) {
  const Slot& s = slots_[index];
  for (int k = 0; k < 2; ++k) {
    if (enl_character_get_morph_weights(ctx_[k], s.c[k], weights_[k].data(),
                                        static_cast<uint32_t>(weights_[k].size())) != ENL_OK ||
        enl_character_get_bone_poses(ctx_[k], s.c[k], ENL_BONE_SPACE_LOCAL, poses_[k].data(),
                                     static_cast<uint32_t>(poses_[k].size())) != ENL_OK)
      return Fail("%s: reading the pose: %s", SlotName(index).c_str(), enl_last_error());
  }
  if (inject_now_ && index == 0 && opt_.inject == "bad-value") {
    // Fault injection: a test of the checker, since the library refuses to make a NaN.
    for (auto& w : weights_) w[0] = std::nanf("");
  }
  const char* name = nullptr;
  if (std::memcmp(weights_[0].data(), weights_[1].data(), s.morphs * sizeof(float)) != 0) {
    for (uint32_t i = 0; i < s.morphs; ++i) {
      const float a = weights_[0][i], b = weights_[1][i];
      if (std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b)) continue;
      enl_character_get_morph_name(ctx_[0], s.c[0], i, &name);
      return Fail(
          "%s: morph weight %u '%s' differs: %.9g (0x%08x) on 1 thread, %.9g (0x%08x) on %d "
          "threads",
          SlotName(index).c_str(), i, name, a, std::bit_cast<uint32_t>(a), b,
          std::bit_cast<uint32_t>(b), opt_.threads);
    }
  }
  if (std::memcmp(poses_[0].data(), poses_[1].data(), s.bones * sizeof(enl_bone_pose)) != 0) {
    for (uint32_t i = 0; i < s.bones; ++i) {
      const float* a = poses_[0][i].translation;  // translation, rotation, scale: 10 floats
      const float* b = poses_[1][i].translation;
      for (int j = 0; j < 10; ++j) {
        if (std::bit_cast<uint32_t>(a[j]) == std::bit_cast<uint32_t>(b[j])) continue;
        enl_character_get_bone_name(ctx_[0], s.c[0], i, &name);
        const char* part = j < 3 ? "translation" : j < 7 ? "rotation" : "scale";
        const int component = j < 3 ? j : j < 7 ? j - 3 : j - 7;
        return Fail(
            "%s: bone %u '%s' %s[%d] differs: %.9g (0x%08x) on 1 thread, %.9g (0x%08x) on %d "
            "threads",
            SlotName(index).c_str(), i, name, part, component, a[j], std::bit_cast<uint32_t>(a[j]),
            b[j], std::bit_cast<uint32_t>(b[j]), opt_.threads);
      }
      if (poses_[0][i].bone_index != poses_[1][i].bone_index)
        return Fail("%s: pose %u is of bone %u on 1 thread, %u on %d threads",
                    SlotName(index).c_str(), i, poses_[0][i].bone_index, poses_[1][i].bone_index,
                    opt_.threads);
    }
  }
  // The same bits in both: the header's promises, checked once.
  for (uint32_t i = 0; i < s.morphs; ++i) {
    const float w = weights_[0][i];
    if (!(w >= 0.0f && w <= 1.0f)) {
      enl_character_get_morph_name(ctx_[0], s.c[0], i, &name);
      return Fail("%s: morph weight %u '%s' is %.9g, outside [0, 1]", SlotName(index).c_str(), i,
                  name, w);
    }
  }
  for (uint32_t i = 0; i < s.bones; ++i) {
    const enl_bone_pose& p = poses_[0][i];
    const float* r = p.rotation;
    const float norm = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    bool finite = std::isfinite(norm);
    for (int j = 0; j < 3; ++j)
      finite = finite && std::isfinite(p.translation[j]) && std::isfinite(p.scale[j]);
    if (!finite || std::fabs(norm - 1.0f) > kUnitTolerance) {
      enl_character_get_bone_name(ctx_[0], s.c[0], i, &name);
      return Fail(
          "%s: bone %u '%s': translation (%g, %g, %g), rotation (%g, %g, %g, %g) |q| = %g, "
          "scale (%g, %g, %g): %s",
          SlotName(index).c_str(), i, name, p.translation[0], p.translation[1], p.translation[2],
          r[0], r[1], r[2], r[3], norm, p.scale[0], p.scale[1], p.scale[2],
          finite ? "rotation not unit" : "not finite");
    }
  }
  // FNV-1a over 32-bit words of the weights and poses: the run's digest, to compare runs.
  const auto mix = [this](const void* data, size_t bytes) {
    const auto* words = static_cast<const uint32_t*>(data);
    for (size_t i = 0; i < bytes / 4; ++i) digest_ = (digest_ ^ words[i]) * 0x100000001B3ull;
  };
  mix(weights_[0].data(), s.morphs * sizeof(float));
  mix(poses_[0].data(), s.bones * sizeof(enl_bone_pose));
  ++checked_characters_;
  checked_values_ += s.morphs + 10ull * s.bones;
  return true;
}

bool Soak::Check() {
  for (HookCounter& h : hook_) h.counting = true;
  bool ok = true;
  {
    enliven::test::CountAllocations count;
    for (size_t i = 0; i < slots_.size() && ok; ++i)
      if (slots_[i].alive) ok = CheckSlot(i);
    global_allocations_ += count.count();
  }
  for (HookCounter& h : hook_) h.counting = false;
  ++checked_frames_;
  return ok;
}

int Soak::Run() {
  if (!Setup()) return 1;
  std::string rigs;
  for (size_t i = 0; i < rig_names_.size(); ++i) {
    if (i) rigs.append(", ");
    rigs.append(rig_names_[i]);
  }
  std::printf(
      "soak: %u characters on %zu rig%s (%s), %.0f s simulated at %d fps, seed %" PRIu64
      "; context A: enl_context_update on 1 thread; context B: enl_context_update_range on "
      "%d threads; checked every %s\n",
      opt_.characters, rig_names_.size(), rig_names_.size() == 1 ? "" : "s", rigs.c_str(),
      opt_.seconds, opt_.fps, opt_.seed, opt_.threads,
      opt_.check_every == 1 ? "frame" : (std::to_string(opt_.check_every) + "th frame").c_str());
  std::fflush(stdout);
  const double inject_at = opt_.inject_at >= 0 ? opt_.inject_at : 0.5 * opt_.seconds;
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double next_progress = opt_.seconds / 10.0;
  while (time_ < opt_.seconds) {
    inject_now_ = !opt_.inject.empty() && !injected_ && time_ >= inject_at;
    float dt = 0;
    if (!GlobalEvents(&dt) || !Frame(dt)) return 1;
    // Fault injection: context B skips this frame's dt.
    const float dt_b = inject_now_ && opt_.inject == "dt" ? 0.0f : dt;
    if (!Update(dt, dt_b)) return 1;
    time_ += dt;
    const bool last = time_ >= opt_.seconds;
    if ((frame_ % opt_.check_every == 0 || last || inject_now_) && !Check()) return 1;
    if (global_allocations_ + workers_.allocations() + hook_[0].count + hook_[1].count != 0) {
      Fail("heap allocations during updates or pose reads: %" PRIu64 " (global heap), %" PRIu64
           " and %" PRIu64 " (the contexts' allocator hooks)",
           global_allocations_ + workers_.allocations(), hook_[0].count.load(),
           hook_[1].count.load());
      return 1;
    }
    injected_ = injected_ || inject_now_;
    ++frame_;
    if (!opt_.quiet && time_ >= next_progress && !last) {
      std::printf("soak: %5.1f%%  t = %.0f s, %" PRId64 " frames, wall %.1f s\n",
                  100.0 * time_ / opt_.seconds, time_, frame_, wall());
      std::fflush(stdout);
      next_progress += opt_.seconds / 10.0;
    }
  }
  std::string events;
  uint64_t total = 0;
  for (int e = 0; e < kEventCount; ++e) {
    total += events_[e];
    events.append(e ? ", " : "")
        .append(kEvents[e].name)
        .append(" ")
        .append(std::to_string(events_[e]));
  }
  std::printf("soak: ran %.1f s simulated in %" PRId64 " frames (%" PRId64 " hitches, %" PRId64
              " dt=0 frames), wall %.1f s\n",
              time_, frame_, hitches_, zero_frames_, wall());
  std::printf("soak: %" PRIu64 " character events (%s); %" PRIu64 " good and %" PRIu64
              " bad profile reloads, %" PRIu64 " expression set rebuilds, %" PRIu64
              " context desc changes\n",
              total, events.c_str(), good_reloads_, bad_reloads_, set_rebuilds_, desc_changes_);
  std::printf("soak: ok: %" PRId64 " frames checked, %" PRIu64 " character poses (%" PRIu64
              " values) bit-identical on 1 and %d threads, every weight in [0, 1], every rotation "
              "unit, every translation and scale finite; 0 heap allocations in updates and reads; "
              "digest %016" PRIx64 "\n",
              checked_frames_, checked_characters_, checked_values_, opt_.threads, digest_);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{
      "Enliven soak: a seeded random game-AI script on two contexts, one updated on 1 "
      "thread and one in ranges on several, compared bit for bit every frame"};
  app.add_option("--characters", opt.characters, "Characters alive at once")
      ->check(CLI::Range(1u, 100000u));
  app.add_option("--seconds", opt.seconds, "Simulated seconds")->check(CLI::Range(0.0, 1e7));
  app.add_option("--fps", opt.fps, "Frames per simulated second (before jitter, hitches)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--seed", opt.seed, "The script's seed");
  app.add_option("--threads", opt.threads, "Threads updating context B")->check(CLI::Range(2, 8));
  app.add_option("--check-every", opt.check_every, "Compare and check every k-th frame")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--rig", opt.rigs, "Also put characters on this glTF/VRM file (repeatable)")
      ->check(CLI::ExistingFile);
  app.add_option("--assets", opt.assets,
                 "Also the five real rigs of this folder (shared/assets; \"\": none)");
  app.add_option("--inject", opt.inject,
                 "A test of the soak itself: make the contexts differ (dt: B skips one dt; "
                 "seed: one character seeded differently in B) or a bad value (bad-value)")
      ->check(CLI::IsMember({"", "dt", "seed", "bad-value"}));
  app.add_option("--inject-at", opt.inject_at,
                 "Simulated second of the injection (default: half way)");
  app.add_flag("--quiet", opt.quiet, "No progress lines");
  CLI11_PARSE(app, argc, argv);
  Soak soak(opt);
  return soak.Run();
}
