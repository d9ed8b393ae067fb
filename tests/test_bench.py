"""Smoke test of the benchmark executables (bench/): configure with -DFUZZYARM_BUILD_BENCH=ON,
build, run in smoke mode, and check what the output promises: the latency lines, a zero heap
allocation count in the control loop, and the peers' agreement lines. No timing is asserted.

The build folder is build/pytest-bench (kept, so reruns are incremental). The Pinocchio peer
compiles Pinocchio's templates (minutes, ~3 GB of RAM); it is built whenever the `pin` package is
installed (CI installs it), unless FUZZYARM_TEST_BENCH_PINOCCHIO=0. Skipped only when Google
Benchmark, Pinocchio or cmake is really absent.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BUILD = ROOT / "build" / "pytest-bench"


def _cmake() -> str | None:
    exe = shutil.which("cmake")
    if exe:
        return exe
    try:
        import cmake  # the PyPI wheel

        return str(Path(cmake.CMAKE_BIN_DIR) / "cmake")
    except ImportError:
        return None


def _has_pinocchio() -> bool:
    try:
        import pinocchio  # noqa: F401
    except ImportError:
        return False
    return True


@pytest.fixture(scope="module")
def bench_dir() -> Path:
    cmake = _cmake()
    if cmake is None:
        pytest.skip("no cmake to build bench/")
    pinocchio = (
        "AUTO" if _has_pinocchio() and os.environ.get("FUZZYARM_TEST_BENCH_PINOCCHIO") != "0" else "OFF"
    )
    args = [
        cmake,
        "-S",
        str(ROOT),
        "-B",
        str(BUILD),
        "-DCMAKE_BUILD_TYPE=Release",
        "-DFUZZYARM_BUILD_BENCH=ON",
        "-DFUZZYARM_BUILD_TESTS=OFF",
        f"-DFUZZYARM_BENCH_PINOCCHIO={pinocchio}",
        f"-DPython_EXECUTABLE={sys.executable}",
    ]
    if shutil.which("ninja") and not (BUILD / "CMakeCache.txt").exists():
        args += ["-G", "Ninja"]
    conf = subprocess.run(args, capture_output=True, text=True)
    assert conf.returncode == 0, conf.stdout + conf.stderr
    if "Google Benchmark was not found" in conf.stdout + conf.stderr:
        pytest.skip("Google Benchmark is not installed (Debian: libbenchmark-dev)")
    b = subprocess.run([cmake, "--build", str(BUILD)], capture_output=True, text=True)
    assert b.returncode == 0, b.stdout[-5000:] + b.stderr[-5000:]
    return BUILD / "bench"


def test_bench_smoke(bench_dir: Path):
    r = subprocess.run(
        [str(bench_dir / "fuzzyarm-bench"), "--smoke"], capture_output=True, text=True, timeout=600
    )
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    out = r.stdout
    for case in (
        "fuzzy/49/double/coa/matlab",
        "fuzzy/7/fixed/coa/midpoint",
        "controller/FuzzyPDGravity7/puma560",
        "controller/FuzzyPDGravity7/panda",  # 7 joints, from bench/generated/panda.hpp
        "model/forward_dynamics/pelican_chain",
        "model/M/ur5",
        "sim/pelican/FuzzyPDGravity7/rk4x10/record=1",
    ):
        assert case in out, f"missing case {case}"
    latency = re.findall(
        r"^latency FuzzyPDGravity\d+/\w+: steps (\d+) +p50 \d+ ns +p99 \d+ ns +p99\.9 \d+ ns +max \d+ ns",
        out,
        re.M,
    )
    assert len(latency) == 4 and all(int(n) > 0 for n in latency), out[-2000:]
    allocs = re.findall(r"^allocations FuzzyPDGravity\d+/\w+: (\d+) in (\d+) updates", out, re.M)
    assert len(allocs) == 4, out[-2000:]
    assert all(a == "0" for a, _ in allocs), f"heap allocations in the control loop: {allocs}"


def test_fuzzylite_peer_agrees(bench_dir: Path):
    exe = bench_dir / "fuzzyarm-bench-fuzzylite"
    if not exe.exists():
        pytest.skip("fuzzylite 6 not installed: no fuzzylite peer was built (Debian: libfuzzylite-dev)")
    r = subprocess.run([str(exe), "--smoke"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    agree = re.findall(
        r"^peer fuzzylite (49|7) rules centroid midpoint N=\d+: max \|diff\| \S+ over \d+ inputs \(agree\)",
        r.stdout,
        re.M,
    )
    assert sorted(set(agree)) == ["49", "7"], r.stdout
    assert "DISAGREE" not in r.stdout
    assert re.search(r"fuzzylite/fuzzyarm [\d.]+x", r.stdout)


def test_pinocchio_peer_agrees(bench_dir: Path):
    exe = bench_dir / "fuzzyarm-bench-pinocchio"
    if not exe.exists():
        if _has_pinocchio() and os.environ.get("FUZZYARM_TEST_BENCH_PINOCCHIO") != "0":
            pytest.fail("pin is installed but the Pinocchio peer was not built (see bench/CMakeLists.txt)")
        pytest.skip("Pinocchio peer not built (pip install pin, or FUZZYARM_TEST_BENCH_PINOCCHIO=0 was set)")
    r = subprocess.run([str(exe), "--smoke"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "DISAGREE" not in r.stdout
    for arm in ("puma560", "ur5", "panda"):
        for what in ("rnea", "crba", "fd", "aba"):
            assert re.search(rf"^peer pinocchio {arm} \(recursive\) {what} .*\(agree\)", r.stdout, re.M), (
                r.stdout
            )
        assert re.search(
            rf"^peer pinocchio {arm} \(recursive\) forward dynamics: .* aba/ldlt [\d.]+x", r.stdout, re.M
        ), r.stdout
