// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Derived variants of a third-party model that the real-rig tests make for themselves, so
// that one file also stands for the ways the same character arrives from other tools: an
// armature scaled as Mixamo exports it (0.01 or 100), a model facing -Z, and a meshopt-
// compressed file from gltfpack. Each variant is written to ENLIVEN_TEST_OUTPUT_DIR/variants
// and keeps every joint's world position (the scaled ones) or mirrors it (facing -Z).
//
// Offline test code: it parses the file's JSON with nlohmann-json inside the .cpp.

#include <filesystem>
#include <glm/mat4x4.hpp>
#include <set>
#include <string>
#include <vector>

namespace enliven::test {

/// Folder the variants are written to (created on first use).
std::filesystem::path VariantOutputDir();

/// Inserts a root node "Armature" with uniform scale `s` above the default scene's root
/// nodes and compensates below it, so that the model looks and binds as before: every
/// node's translation (and every translation channel of every animation) is divided by
/// `s`, every skin's inverse bind matrices become S^-1 * IBM for the joints that carry the
/// new scale, and every mesh node without a skin has its scale (and scale channels)
/// multiplied by 1/s (its subtree then no longer carries s). Nodes given as `matrix` are
/// converted to TRS. Inverse bind matrices and animation samples are rewritten in place in
/// their buffers. A .glb/.vrm is written as a .glb; a .gltf as a .gltf whose buffers are
/// written next to it and whose relative image files are copied there.
/// @param s  > 0 and finite.
/// @param out_name file name inside VariantOutputDir(), e.g. "robot_s0.01.glb" (for a .gltf
///   input the extension becomes .gltf).
/// @return the written path, or "" with `*error` saying why (a sparse inverse-bind accessor,
///   a missing one, a joint below a rigid mesh node... are refused, not guessed).
std::string MakeScaledVariant(const std::filesystem::path& in, float s, const std::string& out_name,
                              std::string* error);

/// Inserts a root node "FacingBack" rotated 180 degrees about +Y above the default scene's
/// root nodes: every node's world position (x, y, z) becomes (-x, y, -z).
std::string MakeFacingBackVariant(const std::filesystem::path& in, const std::string& out_name,
                                  std::string* error);

/// The gltfpack executable: the environment variable ENLIVEN_GLTFPACK, else the one CMake
/// found (ENLIVEN_GLTFPACK_DEFAULT); "" when neither (the caller skips).
std::string GltfpackExecutable();

/// Runs `gltfpack -i IN -o OUT <options>` (e.g. "-cc" or "-cc -kn") through std::system.
/// gltfpack chooses the format by extension, so a .vrm is first copied to a .glb name.
/// @return the written path, or "" with `*error` (including when gltfpack is not found).
std::string MakeGltfpackVariant(const std::filesystem::path& in, const std::string& options,
                                const std::string& out_name, std::string* error);

/// One node of a file's default scene at rest, read from the JSON alone (so it works on
/// files the importer refuses, such as meshopt-compressed ones).
struct NodeRest {
  int index = -1;           ///< Node index in the file.
  std::string name;         ///< As in the file, maybe empty.
  int parent = -1;          ///< Node index of the parent, -1 for a scene root.
  glm::mat4 world{1.0f};    ///< Model (scene) space rest matrix.
  bool rigid_mesh = false;  ///< Has a mesh and no skin (drawn with `world` as it is).
};

/// Every node reachable from the default scene (scene 0 when none is named), parents first.
/// @return false with `*error` when the file cannot be read or has no scene.
bool ReadSceneNodeRests(const std::filesystem::path& path, std::vector<NodeRest>* out,
                        std::string* error);

/// For every skin, joint by joint: the joint's rest world matrix times its inverse bind matrix,
/// i.e. what skinning applies to a bind-pose vertex (the skinned mesh node's own transform is
/// ignored, glTF 2.0 section 3.7.3.3). A missing accessor means identities.
/// @return false with `*error` when the file cannot be read, or an accessor is sparse.
bool ReadSkinningMatrices(const std::filesystem::path& path,
                          std::vector<std::vector<glm::mat4>>* out, std::string* error);

/// The joints (node indices) of every skin, from the JSON alone.
bool ReadSkinJoints(const std::filesystem::path& path, std::vector<std::vector<int>>* out,
                    std::string* error);

/// One animation channel's sampled values (the sampler output, all keys; for CUBICSPLINE the
/// in-tangent, value, out-tangent triples as stored).
struct ChannelSamples {
  int animation = -1;
  int node = -1;
  std::string path;           ///< "translation", "rotation", "scale" or "weights".
  size_t components = 0;      ///< Floats per element.
  std::vector<float> values;  ///< Element after element.
};

/// Every channel of every animation that targets a node, with its output samples (FLOAT
/// outputs only; others are left out).
/// @return false with `*error` when the file cannot be read or an output is sparse/compressed.
bool ReadAnimationChannels(const std::filesystem::path& path, std::vector<ChannelSamples>* out,
                           std::string* error);

/// The Khronos glTF Validator's verdict on one file, through tests/tools/validate_gltf.mjs.
struct ValidatorReport {
  bool ran = false;  ///< False when node or the validator is not configured, or it failed to run.
  int num_errors = -1;  ///< From the summary line.
  std::string output;   ///< The script's output (the summary and one line per error).
};

/// Runs the validator on `path`. The environment variables ENLIVEN_NODE, ENLIVEN_GLTF_VALIDATOR
/// and ENLIVEN_GLTF_VALIDATOR_MODULES win over what CMake found; `ran` is false when node or
/// the script is not configured.
ValidatorReport RunGltfValidator(const std::filesystem::path& path);

/// The distinct error codes of a report ("ACCESSOR_WEIGHTS_NON_NORMALIZED", ...).
std::set<std::string> ErrorCodes(const ValidatorReport& report);

}  // namespace enliven::test
