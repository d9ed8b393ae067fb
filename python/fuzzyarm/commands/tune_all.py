"""``fuzzyarm tune-all``: the command line of :func:`fuzzyarm.experiments.gains.tune_all`."""

from __future__ import annotations

from pathlib import Path

from ..cli import Progress, UsageError, choices_text
from ..experiments import gains, tracking

LABELS = (*gains.TUNED, *gains.ABLATION_RETUNED)
TRACKING_LABELS = tuple(tracking.CONTROLLERS)


def _run_arm(args) -> int:
    import shlex

    from .. import outputs
    from ..experiments import industrial

    if args.only or args.tracking:
        raise UsageError(
            "--arm tunes every controller of the industrial-arm experiment; it takes no --only or --tracking"
        )
    try:
        arm = industrial.setup(args.arm, tip=args.tip)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    folder = Path(args.out) / "arms" / arm.name
    try:
        outputs.check_writable(folder / "probe.json", make_parents=True)
    except outputs.OutputError as exc:
        raise UsageError(str(exc)) from None
    command = f"fuzzyarm tune-all --arm {shlex.quote(args.arm)}" + (
        f" --tip {shlex.quote(args.tip)}" if args.tip else ""
    )
    command += f" --out {shlex.quote(str(args.out))}"
    with Progress("tune-all", len(industrial.CONTROLLERS), "controllers") as bar:
        done = 0

        def progress(message: str) -> None:
            nonlocal done
            if message.startswith(f"{arm.name}: tuning "):
                bar.update(done, message)
                done += 1

        industrial.tune_all(arm, folder, command=command, progress=progress)
        bar.update(len(industrial.CONTROLLERS))
    print(f"wrote {len(industrial.CONTROLLERS)} gains files to {folder}")
    return 0


def run(args) -> int:
    if args.arm:
        return _run_arm(args)
    if args.tip:
        raise UsageError("--tip goes with --arm PATH.urdf")
    only = args.only or None
    if args.tracking:
        if only is not None and any(label not in TRACKING_LABELS for label in only):
            raise UsageError(f"--tracking --only takes a tracking label: {choices_text(TRACKING_LABELS)}")
        # the files tracking.tune_all writes, in its order
        paths = [
            Path(args.out) / "tracking" / tracking.file_name(label)
            for label in TRACKING_LABELS
            if only is None or label in only
        ]
        count = _tune_with_progress(
            paths, lambda progress: tracking.tune_all(args.out, only=only, progress=progress)
        )
        print(f"wrote {count} tracking gains files to {Path(args.out) / 'tracking'}")
        return 0
    if only is not None and any(label not in LABELS for label in only):
        raise UsageError(f"--only takes a step label ({choices_text(LABELS)}); the others need --tracking")
    # the files gains.tune_all writes, in its order (one progress message each, as it starts one)
    paths = [
        Path(args.out) / gains.file_name(label, w)
        for label, w in gains.entries()
        if only is None or label in only
    ]
    count = _tune_with_progress(
        paths, lambda progress: gains.tune_all(args.out, only=only, progress=progress)
    )
    print(f"wrote {count} gains files to {args.out}")
    return 0


def _tune_with_progress(paths: list, tune) -> int:
    """Checks every file before the first tuning (a bad --out must not cost minutes), then runs
    ``tune(progress)``, whose progress message names each file as it starts; returns the count."""
    from .. import outputs

    try:
        for path in paths:
            outputs.check_writable(path, make_parents=True)
    except outputs.OutputError as exc:
        raise UsageError(str(exc)) from None
    with Progress("tune-all", len(paths), "files") as bar:
        started = 0

        def progress(message: str) -> None:
            nonlocal started
            bar.update(started, message)
            started += 1

        files = tune(progress)
        bar.update(len(files))
    return len(files)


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
        help="tune the controllers of the fast-tracking group instead (fuzzyarm.experiments.tracking), into OUT/tracking/",
    )
    p.add_argument(
        "--arm",
        default=None,
        metavar="ARM",
        help="tune the controllers of the industrial-arm experiment (fuzzyarm.experiments.industrial) on ur5, panda, "
        "puma560 or a URDF file, into OUT/arms/<name>/",
    )
    p.add_argument("--tip", default=None, metavar="LINK", help="with --arm PATH.urdf: the chain's tip link")
    p.set_defaults(handler=run)
