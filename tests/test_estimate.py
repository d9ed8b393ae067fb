"""The fuzzy basis-function expansion (fuzzy/basis.hpp) and the B + C estimator (fuzzyarm.estimate).

Oracles: scikit-fuzzy's trimf for the grid's membership degrees, numpy for the dense regressor
matrix and its least squares, the plant's own B + C (known in simulation) for the estimate.
"""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest
from conftest import ROOT
from fuzzyarm import _core, control, estimate, models, sim

skfuzzy = pytest.importorskip("skfuzzy")

AXES = [(-1.0, 1.0, 5), (-2.0, 4.0, 4), (0.5, 2.5, 3)]


def dense_activations(axes, X):
    """Z (n, rules): products of scikit-fuzzy triangle degrees over a C-order grid, normalized
    (eq. 28); inputs clamped to their ranges as documented."""
    per_input = []
    for k, (lo, hi, terms) in enumerate(axes):
        x = np.clip(X[:, k], lo, hi)
        peaks = np.linspace(lo, hi, terms)
        step = peaks[1] - peaks[0]
        per_input.append(np.column_stack([skfuzzy.trimf(x, [p - step, p, p + step]) for p in peaks]))
    Z = np.ones((len(X), 1))
    for D in per_input:
        Z = (Z[:, :, None] * D[:, None, :]).reshape(len(X), -1)
    return Z / Z.sum(axis=1, keepdims=True)


def test_activations_and_outputs_equal_the_dense_expansion_on_scikit_fuzzy_triangles():
    rng = np.random.default_rng(3)
    b = _core.fuzzy.BasisExpansion(AXES, 2)
    assert b.num_rules == 5 * 4 * 3 and b.axes == AXES
    X = np.column_stack([rng.uniform(lo - 0.5, hi + 0.5, 4000) for lo, hi, _ in AXES])
    X[:5] = [
        [lo for lo, _, _ in AXES],
        [hi for _, hi, _ in AXES],
        [0.5, 0.0, 1.5],
        [0, 0.5, 0.5],
        [1, 4, 2.5],
    ]
    Z = dense_activations(AXES, X)
    rules, zeta = b.activations_batch(X)
    assert rules.shape == zeta.shape == (len(X), 8)
    sparse = np.zeros_like(Z)
    for c in range(8):
        used = rules[:, c] >= 0
        np.add.at(sparse, (np.nonzero(used)[0], rules[used, c]), zeta[used, c])
    np.testing.assert_allclose(sparse, Z, atol=1e-12)
    # Only the firing rules are visited: never more than 2^d, and none with zero activation.
    assert (rules >= 0).sum(axis=1).max() == 8
    assert np.all(zeta[rules >= 0] > 0)
    assert (rules[0] >= 0).sum() == 1 and (rules[2] >= 0).sum() == 1  # on the grid's peaks
    theta = rng.normal(size=(2, b.num_rules))
    b.theta = theta
    np.testing.assert_allclose(b.evaluate_batch(X), Z @ theta.T, atol=1e-12)
    np.testing.assert_allclose(b.theta, theta)
    assert b.out_of_range(X).tolist() == [
        bool(np.any((X[i] < [a[0] for a in AXES]) | (X[i] > [a[1] for a in AXES]))) for i in range(len(X))
    ]


def test_float_and_q16_16_evaluate_as_double_within_their_resolution():
    rng = np.random.default_rng(4)
    theta = rng.uniform(-20, 20, size=(3, 60))
    b = _core.fuzzy.BasisExpansion(AXES, 3, theta=theta)
    X = np.column_stack([rng.uniform(lo, hi, 3000) for lo, hi, _ in AXES])
    exact = b.evaluate_batch(X)
    assert np.abs(b.evaluate_batch(X, scalar="float") - exact).max() < 2e-5 * 20
    # Q16.16: input and degree rounding of 2^-16 on each of three inputs, times |theta| <= 20.
    err = np.abs(b.evaluate_batch(X, scalar="fixed") - exact).max()
    assert err < 3 * 3 * 20 * 2.0**-16, err
    assert err > 0  # it is the fixed-point path, not the double one


def test_normal_equations_equal_the_dense_regressor_products():
    rng = np.random.default_rng(5)
    b = _core.fuzzy.BasisExpansion(AXES, 2)
    X = np.column_stack([rng.uniform(lo, hi, 2000) for lo, hi, _ in AXES])
    Y = rng.normal(size=(2000, 2))
    ZtZ, ZtY = b.normal_equations(X, Y)
    Z = dense_activations(AXES, X)
    np.testing.assert_allclose(ZtZ, Z.T @ Z, atol=1e-10)
    np.testing.assert_allclose(ZtY, Z.T @ Y, atol=1e-10)


