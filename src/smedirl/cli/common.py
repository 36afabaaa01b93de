"""Arguments shared by several sub-commands, and turning them into library objects."""

from __future__ import annotations

import argparse
import contextlib
from pathlib import Path

from smedirl.cli.config_flags import add_config_flags, bounded, config_from_args
from smedirl.episodes import Episode, load_suite
from smedirl.io_utils import staged_output
from smedirl.scene import Scene, load_scene
from smedirl.sim import SimConfig


def add_world_args(p: argparse.ArgumentParser) -> None:
    """--scene, --episodes, --runs, --seed, --workers and the `SimConfig` flags (--timeout, ...)."""
    p.add_argument("--scene", default="doorway", help="shipped scene name or scene file")
    p.add_argument("--episodes", default="test", help="shipped suite (train/val/test) or suite file")
    p.add_argument("--runs", type=bounded(int, "[1, 1000]"), default=5, help="runs per episode (jitter seeds)")
    p.add_argument("--seed", type=bounded(int, "[0, 4294967295]"), default=0)
    p.add_argument("--workers", type=bounded(int, "[1, 256]"), default=None, help="worker processes (default: cores)")
    add_config_flags(p, SimConfig())


def add_out_args(p: argparse.ArgumentParser, required: bool = True) -> None:
    """--out (an output folder that smedirl marks as its own) and --overwrite."""
    p.add_argument(
        "--out",
        type=Path,
        required=required,
        help="output folder; one that is not empty and was not written by smedirl is refused (see --overwrite)",
    )
    p.add_argument(
        "--overwrite",
        action="store_true",
        help="write into a non-empty folder smedirl did not write: same-named entries are replaced, others kept",
    )


def staged(args: argparse.Namespace, command: str, merge: bool = False) -> contextlib.AbstractContextManager[Path]:
    """The staged output (`smedirl.io_utils.staged_output`) of the command's --out and --overwrite."""
    return staged_output(args.out, command, overwrite=args.overwrite, merge=merge)


def load_world(args: argparse.Namespace) -> tuple[Scene, list[Episode], SimConfig]:
    """The scene, the episodes and the simulator config named by the arguments."""
    scene = load_scene(args.scene)
    episodes = load_suite(args.episodes, scene)
    return scene, episodes, config_from_args(args, SimConfig())
