"""Move the pin of a tool that judges the code, rerun what it judges, show the diff.

    python tests/move_pin.py mypy 2.6.0

It rewrites the tool's ``==`` pin in ``pyproject.toml``'s test extra, installs that release into
the running interpreter's environment, runs the tests that tool judges (:data:`JUDGED_BY`) and
prints ``git diff pyproject.toml``. It commits nothing: read the failures, fix them at their
cause, and commit the pin with the fixes. Exit code: the tests' (2 for a bad tool or version).

The tools that judge the code are pinned exactly (a new release may find more, as mypy 2.5 did,
and turn main red on a fresh clone); runtime dependencies and oracles keep their ranges.
``tests/test_packaging.py`` fails when a tool named here is not pinned with ``==``.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PYPROJECT = ROOT / "pyproject.toml"

# Each judging tool of the test extra and the tests it judges (pytest paths, from the root).
JUDGED_BY: dict[str, list[str]] = {
    "pytest": ["tests", "-m", "not slow"],
    "pytest-xdist": ["tests", "-m", "not slow", "-n", "auto", "--dist", "loadfile"],
    "hypothesis": ["tests/test_control.py", "tests/test_fuzzy_properties.py", "tests/test_metrics.py"],
    "mypy": ["tests/test_typing.py"],
    "pybind11-stubgen": ["tests/test_typing.py"],
    "sphinx": ["tests/test_docs.py"],
    "docutils": ["tests/test_docs.py"],
    "myst-parser": ["tests/test_docs.py"],
    "ruff": ["tests/test_format.py"],
    "clang-format": ["tests/test_format.py"],
    "atheris": ["tests/test_hardening.py", "-k", "atheris"],
}


def pin_pattern(tool: str) -> re.Pattern[str]:
    """The ``"tool==X"`` requirement string in pyproject.toml (names compare case-blind)."""
    return re.compile(r'"(' + re.escape(tool) + r')==([^";\s]+)"', re.IGNORECASE)


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(
            f"usage: python tests/move_pin.py TOOL VERSION  (TOOL: {', '.join(JUDGED_BY)})", file=sys.stderr
        )
        return 2
    tool, version = argv
    if tool not in JUDGED_BY:
        print(f"move_pin: {tool!r} is not a judging tool ({', '.join(JUDGED_BY)})", file=sys.stderr)
        return 2
    if not re.fullmatch(r"[0-9][0-9A-Za-z.+!-]*", version):
        print(f"move_pin: {version!r} is not a version", file=sys.stderr)
        return 2
    text = PYPROJECT.read_text(encoding="utf-8")
    found = pin_pattern(tool).findall(text)
    if len(found) != 1:
        print(f"move_pin: pyproject.toml has {len(found)} '{tool}==' pins, expected 1", file=sys.stderr)
        return 2
    PYPROJECT.write_text(pin_pattern(tool).sub(f'"\\1=={version}"', text), encoding="utf-8")
    install = subprocess.run([sys.executable, "-m", "pip", "install", f"{tool}=={version}"])
    if install.returncode != 0:
        PYPROJECT.write_text(text, encoding="utf-8")
        print(
            f"move_pin: pip could not install {tool}=={version}; pyproject.toml left as it was",
            file=sys.stderr,
        )
        return 2
    tests = subprocess.run([sys.executable, "-m", "pytest", *JUDGED_BY[tool]], cwd=ROOT)
    subprocess.run(["git", "--no-pager", "diff", "--", "pyproject.toml"], cwd=ROOT)
    return tests.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
