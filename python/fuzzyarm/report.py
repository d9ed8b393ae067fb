"""The text of ``fuzzyarm reproduce``'s files: tables a person reads (no bare inf or nan) and
CSV. They are written by :mod:`fuzzyarm.outputs` (atomic, manifest last)."""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from . import gains, stats
from .experiment import (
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
    """A number for a table a person reads: no bare inf or nan; tiny values print as 0."""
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
    """The paper's cases for one step and plant: accuracy beside effort, every controller."""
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
    header = ("controller",) + tuple(f"w = {w:g}: ITAE/unit, effort" for w in gains.EFFORT_WEIGHTS)
    body = [[c] + [f"{fmt(y)}, {fmt(x)}" for _, x, y in pts] for c, pts in points.items()]
    return _md_table(header, body)


def diagnostics_table(diags: Sequence[dict]) -> list:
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
        for j in (1, 2):
            body.append(
                [d["controller"], d["step"], d["plant"], str(j)]
                + [
                    fmt(d[f"{k}_{j}"])
                    for k in ("rms_fuzzy", "rms_bc", "rms_diff", "relative_error", "correlation", "bc_share")
                ]
            )
    return _md_table(header, body)


def tuning_table(table: dict) -> list:
    header = ("controller", "effort weight", "tuned cost", "free parameters", "simulations", "bounds reached")
    body = []
    for (label, w), spec in table.items():
        b = spec.get("budget", {})
        body.append(
            [
                label,
                fmt(w),
                fmt(spec.get("cost"), 4),
                str(len(spec.get("tuned", {}))),
                str(b.get("simulations", "-")),
                ", ".join(spec.get("bounds_hit", [])) or "none",
            ]
        )
    return _md_table(header, body)


def claims_markdown(items: Sequence[dict], headline: Sequence[str]) -> str:
    lines = [
        "<!-- generated by `fuzzyarm reproduce`; the README quotes it and a test checks the quote -->",
        "",
        "### Verdicts on the paper's claims",
        "",
        "Every controller tuned alike (same tuner, cost, cases, budget); ratios are geometric means of "
        "proposed / other over paired runs (same case, same noise draw) with 95 % intervals; a claim "
        "holds only where its whole interval does.",
        "",
    ]
    for it in items:
        lines.append(f"- **{it['claim']}** Verdict: **{it['verdict']}**. {it['evidence']}")
    lines += [
        "",
        f"### Small step, certain plant ({SEEDS} noise draws per disturbed cell, mean [95 % interval])",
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
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{r[k]:.10g}" if isinstance(r[k], float) else r[k]) for k in columns})
    return buf.getvalue()


def results_markdown(summary, rows, diags, table, header: str) -> str:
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
    lines += ["## Tuning (fuzzyarm.gains; the command of each is in its file)", ""]
    lines += tuning_table(table)
    return "\n".join(lines) + "\n"


def fmt_q(q: Sequence[float]) -> str:
    return "(" + ", ".join(f"{v:.4f}" for v in q) + ") rad"
