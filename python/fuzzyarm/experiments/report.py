"""The text of ``fuzzyarm reproduce``'s files: tables a person reads (no bare inf or nan) and
CSV. They are written by :mod:`fuzzyarm.outputs` (atomic, manifest last)."""

from __future__ import annotations

import csv
import io
import math
import re
from collections.abc import Sequence
from typing import Any

import numpy as np

from .. import stats
from . import gains
from .steps import (
    BASELINE,
    CONDITION_KEYS,
    CONTROLLERS,
    HELD_OUT_STEPS,
    PAPER_PLANTS,
    PROPOSED,
    READING_TNS,
    SEEDS,
    STEPS,
    SUMMARY_METRICS,
    TUNED,
    mean_of_runs,
    paired_ratio,
    pareto_points,
    q_target,
    select_rows,
)

ZERO_BELOW = 1e-9  # an error below a nanoradian, or a torque below a nano-newton-metre, is numerically zero
LEGEND = (
    '"never": the response never reached the band (rise: 90 %; settling: 2 % band) within the run; '
    '"-": not defined. Values below 1e-9 print as 0.'
)


def fmt(x: Any, digits: int = 3) -> str:
    """A number for a table a person reads: no bare inf or nan; tiny values print as 0.

    Parameters
    ----------
    x : object
        A number (Python or numpy), a bool, a str or None.
    digits : int, optional
        Significant digits (``g`` format). Default: ``3``.

    Returns
    -------
    str
        ``"yes"`` / ``"no"`` for a bool, a str as it is, ``"-"`` for None and NaN (not defined),
        ``"never"`` for an infinity, ``"0"`` below ``ZERO_BELOW`` (1e-9) in magnitude, else the
        number with ``digits`` significant digits.
    """
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    if isinstance(x, str):
        return x
    if x is None:
        return "-"
    x = float(x)
    if math.isnan(x):
        return "-"
    if math.isinf(x):
        return "never"
    if abs(x) < ZERO_BELOW:
        return "0"
    return f"{x:.{digits}g}"


def fmt_interval(ci: stats.Interval, digits: int = 3) -> str:
    """An estimate and its interval for a table: ``value [low, high]``, each as :func:`fmt` writes it.

    Parameters
    ----------
    ci : fuzzyarm.stats.Interval
        The estimate and its interval.
    digits : int, optional
        Significant digits. Default: ``3``.

    Returns
    -------
    str
        ``"value [low, high]"``; only ``"value"`` for a single run (``ci.n == 1``).
    """
    if ci.n == 1:
        return fmt(ci.value, digits)
    return f"{fmt(ci.value, digits)} [{fmt(ci.low, digits)}, {fmt(ci.high, digits)}]"


def _md_table(header: Sequence[str], body: Sequence[Sequence[str]]) -> list:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in body]
    return lines + [""]


def _cell(summary: Sequence[dict], metric: str, interval: bool = False, /, **match) -> str:
    rs = select_rows(summary, **match)
    if not rs:
        return "-"
    r = rs[0]
    if interval and r["runs"] > 1:
        return fmt_interval(stats.Interval(r[metric], r["itae_low"], r["itae_high"], r["runs"]))
    return fmt(r[metric])


