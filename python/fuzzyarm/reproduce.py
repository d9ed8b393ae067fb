"""``fuzzyarm reproduce``: the paper's experiment as a fair test of its claims.

On the Pelican, steps from home (q = 0, hanging down) for every controller of the paper,
each tuned alike (:mod:`fuzzyarm.gains`: same tuner, cost, cases, budget and bound widths),
plus ablations of the proposed controller. Four groups of runs, all in one C++ batch:

* ``paper``: the tuner's two steps on the certain and the uncertain plant (in-sample steps
  and plants; 3 s instead of the tuner's 2 s; noise seeds the tuner never saw), without
  disturbance and with the 40 % disturbance at the torque and at the reference;
* ``held-out``: three other steps on the certain plant and with 1 kg and 3 kg at the tip,
  without disturbance and with the torque disturbance (cases the tuner never saw);
* ``readings``: the readings of "40 %" (amplitude sigma = 0.4 U or Simulink noise power
  0.4 U^2, at the torque or at the reference, noise sample time Tn = 1, 10, 100 ms) on the
  small step, for the tuned controllers;
* ``pareto``: each controller tuned under each effort weight, on the held-out cases.

Every disturbed case runs over ``seeds`` noise draws (20), the same draw for every
controller, so comparisons are paired; intervals are 95 % Student-t intervals over seeds
(and cases). ``claims.md`` states each claim of the paper with its verdict, computed from the
run (:func:`claims`). Seeds are fixed: two runs give identical files.
"""
from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any, Callable, Iterable, Optional, Sequence

import numpy as np

from . import control, gains, metrics, sim, stats

# --------------------------------------------------------------------------- what is compared

TUNED = tuple(gains.TUNED)
PROPOSED = "Fuzzy MPD+G (7)"
BASELINE = "PD+G"
RETUNED = next(iter(gains.ABLATION_RETUNED))
UNTUNED = "Fuzzy MPD+G (7), untuned defaults"
# Ablations: the proposed controller's tuned gains with one part changed.
ABLATIONS = {
    "Fuzzy MPD+G (7), theta = 0": {"theta": 0.0},
    "Fuzzy MPD+G (7), alpha off": {"tuning_mode": "off"},
    "Fuzzy MPD+G (7), alpha literal eq. 30": {"tuning_mode": "literal"},
    "Fuzzy MPD+G (7), derivative kick": {"derivative_kick": True},
    "Fuzzy MPD+G (7), M^ = I": {"inertia": "identity"},
}
CONTROLLERS = TUNED + (RETUNED,) + tuple(ABLATIONS) + (UNTUNED,)

# --------------------------------------------------------------------------- the cases

STEPS = {"small": (math.pi / 10, math.pi / 30), "large": (math.pi / 2, math.pi / 4)}
HELD_OUT_STEPS = {"h1": (math.pi / 4, math.pi / 6), "h2": (-math.pi / 6, math.pi / 3),
                  "h3": (math.pi / 3, -math.pi / 4)}
PAPER_PLANTS = ("certain", "uncertain")
HELD_OUT_PLANTS = ("certain", "payload 1 kg", "payload 3 kg")
DURATION = 3.0
SEEDS = 20
SEED_BASE = 1000  # the tuner used seeds 1 and 2
DISTURBANCE_FRACTION = 0.40
DEFAULT_TN = 1e-3
READING_TNS = (1e-3, 1e-2, 1e-1)
PARETO_SEEDS = 5
TAIL_WINDOW = 1.0  # [s]: the fluctuation index is the error's standard deviation over the last second


@dataclasses.dataclass(frozen=True)
class Case:
    """One closed-loop run: which group, step, plant, disturbance (injection, reading, Tn),
    noise seed (None without disturbance), controller and effort weight of its gains."""

    group: str
    step: str
    plant: str
    disturbance: str  # none | torque | reference
    reading: str      # amplitude | power ("-" without disturbance)
    Tn: float
    seed: Optional[int]
    controller: str
    effort_weight: float = 0.0

    @property
    def condition(self) -> tuple:
        """Everything but the seed: the runs a mean over seeds is taken over."""
        return (self.group, self.step, self.plant, self.disturbance, self.reading, self.Tn, self.controller,
                self.effort_weight)


def _q_target(step: str) -> tuple:
    return STEPS.get(step) or HELD_OUT_STEPS[step]


def _seeds(n: int) -> list:
    return [SEED_BASE + k for k in range(n)]


def _disturbed(group, step, plant, controller, seeds, injection, reading="amplitude", Tn=DEFAULT_TN, w=0.0):
    return [Case(group, step, plant, injection, reading, Tn, s, controller, w) for s in seeds]


