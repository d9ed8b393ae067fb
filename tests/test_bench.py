"""Smoke test of the benchmark executables (bench/): configure with -DFUZZYARM_BUILD_BENCH=ON,
build, run in smoke mode, and check what the output promises: the latency lines, a zero heap
allocation count in the control loop, and the peers' agreement lines. No timing is asserted, so
the smoke build is -O1 (CMAKE_CXX_FLAGS_RELEASE): it compiles in about half the time of -O3
(the Pinocchio peer alone took 256 s at -O3 on 2 cores) and computes the same values (no
-ffast-math, no FMA contraction on baseline x86-64). The figures it prints mean nothing; the
shipped ones (bench/results.md) come from `python bench/compare.py`, which builds at -O3.

The build folder is build/pytest-bench (kept, so reruns are incremental); conftest.build_bench
makes it, in the background while earlier tests run. The Pinocchio peer
compiles Pinocchio's templates (minutes, ~3 GB of RAM); it is built whenever the `pin` package is
installed (CI installs it), unless FUZZYARM_TEST_BENCH_PINOCCHIO=0. Skipped only when Google
Benchmark, Pinocchio or cmake is really absent.
"""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import pytest
from conftest import has_pinocchio, prebuilt

pytestmark = pytest.mark.slow  # docs/DESIGN.md: what the quick loop leaves out

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def bench_dir() -> Path:
    """The smoke build's bench/ folder (conftest.build_bench, made in the background)."""
    return prebuilt("bench")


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
        if has_pinocchio() and os.environ.get("FUZZYARM_TEST_BENCH_PINOCCHIO") != "0":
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


# A README figure, as written there: "513 000", "1.60", "5.6e-16", "25,000".
_README_NUMBER = re.compile(r"\d{1,3}(?:[ ,]\d{3})+(?![\d.])|\d+(?:\.\d+)?(?:e[-+]?\d+)?")
_RESULTS_NUMBER = re.compile(r"\d{1,3}(?:,\d{3})+(?:\.\d+)?|\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def _value_and_half_unit(text: str) -> tuple[float, float]:
    """The number and half a unit of its last written digit (trailing zeros of an integer are not
    digits: "513 000" is 513 thousand to three figures)."""
    digits = text.replace(" ", "").replace(",", "")
    mantissa, _, exponent = digits.partition("e")
    exp = int(exponent) if exponent else 0
    if "." in mantissa:
        unit = 10.0 ** (exp - len(mantissa.split(".")[1]))
    else:
        stripped = mantissa.rstrip("0")
        unit = 10.0 ** (exp + len(mantissa) - len(stripped)) if stripped else 1.0
    return float(digits), unit / 2


def _quoted_figures() -> list[str]:
    """The measured cells of the performance page's table, its Python-peers paragraph and the
    tuning page's pyswarms table: what bench/compare.py wrote into bench/results.md."""
    lines = (ROOT / "docs" / "performance.md").read_text(encoding="utf-8").splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("| target | measured |"))
    perf = []
    for l in lines[start:]:
        if not l.startswith("|"):
            break
        perf.append(l)
    assert len(perf) > 4, "the performance page's table was not found"
    texts = [row.split("|")[2] for row in perf[2:]]  # the "measured" column, not targets or verdicts
    peers = next(i for i, l in enumerate(lines) if l.startswith("- **Python peers.**"))
    texts.append(" ".join(lines[peers : peers + 3]))
    tuning = (ROOT / "docs" / "tuning.md").read_text(encoding="utf-8").splitlines()
    start = tuning.index("| | ours | pyswarms |")
    texts += ["|".join(row.split("|")[2:]) for row in tuning[start + 2 : start + 5]]
    return texts


def _found_in(results: str, text: str) -> list[str]:
    """The figures of ``text`` that are not among the numbers of ``results`` (to their digits)."""
    measured = [float(m.replace(",", "")) for m in _RESULTS_NUMBER.findall(results)]
    missing = []
    for figure in _README_NUMBER.findall(text):
        value, half = _value_and_half_unit(figure)
        if not any(abs(x - value) <= half * (1 + 1e-9) for x in measured):
            missing.append(figure)
    return missing


def test_the_docs_performance_figures_are_those_of_bench_results():
    """Every figure the docs quote from the benchmarks is in bench/results.md (to the digits
    they show), so a rerun of bench/compare.py without a docs update fails here."""
    results = (ROOT / "bench" / "results.md").read_text(encoding="utf-8")
    missing = [
        f"{f} (in: {text.strip()[:80]})" for text in _quoted_figures() for f in _found_in(results, text)
    ]
    assert not missing, "docs figures not in bench/results.md: " + "; ".join(missing)


# Each row of the README's performance summary, by its first cell, and the line of bench/results.md
# that holds its figures: fuzzyarm's time, the peer's and their ratio come from that one line, so
# the three are of the same run and the same case.
README_SUMMARY_SOURCES = {
    "49-rule Mamdani evaluation, C++": "peer fuzzylite 49 rules centroid midpoint N=100: fuzzyarm",
    "UR5 forward dynamics, C++": "peer pinocchio ur5 (recursive) fd (forward dynamics, fuzzyarm by LDLT): fuzzyarm",
    "49-rule evaluation from Python": "| 49 rules, centroid midpoint N=100: pyfuzzylite 8.0.6 process() per evaluation |",
    "closed-loop simulation, per 1 ms control step": "| Pelican PD+gravity step to (0.5, 0.3) rad, 1 s",
    "particle swarm on the 10-D Rastrigin function, median wall time": "| 10-D Rastrigin: median wall time |",
}


def test_the_readme_performance_summary_is_one_line_of_bench_results_each():
    lines = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    start = lines.index("| task | fuzzyarm | peer | ratio |")
    rows = []
    for l in lines[start + 2 :]:
        if not l.startswith("|"):
            break
        rows.append([c.strip() for c in l.strip("|").split("|")])
    assert [r[0] for r in rows] == list(README_SUMMARY_SOURCES), "the README's summary rows changed"
    results = (ROOT / "bench" / "results.md").read_text(encoding="utf-8").splitlines()
    wrong = []
    for task, fuzzyarm_time, peer, ratio in rows:
        source = [l for l in results if l.startswith(README_SUMMARY_SOURCES[task]) and "max |diff|" not in l]
        assert len(source) == 1, (task, source)
        # the label's digits (49-rule, 10-D) are names; the cells' figures must all be that line's
        for cell in (fuzzyarm_time, peer, ratio):
            wrong += [f"{task}: {f}" for f in _found_in(source[0], cell)]
        assert _README_NUMBER.findall(fuzzyarm_time) and _README_NUMBER.findall(ratio), task
    assert not wrong, "README summary figures not on their line of bench/results.md: " + "; ".join(wrong)


def test_a_readme_figure_matches_only_to_its_written_digits():
    assert _value_and_half_unit("513 000") == (513000.0, 500.0)
    value, half = _value_and_half_unit("1.60")
    assert value == 1.6 and abs(half - 0.005) < 1e-15
    value, half = _value_and_half_unit("5.6e-16")
    assert value == 5.6e-16 and abs(half - 5e-18) < 1e-30
    assert _README_NUMBER.findall("313 ns / 1.60 µs; 25,000× and 653 000, N = 2 / 6") == [
        "313",
        "1.60",
        "25,000",
        "653 000",
        "2",
        "6",
    ]
