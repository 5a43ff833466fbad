// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// tinygltf's parser, compiled into the fuzz targets with the fuzz build's instrumentation
// (coverage and sanitizers). Debian's libtinygltf.so is still linked by the animation
// library; the executable's own definitions take precedence over the shared library's, so
// the importer runs this instrumented copy. Images are never decoded (the importer skips
// them), hence no stb_image.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
