"""`smedirl simulate`: run policies on a suite and write metrics, summaries and logs."""

from __future__ import annotations

import argparse
from pathlib import Path

from smedirl.agents import make_policy
from smedirl.cli.common import add_world_args, load_world
from smedirl.errors import InputError
from smedirl.evaluation import evaluate
from smedirl.io_utils import staged_output


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `simulate` sub-command."""
    p = sub.add_parser("simulate", help="simulate policies on episodes; write metrics and logs")
    add_world_args(p)
    p.add_argument("--policy", action="append", required=True,
                   help="policy spec (repeatable): orca, orca-backoff, ...")
    p.add_argument("--out", required=True, type=Path)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Validate every input first, then simulate into a staged folder."""
    if args.runs < 1:
        raise InputError(None, "--runs", "must be at least 1")
    scene, episodes, config = load_world(args)
    for spec in args.policy:
        make_policy(spec)
    with staged_output(args.out) as tmp:
        evaluate(scene, episodes, args.policy, args.runs, args.seed, tmp, config, args.workers)
    print((args.out / "summary.md").read_text(), end="")
    print(f"wrote {args.out}/metrics.csv, summary.json, summary.md and logs/")
    return 0
