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
// the contexts' allocator hooks, and must be zero. Over the whole run no channel Enliven
// animates all the time (blinks, breathing, the head) may stay still for a window, the
// pose figures of the first and the last simulated hour must agree within their noise
// (soak_checks.h), and with --replay the whole script runs again in fresh contexts and
// must give the same digest.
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
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "enliven/enliven.h"
#include "soak/soak_checks.h"
#include "support/allocation_counter.h"

namespace {

using enliven::soak::HourStats;
using enliven::soak::RigChannels;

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
  double stuck_window = 600.0;
  bool replay = false;
};

/// A run's digest every kCheckpointEvery checked frames, for the replay to find where it
/// first differs.
struct Checkpoint {
  int64_t frame;
  double time;
  uint64_t digest;
};
constexpr int64_t kCheckpointEvery = 64;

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

  // What the script has set that may legitimately hold a channel still (the stuck watch's
  // excuses): the base blink rate per minute, the blink_rate_scale override (-1: none),
  // the idle noise amplitude and the breathing depth it gave.
  float blink_rate = 15.0f, blink_scale = -1.0f, idle_amplitude = 1.0f, breathing_depth = 1.0f;
  enliven::soak::StuckWatch watch;
  // Pose events for the hour figures: a blink is both lids closing past 0.5 (armed again
  // below 0.45), a breath the breastbone's swell falling below 0.3 of its peak (armed
  // again once it has risen from its trough by 0.1 of that peak).
  bool lids_open = true, inhaling = false;
  float swell_peak = 0.0f, last_swell_peak = 0.0f, swell_trough = 0.0f;
  double last_sample = 0.0;
  // --inject stuck: the pose the checker is shown for this character from then on.
  bool held = false;
  std::vector<float> held_weights;
  std::vector<enl_bone_pose> held_poses;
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
  /// A first run records its checkpoints into `record`; a replay compares with `expect`
  /// (either may be null).
  Soak(const Options& options, std::vector<Checkpoint>* record,
       const std::vector<Checkpoint>* expect)
      : opt_(options),
        script_(options.seed),
        split_(options.seed ^ 0x5EEDull),
        workers_(options.threads),
        record_(record),
        expect_(expect) {}
  ~Soak() {
    for (enl_context* c : ctx_) enl_context_destroy(c);
  }
  Soak(const Soak&) = delete;
  Soak& operator=(const Soak&) = delete;

  int Run();
  uint64_t digest() const { return digest_; }

 private:
  bool Setup();
  bool CreateSlot(Slot* s, uint32_t rig, uint64_t seed_a, uint64_t seed_b);
  bool Frame(float dt);
  bool CharacterEvent(Slot& s);
  bool GlobalEvents(float* dt);
  bool Update(float dt_a, float dt_b);
  bool Check();
  bool CheckSlot(size_t index);
  bool WatchSlot(size_t index);
  void SampleSlot(size_t index);
  bool Excused(const Slot& s, int channel) const;
  bool Checkpoints();
  bool CompareEventRates();
  bool CompareHours();
  void ReportStuckWatch() const;
  bool Fail(const char* format, ...) __attribute__((format(printf, 2, 3)));
  bool InjectActive(const char* kind) const {
    return (inject_now_ || injected_) && opt_.inject == kind;
  }
  /// 0 in the first simulated hour, 1 in the last, -1 between them or in a run under 2 h.
  int Hour(double t) const { return hours_ ? hours_->HourOf(t) : -1; }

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
    bool due = false;
    if (!scheduled_done_[g] && time_ >= scheduled_at_[g]) {
      scheduled_done_[g] = true;
      due = true;
    } else {
      due = script_.Chance(p);
    }
    if (due && Hour(time_) >= 0) ++hour_counts_[Hour(time_)].global[g];
    return due;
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
  std::vector<RigChannels> rig_channels_;  // resolved at each rig's first character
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

  // The replay's checkpoints.
  std::vector<Checkpoint>* record_ = nullptr;
  const std::vector<Checkpoint>* expect_ = nullptr;
  size_t next_checkpoint_ = 0;

  // The stuck watch: simulated seconds each kind of channel was watched, and excused.
  double watched_s_[enliven::soak::kWatchedCount] = {};
  double excused_s_[enliven::soak::kWatchedCount] = {};
  int stuck_slot_ = -1;  // --inject stuck: the character whose pose is held

  // The first and the last hour (runs of at least 2 h): the pose figures, and what the
  // script did in each (to show that its rates do not change: else the figures' test
  // would mean nothing). Per-character events per character-second of the script's clock;
  // global events per frame.
  std::unique_ptr<HourStats> hours_;
  struct HourCounts {
    double character_seconds = 0, frames = 0;
    uint64_t events[kEventCount] = {};
    uint64_t global[kGlobalCount] = {};
  };
  HourCounts hour_counts_[2];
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
  std::vector<uint32_t> morph_counts;
  for (const enl_rig& rig : rigs_[0]) {
    uint32_t morphs = 0, bones = 0;
    enl_rig_get_counts(ctx_[0], rig, &morphs, &bones);
    most_morphs = std::max(most_morphs, morphs);
    most_bones = std::max(most_bones, bones);
    morph_counts.push_back(morphs);
  }
  rig_channels_.resize(rigs_[0].size());
  // The replay only compares digests: the figures are the first run's.
  if (opt_.seconds >= 7200.0 && expect_ == nullptr)
    hours_ = std::make_unique<HourStats>(opt_.seconds, morph_counts, rig_names_);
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
  s->blink_rate = blink_rate == 0.0f ? 15.0f : blink_rate;  // the desc's 0 means 15
  s->last_sample = time_;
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
  if (opt_.inject == "stuck") {  // filled where nothing may allocate
    s->held_weights.reserve(s->morphs);
    s->held_poses.reserve(s->bones);
  }
  if (!rig_channels_[rig].resolved) {
    std::string error;
    if (!enliven::soak::ResolveRigChannels(ctx_[0], rigs_[0][rig], s->c[0], &rig_channels_[rig],
                                           &error))
      return Fail("rig %s: %s", rig_names_[rig].c_str(), error.c_str());
    if (hours_) hours_->SetMorphNames(rig, rig_channels_[rig].morph_names);
  }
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
  if (Hour(time_) >= 0) ++hour_counts_[Hour(time_)].events[e];
  if (InjectActive("drift")) {
    // Fault injection (a test of the hours' figures): from then on the AI exhausts and hurts
    // every character, at each of its events (which stay as they were, and their rates),
    // and a state event of fatigue or pain sets it to 1.
    for (const int32_t state : {ENL_STATE_FATIGUE, ENL_STATE_PAIN})
      if (!Both("enl_character_set_state (drift)",
                [&](int k) { return enl_character_set_state(ctx_[k], s.c[k], state, 1.0f); }))
        return false;
  }
  switch (static_cast<Event>(e)) {
    case kState: {
      const int32_t state = static_cast<int32_t>(script_.Below(5));
      const float lo = state <= ENL_STATE_PAIN ? 0.0f : -1.0f;
      float v = script_.Chance(0.3) ? (script_.Chance(0.5) ? lo : 1.0f) : script_.Uniform(lo, 1.0f);
      if (InjectActive("drift") && state <= ENL_STATE_PAIN) v = 1.0f;  // see above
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
      s.blink_rate = rate;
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
      if (std::strcmp(o.name, "blink_rate_scale") == 0) s.blink_scale = v;
      return Both("enl_character_set_profile_override", [&](int k) {
        return enl_character_set_profile_override(ctx_[k], s.c[k], o.name, v);
      });
    }
    case kClearOverrides:
      s.blink_scale = -1.0f;
      return Both("enl_character_clear_profile_overrides",
                  [&](int k) { return enl_character_clear_profile_overrides(ctx_[k], s.c[k]); });
    case kBreathing: {
      const float rate = script_.Uniform(4, 40), depth = script_.Uniform(0, 3);
      s.breathing_depth = depth;
      return Both("enl_character_set_breathing",
                  [&](int k) { return enl_character_set_breathing(ctx_[k], s.c[k], rate, depth); });
    }
    case kIdleNoise: {
      const float amplitude = script_.Uniform(0, 5), frequency = script_.Uniform(0.1f, 5);
      s.idle_amplitude = amplitude;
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
  const double step = dt > 0 ? static_cast<double>(dt) : 1.0 / opt_.fps;
  const double p_event = kEventsPerSecond * step;
  HourCounts* counts = Hour(time_) >= 0 ? &hour_counts_[Hour(time_)] : nullptr;
  if (counts) counts->frames += 1;
  for (Slot& s : slots_) {
    if (!s.alive) continue;
    if (counts) counts->character_seconds += step;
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
  Slot& s = slots_[index];
  for (int k = 0; k < 2; ++k) {
    if (enl_character_get_morph_weights(ctx_[k], s.c[k], weights_[k].data(),
                                        static_cast<uint32_t>(weights_[k].size())) != ENL_OK ||
        enl_character_get_bone_poses(ctx_[k], s.c[k], ENL_BONE_SPACE_LOCAL, poses_[k].data(),
                                     static_cast<uint32_t>(poses_[k].size())) != ENL_OK)
      return Fail("%s: reading the pose: %s", SlotName(index).c_str(), enl_last_error());
  }
  if (InjectActive("stuck") && static_cast<int>(index) == stuck_slot_) {
    // Fault injection (a test of the stuck watch): from then on the checker is shown this
    // character's pose as it was at the injection (or at its first frame once made again).
    if (!s.held) {
      s.held_weights.assign(weights_[0].begin(), weights_[0].begin() + s.morphs);
      s.held_poses.assign(poses_[0].begin(), poses_[0].begin() + s.bones);
      s.held = true;
    }
    for (int k = 0; k < 2; ++k) {
      std::copy(s.held_weights.begin(), s.held_weights.end(), weights_[k].begin());
      std::copy(s.held_poses.begin(), s.held_poses.end(), poses_[k].begin());
    }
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
  if (!WatchSlot(index)) return false;
  SampleSlot(index);
  return true;
}

bool Soak::Excused(const Slot& s, int channel) const {
  using namespace enliven::soak;
  switch (channel) {
    case kBlinkLeft:
    case kBlinkRight: {
      // Spontaneous blinks at the lowest rate the script's settings allow: its base rate
      // times the profile's blink_rate_scale, whose base is 1 (or the override) and which
      // fear lowers by at most 0.25 (the built-in profile; the small one has no terms).
      // Excused when a window expects fewer than 20 (the chance of none is then below
      // e^-20 even for Poisson blinks; Enliven's intervals are more regular).
      const float scale = std::max(0.0f, (s.blink_scale >= 0.0f ? s.blink_scale : 1.0f) - 0.25f);
      return s.blink_rate * scale * opt_.stuck_window / 60.0 < 20.0;
    }
    case kBreath:
      // Depth multiplies the whole breathing motion; the profile's terms take at most half.
      return s.breathing_depth < 0.01f;
    case kHead:
      // With a still target (or none and the wander at rest) only the idle noise moves the
      // head: at 0.02 of its default it is ~0.01 degree, 0.3 of that while tracking.
      return s.idle_amplitude < 0.02f;
    default:
      return false;
  }
}

bool Soak::WatchSlot(size_t index) {
  using namespace enliven::soak;
  Slot& s = slots_[index];
  const RigChannels& rig = rig_channels_[s.rig];
  StuckWatch& w = s.watch;
  const double elapsed = time_ - s.last_sample;
  for (int ch = 0; ch < kWatchedCount; ++ch) {
    float v[4];
    const int n = ReadChannel(rig, ch, weights_[0].data(), poses_[0].data(), v);
    if (n == 0) continue;
    watched_s_[ch] += elapsed;
    const float epsilon = ch == kBlinkLeft || ch == kBlinkRight ? kWeightEpsilon : kBoneEpsilon;
    bool moved = !w.started;
    for (int k = 0; k < n && !moved; ++k) moved = std::fabs(v[k] - w.ref[ch][k]) > epsilon;
    if (Excused(s, ch)) {
      excused_s_[ch] += elapsed;
      moved = true;  // the window starts again when the excuse ends
    }
    if (moved) {
      std::copy(v, v + n, w.ref[ch]);
      w.since[ch] = time_;
      continue;
    }
    if (time_ - w.since[ch] <= opt_.stuck_window) continue;
    const char* name = nullptr;
    std::string what;
    if (ch == kBlinkLeft || ch == kBlinkRight) {
      const int32_t m = rig.blink[ch - kBlinkLeft];
      what = std::string("morph ").append(std::to_string(m)).append(" '");
      what.append(rig.morph_names[static_cast<size_t>(m)]).append("'");
    } else {
      const int32_t b = ch == kHead ? rig.head : rig.breath;
      enl_character_get_bone_name(ctx_[0], s.c[0], static_cast<uint32_t>(b), &name);
      what = std::string("bone ").append(std::to_string(b)).append(" '").append(name ? name : "");
      what.append(n == 3 ? "' scale" : "' rotation");
    }
    std::string value;
    for (int k = 0; k < n; ++k) value.append(k ? ", " : "").append(std::to_string(v[k]));
    return Fail(
        "%s: %s (%s) stuck: it has moved by no more than %g since t = %.4f s, %.1f s "
        "(window %g s), at (%s)",
        SlotName(index).c_str(), WatchedChannelName(ch), what.c_str(), epsilon, w.since[ch],
        time_ - w.since[ch], opt_.stuck_window, value.c_str());
  }
  w.started = true;
  return true;
}

void Soak::SampleSlot(size_t index) {
  Slot& s = slots_[index];
  const RigChannels& rig = rig_channels_[s.rig];
  const double elapsed = time_ - s.last_sample;
  s.last_sample = time_;
  if (!hours_) return;
  const float* w = weights_[0].data();
  const enl_bone_pose* p = poses_[0].data();
  int blinks = 0, breaths = 0;
  const bool lids = rig.blink[0] >= 0 || rig.blink[1] >= 0;
  if (lids) {
    float closure = 1.0f;
    for (int32_t m : rig.blink)
      if (m >= 0) closure = std::min(closure, w[m]);
    if (s.lids_open && closure >= 0.5f) {
      s.lids_open = false;
      blinks = 1;
    } else if (!s.lids_open && closure < 0.45f) {
      s.lids_open = true;
    }
  }
  const bool swell = rig.breath >= 0 && rig.breath_is_breastbone;
  if (swell) {
    float x = -3.0f;
    for (int k = 0; k < 3; ++k) x += p[rig.breath].scale[k] / rig.breastbone_rest_scale[k];
    if (s.inhaling) {
      s.swell_peak = std::max(s.swell_peak, x);
      if (x < 0.3f * s.swell_peak) {
        breaths = 1;
        s.inhaling = false;
        s.last_swell_peak = s.swell_peak;
        s.swell_trough = x;
      }
    } else {
      s.swell_trough = std::min(s.swell_trough, x);
      if (x > s.swell_trough + std::max(0.1f * s.last_swell_peak, 1e-6f)) {
        s.inhaling = true;
        s.swell_peak = x;
      }
    }
  }
  if (Hour(time_) < 0) return;
  const double yaw =
      rig.head >= 0 ? enliven::soak::HeadYawDeg(rig, p) : std::numeric_limits<double>::quiet_NaN();
  hours_->Add({s.rig, time_, elapsed, lids, swell, blinks, breaths, yaw, w, s.morphs});
}

bool Soak::Checkpoints() {
  if (checked_frames_ % kCheckpointEvery != 0) return true;
  if (record_) record_->push_back({frame_, time_, digest_});
  if (!expect_) return true;
  if (next_checkpoint_ >= expect_->size())
    return Fail("the replay runs longer than the first run (%zu checkpoints)", expect_->size());
  const Checkpoint& c = (*expect_)[next_checkpoint_++];
  if (c.frame == frame_ && c.digest == digest_) return true;
  const Checkpoint agreed =
      next_checkpoint_ >= 2 ? (*expect_)[next_checkpoint_ - 2] : Checkpoint{0, 0.0, 0};
  return Fail("the replay differs from the first run: digest %016" PRIx64 " at frame %" PRId64
              ", the first run's %016" PRIx64 " at frame %" PRId64
              " (t = %.4f s); they agreed "
              "at frame %" PRId64 " (t = %.4f s)",
              digest_, frame_, c.digest, c.frame, c.time, agreed.frame, agreed.time);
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

bool Soak::CompareEventRates() {
  // Each kind's count in each hour is binomial over frames (a Poisson count to a very good
  // approximation): the rates' difference over its standard error is a z. Kinds with fewer
  // than 10 in an hour (the pause: ~6 an hour) are not tested. One bound for the family:
  // Bonferroni at alpha 0.001 overall.
  struct Rate {
    std::string name;
    double n[2], exposure[2];
    const char* unit;
  };
  std::vector<Rate> rates;
  for (int e = 0; e < kEventCount; ++e)
    rates.push_back({kEvents[e].name,
                     {static_cast<double>(hour_counts_[0].events[e]),
                      static_cast<double>(hour_counts_[1].events[e])},
                     {hour_counts_[0].character_seconds, hour_counts_[1].character_seconds},
                     "per character-second"});
  static const char* const kGlobalNames[kGlobalCount] = {"hitch",
                                                         "pause",
                                                         "dt=0 frame",
                                                         "good reload",
                                                         "bad reload",
                                                         "profile remade",
                                                         "expression set rebuilt",
                                                         "desc change"};
  for (int g = 0; g < kGlobalCount; ++g)
    rates.push_back({kGlobalNames[g],
                     {static_cast<double>(hour_counts_[0].global[g]),
                      static_cast<double>(hour_counts_[1].global[g])},
                     {hour_counts_[0].frames, hour_counts_[1].frames},
                     "per frame"});
  int tested = 0;
  for (const Rate& r : rates) tested += r.n[0] >= 10 && r.n[1] >= 10 ? 1 : 0;
  const double bound = enliven::soak::NormalUpperQuantile(1e-3 / (2.0 * std::max(tested, 1)));
  double largest = 0;
  const Rate* worst = nullptr;
  std::string failures;
  for (const Rate& r : rates) {
    if (r.n[0] < 10 || r.n[1] < 10) continue;
    const double a = r.n[0] / r.exposure[0], b = r.n[1] / r.exposure[1];
    const double z = (b - a) / std::sqrt(r.n[0] / (r.exposure[0] * r.exposure[0]) +
                                         r.n[1] / (r.exposure[1] * r.exposure[1]));
    char text[256];
    std::snprintf(text, sizeof text, "%s %.4g vs %.4g %s (%g and %g, z = %.2f)", r.name.c_str(), a,
                  b, r.unit, r.n[0], r.n[1], z);
    if (std::fabs(z) > bound) failures.append(failures.empty() ? "" : "; ").append(text);
    if (std::fabs(z) >= largest) {
      largest = std::fabs(z);
      worst = &r;
    }
  }
  if (!failures.empty())
    return Fail(
        "the script's event rates differ between the first and the last hour (the "
        "hours' figures would mean nothing): %s; bound |z| %.2f",
        failures.c_str(), bound);
  std::printf(
      "soak: the script's event rates agree in the first and the last hour: %d kinds "
      "tested, largest |z| %.2f (%s), bound %.2f\n",
      tested, largest, worst ? worst->name.c_str() : "-", bound);
  return true;
}

bool Soak::CompareHours() {
  constexpr double kAlpha = 1e-3;
  const std::vector<enliven::soak::HourComparison> all = hours_->Compare(kAlpha);
  int tested = 0, few = 0, weights = 0;
  std::string failures;
  const enliven::soak::HourComparison* worst_weight = nullptr;
  const auto line = [](const enliven::soak::HourComparison& c) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "%s %.5g +- %.2g (%d clusters) vs %.5g +- %.2g (%d), t = %.2f, bound %.2f",
                  c.name.c_str(), c.mean[0], c.se[0], c.clusters[0], c.mean[1], c.se[1],
                  c.clusters[1], c.t, c.bound);
    return std::string(text);
  };
  int compared = 0;
  for (size_t f = 0; f < all.size(); ++f) {
    const enliven::soak::HourComparison& c = all[f];
    const bool weight = f >= HourStats::kFirstWeight;
    weights += weight ? 1 : 0;
    if (!c.tested) {
      few += weight && std::min(c.clusters[0], c.clusters[1]) < HourStats::kMinClusters ? 1 : 0;
      continue;
    }
    ++tested;
    if (c.differs) failures.append(failures.empty() ? "" : "; ").append(line(c));
    if (weight) {
      ++compared;
      if (!worst_weight || std::fabs(c.t) > std::fabs(worst_weight->t)) worst_weight = &c;
    }
  }
  if (!failures.empty())
    return Fail("the pose's figures differ between the first and the last hour: %s",
                failures.c_str());
  std::printf(
      "soak: first vs last hour (mean +- standard error over 5-minute blocks of the "
      "whole crowd; Welch's t, Bonferroni over %d figures at alpha %g):\n",
      tested, kAlpha);
  for (int f = 0; f < HourStats::kFirstWeight; ++f)
    std::printf("soak:   %s\n",
                all[static_cast<size_t>(f)].tested
                    ? line(all[static_cast<size_t>(f)]).c_str()
                    : (all[static_cast<size_t>(f)].name + ": too few clusters").c_str());
  std::printf(
      "soak:   morph weights: %d compared, %d with too few clusters, %d never driven "
      "(0 throughout)%s%s\n",
      compared, few, weights - compared - few, worst_weight ? "; largest |t|: " : "",
      worst_weight ? line(*worst_weight).c_str() : "");
  return true;
}

void Soak::ReportStuckWatch() const {
  using namespace enliven::soak;
  std::string text;
  for (int ch = 0; ch < kWatchedCount; ++ch) {
    char part[160];
    std::snprintf(part, sizeof part, "%s%s %.1f h (%.1f%% excused)", ch ? ", " : "",
                  WatchedChannelName(ch), watched_s_[ch] / 3600.0,
                  watched_s_[ch] > 0 ? 100.0 * excused_s_[ch] / watched_s_[ch] : 0.0);
    text.append(part);
  }
  std::printf("soak: no channel stuck for %g s: watched %s\n", opt_.stuck_window, text.c_str());
}

int Soak::Run() {
  if (!Setup()) return 1;
  const bool replay = expect_ != nullptr;
  std::string rigs;
  for (size_t i = 0; i < rig_names_.size(); ++i) {
    if (i) rigs.append(", ");
    rigs.append(rig_names_[i]);
  }
  if (!replay)
    std::printf(
        "soak: %u characters on %zu rig%s (%s), %.0f s simulated at %d fps, seed %" PRIu64
        "; context A: enl_context_update on 1 thread; context B: enl_context_update_range on "
        "%d threads; checked every %s\n",
        opt_.characters, rig_names_.size(), rig_names_.size() == 1 ? "" : "s", rigs.c_str(),
        opt_.seconds, opt_.fps, opt_.seed, opt_.threads,
        opt_.check_every == 1 ? "frame" : (std::to_string(opt_.check_every) + "th frame").c_str());
  std::fflush(stdout);
  // The drift is of the last hour; the other injections come half way by default.
  const double inject_at = opt_.inject_at >= 0      ? opt_.inject_at
                           : opt_.inject == "drift" ? std::max(0.0, opt_.seconds - 3600.0)
                                                    : 0.5 * opt_.seconds;
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double next_progress = opt_.seconds / 10.0;
  while (time_ < opt_.seconds) {
    inject_now_ = !opt_.inject.empty() && !injected_ && time_ >= inject_at;
    float dt = 0;
    if (!GlobalEvents(&dt) || !Frame(dt)) return 1;
    if (inject_now_ && opt_.inject == "replay") {
      // Fault injection (a test of the replay): this run's frame is one float step longer
      // on both contexts, so they still agree with each other. A dt = 0 frame waits.
      if (dt > 0.0f)
        dt = std::nextafter(dt, ENL_MAX_DT);
      else
        inject_now_ = false;
    }
    if (inject_now_ && opt_.inject == "stuck") {
      // The first character whose rig shows a watched channel.
      for (size_t i = 0; i < slots_.size() && stuck_slot_ < 0; ++i)
        if (slots_[i].alive && rig_channels_[slots_[i].rig].WatchesAnything())
          stuck_slot_ = static_cast<int>(i);
    }
    // Fault injection: context B skips this frame's dt.
    const float dt_b = inject_now_ && opt_.inject == "dt" ? 0.0f : dt;
    if (!Update(dt, dt_b)) return 1;
    time_ += dt;
    const bool last = time_ >= opt_.seconds;
    if (frame_ % opt_.check_every == 0 || last || inject_now_) {
      if (!Check() || !Checkpoints()) return 1;
    }
    if (global_allocations_ + workers_.allocations() + hook_[0].count + hook_[1].count != 0) {
      Fail("heap allocations during updates or pose reads: %" PRIu64 " (global heap), %" PRIu64
           " and %" PRIu64 " (the contexts' allocator hooks)",
           global_allocations_ + workers_.allocations(), hook_[0].count.load(),
           hook_[1].count.load());
      return 1;
    }
    injected_ = injected_ || inject_now_;
    ++frame_;
    if (!opt_.quiet && !replay && time_ >= next_progress && !last) {
      std::printf("soak: %5.1f%%  t = %.0f s, %" PRId64 " frames, wall %.1f s\n",
                  100.0 * time_ / opt_.seconds, time_, frame_, wall());
      std::fflush(stdout);
      next_progress += opt_.seconds / 10.0;
    }
  }
  if (replay) {
    std::printf("soak: replay: ran %.1f s simulated in %" PRId64 " frames, wall %.1f s\n", time_,
                frame_, wall());
    return 0;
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
  ReportStuckWatch();
  if (hours_) {
    if (!CompareEventRates() || !CompareHours()) return 1;
  } else {
    std::printf("soak: first vs last hour: skipped (the run is shorter than 2 h)\n");
  }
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
  app.add_option("--stuck-window", opt.stuck_window,
                 "Seconds within which every blink, breathing bone and head must move")
      ->check(CLI::Range(1.0, 1e7));
  app.add_flag("--replay", opt.replay,
               "Run the whole script again in fresh contexts; the digests must be equal");
  app.add_option("--inject", opt.inject,
                 "A test of the soak itself: make the contexts differ (dt: B skips one dt; "
                 "seed: one character seeded differently in B), a bad value (bad-value), a "
                 "character's pose held in the checker's view (stuck), a tired last hour "
                 "(drift), or a replay whose frame is one float step longer (replay; implies "
                 "--replay)")
      ->check(CLI::IsMember({"", "dt", "seed", "bad-value", "stuck", "drift", "replay"}));
  app.add_option("--inject-at", opt.inject_at,
                 "Simulated second of the injection (default: half way; drift: the last hour)");
  app.add_flag("--quiet", opt.quiet, "No progress lines");
  CLI11_PARSE(app, argc, argv);
  // The replay's injection is the second run's alone.
  Options first = opt, second = opt;
  first.inject = opt.inject == "replay" ? "" : opt.inject;
  second.inject = opt.inject == "replay" ? "replay" : "";
  std::vector<Checkpoint> checkpoints;
  const bool replay = opt.replay || opt.inject == "replay";
  uint64_t digest = 0;
  {
    Soak soak(first, replay ? &checkpoints : nullptr, nullptr);
    if (const int result = soak.Run(); result != 0) return result;
    digest = soak.digest();
  }
  if (!replay) return 0;
  std::printf("soak: replay: the same script again in two fresh contexts\n");
  std::fflush(stdout);
  Soak again(second, nullptr, &checkpoints);
  if (const int result = again.Run(); result != 0) return result;
  if (again.digest() != digest) {
    std::printf("soak: FAIL: the replay's digest %016" PRIx64
                " differs from the first run's %016" PRIx64 "\n",
                again.digest(), digest);
    return 1;
  }
  std::printf("soak: ok: the replay is bit-identical to the first run: digest %016" PRIx64
              " both times\n",
              digest);
  return 0;
}
