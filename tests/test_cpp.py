"""Runs the C++ unit tests (ctest) and builds the example against the installed CMake package."""

from __future__ import annotations

import re
import subprocess

import pytest
from conftest import run

pytestmark = pytest.mark.slow  # docs/DESIGN.md: what the quick loop leaves out


def test_ctest_passes(cpp_build):
    proc = run(["ctest", "--test-dir", str(cpp_build), "--output-on-failure", "-j2"])
    # ctest: "100% tests passed out of 75" or "97% tests passed, 2 tests failed out of 75"
    summary = re.search(r"(\d+)% tests passed(?:, (\d+) tests failed)? out of (\d+)", proc.stdout)
    assert summary, proc.stdout[-2000:]
    assert summary.group(2) in (None, "0") and int(summary.group(3)) > 0
    print(proc.stdout[-400:])


def test_example_builds_against_installed_package(installed_examples):
    """`cmake --install` exports fuzzyarm::fuzzyarm; examples/ consumes it with find_package, and
    every example runs to a zero exit code with no arguments."""
    app = installed_examples
    exes = sorted(p for p in app.iterdir() if p.is_file() and p.stat().st_mode & 0o111)
    assert {"arm_model", "embedded_loop", "realtime_loop"} <= {p.name for p in exes}
    for exe in exes:
        out = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, f"{exe.name} failed:\n{out.stdout}\n{out.stderr}"
