"""Sphinx configuration of the fuzzyarm documentation: the Markdown pages of docs/ (through MyST),
the generated results of docs/results/ and the API reference of docs/api/, from the docstrings.

Build it with fuzzyarm installed (autodoc imports the package, the compiled ``_core`` too):
``python -m sphinx -b html -W --keep-going docs OUT``; tests/test_docs.py runs that (-n too).
"""

from __future__ import annotations

import inspect
import re

import fuzzyarm

project = "fuzzyarm"
author = "the fuzzyarm developers"
copyright = "2026, the fuzzyarm developers"
release = fuzzyarm.__version__
version = release

extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon", "myst_parser"]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
# Headings get the ids GitHub gives them, so one link (docs/results/claims.md#a-claim) works on
# GitHub and in the built pages; claims.md's sections are level 2, the pages' subsections level 3.
myst_heading_anchors = 3
# No intersphinx: the build must not touch the network.

napoleon_google_docstring = False
napoleon_numpy_docstring = True
# "float, optional" and "default: 1": the words numpydoc puts beside a type are not types.
napoleon_preprocess_types = True

autodoc_member_order = "bysource"
# A module's members are its __all__ when it has one (the public API). Undocumented members too:
# the compiled classes' fields and methods (SimulationResult2.q...) are the API. Module constants
# have no docstring for autodoc to find: the pages list them with autodata.
autodoc_default_options = {"members": True, "undoc-members": True}

# -n: every cross-reference must resolve. Without intersphinx (the build is offline) the
# annotations' types from numpy and the standard library cannot; references into fuzzyarm can.
nitpicky = True
nitpick_ignore_regex = [
    (r"py:.*", r"(numpy|collections\.abc|concurrent\.futures|importlib|os|pathlib|typing)(\..+)?"),
    # Third-party types in numpy-style "name : type" lines, and numpydoc's informal ones.
    (r"py:.*", r"(matplotlib|mujoco|dask|distributed)(\..+)?"),
    (r"py:.*", r"array_like|array-like|path-like|callable"),
]

html_theme = "alabaster"
html_static_path: list[str] = []
exclude_patterns = ["_build"]


# The docstrings of the compiled module (pybind11, written in python/src/*.cpp) are plain text,
# not reStructuredText: |q| means an absolute value and Params(**fields) a call, where RST reads
# a substitution and bold; "Fields:" heads one indented "name: meaning" line per field, which
# RST would run together into one paragraph. They are converted to RST as text.
_RST_INLINE = re.compile(r"([\\*|`])")


def _is_compiled(obj) -> bool:
    if isinstance(obj, property):
        obj = obj.fget
    obj = getattr(obj, "__func__", obj)  # a pybind11 method wraps a builtin function
    if isinstance(obj, type):
        return obj.__module__.startswith("fuzzyarm._core")
    return inspect.isbuiltin(obj)


def _plain_text_to_rst(lines: list[str]) -> list[str]:
    out: list[str] = []
    listing = False
    for i, line in enumerate(lines):
        text = _RST_INLINE.sub(r"\\\1", line)
        item = line.startswith("    ") and line.strip()
        if listing and item:
            out.append("* " + text.strip())
            continue
        if listing:
            out.append("")
            listing = False
        out.append(text)
        following = lines[i + 1] if i + 1 < len(lines) else ""
        if line.rstrip().endswith(":") and following.startswith("    ") and following.strip():
            out.append("")
            listing = True
    return out


# napoleon reads the first line of an attribute's or property's docstring as "type: text"
# (Google style). fuzzyarm's types are annotations, and its property docstrings are sentences
# such as "Inputs outside their range: 'clamp' to it...", which it would split at the colon.
# Those docstrings, and the compiled ones (plain text, never numpy style), skip napoleon.
_BYPASS_NAPOLEON: dict[str, list[str]] = {}


def _is_type_docstring(obj, lines: list[str]) -> bool:
    doc = type(obj).__doc__
    return bool(doc) and "\n".join(lines).strip() == inspect.cleandoc(doc).strip()


def _before_napoleon(app, what, name, obj, options, lines) -> None:
    if what == "data" and _is_type_docstring(obj, lines):
        # A constant without a doc comment: autodoc found only its type's docstring
        # ("Built-in immutable sequence...", dict's); the value shown is the documentation.
        lines.clear()
        return
    compiled = _is_compiled(obj)
    if compiled:
        lines[:] = _plain_text_to_rst(lines)
    if compiled or what in ("attribute", "property", "data"):
        _BYPASS_NAPOLEON[name] = list(lines)


def _after_napoleon(app, what, name, obj, options, lines) -> None:
    kept = _BYPASS_NAPOLEON.pop(name, None)
    if kept is not None:
        lines[:] = kept


def setup(app):
    # napoleon's own handler has the default priority, 500.
    app.connect("autodoc-process-docstring", _before_napoleon, priority=400)
    app.connect("autodoc-process-docstring", _after_napoleon, priority=600)