def build_cases(seeds: int = SEEDS, groups: Sequence[str] = ("paper", "held-out", "readings", "pareto"),
                controllers: Sequence[str] = CONTROLLERS) -> list:
    cases = []
    ss = _seeds(seeds)
    for c in controllers:
        if "paper" in groups:
            for step in STEPS:
                for plant in PAPER_PLANTS:
                    cases.append(Case("paper", step, plant, "none", "-", DEFAULT_TN, None, c))
                    for inj in ("torque", "reference"):
                        cases += _disturbed("paper", step, plant, c, ss, inj)
        if "held-out" in groups:
            for step in HELD_OUT_STEPS:
                for plant in HELD_OUT_PLANTS:
                    cases.append(Case("held-out", step, plant, "none", "-", DEFAULT_TN, None, c))
                    if c not in ABLATIONS and c != UNTUNED:  # ablations: undisturbed held-out cases only
                        cases += _disturbed("held-out", step, plant, c, ss, "torque")
        if "readings" in groups and c in TUNED:
            for inj in ("torque", "reference"):
                for reading in ("amplitude", "power"):
                    for Tn in READING_TNS:
                        cases += _disturbed("readings", "small", "certain", c, ss, inj, reading, Tn)
        if "pareto" in groups and c in TUNED:
            for w in gains.EFFORT_WEIGHTS:
                for step in HELD_OUT_STEPS:
                    for plant in HELD_OUT_PLANTS:
                        cases.append(Case("pareto", step, plant, "none", "-", DEFAULT_TN, None, c, w))
                    cases += _disturbed("pareto", step, "certain", c, _seeds(min(seeds, PARETO_SEEDS)), "torque",
                                        w=w)
    return cases


def plants() -> dict:
    """Plant label -> (controller model, plant). The controller model is always the nominal
    Pelican with the scenario friction; ``uncertain`` adds 2 kg and 20 % friction (tuned on),
    ``payload 1 kg`` / ``payload 3 kg`` only the mass (held out)."""
    model, certain = sim.scenario("certain")
    _, uncertain = sim.scenario("uncertain")
    return {"certain": (model, certain), "uncertain": (model, uncertain),
            "payload 1 kg": (model, model.with_tip_payload(1.0)), "payload 3 kg": (model, model.with_tip_payload(3.0))}


def disturbance_sigma(plant, q_target, injection: str, reading: str, Tn: float,
                      fraction: float = DISTURBANCE_FRACTION) -> np.ndarray:
    """sigma of the band-limited white noise for one reading of the paper's "40 %":
    ``amplitude``: sigma = fraction U; ``power``: Simulink noise power P = fraction U^2, whose
    samples have variance P / Tn, so sigma = U sqrt(fraction / Tn). U as in
    :func:`fuzzyarm.sim.paper_disturbance` (|G(q_d)| at the torque, the step at the reference)."""
    U = sim.paper_disturbance(plant, q_target, injection, 1.0)
    if reading == "amplitude":
        return fraction * U
    if reading == "power":
        return U * math.sqrt(fraction / Tn)
    raise ValueError(f"unknown reading {reading!r}; choose amplitude or power")


# --------------------------------------------------------------------------- gains

