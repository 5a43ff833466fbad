// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The built-in character, alive, through one scripted scene (demo_scene.h): it blinks on
// its own and winks twice, breathes, fidgets its fingers, its left biceps bulges through a
// channel expression as the "engine" bends the forearm, its gaze wanders and follows
// things round it, and then it goes through calm -> joy -> anger -> pain -> exhausted.
// Baked into an animated .glb (open it in any glTF viewer) and a CSV of every channel
// over time with the gaze and the affect; the summary measures each part from the pose.
// Uses only the public C API, as a game would.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "demo_scene.h"
#include "enliven/animation/blink_metrics.h"
#include "enliven/enliven.h"
#include "phase_meter.h"
#include "plot.h"

namespace {

namespace metrics = enliven::animation::metrics;

struct Options {
  double seconds = 150.0;  // the whole script
  int fps = 30;            // of the bake and the CSV
  int sim_rate = 240;      // updates per second; a multiple of fps
  uint64_t seed = 1;
  std::string out_dir = "enliven-demo";
  bool no_output = false;
};

using demo::kPi;

int Fail(const char* what) {
  std::fprintf(stderr, "enliven_demo: %s: %s\n", what, enl_last_error());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"Enliven demo: the built-in character alive, baked to .glb and .csv"};
  app.add_option("--seconds", opt.seconds, "Simulated seconds")->check(CLI::Range(1.0, 3600.0));
  app.add_option("--fps", opt.fps, "Frames per second of the bake and the CSV")
      ->check(CLI::Range(1, 240));
  app.add_option("--sim-rate", opt.sim_rate, "Updates per second (a multiple of --fps)")
      ->check(CLI::Range(1, 2000));
  app.add_option("--seed", opt.seed, "The character's seed (non-zero)")->check(CLI::Range(1ull, ~0ull));
  app.add_option("--out-dir", opt.out_dir, "Folder for enliven_demo.glb and enliven_demo.csv");
  app.add_flag("--no-output", opt.no_output, "Write no files; print the summary only");
  CLI11_PARSE(app, argc, argv);
  if (opt.sim_rate % opt.fps != 0) {
    std::fprintf(stderr, "enliven_demo: --sim-rate %d is not a multiple of --fps %d\n",
                 opt.sim_rate, opt.fps);
    return 2;
  }

  enl_context* ctx = nullptr;
  enl_rig rig{};
  enl_character npc{};
  if (enl_context_create(nullptr, &ctx) != ENL_OK) return Fail("context");
  if (enl_rig_create_builtin(ctx, &rig) != ENL_OK) return Fail("built-in rig");
  enl_character_desc desc{};
  desc.rig = rig;
  desc.seed = opt.seed;
  if (enl_character_create(ctx, &desc, &npc) != ENL_OK) return Fail("character");
  // Fatigue builds over a minute by default; the demo shows a long day in half a minute.
  enl_affect_desc affect = ENL_AFFECT_DESC_DEFAULT;
  affect.fatigue_rise_s = 5.0f;
  if (enl_context_set_affect_desc(ctx, &affect) != ENL_OK) return Fail("affect desc");
  // The classic driver: the biceps bulges as the elbow bends, within its limits.
  enl_expression_desc biceps{};
  biceps.output = "leftBiceps.scale";
  biceps.expression = "leftLowerArm.rotX / 240 + 1";
  biceps.min = 1.0f;
  biceps.max = 1.5f;
  biceps.has_limits = 1;
  enl_expressions expressions{};
  if (enl_expressions_create(ctx, &biceps, 1, &expressions, nullptr) != ENL_OK)
    return Fail("expressions");
  if (enl_character_set_expressions(ctx, npc, expressions) != ENL_OK) return Fail("expressions");
  uint32_t bone_count = 0;
  enl_character_get_bone_count(ctx, npc, &bone_count);
  std::vector<enl_bone_pose> bones(bone_count);
  int forearm = -1, biceps_bone = -1, breastbone = -1, finger = -1;
  for (uint32_t b = 0; b < bone_count; ++b) {
    const char* s = nullptr;
    enl_character_get_bone_name(ctx, npc, b, &s);
    if (std::string(s) == "leftLowerArm") forearm = static_cast<int>(b);
    if (std::string(s) == "leftBiceps") biceps_bone = static_cast<int>(b);
    if (std::string(s) == "breastbone") breastbone = static_cast<int>(b);
    if (std::string(s) == "rightIndexIntermediate") finger = static_cast<int>(b);
  }
  if (forearm < 0 || biceps_bone < 0 || breastbone < 0 || finger < 0)
    return Fail("built-in bones");
  enl_character_get_bone_poses(ctx, npc, ENL_BONE_SPACE_LOCAL, bones.data(), bone_count);
  enl_bone_pose elbow = bones[forearm];

