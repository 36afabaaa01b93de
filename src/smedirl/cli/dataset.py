"""`smedirl dataset` (build the training samples once, cached) and `smedirl show-sample`."""

from __future__ import annotations

import argparse
from pathlib import Path

from smedirl.cli import example
from smedirl.cli.config_flags import add_config_flags, bounded, config_from_args
from smedirl.dataset import DatasetOptions, build_dataset


def register(sub: argparse._SubParsersAction) -> None:
    """Add `dataset` and `show-sample`."""
    p = sub.add_parser(
        "dataset",
        help="build the IRL samples from demo folders (cached)",
        epilog=example("smedirl dataset --demos doorway_demos --demos hallway_demos --features social --out data"),
    )
    p.add_argument(
        "--demos",
        type=Path,
        action="append",
        required=True,
        help="demo folder (`smedirl demos`); repeat it to train on several (e.g. one per scene)",
    )
    p.add_argument("--out", type=Path, required=True, help="dataset folder (rebuilt only when its inputs changed)")
    add_config_flags(p, DatasetOptions())
    p.set_defaults(func=run_dataset)
    s = sub.add_parser(
        "show-sample",
        help="draw one sample's channels and target path",
        epilog=example("smedirl show-sample data --index 40 --out sample.png"),
    )
    s.add_argument("data", type=Path, help="dataset folder")
    s.add_argument("--index", type=bounded(int, "[0, 100000000]"), default=0, help="the sample")
    s.add_argument("--out", type=Path, required=True, help="output image (.png)")
    s.set_defaults(func=run_show)


def run_dataset(args: argparse.Namespace) -> int:
    """Build (or confirm) the dataset."""
    built = build_dataset(args.demos, args.out, config_from_args(args, DatasetOptions()))
    print(f"{'built' if built else 'up to date:'} {args.out}")
    return 0


def run_show(args: argparse.Namespace) -> int:
    """Plot one sample."""
    from smedirl.irl.data import read_dataset
    from smedirl.viz.samples import plot_sample

    plot_sample(read_dataset(args.data), args.index, args.out)
    print(f"wrote {args.out}")
    return 0
