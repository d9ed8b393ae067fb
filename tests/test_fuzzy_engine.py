"""fuzzyarm.fuzzy: exact integration against an independent dense NumPy integration, API, files."""

from __future__ import annotations

import os
import subprocess

import numpy as np
import pytest
from conftest import ROOT
from fuzzyarm import fuzzy

M_DENSE = 4_000_000  # midpoint cells of the reference integration


# ---- independent reference (NumPy), piecewise-linear sets only
def np_trimf(x, a, b, c):
    y = np.zeros_like(x)
    if b > a:
        m = (a < x) & (x < b)
        y[m] = (x[m] - a) / (b - a)
    if c > b:
        m = (b < x) & (x < c)
        y[m] = (c - x[m]) / (c - b)
    y[x == b] = 1.0
    return y


def np_trapmf(x, a, b, c, d):
    y1 = np.ones_like(x)
    y1[x < b] = 0.0
    if b > a:
        m = (a < x) & (x < b)
        y1[m] = (x[m] - a) / (b - a)
    y2 = np.ones_like(x)
    y2[x > c] = 0.0
    if d > c:
        m = (c < x) & (x < d)
        y2[m] = (d - x[m]) / (d - c)
    return np.minimum(y1, y2)


def np_mf(kind, p, x):
    return np_trimf(x, *p) if kind == "trimf" else np_trapmf(x, *p)


IMPL = {
    "min": np.minimum,
    "prod": np.multiply,
    "bounded_prod": lambda w, m: np.maximum(0.0, w + m - 1.0),
    "kleene_dienes": lambda w, m: np.maximum(1.0 - w, m),
}
AGG = {
    "max": (0.0, np.maximum),
    "sum": (0.0, np.add),
    "bounded_sum": (0.0, lambda a, b: np.minimum(1.0, a + b)),
    "probor": (0.0, lambda a, b: a + b - a * b),
    "min": (1.0, np.minimum),
}


def reference(spec, x_in, defuzz):
    """Dense-integration defuzzified output of a one-output Mamdani system described by `spec`."""
    w = []
    for ant, _con, weight, conn in spec["rules"]:
        mus = []
        for i, k in enumerate(ant):
            if k == 0:
                continue
            lo, hi = spec["inputs"][i][1]
            xi = np.array([min(max(x_in[i], lo), hi)])
            kind, p = spec["inputs"][i][2][abs(k) - 1]
            m = np_mf(kind, p, xi)[0]
            mus.append(1.0 - m if k < 0 else m)
        if conn == "and":
            s = min(mus) if spec["and"] == "min" else float(np.prod(mus))
        else:
            s = 0.0
            for m in mus:
                s = max(s, m) if spec["or"] == "max" else s + m - s * m
        w.append(s * weight)
    lo, hi = spec["output"][1]
    h = (hi - lo) / M_DENSE
    x = lo + (np.arange(M_DENSE) + 0.5) * h
    agg_name = "sum" if defuzz == "cog" else spec["agg"]
    ident, op = AGG[agg_name]
    f = np.full_like(x, ident)
    fired = False
    for (_ant, con, _weight, _conn), wr in zip(spec["rules"], w):
        if wr <= 0 or con[0] == 0:
            continue
        fired = True
        kind, p = spec["output"][2][abs(con[0]) - 1]
        m = np_mf(kind, p, x)
        if con[0] < 0:
            m = 1.0 - m
        f = op(f, IMPL[spec["imp"]](wr, m))
    if not fired or f.sum() <= 0:
        return None
    if defuzz in ("cog", "coa"):
        return float(np.sum(x * f) / np.sum(f))
    if defuzz == "bisector":
        c = np.cumsum(f)
        return float(lo + h * np.searchsorted(c, c[-1] / 2))
    # Isolated maximisers (a peak at a vertex) are invisible on the cell grid: also evaluate the
    # set at every output vertex.
    xv = np.array(sorted({v for (_, p) in spec["output"][2] for v in p if lo <= v <= hi}))
    fv = np.full_like(xv, ident)
    for (_ant, con, _weight, _conn), wr in zip(spec["rules"], w):
        if wr <= 0 or con[0] == 0:
            continue
        kind, p = spec["output"][2][abs(con[0]) - 1]
        m = np_mf(kind, p, xv)
        fv = op(fv, IMPL[spec["imp"]](wr, 1.0 - m if con[0] < 0 else m))
    fmax = max(f.max(), fv.max() if len(fv) else 0.0)
    xs = x[f >= fmax * (1 - 1e-12)]
    pts = xv[fv >= fmax * (1 - 1e-12)] if len(fv) else xv
    if defuzz == "mom":  # measure-weighted over plateaus; over isolated points if there is none
        return float(xs.mean()) if len(xs) > 10 else float(np.concatenate([xs, pts]).mean())
    both = np.concatenate([xs, pts])
    return {"som": both.min(), "lom": both.max()}[defuzz]


