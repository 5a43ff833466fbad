#!/bin/sh
# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# The installed Enliven as a game team uses it (tests/package/CMakeLists.txt runs each step as
# a ctest test; docs/packaging.md). Everything happens under $ENL_WORK.
#   install       cmake --install into a staging prefix, moved to $ENL_WORK/prefix (so nothing
#                 may depend on where it was installed); the files a game needs are there, and
#                 no text file or run path names the build, the sources or the staging folder
#   symbols       libenliven.so exports enl_* only, and every function of the header
#   cmake VARIANT the consumer project (consumer/) built with find_package(Enliven):
#                 shared       Enliven::enliven (the shared library by default)
#                 static       Enliven::enliven_static
#                 use_static   Enliven::enliven with Enliven_USE_STATIC_LIBS=ON
#   pkgconfig VARIANT  consumer/main.c built with cc and pkg-config: shared or static
# Each built program runs (it drives the built-in character and checks that it blinks) and
# must link libenliven.so when shared and must not when static.
# Environment: ENL_WORK ENL_BUILD_DIR ENL_SOURCE_DIR ENL_LIBDIR ENL_VERSION ENL_CMAKE
#              ENL_GENERATOR ENL_CC ENL_NM ENL_READELF ENL_PKG_CONFIG, and ENL_EXPECT_TOOL=1
#              when bin/enliven must be installed
set -eu

step="$1"
variant="${2:-}"
prefix="$ENL_WORK/prefix"
libdir="$prefix/$ENL_LIBDIR"
consumer_src="$ENL_SOURCE_DIR/tests/package/consumer"

fail() {
  echo "package $step${variant:+ $variant}: FAIL: $*" >&2
  exit 1
}

# run_consumer PROGRAM shared|static: runs it, checks its version and what it links.
run_consumer() {
  out=$("$1") || fail "$1 failed: $out"
  echo "$out"
  case "$out" in
    "enliven $ENL_VERSION: "*) ;;
    *) fail "the library says '$out', the package is $ENL_VERSION" ;;
  esac
  needed=$("$ENL_READELF" -d "$1" | grep NEEDED || true)
  if [ "$2" = shared ]; then
    echo "$needed" | grep -q 'libenliven\.so' || fail "$1 does not link libenliven.so: $needed"
  else
    if echo "$needed" | grep -q 'libenliven'; then
      fail "$1 should hold the archive, but links: $needed"
    fi
  fi
}

