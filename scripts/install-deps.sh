#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# Installs what the build needs from Debian's packages, and only what is missing.
#   scripts/install-deps.sh runtime   # what the demo needs
#   scripts/install-deps.sh test      # plus test tools, Python's cffi/numpy/pytest, Chromium
#                                     # and the glTF validator, three.js, playwright (npm)
#   scripts/install-deps.sh viewer    # plus the live viewer's server library and three.js (npm)
#   scripts/install-deps.sh fuzz      # plus Clang 14 and its libFuzzer/sanitizer runtimes
set -euo pipefail

what="${1:-test}"
build_dir="${BUILD_DIR:-build}"

# gnuplot-nox draws `enliven plot` (the demo's plots and the plot tests); no X needed.
packages=(cmake make g++ pkg-config libglm-dev libtinygltf-dev nlohmann-json3-dev
          libpcg-cpp-dev libcli11-dev libmuparser-dev libmeshoptimizer-dev gnuplot-nox)
if [[ "$what" == "test" || "$what" == "viewer" ]]; then
  # The live viewer (demos/viewer): its HTTP server, and node/npm to install three.js.
  packages+=(libcpp-httplib-dev)
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi
if [[ "$what" == "test" ]]; then
  # gltfpack makes the EXT_meshopt_compression files the importer tests read.
  packages+=(libgtest-dev libbenchmark-dev gltfpack)
  # The Python package (python/) and its pytest suite: cffi loads libenliven.so, numpy holds
  # the poses. Debian's, for Debian's python3 (python/CMakeLists.txt picks the interpreter).
  packages+=(python3 python3-cffi python3-numpy python3-pytest)
  # Node and npm run the Khronos glTF validator; a machine that has node already keeps it.
  [[ " ${packages[*]} " == *" nodejs "* ]] || command -v node >/dev/null 2>&1 || packages+=(nodejs)
  [[ " ${packages[*]} " == *" npm "* ]] || command -v npm >/dev/null 2>&1 || packages+=(npm)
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

# Chromium runs the viewer's browser test (tests/viewer). It is asked for on its own: a
# machine where it cannot be installed still builds and tests everything else, and that
# test then skips and says why.
if [[ "$what" == "test" ]] && ! command -v chromium >/dev/null 2>&1; then
  echo "install-deps: installing chromium"
  sudo=""
  [[ $(id -u) -ne 0 ]] && command -v sudo >/dev/null 2>&1 && sudo="sudo"
  ( export DEBIAN_FRONTEND=noninteractive
    { [[ ${#missing[@]} -gt 0 ]] || $sudo apt-get update -q; } &&
      $sudo apt-get install -y -q --no-install-recommends chromium ) ||
    echo "install-deps: chromium could not be installed: the browser test will skip" >&2
fi

# npm packages go into the build folder, never into the repository, pinned.
npm_install() {  # npm_install <marker package> <package@version>...
  local tools="$build_dir/tools"
  [[ -f "$tools/node_modules/$1/package.json" ]] && return 0
  shift
  mkdir -p "$tools"
  for attempt in 1 2 3; do
    if npm install --prefix "$tools" --no-save --no-package-lock --no-audit --no-fund "$@"; then
      return 0
    fi
    sleep 5
  done
  echo "install-deps: npm could not install $*" >&2
  exit 1
}
# The viewer's page: three.js and three-vrm. The browser test: playwright-core drives the
# Debian chromium (it downloads no browser of its own), pngjs decodes its screenshots.
viewer_npm=(three@0.187.0 @pixiv/three-vrm@3.5.5)
test_npm=(playwright-core@1.65.2 pngjs@7.0.0)

if [[ "$what" == "test" || "$what" == "viewer" ]]; then
  # One npm call names them all, for either mode, so that whatever a `--no-save` install
  # into a prefix without a package.json keeps of an earlier one, every one is there.
  all_npm=(gltf-validator@2.0.0-dev.3.10 "${viewer_npm[@]}" "${test_npm[@]}")
  for marker in gltf-validator three @pixiv/three-vrm playwright-core pngjs; do
    if [[ ! -f "$build_dir/tools/node_modules/$marker/package.json" ]]; then
      npm_install "$marker" "${all_npm[@]}"
      break
    fi
  done
fi
