// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Bulk I/O for engines through the C API (enl_channel_map_*, enl_read_poses,
// enl_set_character_inputs): a bulk read writes, in the engine's own slot order, the bits the
// per-character reads give and nothing else; serials skip exactly the poses that did not
// change; a bulk set does what the single calls do, and a bad entry anywhere changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/assets.h"
#include "support/character_fixture.h"

namespace enliven::test {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
// What the caller's arrays hold before a read: a value no pose has.
constexpr float kSentinel = -777.0f;
constexpr uint32_t kPad = 3;  // floats of padding after every row

#define EXPECT_FAILS(call, code)                                   \
  do {                                                             \
    EXPECT_EQ((call), (code));                                     \
    EXPECT_STRNE(enl_last_error(), "") << "no message for " #call; \
  } while (0)

bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool Contains(const char* text, const std::string& part) {
  return std::string(text).find(part) != std::string::npos;
}

/// An engine's index table: the rig's morphs and bones in reverse order, with untouched
/// slots (-1) in between, so that a read in rig order or one that writes untouched slots shows.
struct EngineTable {
  std::vector<int32_t> morphs, bones;
};

EngineTable ReversedWithHoles(uint32_t morph_count, uint32_t bone_count) {
  EngineTable t;
  for (uint32_t i = morph_count; i-- > 0;) {
    t.morphs.push_back(static_cast<int32_t>(i));
    if (i % 5 == 0) t.morphs.push_back(-1);
  }
  t.bones.push_back(-1);
  for (uint32_t i = bone_count; i-- > 0;) {
    t.bones.push_back(static_cast<int32_t>(i));
    if (i % 7 == 0) t.bones.push_back(-1);
  }
  return t;
}

/// The caller's arrays for `count` characters, rows padded by kPad floats, all kSentinel.
struct Rows {
  uint32_t morph_slots = 0, bone_slots = 0;
  uint32_t weight_stride = 0, rotation_stride = 0, translation_stride = 0, scale_stride = 0;
  std::vector<float> weights, rotations, translations, scales;

  Rows(uint32_t count, const EngineTable& t)
      : morph_slots(static_cast<uint32_t>(t.morphs.size())),
        bone_slots(static_cast<uint32_t>(t.bones.size())),
        weight_stride(morph_slots + kPad),
        rotation_stride(4 * bone_slots + kPad),
        translation_stride(3 * bone_slots + kPad),
        scale_stride(3 * bone_slots + kPad),
        weights(size_t{count} * weight_stride),
        rotations(size_t{count} * rotation_stride),
        translations(size_t{count} * translation_stride),
        scales(size_t{count} * scale_stride) {
    Fill();
  }
  void Fill() {
    for (auto* v : {&weights, &rotations, &translations, &scales})
      std::fill(v->begin(), v->end(), kSentinel);
  }
  bool AllSentinel() const {
    for (const auto* v : {&weights, &rotations, &translations, &scales})
      for (float x : *v)
        if (!SameBits(x, kSentinel)) return false;
    return true;
  }
  enl_pose_read Read(const std::vector<enl_character>& cs, enl_channel_map map, int32_t space) {
    enl_pose_read r{};
    r.characters = cs.data();
    r.count = static_cast<uint32_t>(cs.size());
    r.map = map;
    r.space = space;
    r.weights = weights.data();
    r.weight_stride = weight_stride;
    r.rotations = rotations.data();
    r.rotation_stride = rotation_stride;
    r.translations = translations.data();
    r.translation_stride = translation_stride;
    r.scales = scales.data();
    r.scale_stride = scale_stride;
    return r;
  }
};

// Five characters on one rig (the built-in one, or a file's in BulkIoOnAFile), each with
// its own emotion and target, and the channel map of ReversedWithHoles.
class BulkIo : public ::testing::Test {
 protected:
  static constexpr uint32_t kCharacters = 5;
  CharacterFixture f;
  enl_context* ctx = f.context();
  enl_rig rig{};
  std::vector<enl_character> chars;
  uint32_t rig_morphs = 0, rig_bones = 0;
  std::vector<int32_t> undriven;  // rig bones Enliven does not drive
  EngineTable table;
  enl_channel_map map{};

  virtual void ChooseRig() { rig = f.rig(); }

  void SetUp() override {
    ChooseRig();
    if (IsSkipped() || HasFatalFailure()) return;
    ASSERT_EQ(enl_rig_get_counts(ctx, rig, &rig_morphs, &rig_bones), ENL_OK);
    for (uint32_t b = 0; b < rig_bones; ++b) {
      enl_rig_bone bone{};
      ASSERT_EQ(enl_rig_get_bone(ctx, rig, b, &bone), ENL_OK);
      if (bone.driven_index < 0) undriven.push_back(static_cast<int32_t>(b));
    }
    // Each with its own emotion and target, so that a row from the wrong character shows.
    for (uint32_t k = 0; k < kCharacters; ++k) {
      chars.push_back(f.CreateOn(rig, 100 + k, 20.0f));
      ASSERT_EQ(enl_character_set_emotion(ctx, chars[k], static_cast<int32_t>(k), 0.9f), ENL_OK);
      const float target[3] = {0.4f * static_cast<float>(k) - 0.8f, 1.7f, 1.0f};
      ASSERT_EQ(enl_character_set_attention_target(ctx, chars[k], target), ENL_OK);
    }
    Update(60);
    table = ReversedWithHoles(rig_morphs, rig_bones);
    map = MakeMap(table);
  }

  enl_channel_map MakeMap(const EngineTable& t, enl_rig on = {}) {
    enl_channel_map_desc d{};
    d.rig = on.id ? on : rig;
    d.morphs = t.morphs.empty() ? nullptr : t.morphs.data();
    d.morph_count = static_cast<uint32_t>(t.morphs.size());
    d.bones = t.bones.empty() ? nullptr : t.bones.data();
    d.bone_count = static_cast<uint32_t>(t.bones.size());
    enl_channel_map m{};
    EXPECT_EQ(enl_channel_map_create(ctx, &d, &m), ENL_OK) << enl_last_error();
    return m;
  }

  void Update(int frames) {
    for (int k = 0; k < frames; ++k) ASSERT_EQ(enl_context_update(ctx, 1.0f / 60.0f), ENL_OK);
  }

