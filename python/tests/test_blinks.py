# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""What a user sees of a character from Python: it blinks, on its own and when asked."""

import numpy as np

from conftest import DT, FPS


def _trace(context, character, seconds, name="eyeBlinkLeft"):
    """The named weight at each frame, through bulk reads."""
    values = []
    for _ in range(int(seconds * FPS)):
        context.update(DT)
        values.append(context.read_poses([character], morphs=[name]).weights[0, 0])
    return np.array(values)


def test_a_character_blinks_on_its_own_within_ten_seconds(context, rig):
    npc = context.create_character(rig, seed=7)
    lid = _trace(context, npc, 10)
    closed = np.flatnonzero(lid > 0.5)
    assert closed.size, f"no blink in 10 s: eyeBlinkLeft peaked at {lid.max():.3f}"
    # ... and the lid opens again after it (a blink, not a closing).
    assert lid[closed[0]:].min() < 0.1


def test_a_requested_blink_closes_the_eyes_within_a_quarter_second(context, rig):
    npc = context.create_character(rig, seed=3, blink_rate_per_min=0.0)
    context.set_inputs([npc], fatigue=0.0)
    _trace(context, npc, 1)
    npc.request_blink()
    lid = _trace(context, npc, 0.5)
    assert lid[: FPS // 4].max() > 0.9
    assert lid[-1] < 0.1
