"""The paper's claims, each with a verdict computed from the run (``claims.md``).

A ratio is the geometric mean of proposed / other over paired runs (same case, same noise
draw) with its 95 % Student-t interval (:mod:`fuzzyarm.stats`). A claim that the proposed
controller is better holds only where the whole interval is below 1, in every condition it is
tested in ("mixed" otherwise, naming the conditions)."""

from __future__ import annotations

from collections.abc import Sequence

from .. import stats
from . import gains
from .report import fmt, fmt_interval
from .steps import (
    ABLATIONS,
    BASELINE,
    PAPER_PLANTS,
    PARETO_SEEDS,
    PROPOSED,
    RETUNED,
    SEEDS,
    STEPS,
    TAIL_WINDOW,
    UNTUNED,
    mean_of_runs,
    paired_ratio,
    select_rows,
)


def _ratio_text(ci: stats.Interval) -> str:
    return f"{fmt_interval(ci)}" + (f" over {ci.n} paired runs" if ci.n > 1 else "")


TUNED_BASELINES = ("PID", "PD+G", "CTC", "MPD+G")
PAPER_CONDITIONS = tuple((step, plant) for step in STEPS for plant in PAPER_PLANTS)
CERTAIN, UNCERTAIN = ("certain",), ("uncertain", "payload 1 kg", "payload 3 kg")


def _best_baseline(rows: Sequence[dict], **match) -> str:
    """The tuned baseline (not the proposed family) with the lowest mean ITAE on ``match``."""
    return min(
        TUNED_BASELINES,
        key=lambda c: mean_of_runs([r["itae"] for r in select_rows(rows, controller=c, **match)]),
    )


def _per_condition(rows: Sequence[dict], a: str, b: str, metric: str, disturbance: str) -> tuple:
    """The ratio a/b over the seeds of each paper condition (step, plant): (overall verdict, text).
    The claim holds only where it holds in every condition; "mixed" names where it does not."""
    parts, verdicts = [], []
    for step, plant in PAPER_CONDITIONS:
        ci = paired_ratio(rows, a, b, metric, group="paper", disturbance=disturbance, step=step, plant=plant)
        v = stats.verdict(ci)
        verdicts.append(v)
        parts.append(f"{step} step, {plant}: {fmt_interval(ci)} ({v})")
    return stats.combined_verdict(verdicts), "; ".join(parts)


def _pooled(
    rows: Sequence[dict], a: str, b: str, metric: str, plants_: Sequence[str], disturbances=("none", "torque")
) -> stats.Interval:
    """a/b pooled over the paper's and the held-out runs on ``plants_``."""
    key = lambda r: (r["group"], r["step"], r["plant"], r["disturbance"], r["seed"])  # noqa: E731
    pick = lambda c: {
        key(r): r[metric]
        for r in rows
        if r["controller"] == c
        and r["group"] in ("paper", "held-out")  # noqa: E731
        and r["plant"] in plants_
        and r["disturbance"] in disturbances
    }
    ra, rb = pick(a), pick(b)
    common = sorted(set(ra) & set(rb), key=str)
    return stats.ratio_interval([ra[k] for k in common], [rb[k] for k in common])


