"""`smedirl bench TARGET`: speed figures printed by commands, never checked by timed tests."""

from __future__ import annotations

import argparse

import torch

from smedirl.bench import BENCHMARKS, format_figures


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `bench` sub-command."""
    p = sub.add_parser("bench", help="print speed figures (one thread)")
    p.add_argument("target", choices=sorted(BENCHMARKS))
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run one benchmark and print its figures."""
    torch.set_num_threads(1)
    print(format_figures(BENCHMARKS[args.target]()))
    return 0
