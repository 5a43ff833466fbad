# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""set_inputs over enl_set_character_inputs: the AI's state in bulk changes the face as the
single calls would, and a refused entry changes nothing."""

import numpy as np
import pytest

import enliven
from conftest import DT


def _mean_lids(context, characters, seconds):
    """Mean of (eyeBlinkLeft + eyeBlinkRight) / 2 per character over the run."""
    total = np.zeros(len(characters))
    frames = int(seconds / DT)
    for _ in range(frames):
        context.update(DT)
        w = context.read_poses(characters, morphs=["eyeBlinkLeft", "eyeBlinkRight"]).weights
        total += w.mean(axis=1)
    return total / frames


def test_fatigue_set_in_bulk_lowers_the_lids_against_a_rested_twin(context, rig):
    # Same seed: the twins differ only by what set_inputs told them. Fatigue follows over
    # about a minute (docs/mood.md), so the run is long.
    tired, rested = (context.create_character(rig, seed=11) for _ in range(2))
    context.set_inputs([tired, rested], fatigue=[1.0, 0.0])
    mean = _mean_lids(context, [tired, rested], 120)
    assert mean[0] > mean[1] + 0.1, f"tired {mean[0]:.3f}, rested {mean[1]:.3f}"


def test_joy_in_bulk_smiles_and_neutral_does_not(context, rig):
    happy, neutral = (context.create_character(rig, seed=5) for _ in range(2))
    context.set_inputs([happy, neutral], emotions={"joy": [1.0, 0.0]})
    for _ in range(120):
        context.update(DT)
    smile = context.read_poses([happy, neutral], morphs=["mouthSmileLeft"]).weights[:, 0]
    assert smile[0] > 0.3 and smile[1] < 0.05, smile


def test_a_refused_entry_raises_names_it_and_changes_nothing(context, rig):
    a, b = (context.create_character(rig, seed=1) for _ in range(2))
    with pytest.raises(enliven.EnlivenError) as error:
        context.set_inputs([a, b], pain=[0.5, 2.0])
    assert error.value.code == enliven.Result.INVALID_ARGUMENT
    assert "inputs[1].state[1] (pain) 2 is not in [0, 1]" in error.value.message
    for _ in range(60):
        context.update(DT)
    # a's pain target was not applied either: its brow stays as b's, which got nothing.
    weights = context.read_poses([a, b]).weights
    assert np.array_equal(weights[0], weights[1])


def test_target_and_clear_target_together_are_refused(context, rig):
    npc = context.create_character(rig)
    with pytest.raises(enliven.EnlivenError) as error:
        context.set_inputs([npc], target=[0, 1.6, 2], clear_target=True)
    assert error.value.code == enliven.Result.INVALID_ARGUMENT


def test_unknown_names_are_python_errors(context, rig):
    npc = context.create_character(rig)
    with pytest.raises(TypeError):
        context.set_inputs([npc], tiredness=1.0)
    with pytest.raises(ValueError):
        context.set_inputs([npc], lod="far")