def load_gains(sources: Sequence[str | os.PathLike] = ()) -> dict:
    """{(label, effort weight): spec}: the shipped gains, replaced by those in ``sources``
    (each a ``fuzzyarm tune`` file, a ``fuzzyarm tune-all`` folder, or a JSON object
    ``{"controllers": {label: spec}}``). A file whose controller matches no label is an error."""
    table = {}
    for label, w in gains.entries():
        try:
            table[(label, w)] = gains.load(label, w)
        except FileNotFoundError:
            pass  # may come from a source; checked below
    for src in sources:
        path = Path(src)
        if path.is_dir():
            found = 0
            for label, w in gains.entries():
                if (path / gains.file_name(label, w)).exists():
                    table[(label, w)] = gains.load(label, w, path)
                    found += 1
            if not found:
                raise ValueError(f"--gains {path}: no gains files of `fuzzyarm tune-all` in this folder")
            continue
        try:
            doc = json.loads(path.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise ValueError(f"cannot read --gains {path}: {exc}") from None
        if isinstance(doc, dict) and isinstance(doc.get("controllers"), dict):
            for label, spec in doc["controllers"].items():
                if label not in CONTROLLERS or label in ABLATIONS or label == UNTUNED:
                    raise ValueError(f"--gains {path}: unknown controller label {label!r}; "
                                     f"known: {', '.join([*TUNED, RETUNED])}")
                checked = gains.tuning.parse_gains(json.dumps(spec), f"{path}: {label}")
                table[(label, float(spec.get("problem", {}).get("effort_weight", 0.0)))] = checked
            continue
        spec = gains.tuning.parse_gains(json.dumps(doc), str(path))
        table[(_label_of(spec, path), float(spec.get("problem", {}).get("effort_weight", 0.0)))] = spec
    missing = [gains.file_name(label, w) for label, w in gains.entries() if (label, w) not in table]
    if missing:
        raise FileNotFoundError(f"no gains for {len(missing)} controllers ({', '.join(missing[:3])}, ...); "
                                "make them with `fuzzyarm tune-all` and pass the folder with --gains")
    return table


def _label_of(spec: dict, path) -> str:
    name = spec["controller"]
    if name == "fuzzy-pd-gravity":
        rb = str(spec["params"].get("rule_base", "7"))
        theta = spec["params"].get("theta", 1.0)
        if rb == "7" and not np.any(np.asarray(theta, dtype=float)):
            return RETUNED
        return f"Fuzzy MPD+G ({rb})"
    for label, (controller, _) in gains.TUNED.items():
        if controller == name:
            return label
    raise ValueError(f"--gains {path}: unknown controller {name!r}")


def controller_params(label: str, table: dict, effort_weight: float = 0.0, defaults: bool = False) -> tuple:
    """(controller name, parameters) of a label of :data:`CONTROLLERS`."""
    if label == UNTUNED:
        return "fuzzy-pd-gravity", {"rule_base": "7"}
    if label in ABLATIONS:
        name, params = controller_params(PROPOSED, table, effort_weight, defaults)
        return name, {**params, **ABLATIONS[label]}
    name, fixed = gains.TUNED.get(label) or gains.ABLATION_RETUNED[label]
    if defaults:
        return name, dict(fixed)
    return name, dict(table[(label, effort_weight)]["params"])


# --------------------------------------------------------------------------- running

def _jobs(cases: Sequence[Case], table: dict, defaults: bool) -> list:
    arms = plants()
    built: dict = {}
    jobs = []
    for case in cases:
        model, plant = arms[case.plant]
        key = (case.controller, case.effort_weight)
        if key not in built:
            name, params = controller_params(case.controller, table, case.effort_weight, defaults)
            built[key] = control.make(name, model, **params)
        q_d = _q_target(case.step)
        sigma = 0.0 if case.disturbance == "none" else disturbance_sigma(plant, q_d, case.disturbance, case.reading,
                                                                          case.Tn)
        jobs.append(sim.Job(plant, built[key], sim.step(q_d), DURATION, injection=case.disturbance,
                            disturbance_sigma=sigma, disturbance_Tn=case.Tn,
                            seed=0 if case.seed is None else case.seed))
    return jobs


def _effort(result, tau_max: np.ndarray) -> float:
    return float(np.sum(np.asarray(result.rms_torque, dtype=float) / tau_max))


def run_row(case: Case, result, tau_max: np.ndarray) -> dict:
    """The overall metrics of one run (see :mod:`fuzzyarm.metrics`), plus the fluctuation
    index (the standard deviation of the error over the last :data:`TAIL_WINDOW` s, root-sum-
    square over joints: what oscillates, without the steady offset), the effort
    (sum_j rms tau_j / tau_max_j), the ITAE per unit step, the saturated share and divergence."""
    t, q, q_ref, tau = (np.asarray(getattr(result, k)) for k in ("t", "q", "q_ref", "torque"))
    m = metrics.step_metrics(t, q, q_ref, tau)["overall"]
    tail = t >= t[-1] - TAIL_WINDOW + 1e-12
    e = (q_ref - q)[tail]
    amp = np.abs(np.asarray(_q_target(case.step)))
    itae_j = np.asarray(result.itae, dtype=float)
    row = dataclasses.asdict(case)
    row.update({k: float(m[k]) for k in ("rise_time", "overshoot_pct", "settling_time", "steady_state_error", "itae",
                                          "peak_torque", "rms_torque", "torque_total_variation")})
    row["fluctuation"] = float(np.sqrt(np.sum(np.var(e, axis=0))))
    row["itae_per_unit"] = float(np.sum(itae_j / amp))
    row["effort"] = _effort(result, tau_max)
    row["saturated_pct"] = 100.0 * result.saturated_samples / max(1, result.samples)
    row["diverged"] = bool(result.diverged)
    return row


def fuzzy_diagnostics(case: Case, result) -> Optional[dict]:
    """eq. 29 along one run: per joint, RMS of tau_fuzzy and of the plant's true B + C, the
    RMS of their difference, the relative error (difference / RMS(B + C)), their correlation,
    and the share of B + C in the applied torque (RMS(B + C) / RMS(tau))."""
    tf = getattr(result, "fuzzy_torque", None)
    bc = getattr(result, "coriolis_centrifugal", None)
    if tf is None or bc is None:
        return None
    tf, bc, tau = np.asarray(tf), np.asarray(bc), np.asarray(result.torque)
    out = dataclasses.asdict(case)
    rms = lambda x: float(np.sqrt(np.mean(x * x)))  # noqa: E731
    for j in range(tf.shape[1]):
        a, b = tf[:, j], bc[:, j]
        corr = float(np.corrcoef(a, b)[0, 1]) if a.std() > 0 and b.std() > 0 else float("nan")
        out.update({f"rms_fuzzy_{j + 1}": rms(a), f"rms_bc_{j + 1}": rms(b), f"rms_diff_{j + 1}": rms(a - b),
                    f"relative_error_{j + 1}": rms(a - b) / rms(b) if rms(b) > 0 else float("inf"),
                    f"correlation_{j + 1}": corr, f"bc_share_{j + 1}": rms(b) / rms(tau[:, j]) if rms(tau[:, j]) else 0.0})
    return out


def _simulate(jobs: Sequence, plant: str) -> list:
    if plant == "ours":
        return sim.simulate_batch(jobs)
    from . import mujoco as fmj

    return [fmj.simulate_mujoco(j.plant, j.controller, j.reference, j.duration, Ts=j.Ts, substeps=j.substeps,
                                injection=j.injection, disturbance_sigma=j.disturbance_sigma,
                                disturbance_Tn=j.disturbance_Tn, seed=j.seed) for j in jobs]


FIGURE_CONTROLLERS = TUNED + (UNTUNED,)


def _keep_for_figures(case: Case) -> bool:
    return (case.group == "paper" and case.controller in FIGURE_CONTROLLERS and case.seed in (None, SEED_BASE)
            and case.reading in ("-", "amplitude"))


def simulate_cases(cases: Sequence[Case], table: dict, defaults: bool = False, plant: str = "ours",
                   chunk: int = 512, progress: Callable[[str], None] = lambda m: None) -> tuple:
    """Runs ``cases`` in chunks (so memory stays bounded); returns (rows, diagnostics, kept
    results for the figures)."""
    tau_max = np.asarray(plants()["certain"][0].torque_limits, dtype=float)
    rows, diags, kept = [], [], {}
    for start in range(0, len(cases), chunk):
        part = cases[start:start + chunk]
        results = _simulate(_jobs(part, table, defaults), plant)
        for case, result in zip(part, results):
            rows.append(run_row(case, result, tau_max))
            if case.group == "paper" and case.disturbance == "none" and case.controller.startswith("Fuzzy"):
                d = fuzzy_diagnostics(case, result)
                if d is not None:
                    diags.append(d)
            if _keep_for_figures(case):
                kept[case] = result
        progress(f"{min(start + chunk, len(cases))}/{len(cases)} runs")
    return rows, diags, kept


# --------------------------------------------------------------------------- summaries

SUMMARY_METRICS = ("itae", "itae_per_unit", "fluctuation", "rise_time", "settling_time", "overshoot_pct",
                   "steady_state_error", "peak_torque", "rms_torque", "torque_total_variation", "effort",
                   "saturated_pct")


def _finite_mean(values: Sequence[float]) -> float:
    """Mean over runs; inf (never rose / settled) if any run is inf, NaN if all are NaN."""
    vals = [v for v in values if not math.isnan(v)]
    if not vals:
        return float("nan")
    return float("inf") if any(math.isinf(v) for v in vals) else math.fsum(vals) / len(vals)


def summarize(rows: Sequence[dict]) -> list:
    """One row per condition (every case field but the seed): means over seeds, with the 95 %
    interval of the ITAE, and the count of diverged runs."""
    groups: dict = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in _CONDITION_KEYS), []).append(r)
    out = []
    for key, rs in groups.items():
        s = dict(zip(_CONDITION_KEYS, key))
        s["runs"] = len(rs)
        for m in SUMMARY_METRICS:
            s[m] = _finite_mean([r[m] for r in rs])
        ci = stats.mean_interval([r["itae"] for r in rs])
        s["itae_low"], s["itae_high"] = ci.low, ci.high
        s["diverged_runs"] = sum(bool(r["diverged"]) for r in rs)
        out.append(s)
    return out


