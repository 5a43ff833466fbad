/* SPDX-FileCopyrightText: 2026 Enliven contributors
 * SPDX-License-Identifier: MIT */
/* The README's example, compiled and run by ctest so that it never goes stale. */
#include <stdio.h>
#include "enliven/enliven.h"

/* Prints why a call failed and says so: every call returns an enl_result. */
static int ok(enl_result r) {
  if (r != ENL_OK) fprintf(stderr, "%s: %s\n", enl_result_string(r), enl_last_error());
  return r == ENL_OK;
}

int main(void) {
  enl_context* ctx; enl_rig rig; enl_character npc; float w[64]; uint32_t n = 0, i;
  enl_character_desc desc = {0};                /* zero fields mean defaults */
  if (!ok(enl_context_create(NULL, &ctx))) return 1;
  if (!ok(enl_rig_create_builtin(ctx, &rig))) return 1;  /* or enl_rig_create_from_file() */
  desc.rig = rig; desc.seed = 7;
  if (!ok(enl_character_create(ctx, &desc, &npc))) return 1;
  for (int frame = 0; frame < 600; ++frame)      /* 10 s at 60 frames per second */
    if (!ok(enl_context_update(ctx, 1.0f / 60.0f))) return 1;
  if (!ok(enl_character_get_morph_count(ctx, npc, &n)) || n > 64) return 1;
  if (!ok(enl_character_get_morph_weights(ctx, npc, w, 64))) return 1;  /* one per target */
  for (i = 0; i < n; ++i)
    if (!(w[i] >= 0.0f && w[i] <= 1.0f)) return 1;  /* weights are in [0, 1] */
  printf("eyeBlinkLeft after 10 s: %.3f\n", w[0]);
  enl_context_destroy(ctx);
  return 0;
}
