"""`smedirl bench TARGET`: speed figures printed by commands, never checked by timed tests."""

from __future__ import annotations

import argparse
import importlib

import torch

#: bench target -> "module:function" returning {figure name: value}; each runs on one thread.
TARGETS = {
    "sim": "smedirl.sim.bench:bench_sim",
    "replan": "smedirl.agents.bench:bench_replan",
    "irl": "smedirl.irl.bench:bench_irl",
}


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `bench` sub-command."""
    p = sub.add_parser("bench", help="print speed figures (one thread)")
    p.add_argument("target", choices=sorted(TARGETS))
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run one benchmark and print its figures."""
    torch.set_num_threads(1)
    module, func = TARGETS[args.target].split(":")
    figures = getattr(importlib.import_module(module), func)()
    width = max(len(k) for k in figures)
    for name, value in figures.items():
        shown = (f"{value:,.0f}" if abs(value) >= 1e4 else f"{value:.4g}") if isinstance(value, float) else str(value)
        print(f"{name:<{width}}  {shown}")
    return 0
