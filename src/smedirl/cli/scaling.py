"""`smedirl scaling`: the data-scaling curve, the whole study once per number of demonstrations.

    smedirl scaling --out DIR --sizes 15,30,60,120 [--features paper|improved] [--train-seeds 3]

Each size draws that many distinct random configurations (`--demo-episodes random`, never a
val or test episode), records the expert on them and trains, selects on val and evaluates on
the reported suite exactly as `reproduce` does. Writes DIR/scaling.csv, DIR/scaling.md and
DIR/scaling.png beside one folder per size.
"""

from __future__ import annotations

import argparse
import csv
from dataclasses import replace
from pathlib import Path

from smedirl.cli.common import add_recipe_args, recipe
from smedirl.errors import InputError
from smedirl.io_utils import staged_output
from smedirl.study import StudyConfig, run_scaling


def _sizes(text: str) -> tuple[int, ...]:
    try:
        sizes = tuple(int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers like 15,30,60, got {text!r}") from None
    return sizes


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `scaling` sub-command."""
    d = StudyConfig()
    p = sub.add_parser("scaling", help="the data-scaling study (one study per demo count)")
    p.add_argument("--out", required=True, type=Path)
    p.add_argument("--sizes", type=_sizes, default=(15, 30, 60, 120))
    p.add_argument("--methods", default="s-medirl", help="comma-separated, default s-medirl")
    p.add_argument("--demo-episodes", default="random")
    p.add_argument("--train-seeds", type=int, default=len(d.train_seeds))
    p.add_argument("--epochs", type=int, default=d.epochs)
    add_recipe_args(p)
    p.add_argument("--runs", type=int, default=d.runs)
    p.add_argument("--episodes", default=d.episodes)
    p.add_argument("--val-episodes", default=d.val_episodes)
    p.add_argument("--seed", type=int, default=d.seed)
    p.add_argument("--workers", type=int, default=None)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run every size, then write the table and the curve."""
    if min(args.sizes) < 1 or args.train_seeds < 1 or args.epochs < 1:
        raise InputError(None, "arguments", "--sizes, --train-seeds and --epochs must be >= 1")
    cfg = replace(StudyConfig(), seed=args.seed, demo_episodes=args.demo_episodes,
                  **recipe(args),
                  methods=tuple(args.methods.split(",")), train_seeds=tuple(range(args.train_seeds)),
                  epochs=args.epochs, runs=args.runs, episodes=args.episodes,
                  val_episodes=args.val_episodes, workers=args.workers)
    with staged_output(args.out) as tmp:
        rows = run_scaling(tmp, args.sizes, cfg)
        with open(tmp / "scaling.csv", "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        lines = ["| demos | model | val success | test success | test collisions | test contact | "
                 "test min distance (m) | test intrusion |", "|---|---|---|---|---|---|---|---|"]
        lines += [f"| {r['demos']} | {r['model']} | {100 * r['val_success']:.0f} % | "
                  f"{100 * r['test_success']:.0f} % | {r['test_collisions']} | {100 * r['test_contact']:.0f} % | "
                  f"{r['test_min_distance']:.2f} | {100 * r['test_intrusion']:.1f} % |" for r in rows]
        (tmp / "scaling.md").write_text("\n".join(lines) + "\n")
        from smedirl.viz.figures import plot_scaling

        plot_scaling(rows, tmp / "scaling.png")
    print((args.out / "scaling.md").read_text(), end="")
    return 0
