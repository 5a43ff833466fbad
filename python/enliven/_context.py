# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""Context over the C API: create rigs and characters, set the AI's state in bulk
(enl_set_character_inputs), update, read poses in bulk (enl_read_poses) as numpy arrays."""

import numpy as np

from ._character import (BONE_SPACES, CONVERSATION_MODES, EMOTIONS, LODS, STATES, Character,
                         Poses, Rig, _choice, input_state_bit)
from ._errors import check
from ._loaded import ffi, lib, macros


class Context:
    """An enl_context: owns rigs, characters and the channel maps of read_poses. Close it
    (or use `with`) to free it; its objects are invalid after."""

    def __init__(self, max_characters=0, max_rigs=0):
        desc = ffi.new("enl_context_desc*", {"max_characters": max_characters,
                                             "max_rigs": max_rigs})
        out = ffi.new("enl_context**")
        check(lib.enl_context_create(desc, out), "enl_context_create")
        self._context = out[0]
        self._maps = {}  # (rig id, morph slots, bone slots) -> enl_channel_map
        self._slots = {}  # (rig id, morph names, bone names) -> (morph slots, bone slots)

    @property
    def _ptr(self):
        if self._context is None:
            raise ValueError("the context is closed")
        return self._context

    def close(self):
        if getattr(self, "_context", None) is not None:
            lib.enl_context_destroy(self._context)  # frees its maps, rigs and characters
            self._context = None

    __del__ = close

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def builtin_rig(self):
        out = ffi.new("enl_rig*")
        check(lib.enl_rig_create_builtin(self._ptr, out), "enl_rig_create_builtin")
        return Rig(self, out)

    def load_rig(self, path, mapping_path=None):
        """A rig from a .gltf, .glb or .vrm file, with an optional mapping file."""
        keep = [ffi.new("char[]", str(p).encode()) for p in (path, mapping_path) if p]
        desc = ffi.new("enl_rig_desc*")
        desc.path = keep[0]
        if mapping_path:
            desc.mapping_path = keep[1]
        out = ffi.new("enl_rig*")
        check(lib.enl_rig_create(self._ptr, desc, out, ffi.NULL), "enl_rig_create")
        return Rig(self, out)

    def create_character(self, rig, seed=0, blink_rate_per_min=0.0):
        """seed 0: derived from the context's creation count; blink rate 0: 15 per minute."""
        desc = ffi.new("enl_character_desc*", {"rig": rig.handle, "seed": seed,
                                               "blink_rate_per_min": blink_rate_per_min})
        out = ffi.new("enl_character*")
        check(lib.enl_character_create(self._ptr, desc, out), "enl_character_create")
        return Character(self, rig, out)

    def update(self, dt):
        """Advances every character by dt seconds (0..ENL_MAX_DT)."""
        check(lib.enl_context_update(self._ptr, dt), "enl_context_update")

    def set_inputs(self, characters, *, emotions=None, target=None, clear_target=False,
                   conversation=None, lod=None, **states):
        """What the AI decided for many characters, in one enl_set_character_inputs call.
        Each value is one for all or one per character: states by name (fatigue=, pain=,
        pleasure=, arousal=, dominance=); emotions a {name: intensity} dict (the names left
        out are set to 0, as the call sets all eight) or an (N, 8) array; target a world
        point (3,) or (N, 3); clear_target; conversation and lod by name or value. Nothing
        changes when any entry is refused (EnlivenError names it)."""
        n = len(characters)
        inputs = ffi.new("enl_character_input[]", max(n, 1))
        column = lambda v: np.broadcast_to(np.asarray(v, np.float32), (n,))
        for name, value in states.items():
            if name not in STATES:
                raise TypeError(f"unknown state {name!r}; one of {sorted(STATES)}")
            values, s = column(value), STATES[name]
            for k in range(n):
                inputs[k].state[s] = float(values[k])
                inputs[k].flags |= input_state_bit(s)
        if emotions is not None:
            if isinstance(emotions, dict):
                table = np.zeros((n, len(EMOTIONS)), np.float32)
                for name, value in emotions.items():
                    table[:, _choice(name, EMOTIONS, "emotion")] = column(value)
            else:
                table = np.broadcast_to(np.asarray(emotions, np.float32), (n, len(EMOTIONS)))
            for k in range(n):
                inputs[k].emotion = [float(v) for v in table[k]]
                inputs[k].flags |= macros["ENL_INPUT_EMOTIONS"]
        if target is not None:
            points = np.broadcast_to(np.asarray(target, np.float32), (n, 3))
            for k in range(n):
                inputs[k].target = [float(v) for v in points[k]]
                inputs[k].flags |= macros["ENL_INPUT_TARGET"]
        if clear_target:  # with target too, the call refuses it (as it should)
            for k in range(n):
                inputs[k].flags |= macros["ENL_INPUT_CLEAR_TARGET"]
        for value, names, field, flag in ((conversation, CONVERSATION_MODES,
                                           "conversation_mode", "ENL_INPUT_CONVERSATION"),
                                          (lod, LODS, "lod", "ENL_INPUT_LOD")):
            if value is None:
                continue
            values = [value] * n if isinstance(value, (str, int)) else list(value)
            for k in range(n):
                setattr(inputs[k], field, _choice(values[k], names, field))
                inputs[k].flags |= macros[flag]
        for k, character in enumerate(characters):
            inputs[k].character = character.handle
        check(lib.enl_set_character_inputs(self._ptr, inputs, n), "enl_set_character_inputs")

    def _map(self, rig, morph_slots, bone_slots):
        key = (rig.handle.id, morph_slots, bone_slots)
        if key not in self._maps:
            morphs = ffi.new("int32_t[]", list(morph_slots) or [0])
            bones = ffi.new("int32_t[]", list(bone_slots) or [0])
            desc = ffi.new("enl_channel_map_desc*", {
                "rig": rig.handle, "morphs": morphs, "morph_count": len(morph_slots),
                "bones": bones, "bone_count": len(bone_slots)})
            out = ffi.new("enl_channel_map*")
            check(lib.enl_channel_map_create(self._ptr, desc, out), "enl_channel_map_create")
            self._maps[key] = out  # owns the handle's memory
        return self._maps[key][0]

    @staticmethod
    def _resolve(character, morphs, bones):
        """The channel map's rig indices for slot names (-1 where the rig has none)."""
        rig = character.rig
        rig_bones = rig.bones
        if morphs is None:
            morph_slots = tuple(range(rig.morph_count))
        else:
            index = {name: i for i, name in enumerate(character.morph_names)}
            morph_slots = tuple(index.get(name, -1) for name in morphs)
        if bones is None:
            driven = sorted((b for b in rig_bones if b.driven_index >= 0),
                            key=lambda b: b.driven_index)
            bone_slots = tuple(b.index for b in driven)
        else:
            index = {b.name: b.index for b in rig_bones}
            index.update({b.role: b.index for b in rig_bones if b.role})
            bone_slots = tuple(index.get(name, -1) for name in bones)
        return morph_slots, bone_slots

    def read_poses(self, characters, morphs=None, bones=None, space="local", *, out=None,
                   serials=None):
        """Every character's pose in one enl_read_poses call, as a Poses of numpy arrays.
        The characters share one rig. morphs: names of the morph slots, in your order
        (None: the rig's morphs in rig order); bones: names or roles of the bone slots (None:
        the driven bones, in Character.bone_names order). A slot the rig lacks keeps weight
        0 and the identity transform. space: "local" or "offset".

        To skip the characters whose pose has not changed since the last read (as an engine
        uploads only what changed): serials, a uint32 array of N zeros at first, kept from
        read to read, and out, the Poses of the previous read of the same characters and
        slots. The rows of changed poses are written into out, the others left as they are;
        out is returned, its dirty saying which rows were written."""
        n = len(characters)
        if n == 0:
            raise ValueError("read_poses needs at least one character")
        rig = characters[0].rig
        key = (rig.handle.id, morphs if morphs is None else tuple(morphs),
               bones if bones is None else tuple(bones))
        if key not in self._slots:
            self._slots[key] = self._resolve(characters[0], morphs, bones)
        morph_slots, bone_slots = self._slots[key]
        m, b = len(morph_slots), len(bone_slots)
        if out is None:
            poses = Poses(np.zeros((n, m), np.float32),
                          np.tile(np.array([0, 0, 0, 1], np.float32), (n, b, 1)),
                          np.zeros((n, b, 3), np.float32), np.ones((n, b, 3), np.float32),
                          np.zeros(n, bool))
        else:
            poses = out
            for field, shape in (("weights", (n, m)), ("rotations", (n, b, 4)),
                                 ("translations", (n, b, 3)), ("scales", (n, b, 3))):
                _check_array(getattr(out, field), shape, np.float32, f"out.{field}")
            _check_array(out.dirty, (n,), bool, "out.dirty")
        if serials is not None:
            _check_array(serials, (n,), np.uint32, "serials")
        handles = ffi.new("enl_character[]", [c.handle for c in characters])
        buffer = lambda a: ffi.from_buffer("float[]", a) if a.size else ffi.NULL
        read = ffi.new("enl_pose_read*", {
            "characters": handles, "count": n, "map": self._map(rig, morph_slots, bone_slots),
            "space": _choice(space, BONE_SPACES, "bone space"),
            "weights": buffer(poses.weights), "weight_stride": m,
            "rotations": buffer(poses.rotations), "rotation_stride": 4 * b,
            "translations": buffer(poses.translations), "translation_stride": 3 * b,
            "scales": buffer(poses.scales), "scale_stride": 3 * b})
        dirty = np.zeros(n, np.uint8)
        if serials is not None:
            read.serials = ffi.from_buffer("uint32_t[]", serials)
            read.dirty = ffi.from_buffer("uint8_t[]", dirty)
        check(lib.enl_read_poses(self._ptr, read), "enl_read_poses")
        poses.dirty[:] = dirty.astype(bool) if serials is not None else True
        return poses


def _check_array(a, shape, dtype, name):
    """The library writes through the array's buffer: it must be exactly what it expects."""
    if not (isinstance(a, np.ndarray) and a.shape == shape and a.dtype == dtype
            and a.flags.c_contiguous and a.flags.writeable):
        raise ValueError(f"{name} must be a writable C-contiguous {np.dtype(dtype).name} "
                         f"array of shape {shape}")
