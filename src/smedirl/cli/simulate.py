"""`smedirl simulate` and `smedirl evaluate`: run policies on a suite, write metrics and logs.

DIR/metrics.csv holds one row per run, DIR/humans.csv one row per human of each run (see
docs/metrics.md), beside summary.json, summary.md and logs/.

`evaluate` also draws the paper's figures into DIR/figures: success rate per episode, robot
and human time on the conflict episodes, a time-lapse of one conflict episode for every policy
side by side, and one animation per policy.
"""

from __future__ import annotations

import argparse

from smedirl.cli import example
from smedirl.cli.common import POLICY_HELP, add_out_args, add_world_args, backend, load_world, staged
from smedirl.errors import InputError
from smedirl.evaluation import evaluate


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `simulate` and `evaluate` sub-commands."""
    for name, helptext, extra in (
        ("simulate", "simulate policies on episodes; write metrics and logs", ""),
        ("evaluate", "simulate, then draw the paper's figures", " --policy irl-sample:runs/s-medirl?horizon=20"),
    ):
        p = sub.add_parser(
            name,
            help=helptext,
            description=__doc__,
            epilog=example(
                f"smedirl {name} --policy orca --policy orca-backoff{extra} --episodes test --out runs/{name}"
            ),
        )
        add_world_args(p)
        p.add_argument(
            "--policy",
            action="append",
            required=True,
            help=POLICY_HELP + " (repeatable)",
        )
        add_out_args(p)
        p.set_defaults(func=run, figures=name == "evaluate")


def run(args: argparse.Namespace) -> int:
    """Validate every input first, then simulate into a staged folder."""
    if args.runs < 1:
        raise InputError(None, "--runs", "must be at least 1")
    scene, episodes, config = load_world(args)
    with staged(args, "evaluate" if args.figures else "simulate") as tmp:
        metrics = evaluate(
            scene, episodes, args.policy, args.runs, args.seed, tmp, config, args.workers, backend=backend(args)
        )
        if args.figures:
            from smedirl.viz.figures import draw_evaluation_figures

            draw_evaluation_figures(tmp, scene, episodes, args.policy, metrics, config.timeout)
    print((args.out / "summary.md").read_text(), end="")
    print(f"wrote {args.out}/metrics.csv, humans.csv, summary.json, summary.md and logs/")
    return 0
