"""`smedirl bench TARGET`: speed figures printed by commands, never checked by timed tests."""

from __future__ import annotations

import argparse

from smedirl.cli import example

#: The benchmarks of `smedirl.bench.BENCHMARKS`, named here so that parsing imports no torch.
TARGETS = ("irl", "replan", "sim", "teleop")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `bench` sub-command."""
    p = sub.add_parser("bench", help="print speed figures (one thread)", epilog=example("smedirl bench sim"))
    p.add_argument("target", choices=TARGETS)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run one benchmark and print its figures."""
    import torch

    from smedirl.bench import BENCHMARKS, format_figures

    torch.set_num_threads(1)
    print(format_figures(BENCHMARKS[args.target]()))
    return 0