def condition_table(summary: Sequence[dict], step: str, plant: str, controllers: Sequence[str]) -> list:
    """The paper's cases for one step and plant: accuracy beside effort, every controller.

    Columns: ITAE without disturbance, under the 40 % torque disturbance (ours) and the 40 %
    reference disturbance (the paper's words), both with their 95 % interval over seeds; the
    fluctuation under the torque disturbance; settling time, steady-state error, peak torque
    and effort without disturbance; the saturated share under the reference disturbance. A
    missing condition prints as ``-``.

    Parameters
    ----------
    summary : collections.abc.Sequence of dict
        Rows of :func:`fuzzyarm.experiments.steps.summarize`.
    step : str
        A key of :data:`fuzzyarm.experiments.steps.STEPS`.
    plant : str
        One of :data:`fuzzyarm.experiments.steps.PAPER_PLANTS`.
    controllers : collections.abc.Sequence of str
        The labels, one table row each.

    Returns
    -------
    list of str
        The Markdown table's lines, the last one empty.
    """
    header = (
        "controller",
        "ITAE, no disturbance",
        "ITAE, 40 % torque (ours)",
        "ITAE, 40 % reference (paper)",
        "fluctuation [rad]",
        "settle [s]",
        "SSE [rad]",
        "peak tau [N m]",
        "effort",
        "sat. ref. [%]",
    )
    body = []
    for c in controllers:
        m = dict(group="paper", step=step, plant=plant, controller=c)
        body.append(
            [
                c,
                _cell(summary, "itae", **m, disturbance="none"),
                _cell(summary, "itae", True, **m, disturbance="torque"),
                _cell(summary, "itae", True, **m, disturbance="reference"),
                _cell(summary, "fluctuation", **m, disturbance="torque"),
                _cell(summary, "settling_time", **m, disturbance="none"),
                _cell(summary, "steady_state_error", **m, disturbance="none"),
                _cell(summary, "peak_torque", **m, disturbance="none"),
                _cell(summary, "effort", **m, disturbance="none"),
                _cell(summary, "saturated_pct", **m, disturbance="reference"),
            ]
        )
    return _md_table(header, body)


def held_out_table(rows: Sequence[dict], controllers: Sequence[str]) -> list:
    """The held-out cases: each controller's ITAE against :data:`fuzzyarm.experiments.steps.BASELINE`.

    Columns: the geometric-mean ITAE ratio to the baseline over the paired held-out runs
    (:func:`fuzzyarm.experiments.steps.paired_ratio`, 95 % interval), without disturbance and under the
    torque disturbance (``1`` for the baseline, ``not run`` without runs); the mean ITAE per unit
    step, the mean effort and the count of diverged runs over all of its held-out runs.

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        Rows of :func:`fuzzyarm.experiments.steps.run_row` (one per run).
    controllers : collections.abc.Sequence of str
        The labels, one table row each.

    Returns
    -------
    list of str
        The Markdown table's lines, the last one empty.

    Raises
    ------
    ValueError
        A ratio cannot be taken (no paired runs with the baseline, or an ITAE that is not
        positive and finite).
    """
    header = (
        "controller",
        f"ITAE / {BASELINE}, no disturbance",
        f"ITAE / {BASELINE}, 40 % torque",
        "mean ITAE per unit step",
        "mean effort",
        "diverged runs",
    )
    body = []
    for c in controllers:
        rs = select_rows(rows, group="held-out", controller=c)
        cells = [c]
        for dist in ("none", "torque"):
            if c == BASELINE:
                cells.append("1")
            elif select_rows(rs, disturbance=dist):
                cells.append(
                    fmt_interval(paired_ratio(rows, c, BASELINE, "itae", group="held-out", disturbance=dist))
                )
            else:
                cells.append("not run")
        cells += [
            fmt(mean_of_runs([r["itae_per_unit"] for r in rs])),
            fmt(mean_of_runs([r["effort"] for r in rs])),
            str(sum(r["diverged"] for r in rs)),
        ]
        body.append(cells)
    return _md_table(header, body)


