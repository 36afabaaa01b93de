"""Arguments shared by several sub-commands, and turning them into library objects."""

from __future__ import annotations

import argparse

from smedirl.episodes import Episode, load_suite
from smedirl.errors import InputError
from smedirl.scene import Scene, load_scene
from smedirl.sim import HUMAN_MODELS, SimConfig


def add_world_args(p: argparse.ArgumentParser) -> None:
    """--scene, --episodes, --runs, --seed, --human-model, --human-stop-gap, --timeout, --workers."""
    p.add_argument("--scene", default="doorway", help="shipped scene name or scene file")
    p.add_argument("--episodes", default="test", help="shipped suite (train/val/test) or suite file")
    p.add_argument("--runs", type=int, default=5, help="runs per episode (jitter seeds)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--human-model", choices=HUMAN_MODELS, default="orca")
    p.add_argument("--human-stop-gap", type=float, default=SimConfig.human_stop_gap,
                   help="m; the orca human stops closing in on a robot this near (0: it pushes)")
    p.add_argument("--timeout", type=float, default=SimConfig.timeout, help="seconds per run")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: cores)")


def load_world(args: argparse.Namespace) -> tuple[Scene, list[Episode], SimConfig]:
    """The scene, the episodes and the simulator config named by the arguments."""
    scene = load_scene(args.scene)
    episodes = load_suite(args.episodes, scene)
    config = SimConfig(timeout=args.timeout, human_model=args.human_model,
                       human_stop_gap=args.human_stop_gap)
    return scene, episodes, config


def add_recipe_args(p: argparse.ArgumentParser) -> None:
    """--features, --extrapolate-clearance, --corrections: the learner's recipe in a study."""
    from smedirl.features import FeatureSet
    from smedirl.study import StudyConfig

    d = StudyConfig()
    p.add_argument("--features", default=d.features, choices=[f.value for f in FeatureSet])
    p.add_argument("--extrapolate-clearance", type=float, default=d.extrapolate_clearance,
                   help="cells S-MEDIRL's extrapolated demonstrations keep from the human's path "
                   f"(0: the paper's, human-blind; default {d.extrapolate_clearance})")
    p.add_argument("--corrections", type=int, default=d.corrections,
                   help=f"DAgger-style expert correction rounds (default {d.corrections})")


def recipe(args: argparse.Namespace) -> dict:
    """The StudyConfig fields `add_recipe_args` set, checked."""
    if args.extrapolate_clearance < 0 or args.corrections < 0:
        raise InputError(None, "arguments", "--extrapolate-clearance and --corrections must be >= 0")
    return {"features": args.features, "extrapolate_clearance": args.extrapolate_clearance,
            "corrections": args.corrections}