  enl_recorder* rec = nullptr;
  if (enl_recorder_create(ctx, npc, &rec) != ENL_OK) return Fail("recorder");

  uint32_t morph_count = 0;
  enl_character_get_morph_count(ctx, npc, &morph_count);
  std::vector<std::string> names(morph_count);
  int left = -1, right = -1;
  for (uint32_t i = 0; i < morph_count; ++i) {
    const char* s = nullptr;
    enl_character_get_morph_name(ctx, npc, i, &s);
    names[i] = s;
    if (names[i] == "eyeBlinkLeft") left = static_cast<int>(i);
    if (names[i] == "eyeBlinkRight") right = static_cast<int>(i);
  }
  if (left < 0 || right < 0) return Fail("the built-in rig has no eyeBlink targets");
  const demo::FaceIndex face(names);
  if (!face.ok()) return Fail("the built-in rig lacks a face channel the summary reads");
  demo::PhaseStats phases[demo::kPhaseCount];
  int phase = -1;

  // Simulate at sim_rate for measurement; keep every (sim_rate / fps)-th frame.
  const int per_frame = opt.sim_rate / opt.fps;
  const float dt = 1.0f / static_cast<float>(opt.sim_rate);
  const auto steps = static_cast<long>(opt.seconds * opt.sim_rate);
  metrics::EyeTrace trace;
  std::vector<float> w(morph_count), frames;
  std::vector<double> frame_times;
  bool winked_left = false, winked_right = false, fist = false, relaxed = false;
  std::vector<float> gaze_columns;  // per kept frame: kGazeColumns values, see the CSV header
  constexpr int kGazeColumns = 9 + 6;
  double wander_time = 0.0, tracked_time = 0.0, reachable_time = 0.0, on_target_time = 0.0;
  uint32_t wander_saccades = 0, last_saccades = 0;
  float head_yaw_max = 0.0f;
  int breaths = 0;
  float last_phase = 0.0f, biceps_lo = 9.0f, biceps_hi = 0.0f;
  frames.insert(frames.end(), w.begin(), w.end());  // t = 0: at rest
  frame_times.push_back(0.0);
  gaze_columns.insert(gaze_columns.end(), kGazeColumns, 0.0f);
  enl_recorder_capture(rec);
  for (long step = 1; step <= steps; ++step) {
    double t = static_cast<double>(step) / opt.sim_rate;
    if (demo::PhaseAt(t) != phase) demo::EnterPhase(ctx, npc, phase = demo::PhaseAt(t));
    // Two winks, so that a viewer of the bake sees one of each eye.
    if (!winked_left && t >= 5.0) {
      enl_character_request_wink(ctx, npc, ENL_EYE_LEFT, 0.6f);
      winked_left = true;
    }
    if (!winked_right && t >= 12.0) {
      enl_character_request_wink(ctx, npc, ENL_EYE_RIGHT, 0.4f);
      winked_right = true;
    }
    if (!fist && t >= 18.0) {
      enl_character_set_grip(ctx, npc, ENL_HAND_RIGHT, 0.9f);
      fist = true;
    }
    if (!relaxed && t >= 30.0) {
      enl_character_set_grip(ctx, npc, ENL_HAND_RIGHT, 0.15f);
      relaxed = true;
    }
    // The "engine" bends the left elbow 0..120 degrees every 6 s.
    const double bend = (60.0 - 60.0 * std::cos(t * 2.0 * kPi / 6.0)) * kPi / 180.0;
    elbow.rotation[0] = static_cast<float>(std::sin(0.5 * bend));
    elbow.rotation[3] = static_cast<float>(std::cos(0.5 * bend));
    enl_character_set_input_bones(ctx, npc, ENL_BONE_SPACE_LOCAL, &elbow, 1);
    float target[3] = {0, 0, 0};
    const bool has_target = demo::GazeTarget(t, target);
    if (has_target) enl_character_set_attention_target(ctx, npc, target);
    else enl_character_clear_attention_target(ctx, npc);
    if (enl_context_update(ctx, dt) != ENL_OK) return Fail("update");
    enl_gaze_state gaze{};
    enl_character_get_gaze(ctx, npc, &gaze);
    head_yaw_max = std::max(head_yaw_max, std::fabs(gaze.head_yaw_deg));
    if (t >= demo::kPhaseEnd[demo::kCalm]) {
      // The mood phases' own gaze is wander; the gaze summary is about the calm part.
    } else if (!has_target) {
      wander_time += dt;
      wander_saccades += gaze.saccade_count - last_saccades;
    } else {
      tracked_time += dt;
      if (gaze.target_within_limits) reachable_time += dt;
      if (gaze.time_on_target > 0.0f) on_target_time += dt;
    }
    last_saccades = gaze.saccade_count;
    // Blinks are measured from the lids' blink share: looking down lowers the lids too.
    enl_eyelid_state lids{};
    enl_character_get_eyelids(ctx, npc, &lids);
    enl_breathing_state breath{};
    enl_character_get_breathing(ctx, npc, &breath);
    if (t < demo::kPhaseEnd[demo::kCalm]) breaths += breath.phase < last_phase;
    last_phase = breath.phase;
    enl_character_get_bone_poses(ctx, npc, ENL_BONE_SPACE_LOCAL, bones.data(), bone_count);
    biceps_lo = std::min(biceps_lo, bones[biceps_bone].scale[0]);
    biceps_hi = std::max(biceps_hi, bones[biceps_bone].scale[0]);
    enl_character_get_time(ctx, npc, &t);
    enl_character_get_morph_weights(ctx, npc, w.data(), morph_count);
    if (t < demo::kPhaseEnd[demo::kCalm]) {  // blink statistics: the calm part
      trace.time.push_back(t);
      trace.left.push_back(lids.blink[ENL_EYE_LEFT]);
      trace.right.push_back(lids.blink[ENL_EYE_RIGHT]);
    }
    // Each phase is measured over its second half, once the state has settled.
    const int p = demo::PhaseAt(t);
    const double settled = 0.5 * (demo::kPhaseStart[p] + demo::kPhaseEnd[p]);
    if (t >= settled && t < demo::kPhaseEnd[p]) {
      const enl_bone_pose& f = bones[finger];
      const double curl = 2.0 * std::acos(std::min(1.0f, std::fabs(f.rotation[3]))) * 180.0 / kPi;
      phases[p].Add(face, w.data(), lids.blink[ENL_EYE_LEFT], breath.rate_per_min, curl, dt);
    }
    enl_affect affect_now{};
    enl_character_get_affect(ctx, npc, &affect_now, nullptr);
    if (step % per_frame == 0) {
      frames.insert(frames.end(), w.begin(), w.end());
      gaze_columns.insert(gaze_columns.end(),
                          {gaze.yaw_deg, gaze.pitch_deg, gaze.head_yaw_deg, gaze.head_pitch_deg,
                           gaze.tracking, has_target ? 1.0f : 0.0f, target[0], target[1],
                           target[2], static_cast<float>(p), affect_now.fatigue, affect_now.pain,
                           affect_now.emotion[ENL_EMOTION_JOY],
                           affect_now.emotion[ENL_EMOTION_ANGER], affect_now.effective_arousal});
      frame_times.push_back(t);
      if (enl_recorder_capture(rec) != ENL_OK) return Fail("capture");
    }
  }

