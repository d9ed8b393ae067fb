"""``fuzzyarm tune-all``: the command line of :func:`fuzzyarm.gains.tune_all`."""

from __future__ import annotations

from .. import gains
from ..cli import progress_printer


def run(args) -> int:
    files = gains.tune_all(args.out, only=args.only or None, progress=progress_printer("tune-all"))
    print(f"wrote {len(files)} gains files to {args.out}")
    return 0


def register(commands) -> None:
    p = commands.add_parser(
        "tune-all",
        help="tune every controller alike (the shipped gains of `reproduce`)",
        description=gains.__doc__,
    )
    p.add_argument(
        "--out",
        default="gains",
        help="output folder (default ./gains/); the shipped files are python/fuzzyarm/data/gains/",
    )
    p.add_argument(
        "--only",
        action="append",
        default=None,
        metavar="LABEL",
        choices=[*gains.TUNED, *gains.ABLATION_RETUNED],
        help="tune only this controller label (repeatable): %(choices)s",
    )
    p.set_defaults(handler=run)
