/* SPDX-FileCopyrightText: 2026 Enliven contributors
 * SPDX-License-Identifier: MIT */
/* The C compiler's view of enliven.h, printed for test_layout.py to hold cffi's against:
 * the size of every struct, the offset of every field the Python wrapper fills or reads,
 * and the macros' values (including the function-like ENL_INPUT_STATE_BIT that the
 * wrapper re-states). One "kind name [field] value" line each. */
#include <stddef.h>
#include <stdio.h>

#include "enliven/enliven.h"

#define SIZE(T) printf("sizeof %s %zu\n", #T, sizeof(T))
#define FIELD(T, f) printf("offsetof %s %s %zu\n", #T, #f, offsetof(T, f))
#define MACRO(M) printf("macro %s %.9g\n", #M, (double)(M))
#define DEFAULTS(T, M)                                             \
  do {                                                             \
    const T d = M;                                                 \
    const float* f = (const float*)&d; /* every field is a float */ \
    size_t i;                                                      \
    for (i = 0; i < sizeof d / sizeof *f; ++i)                     \
      printf("default %s %zu %.9g\n", #M, i, (double)f[i]);        \
  } while (0)

int main(void) {
  unsigned s;
  SIZE(enl_allocator); SIZE(enl_logger); SIZE(enl_context_desc); SIZE(enl_rig);
  SIZE(enl_mapping_error); SIZE(enl_rig_desc); SIZE(enl_rig_info); SIZE(enl_rig_bone);
  SIZE(enl_binding_entry); SIZE(enl_character); SIZE(enl_character_desc); SIZE(enl_bone_pose);
  SIZE(enl_affect); SIZE(enl_affect_desc); SIZE(enl_profile); SIZE(enl_profile_error);
  SIZE(enl_breathing_state); SIZE(enl_gaze_state); SIZE(enl_eyelid_state);
  SIZE(enl_gaze_desc); SIZE(enl_expressions); SIZE(enl_expression_desc);
  SIZE(enl_expression_error); SIZE(enl_channel_map); SIZE(enl_channel_map_desc);
  SIZE(enl_pose_read); SIZE(enl_character_input);

  FIELD(enl_context_desc, max_characters); FIELD(enl_context_desc, max_rigs);
  FIELD(enl_context_desc, allocator); FIELD(enl_context_desc, logger);
  FIELD(enl_rig_desc, path); FIELD(enl_rig_desc, mapping_json);
  FIELD(enl_rig_desc, mapping_path); FIELD(enl_rig_desc, mapping_name);
  FIELD(enl_rig_bone, name); FIELD(enl_rig_bone, role); FIELD(enl_rig_bone, parent);
  FIELD(enl_rig_bone, driven_index); FIELD(enl_rig_bone, translation);
  FIELD(enl_rig_bone, rotation); FIELD(enl_rig_bone, scale);
  FIELD(enl_character_desc, rig); FIELD(enl_character_desc, seed);
  FIELD(enl_character_desc, blink_rate_per_min);
  FIELD(enl_bone_pose, bone_index); FIELD(enl_bone_pose, translation);
  FIELD(enl_bone_pose, rotation); FIELD(enl_bone_pose, scale);
  FIELD(enl_channel_map_desc, rig); FIELD(enl_channel_map_desc, morphs);
  FIELD(enl_channel_map_desc, morph_count); FIELD(enl_channel_map_desc, bones);
  FIELD(enl_channel_map_desc, bone_count);
  FIELD(enl_pose_read, characters); FIELD(enl_pose_read, count); FIELD(enl_pose_read, map);
  FIELD(enl_pose_read, space); FIELD(enl_pose_read, weights);
  FIELD(enl_pose_read, weight_stride); FIELD(enl_pose_read, rotations);
  FIELD(enl_pose_read, rotation_stride); FIELD(enl_pose_read, translations);
  FIELD(enl_pose_read, translation_stride); FIELD(enl_pose_read, scales);
  FIELD(enl_pose_read, scale_stride); FIELD(enl_pose_read, serials);
  FIELD(enl_pose_read, dirty);
  FIELD(enl_character_input, character); FIELD(enl_character_input, flags);
  FIELD(enl_character_input, state); FIELD(enl_character_input, emotion);
  FIELD(enl_character_input, target); FIELD(enl_character_input, conversation_mode);
  FIELD(enl_character_input, lod);

  MACRO(ENL_VERSION_MAJOR); MACRO(ENL_VERSION_MINOR); MACRO(ENL_VERSION_PATCH);
  MACRO(ENL_VERSION); MACRO(ENL_MAX_DT); MACRO(ENL_INPUT_STATES); MACRO(ENL_INPUT_EMOTIONS);
  MACRO(ENL_INPUT_TARGET); MACRO(ENL_INPUT_CLEAR_TARGET); MACRO(ENL_INPUT_CONVERSATION);
  MACRO(ENL_INPUT_LOD);
  for (s = 0; s < 5; ++s) printf("state_bit %u %u\n", s, ENL_INPUT_STATE_BIT(s));
  DEFAULTS(enl_affect_desc, ENL_AFFECT_DESC_DEFAULT);
  DEFAULTS(enl_gaze_desc, ENL_GAZE_DESC_DEFAULT);
  return 0;
}
