"""Property tests (hypothesis): finite outputs inside the universe; monotone rule bases give
monotone outputs."""

from __future__ import annotations

import numpy as np
from fuzzyarm import fuzzy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

KINDS = ["trimf", "trapmf", "gbellmf", "gaussmf", "gauss2mf", "sigmf", "smf", "zmf", "pimf"]
OPS = [
    ("min", "max"),
    ("prod", "max"),
    ("bounded_prod", "max"),
    ("drastic_prod", "max"),
    ("min", "sum"),
    ("min", "bounded_sum"),
    ("min", "probor"),
    ("min", "drastic_sum"),
    ("kleene_dienes", "min"),
]


@st.composite
def term(draw, lo, hi):
    kind = draw(st.sampled_from(KINDS))
    w = hi - lo
    pts = sorted(draw(st.lists(st.floats(lo - 0.3 * w, hi + 0.3 * w), min_size=4, max_size=4)))
    width = draw(st.floats(0.02 * w, w))
    if kind == "trimf":
        p = pts[:3]
        if p[2] - p[0] < 1e-3 * w:
            p = [p[0], p[0] + 0.01 * w, p[0] + 0.02 * w]
    elif kind == "trapmf":
        p = pts
        if p[3] - p[0] < 1e-3 * w:
            p = [p[0], p[0] + 0.01 * w, p[0] + 0.02 * w, p[0] + 0.03 * w]
    elif kind == "gbellmf":
        p = [width, draw(st.floats(0.5, 5)), pts[1]]
    elif kind == "gaussmf":
        p = [width, pts[1]]
    elif kind == "gauss2mf":
        p = [width, pts[1], draw(st.floats(0.02 * w, w)), pts[2]]
    elif kind == "sigmf":
        p = [draw(st.sampled_from([-1, 1])) * draw(st.floats(1 / w, 50 / w)), pts[1]]
    elif kind in ("smf", "zmf"):
        p = [pts[1], pts[1] + width]
    else:
        p = [pts[0], pts[0] + width / 2, pts[0] + width, pts[0] + 1.5 * width]
    return kind, [float(v) for v in p]


@st.composite
def systems(draw):
    imp, agg = draw(st.sampled_from(OPS))
    defuzz = draw(st.sampled_from(["cog", "coa", "bisector", "mom", "som", "lom"]))
    integration = draw(st.sampled_from(["matlab", "midpoint", "exact"]))
    fs = fuzzy.System(
        "h",
        and_method=draw(st.sampled_from(["min", "prod"])),
        or_method=draw(st.sampled_from(["max", "probor"])),
        implication=imp,
        aggregation=agg,
        defuzz=defuzz,
        integration=integration,
        resolution=draw(st.integers(2, 300)),
    )
    n_in = draw(st.integers(1, 3))
    sizes = []
    for i in range(n_in + 1):
        lo = draw(st.floats(-100, 100))
        hi = lo + draw(st.floats(0.1, 100))
        n = draw(st.integers(1, 5))
        terms = {f"t{k}": draw(term(lo, hi)) for k in range(n)}
        (fs.add_input if i < n_in else fs.add_output)(f"v{i}", (lo, hi), terms)
        sizes.append(n)
    for _ in range(draw(st.integers(1, 10))):
        ant = [draw(st.integers(-s, s)) for s in sizes[:-1]]
        if all(a == 0 for a in ant):
            ant[0] = 1
        con = [draw(st.integers(1, sizes[-1])) * draw(st.sampled_from([1, 1, 1, -1]))]
        fs.add_rule_row(ant, con, draw(st.floats(0, 1)), draw(st.sampled_from(["and", "or"])))
    return fs


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(systems(), st.data())
def test_outputs_finite_and_inside_universe(fs, data):
    ranges = [fs.range(n) for n in fs.input_names]
    X = np.array([[data.draw(st.floats(lo - 1, hi + 1)) for (lo, hi) in ranges] for _ in range(5)])
    Y, counts = fs.evaluate_batch(X, return_counts=True)
    lo, hi = fs.range(fs.output_names[0])
    assert np.all(np.isfinite(Y))
    assert np.all((Y >= lo) & (Y <= hi))
    assert np.all((counts == 0) | (counts == 1))


def partition(draw, n, even):
    if even:
        centres = list(np.linspace(0, 1, n))
    else:
        cuts = sorted(draw(st.lists(st.floats(0.05, 0.95), min_size=n - 2, max_size=n - 2)))
        centres = [0.0, *cuts, 1.0]
        if min(np.diff(centres)) < 0.04:
            centres = list(np.linspace(0, 1, n))
    part = {}
    for k, c in enumerate(centres):
        a = centres[k - 1] if k > 0 else 0.0
        b = centres[k + 1] if k + 1 < n else 1.0
        part[f"t{k}"] = ("trimf", [float(a), float(c), float(b)])
    return part


@st.composite
def monotone_systems(draw):
    """Rule k: if x is A_k then y is B_k, A and B Ruspini partitions of triangles, so the rule base
    is increasing. With product implication and centre of sums the output is a ratio of
    weighted, ordered term moments (monotone for any partitions); max-min COA is checked on
    evenly spaced partitions (the paper's case) in exact mode: its discrete (matlab/midpoint)
    sums can dip by ~1e-7 between grid points, which hypothesis finds."""
    n = draw(st.integers(2, 7))
    cfg = draw(st.sampled_from([("prod", "max", "cog"), ("prod", "sum", "coa"), ("min", "max", "coa")]))
    even = cfg[0] == "min"
    fs = fuzzy.System(
        "mono",
        implication=cfg[0],
        aggregation=cfg[1],
        defuzz=cfg[2],
        integration="exact" if even else draw(st.sampled_from(["exact", "matlab", "midpoint"])),
    )
    fs.add_input("x", (0, 1), partition(draw, n, even))
    fs.add_output("y", (0, 1), partition(draw, n, even))
    for k in range(n):
        fs.add_rule(f"if x is t{k} then y is t{k}")
    return fs


@settings(max_examples=150, deadline=None)
@given(monotone_systems())
def test_monotone_rule_base_gives_monotone_output(fs):
    x = np.linspace(0, 1, 2001)[:, None]
    y = fs.evaluate_batch(x)[:, 0]
    assert np.all(np.diff(y) >= -1e-12), (fs.to_fis(), float(np.min(np.diff(y))))
