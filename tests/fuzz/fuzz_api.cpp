// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// C API call sequences: the input is decoded into calls (create/destroy characters, AI
// state, emotions, targets, facing, world transforms, gaze and affect descs, blinks and
// winks, grip, breathing, idle noise, profiles and overrides, expressions, input bones,
// updates, pose reads with buffers too small, and the bulk calls: channel maps with random
// indices, bulk reads with random strides into the tightest buffers, bulk sets of random
// floats and flags, recorders written as one scene), with floats that are often NaN, inf, huge or tiny, and handles that are
// stale or made up. Whatever the calls, nothing may crash, and every pose read back must keep
// the header's promises (weights in [0, 1], unit rotations, finite transforms; a bulk read
// equal to the per-character reads bit for bit, nothing written past a row or on failure; a
// bulk set applied whole or not at all): a violation aborts.
// One context with two built-in rigs for all inputs (the first takes ~0.3 s to build; a
// map of one refuses the other's characters); an input may add a rig of its own for a map
// and destroy the rig's handle at once (the map must then be refused). Each input destroys
// what it made and restores the context-wide descs, and every character is given an
// explicit seed, so that no input changes the next one's outcome.

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_common.h"

namespace {

using enliven::fuzz::Violation;

enl_context* g_context = nullptr;
enl_rig g_rig{};
enl_rig g_other_rig{};  // a second rig: characters on it are refused by g_rig's maps
enl_expressions g_expressions{};
// A rig read from a tiny glTF file (one triangle, one morph target, a head and two eyes):
// scenes of its characters are cheap to write, where the built-in character's whole mesh
// takes ~1 s to assemble under ASan.
enl_rig g_tiny_rig{};
constexpr const char* kTinyGltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"name": "Root", "children": [1, 2]}, {"name": "Head", "translation": [0, 1.6, 0], "children": [3, 4]},
            {"name": "Face", "mesh": 0}, {"name": "LeftEye", "translation": [0.03, 0, 0.1]},
            {"name": "RightEye", "translation": [-0.03, 0, 0.1]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "targets": [{"POSITION": 1}]}], "weights": [0],
              "extras": {"targetNames": ["eyeBlinkLeft"]}}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0.1, 0]}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
  "buffers": [{"byteLength": 72, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAM3MzD0AAAAA"}]})";
std::vector<enl_rig_bone> g_bones;  // g_rig's bones, for checking bulk reads

constexpr const char* kProfiles[] = {
    R"({"enliven_profile": 1})",
    R"({"enliven_profile": 1, "outputs": {"mouthSmileLeft": {"base": 0.1, "terms": [
        {"inputs": {"joy": 1}, "curve": [[0, 0], [1, 2]], "combine": "add"}]}}})",
    "{",
};
constexpr const char* kEmotionNames[] = {"joy", "SADNESS", "Anger", "fear", "surprise",
                                         "disgust", "contempt", "relief", "", "bogus"};
constexpr const char* kOverrideNames[] = {"eyelid_baseline", "mouthSmileLeft", "jawOpen",
                                          "blink_override", "", "nope"};