@pytest.mark.parametrize(
    "axes, outputs, theta, error, match",
    [
        ([(-1, 1, 1)], 1, None, ValueError, r"input 0 has terms = 1; must be in \[2, 64\]"),
        ([(1, -1, 3)], 1, None, ValueError, r"input 0 range is \[1, -1\]"),
        ([(0, float("nan"), 3)], 1, None, ValueError, "input 0 range"),
        ([(-1, 1, 3)] * 7, 1, None, ValueError, r"num_inputs is 7; must be in \[1, 6\]"),
        ([(-1, 1, 3)], 0, None, ValueError, "num_outputs must be >= 1, got 0"),
        ([(-1, 1, 3)], 1, np.zeros((1, 4)), ValueError, r"theta must have shape \(1, 3\), got \(1, 4\)"),
        ([(-1, 1, 3)], 1, [[0, np.inf, 0]], ValueError, r"theta\[1\] is inf"),
        ("abc", 1, None, TypeError, "axes must be a sequence"),
        ([(-1, 1)], 1, None, TypeError, r"axes\[0\] must be \(low, high, terms\)"),
        ([(-1, 1, 2.5)], 1, None, TypeError, r"axes\[0\] terms must be an integer"),
        ([(-1, "x", 3)], 1, None, TypeError, r"axes\[0\] high must be a number"),
    ],
)
def test_bad_configurations_raise_naming_the_value(axes, outputs, theta, error, match):
    with pytest.raises(error, match=match):
        _core.fuzzy.BasisExpansion(axes, outputs, theta=theta)


def test_bad_inputs_raise_naming_the_entry():
    b = _core.fuzzy.BasisExpansion([(-1, 1, 3), (-1, 1, 3)], 1)
    with pytest.raises(ValueError, match=r"X has shape \(4, 3\); expected \(n, 2\)"):
        b.evaluate_batch(np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"X\[1, 0\] is nan; inputs must be finite"):
        b.activations_batch([[0, 0], [np.nan, 0]])
    with pytest.raises(ValueError, match=r"Y has shape \(2, 2\); expected \(2, 1\)"):
        b.normal_equations(np.zeros((2, 2)), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="scalar must be 'double', 'float' or 'fixed'"):
        b.evaluate_batch(np.zeros((1, 2)), scalar="half")
    with pytest.raises(ValueError, match=r"theta must have shape \(1, 9\)"):
        b.theta = np.zeros(9)


def test_dynamics_terms_batch_equal_the_per_sample_terms_and_sum_to_the_inverse_dynamics():
    rng = np.random.default_rng(6)
    for arm in (models.pelican(), models.puma560()):
        n = arm.dof
        q, qd, qdd = (rng.normal(size=(50, n)) for _ in range(3))
        terms = arm.dynamics_terms_batch(q, qd, qdd)
        for i in (0, 17, 49):
            np.testing.assert_allclose(terms["inertial"][i], arm.mass_matrix(q[i]) @ qdd[i], atol=1e-12)
            np.testing.assert_allclose(
                terms["coriolis_centrifugal"][i], arm.coriolis_centrifugal(q[i], qd[i]), atol=1e-12
            )
            np.testing.assert_allclose(terms["gravity"][i], arm.gravity(q[i]), atol=1e-12)
            total = sum(terms[k][i] for k in ("inertial", "coriolis_centrifugal", "gravity", "friction"))
            np.testing.assert_allclose(total, arm.inverse_dynamics(q[i], qd[i], qdd[i]), atol=1e-10)
        with pytest.raises(ValueError, match=rf"qd has shape \(49, ?{n}\); expected \(50, {n}\), like q"):
            arm.dynamics_terms_batch(q, qd[:49], qdd)


