/* SPDX-FileCopyrightText: 2026 Enliven contributors
 * SPDX-License-Identifier: MIT */
#ifndef ENLIVEN_ENLIVEN_H
#define ENLIVEN_ENLIVEN_H

/*
 * Enliven: the game AI's state in, a living face and body out, every frame.
 *
 * A context owns rigs and characters. A rig describes a skeleton and its morph targets
 * (the built-in character, or a glTF file). A character is one living instance on a rig,
 * with its own seed. Each frame the game calls an update, then reads each character's
 * pose: one weight per morph target of the rig, and the local transforms of the bones
 * Enliven drives. docs/c_api.md is the tour; every function below says its rules.
 *
 * Conventions
 * - Every fallible call returns enl_result. ENL_OK is 0. On failure nothing is changed
 *   and enl_last_error() on the same thread says why (it never signals failure itself).
 * - Outputs are written only on success.
 * - Seconds, metres; rotations are unit quaternions (x, y, z, w); glTF axes (+Y up, the
 *   character faces +Z; "left" is the character's own left).
 * - Thread safety: a context is not locked. Calls on one context must not overlap, with
 *   two exceptions: enl_context_update_range() on disjoint ranges may run on several
 *   threads at once, and the read-only queries (enl_character_get_*, *_count, *_name,
 *   enl_read_poses) may run on any threads while no call that changes the context runs.
 *   Different contexts are independent. enl_last_error() is per thread.
 * - Handles (enl_rig, enl_character, enl_channel_map, ...) carry a generation: a handle
 *   used after its destroy is refused with ENL_ERROR_INVALID_HANDLE, never a crash. The
 *   zero handle is invalid.
 */

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ENL_API marks the functions that the shared library exports. The library is compiled with
 * hidden visibility and linked with a version script (bridge/package/enliven.map), so that
 * libenliven.so exports enl_* and nothing else (docs/packaging.md). On GCC and Clang the
 * attribute is always there: it is what exports the functions, and it keeps them visible to a
 * program that includes this header under `#pragma GCC visibility push(hidden)`. On Windows,
 * a program using the DLL defines ENL_SHARED (the CMake target Enliven::enliven_shared does). */
#if defined(_WIN32)
#if defined(ENL_BUILDING_LIBRARY)
#define ENL_API __declspec(dllexport)
#elif defined(ENL_SHARED)
#define ENL_API __declspec(dllimport)
#else
#define ENL_API
#endif
#elif defined(__GNUC__)
#define ENL_API __attribute__((visibility("default")))
#else
#define ENL_API
#endif

/* ---- Version ---------------------------------------------------------------------- */

#define ENL_VERSION_MAJOR 0
#define ENL_VERSION_MINOR 1
#define ENL_VERSION_PATCH 0
/** The version as one number: major * 10000 + minor * 100 + patch. */
#define ENL_VERSION (ENL_VERSION_MAJOR * 10000 + ENL_VERSION_MINOR * 100 + ENL_VERSION_PATCH)

/** The library's version as ENL_VERSION computes it; compare with the header's macro to
 * catch a header/library mismatch. Thread safe. */
ENL_API uint32_t enl_version(void);
/** The library's version as "major.minor.patch". Static storage. Thread safe. */
ENL_API const char* enl_version_string(void);

/* ---- Results and errors ----------------------------------------------------------- */

typedef enum enl_result {
  ENL_OK = 0,
  ENL_ERROR_INVALID_ARGUMENT = 1, /**< NULL pointer, NaN, out-of-range value, bad enum. */
  ENL_ERROR_INVALID_HANDLE = 2,   /**< Zero, destroyed or foreign handle. */
  ENL_ERROR_BUFFER_TOO_SMALL = 3, /**< The output array is shorter than needed. */
  ENL_ERROR_OUT_OF_MEMORY = 4,    /**< The allocator failed. */
  ENL_ERROR_CAPACITY = 5,         /**< The context's max_characters or max_rigs is reached. */
  ENL_ERROR_IO = 6,               /**< A file could not be read or written. */
  ENL_ERROR_INVALID_DATA = 7,     /**< A file was read but its content is not usable. */
  ENL_ERROR_UNSUPPORTED = 8,      /**< Valid, but not something Enliven does (yet). */
  ENL_RESULT_COUNT_
} enl_result;

/** A short English name for `result`, e.g. "invalid argument". Never NULL (unknown values
 * give "unknown result"). Static storage. Thread safe. */
ENL_API const char* enl_result_string(int32_t result);

/** The message of the last failed call on this thread (it names the function and what
 * was wrong), or "" if none failed yet. Valid until the next Enliven call on this thread.
 * Successful calls do not clear it. Thread safe (per-thread storage). */
ENL_API const char* enl_last_error(void);

/* ---- Allocation and logging hooks ------------------------------------------------- */

/** Memory hooks for the context's per-character memory: the context, its rig table, the
 * character arrays, pose buffers, each rig's outer record and the channel maps (their table
 * and slots). The global heap holds the rest: what a rig holds inside (skeleton, names,
 * mesh, binding report, the glTF importer), profiles and expression sets (their compilers,
 * compiled tables, evaluators and the context's tables of them) and recorders
 * (docs/c_api.md lists them). Enliven allocates only in create/destroy/load/record calls,
 * never in updates or queries. `alloc` returns memory aligned to at least 16 bytes, or
 * NULL. */
typedef struct enl_allocator {
  void* (*alloc)(size_t size, void* user_data);
  void (*free)(void* ptr, void* user_data);
  void* user_data;
} enl_allocator;

typedef enum enl_log_level {
  ENL_LOG_ERROR = 0,
  ENL_LOG_WARNING = 1,
  ENL_LOG_INFO = 2
} enl_log_level;

/** Receives ENL_LOG_ERROR with enl_last_error()'s message for every failing call on the
 * context (and a failing enl_context_create given it), and warnings. Called from the
 * thread that made the call, never from an update. */
typedef struct enl_logger {
  void (*log)(enl_log_level level, const char* message, void* user_data);
  void* user_data;
} enl_logger;

/* ---- Context ---------------------------------------------------------------------- */

typedef struct enl_context enl_context;

/** Zero means default for every field. */
typedef struct enl_context_desc {
  uint32_t max_characters; /**< Characters alive at once. Default 1024. [Limit: 1..1048575] */
  uint32_t max_rigs;       /**< Rigs alive at once. Default 64. [Limit: 1..65535] */
  enl_allocator allocator; /**< Both functions NULL: malloc/free. Set both or neither. */
  enl_logger logger;       /**< NULL log: errors go only to enl_last_error(). */
} enl_context_desc;

/** Creates a context. All of its memory for characters is reserved here, so that
 * creating characters later allocates only their pose buffers.
 * @param desc NULL or a desc; zero fields mean default.
 * @param out_context receives the context; the caller destroys it.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_OUT_OF_MEMORY. */
ENL_API enl_result enl_context_create(const enl_context_desc* desc, enl_context** out_context);

/** Destroys a context with all its rigs, characters and their buffers. NULL is a no-op.
 * Pointers obtained from it become invalid. Not thread safe with other calls on it. */
ENL_API void enl_context_destroy(enl_context* context);

/* ---- Rigs ------------------------------------------------------------------------- */

