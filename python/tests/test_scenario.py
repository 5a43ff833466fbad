# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""run_scenarios: the enliven tool's verdicts, read back per expectation."""

import os

import pytest

import enliven

PASSING = "tests/scenarios/blink_request.json"


@pytest.fixture(autouse=True)
def tool():
    try:
        return enliven.find_tool()
    except FileNotFoundError:
        if os.environ.get("ENLIVEN_TOOL") == "":
            pytest.skip("this build has no enliven tool (ENLIVEN_BUILD_TOOLS=OFF)")
        raise


def test_a_passing_scenario_passes(source_dir):
    run = enliven.run_scenarios(source_dir / PASSING)
    assert run.ok and run.returncode == 0
    assert (run.passed, run.failed, run.skipped) == (6, 0, 0)
    assert len(run.expectations) == 6 and all(e.passed for e in run.expectations)
    assert run.expectations[0].file == str(source_dir / PASSING)
    assert run.expectations[0].text.startswith("npc blinks_per_minute [0, end s]: 18")


def test_a_broken_copy_fails_and_says_which_expectation(source_dir, tmp_path):
    text = (source_dir / PASSING).read_text()
    broken = text.replace('"min": 17.9, "max": 18.1', '"min": 30, "max": 31')
    assert broken != text
    copy = tmp_path / "broken_blinks.json"
    copy.write_text(broken)
    run = enliven.run_scenarios([copy])
    assert not run.ok and run.returncode == 1
    assert (run.passed, run.failed) == (5, 1)
    failed = [e for e in run.expectations if not e.passed]
    assert len(failed) == 1 and "blinks_per_minute" in failed[0].text
    assert "expected 30 .. 31" in failed[0].text


def test_a_file_that_does_not_load_fails(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"duration": }')
    run = enliven.run_scenarios(bad)
    assert not run.ok and run.failed == 1 and not run.expectations
    assert "bad.json" in run.stderr
