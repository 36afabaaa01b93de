"""Arguments shared by several sub-commands, and turning them into library objects."""

from __future__ import annotations

import argparse
import contextlib
from pathlib import Path

from smedirl.cli.config_flags import add_config_flags, bounded, config_from_args
from smedirl.episodes import Episode, load_suite
from smedirl.io_utils import staged_output
from smedirl.parallel import BACKENDS, Backend, import_ray
from smedirl.scene import Scene, load_scene
from smedirl.sim import SimConfig

#: Help of every --policy option: the registry's names and the learned ones' options.
POLICY_HELP = (
    "policy spec: orca, orca-backoff, expert, irl:RUN (the most likely plan) or irl-sample:RUN (a sampled plan), "
    "RUN being a `smedirl train` folder; the learned ones take options, irl:RUN?horizon=H&step=K&goal_radius=R: "
    "H planning steps (default: the training windows'), the waypoint K actions ahead (default 3), heading "
    "straight for the goal within R m (default 0.4), &log_plans=1 logs each replan's reward map and plan; "
    "or your own: module.path:factory[?key=value&...] (see docs/policies.md)"
)


def add_world_args(p: argparse.ArgumentParser) -> None:
    """--scene, --episodes, --runs, --seed, --workers, --backend and the `SimConfig` flags (--timeout, ...)."""
    p.add_argument("--scene", default="doorway", help="shipped scene name or scene file")
    p.add_argument("--episodes", default="test", help="shipped suite (train/val/test) or suite file")
    p.add_argument("--runs", type=bounded(int, "[1, 1000]"), default=5, help="runs per episode (jitter seeds)")
    p.add_argument("--seed", type=bounded(int, "[0, 4294967295]"), default=0, help="seed of the runs' jitter")
    add_workers_args(p)
    add_config_flags(p, SimConfig())


def add_workers_args(p: argparse.ArgumentParser) -> None:
    """--workers and the backend's flags: how many jobs at once, and where."""
    p.add_argument(
        "--workers", type=bounded(int, "[1, 256]"), default=None, help="worker processes (default: one per core)"
    )
    add_backend_args(p)


def add_backend_args(p: argparse.ArgumentParser) -> None:
    """--backend local|ray and --ray-address: where the command's jobs run (`smedirl.parallel`)."""
    p.add_argument(
        "--backend",
        choices=BACKENDS,
        default="local",
        help="run jobs in local worker processes (default) or as Ray tasks (needs smedirl[ray])",
    )
    add_ray_address_arg(p)


def add_ray_address_arg(p: argparse.ArgumentParser) -> None:
    """--ray-address: the Ray cluster to join."""
    p.add_argument(
        "--ray-address",
        default=None,
        metavar="ADDR",
        help="the Ray cluster to join (e.g. ray://head:10001 or auto; default a local Ray of --workers CPUs)",
    )


def backend(args: argparse.Namespace) -> Backend:
    """The `Backend` named by --backend and --ray-address (Ray, if asked for, must be installed)."""
    chosen = Backend(args.backend, args.ray_address)
    if chosen.kind == "ray":
        import_ray()
    return chosen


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