/** A rig handle, valid within the context that made it. */
typedef struct enl_rig {
  uint32_t id;
} enl_rig;

/** Creates the built-in character's rig: a stylized head and upper body with the
 * canonical skeleton and the 52 ARKit morph targets. Needs no file.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_CAPACITY, ENL_ERROR_OUT_OF_MEMORY. */
ENL_API enl_result enl_rig_create_builtin(enl_context* context, enl_rig* out_rig);

/** Loads a rig from a glTF 2.0 file (.gltf with its buffers or data URIs, .glb, or a VRM
 * 0.x / 1.0 .vrm) and binds Enliven's channels to it once: the VRM humanoid map, then the
 * naming conventions of Mixamo, Ready Player Me, VRoid, Blender, Unreal and Unity and ARKit's
 * spellings, then the hierarchy; rigs without ARKit targets get their own expressions and
 * morphs driven (VRM presets, morphs named after emotions). Bones are the skin joints with
 * their ancestors (all nodes when there is no skin). Compressed or extended files bind
 * (EXT_meshopt_compression is decoded; other extensions are not needed to bind). Which way
 * the rig faces and its scale are found from it. enl_rig_get_binding_report() says what bound
 * (docs/bring_your_own_character.md). Same as enl_rig_create() without a mapping.
 * @param path UTF-8 path. The file is read during the call (and again by a bake).
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_IO (missing, unreadable, a
 *   directory), ENL_ERROR_INVALID_DATA (not glTF, truncated, wrong version, indices out of
 *   range...), ENL_ERROR_CAPACITY, ENL_ERROR_OUT_OF_MEMORY. */
ENL_API enl_result enl_rig_create_from_file(enl_context* context, const char* path,
                                            enl_rig* out_rig);

/** Destroys the handle. Characters made on the rig keep it alive until they go.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_rig_destroy(enl_context* context, enl_rig rig);

/** Counts of the rig's morph targets and bones. */
ENL_API enl_result enl_rig_get_counts(const enl_context* context, enl_rig rig,
                                      uint32_t* out_morph_count, uint32_t* out_bone_count);

/** Where a mapping was refused; the full message ("file:line:column: key: message") is in
 * enl_last_error(). */
typedef struct enl_mapping_error {
  int32_t line;    /**< 1-based; 0 when the text was not the problem (e.g. unreadable). */
  int32_t column;  /**< 1-based, in bytes; 0 when unknown. */
  char key[192];   /**< JSON pointer of the entry, e.g. "/outputs/Angry/from"; truncated to
                        fit, always NUL-terminated. */
} enl_mapping_error;

/** A rig from a file, with an optional mapping (docs/bring_your_own_character.md): custom
 * bone and morph names, the facing, and which emotions and channels drive the rig's own
 * morphs and expressions. Zero fields mean none. */
typedef struct enl_rig_desc {
  const char* path;          /**< Required: the .gltf, .glb or .vrm file (UTF-8). */
  const char* mapping_json;  /**< A mapping as JSON text, or NULL. */
  const char* mapping_path;  /**< A mapping file, or NULL. Not both. */
  const char* mapping_name;  /**< How errors name mapping_json; NULL: "mapping". */
} enl_rig_desc;

/** Loads a rig like enl_rig_create_from_file(), binding it with the mapping if one is
 * given. A mapping whose names the rig lacks is refused (nothing is created).
 * @param out_error NULL or where to write the mapping error's position.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_IO (model or mapping file),
 *   ENL_ERROR_INVALID_DATA (model or mapping), ENL_ERROR_UNSUPPORTED, ENL_ERROR_CAPACITY,
 *   ENL_ERROR_OUT_OF_MEMORY. */
ENL_API enl_result enl_rig_create(enl_context* context, const enl_rig_desc* desc,
                                  enl_rig* out_rig, enl_mapping_error* out_error);

/** What a rig is, as loaded and bound. */
typedef struct enl_rig_info {
  int32_t format;         /**< 0 built in code, 1 glTF 2.0, 2 VRM 0.x, 3 VRM 1.0. */
  int32_t facing_source;  /**< 0 default (+Z), 1 VRM rule, 2 skeleton geometry, 3 mapping. */
  float forward[3];       /**< Model-space facing found (each character starts with it;
                               enl_character_set_facing overrides). */
  float up[3];
  uint32_t bone_count;
  uint32_t morph_count;
  uint32_t expression_count; /**< The file's expressions (VRM presets and custom). */
  uint32_t binding_count;    /**< Entries of the binding report. */
} enl_rig_info;

ENL_API enl_result enl_rig_get_info(const enl_context* context, enl_rig rig,
                                    enl_rig_info* out_info);

/** One bone of a rig: what an engine needs to pose the whole skeleton from the driven
 * bones (forward kinematics: the undriven bones stay at their rest transform). */
typedef struct enl_rig_bone {
  const char* name;      /**< As the file spells it. Lives as long as the rig. */
  const char* role;      /**< Enliven's role bound to it ("head", "leftEye", ... as in
                              enl_binding_entry.channel), or "" for none. Static storage. */
  int32_t parent;        /**< Index of the parent bone, -1 for a root. Parents come first
                              (parent < own index). */
  int32_t driven_index;  /**< Its slot in enl_character_get_bone_poses() (and
                              enl_character_get_bone_name()) of the rig's characters, or -1
                              when Enliven does not drive it. */
  float translation[3];  /**< Rest local transform, parent space: metres (model units), */
  float rotation[4];     /**< unit quaternion x, y, z, w, */
  float scale[3];        /**< and scale (glTF TRS order: scale, rotate, translate). */
} enl_rig_bone;

/** Bone `index` (0 .. bone count of enl_rig_get_counts() - 1) of the rig, in rig order.
 * Thread safe like the other read-only queries.
 * @param out_bone receives the bone; its strings live as long as the rig.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL, index out of range),
 *   ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_rig_get_bone(const enl_context* context, enl_rig rig, uint32_t index,
                                    enl_rig_bone* out_bone);

/** Kinds of binding report entries (enl_binding_entry.kind). */
typedef enum enl_binding_kind {
  ENL_BINDING_BONE = 0,       /**< A bone role (channel: "head", "leftIndexProximal"...). */
  ENL_BINDING_FACE = 1,       /**< An ARKit face channel ("eyeBlinkLeft"...). */
  ENL_BINDING_EXPRESSION = 2, /**< A rig expression or morph Enliven drives, or cannot. */
  ENL_BINDING_GAZE = 3,       /**< How the eyes are shown (eye bones, eyeLook morphs, VRM
                                   lookAt expressions, or nothing). */
  ENL_BINDING_FACING = 4,     /**< The facing found and how. */
  ENL_BINDING_SCALE = 5,      /**< The rig's height and armature scale. */
  ENL_BINDING_NOTE = 6        /**< What the importer or mapping wants a user to know. */
} enl_binding_kind;

/** One entry of a rig's binding report. Strings live as long as the rig; "" when empty. */
typedef struct enl_binding_entry {
  int32_t kind;          /**< An enl_binding_kind. */
  const char* channel;   /**< Enliven's role or channel, or what is driven. */
  const char* bound_to;  /**< The rig's bone, morph or source; "" when missing. */
  const char* source;    /**< How it was found: "exact name", "VRM humanoid", "name",
                              "hierarchy", "mapping", "VRM preset", ... */
  const char* note;      /**< When something is missing, what Enliven does instead
                              (e.g. "no eye bones: gaze uses eyeLook* morphs"); for a
                              driven expression, the morphs it moves with their bind
                              weights ("moves blink_left (1), blink_right (1)"). */
} enl_binding_entry;

