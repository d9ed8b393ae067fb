"""Claims and their verdicts, in one form for every experiment (the steps, fast tracking, the
industrial arms): ``claims.md`` and the README's table of verdicts.

A :class:`Claim` is a statement, its verdict, and its evidence as rows of a small table
(:class:`Evidence`: what is compared, in which condition, the ratio, its 95 % interval, the
number of paired runs) with short notes. The verdict comes from the rows, by one rule
(:func:`judge`, :func:`verdict_of`):

* a row judged "better" holds where its whole interval is below 1 and fails where it is wholly
  above 1 (:func:`fuzzyarm.stats.verdict`); a row judged "as well" holds where its whole
  interval is at or below 1.1, within 10 % or better (:func:`fuzzyarm.stats.verdict_within`);
  else the row is "inconclusive";
* the claim takes the verdict of its deciding rows where they agree, else it is "mixed"
  (:func:`fuzzyarm.stats.combined_verdict`), and the verdict line names the conditions of each;
* a claim with no deciding row is not judged: "-".

Rows that give context (another baseline, what a part earns) may carry their own verdict
without deciding the claim's; the table prints those in parentheses.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Sequence

from .. import stats
from .report import fmt

__all__ = [
    "Evidence",
    "Claim",
    "judge",
    "verdict_of",
    "make_claim",
    "anchor",
    "verdict_line",
    "claim_markdown",
    "markdown",
    "readme_table",
    "headline_text",
]

BETTER = "better"  # the whole interval below 1
AS_WELL = "as well"  # the whole interval at or below 1.1: within 10 %, or better
AS_WELL_LIMIT = 1.1
VERDICTS = ("holds", "fails", "mixed", "inconclusive", "-")


@dataclasses.dataclass(frozen=True)
class Evidence:
    """One row of a claim's evidence: a ratio in one condition, with its interval.

    Parameters
    ----------
    measure : str
        What is compared, e.g. ``"ITAE, proposed / PD + gravity"``.
    condition : str
        Where, e.g. ``"small step, certain plant, torque noise"``.
    ratio : fuzzyarm.stats.Interval
        The ratio with its 95 % interval and ``n`` (paired runs, or motions).
    rule : str or None, optional
        How the row is judged: :data:`BETTER`, :data:`AS_WELL`, or ``None`` for a row of
        context that is not judged. Default: ``None``.
    decides : bool, optional
        Whether the row's verdict counts towards the claim's. Default: ``True``.
    """

    measure: str
    condition: str
    ratio: stats.Interval
    rule: str | None = None
    decides: bool = True

    @property
    def verdict(self) -> str:
        """The row's verdict by its rule (:func:`judge`); ``""`` for a row that is not judged."""
        return judge(self.ratio, self.rule) if self.rule else ""


@dataclasses.dataclass(frozen=True)
class Claim:
    """A claim, its verdict and its evidence (build one with :func:`make_claim`).

    Parameters
    ----------
    claim : str
        The statement, as a sentence.
    verdict : str
        One of :data:`VERDICTS`.
    evidence : tuple of Evidence
        The rows of its table.
    notes : tuple of str
        Short sentences for what is not a ratio (a share, a saturation, a measured error).
    headline : Evidence or str or None
        What the README's table shows: a row, or a short sentence where the evidence is not a
        ratio (eq. 29's relative error); ``None``: nothing.
    """

    claim: str
    verdict: str
    evidence: tuple[Evidence, ...] = ()
    notes: tuple[str, ...] = ()
    headline: Evidence | str | None = None

    @property
    def title(self) -> str:
        """The statement without its final full stop: the heading of its section."""
        return self.claim.rstrip().removesuffix(".")

    @property
    def anchor(self) -> str:
        """The id of its section in ``claims.md`` (:func:`anchor` of :attr:`title`)."""
        return anchor(self.title)


def judge(ratio: stats.Interval, rule: str = BETTER) -> str:
    """The verdict of one ratio under a rule.

    Parameters
    ----------
    ratio : fuzzyarm.stats.Interval
        The ratio proposed / other (lower is better) with its interval.
    rule : str, optional
        :data:`BETTER` (the whole interval below 1) or :data:`AS_WELL` (the whole interval at or
        below 1.1). Default: :data:`BETTER`.

    Returns
    -------
    str
        ``"holds"``, ``"fails"`` or ``"inconclusive"``.

    Raises
    ------
    ValueError
        An unknown rule.
    """
    if rule == BETTER:
        return stats.verdict(ratio)
    if rule == AS_WELL:
        return stats.verdict_within(ratio, AS_WELL_LIMIT)
    raise ValueError(f"unknown verdict rule {rule!r}; use {BETTER!r} or {AS_WELL!r}")


def verdict_of(evidence: Sequence[Evidence]) -> str:
    """The verdict of a claim from its rows: the deciding rows' common verdict, ``"mixed"`` where
    they differ, ``"-"`` where no row decides.

    Parameters
    ----------
    evidence : collections.abc.Sequence of Evidence
        The claim's rows.

    Returns
    -------
    str
        One of :data:`VERDICTS`.
    """
    deciding = [e.verdict for e in evidence if e.rule and e.decides]
    return stats.combined_verdict(deciding) if deciding else "-"


