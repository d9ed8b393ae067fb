"""Looking at a fuzzy system: membership functions, surfaces, rule views (MATLAB's plotmf,
gensurf and ruleview), and the fuzzy torque surface of :class:`fuzzyarm.control.FuzzyPDGravity`.

Every function returns a ``matplotlib.figure.Figure`` built without pyplot (so it works
headless, in scripts and in notebooks alike, and is freed with its last reference) and writes it
as PNG when ``path`` is given. The numbers drawn come from the C++ engine:
``System.membership`` (degrees), ``System.evaluate_batch`` (surfaces) and ``System.explain``
(rule views).

>>> from fuzzyarm import fuzzy, fuzzyplot
>>> fs = fuzzy.pd_rule_base()
>>> fig = fuzzyplot.plotmf(fs, x=[0.3, -0.2])            # every variable, the inputs marked
>>> fig = fuzzyplot.gensurf(fs, path="surface.png")     # u over (e, de)
>>> fig = fuzzyplot.ruleview(fs, [0.3, -0.2])           # why u(0.3, -0.2) is what it is
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = [
    "plotmf",
    "surface_data",
    "gensurf",
    "ruleview",
    "controller_surface_data",
    "controller_surface",
    "operating_trajectory",
]

# A figure's artists that tests and users look up: the marked value(s) and the output line.
VALUE_GID = "value"
OUTPUT_GID = "output"

_RULEVIEW_MAX_RULES = 30  # rule rows ruleview draws for rules="fired" or "all"


def _figure(width: float, height: float):
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


def _finish(fig, path: str | os.PathLike | None):
    if path is not None:
        from pathlib import Path

        from .. import outputs

        with outputs.atomic_path(Path(path)) as tmp:
            fig.savefig(tmp, dpi=110, format="png")
    return fig


def _variables(system, variable) -> list[str]:
    names = list(system.input_names) + list(system.output_names)
    if variable is None:
        return [v for v in names if v not in system.output_names or system.type == "mamdani"]
    chosen = [variable] if isinstance(variable, str) else list(variable)
    for v in chosen:
        if v not in names:
            raise ValueError(f"no variable named {v!r}; the system has {', '.join(names)}")
    return chosen


def _input_vector(system, x, what: str = "x") -> np.ndarray:
    v = np.asarray(x, dtype=float).reshape(-1)
    if v.size != system.num_inputs:
        raise ValueError(f"{what} must have {system.num_inputs} values (one per input), got {v.size}")
    return v


def plotmf(system, variable: str | Sequence[str] | None = None, x=None, points: int = 401, path=None):
    """Membership functions of one or more variables, one panel each (MATLAB ``plotmf``,
    scikit-fuzzy ``.view()``).

    Parameters
    ----------
    system : fuzzyarm.fuzzy.System
        The fuzzy system.
    variable : str or list of str or None, optional
        A variable's name, several names, or ``None``: every input and, for a Mamdani system,
        every output. Default: ``None``.
    x : array_like or None, optional
        An input vector (one value per input); each input panel then marks its value and lists
        the degree of every term there. Default: ``None``, nothing marked.
    points : int, optional
        Grid points over each variable's range, at least 2. Default: ``401``.
    path : str or path-like or None, optional
        Where to write the figure as PNG (atomically). Default: ``None``, not written.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (built without pyplot).

    Raises
    ------
    ValueError
        An unknown variable name, ``x`` of the wrong length, or ``points`` below 2.
    """
    if points < 2:
        raise ValueError(f"points must be at least 2, got {points}")
    names = _variables(system, variable)
    xv = None if x is None else _input_vector(system, x)
    fig = _figure(7.4, 2.3 * len(names))
    axes = fig.subplots(len(names), 1, squeeze=False)[:, 0]
    for ax, name in zip(axes, names):
        lo, hi = system.range(name)
        grid = np.linspace(lo, hi, points)
        mu = system.membership(name, grid)
        for k, (term, kind, _params) in enumerate(system.terms(name)):
            ax.plot(grid, mu[:, k], lw=1.6, label=f"{term} ({kind})")
        if xv is not None and name in system.input_names:
            value = xv[list(system.input_names).index(name)]
            ax.axvline(value, color="k", lw=1.2, ls="--", gid=VALUE_GID)
            degrees = system.membership(name, [value])[0]
            text = ", ".join(f"{t[0]} {d:.2f}" for t, d in zip(system.terms(name), degrees))
            ax.set_title(f"{name} = {value:.4g}: {text}", fontsize=9)
        else:
            ax.set_title(name, fontsize=9)
        ax.set_xlim(lo, hi)
        ax.set_ylim(-0.02, 1.05)
        ax.set_ylabel("degree")
        if system.terms(name):
            ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5), frameon=False)
        else:  # NumMFs=0: a variable no rule uses
            ax.text(0.5, 0.5, "no terms", transform=ax.transAxes, ha="center", va="center", color="0.5")
    axes[-1].set_xlabel("value")
    return _finish(fig, path)


def _fixed_inputs(system, fixed) -> np.ndarray:
    if fixed is None:  # MATLAB gensurf's reference input: the middle of each range
        return np.array([sum(system.range(n)) / 2 for n in system.input_names])
    return _input_vector(system, fixed, "fixed")


def surface_data(system, inputs: Sequence[int] = (0, 1), output: int = 0, points: int = 41, fixed=None):
    """The grid and outputs :func:`gensurf` draws, computed by ``evaluate_batch`` in C++.

    Parameters
    ----------
    system : fuzzyarm.fuzzy.System
        The fuzzy system.
    inputs : list of int, optional
        The indices of the one or two inputs on the axes (a one-input system uses only the
        first). Default: ``(0, 1)``.
    output : int, optional
        The index of the output. Default: ``0``.
    points : int, optional
        Grid points along each axis, over the input's range, at least 2. Default: ``41``.
    fixed : array_like or None, optional
        An input vector (one value per input) holding the inputs that are not on an axis.
        Default: ``None``, the middle of each input's range.

    Returns
    -------
    tuple of numpy.ndarray
        Two inputs: ``(x, y, Z)``, ``x`` and ``y`` of shape ``(points,)`` and ``Z`` of shape
        ``(points, points)`` with ``Z[j, i]`` the output at ``(x[i], y[j])``. A one-input system
        (or ``inputs`` of length 1): ``(x, y)``, both of shape ``(points,)``, ``y`` the output.

    Raises
    ------
    ValueError
        ``inputs`` does not name one or two different inputs, an index is out of range,
        ``points`` is below 2 or ``fixed`` has the wrong length.
    """
    axes_in = [int(i) for i in (inputs if system.num_inputs > 1 else inputs[:1])]
    if not 1 <= len(axes_in) <= 2 or len(set(axes_in)) != len(axes_in):
        raise ValueError(f"inputs must name one or two different inputs, got {tuple(inputs)}")
    for i in axes_in:
        if not 0 <= i < system.num_inputs:
            raise ValueError(f"input index {i} out of range: the system has {system.num_inputs} inputs")
    if not 0 <= output < system.num_outputs:
        raise ValueError(f"output index {output} out of range: the system has {system.num_outputs} outputs")
    if points < 2:
        raise ValueError(f"points must be at least 2, got {points}")
    base = _fixed_inputs(system, fixed)
    names = list(system.input_names)
    grids = [np.linspace(*_span(system.range(names[i])), points) for i in axes_in]
    if len(axes_in) == 1:
        X = np.tile(base, (points, 1))
        X[:, axes_in[0]] = grids[0]
        return grids[0], system.evaluate_batch(X)[:, output]
    gx, gy = np.meshgrid(grids[0], grids[1])
    X = np.tile(base, (gx.size, 1))
    X[:, axes_in[0]] = gx.ravel()
    X[:, axes_in[1]] = gy.ravel()
    return grids[0], grids[1], system.evaluate_batch(X)[:, output].reshape(gx.shape)


def gensurf(system, inputs: Sequence[int] = (0, 1), output: int = 0, points: int = 41, fixed=None, path=None):
    """The output over two inputs as a colour map with contour lines, or over one input as a
    curve (MATLAB ``gensurf``).

    Parameters
    ----------
    system : fuzzyarm.fuzzy.System
        The fuzzy system.
    inputs : list of int, optional
        The indices of the one or two inputs on the axes. Default: ``(0, 1)``.
    output : int, optional
        The index of the output drawn. Default: ``0``.
    points : int, optional
        Grid points along each axis, at least 2. Default: ``41``.
    fixed : array_like or None, optional
        The values of the inputs not on an axis. Default: ``None``, the middle of each range.
    path : str or path-like or None, optional
        Where to write the figure as PNG (atomically). Default: ``None``, not written.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (built without pyplot).

    Raises
    ------
    ValueError
        As :func:`surface_data`, which computes the values drawn.
    """
    data = surface_data(system, inputs, output, points, fixed)
    names = list(system.input_names)
    out_name = system.output_names[output]
    fig = _figure(6.0, 4.6)
    ax = fig.subplots()
    if len(data) == 2:
        ax.plot(data[0], data[1], lw=1.8)
        ax.set_xlabel(names[int(inputs[0])])
        ax.set_ylabel(out_name)
    else:
        x, y, Z = data
        mesh = ax.pcolormesh(x, y, Z, shading="nearest", cmap="RdBu_r")
        ax.contour(x, y, Z, levels=11, colors="k", linewidths=0.5)
        fig.colorbar(mesh, ax=ax, label=out_name)
        ax.set_xlabel(names[int(inputs[0])])
        ax.set_ylabel(names[int(inputs[1])])
    ax.set_title(f"{system.name}: {out_name}", fontsize=10)
    return _finish(fig, path)


def ruleview(system, x, rules: str | Sequence[int] = "fired", points: int = 201, path=None):
    """Why the output is what it is at the input vector ``x`` (MATLAB ``ruleview``).

    One row per rule with its input terms (shaded up to their degree, the input marked) and its
    implied output set (clipped or scaled by the firing strength); the last row holds the
    aggregated set of each output with the defuzzified value marked (the value ``evaluate``
    returns). Sugeno outputs show each rule's consequent value as a stem of height its strength.

    Parameters
    ----------
    system : fuzzyarm.fuzzy.System
        The fuzzy system.
    x : array_like
        The input vector, one value per input.
    rules : str or list of int, optional
        ``"fired"`` (the rules that fire) or ``"all"`` (every rule), each capped at the first
        30 rules, and the title then says so (``"(first 30 shown)"`` of the fired rules,
        ``"(first 30 of 49 rules shown)"``); or a list of rule indices (0-based, all shown).
        Default: ``"fired"``.
    points : int, optional
        Grid points over each variable's range. Default: ``201``.
    path : str or path-like or None, optional
        Where to write the figure as PNG (atomically). Default: ``None``, not written.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (built without pyplot).

    Raises
    ------
    ValueError
        ``x`` of the wrong length, ``rules`` neither ``"fired"``, ``"all"`` nor indices, or a
        rule index out of range.
    """
    xv = _input_vector(system, x)
    ex = system.explain(xv, points=points)
    strengths = ex["strengths"]
    if isinstance(rules, str):
        if rules not in ("fired", "all"):
            raise ValueError(f"rules must be 'fired', 'all' or a list of rule indices, got {rules!r}")
        shown = [r for r in range(system.num_rules) if rules == "all" or strengths[r] > 0]
        shown = shown[:_RULEVIEW_MAX_RULES]
    else:
        shown = [int(r) for r in rules]
        for r in shown:
            if not 0 <= r < system.num_rules:
                raise ValueError(f"rule index {r} out of range: the system has {system.num_rules} rules")
    ins, outs = list(system.input_names), list(system.output_names)
    rows, cols = len(shown) + 1, len(ins) + len(outs)
    fig = _figure(2.4 * cols + 1.5, 0.62 * rows + 1.2)
    axes = fig.subplots(rows, cols, squeeze=False, sharex="col")
    for row, r in enumerate(shown):
        ant, con, _w, _c = system.rules[r]
        ant_hedge, con_hedge = system.hedges[r]
        for i, name in enumerate(ins):
            ax = axes[row, i]
            if ant[i] != 0:
                lo, hi = system.range(name)
                grid = np.linspace(lo, hi, points)
                power = ant_hedge[i] / 10 or 1.0  # Octave's hedge: mu^p, then NOT
                mu = system.membership(name, grid)[:, abs(ant[i]) - 1] ** power
                mu = 1 - mu if ant[i] < 0 else mu
                degree = ex["degrees"][i][abs(ant[i]) - 1] ** power
                degree = 1 - degree if ant[i] < 0 else degree
                ax.plot(grid, mu, color="tab:blue", lw=1)
                ax.fill_between(grid, np.minimum(mu, degree), color="tab:blue", alpha=0.35)
            ax.axvline(ex["inputs"][i], color="tab:red", lw=1, gid=VALUE_GID)
        for o, name in enumerate(outs):
            ax = axes[row, len(ins) + o]
            if con[o] == 0:
                continue
            if system.type == "mamdani":
                grid = ex["grid"][o]
                mu = system.membership(name, grid)[:, abs(con[o]) - 1] ** (con_hedge[o] / 10 or 1.0)
                ax.plot(grid, 1 - mu if con[o] < 0 else mu, color="0.6", lw=0.8)
                ax.fill_between(grid, ex["implied"][o, r], color="tab:orange", alpha=0.6)
            else:
                ax.vlines(ex["rule_values"][o, r], 0, ex["rule_weights"][o, r], color="tab:orange", lw=2)
                ax.set_xlim(*_limits(system.range(name)))
        axes[row, 0].set_ylabel(
            f"{r + 1}: {strengths[r]:.2f}", rotation=0, ha="right", va="center", fontsize=8
        )
    last = axes[-1]
    for i, name in enumerate(ins):
        last[i].axvline(ex["inputs"][i], color="tab:red", lw=1, gid=VALUE_GID)
        last[i].set_xlim(*system.range(name))
        last[i].set_xlabel(f"{name} = {ex['inputs'][i]:.4g}", fontsize=9)
    for o, name in enumerate(outs):
        ax = last[len(ins) + o]
        y = ex["outputs"][o]
        if system.type == "mamdani":
            ax.fill_between(ex["grid"][o], ex["aggregated"][o], color="tab:green", alpha=0.6)
        else:
            ax.vlines(ex["rule_values"][o], 0, ex["rule_weights"][o], color="tab:green", lw=2)
        ax.axvline(y, color="k", lw=1.6, gid=OUTPUT_GID)
        ax.set_xlim(*_limits(system.range(name)))
        ax.set_xlabel(f"{name} = {y:.4g}", fontsize=9)
    last[0].set_ylabel("aggregated", rotation=0, ha="right", va="center", fontsize=8)
    for ax in axes.ravel():
        ax.set_yticks([])
        ax.set_ylim(0, max(1.05, float(np.max(ex.get("aggregated", np.zeros(1)), initial=0)) * 1.05))
    for i, name in enumerate(ins + outs):
        axes[0, i].set_title(name, fontsize=9)
    fired = int((strengths > 0).sum())
    mode = rules if isinstance(rules, str) else "indices"  # rules may be a numpy array
    if mode == "fired" and len(shown) < fired:
        capped = f" (first {len(shown)} shown)"
    elif mode == "all" and len(shown) < system.num_rules:
        capped = f" (first {len(shown)} of {system.num_rules} rules shown)"
    else:
        capped = ""
    fig.suptitle(f"{system.name}: {fired} of {system.num_rules} rules fire{capped}", fontsize=10)
    return _finish(fig, path)


def _limits(bounds) -> tuple[float, float]:
    """Axis limits for a variable's range; an empty one (a Sugeno output's [0 0]) widened by 1."""
    lo, hi = bounds
    return (lo, hi) if hi > lo else (lo - 1.0, hi + 1.0)


def _span(bounds, name: str = "range") -> tuple[float, float]:
    """(low, high) of a 2-sequence, checked: np.linspace(*bounds, n) would bind a third value to n."""
    values = np.asarray(bounds, dtype=float).ravel()
    if values.size != 2 or not np.all(np.isfinite(values)) or not values[0] < values[1]:
        raise ValueError(f"{name} must be (low, high) with low < high, got {bounds!r}")
    return float(values[0]), float(values[1])


def _default_ranges(controller, joint: int) -> tuple[tuple[float, float], tuple[float, float]]:
    """(e, de_f) ranges over which the rule base's inputs span their range."""
    system = controller.fuzzy_system
    p = controller.params
    lo, hi = system.range(system.input_names[0])
    span = max(abs(lo), abs(hi))
    if system.num_inputs == 1:
        lam, S = p["lambda"][joint], p["S_scale"][joint]
        return (-span * S / lam, span * S / lam), (-span * S, span * S)
    lo2, hi2 = system.range(system.input_names[1])
    span2 = max(abs(lo2), abs(hi2))
    return (-span * p["E"][joint], span * p["E"][joint]), (-span2 * p["dE"][joint], span2 * p["dE"][joint])