  /// Compares row k of `rows` with what the per-character calls give for cs[k] (slot by
  /// slot through `t`; untouched slots and padding must still be kSentinel). `only`: rows
  /// to check (empty: all). Returns the number of floats that differ; `first` describes one.
  int Mismatches(const Rows& rows, const std::vector<enl_character>& cs, const EngineTable& t,
                 int32_t space, std::string* first, const std::vector<bool>& only = {}) const {
    int bad = 0;
    auto expect = [&](float got, float want, size_t k, const char* what, size_t j) {
      if (SameBits(got, want)) return;
      if (bad++ == 0) {
        std::ostringstream s;
        s << "row " << k << " " << what << " float " << j << ": " << got << " instead of " << want;
        *first = s.str();
      }
    };
    for (size_t k = 0; k < cs.size(); ++k) {
      if (!only.empty() && !only[k]) continue;
      const std::vector<float> w = f.Weights(cs[k]);
      const std::vector<enl_bone_pose> poses = f.Bones(cs[k], static_cast<enl_bone_space>(space));
      const float* wrow = rows.weights.data() + k * rows.weight_stride;
      for (size_t j = 0; j < rows.weight_stride; ++j) {
        const int32_t m = j < t.morphs.size() ? t.morphs[j] : -1;
        expect(wrow[j], m < 0 ? kSentinel : w[static_cast<size_t>(m)], k, "weight", j);
      }
      const float* r = rows.rotations.data() + k * rows.rotation_stride;
      const float* p = rows.translations.data() + k * rows.translation_stride;
      const float* s = rows.scales.data() + k * rows.scale_stride;
      for (size_t j = 0; j < t.bones.size(); ++j) {
        float want_r[4], want_t[3], want_s[3];
        if (t.bones[j] < 0) {
          std::fill(want_r, want_r + 4, kSentinel);
          std::fill(want_t, want_t + 3, kSentinel);
          std::fill(want_s, want_s + 3, kSentinel);
        } else {
          enl_rig_bone bone{};
          EXPECT_EQ(enl_rig_get_bone(ctx, rig, static_cast<uint32_t>(t.bones[j]), &bone), ENL_OK);
          if (bone.driven_index >= 0) {
            const enl_bone_pose& pose = poses[static_cast<size_t>(bone.driven_index)];
            std::memcpy(want_r, pose.rotation, sizeof want_r);
            std::memcpy(want_t, pose.translation, sizeof want_t);
            std::memcpy(want_s, pose.scale, sizeof want_s);
          } else if (space == ENL_BONE_SPACE_LOCAL) {  // rest
            std::memcpy(want_r, bone.rotation, sizeof want_r);
            std::memcpy(want_t, bone.translation, sizeof want_t);
            std::memcpy(want_s, bone.scale, sizeof want_s);
          } else {  // the identity offset
            const float id_r[4] = {0, 0, 0, 1}, id_t[3] = {0, 0, 0}, id_s[3] = {1, 1, 1};
            std::memcpy(want_r, id_r, sizeof want_r);
            std::memcpy(want_t, id_t, sizeof want_t);
            std::memcpy(want_s, id_s, sizeof want_s);
          }
        }
        for (size_t c = 0; c < 4; ++c) expect(r[4 * j + c], want_r[c], k, "rotation", 4 * j + c);
        for (size_t c = 0; c < 3; ++c) {
          expect(p[3 * j + c], want_t[c], k, "translation", 3 * j + c);
          expect(s[3 * j + c], want_s[c], k, "scale", 3 * j + c);
        }
      }
      for (size_t j = 4 * t.bones.size(); j < rows.rotation_stride; ++j)
        expect(r[j], kSentinel, k, "rotation padding", j);
      for (size_t j = 3 * t.bones.size(); j < rows.translation_stride; ++j) {
        expect(p[j], kSentinel, k, "translation padding", j);
        expect(s[j], kSentinel, k, "scale padding", j);
      }
    }
    return bad;
  }