/** Entry `index` (0 .. enl_rig_info.binding_count - 1) of the rig's binding report. */
ENL_API enl_result enl_rig_get_binding_entry(const enl_context* context, enl_rig rig,
                                             uint32_t index, enl_binding_entry* out_entry);

/** The binding report as text, one line per entry (what `enliven inspect` prints). The
 * string lives as long as the rig. */
ENL_API enl_result enl_rig_get_binding_report(const enl_context* context, enl_rig rig,
                                              const char** out_text);

/* ---- Characters ------------------------------------------------------------------- */

/** A character handle, valid within the context that made it. */
typedef struct enl_character {
  uint32_t id;
} enl_character;

/** Zero means default for every field but `rig`. */
typedef struct enl_character_desc {
  enl_rig rig;               /**< Required. */
  uint64_t seed;             /**< 0: derived from the context's creation count, so each
                                  character differs yet a replay of the same calls
                                  repeats them. Same seed + same calls = same pose bits. */
  float blink_rate_per_min;  /**< Mean spontaneous blinks per minute at rest. 0: 15.
                                  [Limit: 0..60; negative refused] */
} enl_character_desc;

/** Creates a character on a rig (bound when the rig was made), facing the way the rig
 * faces. Its pose starts at rest (all weights 0).
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE (rig),
 *   ENL_ERROR_CAPACITY, ENL_ERROR_OUT_OF_MEMORY. */
ENL_API enl_result enl_character_create(enl_context* context, const enl_character_desc* desc,
                                        enl_character* out_character);

/** Destroys a character and frees its pose buffers.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_destroy(enl_context* context, enl_character character);

/** Number of live characters; with enl_context_update_range() it lets a job system split
 * the context's characters into ranges [0, count). Destroying a character reorders the
 * range. */
ENL_API enl_result enl_context_get_character_count(const enl_context* context,
                                                   uint32_t* out_count);

/* ---- Update ----------------------------------------------------------------------- */

/** The largest dt accepted, in seconds. Longer frames are refused as a caller bug. */
#define ENL_MAX_DT 60.0f

/** Advances one character by `dt` seconds and writes its pose. Never allocates, locks or
 * throws. dt = 0 re-evaluates the pose without advancing time. A long dt (a hitch or a
 * pause) is integrated as at most 0.1 s of motion: a blink in progress finishes over the
 * next frames rather than popping, and missed blinks are not caught up.
 * @param dt seconds. [Limit: 0..ENL_MAX_DT, finite]
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_update(enl_context* context, enl_character character,
                                        float dt);

/** Advances every live character by `dt`, in one pass over flat arrays (the fast path).
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT. */
ENL_API enl_result enl_context_update(enl_context* context, float dt);

/** Advances the characters with dense indices [first, first + count) of the context.
 * Disjoint ranges may run concurrently on different threads; the result is bit-identical
 * to one enl_context_update() call.
 * At most 8 updates of one context may run at once.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (range past the character count, bad dt),
 *   ENL_ERROR_CAPACITY (more than 8 concurrent updates). */
ENL_API enl_result enl_context_update_range(enl_context* context, uint32_t first,
                                            uint32_t count, float dt);

/** Advances the listed characters by `dt`. Everything is checked first: if any handle is
 * invalid, or 8 updates of the context already run (CAPACITY), none is updated.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE, ENL_ERROR_CAPACITY. */
ENL_API enl_result enl_update_characters(enl_context* context,
                                         const enl_character* characters, uint32_t count,
                                         float dt);

/** Level of detail: how much of a character's pose its updates write. Every tier advances
 * the whole state (blinks, breathing, mood, the gaze's timing and targets), so a
 * character that comes back keeps its rhythm; only the writing, and the work that only
 * feeds it, is skipped. */
typedef enum enl_lod {
  ENL_LOD_FULL = 0,        /**< Everything (the default). */
  ENL_LOD_NO_FINGERS = 1,  /**< No finger curls (the fingers rest) and no vergence on a
                                target (the eyes converge at the idle 2 m, and the time on
                                target is not counted): a character a few metres away. */
  ENL_LOD_FACE_ONLY = 2,   /**< Face weights, eyes, head and neck; breathing bones,
                                shoulders and fingers rest. */
  ENL_LOD_OFF_SCREEN = 3   /**< State advances, no pose is written: the last pose stays
                                and its serial (enl_read_poses) does not change; the
                                gaze queries report that pose's eyes. Back on screen, the
                                eyes re-aim within their speed limit. */
} enl_lod;

/** Sets a character's level of detail (enl_lod). What the new tier no longer writes goes
 * back to rest at once. Setting the tier the character already has changes nothing (an
 * engine may send every character's tier every frame). Default ENL_LOD_FULL.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (unknown tier), ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_lod(enl_context* context, enl_character character,
                                         int32_t lod);

/* ---- Reading the pose ------------------------------------------------------------- */

/** Number of morph weights in the character's pose (the rig's morph-target count). */
ENL_API enl_result enl_character_get_morph_count(const enl_context* context,
                                                 enl_character character,
                                                 uint32_t* out_count);

/** Name of morph target `index`: the rig's own spelling. The string lives as long as
 * the rig. @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (index out of range), ... */
ENL_API enl_result enl_character_get_morph_name(const enl_context* context,
                                                enl_character character, uint32_t index,
                                                const char** out_name);

/** Copies the pose's morph weights, one per morph target of the rig in rig order, each in
 * [0, 1]. Targets Enliven does not drive are 0.
 * @param out_weights array of `capacity` floats.
 * @return ENL_OK, ENL_ERROR_BUFFER_TOO_SMALL (capacity < morph count), ... */
ENL_API enl_result enl_character_get_morph_weights(const enl_context* context,
                                                   enl_character character,
                                                   float* out_weights, uint32_t capacity);

/** One driven bone's pose. */
typedef struct enl_bone_pose {
  uint32_t bone_index;   /**< Index of the bone in the rig (enl_character_get_bone_name). */
  float translation[3];  /**< Parent space, metres. */
  float rotation[4];     /**< Parent space, unit quaternion x, y, z, w. */
  float scale[3];
} enl_bone_pose;

/** Which transform enl_character_get_bone_poses() writes. */
typedef enum enl_bone_space {
  /** The full local transform (rest combined with Enliven's motion): set it as the
   * bone's local transform when the engine has no animation of its own on that bone. */
  ENL_BONE_SPACE_LOCAL = 0,
  /** Enliven's motion only, as an offset from rest: local = rest * offset (translation
   * added, rotation applied after rest, scale multiplied). Layer it onto the engine's
   * own animation this way. */
  ENL_BONE_SPACE_OFFSET = 1
} enl_bone_space;

/** Number of bones the character's pose drives (the canonical roles the rig binds). */
ENL_API enl_result enl_character_get_bone_count(const enl_context* context,
                                                enl_character character,
                                                uint32_t* out_count);

/** Name of driven bone `index` (0..bone count - 1), as the rig spells it. */
ENL_API enl_result enl_character_get_bone_name(const enl_context* context,
                                               enl_character character, uint32_t index,
                                               const char** out_name);

