# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""Failures raise EnlivenError with the enl_result and enl_last_error()'s text."""

import pytest

import enliven


def test_result_codes_are_the_headers():
    assert enliven.Result.OK == 0
    assert enliven.Result.INVALID_HANDLE == enliven.lib.ENL_ERROR_INVALID_HANDLE
    assert enliven.Result.BUFFER_TOO_SMALL == enliven.lib.ENL_ERROR_BUFFER_TOO_SMALL


def test_a_destroyed_character_raises_invalid_handle(context, rig):
    npc = context.create_character(rig)
    npc.destroy()
    with pytest.raises(enliven.EnlivenError) as error:
        npc.weights()
    assert error.value.code == enliven.Result.INVALID_HANDLE
    assert error.value.function == "enl_character_get_morph_weights"
    assert "enl_character_get_morph_weights" in error.value.message
    with pytest.raises(enliven.EnlivenError) as error:
        context.read_poses([npc])
    assert error.value.code == enliven.Result.INVALID_HANDLE
    assert "invalid handle" in str(error.value)


def test_a_destroyed_character_in_bulk_inputs_raises_invalid_handle(context, rig):
    alive, gone = context.create_character(rig), context.create_character(rig)
    gone.destroy()
    with pytest.raises(enliven.EnlivenError) as error:
        context.set_inputs([alive, gone], fatigue=0.5)
    assert error.value.code == enliven.Result.INVALID_HANDLE


def test_a_bad_dt_raises_invalid_argument(context):
    with pytest.raises(enliven.EnlivenError) as error:
        context.update(-1.0)
    assert error.value.code == enliven.Result.INVALID_ARGUMENT
    assert "dt" in error.value.message


def test_a_missing_model_raises_io(context, tmp_path):
    with pytest.raises(enliven.EnlivenError) as error:
        context.load_rig(tmp_path / "missing.glb")
    assert error.value.code == enliven.Result.IO


def test_a_closed_context_is_refused_before_the_library_sees_it(rig):
    context = rig.context
    npc = context.create_character(rig)
    context.close()
    with pytest.raises(ValueError):
        npc.weights()
    with pytest.raises(ValueError):
        context.update(0.1)
