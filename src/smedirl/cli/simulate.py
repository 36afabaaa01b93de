"""`smedirl simulate` and `smedirl evaluate`: run policies on a suite, write metrics and logs.

`evaluate` also draws the paper's figures into DIR/figures: success rate per episode, robot
and human time on the conflict episodes, a time-lapse of one conflict episode for every policy
side by side, and one animation per policy.
"""

from __future__ import annotations

import argparse

from smedirl.cli.common import add_out_args, add_world_args, load_world, staged
from smedirl.errors import InputError
from smedirl.evaluation import evaluate


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `simulate` and `evaluate` sub-commands."""
    for name, helptext in (
        ("simulate", "simulate policies on episodes; write metrics and logs"),
        ("evaluate", "simulate, then draw the paper's figures"),
    ):
        p = sub.add_parser(name, help=helptext)
        add_world_args(p)
        p.add_argument(
            "--policy",
            action="append",
            required=True,
            help="policy spec (repeatable): orca, orca-backoff, expert, irl:RUN, ...",
        )
        add_out_args(p)
        p.set_defaults(func=run, figures=name == "evaluate")


def run(args: argparse.Namespace) -> int:
    """Validate every input first, then simulate into a staged folder."""
    if args.runs < 1:
        raise InputError(None, "--runs", "must be at least 1")
    scene, episodes, config = load_world(args)
    with staged(args, "evaluate" if args.figures else "simulate") as tmp:
        metrics = evaluate(scene, episodes, args.policy, args.runs, args.seed, tmp, config, args.workers)
        if args.figures:
            from smedirl.viz.figures import draw_evaluation_figures

            draw_evaluation_figures(tmp, scene, episodes, args.policy, metrics, config.timeout)
    print((args.out / "summary.md").read_text(), end="")
    print(f"wrote {args.out}/metrics.csv, summary.json, summary.md and logs/")
    return 0