  // Summary, measured from the pose as a viewer would (winks are excluded: they are
  // requested, not spontaneous).
  auto blinks_l = metrics::DetectBlinks(trace.time, trace.left);
  auto blinks_r = metrics::DetectBlinks(trace.time, trace.right);
  std::erase_if(blinks_l, [](const metrics::EyeBlink& b) { return b.end - b.onset > 0.45; });
  std::erase_if(blinks_r, [](const metrics::EyeBlink& b) { return b.end - b.onset > 0.45; });
  std::vector<double> close, reopen;
  size_t partial = 0;
  for (const auto& b : blinks_l) {
    close.push_back(b.close());
    reopen.push_back(b.reopen());
    partial += b.peak < 0.95f;
  }
  const auto c_s = metrics::Describe(close), r_s = metrics::Describe(reopen);
  const auto iv = metrics::Describe(metrics::Intervals(blinks_l));
  const auto off = metrics::Describe(metrics::EyeOffsets(blinks_l, blinks_r));
  const double calm_seconds = std::min(opt.seconds, demo::kPhaseEnd[demo::kCalm]);
  const double per_min = static_cast<double>(blinks_l.size()) / (calm_seconds / 60.0);

  if (!opt.no_output) {
    std::error_code ec;
    std::filesystem::create_directories(opt.out_dir, ec);
    const std::string glb = opt.out_dir + "/enliven_demo.glb";
    const std::string csv = opt.out_dir + "/enliven_demo.csv";
    if (enl_recorder_write_glb(rec, glb.c_str()) != ENL_OK) return Fail("writing the .glb");
    std::ofstream out(csv);
    out << "time_s";
    for (const std::string& n : names) out << ',' << n;
    out << ",gaze_yaw_deg,gaze_pitch_deg,head_yaw_deg,head_pitch_deg,tracking,has_target,"
           "target_x,target_y,target_z,phase,fatigue,pain,joy,anger,effective_arousal\n";
    for (size_t f = 0; f < frame_times.size(); ++f) {
      out << frame_times[f];
      for (uint32_t i = 0; i < morph_count; ++i) out << ',' << frames[f * morph_count + i];
      for (int k = 0; k < kGazeColumns; ++k) out << ',' << gaze_columns[f * kGazeColumns + k];
      out << '\n';
    }
    out.close();  // complete on disk before gnuplot reads it
    if (!out) {
      std::fprintf(stderr, "enliven_demo: cannot write %s\n", csv.c_str());
      return 1;
    }
    std::printf("wrote %s (%zu frames at %d fps, animated glTF)\n", glb.c_str(),
                frame_times.size(), opt.fps);
    std::printf("wrote %s (%u channels over time)\n", csv.c_str(), morph_count);
    // A plot of the run, so a person can look instead of reading numbers (docs/cli.md).
    enliven::scenario::PlotRequest plot;
    plot.csv_path = csv;
    plot.out_path = opt.out_dir + "/enliven_demo.svg";
    plot.title = "Enliven demo: the built-in character through calm, joy, anger, pain, exhausted";
    plot.panels = {
        {"eyelids", {"eyeBlinkLeft", "eyeBlinkRight"}, {}, {}, "weight"},
        {"head and gaze (limits +-60)", {"head_yaw_deg", "head_pitch_deg", "gaze_yaw_deg"}, {}, {-60.0, 60.0}, "deg"},
        {"face", {"mouthSmileLeft", "cheekSquintLeft", "browDownLeft", "eyeSquintLeft", "noseSneerLeft"}, {}, {}, "weight"},
        {"AI state", {"fatigue", "pain", "joy", "anger", "effective_arousal"}, {}, {}, ""},
    };
    std::string plot_error;
    if (!enliven::scenario::Plot(plot, &plot_error)) {
      std::fprintf(stderr, "enliven_demo: plot: %s\n", plot_error.c_str());
      return 1;
    }
    std::printf("wrote %s (eyelids, head, face and AI state over time)\n", plot.out_path.c_str());
  }
  std::printf("simulated %.0f s at %d updates/s, seed %llu\n", opt.seconds, opt.sim_rate,
              static_cast<unsigned long long>(opt.seed));
  std::printf("calm part (first %.0f s):\n", calm_seconds);
  std::printf("blinks per minute:   %.1f (drive 15)\n", per_min);
  std::printf("interval:            mean %.2f s, CV %.2f, skew %.2f\n", iv.mean, iv.cv(),
              iv.skew);
  std::printf("close (onset->peak): mean %.0f ms\n", c_s.mean * 1000.0);
  std::printf("reopen (peak->open): mean %.0f ms\n", r_s.mean * 1000.0);
  std::printf("partial blinks:      %.0f %%\n",
              blinks_l.empty() ? 0.0 : 100.0 * static_cast<double>(partial) / static_cast<double>(blinks_l.size()));
  std::printf("eye offset:          mean %.1f ms\n", off.mean * 1000.0);
  const double breaths_per_min = breaths / (calm_seconds / 60.0);
  std::printf("breaths per minute:  %.1f (profile: 12 calm)\n", breaths_per_min);
  std::printf("left biceps scale:   %.2f .. %.2f as the elbow bends 0..120 deg\n", biceps_lo,
              biceps_hi);
  const double saccades_per_min = wander_time > 0.0 ? wander_saccades / (wander_time / 60.0) : 0.0;
  const double on_target_share = reachable_time > 0.0 ? on_target_time / reachable_time : 0.0;
  std::printf("wander saccades:     %.0f per minute while wandering (drive 60)\n",
              saccades_per_min);
  std::printf("gaze on target:      %.0f %% of the %.1f s the target was within reach "
              "(%.1f s tracked)\n",
              100.0 * on_target_share, reachable_time, tracked_time);
  std::printf("head yaw:            at most %.1f deg (limit 60)\n", head_yaw_max);
  std::printf("mood phases (second half of each):\n");
  std::printf("  %-10s %6s %6s %6s %8s %8s %8s %7s %8s\n", "phase", "smile", "cheek", "PSPI",
              "lid min", "PERCLOS", "blinks/m", "breaths", "curl deg");
  for (int k = 0; k < demo::kPhaseCount; ++k) {
    const demo::PhaseStats& st = phases[k];
    if (st.seconds <= 0.0) continue;
    std::printf("  %-10s %6.2f %6.2f %6.1f %8.2f %7.0f%% %8.1f %7.1f %7.0f\n",
                demo::PhaseName(k), st.Mean(st.smile), st.Mean(st.cheek), st.Mean(st.pspi),
                st.lid_min, 100.0 * st.Mean(st.closed), st.blinks_per_min(),
                st.Mean(st.breath_rate), st.Mean(st.curl));
  }
  auto measured = [&](int k) { return phases[k].seconds > 0.0; };
  const demo::PhaseStats& calm = phases[demo::kCalm];
  const bool mood_sane =
      (!measured(demo::kJoy) || phases[demo::kJoy].Mean(phases[demo::kJoy].smile) >= 0.6) &&
      (!measured(demo::kAnger) ||
       phases[demo::kAnger].Mean(phases[demo::kAnger].curl) > calm.Mean(calm.curl)) &&
      (!measured(demo::kPain) || phases[demo::kPain].Mean(phases[demo::kPain].pspi) >= 10.0) &&
      (!measured(demo::kExhausted) ||
       (phases[demo::kExhausted].Mean(phases[demo::kExhausted].closed) > 0.10 &&
        phases[demo::kExhausted].lid_min >= 0.3));

  enl_recorder_destroy(rec);
  enl_context_destroy(ctx);
  // A summary out of the human range means something regressed (ctest runs this).
  // Rates are judged only over a calm part long enough to count them (a 20 s run holds
  // four breaths and five blinks).
  const bool counted = calm_seconds >= 50.0;
  const bool rates_sane = !counted || (per_min > 8.0 && per_min < 24.0 &&
                                       breaths_per_min > 10.0 && breaths_per_min < 17.0);
  const bool sane = rates_sane && c_s.mean > 0.05 && c_s.mean < 0.11 && r_s.mean > c_s.mean &&
                    biceps_lo < 1.01f && biceps_hi > 1.49f &&
                    (wander_time < 10.0 || (saccades_per_min > 30.0 && saccades_per_min < 100.0)) &&
                    (reachable_time < 5.0 || on_target_share > 0.6) && head_yaw_max < 60.01f &&
                    mood_sane;
  if (!sane) std::fprintf(stderr, "enliven_demo: summary out of the expected range\n");
  return sane ? 0 : 1;
}
