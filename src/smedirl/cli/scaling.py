"""`smedirl scaling`: the data-scaling curve, the whole study once per number of demonstrations.

    smedirl scaling --out DIR --sizes 15,30,60,120 [--features paper|social] [--train-seeds 3]

Each size draws that many distinct random configurations (`--demo-episodes random`, never a
val or test episode), records the expert on them and trains, selects a checkpoint and evaluates on
the reported suite exactly as `reproduce` does; every other `StudyConfig` setting is a flag as
in `reproduce`. Writes DIR/scaling.csv, DIR/scaling.md and DIR/scaling.png beside one folder
per size.
"""

from __future__ import annotations

import argparse
from dataclasses import replace

from smedirl.cli import example
from smedirl.cli.common import add_backend_args, add_out_args, backend, staged
from smedirl.cli.config_flags import add_config_flags, bounded
from smedirl.cli.reproduce import add_study_config_arg, study_config
from smedirl.io_utils import atomic_write_text, write_csv
from smedirl.report import scaling_table
from smedirl.study import STUDY_FLAGS_SKIP, StudyConfig, run_scaling

#: What the scaling study changes in the study's defaults: only S-MEDIRL, random demo episodes.
SCALING_BASE = replace(StudyConfig(), methods=("s-medirl",), demo_episodes="random")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `scaling` sub-command."""
    p = sub.add_parser(
        "scaling",
        help="the data-scaling study (one study per demo count)",
        description=__doc__,
        epilog=example("smedirl scaling --sizes 15,30,60 --train-seeds 1 --out scaling"),
    )
    add_out_args(p)
    p.add_argument(
        "--sizes",
        type=bounded(int, "[1, 100000]", many=True),
        default=(15, 30, 60, 120),
        metavar="INT,...",
        help="demonstration counts, one study each (default 15,30,60,120)",
    )
    add_backend_args(p)
    add_study_config_arg(p)
    add_config_flags(p, SCALING_BASE, skip=(*STUDY_FLAGS_SKIP, "demos"))
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run every size, then write the table and the curve."""
    cfg = study_config(args, SCALING_BASE)
    with staged(args, "scaling") as tmp:
        rows = run_scaling(tmp, args.sizes, cfg, backend=backend(args))
        write_csv(tmp / "scaling.csv", rows)
        atomic_write_text(tmp / "scaling.md", scaling_table(rows))
        from smedirl.viz.figures import plot_scaling

        plot_scaling(rows, tmp / "scaling.png")
    print((args.out / "scaling.md").read_text(), end="")
    return 0
