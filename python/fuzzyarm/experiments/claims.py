"""The paper's claims, each with a verdict computed from the run (``claims.md``).

A ratio is the geometric mean of proposed / other over paired runs (same case, same noise
draw) with its 95 % Student-t interval (:mod:`fuzzyarm.stats`). A claim that the proposed
controller is better holds only where the whole interval is below 1, in every condition it is
tested in ("mixed" otherwise, naming the conditions)."""

from __future__ import annotations

from collections.abc import Sequence

from .. import stats
from . import gains
from .report import fmt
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
from .verdicts import AS_WELL, BETTER, Claim, Evidence, make_claim

TUNED_BASELINES = ("PID", "PD+G", "CTC", "MPD+G")
PAPER_CONDITIONS = tuple((step, plant) for step in STEPS for plant in PAPER_PLANTS)
CERTAIN, UNCERTAIN = ("certain",), ("uncertain", "payload 1 kg", "payload 3 kg")


def _best_baseline(rows: Sequence[dict], **match) -> str:
    """The tuned baseline (not the proposed family) with the lowest mean ITAE on ``match``."""
    return min(
        TUNED_BASELINES,
        key=lambda c: mean_of_runs([r["itae"] for r in select_rows(rows, controller=c, **match)]),
    )


def _per_condition(rows: Sequence[dict], a: str, b: str, metric: str, disturbance: str, measure: str) -> list:
    """The ratio a/b over the seeds of each paper condition (step, plant), one deciding row each:
    the claim holds only where it holds in every condition; "mixed" names where it does not."""
    return [
        Evidence(
            measure,
            f"{step} step, {plant}",
            paired_ratio(rows, a, b, metric, group="paper", disturbance=disturbance, step=step, plant=plant),
            BETTER,
        )
        for step, plant in PAPER_CONDITIONS
    ]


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


