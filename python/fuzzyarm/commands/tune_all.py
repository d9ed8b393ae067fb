"""``fuzzyarm tune-all``: the command line of :func:`fuzzyarm.gains.tune_all`."""

from __future__ import annotations

from pathlib import Path

from .. import gains
from ..cli import Progress, UsageError, choices_text

LABELS = (*gains.TUNED, *gains.ABLATION_RETUNED)


def run(args) -> int:
    from .. import outputs

    only = args.only or None
    # the files gains.tune_all writes, in its order (one progress message each, as it starts one)
    planned = [(label, w) for label, w in gains.entries() if only is None or label in only]
    try:  # every file before the first tuning: a bad --out must not cost minutes
        for label, w in planned:
            outputs.check_writable(Path(args.out) / gains.file_name(label, w), make_parents=True)
    except outputs.OutputError as exc:
        raise UsageError(str(exc)) from None
    with Progress("tune-all", len(planned), "files") as bar:
        started = 0

        def progress(message: str) -> None:  # the message names the file it starts
            nonlocal started
            bar.update(started, message)
            started += 1

        files = gains.tune_all(args.out, only=only, progress=progress)
        bar.update(len(files))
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
        choices=LABELS,
        help=f"tune only this controller label (repeatable): {choices_text(LABELS)}",
    )
    p.set_defaults(handler=run)
