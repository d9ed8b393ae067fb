"""``fuzzyarm fis``: look at, evaluate, plot and export a fuzzy system (a MATLAB/Octave .fis
file, or ``builtin:7`` / ``builtin:49``, the paper's rule bases)::

    fuzzyarm fis show tipper.fis                      # inputs, terms, rules in words, operators
    fuzzyarm fis eval tipper.fis 3 8                  # outputs at service = 3, food = 8
    fuzzyarm fis eval tipper.fis --csv inputs.csv     # one row of inputs per line -> CSV on stdout
    fuzzyarm fis plot tipper.fis --at 3,8 --out figs  # membership functions, surface, rule view
    fuzzyarm fis header tipper.fis --scalar fixed --out tipper.hpp   # firmware header
"""

from __future__ import annotations

import argparse
import csv
import io
import math
import sys
from pathlib import Path

from ..cli import UsageError, choices_text

BUILTINS = {"builtin:7": "single_input_rule_base", "builtin:49": "pd_rule_base"}
SCALARS = ("double", "float", "fixed")


def load(name: str):
    """The system a FILE argument names; a user error (one line, exit code 2) if it cannot be read."""
    from .. import fuzzy

    if name in BUILTINS:
        return getattr(fuzzy, BUILTINS[name])()
    path = Path(name)
    if not path.is_file():
        hint = " (the built-in rule bases are builtin:7 and builtin:49)" if name.startswith("builtin") else ""
        raise UsageError(f"{name}: no such file{hint}")
    try:
        return fuzzy.load_fis(path)
    except (ValueError, OSError) as exc:
        raise UsageError(str(exc)) from None


def _number(text: str) -> float:
    from .tune import eval_number

    try:
        value = eval_number(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number (pi allowed), got {text!r}") from None
    if math.isnan(value):
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}")
    return value


def _vector(system, values, what: str) -> list[float]:
    if len(values) != system.num_inputs:
        names = ", ".join(system.input_names)
        raise UsageError(f"{what} needs {system.num_inputs} values ({names}), got {len(values)}")
    return list(values)


def _term_text(term) -> str:
    name, kind, params = term
    return f"{name} = {kind} [{' '.join(f'{p:g}' for p in params)}]"


def describe(system, label: str) -> str:
    """The summary ``fis show`` prints: operators, variables and terms, rules in words."""
    from ..fuzzy import rule_text

    lines = [
        f"{label}: {system.name!r}, {system.type}, {system.num_inputs} inputs, "
        f"{system.num_outputs} outputs, {system.num_rules} rules"
    ]
    ops = [f"and {system.and_method}", f"or {system.or_method}"]
    if system.type == "mamdani":
        ops += [f"implication {system.implication}", f"aggregation {system.aggregation}"]
    ops.append(f"defuzzification {system.defuzz}")
    if system.type == "mamdani":
        detail = "" if system.integration == "exact" else f", {system.resolution} points"
        ops.append(f"integration {system.integration}{detail}")
    ops.append(f"inputs outside their range: {system.input_policy}")
    lines.append("operators: " + "; ".join(ops))
    for kind, names in (("input", system.input_names), ("output", system.output_names)):
        for k, name in enumerate(names, start=1):
            lo, hi = system.range(name)
            lines.append(f"{kind} {k} {name!r} on [{lo:g}, {hi:g}]:")
            terms = system.terms(name)
            lines += [f"  {_term_text(t)}" for t in terms] or ["  (no terms: no rule uses it)"]
    lines.append("rules:")
    width = len(str(system.num_rules))
    lines += [f"  {r + 1:>{width}}. {rule_text(system, r)}" for r in range(system.num_rules)]
    return "\n".join(lines)


def run_show(args) -> int:
    print(describe(load(args.file), args.file))
    return 0


def _read_csv(system, path: str) -> list[list[float]]:
    try:
        text = Path(path).read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"{path}: cannot read: {getattr(exc, 'strerror', None) or exc}") from None
    rows = [row for row in csv.reader(io.StringIO(text)) if row and any(c.strip() for c in row)]
    if rows and [c.strip() for c in rows[0]] == list(system.input_names):
        rows = rows[1:]  # a header naming the inputs
    out = []
    for line, row in enumerate(rows, start=1):
        try:
            values = [float(c) for c in row]
        except ValueError:
            raise UsageError(f"{path}: row {line}: not numbers: {','.join(row)!r}") from None
        out.append(_vector(system, values, f"{path}: row {line}"))
    if not out:
        raise UsageError(f"{path}: no rows of inputs")
    return out