  /// A read in both spaces gives, row by row and slot by slot, the per-character values.
  void ExpectReadInEngineOrder() {
    // The list in another order than creation, one character twice.
    const std::vector<enl_character> list = {chars[3], chars[0], chars[4],
                                             chars[1], chars[2], chars[0]};
    for (int32_t space : {ENL_BONE_SPACE_LOCAL, ENL_BONE_SPACE_OFFSET}) {
      Rows rows(static_cast<uint32_t>(list.size()), table);
      std::vector<uint8_t> dirty(list.size(), 7);
      enl_pose_read read = rows.Read(list, map, space);
      read.dirty = dirty.data();
      ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
      std::string first;
      EXPECT_EQ(Mismatches(rows, list, table, space, &first), 0)
          << "space " << space << ": " << first;
      EXPECT_EQ(dirty, std::vector<uint8_t>(list.size(), 1));  // no serials: all written
      // The poses are not at rest (faces moved, driven bones turned), so that copying the
      // wrong values, or rest, would show.
      int moving = 0, turned = 0;
      for (float w : rows.weights) moving += w > 0.05f;  // the sentinel is negative
      for (size_t k = 0; k < list.size() && space == ENL_BONE_SPACE_OFFSET; ++k)
        for (size_t j = 0; j < table.bones.size(); ++j) {
          const float w = rows.rotations[k * rows.rotation_stride + 4 * j + 3];
          turned += table.bones[j] >= 0 && std::abs(w) <= 1.0f && std::abs(w) < 0.9999f;
        }
      EXPECT_GT(moving, 0) << "space " << space;
      if (space == ENL_BONE_SPACE_OFFSET) {
        EXPECT_GT(turned, 0);
      }
    }
  }
};

// A rig from a file: it has bones Enliven does not drive (legs, the root...).
class BulkIoOnAFile : public BulkIo {
 protected:
  void ChooseRig() override {
    ENLIVEN_ASSETS(dir);
    const std::string path = Asset(dir, "RobotExpressive/RobotExpressive.glb").string();
    ASSERT_EQ(enl_rig_create_from_file(ctx, path.c_str(), &rig), ENL_OK) << enl_last_error();
  }
};

// ---- Channel maps -------------------------------------------------------------------

TEST_F(BulkIo, MapCreateRejectsBadTables) {
  const int32_t good[2] = {0, -1};
  enl_channel_map_desc d{};
  d.rig = f.rig();
  enl_channel_map out{0xABCDu};
  EXPECT_FAILS(enl_channel_map_create(nullptr, &d, &out), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_channel_map_create(ctx, nullptr, &out), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_channel_map_create(ctx, &d, nullptr), ENL_ERROR_INVALID_ARGUMENT);
  d.rig = enl_rig{0};
  EXPECT_FAILS(enl_channel_map_create(ctx, &d, &out), ENL_ERROR_INVALID_HANDLE);
  d.rig = enl_rig{12345};
  EXPECT_FAILS(enl_channel_map_create(ctx, &d, &out), ENL_ERROR_INVALID_HANDLE);
  d.rig = f.rig();
  // A pointer is needed with a count, not without.
  d.morph_count = 2;
  EXPECT_FAILS(enl_channel_map_create(ctx, &d, &out), ENL_ERROR_INVALID_ARGUMENT);
  d = enl_channel_map_desc{};
  d.rig = f.rig();
  d.bone_count = 2;
  EXPECT_FAILS(enl_channel_map_create(ctx, &d, &out), ENL_ERROR_INVALID_ARGUMENT);
  // Indices: -1 or below the rig's count, each entry named.
  const int32_t morph_cases[][2] = {
      {0, static_cast<int32_t>(rig_morphs)}, {-2, 0}, {0, std::numeric_limits<int32_t>::min()}};
  for (const auto& bad : morph_cases) {
    d = enl_channel_map_desc{};
    d.rig = f.rig();
    d.morphs = bad;
    d.morph_count = 2;
    EXPECT_FAILS(enl_channel_map_create(ctx, &d, &out), ENL_ERROR_INVALID_ARGUMENT);
    EXPECT_TRUE(Contains(enl_last_error(), bad[0] != 0 ? "morphs[0]" : "morphs[1]"))
        << enl_last_error();
  }
  const int32_t bone_cases[][2] = {{static_cast<int32_t>(rig_bones), 0}, {0, -5}};
  for (const auto& bad : bone_cases) {
    d = enl_channel_map_desc{};
    d.rig = f.rig();
    d.bones = bad;
    d.bone_count = 2;
    EXPECT_FAILS(enl_channel_map_create(ctx, &d, &out), ENL_ERROR_INVALID_ARGUMENT);
    EXPECT_TRUE(Contains(enl_last_error(), bad[0] != 0 ? "bones[0]" : "bones[1]"))
        << enl_last_error();
  }
  // Counts: [Limit: 0..65536].
  std::vector<int32_t> many(65537, -1);
  d = enl_channel_map_desc{};
  d.rig = f.rig();
  d.morphs = many.data();
  d.morph_count = 65537;
  EXPECT_FAILS(enl_channel_map_create(ctx, &d, &out), ENL_ERROR_INVALID_ARGUMENT);
  d = enl_channel_map_desc{};
  d.rig = f.rig();
  d.bones = many.data();
  d.bone_count = 65537;
  EXPECT_FAILS(enl_channel_map_create(ctx, &d, &out), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(out.id, 0xABCDu);  // nothing written on failure
  // The limits themselves, and an empty map, are fine.
  d.bone_count = 65536;
  d.morphs = many.data();
  d.morph_count = 65536;
  ASSERT_EQ(enl_channel_map_create(ctx, &d, &out), ENL_OK) << enl_last_error();
  EXPECT_EQ(enl_channel_map_destroy(ctx, out), ENL_OK);
  d = enl_channel_map_desc{};
  d.rig = f.rig();
  d.morphs = good;
  d.morph_count = 2;
  ASSERT_EQ(enl_channel_map_create(ctx, &d, &out), ENL_OK) << enl_last_error();
  EXPECT_EQ(enl_channel_map_destroy(ctx, out), ENL_OK);
  d = enl_channel_map_desc{};
  d.rig = f.rig();
  ASSERT_EQ(enl_channel_map_create(ctx, &d, &out), ENL_OK) << enl_last_error();
  EXPECT_EQ(enl_channel_map_destroy(ctx, out), ENL_OK);
}

TEST_F(BulkIo, MapDestroyRejectsBadHandles) {
  EXPECT_FAILS(enl_channel_map_destroy(nullptr, map), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_channel_map_destroy(ctx, enl_channel_map{0}), ENL_ERROR_INVALID_HANDLE);
  EXPECT_FAILS(enl_channel_map_destroy(ctx, enl_channel_map{12345}), ENL_ERROR_INVALID_HANDLE);
  ASSERT_EQ(enl_channel_map_destroy(ctx, map), ENL_OK);
  EXPECT_FAILS(enl_channel_map_destroy(ctx, map), ENL_ERROR_INVALID_HANDLE);
}

TEST_F(BulkIo, MapCapacityIsEnforced) {
  // 1024 alive at once, the fixture's included; a destroyed one frees its slot.
  std::vector<enl_channel_map> maps;
  const EngineTable empty;
  for (int k = 1; k < 1024; ++k) maps.push_back(MakeMap(empty));
  enl_channel_map_desc d{};
  d.rig = f.rig();
  enl_channel_map out{};
  EXPECT_FAILS(enl_channel_map_create(ctx, &d, &out), ENL_ERROR_CAPACITY);
  ASSERT_EQ(enl_channel_map_destroy(ctx, maps.back()), ENL_OK);
  EXPECT_EQ(enl_channel_map_create(ctx, &d, &out), ENL_OK) << enl_last_error();
  EXPECT_NE(out.id, maps.back().id);  // the slot's generation moved
}

TEST_F(BulkIo, DestroyedMapIsStale) {
  Rows rows(kCharacters, table);
  enl_pose_read read = rows.Read(chars, map, ENL_BONE_SPACE_LOCAL);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
  rows.Fill();
  ASSERT_EQ(enl_channel_map_destroy(ctx, map), ENL_OK);
  const enl_channel_map again = MakeMap(table);  // takes the freed slot
  EXPECT_NE(again.id, map.id);
  EXPECT_FAILS(enl_read_poses(ctx, &read), ENL_ERROR_INVALID_HANDLE);
  EXPECT_TRUE(rows.AllSentinel());
  read.map = again;
  EXPECT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
}

TEST_F(BulkIo, MapOfADestroyedRigIsRefused) {
  enl_rig doomed{};
  ASSERT_EQ(enl_rig_create_builtin(ctx, &doomed), ENL_OK);
  const std::vector<enl_character> on = {f.CreateOn(doomed, 7)};
  const enl_channel_map m = MakeMap(table, doomed);
  Update(2);
  Rows rows(1, table);
  std::vector<uint32_t> serials(1, 0);
  enl_pose_read read = rows.Read(on, m, ENL_BONE_SPACE_LOCAL);
  read.serials = serials.data();
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
  const uint32_t seen = serials[0];
  rows.Fill();
  serials[0] = 0;
  ASSERT_EQ(enl_rig_destroy(ctx, doomed), ENL_OK);
  // The character keeps the rig alive; the map, which names the rig by handle, is stale.
  EXPECT_FAILS(enl_read_poses(ctx, &read), ENL_ERROR_INVALID_HANDLE);
  EXPECT_TRUE(Contains(enl_last_error(), "stale")) << enl_last_error();
  EXPECT_TRUE(rows.AllSentinel());
  EXPECT_EQ(serials[0], 0u);
  EXPECT_NE(seen, 0u);
  // A new rig in the freed slot is another rig: the old map stays refused.
  enl_rig other{};
  ASSERT_EQ(enl_rig_create_builtin(ctx, &other), ENL_OK);
  EXPECT_FAILS(enl_read_poses(ctx, &read), ENL_ERROR_INVALID_HANDLE);
  EXPECT_EQ(enl_character_update(ctx, on[0], 0.1f), ENL_OK);
  EXPECT_EQ(enl_channel_map_destroy(ctx, m), ENL_OK);
}

// ---- Reading ------------------------------------------------------------------------

TEST_F(BulkIo, ReadGivesThePerCharacterValuesInTheEngineOrder) { ExpectReadInEngineOrder(); }

TEST_F(BulkIoOnAFile, ReadGivesThePerCharacterValuesInTheEngineOrder) {
  ASSERT_FALSE(undriven.empty());
  ExpectReadInEngineOrder();
}

TEST_F(BulkIo, ReadWritesOnlyTheArraysGiven) {
  Rows rows(kCharacters, table);
  enl_pose_read read = rows.Read(chars, map, ENL_BONE_SPACE_OFFSET);
  read.weights = nullptr;
  read.weight_stride = 0;  // not checked without its array
  read.translations = nullptr;
  read.translation_stride = 1;
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
  for (float w : rows.weights) EXPECT_TRUE(SameBits(w, kSentinel));
  for (float t : rows.translations) EXPECT_TRUE(SameBits(t, kSentinel));
  Rows all(kCharacters, table);
  enl_pose_read full = all.Read(chars, map, ENL_BONE_SPACE_OFFSET);
  ASSERT_EQ(enl_read_poses(ctx, &full), ENL_OK);
  EXPECT_EQ(rows.rotations, all.rotations);
  EXPECT_EQ(rows.scales, all.scales);
}

TEST_F(BulkIoOnAFile, UndrivenBonesReadRest) {
  ASSERT_FALSE(undriven.empty()) << "the rig should have bones Enliven leaves alone";
  EngineTable t;
  t.bones = undriven;
  const enl_channel_map m = MakeMap(t);
  Rows rows(kCharacters, t);
  enl_pose_read read = rows.Read(chars, m, ENL_BONE_SPACE_LOCAL);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
  Rows offsets(kCharacters, t);
  enl_pose_read read_offsets = offsets.Read(chars, m, ENL_BONE_SPACE_OFFSET);
  ASSERT_EQ(enl_read_poses(ctx, &read_offsets), ENL_OK) << enl_last_error();
  for (uint32_t k = 0; k < kCharacters; ++k)
    for (size_t j = 0; j < undriven.size(); ++j) {
      enl_rig_bone bone{};
      ASSERT_EQ(enl_rig_get_bone(ctx, rig, static_cast<uint32_t>(undriven[j]), &bone), ENL_OK);
      const float* r = rows.rotations.data() + k * rows.rotation_stride + 4 * j;
      const float* p = rows.translations.data() + k * rows.translation_stride + 3 * j;
      const float* s = rows.scales.data() + k * rows.scale_stride + 3 * j;
      for (int c = 0; c < 4; ++c) EXPECT_TRUE(SameBits(r[c], bone.rotation[c])) << bone.name;
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(SameBits(p[c], bone.translation[c])) << bone.name;
        EXPECT_TRUE(SameBits(s[c], bone.scale[c])) << bone.name;
      }
      const float* ro = offsets.rotations.data() + k * offsets.rotation_stride + 4 * j;
      const float* po = offsets.translations.data() + k * offsets.translation_stride + 3 * j;
      const float* so = offsets.scales.data() + k * offsets.scale_stride + 3 * j;
      EXPECT_EQ(ro[0], 0.0f);
      EXPECT_EQ(ro[1], 0.0f);
      EXPECT_EQ(ro[2], 0.0f);
      EXPECT_EQ(ro[3], 1.0f);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(po[c], 0.0f);
        EXPECT_EQ(so[c], 1.0f);
      }
    }
}