_CONDITION_KEYS = ("group", "step", "plant", "disturbance", "reading", "Tn", "controller", "effort_weight")


def _select(rows: Iterable[dict], **match) -> list:
    return [r for r in rows if all(r[k] == v for k, v in match.items())]


def _paired(rows: Sequence[dict], a: str, b: str, metric: str, **match) -> stats.Interval:
    """Geometric-mean ratio a/b of ``metric`` over the runs both share (same case and seed)."""
    key = lambda r: (r["group"], r["step"], r["plant"], r["disturbance"], r["reading"], r["Tn"], r["seed"],  # noqa: E731
                     r["effort_weight"])
    ra = {key(r): r[metric] for r in _select(rows, controller=a, **match)}
    rb = {key(r): r[metric] for r in _select(rows, controller=b, **match)}
    common = sorted(set(ra) & set(rb), key=str)
    if not common:
        raise ValueError(f"no shared runs of {a!r} and {b!r} for {match}")
    return stats.ratio_interval([ra[k] for k in common], [rb[k] for k in common])


# --------------------------------------------------------------------------- formatting

ZERO_BELOW = 1e-9  # an error below a nanoradian, or a torque below a nano-newton-metre, is numerically zero
LEGEND = ("\"never\": the response never reached the band (rise: 90 %; settling: 2 % band) within the run; "
          "\"-\": not defined. Values below 1e-9 print as 0.")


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


def _cell(summary: Sequence[dict], metric: str, interval: bool = False, **match) -> str:
    rs = _select(summary, **match)
    if not rs:
        return "-"
    r = rs[0]
    if interval and r["runs"] > 1:
        return fmt_interval(stats.Interval(r[metric], r["itae_low"], r["itae_high"], r["runs"]))
    return fmt(r[metric])


def condition_table(summary: Sequence[dict], step: str, plant: str, controllers: Sequence[str]) -> list:
    """The paper's cases for one step and plant: accuracy beside effort, every controller."""
    header = ("controller", "ITAE, no disturbance", "ITAE, 40 % torque (ours)", "ITAE, 40 % reference (paper)",
              "fluctuation [rad]", "settle [s]", "SSE [rad]", "peak tau [N m]", "effort", "sat. ref. [%]")
    body = []
    for c in controllers:
        m = dict(group="paper", step=step, plant=plant, controller=c)
        body.append([c, _cell(summary, "itae", **m, disturbance="none"),
                     _cell(summary, "itae", True, **m, disturbance="torque"),
                     _cell(summary, "itae", True, **m, disturbance="reference"),
                     _cell(summary, "fluctuation", **m, disturbance="torque"),
                     _cell(summary, "settling_time", **m, disturbance="none"),
                     _cell(summary, "steady_state_error", **m, disturbance="none"),
                     _cell(summary, "peak_torque", **m, disturbance="none"),
                     _cell(summary, "effort", **m, disturbance="none"),
                     _cell(summary, "saturated_pct", **m, disturbance="reference")])
    return _md_table(header, body)


def held_out_table(rows: Sequence[dict], controllers: Sequence[str]) -> list:
    header = ("controller", f"ITAE / {BASELINE}, no disturbance", f"ITAE / {BASELINE}, 40 % torque",
              "mean ITAE per unit step", "mean effort", "diverged runs")
    body = []
    for c in controllers:
        rs = _select(rows, group="held-out", controller=c)
        cells = [c]
        for dist in ("none", "torque"):
            if c == BASELINE:
                cells.append("1")
            elif _select(rs, disturbance=dist):
                cells.append(fmt_interval(_paired(rows, c, BASELINE, "itae", group="held-out", disturbance=dist)))
            else:
                cells.append("not run")
        cells += [fmt(_finite_mean([r["itae_per_unit"] for r in rs])), fmt(_finite_mean([r["effort"] for r in rs])),
                  str(sum(r["diverged"] for r in rs))]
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


