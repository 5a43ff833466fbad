# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""Finds enliven.h and libenliven.so, and loads the library with cffi in ABI mode
(ffi.dlopen: no compiler needed at run time).

Where they are looked for, first found wins:
- the header: $ENLIVEN_HEADER; the source tree this package sits in
  (bridge/include/enliven/enliven.h); <prefix>/include/enliven/enliven.h beside the library;
  the system's include folders.
- the library: $ENLIVEN_LIBRARY; <source tree>/build/bridge/libenliven.so; the system's
  search (an installed libenliven.so on the loader's path)."""

import ctypes.util
import os
from pathlib import Path

import cffi

from . import _header

_SOURCE_TREE = Path(__file__).resolve().parent.parent.parent


def _library_path():
    env = os.environ.get("ENLIVEN_LIBRARY")
    if env:
        return env
    built = _SOURCE_TREE / "build" / "bridge" / "libenliven.so"
    if built.exists():
        return str(built)
    found = ctypes.util.find_library("enliven")
    if found:
        return found
    raise OSError("libenliven.so not found: set ENLIVEN_LIBRARY to it (build it with "
                  "`cmake --build build --target enliven_shared`)")


def _header_path(library):
    env = os.environ.get("ENLIVEN_HEADER")
    candidates = [Path(env)] if env else []
    candidates.append(_SOURCE_TREE / "bridge" / "include" / "enliven" / "enliven.h")
    # An installed tree: <prefix>/lib[/<multiarch>]/libenliven.so, <prefix>/include/...
    for parent in Path(library).resolve().parents[:3]:
        candidates.append(parent / "include" / "enliven" / "enliven.h")
    candidates += [Path(p) / "enliven" / "enliven.h" for p in ("/usr/local/include", "/usr/include")]
    for candidate in candidates:
        if candidate.is_file():
            return candidate
    raise OSError("enliven.h not found: set ENLIVEN_HEADER to it")


def load():
    """Returns (ffi, lib, macros, library path, header path)."""
    library = _library_path()
    header = _header_path(library)
    declarations, macros = _header.preprocess(header.read_text(encoding="utf-8"))
    ffi = cffi.FFI()
    ffi.cdef(declarations)
    lib = ffi.dlopen(library)
    enums = {name: value for name, value in ffi.typeof("enl_emotion").relements.items()}
    return ffi, lib, _header.constants(macros, enums), library, header
