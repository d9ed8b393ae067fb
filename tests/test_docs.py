"""The documentation (docs/: the Markdown pages through MyST, the generated results, the API reference
of docs/api from the docstrings) builds with no warning and every reference resolved.

The build is the one a user runs: ``python -m sphinx -b html -W --keep-going -n docs OUT``, into a
temporary folder, against the installed fuzzyarm (autodoc imports it, ``_core`` too).
"""

from __future__ import annotations

import importlib
import inspect
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT

pytestmark = pytest.mark.slow  # docs/DESIGN.md: what the quick loop leaves out

pytest.importorskip("sphinx")
pytest.importorskip("myst_parser")

DOCS = ROOT / "docs"
# The modules the reference documents, page by page (docs/api/*.rst).
MODULES = (
    "fuzzy",
    "fuzzy.plots",
    "estimate",
    "control",
    "spec",
    "models",
    "sim",
    "metrics",
    "tuning",
    "tuning.upgrade_gains",
    "experiments.verdicts",
    "stats",
    "outputs",
    "realtime",
    "ros2",
    "experiments.registry",
    "experiments.gains",
    "experiments.reproduce",
    "experiments.steps",
    "experiments.tracking",
    "experiments.industrial",
    "experiments.claims",
    "experiments.report",
)


def _build(src: Path, out: Path) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "sphinx", "-b", "html", "-W", "--keep-going", "-n", "-q"]
    cmd += ["-d", str(out / ".doctrees"), str(src), str(out)]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> tuple[subprocess.CompletedProcess, Path]:
    out = tmp_path_factory.mktemp("docs-html")
    return _build(DOCS, out), out


@pytest.fixture(scope="module")
def html(built) -> dict[str, str]:
    proc, out = built
    assert proc.returncode == 0, f"sphinx failed:\n{proc.stderr[-10000:]}"
    return {p.relative_to(out).as_posix(): p.read_text(encoding="utf-8") for p in out.rglob("*.html")}


def test_the_reference_builds_without_a_warning(built):
    proc, out = built
    assert proc.returncode == 0, f"sphinx -W failed:\n{proc.stderr[-10000:]}"
    assert "WARNING" not in proc.stderr and "ERROR" not in proc.stderr, proc.stderr[-10000:]
    assert (out / "index.html").is_file()
    # Nothing written into the source tree (the output and doctrees go to the temporary folder).
    assert not (DOCS / "_build").exists()


def test_every_markdown_page_is_built(html):
    """Each page of docs/ (and the generated results) is a page of the build: under -W one left out
    of every toctree would already fail it; this names the page."""
    pages = [p for p in DOCS.rglob("*.md") if "_build" not in p.parts]
    assert len(pages) >= 12
    missing = [
        str(p.relative_to(DOCS))
        for p in pages
        if p.relative_to(DOCS).with_suffix(".html").as_posix() not in html
    ]
    assert not missing, f"pages not built: {missing}"
    assert "DESIGN.html" in html and "api/index.html" in html


def test_the_readme_links_land_on_the_built_sections(html):
    """The README's links into the docs (its verdict table's to each claim's section) name ids the
    build gives those headings: GitHub's ids and MyST's agree."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    links = re.findall(r"\]\(docs/([^)#\s]+)\.(?:md|rst)#([^)\s]+)\)", readme)
    assert len(links) >= 10, links
    missing = [f"{page}#{frag}" for page, frag in links if f'id="{frag}"' not in html[f"{page}.html"]]
    assert not missing, f"README links to no such section: {missing}"


def test_it_documents_the_fuzzy_system_and_evaluate_batch(html):
    page = html["api/fuzzy.html"]
    assert 'id="fuzzyarm.fuzzy.System"' in page
    assert 'id="fuzzyarm.fuzzy.System.evaluate_batch"' in page
    assert "looped in C++" in page  # evaluate_batch's docstring, from the compiled module


def test_every_public_name_has_an_entry(html):
    ids = set()
    for page in html.values():
        ids |= set(re.findall(r'id="(fuzzyarm\.[^"]+)"', page))
    missing = []
    for name in MODULES:
        module = importlib.import_module(f"fuzzyarm.{name}")
        public = getattr(module, "__all__", None)
        if public is None:  # no __all__: the functions and classes the module defines
            public = [
                n
                for n, v in vars(module).items()
                if not n.startswith("_")
                and (inspect.isfunction(v) or inspect.isclass(v))
                and v.__module__ == module.__name__
            ]
        assert public, f"fuzzyarm.{name} has nothing public"
        missing += [f"fuzzyarm.{name}.{n}" for n in public if f"fuzzyarm.{name}.{n}" not in ids]
    assert not missing, f"not in the API reference: {missing}"
    # The compiled controllers the factories of fuzzyarm.control return (page compiled.rst).
    for cls in ("PID2", "PDGravity2", "ComputedTorque2", "ModifiedPDGravity2", "FuzzyPDGravity2"):
        assert f"fuzzyarm._core.control.{cls}.update" in ids, cls


def test_compiled_docstrings_render_as_their_text(html):
    # pybind11 docstrings are plain text: |q| is an absolute value, not an RST substitution;
    # Params(**fields) is a call, not bold; a "name: meaning" property docstring is not napoleon's
    # "type: description"; each "Fields:" line is its own list item.
    page = html["api/compiled.html"]
    assert "plausible |q| [rad]" in page
    assert "Params(**fields)" in page
    assert "boundary derivative gain K of eq. 24 (Kf = A: unit derivative)" in page
    assert "<li><p>Kp: proportional gain [N m/rad]</p></li>" in page
    # An undocumented constant shows its value, not the docstring of its type.
    assert not any("Built-in immutable sequence" in p or "dict() -&gt;" in p for p in html.values())


def test_a_broken_reference_fails_the_build(tmp_path):
    # The checks above can fail: the same configuration with one reference to nothing.
    src = tmp_path / "src"
    src.mkdir()
    shutil.copy(DOCS / "conf.py", src / "conf.py")
    (src / "index.rst").write_text("Broken\n======\n\nSee :func:`fuzzyarm.sim.no_such_function`.\n")
    proc = _build(src, tmp_path / "out")
    assert proc.returncode != 0
    assert "no_such_function" in proc.stderr, proc.stderr[-5000:]
