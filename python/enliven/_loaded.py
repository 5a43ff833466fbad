# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""The one loaded library of the process: ffi, lib, the header's macro constants and where
the library and header were found (_native.py says how)."""

from . import _native

ffi, lib, macros, library_path, header_path = _native.load()
