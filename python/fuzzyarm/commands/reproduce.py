"""``fuzzyarm reproduce``: the command line of :func:`fuzzyarm.experiments.reproduce.run`."""

from __future__ import annotations

import argparse
import importlib.util
import re
from pathlib import Path

from ..cli import Progress, UsageError, choices_text, int_at_least
from ..experiments import reproduce

# What reproduce.run (experiment.simulate_cases) reports after each chunk of runs.
RUNS_DONE = re.compile(r"(\d+)/(\d+) runs")


def _check_arguments(args: argparse.Namespace) -> None:
    """The user errors found in a second, before any simulation."""
    from .. import outputs
    from ..experiments import steps as experiment

    if args.default_gains and args.gains:
        raise UsageError("--default-gains runs the untuned defaults; it takes no --gains")
    if args.plant == "mujoco" and importlib.util.find_spec("mujoco") is None:
        raise UsageError("--plant mujoco needs the mujoco package (pip install mujoco)")
    try:
        experiment.load_gains(args.gains or ())
        outputs.check_writable(Path(args.out) / reproduce.MANIFEST, make_parents=True)
    except (ValueError, OSError) as exc:  # a bad --gains (unreadable too) or --out (outputs.OutputError)
        raise UsageError(str(exc)) from None


def progress_of_runs(bar: Progress):
    """reproduce.run's progress callback: its "k/n runs" drive ``bar``, other messages are lines."""

    def report(message: str) -> None:
        counted = RUNS_DONE.fullmatch(message)
        if counted:
            bar.update(int(counted[1]), total=int(counted[2]))
        else:
            bar.message(message)

    return report


def _run_arm(args: argparse.Namespace) -> int:
    """``reproduce --arm``: the industrial-arm experiment (fuzzyarm.experiments.industrial) alone."""
    import json
    import time

    from .. import outputs
    from ..experiments import industrial

    if args.default_gains:
        raise UsageError("--arm runs tuned gains; it takes no --default-gains")
    if args.gains and len(args.gains) != 1:
        raise UsageError(
            "--arm takes one --gains: a folder `fuzzyarm tune-all --arm` wrote (OUT/arms/<name>)"
        )
    if args.plant != "ours":
        raise UsageError("--arm runs on our integrator only (--plant ours)")
    try:
        arm = industrial.setup(args.arm, tip=args.tip)
        outputs.check_writable(Path(args.out) / f"arm_{arm.name}.md", make_parents=True)
    except (ValueError, OSError) as exc:
        raise UsageError(str(exc)) from None
    t0 = time.perf_counter()
    shipped = industrial.gains_dir(arm.name) if arm.source in industrial.ARMS else None
    given = None
    if args.gains:
        try:
            given = industrial.load_table(args.gains[0])
        except ValueError as exc:
            raise UsageError(str(exc)) from None
    with Progress("reproduce", 0, "steps") as bar:
        if given is not None:
            table = given
        elif shipped is not None:
            table = industrial.load_table(shipped)
        else:
            bar.message(
                f"no shipped gains for {arm.name}: tuning every controller alike first "
                f"({industrial.BUDGET['swarm']} x {industrial.BUDGET['iterations'] + 1} evaluations each), "
                f"into {Path(args.out) / 'gains'}"
            )
            table = industrial.tune_all(arm, Path(args.out) / "gains", progress=bar.message)
        bar.message(
            f"{arm.name}: running {len(industrial.CONTROLLERS) + 1} controllers x 2 plants x {args.seeds + 1} runs"
        )
        rows = industrial.run(arm, table, seeds=args.seeds)
    files = [  # the rows first: a report that fails to format loses no run
        outputs.write_atomic(
            Path(args.out) / f"arm_{arm.name}.json", json.dumps({"rows": rows}, indent=1) + "\n"
        )
    ]
    files.append(
        outputs.write_atomic(Path(args.out) / f"arm_{arm.name}.md", industrial.markdown(arm, rows, table))
    )
    for c in industrial.claims(rows):
        print(f"- {c.title}. Verdict: {c.verdict}.")
    print(f"wrote {', '.join(str(f) for f in files)}")
    print(f"{len(rows)} runs in {time.perf_counter() - t0:.1f} s")
    return 0


def run(args: argparse.Namespace) -> int:
    if args.arm:
        return _run_arm(args)
    if args.tip:
        raise UsageError("--tip goes with --arm PATH.urdf")
    _check_arguments(args)
    with Progress("reproduce", 0, "runs") as bar:
        try:
            result = reproduce.run(
                args.out,
                gains_sources=args.gains or (),
                plant=args.plant,
                plots=not args.no_plots,
                seeds=args.seeds,
                defaults=args.default_gains,
                progress=progress_of_runs(bar),
            )
        except (ValueError, FileNotFoundError) as exc:  # as _check_arguments, if a file changed since
            raise UsageError(str(exc)) from None
    for it in result["claims"]:
        print(f"- {it.claim} Verdict: {it.verdict}.")
    print(f"wrote {', '.join(str(f) for f in result['files'])}")
    print(f"{len(result['rows']) + len(result['tracking_rows'])} runs in {result['seconds']:.1f} s")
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
        help=f"plant integrator: {choices_text(reproduce.PLANTS)}; ours is the C++ RK4, mujoco is MuJoCo "
        "stepped from Python (use --seeds 2: minutes); default ours",
    )
    p.add_argument(
        "--seeds",
        type=int_at_least(2),  # intervals need two draws
        default=reproduce.SEEDS,
        help=f"noise draws per disturbed case, at least 2 (default {reproduce.SEEDS})",
    )
    p.add_argument("--no-plots", action="store_true", help="tables only")
    p.add_argument(
        "--arm",
        default=None,
        metavar="ARM",
        help="run the experiment on an industrial arm instead: ur5, panda, puma560 (shipped gains) or "
        "PATH.urdf (tuned first, minutes); writes OUT/arm_<name>.md and .json",
    )
    p.add_argument("--tip", default=None, metavar="LINK", help="with --arm PATH.urdf: the chain's tip link")
    p.set_defaults(handler=run)
