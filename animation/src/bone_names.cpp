// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "bone_names.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>

namespace enliven::animation::names {
namespace {

bool IsUpper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool IsLower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool IsAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

bool IsNumber(const std::string& w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), IsDigit);
}

// What follows the last namespace separator: "mixamorig:Hips" (FBX namespaces),
// "Armature|Hips" (Blender's FBX exporter) and, for morphs, "blendShape1.eyeBlinkLeft"
// (Maya's blend shape node before the target).
std::string_view AfterLast(std::string_view name, std::string_view separators) {
  const size_t cut = name.find_last_of(separators);
  return cut == std::string_view::npos ? name : name.substr(cut + 1);
}

// Lower-case words, split at anything not a letter or digit, at lower-to-upper case
// changes ("LeftHand"), between letters and digits ("Spine1", "Thumb01") and before the
// last capital of a capital run followed by a lower-case letter ("LEye" -> l, eye).
std::vector<std::string> SplitWords(std::string_view s) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(std::move(word));
    word.clear();
  };
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (!IsAlnum(c)) {
      flush();
      continue;
    }
    if (i > 0 && !word.empty()) {
      const char p = s[i - 1];
      const bool next_lower = i + 1 < s.size() && IsLower(s[i + 1]);
      if ((IsLower(p) && IsUpper(c)) || (IsDigit(p) != IsDigit(c)) ||
          (IsUpper(p) && IsUpper(c) && next_lower))
        flush();
    }
    word.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  flush();
  return words;
}

template <size_t N>
bool In(const std::string& w, const std::array<std::string_view, N>& set) {
  return std::find(set.begin(), set.end(), w) != set.end();
}

// Exporters' prefixes before the bone's own name: Mixamo ("mixamorig_", "mixamorig1:"),
// VRoid ("J_Bip_C_", "J_Adj_L_"), 3ds Max Biped ("Bip01 L"), Character Creator
// ("CC_Base_"), the Fox sample's "b_", Blender rigify's deform "DEF-".
constexpr std::array<std::string_view, 10> kPrefixes = {"mixamorig", "j",   "bip", "adj",  "b",
                                                        "bn",        "def", "cc",  "base", "bone"};
// Words that mark a bone no role should take (see ParsedName::excluded). "sec" is VRoid's
// J_Sec_ (hair, skirt, bust springs); "mch"/"org" are rigify's mechanism and original bones.
constexpr std::array<std::string_view, 22> kExcluding = {
    "end",    "tip",    "tips",   "nub",  "null",    "twist",     "roll", "ik",
    "fk",     "pole",   "target", "ctrl", "control", "mch",       "org",  "sec",
    "helper", "socket", "weapon", "goal", "dummy",   "corrective"};

}  // namespace

ParsedName ParseName(std::string_view name) {
  ParsedName out;
  std::vector<std::string> words = SplitWords(AfterLast(name, ":|"));
  // Side words in any position; "c" is VRoid's and Unreal's centre marker.
  std::vector<std::string> kept;
  for (std::string& w : words) {
    Side side = Side::kNone;
    if (w == "l" || w == "left") side = Side::kLeft;
    if (w == "r" || w == "right") side = Side::kRight;
    if (side != Side::kNone) {
      if (out.side != Side::kNone && out.side != side) out.excluded = true;
      out.side = side;
      continue;
    }
    if (w == "c") continue;
    kept.push_back(std::move(w));
  }
  // Leading exporter prefixes and the numbers that go with them ("mixamorig1", "Bip01"),
  // but never the last word ("b" alone stays a name).
  size_t first = 0;
  while (first + 1 < kept.size() && (In(kept[first], kPrefixes) || IsNumber(kept[first]))) ++first;
  for (size_t i = first; i < kept.size(); ++i) {
    if (In(kept[i], kExcluding)) out.excluded = true;
    if (IsNumber(kept[i])) {
      out.numbers.push_back(kept[i]);
    } else {
      out.core += kept[i];
      out.words.push_back(kept[i]);
    }
  }
  return out;
}

void DropRigWideWords(std::vector<ParsedName>* names) {
  for (const bool last : {true, false}) {
    std::map<std::string, size_t> count;
    for (const ParsedName& n : *names)
      if (n.words.size() >= 2) ++count[last ? n.words.back() : n.words.front()];
    std::string word;
    size_t best = 0;
    for (const auto& [w, c] : count)
      if (c > best) best = c, word = w;
    // At least half of all bones, and at least four of them: a small rig's names are all
    // meaningful.
    if (best < 4 || 2 * best < names->size()) continue;
    for (ParsedName& n : *names) {
      if (n.words.size() < 2 || (last ? n.words.back() : n.words.front()) != word) continue;
      if (last)
        n.words.pop_back();
      else
        n.words.erase(n.words.begin());
      n.core.clear();
      for (const std::string& w : n.words) n.core += w;
    }
  }
}

std::string MorphKey(std::string_view name) {
  std::vector<std::string> words = SplitWords(AfterLast(name, ":|."));
  // Exporter prefixes ("ARKit_", which splits as "ar", "kit"; "blendShape_", "BS_") and
  // leading numbers.
  constexpr std::array<std::string_view, 9> kMorphPrefixes = {
      "ar", "kit", "arkit", "blend", "shape", "blendshape", "blendshapes", "bs", "morph"};
  size_t first = 0;
  while (first + 1 < words.size() && (In(words[first], kMorphPrefixes) || IsNumber(words[first])))
    ++first;
  std::string core;
  std::string side;
  for (size_t i = first; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "l" || w == "left") {
      side = "left";
    } else if (w == "r" || w == "right") {
      side = "right";
    } else {
      core += w;
    }
  }
  if (core.empty()) return {};
  return core + "|" + side;
}

}  // namespace enliven::animation::names
