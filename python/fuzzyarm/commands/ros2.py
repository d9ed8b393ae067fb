"""``fuzzyarm ros2``: a fuzzyarm controller as a ROS 2 node, and a fake-hardware arm::

    fuzzyarm ros2 fake-hardware --steps 3000 &
    fuzzyarm ros2 controller --gains GAINS.json --target 0.314,0.105

The controller reads sensor_msgs/JointState on /joint_states and writes
std_msgs/Float64MultiArray on /effort_controller/commands (ros2_control's forward command
controller); the fake hardware is the simulator. Each side prints one JSON line at its end
(counts, rate, latency). For integration and prototyping: the realtime path is the C++ loop of
`fuzzyarm realtime`. Needs `pip install 'fuzzyarm[ros2]'` (fuzzyarm.ros2 says more).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ..cli import UsageError, progress_printer


def _numbers(text: str) -> list[float]:
    try:
        return [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers separated by commas, got {text!r}") from None


def _positive(kind):
    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not value > 0:
            raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
        return value

    return parse


def run(args: argparse.Namespace) -> int:
    from .. import ros2, tuning

    try:
        setup = ros2.arm_setup(args.urdf, args.tip)
    except (OSError, ValueError) as exc:
        raise UsageError(str(exc)) from None
    n = len(setup.joint_names)
    if args.steps < 0:
        raise UsageError(f"--steps must be >= 0, got {args.steps}")
    say = progress_printer(f"ros2 {args.side}", args.quiet)
    try:
        if args.side == "controller":
            if args.target is None:
                raise UsageError("controller needs --target (one number a joint)")
            if len(args.target) != n:
                raise UsageError(f"--target has {len(args.target)} numbers; the arm has {n} joints")
            gains = tuning.load_gains(args.gains)
            result = ros2.run_controller(gains, setup, args.target, args.steps, args.timeout, say)
        else:
            if args.q0 is not None and len(args.q0) != n:
                raise UsageError(f"--q0 has {len(args.q0)} numbers; the arm has {n} joints")
            Ts = args.ts
            if Ts is None:
                Ts = float(tuning.load_gains(args.gains)["params"]["Ts"]) if args.gains else 0.001
            result = ros2.run_fake_hardware(
                setup,
                Ts,
                args.steps or 3000,
                args.q0,
                args.clock,
                args.substeps,
                args.timeout,
                args.record,
                say,
            )
    except ImportError as exc:
        raise UsageError(str(exc)) from None
    except (TimeoutError, ValueError, OSError) as exc:
        raise UsageError(str(exc)) from None
    print(ros2.summary_text(result))
    return 0 if result["stopped"] in ("steps", "interrupted") else 1


def register(commands) -> None:
    p = commands.add_parser(
        "ros2",
        help="a controller as a ROS 2 node, and a fake-hardware arm",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("side", choices=("controller", "fake-hardware"), help="which node to run")
    p.add_argument("--gains", default=None, help="a gains file (default: the shipped proposed controller's)")
    p.add_argument("--urdf", default=None, type=Path, help="the arm's URDF (default: the Pelican)")
    p.add_argument("--tip", default=None, metavar="LINK", help="with --urdf: the chain's tip link")
    p.add_argument("--target", type=_numbers, default=None, help="controller: the step's q_d [rad]")
    p.add_argument("--q0", type=_numbers, default=None, help="fake-hardware: the start q [rad] (default 0)")
    p.add_argument(
        "--steps",
        type=int,
        default=0,
        help="periods to run (controller: 0 runs until Ctrl-C; fake-hardware: default 3000)",
    )
    p.add_argument(
        "--ts",
        type=_positive(float),
        default=None,
        help="fake-hardware: the period [s] (default: the gains file's Ts, or 0.001)",
    )
    p.add_argument(
        "--clock",
        choices=("lockstep", "wall"),
        default="lockstep",
        help="fake-hardware: wait for each command (lockstep) or step on a timer (wall)",
    )
    p.add_argument("--substeps", type=_positive(int), default=10, help="fake-hardware: RK4 steps a period")
    p.add_argument(
        "--timeout",
        type=_positive(float),
        default=10.0,
        help="the longest wait for the other side [s] (default 10)",
    )
    p.add_argument("--record", default=None, type=Path, help="fake-hardware: a CSV of every period")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(handler=run)
