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
COMMAND_MODULES = ["simulate", "episodes", "demos", "dataset", "render", "train", "bench", "reproduce", "scaling",
                   "plot", "diagnose"]


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser with every registered sub-command."""
    parser = argparse.ArgumentParser(prog="smedirl", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMAND_MODULES:
        importlib.import_module(f"smedirl.cli.{name}").register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; returns the process exit code."""
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except SmedirlError as err:
        print(f"smedirl: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