def pareto_points(rows: Sequence[dict]) -> dict:
    """{controller: [(effort weight, mean effort, mean ITAE per unit step), ...]}."""
    out: dict = {}
    for c in TUNED:
        for w in gains.EFFORT_WEIGHTS:
            rs = _select(rows, group="pareto", controller=c, effort_weight=w)
            if rs:
                out.setdefault(c, []).append((w, _finite_mean([r["effort"] for r in rs]),
                                              _finite_mean([r["itae_per_unit"] for r in rs])))
    return out


def pareto_table(points: dict) -> list:
    header = ("controller",) + tuple(f"w = {w:g}: ITAE/unit, effort" for w in gains.EFFORT_WEIGHTS)
    body = [[c] + [f"{fmt(y)}, {fmt(x)}" for _, x, y in pts] for c, pts in points.items()]
    return _md_table(header, body)


def diagnostics_table(diags: Sequence[dict]) -> list:
    header = ("controller", "step", "plant", "joint", "RMS tau_fuzzy [N m]", "RMS B + C [N m]",
              "RMS difference [N m]", "difference / RMS(B + C)", "correlation", "B + C share of tau")
    body = []
    for d in diags:
        if d["controller"] not in (PROPOSED, "Fuzzy MPD+G (49)"):
            continue
        for j in (1, 2):
            body.append([d["controller"], d["step"], d["plant"], str(j)] +
                        [fmt(d[f"{k}_{j}"]) for k in ("rms_fuzzy", "rms_bc", "rms_diff", "relative_error",
                                                      "correlation", "bc_share")])
    return _md_table(header, body)


def tuning_table(table: dict) -> list:
    header = ("controller", "effort weight", "tuned cost", "free parameters", "simulations", "bounds reached")
    body = []
    for (label, w), spec in table.items():
        b = spec.get("budget", {})
        body.append([label, fmt(w), fmt(spec.get("cost"), 4), str(len(spec.get("tuned", {}))),
                     str(b.get("simulations", "-")), ", ".join(spec.get("bounds_hit", [])) or "none"])
    return _md_table(header, body)


# --------------------------------------------------------------------------- claims

def _ratio_text(ci: stats.Interval) -> str:
    return f"{fmt_interval(ci)}" + (f" over {ci.n} paired runs" if ci.n > 1 else "")


TUNED_BASELINES = ("PID", "PD+G", "CTC", "MPD+G")
PAPER_CONDITIONS = tuple((step, plant) for step in STEPS for plant in PAPER_PLANTS)
CERTAIN, UNCERTAIN = ("certain",), ("uncertain", "payload 1 kg", "payload 3 kg")


def _best_baseline(rows: Sequence[dict], **match) -> str:
    """The tuned baseline (not the proposed family) with the lowest mean ITAE on ``match``."""
    return min(TUNED_BASELINES, key=lambda c: _finite_mean([r["itae"] for r in _select(rows, controller=c, **match)]))


def _per_condition(rows: Sequence[dict], a: str, b: str, metric: str, disturbance: str) -> tuple:
    """The ratio a/b over the seeds of each paper condition (step, plant): (overall verdict, text).
    The claim holds only where it holds in every condition; "mixed" names where it does not."""
    parts, verdicts = [], []
    for step, plant in PAPER_CONDITIONS:
        ci = _paired(rows, a, b, metric, group="paper", disturbance=disturbance, step=step, plant=plant)
        v = stats.verdict(ci)
        verdicts.append(v)
        parts.append(f"{step} step, {plant}: {fmt_interval(ci)} ({v})")
    overall = verdicts[0] if len(set(verdicts)) == 1 else "mixed"
    return overall, "; ".join(parts)


def _pooled(rows: Sequence[dict], a: str, b: str, metric: str, plants_: Sequence[str],
            disturbances=("none", "torque")) -> stats.Interval:
    """a/b pooled over the paper's and the held-out runs on ``plants_``."""
    key = lambda r: (r["group"], r["step"], r["plant"], r["disturbance"], r["seed"])  # noqa: E731
    pick = lambda c: {key(r): r[metric] for r in rows if r["controller"] == c and r["group"] in ("paper", "held-out")  # noqa: E731
                      and r["plant"] in plants_ and r["disturbance"] in disturbances}
    ra, rb = pick(a), pick(b)
    common = sorted(set(ra) & set(rb), key=str)
    return stats.ratio_interval([ra[k] for k in common], [rb[k] for k in common])