def readings_table(summary: Sequence[dict]) -> list:
    """The readings of "40 %": the tuned controllers' ITAE under each injection, reading and Tn.

    One row per injection (torque, reference), reading (amplitude, power) and Tn of
    :data:`fuzzyarm.experiments.steps.READING_TNS` (in ms); one cell ``ITAE (saturated %)`` per
    controller of :data:`fuzzyarm.experiments.steps.TUNED`.

    Parameters
    ----------
    summary : collections.abc.Sequence of dict
        Rows of :func:`fuzzyarm.experiments.steps.summarize` (the ``readings`` group is used).

    Returns
    -------
    list of str
        The Markdown table's lines, the last one empty.
    """
    header = ("injection", "reading", "Tn [ms]") + tuple(f"{c}: ITAE (sat. %)" for c in TUNED)
    body = []
    for inj in ("torque", "reference"):
        for reading in ("amplitude", "power"):
            for Tn in READING_TNS:
                cells = [inj + (" (ours)" if inj == "torque" else " (paper's words)"), reading, fmt(Tn * 1e3)]
                for c in TUNED:
                    m = dict(group="readings", disturbance=inj, reading=reading, Tn=Tn, controller=c)
                    cells.append(f"{_cell(summary, 'itae', **m)} ({_cell(summary, 'saturated_pct', **m)})")
                body.append(cells)
    return _md_table(header, body)


def pareto_table(points: dict) -> list:
    """Effort against accuracy: one row per controller, one column per effort weight.

    Each cell is ``ITAE per unit step, effort`` (the means of
    :func:`fuzzyarm.experiments.steps.pareto_points`), one per point, in order; the header names the
    weights of :data:`fuzzyarm.experiments.gains.EFFORT_WEIGHTS`.

    Parameters
    ----------
    points : dict
        As :func:`fuzzyarm.experiments.steps.pareto_points` returns: label to its
        ``(effort weight, effort, ITAE per unit step)`` points.

    Returns
    -------
    list of str
        The Markdown table's lines, the last one empty.
    """
    header = ("controller",) + tuple(f"w = {w:g}: ITAE/unit, effort" for w in gains.EFFORT_WEIGHTS)
    # Placed by weight, so a weight without runs is a "-" cell, not a shift of the later cells.
    body = []
    for c, pts in points.items():
        by_weight = {w: f"{fmt(y)}, {fmt(x)}" for w, x, y in pts}
        body.append([c] + [by_weight.get(w, "-") for w in gains.EFFORT_WEIGHTS])
    return _md_table(header, body)


_RMS_FUZZY_KEY = re.compile(r"rms_fuzzy_([1-9][0-9]*)")
_DIAGNOSTIC_VALUES = ("rms_fuzzy", "rms_bc", "rms_diff", "relative_error", "correlation", "bc_share")


def diagnostics_table(diags: Sequence[dict]) -> list:
    """What the fuzzy term does (eq. 29): tau_fuzzy against the plant's true B + C.

    One row per diagnostic of the proposed controller and of ``Fuzzy MPD+G (49)`` (the other
    labels are left out) and per joint, in joint order (every joint ``j`` with a
    ``rms_fuzzy_j`` key in the diagnostic): the RMS values, the relative error, the
    correlation and the share of B + C in the torque.

    Parameters
    ----------
    diags : collections.abc.Sequence of dict
        Rows of :func:`fuzzyarm.experiments.steps.fuzzy_diagnostics` (runs of any number of joints).

    Returns
    -------
    list of str
        The Markdown table's lines, the last one empty.

    Raises
    ------
    ValueError
        A shown diagnostic without a ``rms_fuzzy_j`` key, or without one of the other five
        values of a joint it has.
    """
    header = (
        "controller",
        "step",
        "plant",
        "joint",
        "RMS tau_fuzzy [N m]",
        "RMS B + C [N m]",
        "RMS difference [N m]",
        "difference / RMS(B + C)",
        "correlation",
        "B + C share of tau",
    )
    body = []
    for d in diags:
        if d["controller"] not in (PROPOSED, "Fuzzy MPD+G (49)"):
            continue
        joints = sorted(int(m.group(1)) for m in map(_RMS_FUZZY_KEY.fullmatch, d) if m)
        if not joints:
            raise ValueError(
                f"diagnostic of {d['controller']!r}, step {d['step']!r}, plant {d['plant']!r} "
                f"has no rms_fuzzy_<joint> key"
            )
        for j in joints:
            keys = [f"{k}_{j}" for k in _DIAGNOSTIC_VALUES]
            missing = [k for k in keys if k not in d]
            if missing:
                raise ValueError(
                    f"diagnostic of {d['controller']!r}, step {d['step']!r}, plant {d['plant']!r} "
                    f"has no {', '.join(missing)}"
                )
            body.append([d["controller"], d["step"], d["plant"], str(j)] + [fmt(d[k]) for k in keys])
    return _md_table(header, body)