TEST_F(BulkIo, UntouchedSlotsAreNeverWritten) {
  EngineTable t;
  t.morphs = {-1, -1, -1};
  t.bones = {-1, -1};
  const enl_channel_map m = MakeMap(t);
  Rows rows(kCharacters, t);
  for (int32_t space : {ENL_BONE_SPACE_LOCAL, ENL_BONE_SPACE_OFFSET}) {
    enl_pose_read read = rows.Read(chars, m, space);
    ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
    EXPECT_TRUE(rows.AllSentinel());
  }
}

TEST_F(BulkIo, SerialsSkipThePosesThatDidNotChange) {
  Rows rows(kCharacters, table);
  std::vector<uint32_t> serials(kCharacters, 0);  // 0: never read
  std::vector<uint8_t> dirty(kCharacters, 7);
  enl_pose_read read = rows.Read(chars, map, ENL_BONE_SPACE_LOCAL);
  read.serials = serials.data();
  read.dirty = dirty.data();
  std::string first;

  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
  EXPECT_EQ(dirty, std::vector<uint8_t>(kCharacters, 1));
  EXPECT_EQ(Mismatches(rows, chars, table, ENL_BONE_SPACE_LOCAL, &first), 0) << first;
  for (uint32_t s : serials) EXPECT_NE(s, 0u);

  // No update between two reads: every character skipped, its rows left alone.
  const std::vector<uint32_t> seen = serials;
  rows.Fill();
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  EXPECT_EQ(dirty, std::vector<uint8_t>(kCharacters, 0));
  EXPECT_TRUE(rows.AllSentinel());
  EXPECT_EQ(serials, seen);

  // Off screen, updates advance the state but write no pose: that character is skipped.
  ASSERT_EQ(enl_character_set_lod(ctx, chars[1], ENL_LOD_OFF_SCREEN), ENL_OK);
  Update(10);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  EXPECT_EQ(dirty, (std::vector<uint8_t>{1, 0, 1, 1, 1}));
  EXPECT_EQ(serials[1], seen[1]);
  for (uint32_t k : {0u, 2u, 3u, 4u}) EXPECT_NE(serials[k], seen[k]);
  const float* row1 = rows.weights.data() + rows.weight_stride;
  for (uint32_t j = 0; j < rows.weight_stride; ++j) EXPECT_TRUE(SameBits(row1[j], kSentinel));
  EXPECT_EQ(
      Mismatches(rows, chars, table, ENL_BONE_SPACE_LOCAL, &first, {true, false, true, true, true}),
      0)
      << first;

  // Back on screen, a full update writes it again.
  rows.Fill();
  ASSERT_EQ(enl_character_set_lod(ctx, chars[1], ENL_LOD_FULL), ENL_OK);
  Update(1);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  EXPECT_EQ(dirty, std::vector<uint8_t>(kCharacters, 1));
  EXPECT_EQ(Mismatches(rows, chars, table, ENL_BONE_SPACE_LOCAL, &first), 0) << first;
}