def claims(rows: Sequence[dict], diags: Sequence[dict], table: dict) -> list:
    """Each claim of the paper, its verdict and the numbers behind it, from this run.

    A ratio is the geometric mean of proposed / other over paired runs (same case, same noise
    draw), with its 95 % interval. A claim that the proposed controller is better holds only
    where the whole interval is below 1, in every condition it is tested in ("mixed" otherwise,
    naming the conditions)."""
    out = []

    def add(claim: str, verdict: str, evidence: str) -> None:
        out.append({"claim": claim, "verdict": verdict, "evidence": evidence})

    # tracking, no disturbance: deterministic per case, so the interval is over held-out cases
    held = _paired(rows, PROPOSED, BASELINE, "itae", group="held-out", disturbance="none")
    best = _best_baseline(rows, group="held-out", disturbance="none")
    held_best = _paired(rows, PROPOSED, best, "itae", group="held-out", disturbance="none")
    in_sample = ", ".join(
        f"{step}/{plant} {fmt(_paired(rows, PROPOSED, BASELINE, 'itae', group='paper', disturbance='none', step=step, plant=plant).value)}"
        for step, plant in PAPER_CONDITIONS)
    add("Tracks the step better than PD + gravity (Figure 2).", stats.verdict(held),
        f"ITAE ratio proposed / PD + gravity, both tuned alike, on the 9 held-out steps and payloads: "
        f"{_ratio_text(held)}; on the tuner's own steps (step/plant, one run each): {in_sample}. Against the best "
        f"tuned baseline on the held-out cases ({best}): {_ratio_text(held_best)} ({stats.verdict(held_best)}).")
    # disturbance rejection, both injection points
    for inj, words in (("torque", "at the torque (our construction, the default)"),
                       ("reference", "at the step reference (the paper's words)")):
        verdict, text = _per_condition(rows, PROPOSED, BASELINE, "itae", inj)
        best = _best_baseline(rows, group="paper", disturbance=inj)
        ci_best = _paired(rows, PROPOSED, best, "itae", group="paper", disturbance=inj)
        sat = _finite_mean([r["saturated_pct"] for r in _select(rows, group="paper", disturbance=inj,
                                                                controller=PROPOSED)])
        evidence = (f"ITAE ratio proposed / PD + gravity over {SEEDS} paired draws per condition: {text}. Against "
                    f"the best tuned baseline ({best}), pooled: {_ratio_text(ci_best)} ({stats.verdict(ci_best)}). "
                    f"The proposed controller saturates {fmt(sat)} % of the samples.")
        if inj == "torque":
            ho = _paired(rows, PROPOSED, BASELINE, "itae", group="held-out", disturbance="torque")
            evidence += f" Held-out steps and payloads: {_ratio_text(ho)} ({stats.verdict(ho)})."
        add(f"Highly rejects the 40 % band-limited white noise {words}.", verdict, evidence)
    # fluctuation
    verdict, text = _per_condition(rows, PROPOSED, BASELINE, "fluctuation", "torque")
    add("PD + gravity fluctuates under the disturbance; the proposed controller fluctuates less.", verdict,
        f"Standard deviation of the error over the last {TAIL_WINDOW:g} s under the torque disturbance, ratio "
        f"proposed / PD + gravity: {text}.")
    # certain and uncertain systems
    for plants_, words in ((CERTAIN, "certain"), (UNCERTAIN, "partly uncertain")):
        ci = _pooled(rows, PROPOSED, BASELINE, "itae", plants_)
        ci_ctc = _pooled(rows, PROPOSED, "CTC", "itae", plants_)
        worse = _worse_undisturbed(rows, PROPOSED, BASELINE, plants_)
        add(f"Works well in the {words} system.", stats.verdict(ci),
            f"ITAE ratio proposed / PD + gravity pooled over the paper's and the held-out runs on the "
            f"{' and '.join(plants_)} plant{'s' if len(plants_) > 1 else ''} (no disturbance and torque "
            f"disturbance): {_ratio_text(ci)}; proposed / computed torque: {_ratio_text(ci_ctc)} "
            f"({stats.verdict(ci_ctc)}). Undisturbed runs where PD + gravity has the lower ITAE: {worse}.")
    # model-free
    ci_ctc = _pooled(rows, PROPOSED, "CTC", "itae", CERTAIN + UNCERTAIN)
    mf = _pooled(rows, "Fuzzy MPD+G (7), M^ = I", PROPOSED, "itae", CERTAIN + UNCERTAIN, ("none",))
    verdict = "holds" if ci_ctc.high <= 1.1 else "fails" if ci_ctc.low > 1.1 else "inconclusive"
    add("Partly model-free: without a Coriolis model it does as well as computed torque, which has the whole model.",
        verdict,
        "The law (eq. 26) uses M^(q) and G^(q) but no Coriolis model; computed torque uses all three. ITAE ratio "
        f"proposed / computed torque pooled over every plant: {_ratio_text(ci_ctc)} (holds if the interval stays "
        "below 1.1, within 10 % or better). Going further and replacing M^ by the identity multiplies the "
        f"undisturbed ITAE by {_ratio_text(mf)}.")
    # eq. 29
    mine = [d for d in diags if d["controller"] == PROPOSED]
    claim = "The fuzzy term estimates the Coriolis/centrifugal torques B + C (eq. 29)."
    if not mine:
        add(claim, "-", "Not measured: this plant does not record tau_fuzzy and B + C.")
    else:
        rel, corr, share = ([d[f"{k}_{j}"] for d in mine for j in (1, 2)]
                            for k in ("relative_error", "correlation", "bc_share"))
        good = max(rel) < 0.5
        add(claim, "holds" if good else "fails",
            f"Along the paper's undisturbed steps, RMS(tau_fuzzy - (B + C)) / RMS(B + C) is {fmt(min(rel))} to "
            f"{fmt(max(rel))} per joint (the claim needs below 0.5 on every joint), correlation {fmt(min(corr))} to "
            f"{fmt(max(corr))}; B + C is {fmt(min(share))} to {fmt(max(share))} of the RMS torque."
            + ("" if good else " The term acts as extra error feedback, not as an estimate of B + C."))
    # effort: the price at w = 0, and accuracy at equal effort weights
    effort = _paired(rows, PROPOSED, BASELINE, "effort", group="held-out", disturbance="none")
    add("(Not claimed by the paper: the price.) Tuned for accuracy alone, as in the paper, the proposed controller "
        "uses no more torque than PD + gravity.", stats.verdict(effort),
        f"Effort (sum over joints of RMS torque / torque limit) ratio proposed / PD + gravity, both tuned with "
        f"w = 0, on the undisturbed held-out cases: {_ratio_text(effort)}.")
    parts, verdicts = [], []
    for w in gains.EFFORT_WEIGHTS[1:] if _select(rows, group="pareto") else ():
        ci = _paired(rows, PROPOSED, BASELINE, "itae", group="pareto", effort_weight=w)
        ce = _paired(rows, PROPOSED, BASELINE, "effort", group="pareto", effort_weight=w)
        verdicts.append(stats.verdict(ci))
        parts.append(f"w = {w:g}: ITAE {fmt_interval(ci)} ({verdicts[-1]}), effort {fmt_interval(ce)}")
    add("(Not claimed by the paper.) Tuned under the same effort weight, the proposed controller is still more "
        "accurate than PD + gravity.", "-" if not verdicts else verdicts[0] if len(set(verdicts)) == 1 else "mixed",
        "Ratios proposed / PD + gravity over the paired held-out runs of the Pareto sweep (no disturbance and "
        f"{min(SEEDS, PARETO_SEEDS)} torque-disturbance draws per step): " + ("; ".join(parts) or "not run on this plant")
        + ".")
    # which part earns what
    parts = []
    for label in (*ABLATIONS, RETUNED, UNTUNED, "Fuzzy MPD+G (49)"):
        ci = _paired(rows, label, PROPOSED, "itae", group="held-out", disturbance="none")
        parts.append(f"{label}: {fmt_interval(ci)}")
    add("(Ablations) What each part of the proposed controller earns.", "-",
        "ITAE ratio to the tuned proposed controller on the undisturbed held-out cases (above 1: removing or "
        "changing the part hurts): " + "; ".join(parts) + ".")
    return out