def make_claim(
    claim: str,
    evidence: Sequence[Evidence] = (),
    notes: Sequence[str] = (),
    *,
    verdict: str | None = None,
    headline: Evidence | str | None = None,
) -> Claim:
    """A claim with its verdict computed from its rows (:func:`verdict_of`).

    Parameters
    ----------
    claim : str
        The statement.
    evidence : collections.abc.Sequence of Evidence, optional
        The rows.
    notes : collections.abc.Sequence of str, optional
        Short sentences after the table.
    verdict : str, optional
        The verdict where the rule is not on a ratio's interval (eq. 29's relative error on
        every joint); by default :func:`verdict_of` the rows.
    headline : Evidence or str, optional
        What the README shows; by default the first deciding row, else the first row.

    Returns
    -------
    Claim

    Raises
    ------
    ValueError
        A verdict that is not one of :data:`VERDICTS`.
    """
    rows = tuple(evidence)
    decided = verdict_of(rows) if verdict is None else verdict
    if decided not in VERDICTS:
        raise ValueError(f"unknown verdict {decided!r}; one of {', '.join(VERDICTS)}")
    if headline is None:
        deciding = [e for e in rows if e.rule and e.decides]
        headline = deciding[0] if deciding else (rows[0] if rows else None)
    return Claim(claim, decided, rows, tuple(notes), headline)


def anchor(title: str) -> str:
    """The id GitHub and MyST (``myst_heading_anchors``) give a Markdown heading.

    Lower case; every character but letters, digits, ``_``, ``-`` and spaces dropped; each
    space a ``-`` (so ``"PD + gravity"`` is ``"pd--gravity"``).

    Parameters
    ----------
    title : str
        The heading's text.

    Returns
    -------
    str
        The id, without ``#``.
    """
    return re.sub(r"[^\w\- ]", "", title.strip().lower()).replace(" ", "-")


def _interval(ci: stats.Interval) -> str:
    return "-" if ci.n == 1 else f"[{fmt(ci.low)}, {fmt(ci.high)}]"


def verdict_line(item: Claim) -> str:
    """The first line of a claim's section: its verdict, and for "mixed" which condition gave what.

    Parameters
    ----------
    item : Claim
        The claim.

    Returns
    -------
    str
        E.g. ``"**Verdict: mixed** (fails in small step, certain; holds in large step, certain /
        large step, uncertain)."``
    """
    line = f"**Verdict: {item.verdict}**"
    if item.verdict == "mixed":
        by: dict[str, list[str]] = {}
        for e in item.evidence:
            if e.rule and e.decides:
                by.setdefault(e.verdict, []).append(e.condition)
        line += " (" + "; ".join(f"{v} in {' / '.join(conds)}" for v, conds in by.items()) + ")"
    elif item.verdict == "-":
        line += " (not judged)"
    return line + "."


def claim_markdown(item: Claim, level: int = 3) -> list[str]:
    """One claim's section: a heading, the verdict line, the table of its evidence, its notes.

    Parameters
    ----------
    item : Claim
        The claim.
    level : int, optional
        The heading level. Default: ``3``.

    Returns
    -------
    list of str
        Markdown lines, ending with an empty line.
    """
    lines = ["#" * level + " " + item.title, "", verdict_line(item), ""]
    if item.evidence:
        lines += [
            "| measure | condition | ratio | 95 % interval | n | verdict |",
            "|---|---|---|---|---|---|",
        ]
        for e in item.evidence:
            verdict = e.verdict if e.decides or not e.verdict else f"({e.verdict})"
            lines.append(
                f"| {e.measure} | {e.condition} | {fmt(e.ratio.value)} | {_interval(e.ratio)} | "
                f"{e.ratio.n} | {verdict or '-'} |"
            )
        lines.append("")
    lines += [f"- {note}" for note in item.notes]
    return lines + ([""] if item.notes else [])


LEGEND = (
    "A ratio is the geometric mean of proposed / other over paired runs (the same case and noise draw "
    "for both) with its 95 % Student-t interval; below 1 favours the proposed controller. n: paired runs "
    "(motions, in fast tracking). A row's verdict: holds where the whole interval is on the claimed side "
    '(below 1; below 1.1 for "as well"), fails where it is wholly on the other side, else inconclusive. '
    "The claim's verdict is its rows' where they agree, else mixed; a verdict in parentheses is context "
    'and does not decide the claim; "-": not judged; an interval "-": one run.'
)


def markdown(items: Sequence[Claim], level: int = 3) -> list[str]:
    """The sections of several claims, one after the other (:func:`claim_markdown`).

    Parameters
    ----------
    items : collections.abc.Sequence of Claim
        The claims.
    level : int, optional
        Their heading level. Default: ``3``.

    Returns
    -------
    list of str
        Markdown lines.
    """
    return [line for item in items for line in claim_markdown(item, level)]


def readme_table(items: Sequence[Claim], link: str) -> str:
    """The README's table of verdicts: claim, verdict, its headline ratio with its 95 % interval,
    and a link to its section of ``claims.md``.

    Parameters
    ----------
    items : collections.abc.Sequence of Claim
        The claims.
    link : str
        The path of ``claims.md`` from where the table is shown (``"docs/results/claims.md"``).

    Returns
    -------
    str
        A Markdown table, ending with a newline.
    """
    lines = ["| claim | verdict | headline ratio [95 % interval] | evidence |", "|---|---|---|---|"]
    for item in items:
        lines.append(
            f"| {item.title} | **{item.verdict}** | {headline_text(item)} | [section]({link}#{item.anchor}) |"
        )
    return "\n".join(lines) + "\n"


def headline_text(item: Claim) -> str:
    """A claim's headline in words: its headline row's measure, condition, ratio and interval, or
    its headline note.

    Parameters
    ----------
    item : Claim
        The claim.

    Returns
    -------
    str
        E.g. ``"ITAE, proposed / PD + gravity, held-out steps: 0.2 [0.115, 0.347]"``; ``"-"`` when
        the claim has no headline.
    """
    h = item.headline
    if h is None:
        return "-"
    if isinstance(h, str):
        return h
    spread = " (one run)" if h.ratio.n == 1 else f" {_interval(h.ratio)}"
    return f"{h.measure}, {h.condition}: {fmt(h.ratio.value)}{spread}"