/** Copies the driven bones' poses in the space asked for.
 * @return ENL_OK, ENL_ERROR_BUFFER_TOO_SMALL, ENL_ERROR_INVALID_ARGUMENT (bad space), ... */
ENL_API enl_result enl_character_get_bone_poses(const enl_context* context,
                                                enl_character character,
                                                int32_t space,
                                                enl_bone_pose* out_poses, uint32_t capacity);

/** Seconds of simulated time the character has lived (the sum of its dts). */
ENL_API enl_result enl_character_get_time(const enl_context* context, enl_character character,
                                          double* out_seconds);

/* ---- Blinking --------------------------------------------------------------------- */

typedef enum enl_eye { ENL_EYE_LEFT = 0, ENL_EYE_RIGHT = 1 } enl_eye;

/** Blinks both eyes now, or right after the blink in progress. Resets the wait for the
 * next spontaneous blink. @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ..._HANDLE. */
ENL_API enl_result enl_character_request_blink(enl_context* context, enl_character character);

/** Winks one eye: closes it, holds it closed for `hold_seconds`, reopens it. The other
 * eye goes on blinking. A second wink while the first is closed extends it.
 * @param hold_seconds [Limit: 0..60]
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_request_wink(enl_context* context, enl_character character,
                                              int32_t eye, float hold_seconds);

/** Sets the character's base spontaneous blink rate (the mood layer scales it, e.g. in
 * conversation). 0 stops spontaneous blinks. [Limit: 0..60 per minute]
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_blink_rate(enl_context* context, enl_character character,
                                                float blinks_per_minute);

/* ---- AI state --------------------------------------------------------------------- */

typedef enum enl_conversation_mode {
  ENL_CONVERSATION_IDLE = 0,       /**< With a target: looks at it steadily. */
  ENL_CONVERSATION_LISTENING = 1,  /**< With a target (the speaker): looks at it in ~7.9 s
                                        bouts, away for ~0.43 s (Eyes Alive). */
  ENL_CONVERSATION_SPEAKING = 2    /**< Blinks about 1.5x as often (Bentivoglio 1997); with a
                                        target (the listener): ~3.1 s at it, ~0.93 s away. */
} enl_conversation_mode;

/** Sets what the character is doing in a conversation.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (unknown mode), ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_conversation_mode(enl_context* context,
                                                       enl_character character,
                                                       int32_t mode);

/* ---- Affect: fatigue, pain, mood, emotions ------------------------------------------ */

/* The AI sets targets whenever it likes; each character's smoothed state moves towards
 * them (emotions rise in ~0.2 s and fade over ~3 s, the mood follows over ~8 s, fatigue
 * over a minute: docs/mood.md), so nothing pops however the AI jumps. The character's
 * profile maps the smoothed state onto its face, blinks, breathing, gaze and grip. */

typedef enum enl_state {
  ENL_STATE_FATIGUE = 0,   /**< 0 rested .. 1 exhausted. */
  ENL_STATE_PAIN = 1,      /**< 0 none .. 1 worst (PSPI 16 of 16 on the default profile). */
  ENL_STATE_PLEASURE = 2,  /**< Mood, PAD model: -1 .. 1. */
  ENL_STATE_AROUSAL = 3,   /**< -1 calm .. 1 highly aroused. */
  ENL_STATE_DOMINANCE = 4  /**< -1 .. 1. */
} enl_state;

typedef enum enl_emotion {
  ENL_EMOTION_JOY = 0,
  ENL_EMOTION_SADNESS,
  ENL_EMOTION_ANGER,
  ENL_EMOTION_FEAR,
  ENL_EMOTION_SURPRISE,
  ENL_EMOTION_DISGUST,
  ENL_EMOTION_CONTEMPT,
  ENL_EMOTION_RELIEF,
  ENL_EMOTION_COUNT
} enl_emotion;

/** The name of an emotion ("joy", ...), or NULL for an unknown value. Static storage. */
ENL_API const char* enl_emotion_name(int32_t emotion);

/** Sets the target of one state value. Fatigue and pain take [0, 1], the PAD axes
 * [-1, 1]; values outside, NaN and infinities are refused (nothing is clamped silently).
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_state(enl_context* context, enl_character character,
                                           int32_t state, float value);

/** Sets the target intensity of an emotion, [0, 1] (0 lets it fade). Each emotion pushes
 * the mood by its PAD values while it lasts and shows its facial prototype.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_emotion(enl_context* context, enl_character character,
                                             int32_t emotion, float intensity);

/** The same by name, case-insensitive ("joy", "sadness", "anger", "fear", "surprise",
 * "disgust", "contempt", "relief"). An unknown name is ENL_ERROR_INVALID_ARGUMENT. */
ENL_API enl_result enl_character_set_emotion_by_name(enl_context* context,
                                                     enl_character character,
                                                     const char* name, float intensity);

/** A character's affect. */
typedef struct enl_affect {
  float fatigue;
  float pain;
  float pleasure;  /**< The mood. */
  float arousal;
  float dominance;
  float emotion[ENL_EMOTION_COUNT];
  /** The mood pushed by the emotions, clamped to [-1, 1]: what the profile reads. Equal
   * to the mood in the targets. */
  float effective_pleasure;
  float effective_arousal;
  float effective_dominance;
} enl_affect;

/** Reads the smoothed state (as of the last update) and/or the targets the AI set; either
 * pointer may be NULL, not both. */
ENL_API enl_result enl_character_get_affect(const enl_context* context, enl_character character,
                                            enl_affect* out_current, enl_affect* out_targets);

/** How fast every character's affect follows the AI (docs/mood.md). Each value moves by
 * x += (target - x) * (1 - exp(-dt / tau)), with the rise tau towards a higher target and
 * the fall tau towards a lower one; each value's speed is also capped at 1.2 x its range /
 * its faster tau, so no frame ever jumps. Start from ENL_AFFECT_DESC_DEFAULT.
 * [Limit: every field 0.01..3600 s] */
typedef struct enl_affect_desc {
  float emotion_rise_s;   /**< 0.2: emotions rise in a fraction of a second. */
  float emotion_decay_s;  /**< 3: and fade over seconds. */
  float mood_s;           /**< 8: the mood (PAD) follows slowly, both ways. */
  float pain_rise_s;      /**< 0.1: pain arrives as a flinch, */
  float pain_fall_s;      /**< 2: and eases slowly. */
  float fatigue_rise_s;   /**< 60: fatigue builds and clears over about a minute. */
  float fatigue_fall_s;   /**< 60 */
} enl_affect_desc;

#define ENL_AFFECT_DESC_DEFAULT { 0.2f, 3.0f, 8.0f, 0.1f, 2.0f, 60.0f, 60.0f }

/** Sets the affect dynamics of all the context's characters. Checked first; on failure
 * nothing changes. @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (names the field). */
ENL_API enl_result enl_context_set_affect_desc(enl_context* context, const enl_affect_desc* desc);
ENL_API enl_result enl_context_get_affect_desc(const enl_context* context,
                                               enl_affect_desc* out_desc);

/* ---- Profiles --------------------------------------------------------------------- */

