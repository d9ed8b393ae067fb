"""The .fis corpus (tests/data/fis, written by make_corpus.py in MATLAB's current and old formats,
Octave's spacing and key order, double quotes) read by fuzzyarm and evaluated against fuzzylite 6
reading the same files, at inputs inside and outside the ranges (MATLAB's semantics: files
evaluate out-of-range inputs as given), midpoint integration at fuzzylite's resolution.

fuzzylite skips rules whose activation degree is at most 1e-6 (and compares memberships with a
1e-6 tolerance): the oracle prints every rule's degree, and rows with a degree in (0, 1e-5] are
left out (counted, and bounded). Inputs stay 1% of the span away from every input parameter, so
no membership lies within 1e-6 of 1 by accident. fuzzylite 6 refuses or misreads variants MATLAB
reads (double quotes, trailing comments; zero-padded vectors: it errors on padded constants and
evaluates padded trimf [a b c 0] as NaN); for those it gets the file rewritten textually (single
quotes, comments and padding cut), never our writer's output.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT
from fuzzyarm import fuzzy
from test_fuzzy_fuzzylite import HAVE_FL, oracle  # noqa: F401  (fixture: builds tests/fuzzylite_oracle)

# The *_case_* files (what MATLAB and Octave accept beyond these variants) have their own test,
# test_fuzzy_fis_cases.py, against an independent evaluation and, where it reads them, fuzzylite.
CORPUS = sorted(p for p in (ROOT / "tests" / "data" / "fis").glob("*.fis") if "_case_" not in p.name)
N_CELLS = 100  # fuzzylite's default resolution
pytestmark = pytest.mark.skipif(
    not HAVE_FL, reason="fuzzylite headers/library not installed (Debian libfuzzylite-dev)"
)


N_PARAMS = {
    "trimf": 3,
    "trapmf": 4,
    "gbellmf": 3,
    "gaussmf": 2,
    "gauss2mf": 4,
    "sigmf": 2,
    "smf": 2,
    "zmf": 2,
    "pimf": 4,
    "constant": 1,
}


def for_fuzzylite(text: str) -> str:
    """Textual rewrite of the variants fuzzylite 6 refuses or misreads (see module doc): double
    quotes, trailing comments, zero padding (it reads padded constant/linear consequents wrongly)."""
    text = text.replace('"', "'")
    text = re.sub(r"\s+%.*$", "", text, flags=re.M)
    n_in = int(re.search(r"NumInputs\s*=\s*(\d+)", text).group(1))

    def unpad(m):
        n = n_in + 1 if m.group(2) == "linear" else N_PARAMS[m.group(2)]
        vals = m.group(3).split()
        assert all(float(v) == 0 for v in vals[n:]), m.group(0)
        return f"{m.group(1)}[{' '.join(vals[:n])}]"

    return re.sub(r"('(\w+)'\s*,\s*)\[([^\]]*)\]", unpad, text)


def fl_run(oracle, path: Path, X: np.ndarray, tmp_path: Path):
    rows = "\n".join(" ".join(repr(float(v)) for v in r) for r in X) + "\n"
    used = "raw"
    p = subprocess.run(
        [str(oracle), str(path), str(N_CELLS), "degrees"],
        input=rows,
        capture_output=True,
        text=True,
        timeout=120,
    )
    if p.stdout.startswith("ERROR") or for_fuzzylite(path.read_text()) != path.read_text().replace(
        "\r\n", "\n"
    ):
        fixed = tmp_path / path.name
        fixed.write_text(for_fuzzylite(path.read_text()))
        p = subprocess.run(
            [str(oracle), str(fixed), str(N_CELLS), "degrees"],
            input=rows,
            capture_output=True,
            text=True,
            timeout=120,
        )
        used = "rewritten"
    assert p.returncode == 0 and not p.stdout.startswith("ERROR"), p.stdout + p.stderr
    out, deg = [], []
    for line in p.stdout.strip().splitlines():
        a, b = line.split("|")
        out.append([float(v) for v in a.split()])
        deg.append([float(v) for v in b.split()])
    return np.array(out), np.array(deg), used


def corpus_inputs(system, n: int, seed: int) -> np.ndarray:
    """Uniform on each range widened by 30% on both sides, 1% of the span from any parameter."""
    rng = np.random.default_rng(seed)
    cols = []
    for name in system.input_names:
        lo, hi = system.range(name)
        span = hi - lo
        params = np.array([p for (_, _, ps) in system.terms(name) for p in ps] + [lo, hi])
        col = []
        while len(col) < n:
            x = rng.uniform(lo - 0.3 * span, hi + 0.3 * span)
            if np.min(np.abs(params - x)) > 0.01 * span:
                col.append(x)
        cols.append(col)
    return np.array(cols).T


def test_corpus_is_complete():
    """>= 25 files, every variant, MF type and norm of the issue appears somewhere."""
    assert len(CORPUS) >= 25
    text = "\n".join(p.read_text() for p in CORPUS)
    for style in ("new", "old", "octave", "quotes"):
        assert any(f"_{style}_" in p.name for p in CORPUS), style
    for kind in (
        "trimf",
        "trapmf",
        "gbellmf",
        "gaussmf",
        "gauss2mf",
        "sigmf",
        "smf",
        "zmf",
        "pimf",
        "constant",
        "linear",
    ):
        assert f"'{kind}'" in text or f'"{kind}"' in text, kind
    for norm in (
        "min",
        "prod",
        "bounded_difference",
        "drastic_product",
        "einstein_product",
        "hamacher_product",
        "nilpotent_minimum",
        "max",
        "probor",
        "bounded_sum",
        "drastic_sum",
        "einstein_sum",
        "hamacher_sum",
        "nilpotent_maximum",
        "sum",
    ):
        for key in (
            ("AndMethod", "ImpMethod")
            if norm in ("min", "prod") or "product" in norm or "minimum" in norm or "difference" in norm
            else ("OrMethod", "AggMethod")
            if norm != "sum"
            else ("AggMethod",)
        ):
            assert re.search(rf"{key}\s*=\s*['\"]{norm}['\"]", text), (key, norm)
    assert "\r\n" in "".join(p.read_bytes().decode() for p in CORPUS), "a CRLF file"
    assert re.search(r"'trimf',\[[^\]]* 0\]", text), "a zero-padded old-format vector"


@pytest.mark.slow
@pytest.mark.parametrize("path", CORPUS, ids=[p.stem for p in CORPUS])
def test_corpus_file_matches_fuzzylite(oracle, tmp_path, path):  # noqa: F811
    fs = fuzzy.load_fis(path)
    assert fs.input_policy == "evaluate"
    if fs.type == "mamdani":
        fs.configure(integration="midpoint", resolution=N_CELLS)
    X = corpus_inputs(fs, 400, seed=sum(path.name.encode()))
    ref, deg, used = fl_run(oracle, path, X, tmp_path)
    ours, counts = fs.evaluate_batch(X, return_counts=True)
    spans = np.array([fs.range(n)[1] - fs.range(n)[0] for n in fs.output_names])
    mids = np.array([(fs.range(n)[0] + fs.range(n)[1]) / 2 for n in fs.output_names])
    tiny = np.any((deg > 0) & (deg <= 1e-5), axis=1)
    outside = np.any(
        [(X[:, i] < fs.range(n)[0]) | (X[:, i] > fs.range(n)[1]) for i, n in enumerate(fs.input_names)],
        axis=0,
    )
    fired = np.isfinite(ref)
    keep = ~tiny[:, None] & fired
    err = np.max(np.abs(ours - ref)[keep] / np.broadcast_to(spans, ours.shape)[keep], initial=0.0)
    # No rule fired for an output: fuzzylite gives NaN, MATLAB (and we) the middle of the range.
    none = ~tiny[:, None] & ~fired
    assert np.all(ours[none] == np.broadcast_to(mids, ours.shape)[none])
    assert np.all(counts[np.any(none, axis=1)] > 0)
    beyond = np.mean(
        (ours[keep] < np.broadcast_to(mids - spans / 2, ours.shape)[keep])
        | (ours[keep] > np.broadcast_to(mids + spans / 2, ours.shape)[keep])
    )
    print(
        f"{path.name}: fuzzylite read {used}; {int(keep.sum())} outputs compared "
        f"({int((keep & outside[:, None]).sum())} at out-of-range inputs), {int(tiny.sum())} rows left out "
        f"(degree in (0, 1e-5]), {int(none.sum())} without a rule; max |diff| / range {err:.1e}"
        + (f"; {100 * beyond:.0f}% of Sugeno outputs outside the range" if fs.type == "sugeno" else "")
    )
    assert keep.sum() >= 150 and (keep & outside[:, None]).sum() >= 40, "too many rows left out"
    assert err < 1e-9
    # float runs the same paths (the norms included) within its precision.
    ours_f = fs.evaluate_batch(X, scalar="float")
    assert np.max(np.abs(ours_f - ours)[keep] / np.broadcast_to(spans, ours.shape)[keep], initial=0.0) < 1e-4
    if fs.type == "sugeno":
        assert beyond > 0.05, "the corpus' Sugeno files are built to leave their [0 1] range"
