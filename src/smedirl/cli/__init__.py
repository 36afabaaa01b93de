"""The `smedirl` command line: parse, call the library, write into an output folder.

Each sub-command lives in its own module with a `register(subparsers)` function that adds
its parser and sets `func`; `main` dispatches to it. Ctrl-C and SIGTERM unwind the command
(staging removed, locks released, finished results kept) and exit 130 / 143 with one line.
Every command's help shows its defaults and an example. Parsing imports no torch, Matplotlib
or Gymnasium: the commands import those when they run.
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
    "study",
    "plot",
    "diagnose",
    "tune",
    "export",
    "teleop",
    "view",
]


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors: "smedirl train: error: argument --lr: ..." and exit 2."""

    def error(self, message: str):
        """Print the message (and where to find the usage) on one line, exit 2."""
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """Help that shows each option's default and keeps the description's and epilog's lines."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        """The help with "(default: ...)" added, unless it already says what the default is or
        the option is required."""
        if action.required or (action.help and "default" in action.help):
            return action.help
        return super()._get_help_string(action)


class _Version(argparse.Action):
    """--version: the installed distribution's version (`importlib.metadata`, read only when asked)."""

    def __init__(self, option_strings: list[str], dest: str, help: str | None = None):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        """Print "smedirl X.Y.Z" and exit 0."""
        import importlib.metadata

        print(f"{parser.prog} {importlib.metadata.version('smedirl')}")
        parser.exit(0)


def example(*commands: str) -> str:
    """A help epilog showing `commands`, one per line."""
    return "example:\n" + "".join(f"  {c}\n" for c in commands)


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser with every registered sub-command."""
    parser = Parser(
        prog="smedirl",
        description=__doc__.splitlines()[0],
        epilog=example("smedirl simulate --policy orca-backoff --episodes test --out runs/orca-backoff"),
    )
    parser.add_argument("--version", action=_Version, help="print the installed version and exit")
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMAND_MODULES:
        importlib.import_module(f"smedirl.cli.{name}").register(sub)
    _use_formatter(parser)
    return parser


def _use_formatter(parser: argparse.ArgumentParser) -> None:
    """`HelpFormatter` for `parser` and every sub-command's parser below it."""
    parser.formatter_class = HelpFormatter
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child in set(action.choices.values()):
                _use_formatter(child)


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