def _worse_undisturbed(rows: Sequence[dict], a: str, b: str, plants_: Sequence[str]) -> str:
    """The undisturbed paper and held-out runs on ``plants_`` where ``b`` has the lower ITAE."""
    def itae(c, r):
        return _select(rows, controller=c, group=r["group"], step=r["step"], plant=r["plant"], disturbance="none")[0]["itae"]

    runs = [r for r in rows if r["controller"] == a and r["disturbance"] == "none" and r["plant"] in plants_
            and r["group"] in ("paper", "held-out")]
    worse = [f"{r['step']}/{r['plant']} ({fmt(itae(a, r) / itae(b, r))})" for r in runs if itae(a, r) > itae(b, r)]
    return ", ".join(worse) + f" ({len(worse)} of {len(runs)})" if worse else f"none of {len(runs)}"


def claims_markdown(items: Sequence[dict], headline: Sequence[str]) -> str:
    lines = ["<!-- generated by `fuzzyarm reproduce`; the README quotes it and a test checks the quote -->",
             "", "### Verdicts on the paper's claims", "",
             "Every controller tuned alike (same tuner, cost, cases, budget); ratios are geometric means of "
             "proposed / other over paired runs (same case, same noise draw) with 95 % intervals; a claim "
             "holds only where its whole interval does.", ""]
    for it in items:
        lines.append(f"- **{it['claim']}** Verdict: **{it['verdict']}**. {it['evidence']}")
    lines += ["", f"### Small step, certain plant (20 noise draws per disturbed cell, mean [95 % interval])", ""]
    lines += list(headline)
    lines.append(LEGEND)
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- files

RUN_COLUMNS = _CONDITION_KEYS[:-2] + ("seed",) + _CONDITION_KEYS[-2:] + (
    "rise_time", "overshoot_pct", "settling_time", "steady_state_error", "itae", "itae_per_unit", "fluctuation",
    "peak_torque", "rms_torque", "torque_total_variation", "effort", "saturated_pct", "diverged")
SUMMARY_COLUMNS = _CONDITION_KEYS + ("runs",) + SUMMARY_METRICS + ("itae_low", "itae_high", "diverged_runs")


def _csv(rows: Sequence[dict], columns: Sequence[str]) -> str:
    import io

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{r[k]:.10g}" if isinstance(r[k], float) else r[k]) for k in columns})
    return buf.getvalue()


def _write(path: Path, text: str) -> Path:
    """Write to a temporary name in the same folder, then rename: a reader never sees half a file."""
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)
    return path


def results_markdown(summary, rows, diags, table, header: str) -> str:
    lines = [header, "", LEGEND, "",
             "\"ITAE\": sum over both joints; \"fluctuation\": standard deviation of the error over the last second "
             "under the torque disturbance; \"effort\": sum over joints of RMS torque / torque limit; \"sat. ref.\": share of samples "
             "with a joint at its torque limit under the reference disturbance.", ""]
    for step in STEPS:
        for plant in PAPER_PLANTS:
            lines += [f"## Paper's cases: step {step} {fmt_q(_q_target(step))}, {plant} plant (in-sample)", ""]
            lines += condition_table(summary, step, plant, CONTROLLERS)
    lines += ["## Held-out cases (steps " + ", ".join(fmt_q(v) for v in HELD_OUT_STEPS.values()) +
              "; certain plant, 1 kg and 3 kg at the tip)", "",
              f"Geometric-mean ITAE ratio to {BASELINE} over paired runs, 95 % interval.", ""]
    lines += held_out_table(rows, CONTROLLERS)
    lines += ["## Readings of \"40 %\" (small step, certain plant, mean over seeds)", "",
              "amplitude: sigma = 0.4 U; power: Simulink noise power 0.4 U^2, sigma = U sqrt(0.4 / Tn). "
              "Torque injection: U = |G(q_d)|; reference injection: U = the step.", ""]
    lines += readings_table(summary)
    lines += ["## Effort against accuracy (each controller tuned under each effort weight w)", "",
              "Held-out cases; ITAE per unit step and effort, means over runs. Figure: pareto.png.", ""]
    lines += pareto_table(pareto_points(rows))
    lines += ["## What the fuzzy term does (eq. 29), undisturbed paper cases", ""]
    lines += diagnostics_table(diags)
    lines += ["## Tuning (fuzzyarm.gains; the command of each is in its file)", ""]
    lines += tuning_table(table)
    return "\n".join(lines) + "\n"


