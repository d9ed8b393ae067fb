"""The README and the docs pages: the README is a short product page whose Python and C++ examples
run as written; the docs pages' examples run, their figures exist, their links resolve, and their
generated blocks (the realtime table here; the others in test_reproduce, test_industrial) are the
shipped runs'."""

from __future__ import annotations

import ast
import json
import math
import re
import subprocess

import numpy as np
import pytest
from conftest import ROOT, cmake_configure_args, run

DOCS = ROOT / "docs"
README_MAX_LINES = 250  # a product page (Pinocchio's is 305 lines, python-control's 183)


def code_blocks(path, language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", path.read_text(encoding="utf-8"), flags=re.S)


def python_blocks() -> list[str]:
    return code_blocks(ROOT / "README.md", "python")


def doc_pages() -> list:
    """The Markdown pages a reader reaches from the README: docs/*.md and the generated results."""
    return sorted(DOCS.glob("*.md")) + sorted((DOCS / "results").rglob("*.md"))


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


@pytest.mark.slow  # a compiler and CMake
def test_readme_cpp_example_runs_as_written(installed_examples, tmp_path):
    """The README's C++ block, built against the installed CMake package as a user's project is
    (the prefix and Eigen that tests/test_cpp.py's examples use), runs the step it says."""
    blocks = code_blocks(ROOT / "README.md", "cpp")
    assert len(blocks) == 1, "README has one C++ example"
    assert 20 <= blocks[0].count("\n") <= 40, "the C++ example is about 30 lines"
    prefix = installed_examples.parent / "prefix"
    # The consumer finds Eigen where the library did, as conftest's examples do.
    library_cache = (installed_examples.parent / "build" / "CMakeCache.txt").read_text()
    eigen = re.search(r"Eigen3_DIR:PATH=(.*)", library_cache)
    assert eigen, "no Eigen3_DIR in the library's CMake cache"
    (tmp_path / "main.cpp").write_text(blocks[0])
    (tmp_path / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.18)\nproject(readme_example LANGUAGES CXX)\n"
        "find_package(fuzzyarm REQUIRED)\nadd_executable(readme_example main.cpp)\n"
        "target_link_libraries(readme_example PRIVATE fuzzyarm::fuzzyarm)\n"
        "target_compile_options(readme_example PRIVATE -Wall -Wextra -Wpedantic -Werror -fno-exceptions -fno-rtti)\n"
    )
    build = tmp_path / "build"
    run(
        [
            "cmake",
            "-S",
            str(tmp_path),
            "-B",
            str(build),
            f"-DCMAKE_PREFIX_PATH={prefix}",
            f"-DEigen3_DIR={eigen.group(1)}",
            "-DCMAKE_BUILD_TYPE=Release",
            *cmake_configure_args(),
        ]
    )
    run(["cmake", "--build", str(build)])
    proc = subprocess.run([str(build / "readme_example")], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    m = re.fullmatch(r"3000 samples; ITAE ([0-9.e+-]+); final error ([0-9.e+-]+) rad\n", proc.stdout)
    assert m, proc.stdout
    assert 0 < float(m.group(1)) < 1 and float(m.group(2)) < 1e-2, proc.stdout  # the step is reached


def test_the_estimator_example_runs():
    blocks = [b for b in code_blocks(DOCS / "your-robot.md", "python") if "estimate.fit" in b]
    assert len(blocks) == 1, "docs/your-robot.md has one estimator example"
    namespace: dict = {}
    exec(compile(blocks[0], "docs/your-robot.md", "exec"), namespace)
    fit, ctrl, online = namespace["fit"], namespace["ctrl"], namespace["online"]
    assert fit.inputs == ["q2", "qd1", "qd2"] and fit.rules_fired > 0
    tau = online.update([0.1, 0.2], [0.5, -0.3], [0.2, 0.1])
    assert np.isfinite(tau).all() and ctrl.basis_expansion.num_rules == fit.expansion.num_rules
    assert "constexpr fuzzyarm::fuzzy::BasisView<S> view{3, 2, 343," in namespace["header"]


def test_every_figure_shown_is_a_committed_png():
    """Every figure the README and the docs pages show is a committed PNG (written by the command
    the page names), at the path relative to the page."""
    images = []
    for page in [ROOT / "README.md", *doc_pages()]:
        images += [page.parent / rel for rel in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", page.read_text())]
    assert len(images) >= 7
    for path in images:
        assert path.is_file(), path
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path


def _links(page) -> list[tuple[str, str]]:
    """The relative links of a Markdown page: (path, fragment), URLs and in-page links left out."""
    found = re.findall(r"\]\(([^)\s]+)\)", page.read_text(encoding="utf-8"))
    return [
        tuple(link.partition("#")[::2]) for link in found if "://" not in link and not link.startswith("#")
    ]


def _heading_ids(page) -> set[str]:
    """The ids GitHub and MyST give a page's headings (fuzzyarm.experiments.verdicts.anchor)."""
    from fuzzyarm.experiments import verdicts

    text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)  # not code
    return {verdicts.anchor(h) for h in re.findall(r"^#{1,6} (.+)$", text, re.M)}


def test_every_link_of_the_readme_and_the_docs_resolves():
    """Each relative link names a file of the tree and, with a #fragment, a heading of it (the id
    GitHub and the Sphinx build give it), so the README's verdict table lands on each claim."""
    broken = []
    for page in [ROOT / "README.md", *doc_pages()]:
        for path, fragment in _links(page):
            target = (page.parent / path).resolve()
            if not target.exists():
                broken.append(f"{page.relative_to(ROOT)}: {path}")
            elif fragment and fragment not in _heading_ids(target):
                broken.append(f"{page.relative_to(ROOT)}: {path}#{fragment} (no such heading)")
    assert not broken, "broken links:\n" + "\n".join(broken)


def test_the_readme_is_a_product_page_that_reaches_every_docs_page():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert text.count("\n") <= README_MAX_LINES, f"README.md has {text.count(chr(10))} lines"
    for part in (
        "```python",
        "```cpp",
        "<!-- verdicts:begin -->",
        "## Performance",
        "## Tests",
        "## Documentation",
    ):
        assert part in text, part
    linked = {(ROOT / path).resolve() for path, _ in _links(ROOT / "README.md")}
    unreached = [p.relative_to(ROOT) for p in DOCS.glob("*.md") if p.resolve() not in linked]
    assert not unreached, f"docs pages the README does not link: {unreached}"
    assert (DOCS / "results" / "claims.md").resolve() in linked


def test_ci_runs_exactly_the_readme_test_command():
    """.ci/run's last line is the README's test command, so CI judges what a contributor runs."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    command = re.search(
        r"```bash\n(python3 -m venv \.venv && \.venv/bin/pip install '\.\[test\]'.*)\n```", readme
    )
    assert command, "the README no longer shows the test command"
    ci = [line for line in (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines() if line.strip()]
    assert ci[-1] == command.group(1)


def test_the_realtime_page_quotes_the_shipped_realtime_report():
    """The realtime figures in docs/realtime.md are the shipped run's, as `fuzzyarm realtime` wrote them."""
    from fuzzyarm import realtime

    folder = ROOT / "docs" / "results" / "realtime"
    result = json.loads((folder / "realtime.json").read_text())
    assert (folder / "realtime.md").read_text() == realtime.markdown(result), (
        "realtime.md is not what fuzzyarm.realtime.markdown makes of realtime.json: rerun `fuzzyarm realtime`"
    )
    page = (DOCS / "realtime.md").read_text()
    m = re.search(
        r"<!-- realtime:begin -->\n<!-- generated [^\n]*-->\n(.*?)<!-- realtime:end -->", page, re.S
    )
    assert m, "docs/realtime.md has no realtime block"
    assert m.group(1) == realtime.summary(result), (
        "docs/realtime.md's realtime table differs from realtime.json: copy it"
    )


# What a user reads: the README, the docs and the generated results, the package (docstrings, CLI
# help, error messages), the C++ headers and the examples. The CHANGELOG is history and keeps the
# issue numbers its entries were written under, so it is not scanned.
USER_FACING = ("README.md", "docs", "python/fuzzyarm", "cpp/include", "examples")
# "issue 12", "Issue 13 point 6", "points 3-4", "issue #7", also across a line break; not a "set
# point 3" or "fixed point 16.16", where "point" is part of a technical word.
TRACKER_WORDS = re.compile(
    r"(?<!set )(?<!set-)(?<!fixed )(?<!floating )\b(?:issue|point)s?\s+#?\d+", re.IGNORECASE
)


def test_the_tracker_pattern_finds_references_and_only_them():
    for text in ("issue 13 point 6", "(Issue 12)", "points 3-4", "see issue\n14", "issue #7"):
        assert TRACKER_WORDS.search(text), text
    for text in ("a set point 3 rad away", "fixed point 16.16", "floating point 64", "the issue is 3 rad"):
        assert not TRACKER_WORDS.search(text), text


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
            for m in TRACKER_WORDS.finditer(text):
                number = text.count("\n", 0, m.start()) + 1
                line = text.splitlines()[number - 1]
                found.append(f"{file.relative_to(ROOT)}:{number}: {line.strip()[:120]}")
    assert not found, "tracker references in user-facing text:\n" + "\n".join(found)
