"""fuzzyarm.fuzzy against fuzzylite 6 (C++, GPL) loading the same .fis files.

The oracle is tests/fuzzylite_oracle: its own CMake project, linked against Debian's
libfuzzylite-dev; fuzzylite never enters the fuzzyarm library. fuzzylite's integral
defuzzifiers sample N midpoint cells, so we compare with our `midpoint` mode at the same N.
fuzzylite skips rules whose strength is at most 1e-6 and compares memberships with a 1e-6
tolerance at vertices: the test *chooses inputs* at least 1e-3 away from every input vertex,
so every non-zero membership exceeds 3e-3 (products > 1e-5) and no rule is in that band.
"""

from __future__ import annotations

import glob
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, build_jobs, build_lock, cmake_configure_args, run
from fuzzyarm import fuzzy

HAVE_FL = Path("/usr/include/fl/Headers.h").exists() and bool(
    glob.glob("/usr/lib/*/libfuzzylite.so*")
    + glob.glob("/usr/lib/libfuzzylite.so*")
    + glob.glob("/usr/local/lib/libfuzzylite.so*")
)
pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(
        not HAVE_FL or shutil.which("cmake") is None,
        reason="fuzzylite headers/library not installed (Debian libfuzzylite-dev)",
    ),
]


@pytest.fixture(scope="module")
def oracle() -> Path:
    build = ROOT / "build" / "fuzzylite-oracle"
    with build_lock(build):  # test_fuzzy_matlab_corpus uses it too, maybe in another worker
        run(
            [
                "cmake",
                "-S",
                str(ROOT / "tests" / "fuzzylite_oracle"),
                "-B",
                str(build),
                "-DCMAKE_BUILD_TYPE=Release",
                *cmake_configure_args(),
            ]
        )
        run(["cmake", "--build", str(build), "--parallel", str(build_jobs())])
    return build / "fl_oracle"


def fl_eval(oracle, fis_path, X, n):
    text = "\n".join(" ".join(repr(float(v)) for v in row) for row in X) + "\n"
    p = subprocess.run(
        [str(oracle), str(fis_path), str(n)], input=text, capture_output=True, text=True, timeout=300
    )
    assert p.returncode == 0 and not p.stdout.startswith("ERROR"), p.stdout + p.stderr
    return np.array([[float(v) for v in line.split()] for line in p.stdout.strip().splitlines()])


def safe_inputs(system, n, seed):
    """Random inputs at least 1e-3 from every vertex of every input term (see module doc)."""
    rng = np.random.default_rng(seed)
    cols = []
    for name in system.input_names:
        lo, hi = system.range(name)
        verts = np.array([p for (_, _, params) in system.terms(name) for p in params])
        col = []
        while len(col) < n:
            x = rng.uniform(lo, hi)
            if np.min(np.abs(verts - x)) > 1e-3:
                col.append(x)
        cols.append(col)
    return np.array(cols).T


def compare(oracle, tmp_path, system, n_cells, X):
    system.configure(integration="midpoint", resolution=n_cells)
    path = tmp_path / f"{system.name}.fis"
    fuzzy.save_fis(system, path)
    ref = fl_eval(oracle, path, X, n_cells)
    ours, counts = system.evaluate_batch(X, return_counts=True)
    assert counts.max() == 0, "inputs chosen so that some rule fires"
    return np.max(np.abs(ours - ref) / (1.0 + np.abs(ref)))


@pytest.mark.parametrize(
    "preset", ["max-min", "sum-min", "max-bounded-product", "max-bounded-sum", "max-algebraic-sum"]
)
@pytest.mark.parametrize("n_cells", [100, 257])
def test_pd_rule_base_centroid_matches_fuzzylite(oracle, tmp_path, preset, n_cells):
    fs = fuzzy.pd_rule_base(preset=preset)
    X = safe_inputs(fs, 300, 5)
    err = compare(oracle, tmp_path, fs, n_cells, X)
    print(f"pd_rule_base {preset} N={n_cells}: max relative difference vs fuzzylite {err:.1e}")
    assert err < 1e-9


