"""``fuzzyarm reproduce``: the paper's experiment as a fair test of its claims.

On the Pelican, steps from home (q = 0, hanging down) for every controller of the paper,
each tuned alike (:mod:`fuzzyarm.experiments.gains`: same tuner, cost, cases, budget and bound widths),
plus ablations of the proposed controller. Five groups of runs, the first four in one C++ batch
(chunked), the fifth in another:

* ``paper``: the tuner's two steps on the certain and the uncertain plant (in-sample steps
  and plants; 3 s instead of the tuner's 2 s; noise seeds the tuner never saw), without
  disturbance and with the 40 % disturbance at the torque and at the reference;
* ``held-out``: three other steps on the certain plant and with 1 kg and 3 kg at the tip,
  without disturbance and with the torque disturbance (cases the tuner never saw);
* ``readings``: the readings of "40 %" (amplitude sigma = 0.4 U or Simulink noise power
  0.4 U^2, at the torque or at the reference, noise sample time Tn = 1, 10, 100 ms) on the
  small step, for the tuned controllers;
* ``pareto``: each controller tuned under each effort weight, on the held-out cases;
* ``tracking``: fast sinusoids and quintic moves where B + C is a real share of the torque,
  with PD + gravity, computed torque, the proposed controller and the learned fuzzy
  basis-function term (offline and online) tuned alike on tracking motions
  (:mod:`fuzzyarm.experiments.tracking`); ``tracking.csv`` and ``tracking.md``, its claims in ``claims.md``.

Every disturbed case runs over ``seeds`` noise draws (20), the same draw for every
controller, so comparisons are paired; intervals are 95 % Student-t intervals over seeds
(and cases). ``claims.md`` states each claim of the paper with its verdict, computed from the
run (:func:`fuzzyarm.experiments.claims.claims`). Seeds are fixed: two runs give identical files.
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Callable

from .. import outputs
from . import report, tracking
from . import steps as experiment
from .claims import claims
from .steps import (
    DURATION,
    PROPOSED,
    SEED_BASE,
    SEEDS,
    STEPS,
    build_cases,
    load_gains,
    simulate_cases,
    summarize,
)

MANIFEST = "manifest.json"  # written last: a folder without it is an interrupted run
PLANTS = ("ours", "mujoco")  # the plant's integrator: our C++ RK4, or MuJoCo stepped from Python


def run(
    out_dir: str | os.PathLike = "fuzzyarm-results",
    gains_sources: Sequence = (),
    plant: str = "ours",
    plots: bool = True,
    seeds: int = SEEDS,
    defaults: bool = False,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """Runs the whole experiment and writes its files into ``out_dir``.

    The files: ``runs.csv`` (one row per run), ``results.csv`` and ``results.md`` (one row per
    condition), ``tracking.csv`` and ``tracking.md`` (the ``tracking`` group), ``claims.md``,
    the figures (with ``plots``) and, last, ``manifest.json``; an old
    manifest is removed first, so an interrupted run leaves a folder without one.

    Parameters
    ----------
    out_dir : str or path-like, optional
        The output folder, created if missing. Default: ``"fuzzyarm-results"``.
    gains_sources : list of str or path-like, optional
        Gains that replace the shipped ones, as :func:`fuzzyarm.experiments.steps.load_gains` reads them
        (``fuzzyarm tune`` files, ``fuzzyarm tune-all`` folders). Default: ``()``, the shipped
        gains.
    plant : str, optional
        The plant's integrator: ``"ours"`` (the C++ RK4; every group of runs) or ``"mujoco"``
        (MuJoCo stepped from Python; the ``paper``, ``held-out`` and ``tracking`` groups only). Default:
        ``"ours"``.
    plots : bool, optional
        Write the figures too. Default: ``True``.
    seeds : int, optional
        Noise draws per disturbed case, at least 2. Default: :data:`fuzzyarm.experiments.steps.SEEDS`
        (20).
    defaults : bool, optional
        Run every controller with its documented default parameters (untuned) instead of the
        tuned gains. Default: ``False``.
    progress : callable or None, optional
        Called with a message (str) at each stage. Default: ``None``, silent.

    Returns
    -------
    dict
        ``"rows"`` (list of dict, one per run), ``"summary"`` (list of dict, one per condition),
        ``"tracking_rows"`` (list of dict, one per run of the ``tracking`` group,
        :func:`fuzzyarm.experiments.tracking.run_row`), ``"diagnostics"`` (list of dict, the fuzzy-term
        diagnostics), ``"claims"`` (list of
        :class:`fuzzyarm.experiments.verdicts.Claim`, as :func:`fuzzyarm.experiments.claims.claims` and
        :func:`fuzzyarm.experiments.tracking.claims` return), ``"files"`` (list of pathlib.Path, the files
        written, the manifest last), ``"seconds"`` (float, the run's wall time [s]) and
        ``"cases"`` (list of :class:`fuzzyarm.experiments.steps.Run`, the runs).

    Raises
    ------
    ValueError
        An unknown ``plant``, or ``seeds`` that is not an integer of at least 2.
    fuzzyarm.outputs.OutputError
        ``out_dir`` cannot be written (checked before any simulation).
    """
    progress = progress or (lambda msg: None)
    if plant not in PLANTS:
        raise ValueError(f"unknown plant {plant!r}; choose one of {', '.join(PLANTS)}")
    if int(seeds) != seeds or seeds < 2:
        raise ValueError(f"seeds must be an integer >= 2 (intervals need two draws), got {seeds}")
    t0 = time.perf_counter()
    table = load_gains(gains_sources)
    tracking_table = tracking.default_table() if defaults else tracking.load_table(gains_sources)
    out = Path(out_dir)
    # The folder is checked before any simulation; an old manifest goes first, so a run
    # interrupted from here on leaves a folder without one (fuzzyarm.outputs.verify_manifest).
    outputs.check_writable(out / MANIFEST, make_parents=True)
    (out / MANIFEST).unlink(missing_ok=True)
    groups = ("paper", "held-out", "readings", "pareto") if plant == "ours" else ("paper", "held-out")
    cases = build_cases(int(seeds), groups)
    progress(
        f"simulating {len(cases)} closed-loop runs ({DURATION:g} s each), {seeds} noise draws per disturbed case"
    )
    rows, diags, kept = simulate_cases(cases, table, defaults, plant, progress=progress)
    summary = summarize(rows)
    tracking_rows = tracking.simulate_cases(
        tracking.build_cases(int(seeds)), tracking_table, plant, progress=progress
    )
    items = claims(rows, diags, table) + tracking.claims(tracking_rows)
    header = (
        "# fuzzyarm reproduce: results\n\n"
        f"Pelican arm, steps from home, {DURATION:g} s at 1 kHz (RK4, 10 substeps), plant: {plant}; "
        f"{seeds} noise draws (seeds {SEED_BASE}-{SEED_BASE + seeds - 1}) per disturbed case, the same for every "
        f"controller. Gains: {'documented defaults (untuned)' if defaults else 'tuned alike (fuzzyarm.experiments.gains)'}"
        + (f", replaced from {', '.join(map(str, gains_sources))}" if gains_sources else "")
        + "."
    )
    files = [
        outputs.write_atomic(out / "runs.csv", report.csv_text(rows, report.RUN_COLUMNS)),
        outputs.write_atomic(out / "results.csv", report.csv_text(summary, report.SUMMARY_COLUMNS)),
        outputs.write_atomic(
            out / "results.md", report.results_markdown(summary, rows, diags, table, header)
        ),
        outputs.write_atomic(out / "tracking.csv", report.csv_text(tracking_rows, tracking.ROW_COLUMNS)),
        outputs.write_atomic(
            out / "tracking.md", tracking.markdown(tracking_rows, tracking_table, plant, seeds)
        ),
    ]
    if items:
        headline = report.condition_table(summary, "small", "certain", experiment.CONTROLLERS)
        files.append(outputs.write_atomic(out / "claims.md", report.claims_markdown(items, headline)))
    if plots:
        from . import figures as plotting

        progress("plotting")
        proposed = experiment.controller_spec(PROPOSED, table, 0.0, defaults).build(
            experiment.plants()["certain"][0]
        )
        files += plotting.reproduce_figures(
            out, kept, STEPS, PROPOSED, experiment.pareto_points(rows) if plant == "ours" else {}, proposed
        )
    arguments = {
        "gains": [str(g) for g in gains_sources],
        "plant": plant,
        "plots": plots,
        "seeds": seeds,
        "default_gains": defaults,
    }
    files.append(
        outputs.write_manifest(
            out, [Path(f).absolute() for f in files], arguments, name=MANIFEST, command="fuzzyarm reproduce"
        )
    )
    elapsed = time.perf_counter() - t0
    progress(f"done in {elapsed:.1f} s")
    return {
        "rows": rows,
        "tracking_rows": tracking_rows,
        "summary": summary,
        "diagnostics": diags,
        "claims": items,
        "files": files,
        "seconds": elapsed,
        "cases": cases,
    }
