# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""docs/python.md's example, taken from the page and run as a user would, from the source
tree: so the page cannot show code that does not work."""

import os
import re
import subprocess
import sys

import pytest

import enliven


def test_the_example_in_docs_python_md_runs(source_dir):
    try:
        enliven.find_tool()  # the example ends with a scenario run
    except FileNotFoundError:
        if os.environ.get("ENLIVEN_TOOL") == "":
            pytest.skip("this build has no enliven tool (ENLIVEN_BUILD_TOOLS=OFF)")
        raise
    page = (source_dir / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", page, re.S)
    assert len(blocks) == 1
    done = subprocess.run([sys.executable, "-c", blocks[0]], cwd=source_dir,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "mean eyelid closure:" in done.stdout
    assert "INVALID_ARGUMENT - enl_context_update: dt -1" in done.stdout
    assert "6 passed, 0 failed" in done.stdout