def tuning_table(table: dict) -> list:
    """The tuning of each gains entry: its cost, its free parameters and budget, bounds reached.

    Parameters
    ----------
    table : dict
        The gains, as :func:`fuzzyarm.experiments.steps.load_gains` returns: ``(label, effort weight)``
        to the spec (its ``extra``'s ``cost``, ``free``, ``budget`` and ``bounds_hit`` are read;
        a missing one prints as ``-``, ``0`` or ``none``).

    Returns
    -------
    list of str
        The Markdown table's lines, one row per entry, the last line empty.
    """
    header = ("controller", "effort weight", "tuned cost", "free parameters", "simulations", "bounds reached")
    body = []
    for (label, w), spec in table.items():
        info = spec.extra  # what the tuner recorded beside the gains
        b = info.get("budget", {})
        body.append(
            [
                label,
                fmt(w),
                fmt(info.get("cost"), 4),
                str(len(info.get("free", []))),
                str(b.get("simulations", "-")),
                ", ".join(info.get("bounds_hit", [])) or "none",
            ]
        )
    return _md_table(header, body)


def claims_markdown(items: Sequence[Any], headline: Sequence[str]) -> str:
    """The text of ``claims.md``: the verdicts as one table, each claim's section (its verdict in
    one line, then its evidence as a table), then a headline table of results.

    Parameters
    ----------
    items : collections.abc.Sequence of fuzzyarm.experiments.verdicts.Claim
        The claims, as :func:`fuzzyarm.experiments.claims.claims` and
        :func:`fuzzyarm.experiments.tracking.claims` return.
    headline : collections.abc.Sequence of str
        The lines of the table printed after them (the small step on the certain plant, from
        :func:`condition_table`).

    Returns
    -------
    str
        Markdown, ending with ``LEGEND`` and a newline.
    """
    from . import verdicts  # verdicts formats its numbers with fmt: imported here, not at the top

    lines = [
        "<!-- generated by `fuzzyarm reproduce`; the README's table of verdicts is made from the same claims "
        "and a test checks both -->",
        "",
        "# Verdicts on the paper's claims",
        "",
        "Every controller tuned alike (same tuner, cost, cases, budget). " + verdicts.LEGEND,
        "",
        verdicts.readme_table(items, ""),
    ]
    lines += verdicts.markdown(items, level=2)
    lines += [
        f"## Small step, certain plant ({SEEDS} noise draws per disturbed cell, mean [95 % interval])",
        "",
    ]
    lines += list(headline)
    lines.append(LEGEND)
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- files

RUN_COLUMNS = (
    CONDITION_KEYS[:-2]
    + ("seed",)
    + CONDITION_KEYS[-2:]
    + (
        "rise_time",
        "overshoot_pct",
        "settling_time",
        "steady_state_error",
        "itae",
        "itae_per_unit",
        "fluctuation",
        "peak_torque",
        "rms_torque",
        "torque_total_variation",
        "effort",
        "saturated_pct",
        "diverged",
    )
)
SUMMARY_COLUMNS = CONDITION_KEYS + ("runs",) + SUMMARY_METRICS + ("itae_low", "itae_high", "diverged_runs")


