"""fuzzyarm.fuzzy against scikit-fuzzy's control API (an independent implementation).

scikit-fuzzy 0.5 samples each output term on its universe array, adds the points where each
term's interpolant equals its cut level (rule strength), and integrates the piecewise-linear
interpolation of the aggregated set over that upsampled grid. We put every vertex of the
output terms on its grid, so its terms are exact and:
  * mom/som/lom: its interpolated value at an added cut point can miss the maximum by an ulp,
    and it compares with ==, so its plateau ends snap to grid points: within one step h of
    our `exact` plateau (measured: up to ~0.96 h);
  * centroid/bisector differ only where two clipped sets cross between grid points (kinks
    scikit-fuzzy does not add), O(h^2): the test checks the residue is small and shrinks ~4x
    when the grid is refined 2x, i.e. it is scikit-fuzzy's discretisation, not a disagreement.
"""

from __future__ import annotations

import numpy as np
import pytest

skfuzzy = pytest.importorskip("skfuzzy")
from fuzzyarm import fuzzy  # noqa: E402
from skfuzzy import control as ctrl  # noqa: E402

LABELS = ["NB", "NM", "NS", "Z", "PS", "PM", "PB"]


def sk_pd(n_out, method):
    """The PD rule base written with scikit-fuzzy (inputs on a grid holding every vertex k/3)."""
    uin = np.linspace(-1, 1, 601)
    uout = np.linspace(-1, 1, n_out)
    e, de = ctrl.Antecedent(uin, "e"), ctrl.Antecedent(uin, "de")
    u = ctrl.Consequent(uout, "u", defuzzify_method=method)
    for var in (e, de, u):
        for k, lab in enumerate(LABELS):
            a = -1.0 if k == 0 else (k - 4) / 3.0
            b = (k - 3) / 3.0
            c = 1.0 if k == 6 else (k - 2) / 3.0
            var[lab] = skfuzzy.trimf(var.universe, [a, b, c])
    rules = []
    for i in range(-3, 4):
        for j in range(-3, 4):
            k = min(3, max(-3, i + j))
            rules.append(ctrl.Rule(e[LABELS[i + 3]] & de[LABELS[j + 3]], u[LABELS[k + 3]]))
    return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules))


def sk_eval(sim, inputs, names, out):
    ys = []
    for x in inputs:
        for n, v in zip(names, x):
            sim.input[n] = v
        sim.compute()
        ys.append(sim.output[out])
    return np.array(ys)


def inputs_pd(n, seed):
    return np.random.default_rng(seed).uniform(-0.999, 0.999, (n, 2))


@pytest.mark.parametrize("method", ["mom", "som", "lom"])
def test_pd_maxima_match_skfuzzy(method):
    X = inputs_pd(60, 1)
    ys = sk_eval(sk_pd(601, method), X, ["e", "de"], "u")
    ours = fuzzy.pd_rule_base(defuzz=method, integration="exact").evaluate_batch(X)[:, 0]
    err = np.max(np.abs(ours - ys))
    print(f"pd {method}: max |ours - skfuzzy| = {err:.2e} (601 pts)")
    assert err < 1.0 / 300


@pytest.mark.slow  # scikit-fuzzy's control system, point by point: 6-14 s; CI runs it
@pytest.mark.parametrize("method", ["centroid", "bisector"])
def test_pd_centroid_bisector_agree_up_to_skfuzzy_grid(method):
    X = inputs_pd(150 if method == "centroid" else 60, 2)
    ours = fuzzy.pd_rule_base(
        defuzz="coa" if method == "centroid" else "bisector", integration="exact"
    ).evaluate_batch(X)[:, 0]
    err1 = np.max(np.abs(sk_eval(sk_pd(601, method), X, ["e", "de"], "u") - ours))
    err2 = np.max(np.abs(sk_eval(sk_pd(1201, method), X, ["e", "de"], "u") - ours))
    print(f"pd {method}: max |ours - skfuzzy| = {err1:.2e} (601 pts), {err2:.2e} (1201 pts)")
    assert err1 < 5e-5 and err2 < 1.5e-5
    assert err2 < err1 / 2.5  # second-order convergence of scikit-fuzzy's discretisation


def sk_tipping(n_out, method):
    """scikit-fuzzy's tipping example (quality, service -> tip), with a finer output universe."""
    quality = ctrl.Antecedent(np.arange(0, 11, 1), "quality")
    service = ctrl.Antecedent(np.arange(0, 11, 1), "service")
    tip = ctrl.Consequent(np.linspace(0, 25, n_out), "tip", defuzzify_method=method)
    quality.automf(3)
    service.automf(3)
    tip["low"] = skfuzzy.trimf(tip.universe, [0, 0, 13])
    tip["medium"] = skfuzzy.trimf(tip.universe, [0, 13, 25])
    tip["high"] = skfuzzy.trimf(tip.universe, [13, 25, 25])
    rules = [
        ctrl.Rule(quality["poor"] | service["poor"], tip["low"]),
        ctrl.Rule(service["average"], tip["medium"]),
        ctrl.Rule(service["good"] | quality["good"], tip["high"]),
    ]
    return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules))


def our_tipping(defuzz, integration, resolution=101):
    fs = fuzzy.System(
        "tipping", preset="max-min", defuzz=defuzz, integration=integration, resolution=resolution
    )
    three = {"poor": ("trimf", [0, 0, 5]), "average": ("trimf", [0, 5, 10]), "good": ("trimf", [5, 10, 10])}
    fs.add_input("quality", (0, 10), three)
    fs.add_input("service", (0, 10), three)
    fs.add_output(
        "tip",
        (0, 25),
        {"low": ("trimf", [0, 0, 13]), "medium": ("trimf", [0, 13, 25]), "high": ("trimf", [13, 25, 25])},
    )
    fs.add_rule("if quality is poor or service is poor then tip is low")
    fs.add_rule("if service is average then tip is medium")
    fs.add_rule("if service is good or quality is good then tip is high")
    return fs


def test_tipping_all_defuzzifiers():
    X = np.random.default_rng(3).uniform(0, 10, (200, 2))
    for method in ["mom", "som", "lom"]:
        ys = sk_eval(sk_tipping(251, method), X[:50], ["quality", "service"], "tip")
        ours = our_tipping(method, "exact").evaluate_batch(X[:50])[:, 0]
        err = np.max(np.abs(ours - ys))
        print(f"tipping {method}: max |ours - skfuzzy| = {err:.2e} (251 pts on [0, 25])")
        assert err < 0.1, method
    for method, ours_name in [("centroid", "coa"), ("bisector", "bisector")]:
        n = 200 if method == "centroid" else 60
        ours = our_tipping(ours_name, "exact").evaluate_batch(X[:n])[:, 0]
        err1 = np.max(np.abs(sk_eval(sk_tipping(251, method), X[:n], ["quality", "service"], "tip") - ours))
        err2 = np.max(np.abs(sk_eval(sk_tipping(501, method), X[:n], ["quality", "service"], "tip") - ours))
        print(
            f"tipping {method}: max |ours - skfuzzy| = {err1:.2e} (251 pts), {err2:.2e} (501 pts) on [0, 25]"
        )
        assert err1 < 2e-3 and err2 < err1 / 2.5, method
