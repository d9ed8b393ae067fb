"""The tree is formatted and linted as its configuration says (.clang-format, [tool.ruff]).

The tools are pinned in pyproject.toml's test extra, so every machine formats alike. To fix a
failure: `clang-format -i FILE` (C++) and `ruff format . && ruff check --fix .` (Python).
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
CPP_ROOTS = ("cpp", "python/src", "bench", "examples", "tests")
CPP_SUFFIXES = {".cpp", ".hpp", ".h", ".cc"}
# Files a generator writes: compared byte for byte with the generator's output by their own tests.
GENERATED = ("examples/firmware/generated/", "bench/generated/")


def _tool(name: str) -> str:
    beside = Path(sys.executable).parent / name
    path = str(beside) if beside.exists() else shutil.which(name)
    if path is None:
        pytest.skip(f"{name} is not installed (pip install '.[test]' installs it)")
    return path


def _cpp_files() -> list[Path]:
    files = []
    for top in CPP_ROOTS:
        for path in sorted((ROOT / top).rglob("*")):
            rel = path.relative_to(ROOT).as_posix()
            if path.suffix in CPP_SUFFIXES and not rel.startswith(GENERATED) and "/data/" not in rel:
                files.append(path)
    return files


def test_cpp_files_are_clang_formatted():
    files = _cpp_files()
    assert len(files) > 50, "the C++ file list lost most of the tree"
    proc = subprocess.run(
        [_tool("clang-format"), "--dry-run", "--Werror", *map(str, files)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, f"clang-format would change these files:\n{proc.stderr[-5000:]}"


def test_python_files_are_ruff_formatted():
    proc = subprocess.run([_tool("ruff"), "format", "--check", "."], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, f"ruff format would change:\n{proc.stdout[-5000:]}{proc.stderr[-2000:]}"


def test_python_files_pass_ruff_check():
    proc = subprocess.run([_tool("ruff"), "check", "."], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, f"ruff check:\n{proc.stdout[-5000:]}{proc.stderr[-2000:]}"


def test_the_format_check_sees_a_badly_formatted_file(tmp_path):
    # The check above must be able to fail: a file with a 200-column line and two statements
    # on one line is reported.
    bad = tmp_path / "bad.cpp"
    bad.write_text("int f(int a){return a;}  int g(int b){ int c=b; c+=1; return c+" + "b+" * 80 + "1;}\n")
    (tmp_path / ".clang-format").write_text((ROOT / ".clang-format").read_text())
    proc = subprocess.run(
        [_tool("clang-format"), "--dry-run", "--Werror", str(bad)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert proc.returncode != 0