def fmt_q(q: Sequence[float]) -> str:
    return "(" + ", ".join(f"{v:.4f}" for v in q) + ") rad"


def run(out_dir: str | os.PathLike = "fuzzyarm-results", gains_sources: Sequence = (), plant: str = "ours",
        plots: bool = True, seeds: int = SEEDS, defaults: bool = False,
        progress: Optional[Callable[[str], None]] = None) -> dict:
    """Runs the whole experiment; returns {"rows", "summary", "diagnostics", "claims", "files"}."""
    progress = progress or (lambda msg: None)
    if plant not in ("ours", "mujoco"):
        raise ValueError(f"unknown plant {plant!r}; choose ours or mujoco")
    if int(seeds) != seeds or seeds < 2:
        raise ValueError(f"seeds must be an integer >= 2 (intervals need two draws), got {seeds}")
    t0 = time.perf_counter()
    table = load_gains(gains_sources)
    groups = ("paper", "held-out", "readings", "pareto") if plant == "ours" else ("paper", "held-out")
    cases = build_cases(int(seeds), groups)
    progress(f"simulating {len(cases)} closed-loop runs ({DURATION:g} s each), {seeds} noise draws per disturbed case")
    rows, diags, kept = simulate_cases(cases, table, defaults, plant, progress=progress)
    summary = summarize(rows)
    items = claims(rows, diags, table)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    header = ("# fuzzyarm reproduce: results\n\n"
              f"Pelican arm, steps from home, {DURATION:g} s at 1 kHz (RK4, 10 substeps), plant: {plant}; "
              f"{seeds} noise draws (seeds {SEED_BASE}-{SEED_BASE + seeds - 1}) per disturbed case, the same for every "
              f"controller. Gains: {'documented defaults (untuned)' if defaults else 'tuned alike (fuzzyarm.gains)'}"
              + (f", replaced from {', '.join(map(str, gains_sources))}" if gains_sources else "") + ".")
    files = [_write(out / "runs.csv", _csv(rows, RUN_COLUMNS)),
             _write(out / "results.csv", _csv(summary, SUMMARY_COLUMNS)),
             _write(out / "results.md", results_markdown(summary, rows, diags, table, header))]
    if items:
        headline = condition_table(summary, "small", "certain", CONTROLLERS)
        files.append(_write(out / "claims.md", claims_markdown(items, headline)))
    if plots:
        from . import plotting

        progress("plotting")
        files += plotting.reproduce_figures(out, kept, STEPS, PROPOSED, pareto_points(rows) if plant == "ours" else {})
    elapsed = time.perf_counter() - t0
    progress(f"done in {elapsed:.1f} s")
    return {"rows": rows, "summary": summary, "diagnostics": diags, "claims": items, "files": files,
            "seconds": elapsed, "cases": cases}


def _handler(args: argparse.Namespace) -> int:
    def progress(msg: str) -> None:
        print(f"[reproduce] {msg}", file=sys.stderr, flush=True)

    try:
        result = run(args.out, gains_sources=args.gains or (), plant=args.plant, plots=not args.no_plots,
                     seeds=args.seeds, defaults=args.default_gains, progress=progress)
    except (ValueError, FileNotFoundError) as exc:
        print(f"fuzzyarm reproduce: {exc}", file=sys.stderr)
        return 2
    for it in result["claims"]:
        print(f"- {it['claim']} Verdict: {it['verdict']}.")
    print(f"wrote {', '.join(str(f) for f in result['files'])}")
    print(f"{len(result['rows'])} runs in {result['seconds']:.1f} s")
    return 0


def register(commands) -> None:
    p = commands.add_parser("reproduce", help="the paper's experiment as a fair test of its claims",
                            description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="fuzzyarm-results", help="output folder (default ./fuzzyarm-results/)")
    p.add_argument("--gains", action="append", default=None, metavar="PATH",
                   help="gains replacing the shipped ones: a `fuzzyarm tune` file (any controller), a "
                        "`fuzzyarm tune-all` folder, or a JSON {\"controllers\": {label: spec}}; repeatable")
    p.add_argument("--default-gains", action="store_true",
                   help="run every controller on its documented untuned defaults")
    p.add_argument("--plant", choices=("ours", "mujoco"), default="ours",
                   help="plant integrator: ours (C++ RK4) or MuJoCo (stepped from Python: use --seeds 2, minutes)")
    p.add_argument("--seeds", type=int, default=SEEDS, help=f"noise draws per disturbed case (default {SEEDS})")
    p.add_argument("--no-plots", action="store_true", help="tables only")
    p.set_defaults(handler=_handler)