def test_fit_recovers_consequents_the_data_were_made_with():
    # A target inside the span of the expansion is fitted exactly (ridge 0): the check can fail.
    rng = np.random.default_rng(7)
    plant = models.pelican()
    n = 20000
    q = rng.uniform(-1, 1, (n, 2))
    qd = rng.uniform(-3, 3, (n, 2))
    qdd = rng.normal(size=(n, 2))
    names = ["q2", "qd1", "qd2"]
    axes = [(-1.0, 1.0, 4), (-3.0, 3.0, 5), (-3.0, 3.0, 5)]
    truth = _core.fuzzy.BasisExpansion(axes, 2, theta=rng.normal(size=(2, 100)))
    terms = plant.dynamics_terms_batch(q, qd, qdd)
    tau = terms["inertial"] + terms["gravity"] + truth.evaluate_batch(estimate.state_inputs(names, q, qd))
    fitted = estimate.fit(
        plant,
        {"q": q, "qd": qd, "qdd": qdd, "tau": tau},
        inputs=names,
        terms=[4, 5, 5],
        ranges=[a[:2] for a in axes],
        ridge=0.0,
    )
    assert fitted.rules_fired == 100 and fitted.samples == n
    np.testing.assert_allclose(fitted.expansion.theta, truth.theta, atol=1e-8)


def _sinusoid_samples(plant, offset, amplitude, frequency, phase, duration=8.0):
    ctrl = control.ComputedTorque(plant)
    q0 = np.asarray(offset) + np.asarray(amplitude) * np.sin(phase)
    res = sim.simulate(plant, ctrl, sim.sinusoid(offset, amplitude, frequency, phase), duration, q0=q0)
    return estimate.samples_from_result(res)


# A held-out fast sinusoid: (offset, amplitude, frequency, phase), none of the training ones.
FAST = ([0.1, 0.1], [1.1, 1.3], [0.45, 0.7], [0.3, 0.8])


def _training_samples(plant):
    """Six fast sinusoids of random offset, amplitude, frequency and phase, concatenated."""
    rng = np.random.default_rng(1)
    runs = [
        _sinusoid_samples(
            plant,
            rng.uniform(-0.5, 0.5, 2),
            rng.uniform(0.8, 1.6, 2),
            rng.uniform(0.3, 0.9, 2),
            rng.uniform(0, 6, 2),
        )
        for _ in range(6)
    ]
    return {k: np.concatenate([r[k] for r in runs]) for k in runs[0]}


def test_the_fit_approximates_the_pelicans_true_b_plus_c_on_held_out_trajectories():
    plant = models.pelican()
    train = _training_samples(plant)
    # The target is the true B + C (the model is the plant, no friction), up to the log's
    # zero-order-hold differencing.
    truth = plant.dynamics_terms_batch(train["q"], train["qd"], train["qdd"])["coriolis_centrifugal"]
    y = estimate.targets(plant, train["q"], train["qd"], train["qdd"], train["tau"])
    assert np.abs(y - truth).max() < 1e-3 * np.abs(truth).max()
    fitted = estimate.fit(plant, train)
    assert fitted.inputs == ["q2", "qd1", "qd2"] and fitted.expansion.num_rules == 7**3
    for held_out in (
        FAST,
        ([-0.3, 0.4], [0.9, 1.2], [0.7, 0.4], [2.0, 1.0]),
    ):
        test = _sinusoid_samples(plant, *held_out)
        bc = plant.dynamics_terms_batch(test["q"], test["qd"], test["qdd"])["coriolis_centrifugal"]
        relative = fitted.rms_error(test["q"], test["qd"], bc) / np.sqrt(np.mean(bc**2, axis=0))
        assert np.all(relative < 0.10), relative
        # B + C is a real share of the torque on these motions (joint 2 above all).
        assert np.sqrt(np.mean(bc[:, 1] ** 2)) > 0.1 * np.sqrt(np.mean(test["tau"][:, 1] ** 2))