// A caller starts its serials at 0 ("never read"): a character that was never updated
// must still be read once, and a new character that takes a row (its serial reset to 0).
TEST_F(BulkIo, ANewCharacterIsReadTheFirstTime) {
  const std::vector<enl_character> fresh = {f.CreateOn(rig, 55)};
  Rows rows(1, table);
  std::vector<uint32_t> serials(1, 0);
  std::vector<uint8_t> dirty(1, 7);
  enl_pose_read read = rows.Read(fresh, map, ENL_BONE_SPACE_OFFSET);
  read.serials = serials.data();
  read.dirty = dirty.data();
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
  EXPECT_EQ(dirty[0], 1);
  EXPECT_NE(serials[0], 0u);
  std::string first;
  EXPECT_EQ(Mismatches(rows, fresh, table, ENL_BONE_SPACE_OFFSET, &first), 0) << first;
}

// A call that changes a pose between updates moves its serial, so that a reader that
// skips by serial never misses the change; one that does not change it leaves it.
TEST_F(BulkIo, PoseChangesBetweenUpdatesMoveTheSerial) {
  Rows rows(kCharacters, table);
  std::vector<uint32_t> serials(kCharacters, 0);
  std::vector<uint8_t> dirty(kCharacters, 7);
  enl_pose_read read = rows.Read(chars, map, ENL_BONE_SPACE_LOCAL);
  read.serials = serials.data();
  read.dirty = dirty.data();
  std::string first;
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);

  // A lower level of detail rests the body's bones at once.
  ASSERT_EQ(enl_character_set_lod(ctx, chars[2], ENL_LOD_FACE_ONLY), ENL_OK);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  EXPECT_EQ(dirty, (std::vector<uint8_t>{0, 0, 1, 0, 0}));
  EXPECT_EQ(Mismatches(rows, chars, table, ENL_BONE_SPACE_LOCAL, &first), 0) << first;

  // Removing a character's expressions puts what they wrote back to rest.
  enl_expression_desc e{};
  e.output = "jawOpen";
  e.expression = "0.7";
  enl_expressions set{};
  ASSERT_EQ(enl_expressions_create(ctx, &e, 1, &set, nullptr), ENL_OK) << enl_last_error();
  ASSERT_EQ(enl_character_set_expressions(ctx, chars[3], set), ENL_OK);
  Update(1);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  const int jaw = f.MorphIndex(chars[3], "jawOpen");
  ASSERT_GE(jaw, 0);
  EXPECT_EQ(f.Weights(chars[3])[static_cast<size_t>(jaw)], 0.7f);
  ASSERT_EQ(enl_character_set_expressions(ctx, chars[3], enl_expressions{0}), ENL_OK);
  EXPECT_EQ(f.Weights(chars[3])[static_cast<size_t>(jaw)], 0.0f);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  EXPECT_EQ(dirty, (std::vector<uint8_t>{0, 0, 0, 1, 0}));
  EXPECT_EQ(Mismatches(rows, chars, table, ENL_BONE_SPACE_LOCAL, &first), 0) << first;
  // So does destroying the set while characters use it.
  ASSERT_EQ(enl_character_set_expressions(ctx, chars[4], set), ENL_OK);
  Update(1);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  ASSERT_EQ(enl_expressions_destroy(ctx, set), ENL_OK);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  EXPECT_EQ(dirty, (std::vector<uint8_t>{0, 0, 0, 0, 1}));
  EXPECT_EQ(Mismatches(rows, chars, table, ENL_BONE_SPACE_LOCAL, &first), 0) << first;

  // Input bones feed expressions at the next update; they change no read before it, so
  // skipping stays right.
  enl_bone_pose in{};
  const std::vector<enl_bone_pose> poses = f.Bones(chars[0], ENL_BONE_SPACE_LOCAL);
  in = poses[0];
  in.rotation[0] = 0.3f;
  ASSERT_EQ(enl_character_set_input_bones(ctx, chars[0], ENL_BONE_SPACE_LOCAL, &in, 1), ENL_OK);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  EXPECT_EQ(dirty, std::vector<uint8_t>(kCharacters, 0));
  EXPECT_EQ(Mismatches(rows, chars, table, ENL_BONE_SPACE_LOCAL, &first), 0) << first;
  ASSERT_EQ(enl_character_clear_input_bones(ctx, chars[0]), ENL_OK);
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
  EXPECT_EQ(dirty, std::vector<uint8_t>(kCharacters, 0));
  EXPECT_EQ(Mismatches(rows, chars, table, ENL_BONE_SPACE_LOCAL, &first), 0) << first;
}