/* A profile is the whole mapping from affect to face and drives, as JSON (docs/mood.md
 * has the format; enl_builtin_profile_json() is a full commented example). Every
 * character starts on the built-in profile, the zero handle. Profiles are shared: one
 * can serve any number of characters, and replacing it (hot reload) changes them all at
 * their next update. */

typedef struct enl_profile {
  uint32_t id;
} enl_profile;

/** Where a profile was refused; the full message ("file:line:column: key: message") is in
 * enl_last_error(). */
typedef struct enl_profile_error {
  int32_t line;    /**< 1-based; 0 when the text was not the problem (e.g. unreadable). */
  int32_t column;  /**< 1-based, in bytes; 0 when unknown. */
  char key[192];   /**< JSON pointer of the entry, e.g. "/outputs/jawOpen/terms/0/curve";
                        truncated to fit, always NUL-terminated. */
} enl_profile_error;

/** The built-in profile's JSON, with the sources of its numbers as comments. Static. */
ENL_API const char* enl_builtin_profile_json(void);

/** Compiles a profile from JSON text. Unknown keys, names and malformed curves are errors.
 * @param name_for_errors how errors name the text (e.g. its file name); NULL: "profile".
 * @param out_error NULL or where to write the position.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_DATA, ENL_ERROR_CAPACITY
 *   (255 profiles besides the built-in one), ENL_ERROR_OUT_OF_MEMORY. */
ENL_API enl_result enl_profile_create_from_json(enl_context* context, const char* json,
                                                const char* name_for_errors,
                                                enl_profile* out_profile,
                                                enl_profile_error* out_error);

/** The same from a file. @return ... ENL_ERROR_IO when it cannot be read. */
ENL_API enl_result enl_profile_create_from_file(enl_context* context, const char* path,
                                                enl_profile* out_profile,
                                                enl_profile_error* out_error);

/** Hot reload: replaces the profile behind a handle with new JSON, for every character on
 * it, from their next update. A profile that does not load changes nothing: the previous
 * one stays in use and the result and enl_last_error() say why. The built-in profile (the
 * zero handle) cannot be replaced. */
ENL_API enl_result enl_profile_reload_from_json(enl_context* context, enl_profile profile,
                                                const char* json, const char* name_for_errors,
                                                enl_profile_error* out_error);
ENL_API enl_result enl_profile_reload_from_file(enl_context* context, enl_profile profile,
                                                const char* path, enl_profile_error* out_error);

/** Destroys a profile; its characters go back to the built-in one. */
ENL_API enl_result enl_profile_destroy(enl_context* context, enl_profile profile);

/** Puts a character on a profile (the zero handle: the built-in one). */
ENL_API enl_result enl_character_set_profile(enl_context* context, enl_character character,
                                             enl_profile profile);

/** Overrides one entry of the profile for this character only: the base value of an
 * output, named as in the profile ("eyelid_baseline", "mouthSmileLeft", ...); the
 * profile's terms still add to it. At most 8 per character; setting one again replaces
 * it. The value must lie in the output's range.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (unknown output, value out of range),
 *   ENL_ERROR_CAPACITY (8 already), ENL_ERROR_OUT_OF_MEMORY, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_profile_override(enl_context* context,
                                                      enl_character character,
                                                      const char* output, float base);

/** Removes every override of a character. */
ENL_API enl_result enl_character_clear_profile_overrides(enl_context* context,
                                                         enl_character character);

/* ---- Body: breathing, grip, idle noise -------------------------------------------- */

/** Sets the character's own breathing (docs/breathing.md): the profile's state terms add
 * to this rate (arousal, pain and exhaustion raise it) and multiply this depth. The rate
 * changes smoothly: the phase never jumps. Default: the profile's (12 breaths/min calm on
 * the built-in profile) and depth 1.
 * @param breaths_per_minute [Limit: 4..40]
 * @param depth amplitude multiplier of the breastbone scale, chest and shoulder motion.
 *   [Limit: 0..3]
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_breathing(enl_context* context, enl_character character,
                                               float breaths_per_minute, float depth);

/** The current breath, e.g. to sync a breathing sound. */
typedef struct enl_breathing_state {
  float phase;          /**< [0, 1): 0 = start of inhalation. */
  float rate_per_min;   /**< Effective rate of this breath (drive with its variation). */
  float lung;           /**< [0, 1] lung-volume-like wave (1 = end of inhalation). */
  int32_t sigh;         /**< 1 while this breath is a sigh. */
} enl_breathing_state;

ENL_API enl_result enl_character_get_breathing(const enl_context* context,
                                               enl_character character,
                                               enl_breathing_state* out_state);

typedef enum enl_hand { ENL_HAND_LEFT = 0, ENL_HAND_RIGHT = 1 } enl_hand;

/** Sets a hand's grip tension: 0 a relaxed hand, 1 a fist. The hand eases there and keeps
 * clenching and releasing a little around it; the profile's state terms add to it (anger,
 * fear and pain tighten, relief loosens). Default: the profile's (0.2). [Limit: 0..1] */
ENL_API enl_result enl_character_set_grip(enl_context* context, enl_character character,
                                          int32_t hand, float tension);

/** Says the hand holds an object (holding = 1) whose grip pose is `hold_tension`: the
 * fingers then stay on that pose and tension only modulates around it. holding = 0
 * releases it. @param hold_tension [Limit: 0..1] */
ENL_API enl_result enl_character_set_grip_hold(enl_context* context, enl_character character,
                                               int32_t hand, int32_t holding,
                                               float hold_tension);

/** Sets the idle noise drives: amplitude multiplier (1: head about 1.5 degrees) and
 * frequency multiplier (1: about 0.3 Hz); the profile's head and face noise scales
 * multiply the amplitude. [Limit: amplitude 0..5, frequency 0.1..5] */
ENL_API enl_result enl_character_set_idle_noise(enl_context* context, enl_character character,
                                                float amplitude, float frequency_scale);

/** Feeds the engine's own pose of some bones this frame (e.g. a forearm posed by IK), for
 * channel expressions to read. `bone_index` is the rig's bone index and must be one of the
 * character's driven bones (enl_character_get_bone_name). The values stay until replaced
 * or cleared. At most 64 poses per call; all are checked before any is stored. The first
 * call for a character allocates room for its bone poses (through the context's allocator);
 * characters never fed any carry none.
 * @param space LOCAL: full local transforms; OFFSET: offsets from rest.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (bone not driven, non-finite values, zero
 *   rotation, more than 64 poses), ENL_ERROR_INVALID_HANDLE, ENL_ERROR_OUT_OF_MEMORY. */
ENL_API enl_result enl_character_set_input_bones(enl_context* context, enl_character character,
                                                 int32_t space,
                                                 const enl_bone_pose* poses, uint32_t count);

/** Forgets every bone pose fed with enl_character_set_input_bones. */
ENL_API enl_result enl_character_clear_input_bones(enl_context* context,
                                                   enl_character character);

/* ---- Gaze and look-at ------------------------------------------------------------ */

/* With no attention target a character's eyes wander (saccades, occasional look-aways that
 * bring the head). With a target, the look-at overrides the wander: the eyes jump to it and
 * the head follows when the shift is large, within the limits of enl_gaze_desc; a target
 * behind the head is let go of smoothly, never with a flip. docs/gaze.md has the model. */