class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  uint8_t U8() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint32_t U32() {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | U8();
    return v;
  }
  /// Mostly values that matter at the edges of the limits, sometimes raw bits.
  float Float() {
    static constexpr float kInf = std::numeric_limits<float>::infinity();
    static const float kTable[] = {0.0f,   1.0f,  -1.0f,  0.5f,    2.0f,
                                   60.0f,  61.0f, 0.1f,   1e-30f,  1e30f,
                                   -1e30f, kInf,  -kInf,  std::numeric_limits<float>::quiet_NaN(),
                                   std::numeric_limits<float>::denorm_min(), 0.999999f,
                                   240.0f, 4.0f,  40.0f,  -0.0f,   3600.0f,
                                   0.01f,  1.0f / 60.0f,  180.0f,  1.0000001f};
    const uint8_t tag = U8();
    if (tag < 200) return kTable[tag % (sizeof(kTable) / sizeof(kTable[0]))];
    if (tag < 230) return static_cast<float>(U8()) / 255.0f;
    const uint32_t bits = U32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

/// A channel map made by the input, with the table it was given.
struct MadeMap {
  enl_channel_map map{};
  enl_rig rig{};
  bool rig_destroyed = false;  // its rig handle is gone: every read must refuse the map
  std::vector<int32_t> morphs, bones;
};

struct State {
  std::vector<enl_character> made;  // alive or destroyed: stale handles are wanted
  std::vector<enl_profile> profiles;
  std::vector<MadeMap> maps;     // alive or destroyed
  std::vector<enl_rig> made_on;  // the rig of each of `made`
  bool wrote_scene = false;      // one scene write per input (RecordScene)
  /// The rig a character was made on; the zero handle for a made-up one.
  enl_rig RigOf(enl_character c) const {
    for (size_t k = 0; k < made.size(); ++k)
      if (made[k].id == c.id) return made_on[k];
    return enl_rig{};
  }
  enl_character Pick(Reader& r) const {
    const uint8_t k = r.U8();
    if (made.empty() || k == 255) return enl_character{r.U32()};
    if (k == 254) return enl_character{0};
    return made[k % made.size()];
  }
};

void CheckUnit01(float v, const char* what) {
  if (!(v >= 0.0f && v <= 1.0f)) Violation(what, v);
}

void ReadState(enl_character c) {
  enl_gaze_state g{};
  if (enl_character_get_gaze(g_context, c, &g) == ENL_OK) {
    CheckUnit01(g.tracking, "gaze tracking outside [0, 1]");
    const double len = std::sqrt(double(g.direction[0]) * g.direction[0] +
                                 double(g.direction[1]) * g.direction[1] +
                                 double(g.direction[2]) * g.direction[2]);
    if (!(std::fabs(len - 1.0) < 1e-3)) Violation("gaze direction not unit", len);
  }
  enl_eyelid_state lids{};
  if (enl_character_get_eyelids(g_context, c, &lids) == ENL_OK)
    for (int e = 0; e < 2; ++e) {
      CheckUnit01(lids.blink[e], "eyelid blink outside [0, 1]");
      CheckUnit01(lids.gaze_lowering[e], "eyelid gaze lowering outside [0, 1]");
    }
  enl_breathing_state b{};
  if (enl_character_get_breathing(g_context, c, &b) == ENL_OK) {
    CheckUnit01(b.lung, "breathing lung outside [0, 1]");
    if (!(b.phase >= 0.0f && b.phase < 1.0f)) Violation("breathing phase outside [0, 1)", b.phase);
  }
  enl_affect cur{}, tgt{};
  if (enl_character_get_affect(g_context, c, &cur, &tgt) == ENL_OK)
    for (const enl_affect* a : {&cur, &tgt}) {
      CheckUnit01(a->fatigue, "fatigue outside [0, 1]");
      CheckUnit01(a->pain, "pain outside [0, 1]");
      for (float e : a->emotion) CheckUnit01(e, "emotion outside [0, 1]");
    }
}

void ReadPoseTiny(Reader& r, enl_character c) {
  // Buffers of 0..3 entries, or exactly the count; guard entries past the capacity must
  // stay untouched.
  const uint32_t cap = r.U8() % 5;
  uint32_t n = 0;
  const bool exact = cap == 4 && enl_character_get_morph_count(g_context, c, &n) == ENL_OK;
  std::vector<float> w((exact ? n : cap) + 1, -7.0f);
  const uint32_t use = exact ? n : cap;
  // An accepted read writes one weight per morph target (the tiny rig has one, fewer than
  // a buffer may hold); the rest of the buffer stays as it was.
  if (enl_character_get_morph_weights(g_context, c, use ? w.data() : nullptr, use) == ENL_OK) {
    if (enl_character_get_morph_count(g_context, c, &n) != ENL_OK || n > use)
      Violation("a morph read was accepted into a buffer smaller than the count", use);
    enliven::fuzz::CheckWeights(w.data(), n);
    for (uint32_t k = n; k < use; ++k)
      if (w[k] != -7.0f) Violation("morph read wrote past the morph count", w[k]);
  }
  if (w[use] != -7.0f) Violation("morph read wrote past its capacity", w[use]);

  uint32_t bn = 0;
  const bool bexact = cap == 4 && enl_character_get_bone_count(g_context, c, &bn) == ENL_OK;
  const uint32_t buse = bexact ? bn : cap;
  std::vector<enl_bone_pose> p(buse + 1);
  p[buse].bone_index = 0xdeadbeef;
  const int32_t space = static_cast<int32_t>(r.U8() % 4) - 1;
  if (enl_character_get_bone_poses(g_context, c, space, buse ? p.data() : nullptr, buse) == ENL_OK) {
    if (enl_character_get_bone_count(g_context, c, &bn) != ENL_OK || bn > buse)
      Violation("a bone read was accepted into a buffer smaller than the count", buse);
    enliven::fuzz::CheckBonePoses(p.data(), bn);
  }
  if (p[buse].bone_index != 0xdeadbeef) Violation("bone read wrote past its capacity", 0);
}

// ---- Bulk calls ----------------------------------------------------------------------

constexpr float kGuard = -7.0f;  // every float of the caller's arrays before a bulk read

bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A rig index: mostly -1 .. 62 (in range, or past the built-in rig's 52 morphs and its
// bones), sometimes any value.
int32_t FuzzIndex(Reader& r) {
  const uint8_t t = r.U8();
  if (t < 220) return static_cast<int32_t>(t % 64) - 1;
  return static_cast<int32_t>(r.U32());
}

void MakeOrDestroyMap(Reader& r, State& s) {
  const uint8_t how = r.U8();
  if ((how & 3) == 3 && !s.maps.empty()) {  // destroy one (again, if it is already)
    enl_channel_map_destroy(g_context, s.maps[r.U8() % s.maps.size()].map);
    return;
  }
  if (s.maps.size() >= 8) return;
  // Sometimes on a rig of its own, with a character on it, whose handle is then destroyed
  // (the character keeps the rig alive; the map must be refused from then on).
  enl_rig own{};
  if ((how & 0x1C) == 0x1C && s.made.size() < 16) {
    if (enl_rig_create_builtin(g_context, &own) != ENL_OK) std::abort();
    enl_character_desc cd{};
    cd.rig = own;
    cd.seed = 3;
    enl_character c{};
    if (enl_character_create(g_context, &cd, &c) == ENL_OK) {
      s.made.push_back(c);
      s.made_on.push_back(own);
    }
  }
  MadeMap m;
  m.morphs.resize(r.U8() % 70);
  m.bones.resize(r.U8() % 70);
  for (int32_t& i : m.morphs) i = FuzzIndex(r);
  for (int32_t& i : m.bones) i = FuzzIndex(r);
  enl_channel_map_desc d{};
  d.rig = own.id ? own : (how & 4) ? ((how & 8) ? g_other_rig : enl_rig{r.U32()}) : g_rig;
  d.morphs = m.morphs.empty() ? nullptr : m.morphs.data();
  d.morph_count = static_cast<uint32_t>(m.morphs.size());
  d.bones = m.bones.empty() ? nullptr : m.bones.data();
  d.bone_count = static_cast<uint32_t>(m.bones.size());
  if ((how & 16) && !own.id) {  // a count without its array (refused unless 0), maybe too many
    d.morphs = nullptr;
    d.morph_count = (r.U8() & 1) ? 0 : r.U32() % 70000;
    m.morphs.clear();
  }
  const bool null_desc = (how & 0xE0) == 0xE0;
  enl_channel_map out{0x5EEDu};
  const enl_result result = enl_channel_map_create(g_context, null_desc ? nullptr : &d, &out);
  if (own.id && enl_rig_destroy(g_context, own) != ENL_OK) std::abort();
  if (result != ENL_OK) {
    if (out.id != 0x5EEDu) Violation("a refused map create wrote its handle", out.id);
    return;
  }
  m.rig_destroyed = own.id != 0;
  if (null_desc) Violation("a map create without a desc succeeded", 0);
  if (d.rig.id != g_rig.id && d.rig.id != g_other_rig.id && !own.id)
    Violation("a map create on a rig that is not alive succeeded", d.rig.id);
  if (d.morph_count > 0 && !d.morphs) Violation("a map create took a count without its array", 0);
  // Both rigs are the built-in one: the same morphs and bones.
  for (int32_t i : m.morphs)
    if (i < -1 || i >= 52) Violation("a map create accepted a morph index", i);
  for (int32_t i : m.bones)
    if (i < -1 || i >= static_cast<int32_t>(g_bones.size()))
      Violation("a map create accepted a bone index", i);
  m.map = out;
  m.rig = d.rig;
  s.maps.push_back(std::move(m));
}

// A stride for a row of `row` floats: exact, padded, one short, or small and random.
uint32_t FuzzStride(Reader& r, uint32_t row) {
  switch (r.U8() % 4) {
    case 0: return row;
    case 1: return row + 1 + r.U8() % 4;
    case 2: return row > 0 ? row - 1 : 0;
    default: return r.U8() % 8;
  }
}

// What the per-character reads say float j of a bulk row of array `a` (0 weights, 1
// rotations, 2 translations, 3 scales) must hold for character c through map `m`.
float Expected(const MadeMap& m, int a, uint32_t j, int32_t space, const std::vector<float>& w,
               const std::vector<enl_bone_pose>& poses) {
  if (a == 0) {
    const int32_t morph = m.morphs[j];
    return morph < 0 ? kGuard : w[static_cast<size_t>(morph)];
  }
  const uint32_t per = a == 1 ? 4 : 3;
  const int32_t b = m.bones[j / per];
  if (b < 0) return kGuard;
  const enl_rig_bone& bone = g_bones[static_cast<size_t>(b)];
  if (bone.driven_index >= 0) {
    const enl_bone_pose& p = poses[static_cast<size_t>(bone.driven_index)];
    return (a == 1 ? p.rotation : a == 2 ? p.translation : p.scale)[j % per];
  }
  if (space == ENL_BONE_SPACE_LOCAL)  // rest
    return (a == 1 ? bone.rotation : a == 2 ? bone.translation : bone.scale)[j % per];
  static const float kIdentity[3][4] = {{0, 0, 0, 1}, {0, 0, 0, 0}, {1, 1, 1, 0}};
  return kIdentity[a - 1][j % per];
}

void BulkRead(Reader& r, State& s) {
  // The map: one made by this input (maybe destroyed since, maybe of the other rig), or a
  // made-up handle (which, if it names a map made here, is that map).
  enl_channel_map map{r.U32()};
  if (!s.maps.empty() && (r.U8() & 7)) map = s.maps[r.U8() % s.maps.size()].map;
  const MadeMap* made = nullptr;
  for (const MadeMap& m : s.maps)
    if (m.map.id == map.id) made = &m;
  const uint32_t morph_slots = made ? static_cast<uint32_t>(made->morphs.size()) : r.U8() % 4;
  const uint32_t bone_slots = made ? static_cast<uint32_t>(made->bones.size()) : r.U8() % 4;
  std::vector<enl_character> list(r.U8() % 5);
  for (auto& c : list) c = s.Pick(r);
  const auto count = static_cast<uint32_t>(list.size());
  const int32_t space = static_cast<int32_t>(r.U8() % 4) - 1;
  const uint8_t given = r.U8();  // bits 0-3: the arrays; 4 serials; 5 dirty flags
  const uint8_t misc = r.U8();   // 1: NULL characters; 2: read twice; 4: NULL read the 2nd time

  // Each array as tight as a legal call allows, (count - 1) strides and one row, then one
  // guard float; with a stride below its row (to be refused), count rows.
  const uint32_t row[4] = {morph_slots, 4 * bone_slots, 3 * bone_slots, 3 * bone_slots};
  uint32_t stride[4];
  std::vector<float> buffer[4];
  for (int a = 0; a < 4; ++a) {
    stride[a] = FuzzStride(r, row[a]);
    if (!(given & (1 << a))) continue;
    const size_t n = count == 0            ? 0
                     : stride[a] >= row[a] ? size_t{count - 1} * stride[a] + row[a]
                                           : size_t{count} * row[a];
    buffer[a].assign(n + 1, kGuard);
  }
  std::vector<uint32_t> serials(count);
  for (uint32_t& v : serials) v = (r.U8() & 1) ? 0 : r.U32();
  std::vector<uint8_t> dirty(count, 7);
  enl_pose_read read{};
  read.characters = (misc & 1) ? nullptr : list.data();
  read.count = count;
  read.map = map;
  read.space = space;
  float** out[4] = {&read.weights, &read.rotations, &read.translations, &read.scales};
  uint32_t* out_stride[4] = {&read.weight_stride, &read.rotation_stride, &read.translation_stride,
                             &read.scale_stride};
  for (int a = 0; a < 4; ++a) {
    *out[a] = buffer[a].empty() ? nullptr : buffer[a].data();
    *out_stride[a] = stride[a];
  }
  read.serials = (given & 16) ? serials.data() : nullptr;
  read.dirty = (given & 32) ? dirty.data() : nullptr;

  for (int pass = 0; pass < ((misc & 2) ? 2 : 1); ++pass) {
    for (auto& b : buffer) std::fill(b.begin(), b.end(), kGuard);
    std::fill(dirty.begin(), dirty.end(), uint8_t{7});
    const std::vector<uint32_t> serials_in = serials;
    const bool null_read = pass == 1 && (misc & 4);
    if (enl_read_poses(g_context, null_read ? nullptr : &read) != ENL_OK) {
      for (const auto& b : buffer)
        for (float v : b)
          if (!SameBits(v, kGuard)) Violation("a refused bulk read wrote a row", v);
      if (serials != serials_in) Violation("a refused bulk read wrote a serial", 0);
      for (uint8_t d : dirty)
        if (d != 7) Violation("a refused bulk read wrote a dirty flag", d);
      return;
    }
    if (null_read) Violation("a bulk read without its desc succeeded", 0);
    if (!made) Violation("a bulk read with a made-up map succeeded", map.id);
    if (made->rig_destroyed) Violation("a bulk read took a map whose rig was destroyed", map.id);
    if (space != ENL_BONE_SPACE_LOCAL && space != ENL_BONE_SPACE_OFFSET)
      Violation("a bulk read accepted space", space);
    if (count > 0 && !read.characters) Violation("a bulk read took NULL characters", count);
    for (int a = 0; a < 4; ++a) {
      if (buffer[a].empty()) continue;
      if (stride[a] < row[a]) Violation("a bulk read accepted a stride below its row", a);
      if (!SameBits(buffer[a].back(), kGuard)) Violation("a bulk read wrote past its array", a);
    }
    for (uint32_t k = 0; k < count; ++k) {
      // Serials: stored for a written character, so both cases leave its current serial.
      const bool written = !read.serials || serials_in[k] != serials[k];
      if (read.dirty && dirty[k] != (written ? 1 : 0)) Violation("dirty flag", dirty[k]);
      if (read.serials && serials[k] == 0) Violation("a pose serial of 0", k);
      if (pass == 1 && read.serials && written)
        Violation("a second bulk read with nothing changed between wrote a character", k);
      if (s.RigOf(list[k]).id != made->rig.id)
        Violation("a bulk read took a character on another rig than the map's", k);
      // Row k of each array against the per-character reads of the same character.
      std::vector<float> w(52);
      uint32_t n = 0, bn = 0;
      if (enl_character_get_morph_count(g_context, list[k], &n) != ENL_OK || n != 52 ||
          enl_character_get_morph_weights(g_context, list[k], w.data(), n) != ENL_OK ||
          enl_character_get_bone_count(g_context, list[k], &bn) != ENL_OK)
        Violation("a bulk read took a character the single reads refuse", list[k].id);
      std::vector<enl_bone_pose> poses(bn);
      if (enl_character_get_bone_poses(g_context, list[k], space, poses.data(), bn) != ENL_OK)
        Violation("bone poses refused", list[k].id);
      for (int a = 0; a < 4; ++a) {
        if (buffer[a].empty()) continue;
        const float* at = buffer[a].data() + size_t{k} * stride[a];
        const uint32_t end = k + 1 < count ? stride[a] : row[a];  // padding included
        for (uint32_t j = 0; j < end; ++j) {
          const float want =
              written && j < row[a] ? Expected(*made, a, j, space, w, poses) : kGuard;
          if (!SameBits(at[j], want)) Violation("a bulk read differs from the single reads", at[j]);
        }
      }
    }
  }
}

// The values a bulk set sets, by state then emotion, and whether a target is set.
struct Targets {
  float v[5 + ENL_EMOTION_COUNT] = {};
  int32_t has_target = 0;
  bool alive = false;
};

Targets ReadTargets(enl_character c) {
  Targets t;
  enl_affect a{};
  enl_gaze_state g{};
  t.alive = enl_character_get_affect(g_context, c, nullptr, &a) == ENL_OK &&
            enl_character_get_gaze(g_context, c, &g) == ENL_OK;
  const float state[5] = {a.fatigue, a.pain, a.pleasure, a.arousal, a.dominance};
  std::memcpy(t.v, state, sizeof state);
  std::memcpy(t.v + 5, a.emotion, sizeof a.emotion);
  t.has_target = g.has_target;
  return t;
}

void BulkSet(Reader& r, State& s) {
  std::vector<enl_character_input> inputs(r.U8() % 5);
  for (auto& in : inputs) {
    in.character = s.Pick(r);
    const uint8_t tag = r.U8();
    in.flags = tag < 230 ? (uint32_t{r.U8()} | (uint32_t{r.U8()} & 3u) << 8) : r.U32();
    if (tag < 128) {
      // Values in their limits, so that whole calls pass (and a wrong acceptance of what
      // only the flags make invalid, such as TARGET with CLEAR_TARGET, shows).
      auto unit = [&r] { return static_cast<float>(r.U8()) / 255.0f; };
      for (int st = 0; st < 5; ++st) in.state[st] = st < 2 ? unit() : 2.0f * unit() - 1.0f;
      for (float& v : in.emotion) v = unit();
      for (float& v : in.target) v = 4.0f * unit() - 2.0f;
      in.conversation_mode = static_cast<int32_t>(r.U8() % 3);
      in.lod = static_cast<int32_t>(r.U8() % 4);
    } else {
      for (float& v : in.state) v = r.Float();
      for (float& v : in.emotion) v = r.Float();
      for (float& v : in.target) v = r.Float();
      in.conversation_mode = static_cast<int32_t>(r.U8() % 5) - 1;
      in.lod = static_cast<int32_t>(r.U8() % 6) - 1;
    }
  }
  const auto count = static_cast<uint32_t>(inputs.size());
  // Before, and what applying every entry in order gives each listed character.
  std::vector<Targets> before(count);
  for (uint32_t k = 0; k < count; ++k) before[k] = ReadTargets(inputs[k].character);
  std::vector<Targets> expected = before;
  for (const enl_character_input& in : inputs)
    for (uint32_t e = 0; e < count; ++e) {
      if (inputs[e].character.id != in.character.id) continue;
      for (int st = 0; st < 5; ++st)
        if (in.flags & ENL_INPUT_STATE_BIT(st)) expected[e].v[st] = in.state[st];
      if (in.flags & ENL_INPUT_EMOTIONS)
        std::memcpy(expected[e].v + 5, in.emotion, sizeof in.emotion);
      if (in.flags & ENL_INPUT_TARGET) expected[e].has_target = 1;
      if (in.flags & ENL_INPUT_CLEAR_TARGET) expected[e].has_target = 0;
    }
  const bool null_inputs = inputs.empty() || (r.U8() == 0);
  const enl_result result =
      enl_set_character_inputs(g_context, null_inputs ? nullptr : inputs.data(), count);
  if (result == ENL_OK && null_inputs && count > 0) Violation("a bulk set took NULL inputs", count);
  // An accepted call had only valid entries (the states and emotions are checked below,
  // from the targets they set).
  constexpr uint32_t kKnown = ENL_INPUT_STATES | ENL_INPUT_EMOTIONS | ENL_INPUT_TARGET |
                              ENL_INPUT_CLEAR_TARGET | ENL_INPUT_CONVERSATION | ENL_INPUT_LOD;
  for (const enl_character_input& in : inputs) {
    if (result != ENL_OK) break;
    if (in.flags & ~kKnown) Violation("a bulk set accepted unknown flags", in.flags);
    if ((in.flags & ENL_INPUT_TARGET) && (in.flags & ENL_INPUT_CLEAR_TARGET))
      Violation("a bulk set accepted TARGET with CLEAR_TARGET", in.flags);
    if ((in.flags & ENL_INPUT_TARGET) &&
        !(std::isfinite(in.target[0]) && std::isfinite(in.target[1]) &&
          std::isfinite(in.target[2])))
      Violation("a bulk set accepted a non-finite target", 0);
    if ((in.flags & ENL_INPUT_CONVERSATION) &&
        (in.conversation_mode < 0 || in.conversation_mode > 2))
      Violation("a bulk set accepted a conversation mode", in.conversation_mode);
    if ((in.flags & ENL_INPUT_LOD) && (in.lod < 0 || in.lod > 3))
      Violation("a bulk set accepted a level of detail", in.lod);
  }
  for (uint32_t k = 0; k < count; ++k) {
    if (!before[k].alive) {
      if (result == ENL_OK) Violation("a bulk set took a character that is not alive", k);
      continue;
    }
    const Targets& want = result == ENL_OK ? expected[k] : before[k];
    const Targets now = ReadTargets(inputs[k].character);
    for (int f = 0; f < 5 + ENL_EMOTION_COUNT; ++f) {
      if (!SameBits(now.v[f], want.v[f]))
        Violation(result == ENL_OK ? "a bulk set did not apply its entries in order"
                                   : "a refused bulk set applied an entry",
                  now.v[f]);
      const float lo = f >= 2 && f < 5 ? -1.0f : 0.0f;
      if (!(now.v[f] >= lo && now.v[f] <= 1.0f)) Violation("a target outside its limits", now.v[f]);
    }
    if (now.has_target != want.has_target)
      Violation(result == ENL_OK ? "a bulk set's attention target"
                                 : "a refused bulk set moved an attention target",
                k);
  }
}

// Records up to three characters (live, stale or made up) for a few frames and writes them
// as one scene with made-up names, matrices (often not finite) and paths (a writable file,
// a folder, a missing folder, empty, NULL). An accepted scene is a whole GLB of the length
// its header says; a refused one is one of the documented codes. A write assembles the
// built-in character's whole mesh and 52 targets (~0.1 s under ASan): one per input, so
// that the other calls keep their rate.
void RecordScene(Reader& r, State& s) {
  if (s.wrote_scene) return;
  s.wrote_scene = true;
  // Mostly characters of their own on the tiny rig (destroyed below); one in eight scenes
  // records the input's characters instead, the built-in ones among them.
  const bool own = (r.U8() & 7) != 0;
  enl_character mine[3] = {};
  enl_recorder* recorders[3] = {};
  const uint32_t wanted = r.U8() % 4;
  uint32_t made = 0;
  for (uint32_t k = 0; k < wanted; ++k) {
    enl_character c = s.Pick(r);
    if (own) {
      enl_character_desc d{};
      d.rig = g_tiny_rig;
      d.seed = 2 * k + 1;
      if (enl_character_create(g_context, &d, &mine[k]) != ENL_OK) Violation("a tiny-rig character was refused", k);
      c = mine[k];
    }
    if (enl_recorder_create(g_context, c, &recorders[made]) == ENL_OK) ++made;
  }
  for (uint32_t f = r.U8() % 4; f > 0; --f) {
    for (uint32_t k = 0; k < made; ++k) enl_recorder_capture(recorders[k]);
    enl_context_update(g_context, r.Float());
  }
  std::string names[3];
  const char* name_ptrs[3] = {};
  for (int k = 0; k < 3; ++k) {
    for (uint32_t n = r.U8() % 24; n > 0; --n) names[k] += static_cast<char>(r.U8() | 1);
    name_ptrs[k] = (r.U8() & 3) ? names[k].c_str() : nullptr;
  }
  float matrices[48];
  for (int k = 0; k < 48; ++k) matrices[k] = (r.U8() & 1) ? r.Float() : (k % 16) % 5 == 0 ? 1.0f : 0.0f;
  static const std::string file =
      (std::filesystem::temp_directory_path() / ("enliven_fuzz_api_" + std::to_string(getpid()) + ".glb")).string();
  const char* paths[] = {file.c_str(), "/tmp", "/nonexistent/dir/scene.glb", "", nullptr};
  const char* path = paths[r.U8() % 5];
  const uint32_t count = r.U8() % 4;  // past `made`: NULL recorders
  const bool null_names = r.U8() & 1, null_matrices = r.U8() & 1, null_list = (r.U8() & 7) == 0;
  std::remove(file.c_str());
  const enl_result result = enl_recorder_write_scene_glb(
      null_list ? nullptr : recorders, count, null_names ? nullptr : name_ptrs,
      null_matrices ? nullptr : matrices, path);
  if (result == ENL_OK) {
    bool finite = true;  // the matrices of the recorders given
    for (uint32_t k = 0; k < 16 * count && k < 48; ++k) finite = finite && std::isfinite(matrices[k]);
    if (count == 0 || count > made || path != file.c_str())
      Violation("a scene was written from a refused list or path", count);
    if (!null_matrices && !finite) Violation("a scene was written with a non-finite matrix", count);
    FILE* in = std::fopen(file.c_str(), "rb");
    uint8_t header[12] = {};
    const size_t got = in ? std::fread(header, 1, 12, in) : 0;
    long size = 0;
    if (in && std::fseek(in, 0, SEEK_END) == 0) size = std::ftell(in);
    if (in) std::fclose(in);
    const uint32_t length = header[8] | header[9] << 8 | header[10] << 16 | uint32_t{header[11]} << 24;
    if (got != 12 || std::memcmp(header, "glTF", 4) != 0 || header[4] != 2 || length != size)
      Violation("a written scene is not a whole GLB", static_cast<double>(size));
  } else if (result != ENL_ERROR_INVALID_ARGUMENT && result != ENL_ERROR_IO &&
             result != ENL_ERROR_UNSUPPORTED && result != ENL_ERROR_OUT_OF_MEMORY) {
    Violation("enl_recorder_write_scene_glb returned an undocumented code", result);
  }
  std::remove(file.c_str());
  for (enl_recorder* rec : recorders) enl_recorder_destroy(rec);
  for (enl_character c : mine)
    if (c.id) enl_character_destroy(g_context, c);
}

void Step(Reader& r, State& s) {
  enl_context* ctx = g_context;
  switch (r.U8() % 41) {
    case 0: {
      if (s.made.size() >= 16) break;
      enl_character_desc d{};
      const uint8_t which = r.U8() % 8;  // mostly g_rig, a quarter the other rig, or made up
      d.rig = which == 0 ? enl_rig{r.U32()} : which < 3 ? g_other_rig : g_rig;
      d.seed = (static_cast<uint64_t>(r.U32()) << 1) | 1;
      d.blink_rate_per_min = (r.U8() & 1) ? r.Float() : 0.0f;
      enl_character c{};
      if (enl_character_create(ctx, &d, &c) == ENL_OK) {
        s.made.push_back(c);
        s.made_on.push_back(d.rig);
      }
      break;
    }
    case 1: enl_character_destroy(ctx, s.Pick(r)); break;
    case 2: {
      const enl_character c = s.Pick(r);
      enl_character_set_state(ctx, c, static_cast<int32_t>(r.U8() % 7) - 1, r.Float());
      break;
    }
    case 3: {
      const enl_character c = s.Pick(r);
      enl_character_set_emotion(ctx, c, static_cast<int32_t>(r.U8() % 10) - 1, r.Float());
      break;
    }
    case 4: {
      const enl_character c = s.Pick(r);
      const char* name = kEmotionNames[r.U8() % (sizeof(kEmotionNames) / sizeof(*kEmotionNames))];
      enl_character_set_emotion_by_name(ctx, c, (r.U8() & 15) ? name : nullptr, r.Float());
      break;
    }
    case 5: {
      const enl_character c = s.Pick(r);
      const float p[3] = {r.Float(), r.Float(), r.Float()};
      enl_character_set_attention_target(ctx, c, p);
      break;
    }
    case 6: enl_character_clear_attention_target(ctx, s.Pick(r)); break;
    case 7: {
      const enl_character c = s.Pick(r);
      float f[3] = {0, 0, 1}, u[3] = {0, 1, 0};
      const uint8_t how = r.U8();
      if (how & 1) f[0] = r.Float(), f[1] = r.Float(), f[2] = r.Float();
      else if (how & 2) f[2] = -1.0f;
      if (how & 4) u[0] = r.Float(), u[1] = r.Float(), u[2] = r.Float();
      enl_character_set_facing(ctx, c, f, u);
      break;
    }
    case 8: {
      const enl_character c = s.Pick(r);
      float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
      const uint8_t how = r.U8();
      if (how & 1) {
        const float k = r.Float();
        m[0] = m[5] = m[10] = k;
      }
      if (how & 2) m[12] = r.Float(), m[13] = r.Float(), m[14] = r.Float();
      if (how & 4) m[r.U8() % 16] = r.Float();
      enl_character_set_world_transform(ctx, c, static_cast<int32_t>(r.U8() % 3), m);
      break;
    }
    case 9: {
      enl_gaze_desc d = ENL_GAZE_DESC_DEFAULT;
      float* f = reinterpret_cast<float*>(&d);
      f[r.U8() % (sizeof d / sizeof(float))] = r.Float();
      enl_context_set_gaze_desc(ctx, (r.U8() & 31) ? &d : nullptr);
      break;
    }
    case 10: {
      enl_affect_desc d = ENL_AFFECT_DESC_DEFAULT;
      float* f = reinterpret_cast<float*>(&d);
      f[r.U8() % (sizeof d / sizeof(float))] = r.Float();
      enl_context_set_affect_desc(ctx, &d);
      break;
    }
    case 11: enl_character_request_blink(ctx, s.Pick(r)); break;
    case 12: {
      const enl_character c = s.Pick(r);
      enl_character_request_wink(ctx, c, static_cast<int32_t>(r.U8() % 4) - 1, r.Float());
      break;
    }
    case 13: {
      const enl_character c = s.Pick(r);
      enl_character_set_blink_rate(ctx, c, r.Float());
      break;
    }
    case 14: {
      const enl_character c = s.Pick(r);
      enl_character_set_grip(ctx, c, static_cast<int32_t>(r.U8() % 4) - 1, r.Float());
      break;
    }
    case 15: {
      const enl_character c = s.Pick(r);
      const int32_t hand = static_cast<int32_t>(r.U8() % 4) - 1;
      const int32_t holding = static_cast<int32_t>(r.U8() % 3);
      enl_character_set_grip_hold(ctx, c, hand, holding, r.Float());
      break;
    }
    case 16: {
      const enl_character c = s.Pick(r);
      const float rate = r.Float();
      enl_character_set_breathing(ctx, c, rate, r.Float());
      break;
    }
    case 17: {
      const enl_character c = s.Pick(r);
      const float a = r.Float();
      enl_character_set_idle_noise(ctx, c, a, r.Float());
      break;
    }
    case 18: {
      const enl_character c = s.Pick(r);
      const char* name =
          kOverrideNames[r.U8() % (sizeof(kOverrideNames) / sizeof(*kOverrideNames))];
      enl_character_set_profile_override(ctx, c, (r.U8() & 15) ? name : nullptr, r.Float());
      break;
    }
    case 19: enl_character_clear_profile_overrides(ctx, s.Pick(r)); break;
    case 20: {
      const enl_character c = s.Pick(r);
      enl_character_set_conversation_mode(ctx, c, static_cast<int32_t>(r.U8() % 5) - 1);
      break;
    }
    case 21: {
      const enl_character c = s.Pick(r);
      enl_character_set_eye_output(ctx, c, static_cast<int32_t>(r.U8() % 6) - 1);
      break;
    }
    case 22: {
      const enl_character c = s.Pick(r);
      const float rate = r.Float();
      enl_character_set_gaze_wander(ctx, c, rate, r.Float());
      break;
    }
    case 23: {
      const enl_character c = s.Pick(r);
      enl_character_update(ctx, c, r.Float());
      break;
    }
    case 24: enl_context_update(ctx, r.Float()); break;
    case 25: {
      const uint32_t first = r.U8() % 20, count = r.U8() % 20;
      enl_context_update_range(ctx, first, count, r.Float());
      break;
    }
    case 26: {
      std::vector<enl_character> list(r.U8() % 5);
      for (auto& c : list) c = s.Pick(r);
      enl_update_characters(ctx, list.empty() ? nullptr : list.data(),
                            static_cast<uint32_t>(list.size()), r.Float());
      break;
    }
    case 27:
    case 28: ReadPoseTiny(r, s.Pick(r)); break;
    case 29: {
      const enl_character c = s.Pick(r);
      ReadState(c);
      double t = 0;
      if (enl_character_get_time(ctx, c, &t) == ENL_OK && !(std::isfinite(t) && t >= 0))
        Violation("character time", t);
      break;
    }
    case 30: {
      const enl_character c = s.Pick(r);
      const char* name = nullptr;
      const uint32_t index = (r.U8() & 1) ? r.U8() : r.U32();
      if (enl_character_get_morph_name(ctx, c, index, &name) == ENL_OK && !name) std::abort();
      if (enl_character_get_bone_name(ctx, c, index, &name) == ENL_OK && !name) std::abort();
      enl_rig_bone bone{};
      if (enl_rig_get_bone(ctx, g_rig, index, &bone) == ENL_OK &&
          (!bone.name || !bone.role || bone.parent >= static_cast<int32_t>(index)))
        Violation("rig bone", index);
      break;
    }
    case 31: {
      const enl_character c = s.Pick(r);
      enl_bone_pose poses[3]{};
      const uint32_t count = r.U8() % 4;
      for (uint32_t i = 0; i < count; ++i) {
        poses[i].bone_index = r.U8();
        poses[i].rotation[3] = 1.0f;
        poses[i].scale[0] = poses[i].scale[1] = poses[i].scale[2] = 1.0f;
        const uint8_t how = r.U8();
        if (how & 1) poses[i].rotation[how % 4] = r.Float();
        if (how & 2) poses[i].translation[how % 3] = r.Float();
        if (how & 4) poses[i].scale[how % 3] = r.Float();
      }
      enl_character_set_input_bones(ctx, c, static_cast<int32_t>(r.U8() % 3) - 1,
                                    count ? poses : nullptr, count);
      break;
    }
    case 32: enl_character_clear_input_bones(ctx, s.Pick(r)); break;
    case 33: {
      if (s.profiles.size() >= 4) break;
      enl_profile p{};
      const char* json = kProfiles[r.U8() % (sizeof(kProfiles) / sizeof(*kProfiles))];
      if (enl_profile_create_from_json(ctx, json, nullptr, &p, nullptr) == ENL_OK)
        s.profiles.push_back(p);
      break;
    }
    case 34: {
      const enl_character c = s.Pick(r);
      const uint8_t k = r.U8();
      enl_profile p{k};
      if (!s.profiles.empty() && k < 200) p = s.profiles[k % s.profiles.size()];
      enl_character_set_profile(ctx, c, p);
      if (k == 7 && !s.profiles.empty()) {  // destroy a profile in use
        enl_profile_destroy(ctx, s.profiles.back());
        s.profiles.pop_back();
      }
      break;
    }
    case 35: {
      const enl_character c = s.Pick(r);
      const uint8_t k = r.U8();
      enl_character_set_expressions(ctx, c, k & 1 ? g_expressions : enl_expressions{k});
      break;
    }
    case 36: MakeOrDestroyMap(r, s); break;
    case 37: BulkRead(r, s); break;
    case 38: BulkSet(r, s); break;
    case 39: {
      const enl_character c = s.Pick(r);
      enl_character_set_lod(ctx, c, static_cast<int32_t>(r.U8() % 6) - 1);
      break;
    }
    case 40: RecordScene(r, s); break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const enl_expression_desc exprs[] = {
      {"leftBiceps.scale", "leftLowerArm.rotX / 240 + 1", 1.0f, 1.5f, 1},
      {"jawOpen", "breath.lung * 0.2 + grip.left", 0.0f, 0.0f, 0},
      {"head.rotY", "time * 1000", 0.0f, 0.0f, 0},
  };
  uint32_t morphs = 0, bones = 0;
  if (enl_context_create(nullptr, &g_context) != ENL_OK ||
      enl_rig_create_builtin(g_context, &g_rig) != ENL_OK ||
      enl_rig_create_builtin(g_context, &g_other_rig) != ENL_OK ||
      enl_expressions_create(g_context, exprs, 3, &g_expressions, nullptr) != ENL_OK ||
      enl_rig_get_counts(g_context, g_rig, &morphs, &bones) != ENL_OK || morphs != 52) {
    std::fprintf(stderr, "fuzz_api: setup failed: %s\n", enl_last_error());
    std::abort();
  }
  static const std::string tiny =
      (std::filesystem::temp_directory_path() / ("enliven_fuzz_api_tiny_" + std::to_string(getpid()) + ".gltf")).string();
  FILE* out = std::fopen(tiny.c_str(), "wb");
  const bool wrote = out && std::fputs(kTinyGltf, out) >= 0;
  if (out) std::fclose(out);
  if (!wrote || enl_rig_create_from_file(g_context, tiny.c_str(), &g_tiny_rig) != ENL_OK) {
    std::fprintf(stderr, "fuzz_api: the tiny rig: %s\n", enl_last_error());
    std::abort();
  }
  // The recorder reads the source again when it writes: the file stays until the exit.
  std::atexit([] { std::remove(tiny.c_str()); });
  g_bones.resize(bones);
  for (uint32_t b = 0; b < bones; ++b)
    if (enl_rig_get_bone(g_context, g_rig, b, &g_bones[b]) != ENL_OK) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader r(data, size);
  State s;
  for (int steps = 0; !r.empty() && steps < 256; ++steps) Step(r, s);
  // Whatever the calls left, the pose of every live character must still hold.
  enl_context_update(g_context, 1.0f / 60.0f);
  for (enl_character c : s.made) {
    enliven::fuzz::ReadAndCheckPose(g_context, c);
    ReadState(c);
  }
  for (enl_character c : s.made) enl_character_destroy(g_context, c);
  for (enl_profile p : s.profiles) enl_profile_destroy(g_context, p);
  for (const MadeMap& m : s.maps) enl_channel_map_destroy(g_context, m.map);
  const enl_gaze_desc gaze = ENL_GAZE_DESC_DEFAULT;
  const enl_affect_desc affect = ENL_AFFECT_DESC_DEFAULT;
  if (enl_context_set_gaze_desc(g_context, &gaze) != ENL_OK ||
      enl_context_set_affect_desc(g_context, &affect) != ENL_OK)
    std::abort();
  uint32_t n = 1;
  if (enl_context_get_character_count(g_context, &n) != ENL_OK || n != 0) std::abort();
  return 0;
}
