"""`smedirl study`: the learner across scenes, and on a scene it never saw.

    smedirl study --out DIR [--scenes doorway,hallway,corner,junction,office] [--quick]

For each scene, S-MEDIRL (and MEDIRL) trained on every scene's expert demonstrations, and
S-MEDIRL trained without that scene (leave-one-scene-out), 3 seeds each; each checkpoint
selected on the val suites of the scenes it was trained on; everything reported on each scene's
test suite beside orca, orca-backoff and the expert, and on doorway and hallway also with
social-force humans (`smedirl.crossscene`). Every `StudyConfig` setting is a flag as in
`reproduce`; `--corrections` defaults to 0 here (each round corrects every model in every scene
it was trained on: hours on 2 cores, a cluster's job). `--quick` runs every
stage at minute scale (2 demos per scene, one seed, one epoch, one test run, the expert as the
only baseline, runs cut at 20 s; flags given beside it win); `--no-held-out` trains the
all-scenes models alone. Writes DIR/report.md and DIR/study.json.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import asdict

from smedirl.cli import example
from smedirl.cli.common import add_backend_args, add_out_args, backend, staged
from smedirl.cli.config_flags import add_config_flags
from smedirl.cli.reproduce import add_study_config_arg, study_config
from smedirl.crossscene import CROSS_SCENE, QUICK, QUICK_SIM, SCENES, check_scenes, run_cross_scene
from smedirl.io_utils import atomic_write_text
from smedirl.report import cross_scene_report
from smedirl.sim import SimConfig
from smedirl.study import STUDY_FLAGS_SKIP


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `study` sub-command."""
    p = sub.add_parser(
        "study",
        help="the learner across scenes and on a held-out scene; report.md",
        description=__doc__,
        epilog=example("smedirl study --scenes doorway,hallway --quick --out study"),
    )
    add_out_args(p)
    p.add_argument(
        "--scenes",
        type=lambda text: tuple(s.strip() for s in text.split(",")),
        default=SCENES,
        metavar="NAME,...",
        help=f"shipped scene names or scene files (default {','.join(SCENES)})",
    )
    p.add_argument("--quick", action="store_true", help="every stage at minute scale (for tests and a first look)")
    p.add_argument(
        "--no-held-out",
        dest="held_out",
        action="store_false",
        help="train no leave-one-scene-out models, only the all-scenes ones (a correction round's cost / 5; "
        "default: both)",
    )
    add_backend_args(p)
    add_study_config_arg(p)
    add_config_flags(p, CROSS_SCENE, skip=STUDY_FLAGS_SKIP)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the study, then write the report."""
    cfg = study_config(args, QUICK if args.quick else CROSS_SCENE)
    check_scenes(args.scenes)  # before the output folder is touched
    start = time.perf_counter()
    with staged(args, "study") as tmp:
        sim = QUICK_SIM if args.quick else SimConfig()
        result = run_cross_scene(tmp, args.scenes, cfg, backend=backend(args), sim=sim, held_out=args.held_out)
        summary = {
            "config": asdict(cfg),
            "scenes": list(args.scenes),
            **{k: result[k] for k in ("timings", "selection")},
        }
        atomic_write_text(tmp / "study.json", json.dumps(summary, indent=2, default=str))
        atomic_write_text(tmp / "report.md", cross_scene_report(result, cfg, time.perf_counter() - start))
    print(f"wrote {args.out}/report.md")
    return 0
