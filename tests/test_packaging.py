"""The packaging files agree: LICENSE, CITATION.cff, CHANGELOG.md and pyproject.toml.

The wheel metadata is checked as the build backend writes it (scikit-build-core's
prepare_metadata_for_build_wheel, which compiles nothing) from a copy of the packaging files:
the installed editable package keeps the metadata of its last install until it is reinstalled.
"""

from __future__ import annotations

import email.parser
import re
import shutil
import subprocess
import sys

import pytest
import yaml
from conftest import ROOT

if sys.version_info >= (3, 11):
    import tomllib
else:
    import tomli as tomllib

PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
PROJECT = PYPROJECT["project"]
# The paper's text beside the repository (docs/DESIGN.md): present in the project's workspace,
# not in a clean clone.
SEED = ROOT.parent / "shared" / "seed" / "000_a8cb2e4aa271b4b9.txt"

# The three clauses and the disclaimer of the BSD 3-Clause license (SPDX BSD-3-Clause).
BSD3_CLAUSES = (
    "Redistributions of source code must retain the above copyright notice, this list of "
    "conditions and the following disclaimer.",
    "Redistributions in binary form must reproduce the above copyright notice, this list of "
    "conditions and the following disclaimer in the documentation and/or other materials provided "
    "with the distribution.",
    "Neither the name of the copyright holder nor the names of its contributors may be used to "
    "endorse or promote products derived from this software without specific prior written "
    "permission.",
)
BSD3_DISCLAIMER = (
    'THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS" AND ANY EXPRESS '
    "OR IMPLIED WARRANTIES"
)


def _words(text: str) -> str:
    return " ".join(text.split())


def _citation() -> dict:
    return yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))


def _paper_title_in_readme() -> str:
    m = re.search(r'the controller of "([^"]+)"', _words((ROOT / "README.md").read_text(encoding="utf-8")))
    assert m, "the README no longer names the paper"
    return m.group(1)


def test_license_is_the_bsd_3_clause_text():
    text = _words((ROOT / "LICENSE").read_text(encoding="utf-8"))
    assert text.startswith("BSD 3-Clause License Copyright (c) 2026 the fuzzyarm developers ")
    for n, clause in enumerate(BSD3_CLAUSES, start=1):
        assert f"{n}. {clause}" in text, f"clause {n} differs from the BSD 3-Clause text"
    assert "4. " not in text and "advertising" not in text  # not the 4-clause license
    assert BSD3_DISCLAIMER in text


def test_pyproject_declares_the_license_of_the_license_file():
    assert PROJECT["license"] == {"text": "BSD-3-Clause"}
    assert "License :: OSI Approved :: BSD License" in PROJECT["classifiers"]
    assert (ROOT / "LICENSE").read_text(encoding="utf-8").startswith("BSD 3-Clause License\n")


def test_classifiers_say_only_what_is_true():
    classifiers = PROJECT["classifiers"]
    minimum = tuple(int(x) for x in re.fullmatch(r">=(\d+)\.(\d+)", PROJECT["requires-python"]).groups())
    versions = [
        tuple(int(x) for x in c.rsplit(" ", 1)[1].split("."))
        for c in classifiers
        if re.fullmatch(r"Programming Language :: Python :: 3\.\d+", c)
    ]
    assert versions and min(versions) == minimum, (versions, minimum)
    assert "Programming Language :: C++" in classifiers
    # "Typing :: Typed" promises a py.typed marker (PEP 561).
    typed = (ROOT / "python" / "fuzzyarm" / "py.typed").exists()
    assert ("Typing :: Typed" in classifiers) == typed


def test_project_urls_are_declared():
    urls = PROJECT["urls"]
    assert set(urls) == {"Homepage", "Repository", "Documentation", "Changelog", "Issues"}
    assert all(u.startswith("https://") for u in urls.values())
    assert urls["Changelog"].endswith("/CHANGELOG.md")


