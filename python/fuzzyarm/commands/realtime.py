"""``fuzzyarm realtime``: the 1 kHz loop on this machine, beside cyclictest::

    fuzzyarm realtime --seconds 30 --out rt/

Runs, for SCHED_FIFO (priority 80) and SCHED_OTHER, idle and with a CPU hog (stress-ng), first
``cyclictest -m -t1 -i1000 -h2000 -q`` (Debian's rt-tests) and then the shipped ``realtime_loop``
(FuzzyPDGravity against the Pelican simulated in another process over UDP loopback), and writes
``realtime.md`` (the tables), ``realtime.json`` (every number), ``latency.png`` (histograms), a
folder of per-period CSV logs a configuration, and ``manifest.json`` last. docs/DESIGN.md, "The
realtime loop", says how to read it and what a PREEMPT_RT kernel changes.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

from ..cli import UsageError, progress_printer


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not 1 <= value <= 3600:
        raise argparse.ArgumentTypeError(f"must be in [1, 3600] s, got {value:g}")
    return value


def run(args: argparse.Namespace) -> int:
    from .. import outputs, realtime

    program = Path(args.loop) if args.loop else realtime.loop_program()
    if not program.exists():
        raise UsageError(f"{program}: no realtime_loop program (pass --loop, or install the wheel)")
    configurations = [c for c in realtime.CONFIGURATIONS if args.idle_only is False or not c.load]
    for tool, package in (("cyclictest", "rt-tests"), ("stress-ng", "stress-ng")):
        if tool == "stress-ng" and args.idle_only:
            continue
        if shutil.which(tool) is None:
            raise UsageError(f"{tool} is not installed (Debian: apt-get install {package})")
    out = Path(args.out).resolve()  # the manifest lists paths relative to it
    try:
        outputs.check_writable(out / "realtime.md", make_parents=True)
    except outputs.OutputError as exc:
        raise UsageError(str(exc)) from None
    say = progress_printer("realtime", args.quiet)
    result = realtime.measure(args.seconds, out, program, configurations, say)
    written = [
        outputs.write_atomic(out / "realtime.json", json.dumps(result, indent=1) + "\n"),
        outputs.write_atomic(out / "realtime.md", realtime.markdown(result)),
    ]
    with outputs.atomic_path(out / "latency.png") as tmp:
        realtime.figure(result, tmp)
    written.append(out / "latency.png")
    for config in configurations:
        written += sorted((out / config.label).glob("*.csv"))
    outputs.write_manifest(out, written, {"seconds": args.seconds, "idle_only": args.idle_only})
    print(realtime.main_text(result))
    failed = [label for label, r in result["runs"].items() if r["loop"]["returncode"] != 0]
    if failed:
        print(f"the loop stopped on a fault in: {', '.join(failed)} (see realtime.md)")
        return 1
    return 0


def register(commands) -> None:
    p = commands.add_parser(
        "realtime",
        help="measure the 1 kHz loop on this machine beside cyclictest",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--seconds", type=_seconds, default=30.0, help="each run's duration (default 30)")
    p.add_argument("--out", default="rt", help="output folder (default rt/)")
    p.add_argument("--loop", default=None, help="the realtime_loop program (default: the wheel's)")
    p.add_argument("--idle-only", action="store_true", help="leave out the runs under load")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(handler=run)
