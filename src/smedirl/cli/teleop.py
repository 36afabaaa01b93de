"""`smedirl teleop`: a person drives the robot in the browser to record demonstrations.

smedirl teleop --scene doorway --episodes train --out DEMOS [--count 15] [--speed 0.5] [--resume]
"""

from __future__ import annotations

import argparse
import asyncio
from pathlib import Path

from smedirl.cli import example
from smedirl.cli.common import load_world
from smedirl.cli.config_flags import add_config_flags, bounded
from smedirl.sim import SimConfig


def add_server_args(p: argparse.ArgumentParser, port: int) -> None:
    """--host (127.0.0.1: this machine only) and --port (default `port`)."""
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default: this machine only)")
    p.add_argument("--port", type=bounded(int, "[0, 65535]"), default=port, help="0: any free port")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `teleop` sub-command."""
    p = sub.add_parser(
        "teleop",
        help="drive the robot in the browser to record demonstrations",
        description=__doc__,
        epilog=example(
            "smedirl teleop --episodes train --count 15 --out my-demos", "smedirl teleop --out my-demos --resume"
        ),
    )
    p.add_argument("--scene", default="doorway", help="shipped scene name or scene file")
    p.add_argument("--episodes", default="train", help="shipped suite or suite file")
    p.add_argument("--out", type=Path, required=True, help="demo folder (logs + manifest.json)")
    p.add_argument(
        "--count", type=bounded(int, "[1, 100000]"), default=None, help="demonstrations (default: one per episode)"
    )
    p.add_argument("--seed", type=bounded(int, "[0, 4294967295]"), default=0, help="seeds each run's jitter")
    p.add_argument("--speed", type=bounded(float, "(0, 10]"), default=1.0, help="simulated s per second (0.5: half)")
    p.add_argument("--resume", action="store_true", help="continue a demo folder, skipping accepted episodes")
    p.add_argument("--overwrite", action="store_true", help="write into a non-empty folder smedirl did not write")
    add_server_args(p, 8765)
    add_config_flags(p, SimConfig())
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Serve the teleop page until Ctrl-C / SIGTERM; every accepted demonstration is on disk."""
    from smedirl.web import require_aiohttp

    require_aiohttp()
    from smedirl.web.server import serve
    from smedirl.web.session import DemoFolder, TeleopSession
    from smedirl.web.teleop import TeleopServer

    scene, episodes, config = load_world(args)
    folder = DemoFolder(args.out, scene, args.resume, args.overwrite)
    session = TeleopSession(scene, episodes, folder, args.count or len(episodes), args.seed, config)
    signum = asyncio.run(serve(TeleopServer(session, args.speed, args.host, args.port), "teleop"))
    print(f"smedirl teleop: stopped; {len(folder.demos)} demonstrations in {args.out}", flush=True)
    return 128 + signum if signum else 0
