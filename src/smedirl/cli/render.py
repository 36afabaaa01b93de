"""`smedirl render LOG --out FILE.gif`: animate one trajectory log (.gif, or .mp4 with ffmpeg).

The scene comes from the log: the scene file it was run on (`meta.scene.source`) when that
file still exists, else the shipped scene of that name (`meta.scene.name`); `--scene`
overrides both.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from smedirl.cli import example
from smedirl.cli.config_flags import bounded
from smedirl.errors import InputError
from smedirl.scene import Scene, load_scene
from smedirl.sim import TrajectoryLog, load_log

#: Without --stride, the stride is chosen so that an animation has at most this many frames.
MAX_AUTO_FRAMES = 400


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `render` sub-command."""
    p = sub.add_parser(
        "render",
        help="animate a trajectory log into a .gif (or .mp4 with smedirl[mp4])",
        description=__doc__,
        epilog=example("smedirl render runs/simulate/logs/orca/test-01_run0.npz --out orca.gif"),
    )
    p.add_argument("log", type=Path, help="trajectory log (.npz) written by `smedirl simulate`")
    p.add_argument("--out", type=Path, required=True, help="output animation (.gif or .mp4)")
    p.add_argument(
        "--fps", type=bounded(int, "[1, 100]"), default=10, help="frames per second (default 10: real time at stride 1)"
    )
    p.add_argument(
        "--stride",
        type=bounded(int, "[1, 100000]"),
        default=None,
        help=f"show every K-th step (default: 1, or enough to keep at most {MAX_AUTO_FRAMES} frames)",
    )
    p.add_argument("--scene", default=None, help="scene name or file (default: the log's own)")
    p.set_defaults(func=run)


def scene_for_log(log: TrajectoryLog, log_path: str | Path, override: str | None = None) -> Scene:
    """The scene a log was recorded in: `override`, else the log's scene file, else its name."""
    if override is not None:
        return load_scene(override)
    info = log.meta.get("scene")
    if not isinstance(info, dict):
        raise InputError(log_path, "meta.scene", "expected a mapping with 'name' and 'source'")
    source = info.get("source")
    if isinstance(source, str) and Path(source).is_file():
        return load_scene(source)
    name = info.get("name")
    if not isinstance(name, str) or not name:
        raise InputError(
            log_path,
            "meta.scene.name",
            f"scene file {source!r} not found and no scene name to fall back on; pass --scene",
        )
    return load_scene(name)


def auto_stride(n_rows: int, max_frames: int = MAX_AUTO_FRAMES) -> int:
    """The smallest stride that shows `n_rows` log rows in at most `max_frames` frames."""
    return max(1, math.ceil((n_rows - 1) / max(1, max_frames - 1)))


def run(args: argparse.Namespace) -> int:
    """Load the log and its scene, render the animation, print where it went."""
    log = load_log(args.log)
    scene = scene_for_log(log, args.log, args.scene)
    stride = args.stride if args.stride is not None else auto_stride(len(log.time))
    # imported here so that the CLI's other commands never load the plotting stack
    from smedirl.viz import render_log

    out = render_log(log, scene, args.out, fps=args.fps, stride=stride)
    print(f"wrote {out} ({log.status}, {log.time[-1]:.1f} s, stride {stride})")
    return 0