def random_pl_term(rng, lo, hi):
    if rng.random() < 0.5:
        p = np.sort(rng.uniform(lo - 0.2 * (hi - lo), hi + 0.2 * (hi - lo), 3))
        return "trimf", [float(v) for v in p]
    p = np.sort(rng.uniform(lo - 0.2 * (hi - lo), hi + 0.2 * (hi - lo), 4))
    return "trapmf", [float(v) for v in p]


def random_spec(rng):
    n_in = int(rng.integers(1, 4))
    imp, agg = [
        ("min", "max"),
        ("prod", "max"),
        ("bounded_prod", "max"),
        ("min", "sum"),
        ("min", "bounded_sum"),
        ("min", "probor"),
        ("kleene_dienes", "min"),
        ("prod", "sum"),
    ][rng.integers(0, 8)]
    spec = {
        "and": ["min", "prod"][rng.integers(0, 2)],
        "or": ["max", "probor"][rng.integers(0, 2)],
        "imp": imp,
        "agg": agg,
        "inputs": [],
        "rules": [],
    }
    for i in range(n_in):
        lo = float(rng.uniform(-5, 0))
        hi = lo + float(rng.uniform(0.5, 10))
        spec["inputs"].append(
            (f"x{i}", (lo, hi), [random_pl_term(rng, lo, hi) for _ in range(rng.integers(2, 5))])
        )
    lo = float(rng.uniform(-5, 0))
    hi = lo + float(rng.uniform(0.5, 10))
    spec["output"] = ("y", (lo, hi), [random_pl_term(rng, lo, hi) for _ in range(rng.integers(2, 6))])
    for _ in range(rng.integers(2, 9)):
        ant = [
            int(rng.integers(-len(t), len(t) + 1)) if rng.random() < 0.85 else 0
            for (_, _, t) in spec["inputs"]
        ]
        if all(a == 0 for a in ant):
            ant[0] = 1
        n_out = len(spec["output"][2])
        con = [int(rng.integers(1, n_out + 1)) * (1 if rng.random() < 0.9 else -1)]
        spec["rules"].append(
            (ant, con, float(rng.choice([1.0, rng.uniform(0.2, 1)])), ["and", "or"][rng.integers(0, 2)])
        )
    return spec


def build(spec, defuzz, integration="exact"):
    fs = fuzzy.System(
        "random",
        and_method=spec["and"],
        or_method=spec["or"],
        implication=spec["imp"],
        aggregation=spec["agg"],
        defuzz=defuzz,
        integration=integration,
    )
    for name, rng_, terms in spec["inputs"]:
        fs.add_input(name, rng_, {f"t{k}": term for k, term in enumerate(terms)})
    name, rng_, terms = spec["output"]
    fs.add_output(name, rng_, {f"t{k}": term for k, term in enumerate(terms)})
    for ant, con, w, conn in spec["rules"]:
        fs.add_rule_row(ant, con, w, conn)
    return fs


@pytest.mark.slow  # dense NumPy integration: 8-10 s a defuzzifier; CI runs it
@pytest.mark.parametrize("defuzz", ["coa", "cog"])
def test_exact_centroids_match_dense_numpy_integration(defuzz):
    rng = np.random.default_rng(7 if defuzz == "coa" else 8)
    worst, n = 0.0, 0
    while n < 40:
        spec = random_spec(rng)
        fs = build(spec, defuzz)
        x = [float(rng.uniform(*r)) for (_, r, _) in spec["inputs"]]
        ref = reference(spec, x, defuzz)
        y, rep = fs.evaluate_report(x)
        if ref is None:
            assert rep["outputs_without_rule"] == 1
            continue
        width = spec["output"][1][1] - spec["output"][1][0]
        err = abs(y[0] - ref) / width
        worst = max(worst, err)
        assert err < 1e-9, (spec, x, y[0], ref)
        n += 1
    print(f"exact {defuzz} vs dense NumPy ({M_DENSE} cells): worst relative error {worst:.2e}")


