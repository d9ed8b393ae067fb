"""Every public function, class and method of the Python layer has a numpy-style docstring that
matches its signature.

What is checked, for the modules of the API reference (tests/test_docs.py) and fuzzyarm.sim.mujoco:
- a docstring, whose first line is a summary;
- a ``Parameters`` section naming exactly the signature's parameters, in order (``self`` and
  ``cls`` aside; ``*args``/``**kwargs`` by their names; ``a, b : float`` names two);
  a class documents its constructor's there, or under ``Attributes`` for a dataclass;
- a ``Returns`` (or ``Yields``) section when the function returns a value, none when it does not.
The compiled classes (``fuzzyarm._core``, documented in C++) are not checked here.
"""

from __future__ import annotations

import ast
import dataclasses
import importlib
import inspect
import keyword
import re
import textwrap

import pytest
from test_docs import MODULES

CHECKED = (*MODULES, "sim.mujoco")
SECTION = re.compile(r"^(\w[\w ]*)\n-{3,}$", re.MULTILINE)


def _sections(doc: str) -> dict[str, str]:
    """numpy-style sections ("Parameters", "Returns"...) of a cleaned docstring, by title."""
    heads = list(SECTION.finditer(doc))
    return {
        h.group(1): doc[h.end() : heads[i + 1].start() if i + 1 < len(heads) else len(doc)]
        for i, h in enumerate(heads)
    }


def _documented_names(section: str) -> list[str]:
    """The names a Parameters section declares: its unindented ``name : type`` lines."""
    names: list[str] = []
    for line in section.splitlines():
        if not line.strip() or line[0].isspace():
            continue
        head = line.split(" : ")[0].strip()
        names += [n.strip().lstrip("*") for n in head.split(",")]
    return names


def _parameters(obj) -> list[str]:
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return []
    return [n for n in sig.parameters if n not in ("self", "cls")]


def _takes_keywords(obj) -> bool:
    try:
        return any(p.kind is p.VAR_KEYWORD for p in inspect.signature(obj).parameters.values())
    except (TypeError, ValueError):
        return False


def _returns_value(func) -> bool:
    """Whether a Python function returns (or yields) something: its annotation, else its source."""
    annotation = inspect.signature(func).return_annotation
    if annotation is not inspect.Signature.empty:
        return annotation not in (None, "None", "NoReturn")
    tree = ast.parse(textwrap.dedent(inspect.getsource(func)))
    body = tree.body[0]

    def walk(node):  # the function's own statements, not those of functions nested in it
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
                continue
            yield child
            yield from walk(child)

    return any(
        isinstance(n, (ast.Yield, ast.YieldFrom)) or (isinstance(n, ast.Return) and n.value is not None)
        for n in walk(body)
    )


def problems(name: str, obj, what: str = "function") -> list[str]:
    """What is wrong with the docstring of one public function, method or class (empty: nothing)."""
    doc = inspect.getdoc(obj) if what != "class" else inspect.cleandoc(obj.__dict__.get("__doc__") or "")
    if not doc:
        return [f"{name}: no docstring"]
    out = []
    if not doc.splitlines()[0].strip():
        out.append(f"{name}: the docstring does not start with a summary line")
    sections = _sections(doc)
    params = _parameters(obj)
    if what == "class" and dataclasses.is_dataclass(obj) and "Parameters" not in sections:
        documented = _documented_names(sections.get("Attributes", ""))
        params = [f.name for f in dataclasses.fields(obj) if f.init]
    else:
        documented = _documented_names(sections.get("Parameters", ""))
    if params and _takes_keywords(obj):
        # FuzzyPDGravity's "lambda" is documented but can only come through **params.
        documented = [n for n in documented if not keyword.iskeyword(n)]
    if params != documented:
        out.append(f"{name}: the signature has {params}, the docstring documents {documented}")
    if what != "class":
        returns = "Returns" in sections or "Yields" in sections
        if _returns_value(obj) and not returns:
            out.append(f"{name}: returns a value, but has no Returns section")
        if returns and not _returns_value(obj):
            out.append(f"{name}: has a Returns section, but returns nothing")
    return out


def public_members(module) -> list[tuple[str, object, str]]:
    """(qualified name, object, kind) of a module's public functions, classes and their methods."""
    names = getattr(module, "__all__", None) or [
        n
        for n, v in vars(module).items()
        if not n.startswith("_") and (inspect.isfunction(v) or inspect.isclass(v))
    ]
    out = []

    def own(v) -> bool:  # defined in the module, or for a package in one of its submodules
        return v.__module__ == module.__name__ or v.__module__.startswith(module.__name__ + ".")

    for n in names:
        v = getattr(module, n)
        if getattr(v, "__module__", "").startswith("fuzzyarm._core"):
            continue  # documented in C++; test_docs checks that it renders
        if inspect.isfunction(v) and own(v):
            out.append((f"{module.__name__}.{n}", v, "function"))
        elif inspect.isclass(v) and own(v):
            out.append((f"{module.__name__}.{n}", v, "class"))
            for m, attr in vars(v).items():
                if m.startswith("_"):
                    continue
                if isinstance(attr, (staticmethod, classmethod)):
                    attr = attr.__func__
                if inspect.isfunction(attr):
                    out.append((f"{module.__name__}.{n}.{m}", getattr(v, m), "method"))
                elif isinstance(attr, property) and not (attr.__doc__ or "").strip():
                    out.append((f"{module.__name__}.{n}.{m}", attr, "property without a docstring"))
    return out


@pytest.mark.parametrize("module_name", CHECKED)
def test_public_docstrings_are_numpy_style_and_match_the_signatures(module_name):
    if module_name == "sim.mujoco":
        pytest.importorskip("mujoco")
    module = importlib.import_module(f"fuzzyarm.{module_name}")
    members = public_members(module)
    assert members, f"fuzzyarm.{module_name} has nothing public"
    found = []
    for name, obj, what in members:
        found += [f"{name}: no docstring"] if what.startswith("property") else problems(name, obj, what)
    assert not found, "\n".join(found)


def test_the_check_can_fail():
    def documented(a, b=1):
        """Adds.

        Parameters
        ----------
        a : float
            One.

        Returns
        -------
        float
        """
        return a + b

    def silent(a):
        """Does nothing.

        Parameters
        ----------
        a : float
            Ignored.

        Returns
        -------
        None
        """

    @dataclasses.dataclass
    class Point:
        """A point.

        Attributes
        ----------
        x, y : float
            Coordinates.
        """

        x: float
        y: float

    assert problems("documented", documented) == [
        "documented: the signature has ['a', 'b'], the docstring documents ['a']"
    ]
    assert problems("silent", silent) == ["silent: has a Returns section, but returns nothing"]
    assert problems("Point", Point, "class") == []
    assert problems("bare", lambda: None) == ["bare: no docstring"]
