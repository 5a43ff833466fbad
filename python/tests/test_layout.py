# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""cffi's view of enliven.h against the C compiler's (layout_probe.c, built by CMake): every
struct's size, the offsets of the fields the wrapper uses, and the macros' values, including
ENL_INPUT_STATE_BIT, which the wrapper re-states as input_state_bit()."""

import os
import subprocess

import numpy as np
import pytest

import enliven
from enliven import ffi


@pytest.fixture(scope="module")
def probe():
    path = os.environ.get("ENLIVEN_LAYOUT_PROBE")
    if not path:
        pytest.skip("ENLIVEN_LAYOUT_PROBE not set (ctest sets it)")
    lines = subprocess.run([path], check=True, capture_output=True, text=True).stdout
    return [line.split() for line in lines.splitlines()]


def test_struct_sizes_match_the_compiler(probe):
    sizes = {name: int(v) for kind, name, v in (l for l in probe if l[0] == "sizeof")}
    assert {name: ffi.sizeof(name) for name in sizes} == sizes
    # Every struct the header declares with a body is probed (the opaque ones have no size).
    typedefs = ffi.list_types()[0]
    structs = {t for t in typedefs if ffi.typeof(t).kind == "struct"
               and ffi.typeof(t).fields is not None}
    assert structs == set(sizes)


def test_field_offsets_match_the_compiler(probe):
    offsets = {(t, f): int(v) for kind, t, f, v in (l for l in probe if l[0] == "offsetof")}
    assert len(offsets) > 40
    assert {key: ffi.offsetof(*key) for key in offsets} == offsets


def test_macro_values_match_the_compiler(probe):
    for kind, name, value in (l for l in probe if l[0] == "macro"):
        assert np.float32(enliven.macros[name]) == np.float32(float(value)), name


def test_the_restated_state_bit_matches_the_compiler(probe):
    bits = [(int(s), int(v)) for kind, s, v in (l for l in probe if l[0] == "state_bit")]
    assert len(bits) == len(enliven.STATES) == 5
    for state, value in bits:
        assert enliven.input_state_bit(state) == value


def test_desc_defaults_match_the_compiler(probe):
    defaults = {}
    for kind, name, index, value in (l for l in probe if l[0] == "default"):
        defaults.setdefault(name, []).append(np.float32(float(value)))
    assert set(defaults) == {"ENL_AFFECT_DESC_DEFAULT", "ENL_GAZE_DESC_DEFAULT"}
    for name, values in defaults.items():
        assert [np.float32(v) for v in enliven.macros[name]] == values, name


def test_every_macro_with_a_value_is_known():
    # ENL_API and the include guard are empty; ENL_INPUT_STATE_BIT takes an argument.
    from enliven import _header
    _, macros = _header.preprocess(enliven.header_path.read_text())
    valued = {name for name, body in macros.items() if body}
    assert valued == set(enliven.macros)
