"""MATLAB's dsigmf, psigmf, linsmf and linzmf (issue 14, point 4): shapes against scikit-fuzzy
and MATLAB's formulas, every integration mode against a fine grid, float and fixed point
against double, .fis round trips and parameter checks. fuzzylite: tests/test_fuzzy_fuzzylite.py."""

from __future__ import annotations

import numpy as np
import pytest
from fuzzyarm import fuzzy

X = np.linspace(-2.0, 12.0, 1401)


def one_term(kind, params, rng=(-2, 12)):
    fs = fuzzy.System("t")
    fs.add_input("x", rng, {"t": (kind, params)})
    fs.add_output("y", (0, 1), {"a": ("trimf", [0, 0.5, 1])})
    fs.add_rule("if x is t then y is a")
    return fs


def test_sigmoid_pairs_match_scikit_fuzzy():
    skfuzzy = pytest.importorskip("skfuzzy")
    for a1, c1, a2, c2 in [(5, 2, 5, 7), (2, 3, 8, 6), (-3, 4, -1, 9)]:
        ours = one_term("dsigmf", [a1, c1, a2, c2]).membership("x", X)[:, 0]
        # scikit-fuzzy: dsigmf(x, b1, c1, b2, c2) with b the centre and c the slope, no |.|
        np.testing.assert_allclose(ours, np.abs(skfuzzy.dsigmf(X, c1, a1, c2, a2)), atol=1e-15)
    for a1, c1, a2, c2 in [(2, 3, -5, 8), (4, 1, 1, 5)]:
        ours = one_term("psigmf", [a1, c1, a2, c2]).membership("x", X)[:, 0]
        np.testing.assert_allclose(ours, skfuzzy.psigmf(X, c1, a1, c2, a2), atol=1e-15)


def test_dsigmf_is_the_absolute_difference_where_the_sigmoids_cross():
    sig = lambda a, c: 1 / (1 + np.exp(-a * (X - c)))
    ours = one_term("dsigmf", [2, 4, -2, 6]).membership("x", X)[:, 0]
    raw = sig(2, 4) - sig(-2, 6)
    assert raw.min() < -0.9 and raw.max() > 0.9  # they cross at x = (2*4 + 2*6) / (2 + 2) = 5
    np.testing.assert_allclose(ours, np.abs(raw), atol=1e-15)


@pytest.mark.parametrize("a, b", [(2.0, 6.0), (4.0, 4.0)])
def test_linear_saturations_follow_matlab(a, b):
    """MATLAB: linsmf 0 below a, (x - a)/(b - a) on [a, b], 1 above b; a = b a step to 1 at a.
    linzmf mirrors it."""
    grid = np.append(X, [a, b])
    s = one_term("linsmf", [a, b]).membership("x", grid)[:, 0]
    z = one_term("linzmf", [a, b]).membership("x", grid)[:, 0]
    if a < b:
        np.testing.assert_allclose(s, np.clip((grid - a) / (b - a), 0, 1), atol=1e-15)
        np.testing.assert_allclose(z, np.clip((b - grid) / (b - a), 0, 1), atol=1e-15)
    else:
        np.testing.assert_array_equal(s, (grid >= a).astype(float))
        np.testing.assert_array_equal(z, (grid < a).astype(float))


def system_with_new_outputs(integration, resolution=101):
    fs = fuzzy.System("new", preset="max-min", defuzz="coa", integration=integration, resolution=resolution)
    fs.add_input(
        "e",
        (0, 10),
        {
            "lo": ("linzmf", [1, 5]),
            "mid": ("trimf", [2, 5, 8]),
            "hi": ("linsmf", [5, 9]),
            "step": ("linsmf", [7, 7]),
        },
    )
    fs.add_output(
        "u",
        (0, 1),
        {
            "d": ("dsigmf", [30, 0.15, 30, 0.45]),
            "p": ("psigmf", [25, 0.45, -25, 0.8]),
            "s": ("linsmf", [0.6, 0.9]),
            "z": ("linzmf", [0.1, 0.3]),
        },
    )
    for text in [
        "if e is lo then u is z",
        "if e is mid then u is d",
        "if e is hi then u is p",
        "if e is step then u is s",
    ]:
        fs.add_rule(text)
    return fs


def test_every_integration_mode_converges_to_the_fine_grid():
    inputs = np.linspace(0, 10, 201).reshape(-1, 1)
    fine = system_with_new_outputs("midpoint", 100001).evaluate_batch(inputs)
    exact = system_with_new_outputs("exact").evaluate_batch(inputs)
    # crossings of a level are found by Newton; where two curved rule outputs cross (max) the kink
    # is left to the dense quadrature, as for every curved shape: measured 2.6e-7
    assert np.max(np.abs(exact - fine)) < 1e-6
    for mode, tol in (("matlab", 5e-3), ("midpoint", 5e-3)):
        coarse = system_with_new_outputs(mode, 1001).evaluate_batch(inputs)
        assert np.max(np.abs(coarse - fine)) < tol, mode
    for preset in ("sum-min", "max-bounded-product", "max-algebraic-sum"):
        a = system_with_new_outputs("exact")
        a.configure(preset=preset)
        b = system_with_new_outputs("midpoint", 100001)
        b.configure(preset=preset)
        assert np.max(np.abs(a.evaluate_batch(inputs) - b.evaluate_batch(inputs))) < 1e-6, preset


def test_float_and_fixed_point_follow_double():
    inputs = np.linspace(0, 10, 401).reshape(-1, 1)
    fs = system_with_new_outputs("matlab")
    double = fs.evaluate_batch(inputs)
    assert np.max(np.abs(fs.evaluate_batch(inputs, scalar="float") - double)) < 1e-5
    # Q16.16: linsmf/linzmf inputs from compiled reciprocals; the outputs from sampled tables
    assert np.max(np.abs(fs.evaluate_batch(inputs, scalar="fixed") - double)) < 2e-3
    curved_input = one_term("dsigmf", [3, 2, 2, 7])
    with pytest.raises(ValueError, match="fixed point supports only piecewise-linear inputs"):
        curved_input.evaluate_batch(np.zeros((1, 1)), scalar="fixed")


def test_fis_round_trip_and_parameter_checks(tmp_path):
    fs = system_with_new_outputs("matlab")
    path = tmp_path / "new.fis"
    fuzzy.save_fis(fs, path)
    text = path.read_text()
    assert "'dsigmf',[30 0.15 30 0.45]" in text and "'linsmf',[7 7]" in text
    back = fuzzy.load_fis(path)
    assert back.to_fis() == text
    inputs = np.linspace(0, 10, 51).reshape(-1, 1)
    back.configure(input_policy="clamp")
    np.testing.assert_array_equal(back.evaluate_batch(inputs), fs.evaluate_batch(inputs))
    for kind, params, message in [
        ("linsmf", [5, 2], r"linsmf \[5 2\] needs a <= b"),
        ("linzmf", [1], r"\(linzmf\) has 1 parameters, needs 2"),
        ("dsigmf", [0, 1, 2, 3], r"dsigmf \[0 1 2 3\] needs slopes a1 != 0 and a2 != 0"),
        ("psigmf", [1, 2, 3], r"\(psigmf\) has 3 parameters, needs 4"),
    ]:
        with pytest.raises(ValueError, match=message):
            one_term(kind, params).validate()
    with pytest.raises(ValueError, match=r"unknown membership function 'dsig' \(trimf, .*linsmf, linzmf\)"):
        one_term("dsig", [1, 2])