@pytest.mark.parametrize("and_or", [("min", "max"), ("prod", "probor")])
def test_mixed_shapes_match_fuzzylite(oracle, tmp_path, and_or):
    fs = fuzzy.System(
        "mixed",
        and_method=and_or[0],
        or_method=and_or[1],
        implication="prod",
        aggregation="max",
        defuzz="coa",
    )
    fs.add_input(
        "a",
        (0, 10),
        {"lo": ("trapmf", [-1, 0, 2, 5]), "mid": ("trimf", [2, 5, 8]), "hi": ("trapmf", [5, 8, 10, 11])},
    )
    fs.add_input("b", (-2, 2), {"n": ("trimf", [-2, -2, 0.5]), "p": ("trimf", [-0.5, 2, 2])})
    fs.add_output(
        "y",
        (0, 1),
        {
            "g": ("gaussmf", [0.1, 0.2]),
            "b": ("gbellmf", [0.15, 2.5, 0.5]),
            "s": ("sigmf", [20, 0.8]),
            "z": ("zmf", [0.1, 0.4]),
            "pi": ("pimf", [0.3, 0.45, 0.55, 0.9]),
        },
    )
    for text in [
        "if a is lo and b is n then y is g",
        "if a is mid or b is p then y is b",
        "if a is hi and b is not n then y is s",
        "if a is not mid and b is p then y is z",
        "if a is mid and b is n then y is pi with 0.7",
    ]:
        fs.add_rule(text)
    X = safe_inputs(fs, 300, 6)
    err = compare(oracle, tmp_path, fs, 200, X)
    print(f"mixed shapes {and_or}: max relative difference vs fuzzylite {err:.1e}")
    assert err < 1e-9


def test_sugeno_matches_fuzzylite(oracle, tmp_path):
    fs = fuzzy.System("sug", type="sugeno", and_method="prod")
    fs.add_input("x", (-1, 1), {"n": ("trimf", [-1, -1, 1]), "p": ("trimf", [-1, 1, 1])})
    fs.add_input("y", (0, 4), {"s": ("trapmf", [0, 0, 1, 3]), "l": ("trapmf", [1, 3, 4, 4])})
    fs.add_output(
        "z",
        (-20, 20),
        {"c": ("constant", [1.5]), "l1": ("linear", [2.0, -1.0, 0.5]), "l2": ("linear", [-3.0, 0.25, 2.0])},
    )
    fs.add_rule("if x is n and y is s then z is c")
    fs.add_rule("if x is p and y is s then z is l1")
    fs.add_rule("if x is p or y is l then z is l2 with 0.6")
    X = safe_inputs(fs, 300, 7)
    err = compare(oracle, tmp_path, fs, 100, X)
    print(f"sugeno wtaver: max relative difference vs fuzzylite {err:.1e}")
    assert err < 1e-9


def test_matlab_sigmoid_pairs_and_linear_saturations_match_fuzzylite(oracle, tmp_path):
    """dsigmf / psigmf (fuzzylite's SigmoidDifference / SigmoidProduct) as inputs and outputs;
    linsmf / linzmf inputs (fuzzylite's FIS importer has no linsmf/linzmf, so their file is
    written with the equal trapmf shoulders [a b inf inf] / [-inf -inf a b] clipped to the range)."""
    fs = fuzzy.System("sigpairs", preset="max-min", defuzz="coa")
    fs.add_input("a", (0, 10), {"d": ("dsigmf", [3, 2, 2, 7]), "p": ("psigmf", [2, 4, -3, 8])})
    fs.add_input("b", (-1, 1), {"n": ("trimf", [-1, -1, 0.5]), "q": ("trimf", [-0.5, 1, 1])})
    fs.add_output("y", (0, 1), {"d": ("dsigmf", [30, 0.2, 30, 0.5]), "p": ("psigmf", [25, 0.5, -20, 0.85])})
    fs.add_rule("if a is d and b is n then y is d")
    fs.add_rule("if a is p or b is q then y is p")
    X = safe_inputs(fs, 300, 8)
    err = compare(oracle, tmp_path, fs, 200, X)
    print(f"dsigmf/psigmf: max relative difference vs fuzzylite {err:.1e}")
    assert err < 1e-9

    def saturations(lo, hi):
        fs = fuzzy.System("linsat", preset="max-min", defuzz="coa")
        fs.add_input("a", (0, 10), {"lo": lo, "hi": hi})
        fs.add_output("y", (0, 1), {"s": ("trimf", [0, 0.25, 0.5]), "l": ("trimf", [0.5, 0.75, 1])})
        fs.add_rule("if a is lo then y is s")
        fs.add_rule("if a is hi then y is l")
        return fs

    lin = saturations(("linzmf", [2, 6]), ("linsmf", [4, 9]))
    same = saturations(("trapmf", [-1, -1, 2, 6]), ("trapmf", [4, 9, 11, 11]))
    X = safe_inputs(lin, 300, 9)
    same.configure(integration="midpoint", resolution=200)
    path = tmp_path / "linsat.fis"
    fuzzy.save_fis(same, path)
    ref = fl_eval(oracle, path, X, 200)
    lin.configure(integration="midpoint", resolution=200)
    assert np.max(np.abs(lin.evaluate_batch(X) - ref)) < 1e-12
