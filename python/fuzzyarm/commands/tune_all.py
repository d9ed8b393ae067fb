"""``fuzzyarm tune-all``: the command line of :func:`fuzzyarm.gains.tune_all`."""

from __future__ import annotations

from pathlib import Path

from .. import gains, tracking
from ..cli import Progress, UsageError, choices_text

LABELS = (*gains.TUNED, *gains.ABLATION_RETUNED)
TRACKING_LABELS = tuple(tracking.CONTROLLERS)


def run(args) -> int:
    from .. import outputs

    only = args.only or None
    if args.tracking:
        return _run_tracking(args, only)
    if only is not None and any(label not in LABELS for label in only):
        raise UsageError(f"--only takes a step label ({choices_text(LABELS)}); the others need --tracking")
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


def _run_tracking(args, only) -> int:
    from .. import outputs

    if only is not None and any(label not in TRACKING_LABELS for label in only):
        raise UsageError(f"--tracking --only takes a tracking label: {choices_text(TRACKING_LABELS)}")
    planned = [label for label in TRACKING_LABELS if only is None or label in only]
    try:
        for label in planned:
            outputs.check_writable(Path(args.out) / "tracking" / tracking.file_name(label), make_parents=True)
    except outputs.OutputError as exc:
        raise UsageError(str(exc)) from None
    with Progress("tune-all", len(planned), "files") as bar:
        started = 0

        def progress(message: str) -> None:
            nonlocal started
            bar.update(started, message)
            started += 1

        files = tracking.tune_all(args.out, only=only, progress=progress)
        bar.update(len(files))
    print(f"wrote {len(files)} tracking gains files to {Path(args.out) / 'tracking'}")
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
        choices=LABELS + tuple(label for label in TRACKING_LABELS if label not in LABELS),
        help=f"tune only this controller label (repeatable): {choices_text(LABELS)}; with --tracking: "
        f"{choices_text(TRACKING_LABELS)}",
    )
    p.add_argument(
        "--tracking",
        action="store_true",
        help="tune the controllers of the fast-tracking group instead (fuzzyarm.tracking), into OUT/tracking/",
    )
    p.set_defaults(handler=run)
