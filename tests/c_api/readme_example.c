/* SPDX-FileCopyrightText: 2026 Enliven contributors
 * SPDX-License-Identifier: MIT */
/* The README's example, compiled and run by ctest so that it never goes stale. */
#include <stdio.h>
#include "enliven/enliven.h"

int main(void) {
  enl_context* ctx; enl_rig rig; enl_character npc; float w[64];
  enl_character_desc desc = {0};                /* zero fields mean defaults */
  if (enl_context_create(NULL, &ctx) != ENL_OK) return 1;
  enl_rig_create_builtin(ctx, &rig);            /* or enl_rig_create_from_file() */
  desc.rig = rig; desc.seed = 7;
  if (enl_character_create(ctx, &desc, &npc) != ENL_OK) { puts(enl_last_error()); return 1; }
  for (int frame = 0; frame < 600; ++frame) enl_context_update(ctx, 1.0f / 60.0f);  /* 10 s */
  enl_character_get_morph_weights(ctx, npc, w, 64);  /* one weight per morph target */
  printf("eyeBlinkLeft after 10 s: %.3f\n", w[0]);
  enl_context_destroy(ctx);
  return 0;
}
