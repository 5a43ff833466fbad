/* SPDX-FileCopyrightText: 2026 Enliven contributors
 * SPDX-License-Identifier: MIT */
/* A game's first program against an installed Enliven (tests/package): the built-in character
 * lives for 10 s at 60 frames per second and must blink. Prints the library's version, which
 * the test compares with the package's. Exits non-zero on any failure. */
#include <enliven/enliven.h>
#include <stdio.h>
#include <string.h>

static int ok(enl_result r, const char* what) {
  if (r != ENL_OK) fprintf(stderr, "%s: %s: %s\n", what, enl_result_string(r), enl_last_error());
  return r == ENL_OK;
}

int main(void) {
  enl_context* ctx = NULL;
  enl_rig rig;
  enl_character npc;
  enl_character_desc desc = {0};
  float w[128];
  float blink_max = 0.0f;
  uint32_t n = 0, i, blink = UINT32_MAX;
  int frame;

  if (enl_version() != ENL_VERSION) {
    fprintf(stderr, "library %u, header %u\n", (unsigned)enl_version(), (unsigned)ENL_VERSION);
    return 1;
  }
  if (!ok(enl_context_create(NULL, &ctx), "enl_context_create")) return 1;
  if (!ok(enl_rig_create_builtin(ctx, &rig), "enl_rig_create_builtin")) return 1;
  desc.rig = rig;
  desc.seed = 7;
  if (!ok(enl_character_create(ctx, &desc, &npc), "enl_character_create")) return 1;
  if (!ok(enl_character_get_morph_count(ctx, npc, &n), "enl_character_get_morph_count")) return 1;
  if (n == 0 || n > 128) {
    fprintf(stderr, "%u morph targets\n", (unsigned)n);
    return 1;
  }
  for (i = 0; i < n; ++i) {
    const char* name = NULL;
    if (!ok(enl_character_get_morph_name(ctx, npc, i, &name), "enl_character_get_morph_name"))
      return 1;
    if (strcmp(name, "eyeBlinkLeft") == 0) blink = i;
  }
  if (blink == UINT32_MAX) {
    fprintf(stderr, "the built-in rig has no eyeBlinkLeft\n");
    return 1;
  }
  for (frame = 0; frame < 600; ++frame) {
    if (!ok(enl_context_update(ctx, 1.0f / 60.0f), "enl_context_update")) return 1;
    if (!ok(enl_character_get_morph_weights(ctx, npc, w, 128), "enl_character_get_morph_weights"))
      return 1;
    for (i = 0; i < n; ++i) {
      if (!(w[i] >= 0.0f && w[i] <= 1.0f)) {
        fprintf(stderr, "frame %d: weight %u is %f\n", frame, (unsigned)i, w[i]);
        return 1;
      }
    }
    if (w[blink] > blink_max) blink_max = w[blink];
  }
  enl_context_destroy(ctx);
  /* People blink every few seconds (docs/blinking.md): in 10 s the lid closes at least once. */
  if (blink_max < 0.9f) {
    fprintf(stderr, "no blink in 10 s (eyeBlinkLeft peaked at %.3f)\n", blink_max);
    return 1;
  }
  printf("enliven %s: %u morph targets, eyeBlinkLeft peaked at %.3f\n", enl_version_string(),
         (unsigned)n, blink_max);
  return 0;
}