case "$step" in
  install)
    rm -rf "$ENL_WORK"
    mkdir -p "$ENL_WORK"
    staging="$ENL_WORK/staging"
    "$ENL_CMAKE" --install "$ENL_BUILD_DIR" --prefix "$staging" > "$ENL_WORK/install.log" ||
      { cat "$ENL_WORK/install.log"; fail "cmake --install failed"; }
    mv "$staging" "$prefix"
    for f in include/enliven/enliven.h "$ENL_LIBDIR/libenliven.a" "$ENL_LIBDIR/libenliven.so" \
             "$ENL_LIBDIR/cmake/Enliven/EnlivenConfig.cmake" \
             "$ENL_LIBDIR/cmake/Enliven/EnlivenConfigVersion.cmake" \
             "$ENL_LIBDIR/pkgconfig/enliven.pc"; do
      [ -e "$prefix/$f" ] || fail "$f is not installed"
    done
    if [ -n "${ENL_EXPECT_TOOL:-}" ]; then
      [ -x "$prefix/bin/enliven" ] || fail "bin/enliven is not installed"
      "$prefix/bin/enliven" --help > /dev/null || fail "the installed enliven tool does not run"
    fi
    for dir in "$ENL_BUILD_DIR" "$ENL_SOURCE_DIR" "$staging"; do
      if grep -rlF "$dir" "$prefix/include" "$libdir/cmake" "$libdir/pkgconfig"; then
        fail "the files above name $dir"
      fi
    done
    for bin in "$libdir"/libenliven.so "$prefix"/bin/*; do
      [ -e "$bin" ] || continue
      if "$ENL_READELF" -d "$bin" | grep -E 'R(UN)?PATH'; then
        fail "$bin has a run path"
      fi
    done
    echo "installed in $prefix (staged elsewhere, then moved)"
    ;;

  symbols)
    lib="$libdir/libenliven.so"
    exported=$("$ENL_NM" -D --defined-only "$lib" | awk '{print $NF}' | sort)
    others=$(echo "$exported" | grep -v '^enl_' || true)
    [ -z "$others" ] || fail "libenliven.so exports more than enl_*:
$others"
    # Each function the header declares (ENL_API ... enl_name( on one line).
    declared=$(grep -o 'ENL_API[^(]*enl_[a-z0-9_]*(' "$prefix/include/enliven/enliven.h" |
               sed 's/.*\(enl_[a-z0-9_]*\)($/\1/' | sort -u)
    [ -n "$declared" ] || fail "no ENL_API function found in the installed header"
    missing=$(echo "$declared" | while read -r f; do
                echo "$exported" | grep -qx "$f" || echo "$f"; done)
    [ -z "$missing" ] || fail "declared in enliven.h but not exported:
$missing"
    extra=$(echo "$exported" | while read -r f; do
              echo "$declared" | grep -qx "$f" || echo "$f"; done)
    [ -z "$extra" ] || fail "exported but not in enliven.h:
$extra"
    count=$(echo "$exported" | wc -l)
    echo "libenliven.so exports $count symbols, all enl_*, one per function of enliven.h"
    ;;

  cmake)
    bdir="$ENL_WORK/cmake-$variant"
    case "$variant" in
      shared) args="" kind=shared ;;
      static) args="-DENLIVEN_TARGET=Enliven::enliven_static" kind=static ;;
      use_static) args="-DEnliven_USE_STATIC_LIBS=ON" kind=static ;;
      *) fail "unknown variant" ;;
    esac
    rm -rf "$bdir"
    # shellcheck disable=SC2086
    "$ENL_CMAKE" -S "$consumer_src" -B "$bdir" -G "$ENL_GENERATOR" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_C_COMPILER="$ENL_CC" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF $args > "$bdir.log" 2>&1 ||
      { cat "$bdir.log"; fail "configure failed"; }
    found=$(sed -n 's/^Enliven_DIR:PATH=//p' "$bdir/CMakeCache.txt")
    [ "$found" = "$libdir/cmake/Enliven" ] || fail "found Enliven in '$found', not in $prefix"
    "$ENL_CMAKE" --build "$bdir" > "$bdir/build.log" 2>&1 ||
      { cat "$bdir/build.log"; fail "build failed"; }
    run_consumer "$bdir/consumer" "$kind"
    ;;

  pkgconfig)
    PKG_CONFIG_PATH="$libdir/pkgconfig"
    export PKG_CONFIG_PATH
    v=$("$ENL_PKG_CONFIG" --modversion enliven) || fail "pkg-config does not find enliven"
    [ "$v" = "$ENL_VERSION" ] || fail "enliven.pc says $v, the project is $ENL_VERSION"
    program="$ENL_WORK/pkgconfig-$variant"
    case "$variant" in
      shared)
        flags=$("$ENL_PKG_CONFIG" --cflags --libs enliven)
        # The program finds libenliven.so where pkg-config says it is.
        flags="$flags -Wl,-rpath,$("$ENL_PKG_CONFIG" --variable=libdir enliven)"
        ;;
      static)
        flags=$("$ENL_PKG_CONFIG" --static --cflags --libs \
                --define-variable=enliven_lib=-l:libenliven.a enliven)
        ;;
      *) fail "unknown variant" ;;
    esac
    echo "cc main.c $flags"
    # shellcheck disable=SC2086
    "$ENL_CC" -std=c99 -Wall -Wextra -pedantic -Werror -O2 -o "$program" \
      "$consumer_src/main.c" $flags || fail "cc failed"
    run_consumer "$program" "$variant"
    ;;

  *)
    fail "unknown step"
    ;;
esac
