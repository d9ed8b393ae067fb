"""The paper map: every equation 1-30 of the paper has a `eq. N` (one number) where it is
implemented, or a line in docs/DESIGN.md saying why it has none (`grep "eq. N"` finds it)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = [
    p
    for d in ("cpp/include", "python/fuzzyarm")
    for p in (ROOT / d).rglob("*")
    if p.suffix in (".hpp", ".py")
]


@pytest.mark.parametrize("n", range(1, 31))
def test_every_equation_has_a_place(n):
    pattern = re.compile(rf"\beq\. {n}\b")
    places = [p for p in SOURCES if pattern.search(p.read_text(encoding="utf-8"))]
    design = [
        line
        for line in (ROOT / "docs" / "DESIGN.md").read_text().splitlines()
        if pattern.search(line) and "no place" in line
    ]
    assert places or design, f"eq. {n} is cited nowhere in the code and DESIGN.md gives no reason"
