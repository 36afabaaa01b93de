"""`smedirl tune`: a Ray Tune search over study settings, scored on val (see `smedirl.tune`).

    smedirl tune --space SPACE.yaml --out DIR [--seeds 2] [--trials 8] [--ray-address ADDR]

The settings not searched are the study's (`--config FILE` and every `reproduce` flag apply);
DIR/tune.md ranks the trials, DIR/best.yaml is the best one's `smedirl reproduce --config` file.
Rerunning the same command on DIR resumes a killed search.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from smedirl.cli import example
from smedirl.cli.common import add_ray_address_arg
from smedirl.cli.config_flags import add_config_flags, bounded
from smedirl.cli.reproduce import add_study_config_arg
from smedirl.study import STUDY_FLAGS_SKIP, StudyConfig


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `tune` sub-command."""
    from smedirl.irl.config import METHODS

    p = sub.add_parser(
        "tune",
        help="search study settings with Ray Tune, scored on val (needs smedirl[ray])",
        description=__doc__,
        epilog=example("smedirl tune --space space.yaml --out tune --trials 8"),
    )
    p.add_argument(
        "--space", type=Path, required=True, help="YAML: dotted setting -> {choice|uniform|loguniform|randint: [...]}"
    )
    p.add_argument("--out", type=Path, required=True, help="the search's folder (rerun on it to resume)")
    p.add_argument(
        "--method", choices=tuple(METHODS), default="s-medirl", help="the learned method tuned (default s-medirl)"
    )
    p.add_argument("--seeds", type=bounded(int, "[1, 100]"), default=2, help="training seeds per trial (default 2)")
    p.add_argument("--trials", type=bounded(int, "[1, 10000]"), default=8, help="trials sampled (default 8)")
    p.add_argument(
        "--search-seed", type=bounded(int, "[0, 4294967295]"), default=0, help="seeds the sampling (default 0)"
    )
    p.add_argument(
        "--workers",
        dest="ray_cpus",  # not StudyConfig.workers: a trial runs its jobs in its own process
        type=bounded(int, "[1, 256]"),
        default=None,
        help="CPUs of a local Ray: trials at a time (default: cores)",
    )
    add_ray_address_arg(p)
    add_study_config_arg(p)
    # not flags here: set per trial, or what tune never runs (the reported suite)
    unused = ("methods", "train_seeds", "first_seed", "workers", "episodes", "runs", "baselines")
    add_config_flags(p, StudyConfig(), skip=(*STUDY_FLAGS_SKIP, *unused))
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run (or resume) the search, then print the ranking."""
    from smedirl.cli.reproduce import study_config
    from smedirl.parallel import import_ray
    from smedirl.tune import TABLE, read_space, run_tune

    read_space(args.space)  # a bad space file fails before Ray starts
    import_ray()
    cfg = study_config(args, StudyConfig())
    run_tune(
        args.out.resolve(),
        args.space,
        cfg,
        method=args.method,
        seeds=args.seeds,
        trials=args.trials,
        search_seed=args.search_seed,
        address=args.ray_address,
        workers=args.ray_cpus,
    )
    print((args.out / TABLE).read_text(), end="")
    return 0