def test_citation_has_the_required_keys_and_both_references():
    cff = _citation()
    assert cff["cff-version"] == "1.2.0"
    assert cff["message"].strip() and cff["type"] == "software"
    assert cff["title"] == PROJECT["name"]
    assert cff["license"] == PROJECT["license"]["text"]
    assert cff["authors"] == [{"name": "the fuzzyarm developers"}]
    refs = cff["references"]
    assert len(refs) == 2
    assert all(r["type"] and r["title"] and r["authors"] for r in refs)  # required in a reference
    paper, book = refs
    assert paper["title"] == _paper_title_in_readme()
    assert book["type"] == "book" and book["title"] == "Control of Robot Manipulators in Joint Space"
    assert [a["family-names"] for a in book["authors"]] == ["Kelly", "Santibáñez", "Loría"]
    assert book["publisher"] == {"name": "Springer"} and book["year"] == 2005


@pytest.mark.skipif(not SEED.exists(), reason=f"the paper's text is not beside the repository ({SEED})")
def test_citation_names_the_paper_as_its_text_does():
    title = next(line.strip() for line in SEED.read_text(encoding="utf-8").splitlines() if line.strip())
    assert _citation()["references"][0]["title"] == title


def test_citation_changelog_and_pyproject_give_one_version():
    version = PROJECT["version"]
    assert _citation()["version"] == version
    changelog = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    headings = re.findall(r"^## \[([^\]]+)\]", changelog, flags=re.M)
    assert headings[0] == "Unreleased", headings
    assert headings[1] == version, (
        f"latest release in CHANGELOG.md is {headings[1]}, pyproject says {version}"
    )
    assert re.search(rf"^## \[{re.escape(version)}\] - \d{{4}}-\d{{2}}-\d{{2}}$", changelog, flags=re.M)


def test_the_wheel_metadata_has_the_urls_classifiers_and_license(tmp_path):
    pytest.importorskip("scikit_build_core")
    src, out = tmp_path / "src", tmp_path / "out"
    src.mkdir()
    out.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE", "CMakeLists.txt"):
        shutil.copy(ROOT / name, src / name)
    code = "import sys; from scikit_build_core.build import prepare_metadata_for_build_wheel as p; print(p(sys.argv[1]))"
    proc = subprocess.run(
        [sys.executable, "-c", code, str(out)], cwd=src, capture_output=True, text=True, timeout=300
    )
    assert proc.returncode == 0, proc.stderr[-5000:]
    dist_info = out / proc.stdout.strip().splitlines()[-1]
    meta = email.parser.Parser().parsestr((dist_info / "METADATA").read_text(encoding="utf-8"))
    assert meta["Name"] == "fuzzyarm" and meta["Version"] == PROJECT["version"]
    urls = dict(entry.split(", ", 1) for entry in meta.get_all("Project-URL"))
    assert urls == PROJECT["urls"]
    assert meta.get_all("Classifier") == PROJECT["classifiers"]
    assert meta["License"] == "BSD-3-Clause"
    assert (dist_info / "licenses" / "LICENSE").read_bytes() == (ROOT / "LICENSE").read_bytes()


def _test_extra_requirements() -> dict[str, str]:
    """Name (lower case) -> the requirement string, for the test extra."""
    reqs = {}
    for req in PROJECT["optional-dependencies"]["test"]:
        name = re.match(r"[A-Za-z0-9_.-]+", req).group(0).lower()
        reqs[name] = req
    return reqs


def test_every_judging_tool_is_pinned_exactly():
    """A floating judge turned main red on a fresh clone once (mypy 2.5); see tests/move_pin.py."""
    from move_pin import JUDGED_BY

    reqs = _test_extra_requirements()
    for tool in JUDGED_BY:
        assert tool in reqs, f"judging tool {tool} is not in the test extra"
        assert re.fullmatch(re.escape(tool) + r"==[0-9][^;,<>=!~ ]*", reqs[tool], re.IGNORECASE), (
            f"judging tool {tool} is not pinned exactly: {reqs[tool]!r} (python tests/move_pin.py {tool} VERSION)"
        )
    # and every exact pin is a judge that move_pin.py knows how to move (with the tests it judges)
    pinned = {name for name, req in reqs.items() if "==" in req.split(";")[0]}  # not the markers
    assert pinned == set(JUDGED_BY), f"pins without an entry in move_pin.JUDGED_BY: {pinned - set(JUDGED_BY)}"


def test_move_pin_refuses_what_is_not_a_judge(capsys):
    from move_pin import main

    assert main(["numpy", "2.0"]) == 2
    assert "'numpy' is not a judging tool" in capsys.readouterr().err
    assert main(["mypy", "latest; rm"]) == 2
    assert "is not a version" in capsys.readouterr().err
    assert main([]) == 2