def test_estimator_inputs_and_samples_are_checked():
    plant = models.pelican()
    assert estimate.default_inputs(plant) == ["q2", "qd1", "qd2"]
    assert estimate.default_inputs(models.puma560()) == ["q2", "q3", "qd1", "qd2", "qd3"]
    with pytest.raises(ValueError, match=r"input 'q3' is not q<i> or qd<i> with i in 1..2"):
        estimate.state_inputs(["q3"], np.zeros((2, 2)), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="t must increase strictly"):
        estimate.samples_from_log([0, 1, 1], np.zeros((3, 2)), np.zeros((3, 2)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"tau\[1, 0\] is nan"):
        estimate.samples_from_log(
            [0, 1, 2], np.zeros((3, 2)), np.zeros((3, 2)), [[0, 0], [np.nan, 0], [0, 0]]
        )
    with pytest.raises(ValueError, match=r"q has shape \(3,\); expected \(n, N\)"):
        estimate.samples_from_log([0, 1, 2], [0, 0, 0], np.zeros((3, 2)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="samples lacks"):
        estimate.fit(plant, {"q": np.zeros((3, 2))})
    with pytest.raises(
        TypeError, match=r"arm must be an arm model \(fuzzyarm.models.Arm2, Arm6, Arm7 or ArmAny"
    ):
        estimate.default_inputs("pelican")
    s = estimate.samples_from_log(
        [0.0, 0.5, 1.5], [[0, 0], [1, 2], [3, 4]], [[0, 0], [2, 2], [2, 6]], np.ones((3, 2))
    )
    np.testing.assert_allclose(s["qdd"], [[4, 4], [0, 4]])
    np.testing.assert_allclose(s["q"], [[0.5, 1], [2, 3]])
    assert s["tau"].shape == (2, 2)


# ---- the basis term in the controller (eq. 26 with Theta zeta(q, qd)) --------------------------


def _fitted_pelican():
    plant = models.pelican()
    return plant, estimate.fit(plant, _training_samples(plant))


def test_the_controller_adds_the_fitted_term_to_the_law_without_fuzzy_torque():
    plant, fitted = _fitted_pelican()
    with_term = control.FuzzyPDGravity(plant, fuzzy_system=fitted)
    without = control.FuzzyPDGravity(plant, theta=0.0)
    assert isinstance(with_term, control.FuzzyPDGravity) and without.basis_expansion is None
    np.testing.assert_array_equal(with_term.basis_expansion.theta, fitted.expansion.theta)
    rng = np.random.default_rng(8)
    for _ in range(5):
        q, qd, q_d = rng.uniform(-1, 1, 2), rng.uniform(-3, 3, 2), rng.uniform(-1, 1, 2)
        with_term.reset()
        without.reset()
        delta = with_term.update(q, qd, q_d) - without.update(q, qd, q_d)
        expected = fitted.predict(q[None, :], qd[None, :])[0]
        np.testing.assert_allclose(delta, expected, atol=1e-12)
        np.testing.assert_allclose(with_term.fuzzy_torque, expected, atol=1e-12)
    with pytest.raises(TypeError, match="needs its inputs"):
        control.FuzzyPDGravity(plant, fuzzy_system=fitted.expansion)
    with pytest.raises(ValueError, match="input 'q3' is not q<i> or qd<i>"):
        control.FuzzyPDGravity(plant, fuzzy_system=estimate.BasisTerm(fitted.expansion, ["q3", "qd1", "qd2"]))
    # The compiled class names its basis arguments too (no pybind11 cast message).
    compiled = type(with_term)
    with pytest.raises(TypeError, match="basis_sources must be a sequence, got 5"):
        compiled(plant, {}, fitted.expansion, 5)
    with pytest.raises(TypeError, match="basis_adaptation must be a sequence, got 7"):
        compiled(plant, {}, fitted.expansion, [1, 2, 3], 7)
    with pytest.raises(ValueError, match="basis term: gamma is -1; must be >= 0"):
        control.FuzzyPDGravity(plant, fuzzy_system=fitted.term(gamma=-1.0))


def test_the_learned_term_cuts_the_tracking_error_of_the_same_law_on_a_held_out_fast_sinusoid():
    # Same gains, same law; the only difference is tau_fuzzy = the fitted estimate of B + C.
    plant, fitted = _fitted_pelican()
    offset, amplitude, frequency, phase = FAST
    reference = sim.sinusoid(offset, amplitude, frequency, phase)
    q0 = np.asarray(offset) + np.asarray(amplitude) * np.sin(phase)
    runs = {
        name: sim.simulate(plant, c, reference, 8.0, q0=q0)
        for name, c in {
            "none": control.FuzzyPDGravity(plant, theta=0.0),
            "learned": control.FuzzyPDGravity(plant, fuzzy_system=fitted),
        }.items()
    }
    ratio = np.asarray(runs["learned"].itae) / np.asarray(runs["none"].itae)
    assert np.all(ratio < 0.5), ratio


def test_the_online_law_learns_b_plus_c_on_a_repeated_motion_and_stays_bounded_under_disturbance():
    plant = models.pelican()
    zero = _core.fuzzy.BasisExpansion([(-2.5, 2.5, 7), (-8.0, 8.0, 7), (-10.0, 10.0, 7)], 2)
    offset, amplitude = [0.1, 0.1], [1.1, 1.3]
    reference = sim.sinusoid(offset, amplitude, [0.5, 0.5], [0.0, 0.0])  # period 2 s
    term = estimate.BasisTerm(zero, ["q2", "qd1", "qd2"], gamma=20.0, bound=5.0, dead_zone=0.01)
    run = sim.simulate(plant, control.FuzzyPDGravity(plant, fuzzy_system=term), reference, 20.0, q0=offset)
    q, qd = np.asarray(run.q), np.asarray(run.qd)
    bc = plant.dynamics_terms_batch(q, qd, np.zeros_like(q))["coriolis_centrifugal"]
    err = np.asarray(run.fuzzy_torque) - bc
    first, last = (np.sqrt(np.mean(err[k : k + 2000] ** 2, axis=0)) for k in (0, 18000))
    assert np.all(last < 0.5 * first), (first, last)
    # The paper's 40 % torque disturbance, with a far larger gain: the projection holds.
    sigma = sim.paper_disturbance(plant, [1.2, 1.4])
    for gamma in (20.0, 1e4):
        noisy = estimate.BasisTerm(zero, ["q2", "qd1", "qd2"], gamma=gamma, bound=5.0, dead_zone=0.01)
        run = sim.simulate(
            plant,
            control.FuzzyPDGravity(plant, fuzzy_system=noisy),
            reference,
            10.0,
            q0=offset,
            injection="torque",
            disturbance_sigma=sigma,
            seed=3,
        )
        tau_f = np.asarray(run.fuzzy_torque)
        assert not run.diverged and np.all(np.isfinite(tau_f))
        assert np.abs(tau_f).max() <= 5.0 + 1e-9


@pytest.mark.slow
def test_the_generated_header_evaluates_as_the_expansion(tmp_path):
    # The firmware path (fuzzy/basis_header.hpp): a fitted-like expansion written as a header,
    # compiled by the host compiler and evaluated through its BasisView, equals evaluate_batch in
    # that scalar type exactly (tests/test_embedded.py runs the Q16.16 one under QEMU).
    cxx = shutil.which("c++") or shutil.which("g++")
    if cxx is None:
        pytest.skip("no C++ compiler")
    rng = np.random.default_rng(9)
    b = _core.fuzzy.BasisExpansion(AXES, 2, theta=rng.uniform(-30, 30, size=(2, 60)))
    X = np.column_stack([rng.uniform(lo - 0.2, hi + 0.2, 50) for lo, hi, _ in AXES])
    for scalar, ctype, to_raw in (
        ("fixed", "fuzzyarm::fuzzy::Fixed", "Fixed::from_double"),
        ("float", "float", "float"),
    ):
        (tmp_path / "gen.hpp").write_text(b.header_source("gen", scalar))
        rows = ",\n".join("{" + ", ".join(repr(float(v)) for v in x) + "}" for x in X)
        (tmp_path / "main.cpp").write_text(
            '#include <cstdio>\n#include "gen.hpp"\nusing fuzzyarm::fuzzy::Fixed;\n'
            f"const double X[][3] = {{{rows}}};\n"
            "int main() {\n"
            f"  for (const auto& x : X) {{\n    {ctype} in[3], y[2];\n"
            f"    for (int k = 0; k < 3; ++k) in[k] = {to_raw}(x[k]);\n"
            "    fuzzyarm::fuzzy::basis_evaluate(fuzzyarm_generated::gen::view, in, y);\n"
            '    for (auto v : y) std::printf("%.17g\\n", fuzzyarm::fuzzy::Arith<decltype(v)>::to_double(v));\n'
            "  }\n}\n"
        )
        exe = tmp_path / f"main_{scalar}"
        cmd = [
            cxx,
            "-std=c++17",
            "-O1",
            f"-I{ROOT / 'cpp' / 'include'}",
            str(tmp_path / "main.cpp"),
            "-o",
            str(exe),
        ]
        subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=300)
        out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.split()
        np.testing.assert_array_equal(
            np.array(out, dtype=float).reshape(-1, 2), b.evaluate_batch(X, scalar=scalar)
        )
    with pytest.raises(ValueError, match="name must be a C\\+\\+ identifier, got '1x'"):
        b.header_source("1x")
    with pytest.raises(ValueError, match="does not fit Q16.16"):
        _core.fuzzy.BasisExpansion([(-40000.0, 40000.0, 3)], 1).header_source("big", "fixed")
