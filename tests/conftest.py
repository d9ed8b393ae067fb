"""Shared fixtures: a CMake build of the C++ tree (tests, examples), made once per session."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def run(cmd: list[str], cwd: Path | None = None, timeout: float = 1800) -> subprocess.CompletedProcess:
    """Run a command; on failure, fail the test with its full output."""
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        pytest.fail(
            f"command failed ({proc.returncode}): {' '.join(map(str, cmd))}\n"
            f"--- stdout\n{proc.stdout[-20000:]}\n--- stderr\n{proc.stderr[-20000:]}"
        )
    return proc


def cmake_configure_args() -> list[str]:
    args = [f"-DPython_EXECUTABLE={sys.executable}"]
    if shutil.which("ninja"):
        args += ["-G", "Ninja"]
    return args


@pytest.fixture(scope="session")
def cpp_build() -> Path:
    """Configure and build the C++ tests (with -Werror, as CI does); returns the build folder."""
    build = ROOT / "build" / "pytest-cpp"
    run(
        [
            "cmake",
            "-S",
            str(ROOT),
            "-B",
            str(build),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DFUZZYARM_BUILD_TESTS=ON",
            "-DFUZZYARM_WERROR=ON",
            *cmake_configure_args(),
        ]
    )
    run(["cmake", "--build", str(build), "--parallel", str(os.cpu_count() or 2)])
    return build


@pytest.fixture(scope="session")
def installed_examples(tmp_path_factory) -> Path:
    """`cmake --install` of the library into a prefix, then examples/ built against it with
    find_package, as a user's project would; returns the examples' build folder (built once a
    session: test_cpp runs every example, test_realtime drives realtime_loop)."""
    import re

    root = tmp_path_factory.mktemp("installed")
    build, prefix, app = root / "build", root / "prefix", root / "app"
    run(["cmake", "-S", str(ROOT), "-B", str(build), "-DFUZZYARM_BUILD_TESTS=OFF", *cmake_configure_args()])
    run(["cmake", "--install", str(build), "--prefix", str(prefix)])
    assert (prefix / "include" / "fuzzyarm" / "core" / "result.hpp").exists()
    # The consumer finds Eigen where the library did (system or cmeel prefix).
    found = re.search(r"Eigen3_DIR:PATH=(.*)", (build / "CMakeCache.txt").read_text())
    assert found, "no Eigen3_DIR in the library's CMake cache"
    run(
        [
            "cmake",
            "-S",
            str(ROOT / "examples"),
            "-B",
            str(app),
            f"-DCMAKE_PREFIX_PATH={prefix}",
            f"-DEigen3_DIR={found.group(1)}",
            "-DCMAKE_BUILD_TYPE=Release",
            *cmake_configure_args(),
        ]
    )
    run(["cmake", "--build", str(app), "--parallel", "2"])
    return app


# Modules that build C++ trees (ctest, sanitizers, the fuzzylite oracle, the firmware under QEMU,
# the benchmarks), step MuJoCo closed loops or run the whole experiment. `pytest -m "not slow"`
# leaves them out for a quick loop (docs/DESIGN.md); CI runs everything.
SLOW_MODULES = {
    "test_cpp",
    "test_embedded",
    "test_hardening",
    "test_bench",
    "test_fuzzy_fuzzylite",
    "test_mujoco",
    "test_reproduce",
    "test_realtime",
}


def pytest_configure(config) -> None:
    config.addinivalue_line(
        "markers", "slow: builds C++, runs sanitizers/QEMU/MuJoCo or whole tunings (CI runs it)"
    )


def pytest_collection_modifyitems(config, items) -> None:
    for item in items:
        if item.module.__name__.rsplit(".", 1)[-1] in SLOW_MODULES:
            item.add_marker(pytest.mark.slow)