@pytest.mark.slow  # dense NumPy integration: 5-7 s a defuzzifier; CI runs it
@pytest.mark.parametrize("defuzz", ["bisector", "mom", "som", "lom"])
def test_exact_other_defuzzifiers_match_dense_numpy(defuzz):
    rng = np.random.default_rng(11)
    n = 0
    while n < 25:
        spec = random_spec(rng)
        if defuzz != "bisector" and spec["agg"] == "probor":
            continue
        fs = build(spec, defuzz)
        x = [float(rng.uniform(*r)) for (_, r, _) in spec["inputs"]]
        ref = reference(spec, x, defuzz)
        if ref is None:
            continue
        width = spec["output"][1][1] - spec["output"][1][0]
        # The dense reference resolves the set to one cell (width / M_DENSE).
        assert abs(fs.evaluate(x)[0] - ref) / width < 3.0 / M_DENSE + 1e-9, (spec, x)
        n += 1


def test_batch_equals_single_and_scalars_agree():
    fs = fuzzy.pd_rule_base()
    X = np.random.default_rng(0).uniform(-1.2, 1.2, (500, 2))
    Y, counts = fs.evaluate_batch(X, return_counts=True)
    assert Y.shape == (500, 1) and counts.shape == (500,)
    assert np.array_equal(Y[:, 0], [fs.evaluate(list(x))[0] for x in X])
    assert np.max(np.abs(fs.evaluate_batch(X, scalar="float") - Y)) < 1e-5
    assert np.max(np.abs(fs.evaluate_batch(X, scalar="fixed") - Y)) < 2e-3
    with pytest.raises(ValueError, match=r"shape \(n, 2\)"):
        fs.evaluate_batch(np.zeros((3, 3)))


def test_no_rule_fires_gives_default_and_count():
    fs = fuzzy.System("t")
    fs.add_input("x", (0, 1), {"low": ("trimf", [0, 0, 0.3])})
    fs.add_output("y", (0, 10), {"a": ("trimf", [0, 5, 10])}, default=2.5)
    fs.add_rule("if x is low then y is a")
    y, rep = fs.evaluate_report([0.9])
    assert y[0] == 2.5 and rep["outputs_without_rule"] == 1
    y, rep = fs.evaluate_report([-4.0])  # clamped to 0: rule fires fully
    assert rep["inputs_clamped"] == 1 and rep["outputs_without_rule"] == 0 and y[0] == pytest.approx(5.0)


def test_errors_name_the_bad_value():
    fs = fuzzy.System("t")
    fs.add_input("x", (0, 1), {"low": ("trimf", [0.5, 0.2, 0.9])})
    fs.add_output("y", (0, 10), {"a": ("trimf", [0, 5, 10])})
    fs.add_rule("if x is low then y is a")
    with pytest.raises(ValueError, match=r"input 'x' term 'low' trimf \[0.5 0.2 0.9\] needs a <= b <= c"):
        fs.evaluate([0.3])
    with pytest.raises(ValueError, match="input 'x' has no term 'high'"):
        fs.add_rule("if x is high then y is a")
    with pytest.raises(ValueError, match="unknown preset 'max-mean'"):
        fuzzy.pd_rule_base(preset="max-mean")


def test_sugeno_weighted_average():
    fs = fuzzy.System("s", type="sugeno")
    fs.add_input("x", (0, 1), {"lo": ("trimf", [0, 0, 1]), "hi": ("trimf", [0, 1, 1])})
    fs.add_output("y", (-10, 10), {"c": ("constant", [2.0]), "l": ("linear", [3.0, 1.0])})
    fs.add_rule("if x is lo then y is c")
    fs.add_rule("if x is hi then y is l")
    for x in np.linspace(0, 1, 11):
        w1, w2 = 1 - x, x
        assert fs.evaluate([x])[0] == pytest.approx((w1 * 2 + w2 * (3 * x + 1)) / (w1 + w2), abs=1e-14)
    fs.configure(defuzz="wtsum")
    assert fs.evaluate([0.5])[0] == pytest.approx(0.5 * 2 + 0.5 * 2.5)


