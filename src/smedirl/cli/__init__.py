"""The `smedirl` command line: parse, call the library, write into an output folder.

Each sub-command lives in its own module with a `register(subparsers)` function that adds
its parser and sets `func`; `main` dispatches to it. Ctrl-C and SIGTERM unwind the command
(staging removed, locks released, finished results kept) and exit 130 / 143 with one line.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
import threading

from smedirl.errors import SmedirlError

#: Modules under smedirl.cli that each add one or more sub-commands.
COMMAND_MODULES = [
    "simulate",
    "episodes",
    "demos",
    "dataset",
    "render",
    "train",
    "bench",
    "reproduce",
    "scaling",
    "plot",
    "diagnose",
]


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors: "smedirl train: error: argument --lr: ..." and exit 2."""

    def error(self, message: str):
        """Print the message (and where to find the usage) on one line, exit 2."""
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser with every registered sub-command."""
    parser = Parser(prog="smedirl", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMAND_MODULES:
        importlib.import_module(f"smedirl.cli.{name}").register(sub)
    return parser


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived: raised by the handler so that every `finally` block unwinds."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


_SIGNALS = (signal.SIGINT, signal.SIGTERM)


def _interrupt(signum: int, frame: object) -> None:
    for sig in _SIGNALS:  # one unwind: a second signal does not cut the clean-up short
        signal.signal(sig, signal.SIG_IGN)
    raise Interrupted(signum)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; returns the process exit code (128 + the signal's
    number when interrupted)."""
    in_main_thread = threading.current_thread() is threading.main_thread()
    previous = {sig: signal.signal(sig, _interrupt) for sig in _SIGNALS} if in_main_thread else {}
    try:
        return _run(argv)
    except (Interrupted, KeyboardInterrupt) as stop:
        print("smedirl: interrupted", file=sys.stderr)
        return 128 + getattr(stop, "signum", signal.SIGINT)
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _run(argv: list[str] | None) -> int:
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as done:  # --help, or a bad argument already reported
        return int(done.code or 0)
    try:
        return int(args.func(args) or 0)
    except SmedirlError as err:
        print(f"smedirl: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
