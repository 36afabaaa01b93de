"""The `smedirl` command line: parse, call the library, write into an output folder.

Each sub-command lives in its own module with a `register(subparsers)` function that adds
its parser and sets `func`; `main` dispatches to it.
"""

from __future__ import annotations

import argparse
import importlib
import sys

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


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; returns the process exit code."""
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
