"""`smedirl export`: trajectory logs as an MCAP file (Foxglove) or a rosbag2 folder (ROS 2).

    smedirl export PATH --to mcap|rosbag2 --out FILE [--overwrite]

PATH is one log (.npz), a simulate / evaluate folder or a demo folder; every run goes into
the one output, under its own topic namespace, with topics and a frame per agent: `robot`,
`human0`, `human1`, ... (docs/formats.md, "Export: MCAP and rosbag2").
Needs the `export` extra: pip install 'smedirl[export]'.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from smedirl.cli import example
from smedirl.export import FORMATS


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `export` sub-command."""
    p = sub.add_parser(
        "export",
        help="write logs as MCAP (Foxglove) or rosbag2 (ROS 2)",
        description=__doc__,
        epilog=example(
            "smedirl export out/eval --to mcap --out eval.mcap",
            "smedirl export out/eval/logs/orca/test-01_run0.npz --to rosbag2 --out test-01_bag",
        ),
    )
    p.add_argument("path", type=Path, help="a trajectory log, or a simulate / evaluate / demos folder")
    p.add_argument(
        "--to",
        required=True,
        choices=list(FORMATS),
        help="output format: " + "; ".join(f"{k}: {v}" for k, v in FORMATS.items()),
    )
    p.add_argument("--out", required=True, type=Path, help="the .mcap file or the rosbag2 folder to write")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out (a file, or a rosbag2 folder)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Export, then say what was written."""
    from smedirl.export import export_logs

    count = export_logs(args.path, args.to, args.out, overwrite=args.overwrite)
    print(f"wrote {args.out} ({args.to}, {count} run{'s' * (count != 1)})")
    return 0
