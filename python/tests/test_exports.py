# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""The library the package loads exports enl_* only (docs/packaging.md), and exactly the
functions that the cdef, generated from enliven.h, declares."""

import os
import subprocess

import enliven
from enliven import ffi, lib


def exported_symbols(library):
    nm = os.environ.get("ENLIVEN_NM") or "nm"
    out = subprocess.run([nm, "-D", "--defined-only", library], check=True,
                         capture_output=True, text=True).stdout
    return {line.split()[-1].split("@")[0] for line in out.splitlines() if line.strip()}


def declared_functions():
    return {name for name in dir(lib)
            if not isinstance(getattr(lib, name), int)
            and ffi.typeof(getattr(lib, name)).kind == "function"}


def test_only_enl_symbols_are_exported():
    symbols = exported_symbols(enliven.library_path)
    others = sorted(s for s in symbols if not s.startswith("enl_"))
    assert not others, f"{len(others)} symbols besides enl_*: {others[:10]}"


def test_the_exports_are_the_headers_functions():
    declared = declared_functions()
    assert len(declared) > 70
    assert exported_symbols(enliven.library_path) == declared


def test_library_and_header_agree_on_the_version():
    assert lib.enl_version() == enliven.macros["ENL_VERSION"]
    assert enliven.version() == "{ENL_VERSION_MAJOR}.{ENL_VERSION_MINOR}.{ENL_VERSION_PATCH}".format(
        **enliven.macros)
