"""The ``fuzzyarm`` command line (``fuzzyarm --help``)."""
from __future__ import annotations

import argparse
import importlib
import sys

# Modules that add a subcommand: each has register(commands) -> None, where commands is the
# argparse sub-parsers object; the parser it adds sets `handler` (args -> exit code).
COMMAND_MODULES = ("fuzzyarm.reproduce", "fuzzyarm.tuning_cli", "fuzzyarm.gains")


class _Parser(argparse.ArgumentParser):
    """argparse with user errors on one line (``fuzzyarm tune: error: ...``) and exit code 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="fuzzyarm", description=__doc__)
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    commands = parser.add_subparsers(dest="command")
    demo = commands.add_parser("demo", help="print the Pelican's M, N, G at a fixed state",
                               description=_demo.__doc__)
    demo.set_defaults(handler=_demo)
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:  # a real missing dependency inside the module
                raise
            continue
        module.register(commands)
    return parser


# The demo state: shoulder 0.5 rad and elbow 1.0 rad from hanging straight down, moving at
# (1.0, -0.5) rad/s.
DEMO_Q = (0.5, 1.0)
DEMO_QD = (1.0, -0.5)


def _demo(args: argparse.Namespace) -> int:
    """Print the Pelican arm's inertia matrix M(q), nonlinear term N(q, qd) (eq. 1) and gravity
    torque G(q) (eq. 2) at q = (0.5, 1.0) rad, qd = (1.0, -0.5) rad/s (closed form, Kelly et al. 2005)."""
    import numpy as np

    from . import models

    arm = models.pelican()
    q, qd = np.array(DEMO_Q), np.array(DEMO_QD)
    with np.printoptions(precision=6, suppress=True):
        print("Pelican two-link arm (Kelly, Santibanez, Loria 2005), closed form of eq. 2")
        print(f"q  = {q} rad (0 = hanging down), qd = {qd} rad/s")
        print(f"M(q) [kg m^2] =\n{arm.mass_matrix(q)}")
        print(f"N(q, qd) [N m] = {arm.nonlinear_effects(q, qd)}")
        print(f"G(q) [N m] = {arm.gravity(q)}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.version:
        from . import __version__

        print(__version__)
        return 0
    if getattr(args, "handler", None) is not None:
        try:
            return args.handler(args)
        except KeyboardInterrupt:  # Ctrl-C: the C++ loops stop within a second; outputs stay atomic
            print(f"fuzzyarm {args.command}: interrupted", file=sys.stderr)
            return 130
    parser.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())
