# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""ctest's entry to the suite (python/CMakeLists.txt): exit 77, which ctest counts as
skipped, only when cffi, numpy or pytest cannot be imported; otherwise pytest's own exit
code (5, no test collected, is a failure like any other non-zero code)."""

import sys

missing = []
for module in ("cffi", "numpy", "pytest"):
    try:
        __import__(module)
    except ImportError:
        missing.append(module)
if missing:
    print(f"python.pytest: skipped: {sys.executable} cannot import {', '.join(missing)} "
          "(scripts/install-deps.sh test installs python3-cffi, python3-numpy, python3-pytest)")
    sys.exit(77)

import pytest  # noqa: E402  (only once it is known to be there)

sys.exit(pytest.main(sys.argv[1:]))