def claims(rows: Sequence[dict], diags: Sequence[dict], table: dict) -> list[Claim]:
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
    list of fuzzyarm.experiments.verdicts.Claim
        One per claim: the statement, its verdict (``"holds"``, ``"fails"``, ``"inconclusive"``,
        ``"mixed"`` or ``"-"``: not judged), its evidence rows and notes
        (:mod:`fuzzyarm.experiments.verdicts` has the rule).
    """
    out: list[Claim] = []
    itae_pd = "ITAE, proposed / PD + gravity"

    # tracking, no disturbance: deterministic per case, so the interval is over held-out cases
    held = paired_ratio(rows, PROPOSED, BASELINE, "itae", group="held-out", disturbance="none")
    best = _best_baseline(rows, group="held-out", disturbance="none")
    held_best = paired_ratio(rows, PROPOSED, best, "itae", group="held-out", disturbance="none")
    in_sample = [
        Evidence(
            itae_pd,
            f"tuner's own {step} step, {plant} (in-sample)",
            paired_ratio(
                rows, PROPOSED, BASELINE, "itae", group="paper", disturbance="none", step=step, plant=plant
            ),
        )
        for step, plant in PAPER_CONDITIONS
    ]
    out.append(
        make_claim(
            "Tracks the step better than PD + gravity (Figure 2).",
            [
                Evidence(itae_pd, "held-out steps and payloads", held, BETTER),
                *in_sample,
                Evidence(
                    f"ITAE, proposed / {best} (best tuned baseline)",
                    "held-out steps and payloads",
                    held_best,
                    BETTER,
                    decides=False,
                ),
            ],
            ["Undisturbed; both tuned alike. The tuner's own steps are one run each."],
        )
    )
    # disturbance rejection, both injection points
    for inj, words in (
        ("torque", "at the torque (our construction, the default)"),
        ("reference", "at the step reference (the paper's words)"),
    ):
        evidence = _per_condition(rows, PROPOSED, BASELINE, "itae", inj, itae_pd)
        best = _best_baseline(rows, group="paper", disturbance=inj)
        ci_best = paired_ratio(rows, PROPOSED, best, "itae", group="paper", disturbance=inj)
        evidence.append(
            Evidence(
                f"ITAE, proposed / {best} (best tuned baseline)",
                "the four conditions pooled",
                ci_best,
                BETTER,
                decides=False,
            )
        )
        if inj == "torque":
            ho = paired_ratio(rows, PROPOSED, BASELINE, "itae", group="held-out", disturbance="torque")
            evidence.append(Evidence(itae_pd, "held-out steps and payloads", ho, BETTER, decides=False))
        sat = mean_of_runs(
            [
                r["saturated_pct"]
                for r in select_rows(rows, group="paper", disturbance=inj, controller=PROPOSED)
            ]
        )
        out.append(
            make_claim(
                f"Highly rejects the 40 % band-limited white noise {words}.",
                evidence,
                [
                    f"{SEEDS} paired noise draws per condition.",
                    f"The proposed controller saturates {fmt(sat)} % of the samples.",
                ],
            )
        )
    # fluctuation
    out.append(
        make_claim(
            "PD + gravity fluctuates under the disturbance; the proposed controller fluctuates less.",
            _per_condition(
                rows,
                PROPOSED,
                BASELINE,
                "fluctuation",
                "torque",
                f"error std over the last {TAIL_WINDOW:g} s, proposed / PD + gravity",
            ),
            ["Under the torque disturbance; the standard deviation leaves out a steady offset."],
        )
    )
    # certain and uncertain systems
    for plants_, words in ((CERTAIN, "certain"), (UNCERTAIN, "partly uncertain")):
        ci = _pooled(rows, PROPOSED, BASELINE, "itae", plants_)
        ci_ctc = _pooled(rows, PROPOSED, "CTC", "itae", plants_)
        worse = _worse_undisturbed(rows, PROPOSED, BASELINE, plants_)
        where = f"{' and '.join(plants_)} plant{'s' if len(plants_) > 1 else ''}"
        out.append(
            make_claim(
                f"Works well in the {words} system.",
                [
                    Evidence(itae_pd, where, ci, BETTER),
                    Evidence("ITAE, proposed / computed torque", where, ci_ctc, BETTER, decides=False),
                ],
                [
                    "Pooled over the paper's and the held-out runs, undisturbed and under the torque noise.",
                    f"Undisturbed runs where PD + gravity has the lower ITAE: {worse}.",
                ],
            )
        )
    # model-free
    ci_ctc = _pooled(rows, PROPOSED, "CTC", "itae", CERTAIN + UNCERTAIN)
    mf = _pooled(rows, "Fuzzy MPD+G (7), M^ = I", PROPOSED, "itae", CERTAIN + UNCERTAIN, ("none",))
    out.append(
        make_claim(
            "Partly model-free: without a Coriolis model it does as well as computed torque, which has the whole model.",
            [
                Evidence("ITAE, proposed / computed torque", "every plant", ci_ctc, AS_WELL),
                Evidence("undisturbed ITAE, M^ = I / proposed", "every plant", mf),
            ],
            [
                "The law (eq. 26) uses M^(q) and G^(q) but no Coriolis model; computed torque uses all three.",
                "Holds if the interval stays at or below 1.1 (within 10 % or better).",
                "The second row goes further: replacing M^ by the identity multiplies the undisturbed ITAE by its ratio.",
            ],
        )
    )
    # eq. 29
    mine = [d for d in diags if d["controller"] == PROPOSED]
    claim = "The fuzzy term estimates the Coriolis/centrifugal torques B + C (eq. 29)."
    if not mine:
        out.append(make_claim(claim, (), ["Not measured: this plant does not record tau_fuzzy and B + C."]))
    else:
        rel, corr, share = (
            [d[f"{k}_{j}"] for d in mine for j in (1, 2)]
            for k in ("relative_error", "correlation", "bc_share")
        )
        good = max(rel) < 0.5
        error = f"RMS(tau_fuzzy - (B + C)) / RMS(B + C): {fmt(min(rel))} to {fmt(max(rel))} per joint"
        out.append(
            make_claim(
                claim,
                (),
                [
                    f"Along the paper's undisturbed steps, {error} (the claim needs below 0.5 on every joint).",
                    f"Correlation of tau_fuzzy with B + C: {fmt(min(corr))} to {fmt(max(corr))}.",
                    f"B + C is {fmt(min(share))} to {fmt(max(share))} of the RMS torque.",
                ]
                + ([] if good else ["The term acts as extra error feedback, not as an estimate of B + C."]),
                verdict="holds" if good else "fails",
                headline=f"{error} (needs below 0.5)",
            )
        )
    # effort: the price at w = 0, and accuracy at equal effort weights
    effort = paired_ratio(rows, PROPOSED, BASELINE, "effort", group="held-out", disturbance="none")
    out.append(
        make_claim(
            "(Not claimed by the paper: the price.) Tuned for accuracy alone, as in the paper, the proposed controller "
            "uses no more torque than PD + gravity.",
            [
                Evidence(
                    "effort, proposed / PD + gravity",
                    "held-out steps and payloads, undisturbed",
                    effort,
                    BETTER,
                )
            ],
            ["Effort: the sum over joints of RMS torque / torque limit. Both tuned with w = 0."],
        )
    )
    pareto: list[Evidence] = []
    for w in gains.EFFORT_WEIGHTS[1:] if select_rows(rows, group="pareto") else ():
        ci = paired_ratio(rows, PROPOSED, BASELINE, "itae", group="pareto", effort_weight=w)
        ce = paired_ratio(rows, PROPOSED, BASELINE, "effort", group="pareto", effort_weight=w)
        pareto += [
            Evidence(itae_pd, f"w = {w:g}", ci, BETTER),
            Evidence("effort, proposed / PD + gravity", f"w = {w:g}", ce),
        ]
    out.append(
        make_claim(
            "(Not claimed by the paper.) Tuned under the same effort weight, the proposed controller is still more "
            "accurate than PD + gravity.",
            pareto,
            [
                "The paired held-out runs of the Pareto sweep: no disturbance and "
                f"{min(SEEDS, PARETO_SEEDS)} torque-disturbance draws per step."
                if pareto
                else "The Pareto sweep is not run on this plant."
            ],
        )
    )
    # which part earns what
    out.append(
        make_claim(
            "(Ablations) What each part of the proposed controller earns.",
            [
                Evidence(
                    "ITAE, variant / tuned proposed",
                    label,
                    paired_ratio(rows, label, PROPOSED, "itae", group="held-out", disturbance="none"),
                )
                for label in (*ABLATIONS, RETUNED, UNTUNED, "Fuzzy MPD+G (49)")
            ],
            ["Undisturbed held-out cases. Above 1: removing or changing the part hurts."],
        )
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
