"""`smedirl view DIR`: a replay page for a simulate/evaluate folder, a demo folder or a log.

smedirl view results/test [--port 8766] [--host 127.0.0.1]
"""

from __future__ import annotations

import argparse
import asyncio
from pathlib import Path

from smedirl.cli import example
from smedirl.cli.teleop import add_server_args


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `view` sub-command."""
    p = sub.add_parser(
        "view",
        help="replay runs in the browser (simulate/evaluate folder, demo folder, or a log)",
        description=__doc__,
        epilog=example("smedirl view runs/orca-backoff", "smedirl view my-demos/demo_000.npz --port 0"),
    )
    p.add_argument("target", type=Path, help="a simulate/evaluate output folder, a demo folder, or one .npz log")
    add_server_args(p, 8766)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Read the runs, then serve the replay page until Ctrl-C / SIGTERM."""
    from smedirl.web import require_aiohttp

    require_aiohttp()
    from smedirl.web.replay import find_runs
    from smedirl.web.server import serve
    from smedirl.web.viewer import ViewerServer

    runs = find_runs(args.target)
    print(f"smedirl view: {len(runs)} runs from {args.target}", flush=True)
    signum = asyncio.run(serve(ViewerServer(runs, str(args.target), args.host, args.port), "view"))
    return 128 + signum if signum else 0