/** What a world transform given to enl_character_set_world_transform() is of. */
typedef enum enl_world_space {
  /** The character's root: the neck's parent is placed by the rig's rest pose and
   * Enliven's own chest motion. Right for characters whose body the engine does not bend. */
  ENL_WORLD_ROOT = 0,
  /** The bone the neck hangs from (the chest on most rigs), as the engine posed it this
   * frame: exact when the engine's own animation bends the spine. */
  ENL_WORLD_NECK_PARENT = 1
} enl_world_space;

/** Sets where the character is in the world: a column-major affine 4x4 matrix (glTF,
 * GLM and OpenGL order: matrix[12..14] is the translation). Scale, even non-uniform, is
 * allowed; mirroring (determinant <= 0) is not. Default: identity root. Set it each frame
 * the character moves.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL, non-finite, not affine, singular or
 *   mirroring, unknown space), ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_world_transform(enl_context* context,
                                                     enl_character character,
                                                     int32_t space,
                                                     const float matrix[16]);

/** Sets the attention target, a world-space point (metres): the look-at overrides the
 * wander until it is cleared. Move it every frame to follow a moving object.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL, non-finite), ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_attention_target(enl_context* context,
                                                      enl_character character,
                                                      const float position[3]);

/** Clears the attention target: the gaze goes back to wandering. No-op without one. */
ENL_API enl_result enl_character_clear_attention_target(enl_context* context,
                                                        enl_character character);

/** Sets the character's facing in its model (root) space: `forward` is where the face
 * looks at rest, `up` the top of the head. Default +Z and +Y (glTF, VRM 1.0); VRM 0.x models
 * face -Z. Each is normalised; they must be perpendicular (within 0.1 degree).
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_facing(enl_context* context, enl_character character,
                                            const float forward[3], const float up[3]);

/** How the eye direction reaches the rig. */
typedef enum enl_eye_output {
  ENL_EYE_OUTPUT_AUTO = 0,   /**< Bones if the rig has both eye bones, else the morphs. */
  ENL_EYE_OUTPUT_BONES = 1,  /**< leftEye/rightEye bone rotations only. */
  ENL_EYE_OUTPUT_MORPHS = 2, /**< eyeLookIn/Out/Up/Down Left/Right weights only. */
  ENL_EYE_OUTPUT_BOTH = 3    /**< Both (for rigs whose eyeLook targets move only the lids). */
} enl_eye_output;

/** Chooses the eye outputs of a character. Default ENL_EYE_OUTPUT_AUTO. (Writing both on a
 * rig whose eyeLook targets also turn the eyeballs turns them twice.)
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (unknown value), ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_eye_output(enl_context* context, enl_character character,
                                                int32_t output);

/** Sets the wander drives: mean saccades per minute (default 60; 0 holds the eyes still)
 * and a multiplier of their amplitudes (default 1); the profile's saccade scales multiply
 * both (the anxious scan more, the tired less).
 * @param saccades_per_minute [Limit: 0..240]
 * @param amplitude_scale [Limit: 0..2]
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_set_gaze_wander(enl_context* context, enl_character character,
                                                 float saccades_per_minute,
                                                 float amplitude_scale);

/** Where a character looks, as of its last update. Angles in degrees: yaw > 0 towards the
 * character's left, pitch > 0 up, relative to its facing in the frame of the neck's parent. */
typedef struct enl_gaze_state {
  float direction[3];      /**< World-space unit vector the eyes look along (both eyes' mean). */
  float origin[3];         /**< World-space point between the eyes. */
  float yaw_deg;           /**< The gaze: neck + head + eyes. */
  float pitch_deg;
  float head_yaw_deg;      /**< The head chain (neck + head) alone. */
  float head_pitch_deg;
  float eye_yaw_deg[2];    /**< Each eye in the head, [ENL_EYE_LEFT], [ENL_EYE_RIGHT]. */
  float eye_pitch_deg[2];
  float tracking;          /**< Weight of the target in [0, 1]: 0 wandering, 1 tracking;
                                falls to 0 as a target goes behind the head. */
  float time_on_target;    /**< Seconds the gaze has been within 3 degrees of the target
                                without leaving it; 0 when off it or without a target. */
  int32_t has_target;      /**< An attention target is set. */
  int32_t target_within_limits; /**< It lies where eyes and head can reach (the head's limits
                                     plus the eyes' range); 0 without a target. */
  int32_t averting;        /**< In conversation (listening or speaking) with a target: the
                                character is looking away from it for a moment. */
  int32_t in_saccade;      /**< A wander saccade is in flight. */
  uint32_t saccade_count;  /**< Wander saccades started so far (wraps). */
} enl_gaze_state;

/** Where the character looks and whether it has its target, as of its last update.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL), ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_get_gaze(const enl_context* context, enl_character character,
                                          enl_gaze_state* out_state);

/** The eyelids' closure by cause, as of the last update; the eyeBlink weight of eye e is
 * gaze_lowering[e] + (1 - gaze_lowering[e]) * blink[e]. */
typedef struct enl_eyelid_state {
  float blink[2];          /**< Closure by blinks and winks in [0, 1], per enl_eye. */
  float gaze_lowering[2];  /**< Closure from looking down (the lids follow the eyes). */
} enl_eyelid_state;

/** @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL), ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_character_get_eyelids(const enl_context* context, enl_character character,
                                             enl_eyelid_state* out_state);

/** Limits and speeds of every character's gaze in a context. Start from
 * ENL_GAZE_DESC_DEFAULT (0 is a meaningful value for several fields). Sources of the
 * defaults: docs/gaze.md. */
typedef struct enl_gaze_desc {
  float head_yaw_limit_deg;         /**< +-, neck + head. 60. [Limit: 0..120] */
  float head_pitch_up_limit_deg;    /**< 35. [Limit: 0..60] */
  float head_pitch_down_limit_deg;  /**< 45. [Limit: 0..60] */
  float eye_yaw_limit_deg;          /**< +-, comfortable eye range. 35. [Limit: 1..55] */
  float eye_pitch_up_limit_deg;     /**< 20. [Limit: 1..55] */
  float eye_pitch_down_limit_deg;   /**< 25. [Limit: 1..55] */
  float eyes_only_deg;              /**< Shifts up to this use the eyes alone. 20.
                                         [Limit: 0..eye_yaw_limit_deg] */
  float eye_speed_deg_s;            /**< 500. [Limit: 50..2000] */
  float head_yaw_speed_deg_s;       /**< 200. [Limit: 10..2000] */
  float head_pitch_speed_deg_s;     /**< 150. [Limit: 10..2000] */
  float neck_share;                 /**< Neck's share of the head-chain turn. 0.4. [Limit: 0..1] */
  float vergence_speed_deg_s;       /**< 40. [Limit: 1..200] */
  float shift_blink_threshold_deg;  /**< Gaze shifts above this may blink. 30. [Limit: 1..180] */
  float shift_blink_probability;    /**< 0.85. [Limit: 0..1] */
  float tracking_noise_scale;       /**< Idle head noise multiplier while tracking. 0.3.
                                         [Limit: 0..1] */
  float lid_follow_down;            /**< eyeBlink weight looking fully down. 0.35. [Limit: 0..1] */
  float lid_follow_up;              /**< eyeWide weight looking fully up. 0.2. [Limit: 0..1] */
} enl_gaze_desc;

