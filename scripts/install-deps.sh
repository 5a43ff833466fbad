#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# Installs what the build needs from Debian's packages, and only what is missing.
#   scripts/install-deps.sh runtime   # what the demo needs
#   scripts/install-deps.sh test      # plus test tools, Python's cffi/numpy/pytest and the
#                                     # glTF validator (npm)
#   scripts/install-deps.sh fuzz      # plus Clang 14 and its libFuzzer/sanitizer runtimes
set -euo pipefail

what="${1:-test}"
build_dir="${BUILD_DIR:-build}"

# gnuplot-nox draws `enliven plot` (the demo's plots and the plot tests); no X needed.
packages=(cmake make g++ pkg-config libglm-dev libtinygltf-dev nlohmann-json3-dev
          libpcg-cpp-dev libcli11-dev libmuparser-dev libmeshoptimizer-dev gnuplot-nox)
if [[ "$what" == "test" ]]; then
  # gltfpack makes the EXT_meshopt_compression files the importer tests read.
  packages+=(libgtest-dev libbenchmark-dev gltfpack)
  # The Python package (python/) and its pytest suite: cffi loads libenliven.so, numpy holds
  # the poses. Debian's, for Debian's python3 (python/CMakeLists.txt picks the interpreter).
  packages+=(python3 python3-cffi python3-numpy python3-pytest)
  # Node and npm run the Khronos glTF validator; a machine that has node already keeps it.
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi
if [[ "$what" == "fuzz" ]]; then
  # libFuzzer and the ASan/UBSan runtimes ship in libclang-rt-14-dev.
  packages+=(clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null 2>&1 || { echo "install-deps: need root (or sudo) for apt-get" >&2; exit 1; }
    sudo="sudo"
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if [[ "$what" == "test" ]]; then
  # The validator goes into the build folder, never into the repository.
  tools="$build_dir/tools"
  if [[ ! -f "$tools/node_modules/gltf-validator/package.json" ]]; then
    mkdir -p "$tools"
    for attempt in 1 2 3; do
      if npm install --prefix "$tools" --no-save --no-package-lock --no-audit --no-fund \
          gltf-validator@2.0.0-dev.3.10; then
        break
      fi
      [[ $attempt -eq 3 ]] && { echo "install-deps: npm could not install gltf-validator" >&2; exit 1; }
      sleep 5
    done
  fi
fi