TEST_F(BulkIo, ReadChecksEverythingBeforeWritingAnything) {
  Rows rows(kCharacters, table);
  std::vector<uint32_t> serials(kCharacters, 0);
  std::vector<uint8_t> dirty(kCharacters, 7);
  auto reset = [&] {
    rows.Fill();
    std::fill(serials.begin(), serials.end(), 0u);
    std::fill(dirty.begin(), dirty.end(), uint8_t{7});
  };
  auto unchanged = [&] {
    return rows.AllSentinel() && serials == std::vector<uint32_t>(kCharacters, 0) &&
           dirty == std::vector<uint8_t>(kCharacters, 7);
  };
  auto make = [&](const std::vector<enl_character>& list) {
    enl_pose_read read = rows.Read(list, map, ENL_BONE_SPACE_LOCAL);
    read.serials = serials.data();
    read.dirty = dirty.data();
    return read;
  };
  // A stale character at the end: the ones before it are not written either.
  const enl_character dead = f.Create(99);
  ASSERT_EQ(enl_character_destroy(ctx, dead), ENL_OK);
  for (uint32_t at : {0u, 2u, 4u}) {
    std::vector<enl_character> list = chars;
    list[at] = at == 2 ? enl_character{0} : dead;
    const enl_pose_read read = make(list);
    EXPECT_FAILS(enl_read_poses(ctx, &read), ENL_ERROR_INVALID_HANDLE);
    EXPECT_TRUE(Contains(enl_last_error(), "characters[" + std::to_string(at) + "]"))
        << enl_last_error();
    EXPECT_TRUE(unchanged()) << "at " << at;
    reset();
  }
  // A character on another rig.
  enl_rig other{};
  ASSERT_EQ(enl_rig_create_builtin(ctx, &other), ENL_OK);
  {
    std::vector<enl_character> list = chars;
    list[4] = f.CreateOn(other, 5);
    const enl_pose_read read = make(list);
    EXPECT_FAILS(enl_read_poses(ctx, &read), ENL_ERROR_INVALID_ARGUMENT);
    EXPECT_TRUE(Contains(enl_last_error(), "characters[4]")) << enl_last_error();
    EXPECT_TRUE(unchanged());
    reset();
  }
  // The space, the map, the pointers.
  for (int32_t space : {-1, 2, 1000}) {
    enl_pose_read read = make(chars);
    read.space = space;
    EXPECT_FAILS(enl_read_poses(ctx, &read), ENL_ERROR_INVALID_ARGUMENT);
  }
  for (uint32_t id : {0u, 12345u, map.id + (1u << 16)}) {
    enl_pose_read read = make(chars);
    read.map = enl_channel_map{id};
    EXPECT_FAILS(enl_read_poses(ctx, &read), ENL_ERROR_INVALID_HANDLE);
  }
  {
    enl_pose_read read = make(chars);
    EXPECT_FAILS(enl_read_poses(nullptr, &read), ENL_ERROR_INVALID_ARGUMENT);
    EXPECT_FAILS(enl_read_poses(ctx, nullptr), ENL_ERROR_INVALID_ARGUMENT);
    read.characters = nullptr;
    EXPECT_FAILS(enl_read_poses(ctx, &read), ENL_ERROR_INVALID_ARGUMENT);
    read.count = 0;
    EXPECT_EQ(enl_read_poses(ctx, &read), ENL_OK);  // nothing to read
  }
  // Each stride one float short of its row.
  for (int which = 0; which < 4; ++which) {
    enl_pose_read read = make(chars);
    uint32_t* stride[4] = {&read.weight_stride, &read.rotation_stride, &read.translation_stride,
                           &read.scale_stride};
    const uint32_t row[4] = {rows.morph_slots, 4 * rows.bone_slots, 3 * rows.bone_slots,
                             3 * rows.bone_slots};
    *stride[which] = row[which] - 1;
    EXPECT_FAILS(enl_read_poses(ctx, &read), ENL_ERROR_BUFFER_TOO_SMALL);
    *stride[which] = row[which];  // the row itself is enough (no padding)
    EXPECT_EQ(enl_read_poses(ctx, &read), ENL_OK) << enl_last_error();
    reset();
  }
  EXPECT_TRUE(unchanged());
}

// ---- Setting ------------------------------------------------------------------------

enl_character_input FullInput(enl_character c, uint32_t k) {
  enl_character_input in{};
  in.character = c;
  in.flags = ENL_INPUT_STATES | ENL_INPUT_EMOTIONS | ENL_INPUT_TARGET | ENL_INPUT_CONVERSATION |
             ENL_INPUT_LOD;
  const float fk = static_cast<float>(k);
  in.state[ENL_STATE_FATIGUE] = 0.1f * fk;
  in.state[ENL_STATE_PAIN] = 0.2f;
  in.state[ENL_STATE_PLEASURE] = -0.5f + 0.2f * fk;
  in.state[ENL_STATE_AROUSAL] = 0.6f;
  in.state[ENL_STATE_DOMINANCE] = -0.3f;
  for (int e = 0; e < ENL_EMOTION_COUNT; ++e)
    in.emotion[e] = e == static_cast<int>(k) ? 0.9f : 0.05f;
  in.target[0] = 0.5f - 0.3f * fk;
  in.target[1] = 1.6f;
  in.target[2] = 1.2f;
  in.conversation_mode = ENL_CONVERSATION_SPEAKING;
  in.lod = k == 1 ? ENL_LOD_FACE_ONLY : ENL_LOD_FULL;
  return in;
}

// The same inputs through the single calls, as the header says each entry applies.
void ApplySingly(enl_context* ctx, const enl_character_input& in) {
  const enl_character c = in.character;
  for (int s = 0; s < 5; ++s) {
    if (in.flags & ENL_INPUT_STATE_BIT(s)) {
      EXPECT_EQ(enl_character_set_state(ctx, c, s, in.state[s]), ENL_OK);
    }
  }
  if (in.flags & ENL_INPUT_EMOTIONS) {
    for (int e = 0; e < ENL_EMOTION_COUNT; ++e)
      EXPECT_EQ(enl_character_set_emotion(ctx, c, e, in.emotion[e]), ENL_OK);
  }
  if (in.flags & ENL_INPUT_TARGET) {
    EXPECT_EQ(enl_character_set_attention_target(ctx, c, in.target), ENL_OK);
  }
  if (in.flags & ENL_INPUT_CLEAR_TARGET) {
    EXPECT_EQ(enl_character_clear_attention_target(ctx, c), ENL_OK);
  }
  if (in.flags & ENL_INPUT_CONVERSATION) {
    EXPECT_EQ(enl_character_set_conversation_mode(ctx, c, in.conversation_mode), ENL_OK);
  }
  if (in.flags & ENL_INPUT_LOD) {
    EXPECT_EQ(enl_character_set_lod(ctx, c, in.lod), ENL_OK);
  }
}