def controller_surface_data(controller, joint: int = 0, e_range=None, de_range=None, points: int = 61):
    """The fuzzy torque tau_fuzzy (eq. 26) of a FuzzyPDGravity controller's joint over the error
    e [rad] and the filtered error rate de_f [rad/s] it is fed.

    tau_fuzzy = theta_j F(e / E_j, de_f / dE_j) (two-input rule base) or
    theta_j F((de_f + lambda_j e) / S_j) (one input, the default), evaluated in C++.

    Parameters
    ----------
    controller : fuzzyarm.control.FuzzyPDGravity
        The controller (its fuzzy system and parameters).
    joint : int, optional
        The joint's index (0-based). Default: ``0``.
    e_range : tuple of float or None, optional
        ``(low, high)`` of the error e [rad]. Default: ``None``, where the rule base's inputs span
        their range.
    de_range : tuple of float or None, optional
        ``(low, high)`` of the filtered error rate de_f [rad/s]. Default: ``None``, as ``e_range``.
    points : int, optional
        Grid points along each axis, at least 2. Default: ``61``.

    Returns
    -------
    tuple of numpy.ndarray
        ``(e, de_f, T)``: ``e`` and ``de_f`` of shape ``(points,)``, and the torque ``T`` [N m] of
        shape ``(points, points)``, ``T[k, i]`` at ``(e[i], de_f[k])``.

    Raises
    ------
    ValueError
        ``joint`` out of range, ``points`` below 2, or a range that is not ``(low, high)`` with
        finite ``low < high``.
    """
    system = controller.fuzzy_system
    p = controller.params
    if not 0 <= joint < len(p["theta"]):
        raise ValueError(f"joint {joint} out of range: the controller has {len(p['theta'])} joints")
    one_input = system.num_inputs == 1
    default_e, default_de = _default_ranges(controller, joint)
    e_range = default_e if e_range is None else e_range
    de_range = default_de if de_range is None else de_range
    if points < 2:
        raise ValueError(f"points must be at least 2, got {points}")
    e = np.linspace(*_span(e_range, "e_range"), points)
    de = np.linspace(*_span(de_range, "de_range"), points)
    ge, gde = np.meshgrid(e, de)
    if one_input:
        X = ((gde + p["lambda"][joint] * ge) / p["S_scale"][joint]).reshape(-1, 1)
    else:
        X = np.column_stack([ge.ravel() / p["E"][joint], gde.ravel() / p["dE"][joint]])
    T = p["theta"][joint] * system.evaluate_batch(X)[:, 0].reshape(ge.shape)
    return e, de, T


