"""fuzzyarm.experiments.report.diagnostics_table on synthetic rows: every joint of a diagnostic, and the
two-joint table of docs/results/results.md unchanged, byte for byte."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from fuzzyarm.experiments import report

ROOT = Path(__file__).resolve().parents[1]
VALUES = ("rms_fuzzy", "rms_bc", "rms_diff", "relative_error", "correlation", "bc_share")
SECTION = "## What the fuzzy term does (eq. 29)"


def _number(cell: str) -> float:
    """The value behind a cell of report.fmt: "-" is NaN, "never" infinity."""
    if cell == "-":
        return math.nan
    return math.inf if cell == "never" else float(cell)


def _quoted_table() -> list[str]:
    """The diagnostics table's lines in docs/results/results.md, the empty line after it too."""
    lines = (ROOT / "docs" / "results" / "results.md").read_text(encoding="utf-8").splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(SECTION)) + 2
    end = next(i for i in range(start, len(lines)) if not lines[i].startswith("|"))
    return lines[start : end + 1]


def _rows_of(table: list[str]) -> list[dict]:
    """The diagnostics behind a two-joint table: one dict per (controller, step, plant)."""
    rows: dict[tuple, dict] = {}
    for line in table[2:-1]:
        controller, step, plant, joint, *cells = (c.strip() for c in line.strip("|").split("|"))
        d = rows.setdefault(
            (controller, step, plant), {"controller": controller, "step": step, "plant": plant}
        )
        d.update({f"{k}_{joint}": _number(c) for k, c in zip(VALUES, cells)})
    return list(rows.values())


def test_two_joint_table_is_the_quoted_one_byte_for_byte():
    table = _quoted_table()
    rows = _rows_of(table)
    assert len(rows) == 8 and all("rms_fuzzy_2" in r and "rms_fuzzy_3" not in r for r in rows)
    other = dict(rows[0], controller="PD+G")  # a label the table leaves out
    assert report.diagnostics_table(rows[:3] + [other] + rows[3:]) == table


def _synthetic(controller: str, joints: int) -> dict:
    d = {"controller": controller, "step": "small", "plant": "certain", "case": "x", "rms_bc_total": 9.0}
    for j in range(joints, 0, -1):  # keys in reverse joint order: the rows are in joint order
        d.update({f"{k}_{j}": 10.0 * j + i for i, k in enumerate(VALUES)})
    return d


def test_every_joint_of_a_diagnostic_has_a_row():
    lines = report.diagnostics_table([_synthetic("Fuzzy MPD+G (7)", 3), _synthetic("Fuzzy MPD+G (49)", 6)])
    body = lines[2:-1]
    assert lines[-1] == "" and len(body) == 3 + 6
    joints = [line.split(" | ")[3] for line in body]
    assert joints == ["1", "2", "3", "1", "2", "3", "4", "5", "6"]
    assert body[2] == "| Fuzzy MPD+G (7) | small | certain | 3 | 30 | 31 | 32 | 33 | 34 | 35 |"
    assert body[8] == "| Fuzzy MPD+G (49) | small | certain | 6 | 60 | 61 | 62 | 63 | 64 | 65 |"


def test_a_diagnostic_without_joint_values_is_refused():
    d = _synthetic("Fuzzy MPD+G (7)", 3)
    del d["correlation_3"]
    with pytest.raises(
        ValueError, match=r"'Fuzzy MPD\+G \(7\)', step 'small', plant 'certain' has no correlation_3"
    ):
        report.diagnostics_table([d])
    with pytest.raises(ValueError, match="has no rms_fuzzy_<joint> key"):
        report.diagnostics_table([{"controller": "Fuzzy MPD+G (7)", "step": "small", "plant": "certain"}])
    assert report.diagnostics_table([{"controller": "PID"}]) == report.diagnostics_table([])  # left out
