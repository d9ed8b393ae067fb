"""The ``fuzzyarm`` command line (``fuzzyarm --help``)."""

from __future__ import annotations

import argparse
import importlib
import sys
from typing import Callable

# One module a subcommand, all of the same shape (fuzzyarm/commands/__init__.py).
COMMAND_MODULES = tuple(
    f"fuzzyarm.commands.{name}" for name in ("demo", "reproduce", "tune", "tune_all", "fis")
)


class UsageError(ValueError):
    """A user error found by a command (a bad file, an unwritable --out...): ``main`` prints it as
    ``fuzzyarm <command>: error: <message>`` on one line and returns 2, as argparse does."""


def progress_printer(command: str, quiet: bool = False) -> Callable[[str], None]:
    """``[command] message`` lines on stderr (stdout stays for results); silent when ``quiet``."""
    if quiet:
        return lambda message: None
    return lambda message: print(f"[{command}] {message}", file=sys.stderr, flush=True)


class _Parser(argparse.ArgumentParser):
    """argparse with user errors on one line (``fuzzyarm tune: error: ...``) and exit code 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="fuzzyarm", description=__doc__)
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    commands = parser.add_subparsers(dest="command")  # sub-parsers are _Parser too
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:  # a real missing dependency inside the module
                raise
            continue
        module.register(commands)
    return parser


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
        except UsageError as exc:
            print(f"fuzzyarm {args.command}: error: {exc}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:  # Ctrl-C: the C++ loops stop within a second; outputs stay atomic
            print(f"fuzzyarm {args.command}: interrupted", file=sys.stderr)
            return 130
    parser.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())
