# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""The scenario runner from Python. The scenario library is C++ and stays out of
libenliven.so (which exports enl_* only), so this runs the `enliven scenario` command
(docs/cli.md) and reads what it prints: one PASS/FAIL line per expectation, then
"N passed, N failed[, N skipped]". Exit 0 all passed, 1 a failure (or a file that does not
load: its message is on stderr), 77 every file needed ${ENLIVEN_ASSETS} and none was given."""

import os
import re
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

_SOURCE_TREE = Path(__file__).resolve().parent.parent.parent
_SUMMARY = re.compile(r"^(\d+) passed, (\d+) failed(?:, (\d+) skipped)?$")
_EXPECTATION = re.compile(r"^  (PASS|FAIL) (.*)$")
EXIT_SKIPPED = 77


@dataclass
class Expectation:
    file: str      # the scenario file it belongs to
    passed: bool
    text: str      # what the runner printed after PASS/FAIL: measured and expected values


@dataclass
class ScenarioRun:
    returncode: int
    passed: int = 0
    failed: int = 0     # failed expectations, plus files that did not load or run
    skipped: int = 0    # files that needed assets
    expectations: list = field(default_factory=list)
    stdout: str = ""
    stderr: str = ""

    @property
    def ok(self):
        """Every expectation of every file passed (the runner exited 0)."""
        return self.returncode == 0

    @property
    def all_skipped(self):
        return self.returncode == EXIT_SKIPPED


def find_tool(tool=None):
    """The `enliven` program: `tool`, else $ENLIVEN_TOOL, else <source tree>/build/bridge/
    enliven, else `enliven` on PATH."""
    candidates = [tool, os.environ.get("ENLIVEN_TOOL"),
                  _SOURCE_TREE / "build" / "bridge" / "enliven", shutil.which("enliven")]
    for candidate in candidates:
        if candidate and Path(candidate).is_file() and os.access(candidate, os.X_OK):
            return str(candidate)
    raise FileNotFoundError("the enliven command line was not found: pass tool=, set "
                            "ENLIVEN_TOOL, or build the enliven_cli target")


def run_scenarios(files, assets=None, tool=None, timeout=None):
    """Runs scenario files with `enliven scenario` and returns a ScenarioRun. `assets` is the
    folder ${ENLIVEN_ASSETS} stands for (default: the tool's, $ENLIVEN_ASSETS_DIR)."""
    files = [str(f) for f in ([files] if isinstance(files, (str, os.PathLike)) else files)]
    command = [find_tool(tool), "scenario", *files]
    if assets:
        command += ["--assets", str(assets)]
    done = subprocess.run(command, capture_output=True, text=True, timeout=timeout, check=False)
    run = ScenarioRun(done.returncode, stdout=done.stdout, stderr=done.stderr)
    current = None
    summary = None
    for line in done.stdout.splitlines():
        expectation = _EXPECTATION.match(line)
        if expectation:
            run.expectations.append(Expectation(current, expectation.group(1) == "PASS",
                                                expectation.group(2)))
            continue
        summary = _SUMMARY.match(line) or summary
        for f in files:
            if line.startswith(f + ": "):
                current = f
    if summary is None:
        raise RuntimeError(f"`{' '.join(command)}` printed no summary (exit "
                           f"{done.returncode}): {done.stderr.strip()}")
    run.passed, run.failed = int(summary.group(1)), int(summary.group(2))
    run.skipped = int(summary.group(3) or 0)
    return run
