"""``fuzzyarm reproduce``: the command line of :func:`fuzzyarm.reproduce.run`."""

from __future__ import annotations

import argparse

from .. import reproduce
from ..cli import UsageError, progress_printer


def run(args: argparse.Namespace) -> int:
    try:
        result = reproduce.run(
            args.out,
            gains_sources=args.gains or (),
            plant=args.plant,
            plots=not args.no_plots,
            seeds=args.seeds,
            defaults=args.default_gains,
            progress=progress_printer("reproduce"),
        )
    except (ValueError, FileNotFoundError) as exc:  # a bad --gains, --seeds or --out (outputs.OutputError)
        raise UsageError(str(exc)) from None
    for it in result["claims"]:
        print(f"- {it['claim']} Verdict: {it['verdict']}.")
    print(f"wrote {', '.join(str(f) for f in result['files'])}")
    print(f"{len(result['rows'])} runs in {result['seconds']:.1f} s")
    return 0


def register(commands) -> None:
    p = commands.add_parser(
        "reproduce",
        help="the paper's experiment as a fair test of its claims",
        description=reproduce.__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--out", default="fuzzyarm-results", help="output folder (default ./fuzzyarm-results/)")
    p.add_argument(
        "--gains",
        action="append",
        default=None,
        metavar="PATH",
        help="gains replacing the shipped ones: a `fuzzyarm tune` file (any controller), a "
        '`fuzzyarm tune-all` folder, or a JSON {"controllers": {label: spec}}; repeatable',
    )
    p.add_argument(
        "--default-gains", action="store_true", help="run every controller on its documented untuned defaults"
    )
    p.add_argument(
        "--plant",
        choices=reproduce.PLANTS,
        default="ours",
        help="plant integrator: ours (C++ RK4) or MuJoCo (stepped from Python: use --seeds 2, minutes)",
    )
    p.add_argument(
        "--seeds",
        type=int,
        default=reproduce.SEEDS,
        help=f"noise draws per disturbed case (default {reproduce.SEEDS})",
    )
    p.add_argument("--no-plots", action="store_true", help="tables only")
    p.set_defaults(handler=run)
