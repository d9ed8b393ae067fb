"""Fuzzy inference (paper "Fuzzy Logic Theory", eqs. 14-18): build, evaluate, .fis files, headers.

The engine is C++ (``fuzzyarm._core.fuzzy``); this module adds file helpers.

>>> from fuzzyarm import fuzzy
>>> fs = fuzzy.System("demo", preset="max-min", defuzz="coa", integration="exact")
>>> fs.add_input("e", (-1, 1), {"N": ("trimf", [-1, -1, 0]), "P": ("trimf", [0, 1, 1])})
>>> fs.add_output("u", (-1, 1), {"N": ("trimf", [-1, -1, 0]), "P": ("trimf", [0, 1, 1])})
>>> fs.add_rule("if e is N then u is N"); fs.add_rule("if e is P then u is P")
>>> y = fs.evaluate([0.3])                      # shape (num_outputs,)
>>> Y = fs.evaluate_batch(np.zeros((10, 1)))   # shape (10, num_outputs), looped in C++
"""

from __future__ import annotations

import os
from pathlib import Path

from .. import _checks
from .._core import fuzzy as _fz

System = _fz.System
# Fuzzy basis functions (eqs. 27-28, fuzzy/basis.hpp); fitted by fuzzyarm.estimate.
BasisExpansion = _fz.BasisExpansion
pd_rule_base = _fz.pd_rule_base
single_input_rule_base = _fz.single_input_rule_base

PRESETS = (
    "max-min",
    "sum-min",
    "max-bounded-product",
    "max-drastic-product",
    "max-bounded-sum",
    "max-algebraic-sum",
    "min-max",
)
DEFUZZIFIERS = ("cog", "coa", "bisector", "mom", "som", "lom", "wtaver", "wtsum")
INTEGRATIONS = ("matlab", "midpoint", "exact")
INPUT_POLICIES = ("clamp", "evaluate")
# Octave's hedge codes (the hundredths of a .fis rule entry: 1.3 is term 1, extremely) and their
# words; the power is code / 10.
HEDGE_WORDS = {5: "somewhat", 20: "very", 30: "extremely", 40: "very very"}


def load_fis(path: str | os.PathLike) -> System:
    """Read a MATLAB or Octave .fis file (current or old padded format).

    The system evaluates out-of-range inputs as given, as MATLAB does
    (``input_policy="evaluate"``), unless the file says ``%fuzzyarm InputPolicy='clamp'``; set
    ``system.input_policy = "clamp"`` to clamp them.

    Parameters
    ----------
    path : str or path-like
        The .fis file (UTF-8 text).

    Returns
    -------
    fuzzyarm.fuzzy.System
        The fuzzy system the file describes.

    Raises
    ------
    ValueError
        The file is not UTF-8 text, or its contents are not a valid .fis system; the message
        names the file (and, for a parse error, the line).
    OSError
        The file cannot be read (e.g. :class:`FileNotFoundError`).
    """
    try:
        text = Path(path).read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(
            f"{path}: not a text .fis file (byte {exc.object[exc.start]:#04x} at offset {exc.start} "
            "is not UTF-8)"
        ) from None
    try:
        return System.from_fis(text)
    except ValueError as exc:
        raise _checks.with_context(exc, f"{path}: {exc}") from None


def save_fis(system: System, path: str | os.PathLike) -> None:
    """Write ``system`` as a .fis file; :func:`load_fis` reads it back identically.

    Settings MATLAB's format has no field for (integration, resolution, input policy...) go in
    ``%fuzzyarm`` comment lines, which other readers ignore.

    Parameters
    ----------
    system : fuzzyarm.fuzzy.System
        The fuzzy system to write.
    path : str or path-like
        The file to (over)write.
    """
    Path(path).write_text(system.to_fis())


def to_header(
    system: System, path: str | os.PathLike, scalar: str = "double", name: str | None = None
) -> None:
    """Write a C++ header with the compiled tables as constexpr arrays and a constexpr
    ``fuzzyarm_generated::<name>::view`` (a ``SystemView``) for heap-free firmware.

    Parameters
    ----------
    system : fuzzyarm.fuzzy.System
        The fuzzy system to compile.
    path : str or path-like
        The header file to (over)write.
    scalar : str, optional
        The arithmetic of the tables: ``"double"``, ``"float"`` or ``"fixed"`` (Q16.16).
        Default: ``"double"``.
    name : str or None, optional
        The namespace inside ``fuzzyarm_generated`` (a C++ identifier). Default: ``None``, the
        system's name with every character that is not a letter or digit replaced by ``_``
        (``fuzzy_system`` if that is empty).

    Raises
    ------
    ValueError
        ``scalar`` is none of the three names.
    """
    ident = name or "".join(c if c.isalnum() else "_" for c in system.name) or "fuzzy_system"
    Path(path).write_text(system.header_source(ident, scalar))


def rule_text(system: System, rule: int) -> str:
    """Rule ``rule`` (0-based) of ``system`` in words, as ``add_rule`` reads it.

    Parameters
    ----------
    system : fuzzyarm.fuzzy.System
        The fuzzy system.
    rule : int
        The rule's index, from 0 to ``system.num_rules - 1``.

    Returns
    -------
    str
        The rule, e.g. ``"if e is NB and de is not PS then u is NM [0.5]"`` (the antecedents
        joined by the rule's connective; the weight only when not 1). Octave's hedges read as
        words (``"x is extremely low"``, ``"x is not very low"``); a hedge of another power p as
        ``"x is low^p"``.

    Raises
    ------
    ValueError
        ``rule`` is out of range.
    """
    if not 0 <= rule < system.num_rules:
        raise ValueError(f"rule index {rule} out of range: the system has {system.num_rules} rules")
    ant, con, weight, connective = system.rules[rule]
    ant_hedges, con_hedges = system.hedges[rule]

    def clause(name, k, hedge):
        term = system.terms(name)[abs(k) - 1][0]
        word = HEDGE_WORDS.get(hedge)
        if hedge and word is None:
            term = f"{term}^{hedge / 10:g}"
        elif word:
            term = f"{word} {term}"
        return f"{name} is {'not ' if k < 0 else ''}{term}"

    def clauses(names, indices, hedges, joiner):
        parts = [clause(name, k, h) for name, k, h in zip(names, indices, hedges) if k != 0]
        return f" {joiner} ".join(parts)

    text = (
        f"if {clauses(system.input_names, ant, ant_hedges, connective)} then "
        f"{clauses(system.output_names, con, con_hedges, 'and')}"
    )
    return text + (f" [{weight:g}]" if weight != 1 else "")


__all__ = [
    "System",
    "BasisExpansion",
    "rule_text",
    "pd_rule_base",
    "single_input_rule_base",
    "load_fis",
    "save_fis",
    "to_header",
    "PRESETS",
    "DEFUZZIFIERS",
    "INTEGRATIONS",
    "INPUT_POLICIES",
    "HEDGE_WORDS",
]