#define ENL_GAZE_DESC_DEFAULT \
  { 60.0f, 35.0f, 45.0f, 35.0f, 20.0f, 25.0f, 20.0f, 500.0f, 200.0f, 150.0f, 0.4f, 40.0f, 30.0f, 0.85f, 0.3f, 0.35f, 0.2f }

/** Sets the gaze limits and speeds of all the context's characters, from their next
 * update. All fields are checked first; on failure nothing changes.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL, a field out of its limits: the message
 *   names it). */
ENL_API enl_result enl_context_set_gaze_desc(enl_context* context, const enl_gaze_desc* desc);

/** The context's current gaze desc. */
ENL_API enl_result enl_context_get_gaze_desc(const enl_context* context, enl_gaze_desc* out_desc);

/* ---- Channel expressions ---------------------------------------------------------- */

/** A compiled set of channel expressions (docs/expressions.md), valid in its context. */
typedef struct enl_expressions {
  uint32_t id;
} enl_expressions;

/** One expression: `output = expression`, the result clamped to [min, max]. */
typedef struct enl_expression_desc {
  const char* output;      /**< A writable channel, e.g. "leftBiceps.scale". */
  const char* expression;  /**< e.g. "leftLowerArm.rotX / 240 + 1". */
  float min;               /**< Limits, used when has_limits is non-zero. */
  float max;
  int32_t has_limits;
} enl_expression_desc;

/** Where compiling failed. */
typedef struct enl_expression_error {
  int32_t index;     /**< Which expression (-1: the set, e.g. a cycle or JSON syntax). */
  int32_t position;  /**< 0-based character offset in it (JSON: byte offset), -1 if none. */
} enl_expression_error;

/** Compiles `count` expressions, checks names and orders them by dependency; a cycle,
 * an unknown name or a syntax error refuses the whole set (nothing is half-applied), and
 * enl_last_error() names the expression, the position and what was expected.
 * @param out_error NULL or where to write the failing index and position.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_DATA, ENL_ERROR_CAPACITY. */
ENL_API enl_result enl_expressions_create(enl_context* context,
                                          const enl_expression_desc* expressions,
                                          uint32_t count, enl_expressions* out_expressions,
                                          enl_expression_error* out_error);

/** The same from a JSON document: {"expressions": [{"output": "...", "expression": "...",
 * "min": 1, "max": 1.5}]}. Unknown keys are errors. */
ENL_API enl_result enl_expressions_create_from_json(enl_context* context, const char* json,
                                                    enl_expressions* out_expressions,
                                                    enl_expression_error* out_error);

/** The same from a JSON file. @return ... ENL_ERROR_IO when it cannot be read. */
ENL_API enl_result enl_expressions_create_from_file(enl_context* context, const char* path,
                                                    enl_expressions* out_expressions,
                                                    enl_expression_error* out_error);

/** Destroys a set; characters using it stop, and the channels it wrote go back to rest. */
ENL_API enl_result enl_expressions_destroy(enl_context* context, enl_expressions expressions);

/** Gives a character a set (the zero handle removes it). Expressions run every frame
 * after the controllers. Several characters may share one set. A set that moves or scales
 * a bone Enliven itself does not (anything but the shoulders and the breastbone) makes
 * room for every bone's translation and scale in this call, once per character:
 * ENL_ERROR_OUT_OF_MEMORY then, if the hooks refuse it, with nothing changed. */
ENL_API enl_result enl_character_set_expressions(enl_context* context, enl_character character,
                                                 enl_expressions expressions);

/* ---- Bulk I/O for engines --------------------------------------------------------- */

/* An engine with many characters can talk to Enliven in three calls a frame: one
 * enl_set_character_inputs() with what its AI decided for all of them, one update, and one
 * enl_read_poses() that copies every character's weights and bones straight into the
 * engine's own arrays, in the engine's own morph and bone order (a channel map, made once
 * per rig), skipping the characters whose pose has not changed since the engine last read
 * it. docs/c_api.md has such a frame. */

/** A channel map handle, valid within the context that made it. */
typedef struct enl_channel_map {
  uint32_t id;
} enl_channel_map;

/** An engine's index table for one rig: per engine slot, which of the rig's channels goes
 * there. */
typedef struct enl_channel_map_desc {
  enl_rig rig;            /**< Required. */
  const int32_t* morphs;  /**< Per engine morph slot: the rig's morph index
                               (enl_character_get_morph_name numbering), or -1: the slot is
                               left untouched. May be NULL when morph_count is 0. */
  uint32_t morph_count;   /**< [Limit: 0..65536] */
  const int32_t* bones;   /**< Per engine bone slot: the rig's bone index (enl_rig_get_bone
                               numbering), or -1: untouched. A rig bone that Enliven does not
                               drive reads as rest: the identity offset, and its rest
                               transform in LOCAL. May be NULL when bone_count is 0. */
  uint32_t bone_count;    /**< [Limit: 0..65536] */
} enl_channel_map_desc;

/** Makes a channel map: the table is checked and resolved once, so that a read is a copy
 * with no search. The desc's arrays are copied (the caller keeps them); the map's memory
 * comes from the context's allocator hooks. The map names its rig by handle: after
 * enl_rig_destroy() of that handle, enl_read_poses() refuses the map (even while characters
 * keep the rig alive); destroy the map then. At most 1024 maps per context are alive at once.
 * Not thread safe with other calls on the context.
 * @param out_map receives the map; the caller destroys it (or the context does).
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL, an index neither -1 nor below the rig's
 *   morph or bone count, a count over 65536: the message names the entry),
 *   ENL_ERROR_INVALID_HANDLE (rig), ENL_ERROR_CAPACITY (1024 maps), ENL_ERROR_OUT_OF_MEMORY. */
ENL_API enl_result enl_channel_map_create(enl_context* context,
                                          const enl_channel_map_desc* desc,
                                          enl_channel_map* out_map);

/** Destroys a map and frees its tables; its rig may already be destroyed.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE. */
ENL_API enl_result enl_channel_map_destroy(enl_context* context, enl_channel_map map);

/** One bulk read (enl_read_poses): row k of each array holds characters[k], and starts k *
 * its stride floats after the array's start; entries of a row past what the map fills
 * (padding) are never written. An array left NULL is not written. */
typedef struct enl_pose_read {
  const enl_character* characters; /**< `count` characters, every one on the map's rig (the
                                        rig whose handle made the map). Repeats are allowed. */
  uint32_t count;
  enl_channel_map map;
  int32_t space;                /**< ENL_BONE_SPACE_LOCAL or ENL_BONE_SPACE_OFFSET. */
  float* weights;               /**< One weight in [0, 1] per map morph slot, or NULL. */
  uint32_t weight_stride;       /**< [Limit: >= the map's morph_count] */
  float* rotations;             /**< 4 floats per map bone slot: a parent-space unit
                                     quaternion x, y, z, w; or NULL. */
  uint32_t rotation_stride;     /**< [Limit: >= 4 * the map's bone_count] */
  float* translations;          /**< 3 floats per bone slot: metres, parent space; or NULL. */
  uint32_t translation_stride;  /**< [Limit: >= 3 * bone_count] */
  float* scales;                /**< 3 floats per bone slot; or NULL. */
  uint32_t scale_stride;        /**< [Limit: >= 3 * bone_count] */
  /** NULL, or `count` serials, in and out: per character the pose serial the caller saw at
   * its last read of it (0: never read). A character whose serial is unchanged is skipped
   * and its rows are left as they are; the others are written and their serial stored.
   * A pose serial changes whenever the pose does: every update that writes it (all but
   * ENL_LOD_OFF_SCREEN) and the calls that change it between updates (enl_character_set_lod,
   * enl_character_set_expressions, enl_expressions_destroy). It is never 0. Keep one array
   * per set of rows you fill, and set an entry to 0 when another character takes its row. */
  uint32_t* serials;
  uint8_t* dirty;               /**< NULL, or `count` flags out: 1 written, 0 skipped. */
} enl_pose_read;

