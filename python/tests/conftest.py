# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""Fixtures: a fresh context per test with the built-in rig. The library, header, tool and
layout probe come from the environment python/CMakeLists.txt sets (ENLIVEN_LIBRARY, ...)."""

import os
from pathlib import Path

import pytest

import enliven

FPS = 60
DT = 1.0 / FPS


@pytest.fixture
def context():
    with enliven.Context() as ctx:
        yield ctx


@pytest.fixture
def rig(context):
    return context.builtin_rig()


@pytest.fixture
def source_dir():
    return Path(os.environ.get("ENLIVEN_SOURCE_DIR", Path(__file__).resolve().parents[2]))
