// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "last_error.h"

#include <cstdarg>
#include <cstdio>

namespace {
// A fixed buffer: recording an error never allocates.
thread_local char t_last_error[1024] = "";
}  // namespace

namespace enliven::bridge {

enl_result Fail(enl_result result, const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(t_last_error, sizeof t_last_error, format, args);
  va_end(args);
  return result;
}

}  // namespace enliven::bridge

extern "C" const char* enl_last_error(void) { return t_last_error; }