/** Copies many characters' poses at once through a channel map, into the caller's arrays
 * in the engine's slot order. The values are those of enl_character_get_morph_weights() and
 * enl_character_get_bone_poses() bit for bit; map slots of -1 are untouched. Everything is
 * checked before anything is written: on failure no row, serial or dirty flag changes. A
 * read-only query (thread safe like the others); never allocates.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL read or characters with count > 0, an
 *   unknown space, a character on another rig than the map's), ENL_ERROR_INVALID_HANDLE (the
 *   map, or its rig, destroyed; a character not alive: the message names its index),
 *   ENL_ERROR_BUFFER_TOO_SMALL (a stride below its row). */
ENL_API enl_result enl_read_poses(const enl_context* context, const enl_pose_read* read);

/* Bits of enl_character_input.flags: which of its fields a bulk set applies. */
#define ENL_INPUT_STATE_BIT(s) (1u << (s)) /**< state[s], s an enl_state. */
#define ENL_INPUT_STATES 0x1Fu             /**< All five states. */
#define ENL_INPUT_EMOTIONS (1u << 5)       /**< All eight emotion[] intensities. */
#define ENL_INPUT_TARGET (1u << 6)         /**< target[] as the attention target. */
#define ENL_INPUT_CLEAR_TARGET (1u << 7)   /**< Clears the attention target. Not with TARGET. */
#define ENL_INPUT_CONVERSATION (1u << 8)   /**< conversation_mode. */
#define ENL_INPUT_LOD (1u << 9)            /**< lod. */

/** What the AI decided for one character this frame. Fields whose flag is not set are
 * ignored (their values need not be valid). */
typedef struct enl_character_input {
  enl_character character;
  uint32_t flags;                   /**< ENL_INPUT_* bits; unknown bits are refused. */
  float state[5];                   /**< Targets by enl_state, as enl_character_set_state:
                                         fatigue, pain [Limit: 0..1]; pleasure, arousal,
                                         dominance [Limit: -1..1]. */
  float emotion[ENL_EMOTION_COUNT]; /**< Intensities by enl_emotion, as
                                         enl_character_set_emotion. [Limit: 0..1] */
  float target[3];                  /**< World-space attention target, metres, as
                                         enl_character_set_attention_target. [finite] */
  int32_t conversation_mode;        /**< An enl_conversation_mode. */
  int32_t lod;                      /**< An enl_lod, as enl_character_set_lod. */
} enl_character_input;

/** Sets what the AI decided for many characters in one call: each entry applies the fields
 * its flags name, as the single calls would (enl_character_set_state, _set_emotion for all
 * eight, _set_attention_target or _clear_attention_target, _set_conversation_mode,
 * _set_lod), with their limits. Every entry is checked before any is applied: on failure
 * nothing changes and enl_last_error() names the entry and field (e.g.
 * "inputs[3].state[1] (pain) 2 is not in [0, 1]"). Then the entries apply in order (a
 * character listed twice keeps what its last entry set). Never allocates.
 * @param inputs `count` entries; may be NULL when count is 0.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL, unknown flag bits, TARGET with
 *   CLEAR_TARGET, a value out of its limits), ENL_ERROR_INVALID_HANDLE (a character). */
ENL_API enl_result enl_set_character_inputs(enl_context* context,
                                            const enl_character_input* inputs, uint32_t count);

/* ---- Recording and baking --------------------------------------------------------- */

typedef struct enl_recorder enl_recorder;

/** Starts recording a character's poses for a bake. Recording allocates as it grows; it
 * is a tool for demos and tests, not for shipping frames.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE, ..._OUT_OF_MEMORY. */
ENL_API enl_result enl_recorder_create(enl_context* context, enl_character character,
                                       enl_recorder** out_recorder);

/** Appends the character's current pose, stamped with its time (enl_character_get_time).
 * A frame with the same time as the last one is skipped.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_INVALID_HANDLE (character gone). */
ENL_API enl_result enl_recorder_capture(enl_recorder* recorder);

/** Number of frames captured so far. */
ENL_API enl_result enl_recorder_get_frame_count(const enl_recorder* recorder,
                                                uint32_t* out_count);

/** Writes the recording as an animated binary glTF (.glb) at `path` (always a .glb,
 * whatever the extension). For the built-in rig: its mesh, skeleton and morph targets, and
 * one animation whose channels carry the morph weights and the driven bones' transforms.
 * For a rig from enl_rig_create_from_file: the file it was read from, with its meshes,
 * materials, textures, skins, extensions (VRM ...) and animations kept, and one animation
 * added (named "Enliven", or "Enliven 2" ... if taken) carrying the driven bones'
 * transforms and the weights of every mesh with morph targets. That file must still be
 * where it was and unchanged; a .gltf's external buffers and images are embedded. Reads
 * the source file and allocates on the global heap; call from one thread per recorder.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT, ENL_ERROR_UNSUPPORTED (a rig with neither a
 *   mesh nor a source file), ENL_ERROR_IO (the source cannot be read or no longer matches
 *   the rig, the output cannot be written), ENL_ERROR_OUT_OF_MEMORY. */
ENL_API enl_result enl_recorder_write_glb(const enl_recorder* recorder, const char* path);

/** Writes several recordings into one animated binary glTF scene at `path`: each
 * recorder's model, as enl_recorder_write_glb() writes it, hangs under a node of its own
 * named `names[i]` (NULL names, or a NULL entry: "character I") whose matrix is
 * `world_matrices[16 * i ...]` (column-major, world space, as
 * enl_character_set_world_transform() takes; NULL: every one at the origin), and the
 * recordings become one animation, "Enliven", so that every character plays at once (the
 * models' own animations are kept beside it). Document-level extensions (VRM, VRMC_vrm:
 * one avatar's humanoid and expressions) are left out of the scene. Allocates and reads
 * the source files as enl_recorder_write_glb() does.
 * @param recorders `count` (>= 1) recorders, none NULL.
 * @return ENL_OK, ENL_ERROR_INVALID_ARGUMENT (NULL, count 0, a non-finite matrix),
 *   ENL_ERROR_UNSUPPORTED, ENL_ERROR_IO, ENL_ERROR_OUT_OF_MEMORY, as enl_recorder_write_glb(). */
ENL_API enl_result enl_recorder_write_scene_glb(const enl_recorder* const* recorders,
                                                uint32_t count, const char* const* names,
                                                const float* world_matrices, const char* path);

/** Destroys a recorder. NULL is a no-op. Destroy recorders before their context. */
ENL_API void enl_recorder_destroy(enl_recorder* recorder);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* ENLIVEN_ENLIVEN_H */