def test_fis_round_trip_and_line_errors(tmp_path):
    fs = fuzzy.pd_rule_base(preset="sum-min", defuzz="cog", integration="exact")
    p = tmp_path / "pd.fis"
    fuzzy.save_fis(fs, p)
    back = fuzzy.load_fis(p)
    assert back.to_fis() == fs.to_fis()
    assert (back.implication, back.aggregation, back.defuzz, back.integration) == (
        "min",
        "sum",
        "cog",
        "exact",
    )
    X = np.random.default_rng(1).uniform(-1, 1, (50, 2))
    assert np.array_equal(back.evaluate_batch(X), fs.evaluate_batch(X))
    bad = p.read_text().replace(
        "MF3='NS':'trimf',[-0.6666666666666666 -0.3333333333333333 0]",
        "MF3='NS':'trimf',[-0.6666666666666666 -0.3333333333333333]",
    )
    (tmp_path / "bad.fis").write_text(bad)
    with pytest.raises(
        ValueError, match=r"bad.fis: line 22: input 'e' term 'NS' \(trimf\) has 2 parameters, needs 3"
    ):
        fuzzy.load_fis(tmp_path / "bad.fis")
    assert (
        fuzzy.load_fis(ROOT / "tests" / "data" / "pd_rule_base.fis").to_fis() == fuzzy.pd_rule_base().to_fis()
    )


def test_to_header_matches_checked_in_headers(tmp_path):
    """The doctest suite compiles these headers; they must be what to_header writes today."""
    for scalar, fname, kw in [
        ("double", "pd49_double", {}),
        ("fixed", "pd49_fixed", {}),
        ("float", "pd49_exact_float", {"integration": "exact"}),
    ]:
        out = tmp_path / f"{fname}.hpp"
        fuzzy.to_header(fuzzy.pd_rule_base(**kw), out, scalar=scalar, name=fname)
        assert out.read_text() == (ROOT / "tests" / "data" / "fuzzy" / f"{fname}.hpp").read_text()
    hedged = ROOT / "tests" / "data" / "fuzzy" / "hedged.fis"  # Octave's hedges
    fuzzy.to_header(
        fuzzy.load_fis(hedged), tmp_path / "hedged_fixed.hpp", scalar="fixed", name="hedged_fixed"
    )
    assert (tmp_path / "hedged_fixed.hpp").read_text() == hedged.with_name("hedged_fixed.hpp").read_text()


def three_rule_system():
    fs = fuzzy.System("three", defuzz="centroid")
    terms = {"N": ("trimf", [-1, -1, 0]), "Z": ("trimf", [-1, 0, 1]), "P": ("trimf", [0, 1, 1])}
    fs.add_input("e", (-1, 1), terms)
    fs.add_output("u", (-1, 1), terms)
    for t in terms:
        fs.add_rule(f"if e is {t} then u is {t}")
    return fs


@pytest.mark.slow
@pytest.mark.parametrize(
    "define, needed",
    [
        ("FUZZYARM_FUZZY_MAX_RULES=2", "FUZZYARM_FUZZY_MAX_RULES >= 3"),
        ("FUZZYARM_FUZZY_MAX_INPUT_TERMS=2", "FUZZYARM_FUZZY_MAX_INPUT_TERMS >= 3"),
        ("FUZZYARM_FUZZY_MAX_TERMS=2", "FUZZYARM_FUZZY_MAX_TERMS >= 3"),
    ],
)
def test_generated_header_refuses_a_build_with_lower_limits(tmp_path, define, needed):
    """A header compiled with engine limits below its system's needs is a compile error naming the
    limit and the value (before, a 3-rule system built with MAX_RULES = 2 wrote past a stack buffer)."""
    fuzzy.to_header(three_rule_system(), tmp_path / "three.hpp", scalar="double", name="three")
    src = tmp_path / "use.cpp"
    src.write_text(
        '#include "three.hpp"\n'
        "int main() {\n"
        "  double in[1] = {0.2}, out[1];\n"
        "  return fuzzyarm_generated::three::view.evaluate(in, out).rules_fired;\n"
        "}\n"
    )
    cxx = os.environ.get("CXX", "c++")
    compile_only = [
        cxx,
        "-std=c++17",
        "-fsyntax-only",
        f"-I{ROOT / 'cpp' / 'include'}",
        f"-I{tmp_path}",
        str(src),
    ]
    ok = subprocess.run(compile_only, capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr[-3000:]
    refused = subprocess.run([*compile_only, f"-D{define}"], capture_output=True, text=True)
    assert refused.returncode != 0
    assert f"fuzzy system three needs {needed}" in refused.stderr, refused.stderr[-3000:]
