"""The numbered examples (examples/NN_name.py, NN_name.cpp): a series a user runs in order, each
linked from the README and run here as written. The C++ ones are built and run by test_cpp.py."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest
from conftest import ROOT

EXAMPLES = ROOT / "examples"
SERIES = sorted(p for p in EXAMPLES.glob("[0-9][0-9]_*.*") if p.suffix in (".py", ".cpp"))
PYTHON = [p for p in SERIES if p.suffix == ".py"]


def test_the_series_is_numbered_in_order_and_linked_from_the_readme():
    numbers = sorted({int(p.name[:2]) for p in SERIES})
    assert numbers == list(range(1, len(numbers) + 1)), numbers
    for n in numbers:  # one task a number: a .py and a .cpp of one number share the name
        assert len({p.stem for p in SERIES if int(p.name[:2]) == n}) == 1, n
    readme = (ROOT / "README.md").read_text()
    linked = set(re.findall(r"\]\(examples/([0-9][0-9]_\w+\.(?:py|cpp))\)", readme))
    assert linked == {p.name for p in SERIES}
    for p in SERIES:  # each names the next, so the series reads in order
        following = [q for q in SERIES if int(q.name[:2]) == int(p.name[:2]) + 1]
        if following and p.suffix == ".py":
            assert any(q.name in p.read_text() for q in following), p.name


@pytest.mark.parametrize("example", PYTHON, ids=[p.name for p in PYTHON])
def test_the_python_example_runs_as_written(example, tmp_path):
    takes_folder = "[output folder]" in example.read_text()  # the others write nothing
    proc = subprocess.run(
        [sys.executable, str(example), *([str(tmp_path)] if takes_folder else [])],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.strip(), "an example says what it did"
    print(proc.stdout)
    if example.name.startswith("03_"):
        assert {"pd_rules.fis", "pd_rules_mf.png", "pd_rules_surface.png"} <= {
            p.name for p in tmp_path.iterdir()
        }
    if example.name.startswith("04_"):
        assert "largest relative difference" in proc.stdout  # Pinocchio is in the test extra: compared
    if example.name.startswith("05_"):
        shipped = ROOT / "examples" / "firmware" / "generated"
        for name in ("ur5_model.hpp", "pd7_float.hpp", "pd7_fixed.hpp"):  # what 05's C++ includes
            assert (tmp_path / name).read_text() == (shipped / name).read_text(), name