def csv_text(rows: Sequence[dict], columns: Sequence[str]) -> str:
    """Rows as CSV text: a header line, then one line per row, floats with 10 significant digits.

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        The rows; other keys than ``columns`` are left out.
    columns : collections.abc.Sequence of str
        The columns, in order (e.g. ``RUN_COLUMNS`` or ``SUMMARY_COLUMNS``).

    Returns
    -------
    str
        The CSV text, ``\\n`` line ends.

    Raises
    ------
    KeyError
        A row lacks a column.
    """
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{r[k]:.10g}" if isinstance(r[k], float) else r[k]) for k in columns})
    return buf.getvalue()


def results_markdown(summary, rows, diags, table, header: str) -> str:
    """The text of ``results.md``: every table of the run, with their explanations.

    The paper's cases (:func:`condition_table`, each step and plant), the held-out cases
    (:func:`held_out_table`), the readings of "40 %" (:func:`readings_table`), effort against
    accuracy (:func:`pareto_table`), the fuzzy term (:func:`diagnostics_table`) and the tuning
    (:func:`tuning_table`), for every label of :data:`fuzzyarm.experiments.steps.CONTROLLERS`.

    Parameters
    ----------
    summary : collections.abc.Sequence of dict
        Rows of :func:`fuzzyarm.experiments.steps.summarize`.
    rows : collections.abc.Sequence of dict
        Rows of :func:`fuzzyarm.experiments.steps.run_row`.
    diags : collections.abc.Sequence of dict
        Rows of :func:`fuzzyarm.experiments.steps.fuzzy_diagnostics`.
    table : dict
        The gains, as :func:`fuzzyarm.experiments.steps.load_gains` returns.
    header : str
        The first lines (the title and a description of the run).

    Returns
    -------
    str
        Markdown, ending with a newline.
    """
    lines = [
        header,
        "",
        LEGEND,
        "",
        '"ITAE": sum over both joints; "fluctuation": standard deviation of the error over the last second '
        'under the torque disturbance; "effort": sum over joints of RMS torque / torque limit; "sat. ref.": share of samples '
        "with a joint at its torque limit under the reference disturbance.",
        "",
    ]
    for step in STEPS:
        for plant in PAPER_PLANTS:
            lines += [f"## Paper's cases: step {step} {fmt_q(q_target(step))}, {plant} plant (in-sample)", ""]
            lines += condition_table(summary, step, plant, CONTROLLERS)
    lines += [
        "## Held-out cases (steps "
        + ", ".join(fmt_q(v) for v in HELD_OUT_STEPS.values())
        + "; certain plant, 1 kg and 3 kg at the tip)",
        "",
        f"Geometric-mean ITAE ratio to {BASELINE} over paired runs, 95 % interval.",
        "",
    ]
    lines += held_out_table(rows, CONTROLLERS)
    lines += [
        '## Readings of "40 %" (small step, certain plant, mean over seeds)',
        "",
        "amplitude: sigma = 0.4 U; power: Simulink noise power 0.4 U^2, sigma = U sqrt(0.4 / Tn). "
        "Torque injection: U = |G(q_d)|; reference injection: U = the step.",
        "",
    ]
    lines += readings_table(summary)
    lines += [
        "## Effort against accuracy (each controller tuned under each effort weight w)",
        "",
        "Held-out cases; ITAE per unit step and effort, means over runs. Figure: pareto.png.",
        "",
    ]
    lines += pareto_table(pareto_points(rows))
    lines += ["## What the fuzzy term does (eq. 29), undisturbed paper cases", ""]
    lines += diagnostics_table(diags)
    lines += ["## Tuning (fuzzyarm.experiments.gains; the command of each is in its file)", ""]
    lines += tuning_table(table)
    return "\n".join(lines) + "\n"


def fmt_q(q: Sequence[float]) -> str:
    """Joint positions for a title: ``(0.3142, 0.1047) rad``.

    Parameters
    ----------
    q : collections.abc.Sequence of float
        The positions [rad].

    Returns
    -------
    str
        Each with 4 decimals, in parentheses, then ``rad``.
    """
    return "(" + ", ".join(f"{v:.4f}" for v in q) + ") rad"
