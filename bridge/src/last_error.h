// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include "enliven/enliven.h"

namespace enliven::bridge {

/// Formats the thread's last-error message (printf style, truncated to 1 KiB, no
/// allocation) and returns `result`, so a failing path reads `return Fail(...)`.
enl_result Fail(enl_result result, const char* format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

}  // namespace enliven::bridge
