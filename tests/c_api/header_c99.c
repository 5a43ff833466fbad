/* SPDX-FileCopyrightText: 2026 Enliven contributors
 * SPDX-License-Identifier: MIT */
/* Compiled with -std=c99 -Wall -Wextra -pedantic -Werror: the header is plain C99. */
#include "enliven/enliven.h"

/* Every type is usable from C by value. */
int enl_header_c99_sizes(void) {
  enl_context_desc cd = {0};
  enl_character_desc ch = {0};
  enl_bone_pose pose = {0};
  enl_rig rig = {0};
  enl_character c = {0};
  return (int)(sizeof cd + sizeof ch + sizeof pose + sizeof rig + sizeof c);
}