TEST(BulkSet, DoesWhatTheSingleCallsDo) {
  CharacterFixture single, bulk;
  std::vector<enl_character> a, b;
  for (uint32_t k = 0; k < 3; ++k) {
    a.push_back(single.Create(40 + k, 20.0f));
    b.push_back(bulk.Create(40 + k, 20.0f));
  }
  // Two frames of inputs: everything, then a partial set that clears a target and keeps
  // the rest (fields without their flag hold garbage and are ignored).
  std::vector<std::vector<enl_character_input>> frames(2);
  for (uint32_t k = 0; k < 3; ++k) frames[0].push_back(FullInput(b[k], k));
  enl_character_input partial{};
  partial.character = b[0];
  partial.flags = ENL_INPUT_STATE_BIT(ENL_STATE_PAIN) | ENL_INPUT_CLEAR_TARGET | ENL_INPUT_LOD;
  std::fill(std::begin(partial.state), std::end(partial.state), kNan);
  std::fill(std::begin(partial.emotion), std::end(partial.emotion), kInf);
  partial.state[ENL_STATE_PAIN] = 0.9f;
  partial.conversation_mode = 99;
  partial.lod = ENL_LOD_NO_FINGERS;
  frames[1].push_back(partial);
  enl_character_input lod_only{};
  lod_only.character = b[2];
  lod_only.flags = ENL_INPUT_LOD;
  lod_only.lod = ENL_LOD_OFF_SCREEN;
  frames[1].push_back(lod_only);

  for (const auto& inputs : frames) {
    ASSERT_EQ(enl_set_character_inputs(bulk.context(), inputs.data(),
                                       static_cast<uint32_t>(inputs.size())),
              ENL_OK)
        << enl_last_error();
    for (enl_character_input in : inputs) {
      in.character = a[in.character.id == b[0].id ? 0 : in.character.id == b[1].id ? 1 : 2];
      ApplySingly(single.context(), in);
    }
    for (int frame = 0; frame < 90; ++frame) {
      ASSERT_EQ(enl_context_update(single.context(), 1.0f / 60.0f), ENL_OK);
      ASSERT_EQ(enl_context_update(bulk.context(), 1.0f / 60.0f), ENL_OK);
    }
    for (uint32_t k = 0; k < 3; ++k) {
      EXPECT_EQ(single.Weights(a[k]), bulk.Weights(b[k])) << "character " << k;
      const auto pa = single.Bones(a[k], ENL_BONE_SPACE_OFFSET);
      const auto pb = bulk.Bones(b[k], ENL_BONE_SPACE_OFFSET);
      ASSERT_EQ(pa.size(), pb.size());
      EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(enl_bone_pose)), 0)
          << "character " << k;
      enl_affect ta{}, tb{};
      ASSERT_EQ(enl_character_get_affect(single.context(), a[k], nullptr, &ta), ENL_OK);
      ASSERT_EQ(enl_character_get_affect(bulk.context(), b[k], nullptr, &tb), ENL_OK);
      EXPECT_EQ(std::memcmp(&ta, &tb, sizeof ta), 0) << "character " << k;
      enl_gaze_state ga{}, gb{};
      ASSERT_EQ(enl_character_get_gaze(single.context(), a[k], &ga), ENL_OK);
      ASSERT_EQ(enl_character_get_gaze(bulk.context(), b[k], &gb), ENL_OK);
      EXPECT_EQ(ga.has_target, gb.has_target) << "character " << k;
    }
  }
  enl_affect t{};
  ASSERT_EQ(enl_character_get_affect(bulk.context(), b[0], nullptr, &t), ENL_OK);
  EXPECT_EQ(t.pain, 0.9f);
  EXPECT_EQ(t.emotion[ENL_EMOTION_JOY], 0.9f);  // the partial entry kept its emotions
  enl_gaze_state g{};
  ASSERT_EQ(enl_character_get_gaze(bulk.context(), b[0], &g), ENL_OK);
  EXPECT_EQ(g.has_target, 0);
}

// One bad entry, first, in the middle or last: the call fails and no entry is applied,
// the good ones before it included.
TEST(BulkSet, ChecksEveryEntryBeforeApplyingAny) {
  CharacterFixture f;
  enl_context* ctx = f.context();
  std::vector<enl_character> chars;
  for (uint32_t k = 0; k < 3; ++k) chars.push_back(f.Create(70 + k));
  const enl_character dead = f.Create(99);
  ASSERT_EQ(enl_character_destroy(ctx, dead), ENL_OK);
  ASSERT_EQ(enl_context_update(ctx, 1.0f / 60.0f), ENL_OK);
  // The serials show whether a level of detail was applied (a lower one rests bones).
  enl_channel_map_desc md{};
  md.rig = f.rig();
  enl_channel_map map{};
  ASSERT_EQ(enl_channel_map_create(ctx, &md, &map), ENL_OK);
  std::vector<uint32_t> serials(3, 0);
  std::vector<uint8_t> dirty(3, 0);
  enl_pose_read read{};
  read.characters = chars.data();
  read.count = 3;
  read.map = map;
  read.serials = serials.data();
  read.dirty = dirty.data();
  ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);

  struct Case {
    const char* name;
    void (*spoil)(enl_character_input&, enl_character dead);
    enl_result result;
    const char* message;  // after "inputs[k]"
  };
  const Case cases[] = {
      {"stale handle", [](enl_character_input& in, enl_character d) { in.character = d; },
       ENL_ERROR_INVALID_HANDLE, ".character"},
      {"zero handle", [](enl_character_input& in, enl_character) { in.character = {0}; },
       ENL_ERROR_INVALID_HANDLE, ".character"},
      {"NaN pain", [](enl_character_input& in, enl_character) { in.state[ENL_STATE_PAIN] = kNan; },
       ENL_ERROR_INVALID_ARGUMENT, ".state[1] (pain) nan is not in [0, 1]"},
      {"fatigue below 0",
       [](enl_character_input& in, enl_character) { in.state[ENL_STATE_FATIGUE] = -0.01f; },
       ENL_ERROR_INVALID_ARGUMENT, ".state[0] (fatigue)"},
      {"dominance above 1",
       [](enl_character_input& in, enl_character) { in.state[ENL_STATE_DOMINANCE] = 1.5f; },
       ENL_ERROR_INVALID_ARGUMENT, ".state[4] (dominance) 1.5 is not in [-1, 1]"},
      {"emotion above 1",
       [](enl_character_input& in, enl_character) { in.emotion[ENL_EMOTION_FEAR] = 1.01f; },
       ENL_ERROR_INVALID_ARGUMENT, ".emotion[3] (fear)"},
      {"infinite target", [](enl_character_input& in, enl_character) { in.target[2] = -kInf; },
       ENL_ERROR_INVALID_ARGUMENT, ".target is not finite"},
      {"target and clear",
       [](enl_character_input& in, enl_character) { in.flags |= ENL_INPUT_CLEAR_TARGET; },
       ENL_ERROR_INVALID_ARGUMENT, ".flags sets both"},
      {"unknown flag", [](enl_character_input& in, enl_character) { in.flags |= 1u << 10; },
       ENL_ERROR_INVALID_ARGUMENT, ".flags"},
      {"top flag", [](enl_character_input& in, enl_character) { in.flags |= 1u << 31; },
       ENL_ERROR_INVALID_ARGUMENT, ".flags"},
      {"conversation mode",
       [](enl_character_input& in, enl_character) { in.conversation_mode = 3; },
       ENL_ERROR_INVALID_ARGUMENT, ".conversation_mode 3 is not a conversation mode"},
      {"lod", [](enl_character_input& in, enl_character) { in.lod = 4; },
       ENL_ERROR_INVALID_ARGUMENT, ".lod 4 is not a level of detail"},
      {"negative lod", [](enl_character_input& in, enl_character) { in.lod = -1; },
       ENL_ERROR_INVALID_ARGUMENT, ".lod -1"},
  };
  for (const Case& c : cases)
    for (uint32_t at = 0; at < 3; ++at) {
      std::vector<enl_character_input> inputs;
      for (uint32_t k = 0; k < 3; ++k) {
        inputs.push_back(FullInput(chars[k], k));
        inputs.back().lod = ENL_LOD_FACE_ONLY;
      }
      c.spoil(inputs[at], dead);
      EXPECT_FAILS(enl_set_character_inputs(ctx, inputs.data(), 3), c.result);
      const std::string want =
          "enl_set_character_inputs: inputs[" + std::to_string(at) + "]" + c.message;
      EXPECT_TRUE(Contains(enl_last_error(), want))
          << c.name << " at " << at << ": " << enl_last_error();
      for (uint32_t k = 0; k < 3; ++k) {
        enl_affect t{};
        ASSERT_EQ(enl_character_get_affect(ctx, chars[k], nullptr, &t), ENL_OK);
        EXPECT_EQ(t.pain, 0.0f) << c.name << " at " << at << ": character " << k;
        EXPECT_EQ(t.emotion[ENL_EMOTION_SADNESS], 0.0f) << c.name << " at " << at;
        enl_gaze_state g{};
        ASSERT_EQ(enl_character_get_gaze(ctx, chars[k], &g), ENL_OK);
        EXPECT_EQ(g.has_target, 0) << c.name << " at " << at << ": character " << k;
      }
      ASSERT_EQ(enl_read_poses(ctx, &read), ENL_OK);
      EXPECT_EQ(dirty, std::vector<uint8_t>(3, 0)) << c.name << " at " << at << ": a lod applied";
    }
}

