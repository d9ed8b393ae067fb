"""Runs the C++ unit tests (ctest) and builds the example against the installed CMake package."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest
from conftest import ROOT, run

EXAMPLES = ROOT / "examples"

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
    numbered = {p.stem for p in EXAMPLES.glob("[0-9][0-9]_*.cpp")}
    assert {"01_simulate_a_step", "05_firmware_header", "06_the_1khz_step"} <= numbered
    assert {"arm_model", "hello_result", "realtime_loop", *numbered} <= {p.name for p in exes}
    for exe in exes:
        out = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, f"{exe.name} failed:\n{out.stdout}\n{out.stderr}"
    assert (
        "(kind invalid_value)"
        in subprocess.run([str(app / "hello_result")], capture_output=True, text=True).stdout
    )


def test_the_cpp_and_the_python_step_examples_print_the_same_run(installed_examples):
    """01_simulate_a_step.cpp and .py run the same simulator with the same noise seed."""
    cpp = subprocess.run([str(installed_examples / "01_simulate_a_step")], capture_output=True, text=True)
    py = subprocess.run(
        [sys.executable, str(EXAMPLES / "01_simulate_a_step.py")], capture_output=True, text=True, timeout=120
    )
    assert cpp.returncode == 0 and py.returncode == 0, (cpp.stderr, py.stderr)
    print(cpp.stdout, py.stdout)
    for quantity in (r"ITAE ([0-9.e+-]+)", r"final error ([0-9.e+-]+) rad"):
        printed = [re.search(quantity, out.stdout).group(1) for out in (cpp, py)]
        assert printed[0] == printed[1], printed
