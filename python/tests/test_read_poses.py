# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""read_poses over enl_read_poses: the arrays hold what the single-character reads give,
bit for bit, in the slot order asked for."""

import numpy as np
import pytest

from conftest import DT


@pytest.fixture
def crowd(context, rig):
    npcs = [context.create_character(rig, seed=k + 1) for k in range(5)]
    context.set_inputs(npcs, emotions={"anger": 0.7}, arousal=np.linspace(-1, 1, 5),
                       target=[0.3, 1.6, 2.0])
    for _ in range(90):
        context.update(DT)
    return npcs


def _bits(a):
    return np.ascontiguousarray(a, np.float32).view(np.uint32)


@pytest.mark.parametrize("space", ["local", "offset"])
def test_bulk_read_equals_single_reads_bit_for_bit(context, crowd, space):
    poses = context.read_poses(crowd, space=space)
    n, m = poses.weights.shape
    assert m == crowd[0].rig.morph_count
    b = len(crowd[0].bone_names)
    assert poses.rotations.shape == (n, b, 4) and poses.translations.shape == (n, b, 3)
    assert poses.scales.shape == (n, b, 3)
    for k, npc in enumerate(crowd):
        assert np.array_equal(_bits(poses.weights[k]), _bits(npc.weights()))
        single, _ = npc.bone_poses(space)
        for field in ("rotations", "translations", "scales"):
            assert np.array_equal(_bits(getattr(poses, field)[k]), _bits(getattr(single, field)))


def test_the_characters_differ(context, crowd):
    weights = context.read_poses(crowd).weights
    assert not np.array_equal(weights[0], weights[4])


def test_slots_in_the_callers_order_with_missing_names_left_at_rest(context, crowd):
    names = crowd[0].morph_names
    poses = context.read_poses(crowd, morphs=["jawOpen", "notOnThisRig", "eyeBlinkLeft"],
                               bones=["neck", "noSuchBone", "head"])
    full = context.read_poses(crowd)
    assert np.array_equal(poses.weights[:, 0], full.weights[:, names.index("jawOpen")])
    assert np.array_equal(poses.weights[:, 2], full.weights[:, names.index("eyeBlinkLeft")])
    assert np.all(poses.weights[:, 1] == 0)
    assert np.all(poses.rotations[:, 1] == [0, 0, 0, 1])
    head = [b for b in crowd[0].rig.bones if b.role == "head"][0]
    assert np.array_equal(poses.rotations[:, 2], full.rotations[:, head.driven_index])
    # A turning head: unit quaternions, and not the identity.
    assert np.allclose(np.linalg.norm(poses.rotations[:, 2], axis=1), 1, atol=1e-5)
    assert np.all(np.abs(poses.rotations[:, 2, 3]) < 1)


def test_weights_stay_in_0_1(context, crowd):
    weights = context.read_poses(crowd).weights
    assert weights.dtype == np.float32
    assert np.all((weights >= 0) & (weights <= 1))


def test_serials_skip_the_poses_that_did_not_change(context, crowd):
    serials = np.zeros(len(crowd), np.uint32)
    poses = context.read_poses(crowd, serials=serials)
    assert poses.dirty.all() and (serials != 0).all()
    context.set_inputs(crowd, lod=["full", "off_screen", "full", "off_screen", "full"])
    context.update(DT)
    context.read_poses(crowd, serials=serials, out=poses)  # the lod change is a new pose
    poses.weights[1] = 42.0  # the engine's own value in a row the next read must skip
    context.update(DT)
    again = context.read_poses(crowd, serials=serials, out=poses)
    assert again is poses
    assert poses.dirty.tolist() == [True, False, True, False, True]
    assert np.all(poses.weights[1] == 42.0)
    assert np.array_equal(poses.weights[2], crowd[2].weights())


def test_out_arrays_of_the_wrong_shape_are_refused(context, crowd):
    poses = context.read_poses(crowd[:2])
    with pytest.raises(ValueError):
        context.read_poses(crowd, out=poses)
    with pytest.raises(ValueError):
        context.read_poses(crowd, serials=np.zeros(len(crowd), np.int64))
