"""Runs the C++ unit tests (ctest) and builds the example against the installed CMake package."""

from __future__ import annotations

import re
import subprocess

import pytest
from conftest import ROOT, build_jobs, cmake_configure_args, run

pytestmark = pytest.mark.slow  # docs/DESIGN.md: what the quick loop leaves out


def test_ctest_passes(cpp_build):
    proc = run(["ctest", "--test-dir", str(cpp_build), "--output-on-failure", "-j2"])
    # ctest: "100% tests passed out of 75" or "97% tests passed, 2 tests failed out of 75"
    summary = re.search(r"(\d+)% tests passed(?:, (\d+) tests failed)? out of (\d+)", proc.stdout)
    assert summary, proc.stdout[-2000:]
    assert summary.group(2) in (None, "0") and int(summary.group(3)) > 0
    print(proc.stdout[-400:])


def test_example_builds_against_installed_package(tmp_path):
    """`cmake --install` exports fuzzyarm::fuzzyarm; examples/ consumes it with find_package."""
    build, prefix, app = tmp_path / "build", tmp_path / "prefix", tmp_path / "app"
    run(["cmake", "-S", str(ROOT), "-B", str(build), "-DFUZZYARM_BUILD_TESTS=OFF", *cmake_configure_args()])
    run(["cmake", "--install", str(build), "--prefix", str(prefix)])
    assert (prefix / "include" / "fuzzyarm" / "core" / "result.hpp").exists()
    # The consumer finds Eigen where the library did (system or cmeel prefix).
    eigen_dir = re.search(r"Eigen3_DIR:PATH=(.*)", (build / "CMakeCache.txt").read_text()).group(1)
    run(
        [
            "cmake",
            "-S",
            str(ROOT / "examples"),
            "-B",
            str(app),
            f"-DCMAKE_PREFIX_PATH={prefix}",
            f"-DEigen3_DIR={eigen_dir}",
            "-DCMAKE_BUILD_TYPE=Release",
            *cmake_configure_args(),
        ]
    )
    run(["cmake", "--build", str(app), "--parallel", str(build_jobs())])
    for exe in sorted(p for p in app.iterdir() if p.is_file() and p.stat().st_mode & 0o111):
        out = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, f"{exe.name} failed:\n{out.stdout}\n{out.stderr}"