def run_eval(args) -> int:
    import numpy as np

    system = load(args.file)
    if args.csv is not None:
        if args.inputs:
            raise UsageError("give the inputs on the command line or with --csv, not both")
        X = np.array(_read_csv(system, args.csv), dtype=float)
        Y = system.evaluate_batch(X)
        writer = csv.writer(sys.stdout, lineterminator="\n")
        writer.writerow(list(system.input_names) + list(system.output_names))
        for x, y in zip(X, Y):
            writer.writerow([repr(float(v)) for v in (*x, *y)])
        return 0
    x = _vector(system, args.inputs, "fis eval")
    y, report = system.evaluate_report(x)
    for name, value in zip(system.output_names, y):
        print(f"{name} = {float(value)!r}")
    if report["outputs_without_rule"]:
        print(
            f"note: no rule fired for {report['outputs_without_rule']} output(s): default value",
            file=sys.stderr,
        )
    if report["inputs_out_of_range"]:
        print(
            f"note: {report['inputs_out_of_range']} input(s) outside their range "
            f"({'clamped' if report['inputs_clamped'] else 'evaluated as given'})",
            file=sys.stderr,
        )
    return 0


def run_plot(args) -> int:
    from .. import outputs
    from ..fuzzy import plots as fuzzyplot

    system = load(args.file)
    at = None if args.at is None else _vector(system, args.at, "--at")
    if at is None:
        at = [sum(system.range(n)) / 2 for n in system.input_names]
    out = Path(args.out)
    surfaces = (
        [f"surface_{name}.png" for name in system.output_names] if system.num_outputs > 1 else ["surface.png"]
    )
    names = ["membership.png", "ruleview.png", *surfaces]
    try:  # every file before the first figure
        for name in names:
            outputs.check_writable(out / name, make_parents=True)
    except outputs.OutputError as exc:
        raise UsageError(str(exc)) from None
    fuzzyplot.plotmf(system, x=at, path=out / "membership.png")
    fuzzyplot.ruleview(system, at, path=out / "ruleview.png")
    for o, file in enumerate(surfaces):
        fuzzyplot.gensurf(system, output=o, fixed=at, path=out / file)
    for name in names:
        print(out / name)
    return 0


def run_header(args) -> int:
    from .. import outputs

    system = load(args.file)
    try:
        target = outputs.check_writable(args.out)
    except outputs.OutputError as exc:
        raise UsageError(str(exc)) from None
    ident = args.name or Path(args.out).stem
    if not ident.isidentifier():
        raise UsageError(f"--name {ident!r} is not a C++ identifier")
    try:
        text = system.header_source(ident, args.scalar)
    except ValueError as exc:  # e.g. a system that fixed point cannot represent
        raise UsageError(f"{args.file}: {exc}") from None
    outputs.write_atomic(target, text)
    print(target)
    return 0


def register(commands) -> None:
    p = commands.add_parser(
        "fis",
        help="show, evaluate, plot a fuzzy system (.fis file) or write its firmware header",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = p.add_subparsers(dest="fis_command", metavar="{show,eval,plot,header}", required=True)
    file_help = "a .fis file, or builtin:7 / builtin:49 (the paper's rule bases)"

    show = sub.add_parser("show", help="inputs, terms, rules in words, operators")
    show.add_argument("file", metavar="FILE", help=file_help)
    show.set_defaults(handler=run_show)

    ev = sub.add_parser("eval", help="outputs at one input vector, or at every row of a CSV")
    ev.add_argument("file", metavar="FILE", help=file_help)
    ev.add_argument(
        "inputs",
        metavar="X",
        nargs="*",
        type=_number,
        help="one value per input (pi allowed: pi/4; put -- before a first value like -pi/4)",
    )
    ev.add_argument("--csv", metavar="IN.csv", help="rows of inputs (an optional header naming them)")
    ev.set_defaults(handler=run_eval)

    plot = sub.add_parser("plot", help="membership.png, ruleview.png and surface.png into --out")
    plot.add_argument("file", metavar="FILE", help=file_help)
    plot.add_argument("--out", required=True, metavar="DIR", help="folder for the PNG files (created)")
    plot.add_argument(
        "--at",
        type=lambda t: [_number(v) for v in t.split(",")],
        metavar="X1,X2,...",
        help="input vector marked in the plots and held in the surface (default: mid-range)",
    )
    plot.set_defaults(handler=run_plot)

    header = sub.add_parser("header", help="C++ header with constexpr tables for firmware")
    header.add_argument("file", metavar="FILE", help=file_help)
    header.add_argument(
        "--scalar",
        choices=SCALARS,
        default="double",
        help=f"number type of the tables: {choices_text(SCALARS)} (fixed: Q16.16; default double)",
    )
    header.add_argument("--out", required=True, metavar="X.hpp", help="header to write")
    header.add_argument("--name", help="C++ namespace fuzzyarm_generated::<name> (default: the file stem)")
    header.set_defaults(handler=run_header)
