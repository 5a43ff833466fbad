/* SPDX-FileCopyrightText: 2026 Enliven contributors
 * SPDX-License-Identifier: MIT */
/* docs/c_api.md's engine frame, compiled and run by ctest so that it never goes stale. */
#include <stdio.h>
#include <string.h>
#include "enliven/enliven.h"

#define NPCS 100
#define SLOTS 4 /* the engine's morph slots, in its own order */
#define PAD 1   /* and a float of its own after each row */

static int ok(enl_result r) {
  if (r != ENL_OK) fprintf(stderr, "%s: %s\n", enl_result_string(r), enl_last_error());
  return r == ENL_OK;
}

/* The rig's index of morph `name` (enl_character_get_morph_name numbering), or -1. */
static int32_t morph_of(enl_context* ctx, enl_character c, const char* name) {
  uint32_t n = 0, i;
  const char* s;
  enl_character_get_morph_count(ctx, c, &n);
  for (i = 0; i < n; ++i)
    if (enl_character_get_morph_name(ctx, c, i, &s) == ENL_OK && strcmp(s, name) == 0)
      return (int32_t)i;
  return -1; /* the engine's slot is left as it is */
}

/* The rig's index of the bone bound to `role` (enl_rig_get_bone numbering), or -1. */
static int32_t bone_of(enl_context* ctx, enl_rig rig, const char* role) {
  uint32_t morphs, bones, i;
  enl_rig_bone b;
  enl_rig_get_counts(ctx, rig, &morphs, &bones);
  for (i = 0; i < bones; ++i)
    if (enl_rig_get_bone(ctx, rig, i, &b) == ENL_OK && strcmp(b.role, role) == 0)
      return (int32_t)i;
  return -1;
}

int main(void) {
  static const char* const engine_morphs[SLOTS] = {"jawOpen", "eyeBlinkLeft", "eyeBlinkRight",
                                                   "notOnThisRig"};
  static enl_character npcs[NPCS];
  static enl_character_input inputs[NPCS];
  static float weights[NPCS][SLOTS + PAD], rotations[NPCS][4 * 2];
  static uint32_t serials[NPCS]; /* 0: never read */
  static uint8_t dirty[NPCS];
  enl_context* ctx; enl_rig rig; enl_channel_map map;
  enl_character_desc desc = {0};
  enl_channel_map_desc md = {0};
  enl_pose_read read = {0};
  int32_t morphs[SLOTS], bones[2];
  uint32_t k, uploads = 0;
  int frame, i;
  if (!ok(enl_context_create(NULL, &ctx)) || !ok(enl_rig_create_builtin(ctx, &rig))) return 1;
  desc.rig = rig;
  for (k = 0; k < NPCS; ++k) {
    desc.seed = k + 1;
    if (!ok(enl_character_create(ctx, &desc, &npcs[k]))) return 1;
  }

  /* Once per rig: the engine's index table. */
  for (i = 0; i < SLOTS; ++i) morphs[i] = morph_of(ctx, npcs[0], engine_morphs[i]);
  bones[0] = bone_of(ctx, rig, "head");
  bones[1] = bone_of(ctx, rig, "neck");
  md.rig = rig;
  md.morphs = morphs; md.morph_count = SLOTS;
  md.bones = bones; md.bone_count = 2;
  if (!ok(enl_channel_map_create(ctx, &md, &map))) return 1;
  memset(weights, 0, sizeof weights);
  weights[0][SLOTS] = 42.0f; /* the engine's own float after row 0 */

  read.characters = npcs; read.count = NPCS; read.map = map;
  read.space = ENL_BONE_SPACE_LOCAL;
  read.weights = &weights[0][0]; read.weight_stride = SLOTS + PAD;
  read.rotations = &rotations[0][0]; read.rotation_stride = 4 * 2;
  read.serials = serials; read.dirty = dirty;

  for (frame = 0; frame < 120; ++frame) { /* 2 s at 60 frames per second */
    /* 1. What the AI decided, for all at once: every entry is checked before any applies. */
    for (k = 0; k < NPCS; ++k) {
      enl_character_input* in = &inputs[k];
      memset(in, 0, sizeof *in);
      in->character = npcs[k];
      in->flags = ENL_INPUT_STATE_BIT(ENL_STATE_AROUSAL) | ENL_INPUT_EMOTIONS | ENL_INPUT_LOD;
      in->state[ENL_STATE_AROUSAL] = 0.5f;
      in->emotion[ENL_EMOTION_JOY] = k % 2 ? 0.8f : 0.0f;
      in->lod = k < 80 ? ENL_LOD_FULL : ENL_LOD_OFF_SCREEN; /* 20 behind the camera */
      if (k % 3 == 0) {
        in->flags |= ENL_INPUT_TARGET; /* look at the player */
        in->target[1] = 1.6f; in->target[2] = 2.0f;
      }
    }
    if (!ok(enl_set_character_inputs(ctx, inputs, NPCS))) return 1;
    /* 2. One update for everyone. */
    if (!ok(enl_context_update(ctx, 1.0f / 60.0f))) return 1;
    /* 3. One read into the engine's rows; poses that did not change are skipped. */
    if (!ok(enl_read_poses(ctx, &read))) return 1;
    for (k = 0; k < NPCS; ++k)
      if (dirty[k]) ++uploads; /* engine: upload row k of weights and rotations */
  }

  /* The first read writes all 100, later ones the 80 on screen; the untouched slot (no such
   * morph) and the padding keep the engine's values. */
  printf("rows written: %u of %u\n", uploads, 120u * NPCS);
  if (uploads != NPCS + 119u * 80u || weights[0][3] != 0.0f || weights[0][SLOTS] != 42.0f)
    return 1;
  for (k = 0; k < NPCS; ++k)
    for (i = 0; i < 3; ++i)
      if (!(weights[k][i] >= 0.0f && weights[k][i] <= 1.0f)) return 1;
  enl_channel_map_destroy(ctx, map);
  enl_context_destroy(ctx);
  return 0;
}