def claims(rows: Sequence[dict], diags: Sequence[dict], table: dict) -> list:
    """Each claim of the paper, its verdict and the numbers behind it, from this run.

    A ratio is the geometric mean of proposed / other over paired runs (same case, same noise
    draw), with its 95 % interval. A claim that the proposed controller is better holds only
    where the whole interval is below 1, in every condition it is tested in ("mixed" otherwise,
    naming the conditions).

    Parameters
    ----------
    rows : list of dict
        The run rows of the experiment (:func:`fuzzyarm.experiments.steps.simulate_cases`), one per run.
    diags : list of dict
        The fuzzy-term diagnostics of the same runs (:func:`fuzzyarm.experiments.steps.simulate_cases`);
        empty on a plant that does not record them.
    table : dict
        The gains table ``{(label, effort weight): spec}`` of
        :func:`fuzzyarm.experiments.steps.load_gains` (not used by the verdicts).

    Returns
    -------
    list of dict
        One dict per claim with the keys ``"claim"`` (the statement), ``"verdict"`` (``"holds"``,
        ``"fails"``, ``"inconclusive"``, ``"mixed"`` or ``"-"``: not judged) and ``"evidence"``
        (the numbers behind it, in words).
    """
    out = []

    def add(claim: str, verdict: str, evidence: str) -> None:
        out.append({"claim": claim, "verdict": verdict, "evidence": evidence})

    # tracking, no disturbance: deterministic per case, so the interval is over held-out cases
    held = paired_ratio(rows, PROPOSED, BASELINE, "itae", group="held-out", disturbance="none")
    best = _best_baseline(rows, group="held-out", disturbance="none")
    held_best = paired_ratio(rows, PROPOSED, best, "itae", group="held-out", disturbance="none")
    in_sample = ", ".join(
        f"{step}/{plant} {fmt(paired_ratio(rows, PROPOSED, BASELINE, 'itae', group='paper', disturbance='none', step=step, plant=plant).value)}"
        for step, plant in PAPER_CONDITIONS
    )
    add(
        "Tracks the step better than PD + gravity (Figure 2).",
        stats.verdict(held),
        f"ITAE ratio proposed / PD + gravity, both tuned alike, on the 9 held-out steps and payloads: "
        f"{_ratio_text(held)}; on the tuner's own steps (step/plant, one run each): {in_sample}. Against the best "
        f"tuned baseline on the held-out cases ({best}): {_ratio_text(held_best)} ({stats.verdict(held_best)}).",
    )
    # disturbance rejection, both injection points
    for inj, words in (
        ("torque", "at the torque (our construction, the default)"),
        ("reference", "at the step reference (the paper's words)"),
    ):
        verdict, text = _per_condition(rows, PROPOSED, BASELINE, "itae", inj)
        best = _best_baseline(rows, group="paper", disturbance=inj)
        ci_best = paired_ratio(rows, PROPOSED, best, "itae", group="paper", disturbance=inj)
        sat = mean_of_runs(
            [
                r["saturated_pct"]
                for r in select_rows(rows, group="paper", disturbance=inj, controller=PROPOSED)
            ]
        )
        evidence = (
            f"ITAE ratio proposed / PD + gravity over {SEEDS} paired draws per condition: {text}. Against "
            f"the best tuned baseline ({best}), pooled: {_ratio_text(ci_best)} ({stats.verdict(ci_best)}). "
            f"The proposed controller saturates {fmt(sat)} % of the samples."
        )
        if inj == "torque":
            ho = paired_ratio(rows, PROPOSED, BASELINE, "itae", group="held-out", disturbance="torque")
            evidence += f" Held-out steps and payloads: {_ratio_text(ho)} ({stats.verdict(ho)})."
        add(f"Highly rejects the 40 % band-limited white noise {words}.", verdict, evidence)
    # fluctuation
    verdict, text = _per_condition(rows, PROPOSED, BASELINE, "fluctuation", "torque")
    add(
        "PD + gravity fluctuates under the disturbance; the proposed controller fluctuates less.",
        verdict,
        f"Standard deviation of the error over the last {TAIL_WINDOW:g} s under the torque disturbance, ratio "
        f"proposed / PD + gravity: {text}.",
    )
    # certain and uncertain systems
    for plants_, words in ((CERTAIN, "certain"), (UNCERTAIN, "partly uncertain")):
        ci = _pooled(rows, PROPOSED, BASELINE, "itae", plants_)
        ci_ctc = _pooled(rows, PROPOSED, "CTC", "itae", plants_)
        worse = _worse_undisturbed(rows, PROPOSED, BASELINE, plants_)
        add(
            f"Works well in the {words} system.",
            stats.verdict(ci),
            f"ITAE ratio proposed / PD + gravity pooled over the paper's and the held-out runs on the "
            f"{' and '.join(plants_)} plant{'s' if len(plants_) > 1 else ''} (no disturbance and torque "
            f"disturbance): {_ratio_text(ci)}; proposed / computed torque: {_ratio_text(ci_ctc)} "
            f"({stats.verdict(ci_ctc)}). Undisturbed runs where PD + gravity has the lower ITAE: {worse}.",
        )
    # model-free
    ci_ctc = _pooled(rows, PROPOSED, "CTC", "itae", CERTAIN + UNCERTAIN)
    mf = _pooled(rows, "Fuzzy MPD+G (7), M^ = I", PROPOSED, "itae", CERTAIN + UNCERTAIN, ("none",))
    verdict = stats.verdict_within(ci_ctc, 1.1)
    add(
        "Partly model-free: without a Coriolis model it does as well as computed torque, which has the whole model.",
        verdict,
        "The law (eq. 26) uses M^(q) and G^(q) but no Coriolis model; computed torque uses all three. ITAE ratio "
        f"proposed / computed torque pooled over every plant: {_ratio_text(ci_ctc)} (holds if the interval stays "
        "below 1.1, within 10 % or better). Going further and replacing M^ by the identity multiplies the "
        f"undisturbed ITAE by {_ratio_text(mf)}.",
    )
    # eq. 29
    mine = [d for d in diags if d["controller"] == PROPOSED]
    claim = "The fuzzy term estimates the Coriolis/centrifugal torques B + C (eq. 29)."
    if not mine:
        add(claim, "-", "Not measured: this plant does not record tau_fuzzy and B + C.")
    else:
        rel, corr, share = (
            [d[f"{k}_{j}"] for d in mine for j in (1, 2)]
            for k in ("relative_error", "correlation", "bc_share")
        )
        good = max(rel) < 0.5
        add(
            claim,
            "holds" if good else "fails",
            f"Along the paper's undisturbed steps, RMS(tau_fuzzy - (B + C)) / RMS(B + C) is {fmt(min(rel))} to "
            f"{fmt(max(rel))} per joint (the claim needs below 0.5 on every joint), correlation {fmt(min(corr))} to "
            f"{fmt(max(corr))}; B + C is {fmt(min(share))} to {fmt(max(share))} of the RMS torque."
            + ("" if good else " The term acts as extra error feedback, not as an estimate of B + C."),
        )
    # effort: the price at w = 0, and accuracy at equal effort weights
    effort = paired_ratio(rows, PROPOSED, BASELINE, "effort", group="held-out", disturbance="none")
    add(
        "(Not claimed by the paper: the price.) Tuned for accuracy alone, as in the paper, the proposed controller "
        "uses no more torque than PD + gravity.",
        stats.verdict(effort),
        f"Effort (sum over joints of RMS torque / torque limit) ratio proposed / PD + gravity, both tuned with "
        f"w = 0, on the undisturbed held-out cases: {_ratio_text(effort)}.",
    )
    parts, verdicts = [], []
    for w in gains.EFFORT_WEIGHTS[1:] if select_rows(rows, group="pareto") else ():
        ci = paired_ratio(rows, PROPOSED, BASELINE, "itae", group="pareto", effort_weight=w)
        ce = paired_ratio(rows, PROPOSED, BASELINE, "effort", group="pareto", effort_weight=w)
        verdicts.append(stats.verdict(ci))
        parts.append(f"w = {w:g}: ITAE {fmt_interval(ci)} ({verdicts[-1]}), effort {fmt_interval(ce)}")
    add(
        "(Not claimed by the paper.) Tuned under the same effort weight, the proposed controller is still more "
        "accurate than PD + gravity.",
        "-" if not verdicts else stats.combined_verdict(verdicts),
        "Ratios proposed / PD + gravity over the paired held-out runs of the Pareto sweep (no disturbance and "
        f"{min(SEEDS, PARETO_SEEDS)} torque-disturbance draws per step): "
        + ("; ".join(parts) or "not run on this plant")
        + ".",
    )
    # which part earns what
    parts = []
    for label in (*ABLATIONS, RETUNED, UNTUNED, "Fuzzy MPD+G (49)"):
        ci = paired_ratio(rows, label, PROPOSED, "itae", group="held-out", disturbance="none")
        parts.append(f"{label}: {fmt_interval(ci)}")
    add(
        "(Ablations) What each part of the proposed controller earns.",
        "-",
        "ITAE ratio to the tuned proposed controller on the undisturbed held-out cases (above 1: removing or "
        "changing the part hurts): " + "; ".join(parts) + ".",
    )
    return out


def _worse_undisturbed(rows: Sequence[dict], a: str, b: str, plants_: Sequence[str]) -> str:
    """The undisturbed paper and held-out runs on ``plants_`` where ``b`` has the lower ITAE."""

    def itae(c, r):
        return select_rows(
            rows, controller=c, group=r["group"], step=r["step"], plant=r["plant"], disturbance="none"
        )[0]["itae"]

    runs = [
        r
        for r in rows
        if r["controller"] == a
        and r["disturbance"] == "none"
        and r["plant"] in plants_
        and r["group"] in ("paper", "held-out")
    ]
    worse = [
        f"{r['step']}/{r['plant']} ({fmt(itae(a, r) / itae(b, r))})" for r in runs if itae(a, r) > itae(b, r)
    ]
    return ", ".join(worse) + f" ({len(worse)} of {len(runs)})" if worse else f"none of {len(runs)}"
