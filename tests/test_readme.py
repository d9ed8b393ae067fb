"""The README's Python example runs as written, and gives what its comments say; its figures exist;
its realtime table is the shipped run's."""

from __future__ import annotations

import ast
import json
import math
import re

import numpy as np
from conftest import ROOT


def python_blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)


def test_readme_python_example_runs(capsys):
    blocks = python_blocks()
    assert blocks, "README has no python example"
    namespace: dict = {}
    exec(compile(blocks[0], "README.md", "exec"), namespace)
    printed = capsys.readouterr().out
    overall = ast.literal_eval(printed.strip())  # the print: step_metrics(...)["overall"]
    assert overall["step_amplitude"] == np.pi / 10
    assert all(math.isfinite(v) for v in overall.values()) and 0 < overall["iae"] < 1, overall
    res, tau = namespace["res"], namespace["tau"]
    assert res.samples == 3000 and not res.diverged
    assert np.asarray(tau).shape == (2,) and np.isfinite(tau).all()  # "one step, numpy (2,)"


def test_readme_estimator_example_runs():
    blocks = [b for b in python_blocks() if "estimate.fit" in b]
    assert len(blocks) == 1, "README has one estimator example"
    namespace: dict = {}
    exec(compile(blocks[0], "README.md", "exec"), namespace)
    fit, ctrl, online = namespace["fit"], namespace["ctrl"], namespace["online"]
    assert fit.inputs == ["q2", "qd1", "qd2"] and fit.rules_fired > 0
    tau = online.update([0.1, 0.2], [0.5, -0.3], [0.2, 0.1])
    assert np.isfinite(tau).all() and ctrl.basis_expansion.num_rules == fit.expansion.num_rules
    assert "constexpr fuzzyarm::fuzzy::BasisView<S> view{3, 2, 343," in namespace["header"]


def test_readme_images_exist_and_are_png():
    """Every figure the README shows is a committed PNG (written by the command the README names)."""
    text = (ROOT / "README.md").read_text()
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    assert len(images) >= 7
    for rel in images:
        path = ROOT / rel
        assert path.is_file(), rel
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", rel


def test_ci_runs_exactly_the_readme_test_command():
    """.ci/run's last line is the README's test command, so CI judges what a contributor runs."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    command = re.search(
        r"```bash\n(python3 -m venv \.venv && \.venv/bin/pip install '\.\[test\]'.*)\n```", readme
    )
    assert command, "the README no longer shows the test command"
    ci = [line for line in (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines() if line.strip()]
    assert ci[-1] == command.group(1)


def test_readme_quotes_the_shipped_realtime_report():
    """The realtime figures in README.md are the shipped run's, as `fuzzyarm realtime` wrote them."""
    from fuzzyarm import realtime

    folder = ROOT / "docs" / "results" / "realtime"
    result = json.loads((folder / "realtime.json").read_text())
    assert (folder / "realtime.md").read_text() == realtime.markdown(result), (
        "realtime.md is not what fuzzyarm.realtime.markdown makes of realtime.json: rerun `fuzzyarm realtime`"
    )
    readme = (ROOT / "README.md").read_text()
    m = re.search(
        r"<!-- realtime:begin -->\n<!-- generated [^\n]*-->\n(.*?)<!-- realtime:end -->", readme, re.S
    )
    assert m, "README has no realtime block"
    assert m.group(1) == realtime.summary(result), (
        "README's realtime table differs from realtime.json: copy it"
    )


# What a user reads: the README, the docs and the generated results, the package (docstrings, CLI
# help, error messages), the C++ headers and the examples. The CHANGELOG is history and keeps the
# issue numbers its entries were written under.
USER_FACING = ("README.md", "docs", "python/fuzzyarm", "cpp/include", "examples")
TRACKER_WORDS = re.compile(r"\b(?:issue|point)s? \d+", re.IGNORECASE)


def test_no_issue_or_point_numbers_in_user_facing_text():
    found = []
    for top in USER_FACING:
        path = ROOT / top
        files = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
        for file in files:
            if file.suffix in {".png", ".so", ".pyc", ".bin", ".elf"} or ".venv" in file.parts:
                continue
            try:
                text = file.read_text(encoding="utf-8")
            except UnicodeDecodeError:
                continue
            for number, line in enumerate(text.splitlines(), 1):
                if TRACKER_WORDS.search(line):
                    found.append(f"{file.relative_to(ROOT)}:{number}: {line.strip()[:120]}")
    assert not found, "tracker references in user-facing text:\n" + "\n".join(found)
