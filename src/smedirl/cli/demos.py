"""`smedirl demos`: record expert demonstrations, or import one recorded elsewhere.

smedirl demos --scene doorway --episodes train --count 15 --seed 0 --out DIR
smedirl demos --scene doorway --episodes random --count 60 --seed 1 --out DIR --workers 2 --backend ray
smedirl demos import CSV --scene doorway --episodes train --episode train-01 --out DIR
"""

from __future__ import annotations

import argparse
from pathlib import Path

from smedirl.cli import example
from smedirl.cli.common import POLICY_HELP, add_out_args, add_workers_args, backend, staged
from smedirl.cli.config_flags import bounded
from smedirl.demos import TEACHER, Demo, demo_episodes, import_csv, read_demos, record_demos, write_manifest
from smedirl.episodes import load_suite
from smedirl.errors import InputError
from smedirl.scene import load_scene
from smedirl.sim import save_log


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `demos` sub-command (and its `import` form)."""
    p = sub.add_parser(
        "demos",
        help="record expert demonstrations (or `demos import CSV`)",
        description=__doc__,
        epilog=example("smedirl demos --episodes train --count 15 --seed 0 --out demos"),
    )
    p.add_argument("--scene", default="doorway", help="shipped scene name or scene file")
    p.add_argument("--episodes", default="train", help="a suite, a suite file, or 'random'")
    p.add_argument("--count", type=bounded(int, "[1, 100000]"), default=15, help="demonstrations to record")
    p.add_argument(
        "--seed", type=bounded(int, "[0, 4294967295]"), default=0, help="seed of the episodes and the jitter"
    )
    p.add_argument("--policy", default=TEACHER, help=f"the demonstrator (default: {TEACHER}), a {POLICY_HELP}")
    add_workers_args(p)
    add_out_args(p, required=False)
    p.set_defaults(func=run_record)
    nested = p.add_subparsers(dest="demos_command")
    imp = nested.add_parser(
        "import",
        help="import a CSV demonstration into a demo folder",
        epilog=example("smedirl demos import walk.csv --episodes train --episode train-01 --out demos"),
    )
    imp.add_argument(
        "csv",
        type=Path,
        help="the demonstration: time, robot_x, robot_y, then human_x, human_y for one human or "
        "human1_x, human1_y, ..., humanN_x, humanN_y for N (docs/formats.md)",
    )
    imp.add_argument("--scene", default="doorway", help="shipped scene name or scene file")
    imp.add_argument("--episodes", default="train", help="the suite holding the episode")
    imp.add_argument("--episode", required=True, help="the id of the demonstrated episode")
    add_out_args(imp)
    imp.set_defaults(func=run_import)


def run_record(args: argparse.Namespace) -> int:
    """Record demonstrations into a fresh folder."""
    if args.out is None:
        raise InputError(None, "--out", "required")
    scene = load_scene(args.scene)
    episodes = demo_episodes(scene, args.episodes, args.count, args.seed)
    with staged(args, "demos") as tmp:
        demos = record_demos(
            scene,
            episodes,
            args.count,
            args.seed,
            tmp,
            args.policy,
            workers=args.workers,
            backend=backend(args),
            desc="episodes",
        )
    print(f"wrote {len(demos)} demonstrations over {len({d.episode for d in demos})} episodes to {args.out}")
    return 0


def run_import(args: argparse.Namespace) -> int:
    """Import one CSV demonstration, appending it to the folder's manifest."""
    scene = load_scene(args.scene)
    episodes = {e.id: e for e in load_suite(args.episodes, scene)}
    if args.episode not in episodes:
        raise InputError(None, "--episode", f"no episode {args.episode!r} in {args.episodes}")
    log = import_csv(args.csv, scene, episodes[args.episode])
    with staged(args, "demos import", merge=True) as tmp:
        existing = [d for d, _ in read_demos(args.out)] if (args.out / "manifest.json").exists() else []
        name = f"demo_{len(existing):03d}.npz"
        save_log(log, tmp / name)
        demo = Demo(name, args.episode, 0, 0, log.meta["policy"], log.status)
        write_manifest(tmp, scene, existing + [demo])
    print(f"imported {args.csv} as {args.out / name} ({log.status})")
    return 0
