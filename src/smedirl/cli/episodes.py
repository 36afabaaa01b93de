"""`smedirl episodes`: draw a suite of random crossings from the episode distribution.

Every field of `smedirl.episodes.EpisodeDistribution` is an option (`--start-along 2.8,4.0`,
`--human-speed 1.2,1.5`, `--humans 2,4`, ...), so out-of-distribution suites and crowds are
drawn with the same code.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np

from smedirl.cli import example
from smedirl.cli.config_flags import bounded
from smedirl.episodes import MAX_DRAWS, Episode, EpisodeDistribution, load_suite, sample_episode, write_suite
from smedirl.errors import InputError
from smedirl.scene import Scene, load_scene
from smedirl.sim import human_solo_times


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `episodes` sub-command."""
    p = sub.add_parser(
        "episodes",
        help="draw random episodes into a suite file",
        description=__doc__,
        epilog=example(
            "smedirl episodes --count 20 --seed 7 --human-speed 1.2,1.5 --exclude test --out fast.yaml",
            "smedirl episodes --scene hallway --count 10 --seed 8 --humans 2,4 --out crowd.yaml",
        ),
    )
    p.add_argument("--scene", default="doorway", help="shipped scene name or scene file")
    p.add_argument("--count", type=bounded(int, "[1, 100000]"), required=True, help="episodes to draw")
    p.add_argument(
        "--conflicts", type=bounded(int, "[0, 100000]"), default=None, help="how many conflict (default: all)"
    )
    p.add_argument("--seed", type=bounded(int, "[0, 4294967295]"), required=True, help="seed of the draws")
    p.add_argument("--prefix", default="ep", help="episode ids are PREFIX-01, PREFIX-02, ...")
    p.add_argument("--exclude", action="append", default=[], help="suite(s) whose episodes must not be repeated")
    p.add_argument("--out", required=True, type=Path, help="the suite file to write (.yaml)")
    for f in dataclasses.fields(EpisodeDistribution):
        default = f.default
        pair = isinstance(default, tuple)
        p.add_argument(
            f"--{f.name.replace('_', '-')}",
            type=_pair(type(default[0])) if isinstance(default, tuple) else float,
            metavar="MIN,MAX" if pair else "VALUE",
            help=f"default {default}",
        )
    p.set_defaults(func=run)


def _pair(kind: type) -> Callable[[str], tuple]:
    """A parser of `MIN,MAX` into two numbers of `kind` (int or float), MIN <= MAX."""

    def parse(text: str) -> tuple:
        try:
            low, high = (kind(v) for v in text.split(","))
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected MIN,MAX ({kind.__name__}s), got {text!r}") from None
        if not low <= high:
            raise argparse.ArgumentTypeError(f"MIN must not exceed MAX, got {text!r}")
        return low, high

    return parse


def humans_arrive(scene: Scene, episode: Episode) -> bool:
    """Whether every human of a crowd reaches its goal with no robot in the scene (humans can
    block each other for good: an orca human never gives ground). One-human episodes are not
    simulated (the suites of one human were drawn without this check)."""
    return len(episode.humans) == 1 or all(math.isfinite(t) for t in human_solo_times(scene, episode))


def distribution(args: argparse.Namespace) -> EpisodeDistribution:
    """The episode distribution with the options given on the command line."""
    given = {
        f.name: getattr(args, f.name)
        for f in dataclasses.fields(EpisodeDistribution)
        if getattr(args, f.name) is not None
    }
    return dataclasses.replace(EpisodeDistribution(), **given)


def run(args: argparse.Namespace) -> int:
    """Draw the suite and write it."""
    conflicts = args.count if args.conflicts is None else args.conflicts
    if args.count < 1 or not 0 <= conflicts <= args.count:
        raise InputError(None, "--conflicts", "need 1 <= count and 0 <= conflicts <= count")
    scene = load_scene(args.scene)
    taken = [e for suite in args.exclude for e in load_suite(suite, scene)]
    dist = distribution(args)
    rng = np.random.default_rng(args.seed)
    flags = np.array([True] * conflicts + [False] * (args.count - conflicts))
    arrive = functools.partial(humans_arrive, scene)
    rng.shuffle(flags)
    episodes: list[Episode] = []
    for k, conflict in enumerate(flags):
        for _ in range(MAX_DRAWS):
            ep = sample_episode(scene, rng, f"{args.prefix}-{k + 1:02d}", bool(conflict), dist=dist, accept=arrive)
            if not any(np.allclose(ep.robot_start, t.robot_start) for t in taken + episodes):
                break
        else:
            raise InputError(None, "--count", f"only {k} episodes with distinct robot starts fit the distribution")
        episodes.append(ep)
    write_suite(args.out, scene, episodes)
    print(f"wrote {len(episodes)} episodes ({conflicts} conflicts) to {args.out}")
    return 0
