"""The quick loop is quick by construction: a test not marked slow that starts a compiler, a
build, Sphinx, mypy or pip fails and names what it started (tests/conftest.py)."""

from __future__ import annotations

import subprocess
import sys

import pytest
from conftest import slow_program


@pytest.mark.parametrize(
    "args, program",
    [
        (["c++", "-std=c++17", "x.cpp"], "c++"),
        (["/usr/bin/g++-12", "x.cpp"], "g++-12"),
        ("clang++ -c x.cpp", "clang++"),
        (["cmake", "--build", "b"], "cmake"),
        (["arm-none-eabi-gcc", "x.c"], "arm-none-eabi-gcc"),
        (["qemu-system-arm", "-M", "microbit"], "qemu-system-arm"),
        ([sys.executable, "-m", "sphinx", "-b", "html"], "python -m sphinx"),
        (["python3", "-m", "mypy"], "python -m mypy"),
        (["python3", "-m", "pybind11_stubgen", "fuzzyarm._core"], "python -m pybind11_stubgen"),
    ],
)
def test_slow_programs_are_recognized(args, program):
    assert slow_program(args) == program


@pytest.mark.parametrize(
    "args",
    [[sys.executable, "-m", "fuzzyarm", "reproduce", "--help"], ["git", "status"], ["ccx"], [], "ls -l"],
)
def test_other_programs_are_not(args):
    assert slow_program(args) is None


def test_an_unmarked_test_that_compiles_fails_naming_the_program():
    # Popen is the guard's here (this test is not slow): starting the compiler fails this call.
    with pytest.raises(pytest.fail.Exception, match=r"starts c\+\+: mark it @pytest.mark.slow"):
        subprocess.run(["c++", "--version"], capture_output=True)
    # and anything else still runs
    assert subprocess.run([sys.executable, "-c", "print(1)"], capture_output=True, text=True).stdout == "1\n"


@pytest.mark.slow
def test_a_slow_test_may_compile():
    proc = subprocess.run(["c++", "--version"], capture_output=True, text=True)
    assert proc.returncode == 0