def operating_trajectory(controller, result, joint: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """(e, de_f) of a run as the controller computed them.

    e = q_d - q at each control sample and de_f = the eq. 24 filter of e (the controller's Kf, A,
    Ts and discretization; its filter starts from the first error, so a step does not kick).

    Parameters
    ----------
    controller : fuzzyarm.control.Controller
        The controller whose filter is applied (it needs the parameters ``Kf``, ``A``, ``Ts`` and
        ``derivative_method``, as :class:`fuzzyarm.control.FuzzyPDGravity` has).
    result : fuzzyarm._core.simulator.SimulationResult2
        A simulation result, or anything with arrays ``q`` and ``q_ref`` of shape
        ``(samples, dof)``.
    joint : int, optional
        The joint's index (0-based). Default: ``0``.

    Returns
    -------
    tuple of numpy.ndarray
        ``(e, de_f)``, each of shape ``(samples,)``: the error [rad] and its filtered rate
        [rad/s].
    """
    from .. import control

    p = controller.params
    e = np.asarray(result.q_ref)[:, joint] - np.asarray(result.q)[:, joint]
    de_f = control.boundary_derivative_response(
        e - e[0], p["Kf"][joint], p["A"][joint], p["Ts"], p["derivative_method"]
    )
    return e, de_f


def controller_surface(
    controller, joint=0, result: Any = None, e_range=None, de_range=None, points: int = 61, path=None
):
    """The fuzzy torque surface of :func:`controller_surface_data` as a colour map, one panel per
    joint, with the operating trajectory (e, de_f) of simulation results drawn on it.

    Parameters
    ----------
    controller : fuzzyarm.control.FuzzyPDGravity
        The controller.
    joint : int or list of int, optional
        A joint's index (0-based), or several: one panel each. Default: ``0``.
    result : fuzzyarm._core.simulator.SimulationResult2 or dict or None, optional
        One simulation result, or a dict ``{label: result}`` for several, each drawn with
        :func:`operating_trajectory`. Default: ``None``, the surface alone.
    e_range : tuple of float or None, optional
        ``(low, high)`` of the error e [rad]. Default: ``None``, the default range of
        :func:`controller_surface_data` widened to cover every trajectory.
    de_range : tuple of float or None, optional
        ``(low, high)`` of de_f [rad/s]. Default: ``None``, as ``e_range``.
    points : int, optional
        Grid points along each axis, at least 2. Default: ``61``.
    path : str or path-like or None, optional
        Where to write the figure as PNG (atomically). Default: ``None``, not written.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (built without pyplot).

    Raises
    ------
    ValueError
        As :func:`controller_surface_data`.
    """
    joints = [int(joint)] if np.ndim(joint) == 0 else [int(j) for j in joint]
    runs = (
        {}
        if result is None
        else (dict(result) if isinstance(result, dict) else {"operating trajectory": result})
    )
    fig = _figure(6.4 * len(joints), 4.8)
    axes = np.atleast_1d(fig.subplots(1, len(joints)))
    base = controller.fuzzy_system
    for ax, j in zip(axes, joints):
        paths = {label: operating_trajectory(controller, run, j) for label, run in runs.items()}
        er, der = e_range, de_range
        if paths:  # the surface covers its default ranges and every trajectory
            e0, d0 = _default_ranges(controller, j)
            te_all = np.concatenate(
                [p[0] for p in paths.values()] + [np.asarray(e0 if e_range is None else e_range)]
            )
            td_all = np.concatenate(
                [p[1] for p in paths.values()] + [np.asarray(d0 if de_range is None else de_range)]
            )
            er = (float(te_all.min()), float(te_all.max())) if er is None else er
            der = (float(td_all.min()), float(td_all.max())) if der is None else der
        e, de, T = controller_surface_data(controller, j, er, der, points)
        vmax = float(np.max(np.abs(T))) or 1.0
        mesh = ax.pcolormesh(e, de, T, shading="nearest", cmap="RdBu_r", vmin=-vmax, vmax=vmax)
        ax.contour(e, de, T, levels=11, colors="k", linewidths=0.4)
        fig.colorbar(mesh, ax=ax, label=f"tau_fuzzy, joint {j + 1} [N m]")
        for k, (label, (te, tde)) in enumerate(paths.items()):
            color = ("k", "tab:olive", "tab:purple", "tab:brown")[k % 4]
            ax.plot(te, tde, color=color, lw=1.4, gid="trajectory", label=label)
            ax.plot(te[:1], tde[:1], "o", color=color, ms=4)
        if paths:
            ax.legend(fontsize=8, loc="upper right")
        ax.set_xlabel("e = q_d - q [rad]")
        ax.set_ylabel("de_f, eq. 24 [rad/s]")
        ax.set_title(f"joint {j + 1}", fontsize=10)
    fig.suptitle(f"Fuzzy term of FuzzyPDGravity: {base.name}, {base.num_rules} rules", fontsize=10)
    return _finish(fig, path)
