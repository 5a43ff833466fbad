// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Channel expressions, two ways: the whole input as JSON (enl_expressions_create_from_json),
// and the input as lines taken in pairs, output then expression (enl_expressions_create;
// a line "output|min|max" sets limits). A set that compiles runs on a character of the
// built-in rig for a few frames and the pose is checked. One context for all inputs; what
// an input makes it destroys.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_common.h"

namespace {
enl_context* g_context = nullptr;
enl_rig g_rig{};

void Run(enl_expressions set) {
  enl_character_desc cd{};
  cd.rig = g_rig;
  cd.seed = 5;
  enl_character c{};
  if (enl_character_create(g_context, &cd, &c) != ENL_OK) std::abort();
  if (enl_character_set_expressions(g_context, c, set) != ENL_OK) std::abort();
  enl_character_set_emotion(g_context, c, ENL_EMOTION_ANGER, 1.0f);
  for (float dt : {0.0f, 1.0f / 60.0f, 0.5f}) {
    if (enl_character_update(g_context, c, dt) != ENL_OK) std::abort();
    enliven::fuzz::ReadAndCheckPose(g_context, c);
  }
  enl_character_destroy(g_context, c);
  if (enl_expressions_destroy(g_context, set) != ENL_OK) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (enl_context_create(nullptr, &g_context) != ENL_OK ||
      enl_rig_create_builtin(g_context, &g_rig) != ENL_OK)
    std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  enl_expressions set{};
  enl_expression_error error{};
  if (enl_expressions_create_from_json(g_context, all.c_str(), &set, &error) == ENL_OK) Run(set);

  std::vector<std::string> lines;
  size_t start = 0;
  while (start <= all.size() && lines.size() < 64) {
    const size_t end = all.find('\n', start);
    lines.push_back(all.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  std::vector<enl_expression_desc> descs;
  std::vector<std::string> outputs;
  outputs.reserve(lines.size());
  for (size_t i = 0; i + 1 < lines.size(); i += 2) {
    enl_expression_desc d{};
    std::string out = lines[i];
    const size_t bar = out.find('|');
    if (bar != std::string::npos) {
      // strtof takes "nan", "inf" and out-of-range numbers, all of which must be refused.
      const char* p = out.c_str() + bar + 1;
      char* next = nullptr;
      d.min = std::strtof(p, &next);
      d.max = (*next == '|') ? std::strtof(next + 1, nullptr) : d.min;
      d.has_limits = 1;
      out.resize(bar);
    }
    outputs.push_back(out);
    d.expression = lines[i + 1].c_str();
    descs.push_back(d);
  }
  for (size_t i = 0; i < descs.size(); ++i) descs[i].output = outputs[i].c_str();
  if (!descs.empty() &&
      enl_expressions_create(g_context, descs.data(), static_cast<uint32_t>(descs.size()), &set,
                             &error) == ENL_OK)
    Run(set);
  return 0;
}
