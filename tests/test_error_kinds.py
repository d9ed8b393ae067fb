"""Error kinds: every error the C++ core makes names a kind, which Python sees as ``exc.kind``.

docs/DESIGN.md, "Error kinds", tabulates them; these tests hold the table, the C++ sources and
the bindings to one list.
"""

from __future__ import annotations

import re

import fuzzyarm
import numpy as np
import pytest
from conftest import ROOT
from fuzzyarm import ErrorKind, control, fuzzy, models, sim
from fuzzyarm._core import sim as _sim

KINDS = [
    "none",
    "invalid_value",
    "size_mismatch",
    "parse_error",
    "limit_exceeded",
    "unsupported",
    "system_call",
    "deadline_missed",
    "out_of_memory",
]


def test_the_kinds_are_the_documented_ones_in_order():
    assert list(ErrorKind.__members__) == KINDS
    assert [int(ErrorKind.__members__[k]) for k in KINDS] == list(range(len(KINDS)))
    design = (ROOT / "docs" / "DESIGN.md").read_text()
    section = design.split("## Error kinds", 1)[1].split("\n## ", 1)[0]
    assert re.findall(r"^\| `(\w+)` \|", section, re.M) == KINDS
    header = (ROOT / "cpp" / "include" / "fuzzyarm" / "core" / "result.hpp").read_text()
    enum = header.split("enum class ErrorKind", 1)[1].split("};", 1)[0]
    assert re.findall(r"^\s+(\w+)(?: = 0)?,", enum, re.M) == KINDS
    assert f"kErrorKindCount = {len(KINDS)};" in header


# Every Error::make names its kind: ErrorKind::<a kind other than none>, or a kind passed on
# from the error it adds context to. The compiler refuses a call without one; this refuses none.
FORWARDED = {"kind", "s.error().kind()"}  # err_as's parameter; basis_term's pass-on


def _make_calls():
    for folder in ("cpp/include", "cpp/tests", "python/src", "examples", "bench"):
        for path in sorted((ROOT / folder).rglob("*.[ch]pp")):
            text = path.read_text()
            for m in re.finditer(r"Error::make\(\s*([^,()]+(?:\(\))?(?:\.\w+\(\))*)\s*,", text):
                yield path.relative_to(ROOT), text.count("\n", 0, m.start()) + 1, m.group(1).strip()


def test_every_error_the_core_makes_names_a_kind():
    calls = list(_make_calls())
    assert len(calls) > 200  # the scan found the core's errors
    bad = []
    for path, line, first in calls:
        kind = first.removeprefix("fuzzyarm::").removeprefix("ErrorKind::")
        if first in FORWARDED:
            continue
        if not first.removeprefix("fuzzyarm::").startswith("ErrorKind::") or kind not in KINDS[1:]:
            bad.append(f"{path}:{line}: {first}")
    assert not bad, "Error::make without a kind (or with kind none):\n" + "\n".join(bad)
    used = {first.rsplit("::", 1)[-1] for _, _, first in calls if "ErrorKind::" in first}
    assert used == set(KINDS[1:]), set(KINDS[1:]) - used  # every kind is made somewhere


def _chain(n: int):
    link = {"mass": 1.0, "com": [0, 0, 0], "inertia": np.eye(3) * 0.01}
    return models.serial_chain(
        dh_rows=[(0, 0, 0.3, 0)] * n, links=[link] * n, gravity=[0, 0, -9.81], torque_limits=[10] * n
    )


CHAIN3 = _chain(3)
FIS_HEAD = "[System]\nName='t'\nType='mamdani'\nNumInputs={n}\nNumOutputs=1\nNumRules=0\n"


@pytest.mark.parametrize(
    ("make", "kind", "words"),
    [
        (lambda: fuzzy.System.from_fis("[Sytem]\nName='t'\n"), "parse_error", "[Sytem]"),
        (lambda: fuzzy.System.from_fis(FIS_HEAD.format(n=1000)), "limit_exceeded", "1000"),
        (lambda: fuzzy.pd_rule_base().add_rule("e is NB then u is PB"), "parse_error", "'if'"),
        (
            lambda: fuzzy.pd_rule_base(integration="exact").evaluate_batch(np.zeros((1, 2)), scalar="fixed"),
            "unsupported",
            "fixed point",
        ),
        (
            lambda: _sim.step_metrics([0.0, 1.0], [[0.0], [1.0]], [[0.0], [1.0]], settle_band=2.0),
            "invalid_value",
            "settle_band",
        ),
        # raised inside the simulation call, where the GIL is released
        (
            lambda: sim.simulate(CHAIN3, control.PDGravity(_chain(4)), sim.step([0.1] * 3), 0.1),
            "size_mismatch",
            "4 joints",
        ),
        (
            lambda: sim.simulate(CHAIN3, control.PDGravity(CHAIN3, Ts=0.002), sim.step([0.1] * 3), 0.1),
            "invalid_value",
            "Ts = 0.002",
        ),
        (lambda: models.pelican().with_tip_payload(-1.0), "invalid_value", "-1"),
    ],
)
def test_an_error_from_the_core_is_the_same_exception_with_its_kind(make, kind, words):
    with pytest.raises(ValueError) as info:
        make()
    assert words in str(info.value), str(info.value)
    assert info.value.kind == ErrorKind.__members__[kind], (info.value.kind, str(info.value))


def test_context_added_in_python_keeps_the_kind(tmp_path):
    path = tmp_path / "broken.fis"
    path.write_text(FIS_HEAD.format(n=1000))
    with pytest.raises(ValueError, match="broken.fis: line") as info:
        fuzzy.load_fis(path)
    assert info.value.kind == ErrorKind.limit_exceeded
    assert fuzzyarm.ErrorKind is fuzzyarm._core.ErrorKind
