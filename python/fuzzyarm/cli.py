"""The ``fuzzyarm`` command line (``fuzzyarm --help``)."""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import threading
import time
from typing import Callable, TextIO

# One module a subcommand, all of the same shape (fuzzyarm/commands/__init__.py).
COMMAND_MODULES = tuple(
    f"fuzzyarm.commands.{name}"
    for name in ("demo", "reproduce", "tune", "tune_all", "fis", "realtime", "ros2")
)


class UsageError(ValueError):
    """A user error found by a command (a bad file, an unwritable --out...): ``main`` prints it as
    ``fuzzyarm <command>: error: <message>`` on one line and returns 2, as argparse does."""


def progress_printer(command: str, quiet: bool = False) -> Callable[[str], None]:
    """``[command] message`` lines on stderr (stdout stays for results); silent when ``quiet``."""
    if quiet:
        return lambda message: None
    return lambda message: print(f"[{command}] {message}", file=sys.stderr, flush=True)


def _clock_text(seconds: float) -> str:
    seconds = int(round(seconds))
    hours, rest = divmod(seconds, 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"


class Progress:
    """Progress of a loop of known length ("k of n") on stderr, for the long commands.

    On a terminal: one line redrawn in place (``\\r``) at most 10 times a second, with the count,
    the percentage, the rate per second and the time left. Otherwise (a log file, a pipe): plain
    lines, so logs stay short: the first update, then one a 10 % step (or a minute without one),
    never closer than 2 s apart, and the last. ``quiet``: nothing at all. :meth:`message` prints
    a plain ``[command] text`` line between updates; :meth:`close` (or ``with``) ends the line.
    """

    REDRAW_SECONDS = 0.1  # terminal
    LINE_GAP_SECONDS = 2.0  # log
    QUIET_LOG_SECONDS = 60.0  # log: a line even without a new 10 % step, to show it is alive

    def __init__(
        self,
        command: str,
        total: int,
        unit: str,
        quiet: bool = False,
        stream: TextIO | None = None,
        clock: Callable[[], float] = time.monotonic,
    ):
        self.command, self.total, self.unit, self.quiet = command, max(0, int(total)), unit, quiet
        self.stream = sys.stderr if stream is None else stream
        self.clock = clock
        isatty = getattr(self.stream, "isatty", None)
        self.terminal = bool(isatty and isatty())
        self.started = clock()
        self.done, self.detail = 0, ""
        self._shown_at: float | None = None
        self._shown_step = -1  # the 10 % step of the last line shown
        self._shown_final = False
        self._pending = False  # an update not shown yet
        self._on_screen = 0  # characters of the terminal line drawn

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def update(self, done: int, detail: str = "", total: int | None = None) -> None:
        """``done`` of ``total`` (the one given at creation unless the loop tells it here)."""
        if self.quiet:
            return
        if total is not None:
            self.total = max(0, int(total))
        self.done, self.detail = done, detail
        now = self.clock()
        final = done >= self.total
        since = None if self._shown_at is None else now - self._shown_at
        if final and not self._shown_final:
            show = True
        elif self.terminal:
            show = since is None or since >= self.REDRAW_SECONDS
        else:
            step = self._step()
            show = since is None or (
                since >= self.LINE_GAP_SECONDS
                and (step > self._shown_step or since >= self.QUIET_LOG_SECONDS)
            )
        if show:
            self._show(now)
        else:
            self._pending = True

    def message(self, text: str) -> None:
        """A plain ``[command] text`` line; on a terminal the progress line is kept if complete,
        else wiped (it is drawn again at the next update)."""
        if self.quiet:
            return
        if self.terminal and self._on_screen:
            keep = self._shown_final
            self.stream.write("\n" if keep else "\r" + " " * self._on_screen + "\r")
            self._on_screen = 0
        print(f"[{self.command}] {text}", file=self.stream, flush=True)

    def close(self) -> None:
        if self.quiet:
            return
        if self._pending:
            self._show(self.clock())
        if self.terminal and self._on_screen:
            self.stream.write("\n")
            self.stream.flush()
            self._on_screen = 0

    def _step(self) -> int:
        return 10 if self.total == 0 else min(10, 10 * self.done // self.total)

    def text(self, now: float) -> str:
        elapsed = max(0.0, now - self.started)
        pct = 100 if self.total == 0 else min(100, 100 * self.done // self.total)
        parts = [f"[{self.command}] {self.done}/{self.total} {self.unit} ({pct}%)"]
        rate = self.done / elapsed if self.done > 0 and elapsed > 0 else None
        if rate is not None:
            parts.append(f"{rate:.3g} {self.unit}/s")
        if self.done >= self.total:
            parts.append(f"{_clock_text(elapsed)} elapsed")
        else:
            parts.append("ETA " + ("--" if rate is None else _clock_text((self.total - self.done) / rate)))
        line = ", ".join(parts)
        return f"{line}; {self.detail}" if self.detail else line

    def _show(self, now: float) -> None:
        line = self.text(now)
        if self.terminal:
            line = line[: max(20, self._columns() - 1)]  # a wrapped line cannot be redrawn with \r
            pad = " " * max(0, self._on_screen - len(line))
            self.stream.write("\r" + line + pad)
            self.stream.flush()
            self._on_screen = len(line)
        else:
            print(line, file=self.stream, flush=True)
        self._shown_at, self._shown_step, self._pending = now, self._step(), False
        self._shown_final = self.done >= self.total

    def _columns(self) -> int:
        try:
            return os.get_terminal_size(self.stream.fileno()).columns or 80  # 0: a pty of unknown size
        except (AttributeError, OSError, ValueError):
            return 80


def int_at_least(minimum: int) -> Callable[[str], int]:
    """An argparse type: an integer >= minimum."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be >= {minimum}, got {value}")
        return value

    parse.__name__ = f"integer >= {minimum}"
    return parse


def choices_text(choices) -> str:
    """Choices for a help text, quoted when one holds a comma or a space."""
    quote = any(("," in c or " " in c) for c in choices)
    return ", ".join(repr(c) if quote else c for c in choices)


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


# Commands running on this thread: `tune-all` runs `tune` through main, and Ctrl-C must reach
# the outer one (exit 130) instead of ending as the inner one's failure.
_running = threading.local()


def main(argv: list[str] | None = None) -> int:
    """Runs one command; returns its exit code (argparse's own exits too: 0 for --help, 2 for an
    error), so a caller in process (``gains.tune_all``, tests) gets a code, never SystemExit."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    if args.version:
        from . import __version__

        print(__version__)
        return 0
    if getattr(args, "handler", None) is not None:
        depth = getattr(_running, "depth", 0)
        _running.depth = depth + 1
        try:
            return args.handler(args)
        except UsageError as exc:
            print(f"fuzzyarm {args.command}: error: {exc}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:  # Ctrl-C: the C++ loops stop within a second; outputs stay atomic
            if depth:
                raise
            print(f"fuzzyarm {args.command}: interrupted", file=sys.stderr)
            return 130
        finally:
            _running.depth = depth
    parser.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())
