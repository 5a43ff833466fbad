// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// enliven_viewer: runs a scenario file's characters live through the C API and serves a
// three.js page that shows them (docs/watch_it.md). Enliven runs natively here, not in
// the browser: the page only draws what the C API computed, so what it shows is what a
// game linking libenliven gets.
//
//   GET  /api/scene     characters, model URLs, morph and bone names (once)
//   GET  /api/pose      this frame: weights, bone rotations, the update's cost
//   POST /api/control   {"id": ..., "fatigue": 0.4, "emotions": {...}, "target": [...]}
//   POST /api/play      {"playing": true|false}
//   POST /api/step      {"frames": n}: n frames of the fixed dt, while paused (tests)

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <httplib.h>

#include "live_scene.h"

namespace {

using nlohmann::json;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Reply(httplib::Response& res, const json& j) {
  res.set_content(j.dump(), "application/json");
}

void Refuse(httplib::Response& res, const std::string& message) {
  res.status = 400;
  Reply(res, json{{"error", message}});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Enliven live viewer: a scenario's characters, computed live, in a web page"};
  std::string scenario_path;
  std::string assets_dir;
  std::string host = "127.0.0.1";
  int port = 8765;
  bool paused = false;
  float fps = 60;
  std::string web_dir = ENLIVEN_VIEWER_WEB_DIR;
  std::string modules_dir = ENLIVEN_VIEWER_MODULES_DIR;
  std::string cache_dir;
  app.add_option("scenario", scenario_path, "Scenario file (docs/scenarios.md)")->required();
  app.add_option("--assets", assets_dir, "What ${ENLIVEN_ASSETS} means in the scenario");
  app.add_option("--host", host, "Address to listen on")->capture_default_str();
  app.add_option("--port", port, "Port; 0 picks a free one")->capture_default_str();
  app.add_flag("--paused", paused, "Start paused (frames then advance only by /api/step)");
  app.add_option("--fps", fps, "Frames per second; each frame advances 1/fps s")
      ->check(CLI::Range(1.0f, 240.0f))->capture_default_str();
  app.add_option("--web-dir", web_dir, "The page's files")->capture_default_str();
  app.add_option("--modules-dir", modules_dir, "node_modules holding three and @pixiv/three-vrm")
      ->capture_default_str();
  app.add_option("--cache-dir", cache_dir, "Where the models baked for the page go (default: a temp folder)");
  CLI11_PARSE(app, argc, argv);

  if (!std::filesystem::exists(std::filesystem::path(modules_dir) / "three" / "build" / "three.module.js")) {
    fprintf(stderr, "viewer: three.js is not in %s (scripts/install-deps.sh test installs it)\n",
            modules_dir.c_str());
    return 1;
  }
  if (cache_dir.empty())
    cache_dir = (std::filesystem::temp_directory_path() /
                 ("enliven_viewer_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count())))
                    .string();

  enliven::scenario::ParseOptions options;
  options.assets_dir = assets_dir;
  enliven::scenario::Scenario scenario;
  enliven::scenario::ScenarioError parse_error;
  if (!enliven::scenario::LoadScenarioFile(scenario_path, options, &scenario, &parse_error)) {
    fprintf(stderr, "%s\n", enliven::scenario::FormatScenarioError(parse_error).c_str());
    return 1;
  }
  viewer::LiveScene scene;
  std::string error;
  if (!scene.Load(scenario, cache_dir, &error)) {
    fprintf(stderr, "viewer: %s\n", error.c_str());
    return 1;
  }

  std::mutex lock;  // the scene: the frame thread and the server's workers
  std::atomic<bool> playing{!paused};
  std::atomic<bool> running{true};
  const float dt = 1.0f / fps;

  httplib::Server server;
  server.set_file_extension_and_mimetype_mapping("glb", "model/gltf-binary");
  server.set_file_extension_and_mimetype_mapping("mjs", "text/javascript");
  server.set_file_extension_and_mimetype_mapping("js", "text/javascript");
  server.set_mount_point("/", web_dir);
  server.set_mount_point("/modules", modules_dir);
  server.Get("/api/scene", [&](const httplib::Request&, httplib::Response& res) {
    std::lock_guard<std::mutex> hold(lock);
    json j = scene.SceneJson();
    j["dt"] = dt;
    j["playing"] = playing.load();
    Reply(res, j);
  });
  server.Get("/api/pose", [&](const httplib::Request&, httplib::Response& res) {
    std::lock_guard<std::mutex> hold(lock);
    json j = scene.PoseJson();
    j["playing"] = playing.load();
    Reply(res, j);
  });
  server.Get(R"(/models/(\d+)\.glb)", [&](const httplib::Request& req, httplib::Response& res) {
    const size_t i = std::stoul(req.matches[1].str());
    if (i >= scene.ModelFiles().size()) {
      res.status = 404;
      return;
    }
    res.set_content(ReadFile(scene.ModelFiles()[i]), "model/gltf-binary");
  });
  auto parse = [](const httplib::Request& req, httplib::Response& res, json* out) {
    *out = json::parse(req.body, nullptr, false);
    if (out->is_discarded()) {
      Refuse(res, "the body is not JSON");
      return false;
    }
    return true;
  };
  server.Post("/api/control", [&](const httplib::Request& req, httplib::Response& res) {
    json body;
    if (!parse(req, res, &body)) return;
    viewer::ControlRequest request;
    std::string why;
    if (!viewer::ParseControl(body, &request, &why)) return Refuse(res, why);
    std::lock_guard<std::mutex> hold(lock);
    if (!scene.Control(request, &why)) return Refuse(res, why);
    Reply(res, json{{"ok", true}});
  });
  server.Post("/api/play", [&](const httplib::Request& req, httplib::Response& res) {
    json body;
    if (!parse(req, res, &body)) return;
    if (!body.contains("playing") || !body["playing"].is_boolean()) return Refuse(res, "{\"playing\": bool}");
    playing = body["playing"].get<bool>();
    Reply(res, json{{"playing", playing.load()}});
  });
  server.Post("/api/step", [&](const httplib::Request& req, httplib::Response& res) {
    json body;
    if (!parse(req, res, &body)) return;
    const int frames = body.value("frames", 1);
    if (frames < 0 || frames > 100000) return Refuse(res, "frames: 0..100000");
    if (playing) return Refuse(res, "pause first: steps are for a paused scene");
    std::lock_guard<std::mutex> hold(lock);
    std::string why;
    for (int f = 0; f < frames; ++f)
      if (!scene.Step(dt, &why)) return Refuse(res, why);
    json j = scene.PoseJson();
    j["playing"] = false;
    Reply(res, j);
  });

  // Frames at a fixed dt, paced by the wall clock: the same dt every frame keeps a run
  // repeatable whatever the machine's load (a late frame is late, not longer).
  std::thread frames([&] {
    auto next = std::chrono::steady_clock::now();
    while (running) {
      next += std::chrono::microseconds(static_cast<int64_t>(1e6 / fps));
      if (playing) {
        std::lock_guard<std::mutex> hold(lock);
        std::string why;
        if (!scene.Step(dt, &why)) {
          fprintf(stderr, "viewer: %s\n", why.c_str());
          playing = false;
        }
      }
      std::this_thread::sleep_until(next);
      if (std::chrono::steady_clock::now() > next + std::chrono::seconds(1))
        next = std::chrono::steady_clock::now();  // after a stall, do not catch up
    }
  });

  const int bound = port == 0 ? server.bind_to_any_port(host) : (server.bind_to_port(host, port) ? port : -1);
  if (bound < 0) {
    fprintf(stderr, "viewer: cannot listen on %s:%d\n", host.c_str(), port);
    running = false;
    frames.join();
    return 1;
  }
  printf("viewer: %zu characters from %s\nviewer: open http://%s:%d/\n",
         scenario.characters.size(), scenario_path.c_str(), host.c_str(), bound);
  fflush(stdout);
  server.listen_after_bind();
  running = false;
  frames.join();
  return 0;
}
