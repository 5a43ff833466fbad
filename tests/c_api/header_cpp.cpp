// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Compiled as C++ with -Wall -Wextra -pedantic -Werror: the header is clean C++ too,
// and its functions have C linkage.
#include "enliven/enliven.h"

#include <type_traits>

static_assert(std::is_trivially_copyable_v<enl_bone_pose>);
static_assert(std::is_standard_layout_v<enl_character_desc>);

extern "C" int enl_header_cpp_check(void) {
  enl_result (*fn)(enl_context*, float) = &enl_context_update;
  return fn != nullptr ? 0 : 1;
}
