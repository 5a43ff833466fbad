# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""A rig from a file (RobotExpressive, of the third-party assets): its driven bones are a
few of many, not in rig order, so the default channel map must follow the driven order.
Skips without ENLIVEN_ASSETS_DIR (tests/CMakeLists.txt's assets folder)."""

import os
from pathlib import Path

import numpy as np
import pytest

from conftest import DT

ROBOT = "RobotExpressive/RobotExpressive.glb"


@pytest.fixture
def robot(context):
    assets = os.environ.get("ENLIVEN_ASSETS_DIR")
    if not assets:
        pytest.skip("ENLIVEN_ASSETS_DIR not set: no third-party models")
    return context.load_rig(Path(assets) / ROBOT)


def test_bulk_read_on_a_file_rig_equals_single_reads_bit_for_bit(context, robot):
    npcs = [context.create_character(robot, seed=k + 1) for k in range(3)]
    driven = [b for b in robot.bones if b.driven_index >= 0]
    assert 0 < len(driven) < robot.bone_count
    context.set_inputs(npcs, emotions={"anger": [0.0, 0.5, 1.0]}, target=[0.5, 1.5, 2.0])
    for _ in range(60):
        context.update(DT)
    poses = context.read_poses(npcs)
    for k, npc in enumerate(npcs):
        single, indices = npc.bone_poses()
        assert indices == [b.index for b in sorted(driven, key=lambda b: b.driven_index)]
        assert np.array_equal(poses.weights[k], npc.weights())
        assert np.array_equal(poses.rotations[k], single.rotations)
        assert np.array_equal(poses.translations[k], single.translations)
    # Anger shows on the robot's own "Angry" morph, more for the angrier.
    angry = npcs[0].morph_names.index("Angry")
    assert poses.weights[0, angry] < poses.weights[2, angry]
