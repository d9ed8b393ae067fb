"""The fuzzy term as an estimator of B + C (eqs. 27-29): fuzzy basis functions fitted to data.

Eq. 27 writes the fuzzy torque as ``theta^T zeta(x)`` with ``zeta`` the normalized rule
activations (eq. 28), and eq. 29 says it equals the Coriolis and centrifugal torques B + C. With
the antecedents fixed that is a fuzzy basis-function expansion (Wang and Mendel, 1992), linear
in ``theta``: this module fits ``theta`` by regularized least squares from logged samples
``(q, qd, qdd, tau)`` of a plant. The target is

    y = tau - M^(q) qdd - G^(q)

with ``M^`` and ``G^`` the controller's own model, so B + C (and friction, and whatever
``M^`` and ``G^`` get wrong) is learned from the data, never given. The expansion is
:class:`fuzzyarm.fuzzy.BasisExpansion` (C++, ``fuzzy/basis.hpp``): a uniform triangular
grid per input, one rule per grid cell, at most ``2**d`` rules firing.

What we chose, where the paper is silent:

- Inputs: for an arm of N joints, B + C depends on ``q_2..q_N`` and ``qd_1..qd_N`` (a serial
  chain's inertia does not depend on its first joint); the default takes the first three
  joints' share of those (``q2, qd1, qd2`` for the two-link arm, the variables of its B + C;
  ``q2, q3, qd1, qd2, qd3`` for six joints). Names are ``q<i>`` / ``qd<i>``, 1-based like the
  paper.
- Ranges: the data's span of each input, widened by 5 % on each side; outside, inputs are
  clamped to the grid (its end sets are shoulders).
- Ridge: ``theta`` minimizes ``|Z theta^T - Y|^2 + ridge * mean(diag(Z^T Z)) * |theta|^2``; a
  rule no sample fires gets ``theta = 0``.
- Accelerations from a log (:func:`samples_from_log`): a digital controller holds ``tau_k`` from
  ``t_k`` to ``t_k+1``, so the mean acceleration over that interval, ``(qd_k+1 - qd_k) / Ts``,
  is paired with the interval's midpoint state and ``tau_k``.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Sequence
from typing import Any

import numpy as np

from . import _checks
from . import fuzzy as _fuzzy

__all__ = [
    "BasisFit",
    "BasisTerm",
    "default_inputs",
    "fit",
    "samples_from_log",
    "samples_from_result",
    "state_inputs",
    "targets",
]

_NAME = re.compile(r"^(q|qd)([1-9][0-9]*)$")


def _matrix(value: Any, name: str, columns: int, rows: int | None = None) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if a.ndim != 2 or a.shape[1] != columns or (rows is not None and a.shape[0] != rows):
        want = f"({rows if rows is not None else 'n'}, {columns})"
        raise ValueError(f"{name} has shape {a.shape}; expected {want}")
    if not np.all(np.isfinite(a)):
        i, j = np.argwhere(~np.isfinite(a))[0]
        raise ValueError(f"{name}[{i}, {j}] is {a[i, j]}; must be finite")
    return a


def default_inputs(arm: Any) -> list[str]:
    """The documented default inputs of the basis expansion for an arm.

    Parameters
    ----------
    arm : fuzzyarm.models.Arm
        The arm (only its joint count matters).

    Returns
    -------
    list of str
        ``q2..q_m`` and ``qd1..qd_m`` with ``m = min(N, 3)``: ``["q2", "qd1", "qd2"]`` for two
        joints, ``["q2", "q3", "qd1", "qd2", "qd3"]`` for six.
    """
    m = min(_checks.dof_of(arm), 3)
    return [f"q{i}" for i in range(2, m + 1)] + [f"qd{i}" for i in range(1, m + 1)]


def state_inputs(names: Sequence[str], q: Any, qd: Any) -> np.ndarray:
    """The inputs of the expansion, named ``q<i>`` / ``qd<i>`` (1-based), from states.

    Parameters
    ----------
    names : list of str
        Input names, e.g. ``["q2", "qd1", "qd2"]``.
    q, qd : array_like
        Joint positions [rad] and velocities [rad/s], shape ``(n, N)`` each.

    Returns
    -------
    numpy.ndarray
        Shape ``(n, len(names))``: column k is the named joint variable.

    Raises
    ------
    ValueError
        A name is not ``q<i>``/``qd<i>`` with ``1 <= i <= N``, or the shapes differ.
    """
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    if q.ndim != 2 or qd.shape != q.shape:
        raise ValueError(f"q and qd must have one shape (n, N); got {q.shape} and {qd.shape}")
    if isinstance(names, str) or not len(names):
        raise ValueError(f"inputs must be a non-empty list of names such as 'q2', 'qd1'; got {names!r}")
    state = np.hstack([q, qd])  # column j is q_j+1, N + j is qd_j+1: the sources' numbering
    return state[:, _sources(names, q.shape[1])]


def _sources(names: Sequence[str], dof: int) -> list[int]:
    """The C++ input sources of names: ``q<i>`` is ``i - 1``, ``qd<i>`` is ``dof + i - 1``."""
    out = []
    for name in names:
        m = _NAME.match(str(name))
        if not m or int(m.group(2)) > dof:
            raise ValueError(f"input {name!r} is not q<i> or qd<i> with i in 1..{dof}")
        out.append(int(m.group(2)) - 1 + (dof if m.group(1) == "qd" else 0))
    return out


def samples_from_log(t: Any, q: Any, qd: Any, tau: Any) -> dict[str, np.ndarray]:
    """Fitting samples ``(q, qd, qdd, tau)`` from a log of a digitally controlled arm.

    ``tau_k`` is held from ``t_k`` to ``t_k+1`` (zero-order hold); the sample of that interval
    is its midpoint state ``((q_k + q_k+1) / 2, (qd_k + qd_k+1) / 2)``, its mean acceleration
    ``(qd_k+1 - qd_k) / (t_k+1 - t_k)`` and ``tau_k``: one sample fewer than the log.

    Parameters
    ----------
    t : array_like
        Sample times [s], shape ``(n,)``, strictly increasing.
    q, qd : array_like
        Joint positions [rad] and velocities [rad/s] at those times, shape ``(n, N)``.
    tau : array_like
        Joint torques applied from each sample to the next [N m], shape ``(n, N)``.

    Returns
    -------
    dict
        ``q``, ``qd``, ``qdd``, ``tau``: arrays of shape ``(n - 1, N)``.

    Raises
    ------
    ValueError
        Shapes differ, a value is not finite, fewer than two samples, or ``t`` does not increase.
    """
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)):
        raise ValueError(f"t must be a finite 1-D array of at least 2 times, got shape {t.shape}")
    dt = np.diff(t)
    if not np.all(dt > 0):
        raise ValueError(f"t must increase strictly; t[{int(np.argmin(dt)) + 1}] does not")
    n = t.size
    if np.ndim(q) != 2:
        raise ValueError(f"q has shape {np.shape(q)}; expected (n, N), one row per sample")
    q = _matrix(q, "q", np.shape(q)[1], n)
    qd = _matrix(qd, "qd", q.shape[1], n)
    tau = _matrix(tau, "tau", q.shape[1], n)
    return {
        "q": 0.5 * (q[1:] + q[:-1]),
        "qd": 0.5 * (qd[1:] + qd[:-1]),
        "qdd": np.diff(qd, axis=0) / dt[:, None],
        "tau": tau[:-1],
    }


def samples_from_result(result: Any) -> dict[str, np.ndarray]:
    """Fitting samples from a recorded simulation (:func:`fuzzyarm.sim.simulate`).

    The torque is the controller's (what a real log records); a torque disturbance the plant
    received is not in it and acts as noise on the fit.

    Parameters
    ----------
    result : fuzzyarm._core.simulator.SimulationResult2
        A run recorded with ``record=True`` (the default); ``SimulationResult6`` for six joints.

    Returns
    -------
    dict
        ``q``, ``qd``, ``qdd``, ``tau``, as :func:`samples_from_log` gives them.
    """
    return samples_from_log(result.t, result.q, result.qd, result.torque)


def targets(model: Any, q: Any, qd: Any, qdd: Any, tau: Any) -> np.ndarray:
    """The fitting target ``tau - M^(q) qdd - G^(q)``: what the fuzzy term must supply.

    Parameters
    ----------
    model : fuzzyarm.models.Arm
        The controller's model (``M^``, ``G^``); its friction is not used.
    q, qd, qdd, tau : array_like
        Samples, shape ``(n, N)`` each.

    Returns
    -------
    numpy.ndarray
        Shape ``(n, N)``: for a plant equal to the model, B + C + friction of the plant.
    """
    n_joints = _checks.dof_of(model, "model")
    q = _matrix(q, "q", n_joints)
    n = q.shape[0]
    qd, qdd, tau = (_matrix(v, k, n_joints, n) for v, k in ((qd, "qd"), (qdd, "qdd"), (tau, "tau")))
    terms = model.dynamics_terms_batch(q, qd, qdd)
    return tau - terms["inertial"] - terms["gravity"]


@dataclasses.dataclass
class BasisFit:
    """A fitted basis expansion and what it takes as input.

    Parameters
    ----------
    expansion : fuzzyarm.fuzzy.BasisExpansion
        The expansion with the fitted ``theta`` (one output per joint).
    inputs : list of str
        Its input names (``q<i>`` / ``qd<i>``).
    ridge : float
        The relative ridge weight it was fitted with.
    samples : int
        How many samples it was fitted on.
    rules_fired : int
        How many of its rules some sample fired (the others have ``theta = 0``).
    """

    expansion: Any
    inputs: list
    ridge: float
    samples: int
    rules_fired: int

    def predict(self, q: Any, qd: Any) -> np.ndarray:
        """The estimate ``theta^T zeta(x)`` (eq. 27) at states.

        Parameters
        ----------
        q, qd : array_like
            Joint positions [rad] and velocities [rad/s], shape ``(n, N)``.

        Returns
        -------
        numpy.ndarray
            Shape ``(n, N)`` [N m].
        """
        return self.expansion.evaluate_batch(state_inputs(self.inputs, q, qd))

    def term(self, gamma: float = 0.0, bound: float | None = None, dead_zone: float = 0.0) -> BasisTerm:
        """This fit as the fuzzy term of a controller (:class:`BasisTerm`).

        Parameters
        ----------
        gamma, bound, dead_zone : float, optional
            The adaptive law, as :class:`BasisTerm` documents (default: fixed consequents).

        Returns
        -------
        BasisTerm
            The term, with this fit's expansion and inputs.
        """
        return BasisTerm(self.expansion, list(self.inputs), gamma, bound, dead_zone)

    def rms_error(self, q: Any, qd: Any, target: Any) -> np.ndarray:
        """Root-mean-square error of the estimate against a target, per joint.

        Parameters
        ----------
        q, qd : array_like
            States, shape ``(n, N)``.
        target : array_like
            What the estimate should be there (the fitting target, or a plant's true B + C),
            shape ``(n, N)``.

        Returns
        -------
        numpy.ndarray
            Shape ``(N,)`` [N m].
        """
        err = self.predict(q, qd) - np.asarray(target, dtype=float)
        return np.sqrt(np.mean(err**2, axis=0))


@dataclasses.dataclass
class BasisTerm:
    """A basis expansion as the fuzzy term of :class:`fuzzyarm.control.FuzzyPDGravity`.

    ``FuzzyPDGravity(arm, fuzzy_system=term)`` uses ``Theta zeta(x)`` of the measured state in
    place of the Mamdani term ``theta F(.)`` of eq. 26 (``theta``, ``E``, ``dE`` and ``S_scale``
    then have no effect). With ``gamma > 0`` the consequents adapt online, once per accepted
    sample (``control/basis_term.hpp``): ``theta_i,r += Ts gamma zeta_r s_i``, with
    ``s = de_f + lambda e`` and ``e = q_d - q``, clamped to ``|theta| <= bound`` (the projection
    that keeps them from drifting) and frozen while ``|s_i| <= dead_zone``; ``reset()`` restores
    the configured consequents. The term is not part of the controller's spec (``to_spec``).

    Parameters
    ----------
    expansion : fuzzyarm.fuzzy.BasisExpansion
        The expansion, one output per joint.
    inputs : list of str
        Its input names (``q<i>`` / ``qd<i>``, 1-based).
    gamma : float, optional
        Adaptation gain [N m s/rad per s]; ``0`` (the default) keeps the consequents fixed.
    bound : float or None, optional
        ``|theta| <= bound`` [N m]; ``None`` (the default): twice the largest consequent, and at
        least 1 N m.
    dead_zone : float, optional
        No adaptation of joint i while ``|s_i| <= dead_zone`` [rad/s]. Default: ``0.0``.
    """

    expansion: Any
    inputs: list
    gamma: float = 0.0
    bound: float | None = None
    dead_zone: float = 0.0

    def controller_arguments(self, dof: int) -> tuple[Any, list[int], tuple[float, float, float]]:
        """What the compiled controller takes: the expansion, input sources and adaptive law.

        Parameters
        ----------
        dof : int
            The arm's joint count.

        Returns
        -------
        tuple
            ``(expansion, sources, (gamma, bound, dead_zone))``; source ``j`` is ``q_j+1``,
            ``dof + j`` is ``qd_j+1``.
        """
        theta = np.asarray(self.expansion.theta)
        bound = max(1.0, 2.0 * float(np.abs(theta).max())) if self.bound is None else float(self.bound)
        law = (float(self.gamma), bound, float(self.dead_zone))
        return self.expansion, _sources(self.inputs, dof), law


def fit(
    model: Any,
    samples: dict,
    inputs: Sequence[str] | None = None,
    terms: int | Sequence[int] = 7,
    ranges: Sequence[tuple[float, float]] | None = None,
    ridge: float = 1e-6,
) -> BasisFit:
    """Fits the consequents ``theta`` of a basis expansion by regularized least squares.

    The normal equations are accumulated in C++ over the firing rules only
    (``BasisExpansion.normal_equations``), then solved with LAPACK.

    Parameters
    ----------
    model : fuzzyarm.models.Arm
        The controller's model (``M^``, ``G^`` of the target, see :func:`targets`).
    samples : dict
        ``q``, ``qd``, ``qdd``, ``tau`` arrays of shape ``(n, N)`` (:func:`samples_from_log`).
    inputs : list of str, optional
        Input names; default :func:`default_inputs`.
    terms : int or list of int, optional
        Triangular sets per input (one number for all). Default: ``7``: with it the fit of the
        Pelican's B + C stays below 10 % relative RMS error on held-out fast sinusoids
        (tests/test_estimate.py), which 5 sets do not reach on joint 2.
    ranges : list of tuple, optional
        ``(low, high)`` per input; default the data's span widened by 5 % each side.
    ridge : float, optional
        Relative ridge weight, ``>= 0``. Default: ``1e-6``.

    Returns
    -------
    BasisFit
        The fitted expansion, with one output per joint.

    Raises
    ------
    ValueError
        A bad shape, name, count, range or ridge (named in the message).
    """
    n_joints = _checks.dof_of(model, "model")
    names = list(default_inputs(model) if inputs is None else inputs)
    missing = [k for k in ("q", "qd", "qdd", "tau") if k not in samples]
    if missing:
        raise ValueError(f"samples lacks {missing}; it needs q, qd, qdd and tau")
    y = targets(model, samples["q"], samples["qd"], samples["qdd"], samples["tau"])
    X = state_inputs(names, samples["q"], samples["qd"])
    counts = [terms] * len(names) if isinstance(terms, (int, np.integer)) else list(terms)
    if len(counts) != len(names):
        raise ValueError(f"terms has {len(counts)} entries for {len(names)} inputs")
    spans: list[tuple[float, float]]
    if ranges is None:
        low, high = X.min(axis=0), X.max(axis=0)
        pad = 0.05 * np.maximum(high - low, 1e-9)
        spans = [(float(lo), float(hi)) for lo, hi in zip(low - pad, high + pad)]
    else:
        spans = []
        for k, r in enumerate(ranges):
            bounds = np.asarray(r, dtype=float).ravel()
            if bounds.size != 2:
                raise ValueError(f"ranges[{k}] must be (low, high), got {r!r}")
            spans.append((float(bounds[0]), float(bounds[1])))
        if len(spans) != len(names):
            raise ValueError(f"ranges has {len(spans)} entries for {len(names)} inputs")
    if not (np.isfinite(ridge) and ridge >= 0):
        raise ValueError(f"ridge is {ridge}; must be a finite number >= 0")
    expansion = _fuzzy.BasisExpansion([(lo, hi, c) for (lo, hi), c in zip(spans, counts)], n_joints)
    ZtZ, ZtY = expansion.normal_equations(X, y)
    diag = np.diag(ZtZ).copy()
    fired = diag > 0
    lam = ridge * float(diag[fired].mean()) if fired.any() else 0.0
    theta = np.zeros((expansion.num_rules, n_joints))
    A = ZtZ[np.ix_(fired, fired)] + lam * np.eye(int(fired.sum()))
    # With ridge > 0, A is positive definite; without, the minimum-norm least-squares solution.
    theta[fired] = (
        np.linalg.solve(A, ZtY[fired]) if lam > 0 else np.linalg.lstsq(A, ZtY[fired], rcond=None)[0]
    )
    expansion.theta = theta.T
    return BasisFit(expansion, names, float(ridge), int(X.shape[0]), int(fired.sum()))
