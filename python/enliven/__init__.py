# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""Enliven from Python: the game AI's state in, morph weights and bone poses out, as numpy
arrays. docs/python.md is the guide.

ffi and lib are the whole C API (cffi, ABI mode), declared from enliven.h itself; macros
holds the header's constant macros (ENL_MAX_DT, ENL_INPUT_*, ENL_*_DESC_DEFAULT)."""

from ._loaded import ffi, lib, macros, library_path, header_path
from ._errors import EnlivenError, Result
from ._character import (BONE_SPACES, CONVERSATION_MODES, EMOTIONS, LODS, STATES, Bone,
                         Character, Poses, Rig, input_state_bit)
from ._context import Context
from .scenario import Expectation, ScenarioRun, find_tool, run_scenarios

__all__ = ["BONE_SPACES", "CONVERSATION_MODES", "EMOTIONS", "LODS", "STATES", "Bone",
           "Character", "Context", "EnlivenError", "Expectation", "Poses", "Result", "Rig",
           "ScenarioRun", "ffi", "find_tool", "header_path", "input_state_bit", "lib",
           "library_path", "macros", "run_scenarios", "version"]


def version():
    """The library's version, "major.minor.patch"."""
    return ffi.string(lib.enl_version_string()).decode()