TEST(BulkSet, RejectsNullAndAcceptsNothing) {
  CharacterFixture f;
  const enl_character c = f.Create(1);
  const enl_character_input in = FullInput(c, 0);
  EXPECT_FAILS(enl_set_character_inputs(nullptr, &in, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_FAILS(enl_set_character_inputs(f.context(), nullptr, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(enl_set_character_inputs(f.context(), nullptr, 0), ENL_OK);
  // An entry without flags changes nothing, whatever its fields hold.
  enl_character_input none{};
  none.character = c;
  std::fill(std::begin(none.state), std::end(none.state), kNan);
  none.lod = -5;
  EXPECT_EQ(enl_set_character_inputs(f.context(), &none, 1), ENL_OK) << enl_last_error();
}

// The bulk call refuses with the single calls' words, naming the entry and field.
TEST(BulkSet, MessagesAreTheSingleCallsWithTheEntryNamed) {
  CharacterFixture f;
  enl_context* ctx = f.context();
  const enl_character c = f.Create(1);
  auto tail = [](const std::string& message, const std::string& after) {
    const size_t at = message.find(after);
    return at == std::string::npos ? std::string("(no '") + after + "' in '" + message + "')"
                                   : message.substr(at + after.size());
  };
  enl_character_input in{};
  in.character = c;

  EXPECT_FAILS(enl_character_set_state(ctx, c, ENL_STATE_PAIN, 2.0f), ENL_ERROR_INVALID_ARGUMENT);
  const std::string single_state = tail(enl_last_error(), "pain");
  in.flags = ENL_INPUT_STATE_BIT(ENL_STATE_PAIN);
  in.state[ENL_STATE_PAIN] = 2.0f;
  EXPECT_FAILS(enl_set_character_inputs(ctx, &in, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(tail(enl_last_error(), "inputs[0].state[1] (pain)"), single_state);

  in = enl_character_input{};
  in.character = c;
  EXPECT_FAILS(enl_character_set_emotion(ctx, c, ENL_EMOTION_JOY, -1.0f),
               ENL_ERROR_INVALID_ARGUMENT);
  const std::string single_emotion = tail(enl_last_error(), "intensity");
  in.flags = ENL_INPUT_EMOTIONS;
  in.emotion[ENL_EMOTION_JOY] = -1.0f;
  EXPECT_FAILS(enl_set_character_inputs(ctx, &in, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(tail(enl_last_error(), "inputs[0].emotion[0] (joy)"), single_emotion);

  const float bad[3] = {0.0f, kNan, 0.0f};
  EXPECT_FAILS(enl_character_set_attention_target(ctx, c, bad), ENL_ERROR_INVALID_ARGUMENT);
  const std::string single_target = tail(enl_last_error(), "the position");
  in = enl_character_input{};
  in.character = c;
  in.flags = ENL_INPUT_TARGET;
  in.target[1] = kNan;
  EXPECT_FAILS(enl_set_character_inputs(ctx, &in, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(tail(enl_last_error(), "inputs[0].target"), single_target);

  EXPECT_FAILS(enl_character_set_conversation_mode(ctx, c, 7), ENL_ERROR_INVALID_ARGUMENT);
  const std::string single_mode = tail(enl_last_error(), ": mode");
  in = enl_character_input{};
  in.character = c;
  in.flags = ENL_INPUT_CONVERSATION;
  in.conversation_mode = 7;
  EXPECT_FAILS(enl_set_character_inputs(ctx, &in, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(tail(enl_last_error(), "inputs[0].conversation_mode"), single_mode);

  EXPECT_FAILS(enl_character_set_lod(ctx, c, 9), ENL_ERROR_INVALID_ARGUMENT);
  const std::string single_lod = tail(enl_last_error(), ": lod");
  in = enl_character_input{};
  in.character = c;
  in.flags = ENL_INPUT_LOD;
  in.lod = 9;
  EXPECT_FAILS(enl_set_character_inputs(ctx, &in, 1), ENL_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(tail(enl_last_error(), "inputs[0].lod"), single_lod);
}

}  // namespace
}  // namespace enliven::test
