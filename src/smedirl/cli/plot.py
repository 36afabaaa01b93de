"""`smedirl plot reward`: the reward map of one dataset frame, or of two models side by side.

    smedirl plot reward --checkpoint RUN [--checkpoint RUN2] --data DATA --index K --out FILE.png

Two checkpoints give the paper's "reward with / without smoothing" figure; see
`smedirl.viz.rewards` for the panels.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from smedirl.cli import example


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `plot` sub-command and its `reward` figure."""
    p = sub.add_parser(
        "plot",
        help="figures of trained reward models",
        epilog=example("smedirl plot reward --checkpoint runs/s-medirl --data data --index 0 --out reward.png"),
    )
    kinds = p.add_subparsers(dest="figure", required=True)
    r = kinds.add_parser(
        "reward",
        help="the reward map of one frame (two models: side by side)",
        description=__doc__,
        epilog=example(
            "smedirl plot reward --checkpoint runs/s-medirl --checkpoint runs/medirl --data data --index 0 --out reward.png"
        ),
    )
    r.add_argument(
        "--checkpoint",
        action="append",
        required=True,
        type=Path,
        help="run directory (give twice to compare two models)",
    )
    r.add_argument("--data", required=True, type=Path, help="dataset directory")
    r.add_argument("--index", required=True, type=int, help="frame index in the dataset")
    r.add_argument("--out", required=True, type=Path, help="output PNG")
    r.set_defaults(func=run_reward)


def run_reward(args: argparse.Namespace) -> int:
    """Write the figure to --out."""
    from smedirl.irl.data import read_dataset
    from smedirl.viz.rewards import plot_reward_maps

    plot_reward_maps(read_dataset(args.data), args.index, args.checkpoint, args.out)
    print(f"wrote {args.out} (frame {args.index}, {len(args.checkpoint)} model(s))")
    return 0
