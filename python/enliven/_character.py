# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""Rigs and characters, the header's enums by name, and the Poses of a read."""

from collections import namedtuple

import numpy as np

from ._errors import check
from ._loaded import ffi, lib


def _enum(c_type, prefix):
    """{lower-case name: value} of a header enum, e.g. enl_lod -> {"full": 0, ...}."""
    return {name.removeprefix(prefix).lower(): value
            for name, value in ffi.typeof(c_type).relements.items()
            if not name.endswith("_COUNT")}


STATES = _enum("enl_state", "ENL_STATE_")                    # fatigue, pain, pleasure, ...
EMOTIONS = _enum("enl_emotion", "ENL_EMOTION_")              # joy, sadness, ...
CONVERSATION_MODES = _enum("enl_conversation_mode", "ENL_CONVERSATION_")  # idle, ...
LODS = _enum("enl_lod", "ENL_LOD_")                          # full, ..., off_screen
BONE_SPACES = _enum("enl_bone_space", "ENL_BONE_SPACE_")     # local, offset


def input_state_bit(state):
    """ENL_INPUT_STATE_BIT(s), the header's one function-like macro (the layout test checks
    it against the C compiler's)."""
    return 1 << state


Bone = namedtuple("Bone", "index name role parent driven_index translation rotation scale")
Poses = namedtuple("Poses", "weights rotations translations scales dirty")
Poses.__doc__ = """One bulk read: weights (N, M) in [0, 1]; rotations (N, B, 4) unit
quaternions x, y, z, w in parent space; translations (N, B, 3) metres, parent space;
scales (N, B, 3). Row k is characters[k]; float32, the library's own values bit for bit.
dirty (N,) bool: row k was written by this read (all True unless serials skipped some)."""


def _choice(value, names, what):
    if isinstance(value, str):
        if value.lower() not in names:
            raise ValueError(f"unknown {what} {value!r}; one of {sorted(names)}")
        return names[value.lower()]
    return int(value)


class Rig:
    """A rig of a context: the built-in character or a glTF/VRM file."""

    def __init__(self, context, out):
        self.context = context
        self._owner = out  # the memory `handle` views
        self.handle = handle = out[0]
        morphs = ffi.new("uint32_t*")
        bones = ffi.new("uint32_t*")
        check(lib.enl_rig_get_counts(context._ptr, handle, morphs, bones), "enl_rig_get_counts")
        self.morph_count = morphs[0]
        self.bone_count = bones[0]
        self._bones = None

    @property
    def bones(self):
        """Every bone of the rig in rig order (enl_rig_get_bone), with its rest transform.
        Read once: a rig does not change."""
        if self._bones is None:
            self._bones = self._read_bones()
        return self._bones

    def _read_bones(self):
        out = ffi.new("enl_rig_bone*")
        result = []
        for i in range(self.bone_count):
            check(lib.enl_rig_get_bone(self.context._ptr, self.handle, i, out), "enl_rig_get_bone")
            result.append(Bone(i, ffi.string(out.name).decode(), ffi.string(out.role).decode(),
                               out.parent, out.driven_index, tuple(out.translation),
                               tuple(out.rotation), tuple(out.scale)))
        return result

    def destroy(self):
        check(lib.enl_rig_destroy(self.context._ptr, self.handle), "enl_rig_destroy")


class Character:
    """One living character on a rig. `handle` is its enl_character."""

    def __init__(self, context, rig, out):
        self.context = context
        self.rig = rig
        self._owner = out  # the memory `handle` views
        self.handle = out[0]

    def _names(self, count_fn, name_fn):
        ctx = self.context._ptr
        n = ffi.new("uint32_t*")
        check(getattr(lib, count_fn)(ctx, self.handle, n), count_fn)
        name = ffi.new("const char**")
        names = []
        for i in range(n[0]):
            check(getattr(lib, name_fn)(ctx, self.handle, i, name), name_fn)
            names.append(ffi.string(name[0]).decode())
        return names

    @property
    def morph_names(self):
        """The rig's morph targets, in the order of weights()."""
        return self._names("enl_character_get_morph_count", "enl_character_get_morph_name")

    @property
    def bone_names(self):
        """The driven bones, in the order of bone_poses()."""
        return self._names("enl_character_get_bone_count", "enl_character_get_bone_name")

    def weights(self):
        """The pose's morph weights, one per rig morph (enl_character_get_morph_weights)."""
        out = np.zeros(self.rig.morph_count, np.float32)
        check(lib.enl_character_get_morph_weights(self.context._ptr, self.handle,
                                                  ffi.from_buffer("float[]", out), out.size),
              "enl_character_get_morph_weights")
        return out

    def bone_poses(self, space="local"):
        """The driven bones' poses (enl_character_get_bone_poses) as a Poses without
        weights, plus their rig bone indices: (Poses, indices)."""
        n = len(self.bone_names)
        poses = ffi.new("enl_bone_pose[]", max(n, 1))
        check(lib.enl_character_get_bone_poses(self.context._ptr, self.handle,
                                               _choice(space, BONE_SPACES, "bone space"),
                                               poses, n), "enl_character_get_bone_poses")
        raw = [poses[i] for i in range(n)]
        as_array = lambda field, width: np.array([list(getattr(p, field)) for p in raw],
                                                 np.float32).reshape(n, width)
        return (Poses(None, as_array("rotation", 4), as_array("translation", 3),
                      as_array("scale", 3), None),
                [p.bone_index for p in raw])

    @property
    def time(self):
        """Seconds this character has lived."""
        out = ffi.new("double*")
        check(lib.enl_character_get_time(self.context._ptr, self.handle, out),
              "enl_character_get_time")
        return out[0]

    def request_blink(self):
        check(lib.enl_character_request_blink(self.context._ptr, self.handle),
              "enl_character_request_blink")

    def destroy(self):
        check(lib.enl_character_destroy(self.context._ptr, self.handle), "enl_character_destroy")
