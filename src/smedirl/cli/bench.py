"""`smedirl bench TARGET`: speed figures printed by commands, never checked by timed tests."""

from __future__ import annotations

import argparse

from smedirl.cli import example
from smedirl.cli.config_flags import bounded
from smedirl.episodes import MAX_HUMANS
from smedirl.errors import InputError

#: The benchmarks of `smedirl.bench.BENCHMARKS`, named here so that parsing imports no torch.
TARGETS = ("expert", "irl", "replan", "sim", "teleop")
#: The benchmarks that take --humans.
HUMANS = ("sim", "expert", "replan")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `bench` sub-command."""
    p = sub.add_parser("bench", help="print speed figures (one thread)", epilog=example("smedirl bench sim --humans 4"))
    p.add_argument("target", choices=TARGETS)
    p.add_argument(
        "--humans",
        type=bounded(int, f"[1, {MAX_HUMANS}]"),
        default=1,
        metavar="N",
        help="humans per episode of the sim, expert and replan benchmarks (default 1: doorway's test suite; "
        "more: episodes drawn from a fixed seed)",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run one benchmark and print its figures."""
    if args.humans != 1 and args.target not in HUMANS:
        raise InputError(None, "--humans", f"only the sim, expert and replan benchmarks take it, not {args.target}")
    import torch

    from smedirl.bench import BENCHMARKS, format_figures

    torch.set_num_threads(1)
    options = {"humans": args.humans} if args.target in HUMANS else {}
    print(format_figures(BENCHMARKS[args.target](**options)))
    return 0
