"""The package is typed: py.typed, stubs for the compiled module that match it, mypy passing.

The stubs ``python/fuzzyarm/_core/*.pyi`` are pybind11-stubgen's output for the installed
``fuzzyarm._core`` (one member dropped, below); a test regenerates them and compares, so they
cannot go stale. After changing a binding, rebuild and run ``python tests/test_typing.py`` to
write them again.
"""

from __future__ import annotations

import keyword
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from conftest import ROOT

pytestmark = pytest.mark.slow  # docs/DESIGN.md: what the quick loop leaves out

PACKAGE = ROOT / "python" / "fuzzyarm"
STUBS = PACKAGE / "_core"
EXAMPLE = ROOT / "examples" / "python"
# pybind11 prints enum defaults as <JointType.Revolute: 0>; stubgen needs to know where JointType lives.
STUBGEN = ["fuzzyarm._core", "--enum-class-locations", "JointType:fuzzyarm._core"]


def _drop_keyword_members(text: str) -> str:
    """Drops the members named after a Python keyword (FuzzyPDGravity*.Params.lambda): no stub
    can declare them (they are reached with getattr); their decorators and bodies go too."""
    lines = text.splitlines(keepends=True)
    out: list[str] = []
    i = 0
    while i < len(lines):
        m = re.match(r"(\s*)def (\w+)\(", lines[i])
        if m and keyword.iskeyword(m.group(2)):
            while out and out[-1].strip().startswith("@"):
                out.pop()
            indent = len(m.group(1))
            i += 1
            while i < len(lines) and (
                not lines[i].strip() or len(lines[i]) - len(lines[i].lstrip()) > indent
            ):
                i += 1
            continue
        out.append(lines[i])
        i += 1
    return "".join(out)


def generate_stubs(out: Path) -> dict[str, str]:
    """The stubs of the importable fuzzyarm._core, by file name."""
    cmd = [sys.executable, "-m", "pybind11_stubgen", *STUBGEN, "-o", str(out)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-5000:]
    return {
        p.name: _drop_keyword_members(p.read_text())
        for p in sorted((out / "fuzzyarm" / "_core").glob("*.pyi"))
    }


def test_the_package_ships_py_typed_and_the_stubs_of_every_submodule():
    assert (PACKAGE / "py.typed").is_file()
    names = {p.name for p in STUBS.glob("*.pyi")}
    assert {"__init__.pyi", "control.pyi", "fuzzy.pyi", "sim.pyi", "simulator.pyi"} <= names
    # The stubs folder holds stubs only: an __init__.py would shadow the compiled module.
    assert {p.suffix for p in STUBS.iterdir() if p.is_file()} == {".pyi"}


def test_the_committed_stubs_are_the_generated_ones(tmp_path):
    pytest.importorskip("pybind11_stubgen")
    generated = generate_stubs(tmp_path)
    committed = {p.name: p.read_text() for p in sorted(STUBS.glob("*.pyi"))}
    assert sorted(generated) == sorted(committed)
    stale = [name for name in generated if generated[name] != committed[name]]
    assert not stale, f"stale stubs {stale}: rebuild fuzzyarm._core, then run python tests/test_typing.py"


def test_a_keyword_member_is_dropped_with_its_decorators_and_body():
    stub = (
        "class P:\n    @property\n    def lambda(self) -> float:\n        ...\n"
        "    @lambda.setter\n    def lambda(self, arg1: float) -> None:\n        ...\n"
        "    def keep(self) -> None:\n        ...\n"
    )
    assert _drop_keyword_members(stub) == "class P:\n    def keep(self) -> None:\n        ...\n"


def _mypy(*paths: str | Path) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", "/dev/null", *map(str, paths)]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)


def test_mypy_passes_on_the_package_and_the_example():
    pytest.importorskip("mypy")
    proc = _mypy(PACKAGE, EXAMPLE)
    assert proc.returncode == 0, proc.stdout[-8000:] + proc.stderr[-2000:]


def test_the_typed_example_runs():
    proc = subprocess.run(
        [sys.executable, str(EXAMPLE / "typed_usage.py")], capture_output=True, text=True, timeout=300
    )
    assert proc.returncode == 0, proc.stderr[-5000:]
    assert proc.stdout.startswith("first torque [") and "fault False" in proc.stdout, proc.stdout
    assert "itae" in proc.stdout, proc.stdout


def test_mypy_sees_a_misused_controller(tmp_path):
    # The check above can fail: a controller's torque is an array, not a string, and its
    # constructor is typed (not Any), so mypy says so.
    pytest.importorskip("mypy")
    bad = tmp_path / "bad_usage.py"
    bad.write_text(
        "from fuzzyarm import control, models\n\n"
        "c = control.PDGravity(models.pelican())\n"
        "tau: str = c.update([0, 0], [0, 0], [0.1, 0.1])\n"
    )
    proc = _mypy(bad)
    assert proc.returncode == 1 and "bad_usage.py:4: error" in proc.stdout, proc.stdout[-3000:]


if __name__ == "__main__":  # write the stubs again from the installed fuzzyarm._core
    with tempfile.TemporaryDirectory() as tmp:
        stubs = generate_stubs(Path(tmp))
    shutil.rmtree(STUBS, ignore_errors=True)
    STUBS.mkdir()
    for name, text in stubs.items():
        (STUBS / name).write_text(text)
    print(f"wrote {len(stubs)} stubs to {STUBS}")
