"""`smedirl simulate` and `smedirl evaluate`: run policies on a suite, write metrics and logs.

`evaluate` also draws the paper's figures into DIR/figures: success rate per episode, robot
and human time on the conflict episodes, a time-lapse of one conflict episode for every policy
side by side, and one animation per policy.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from smedirl.agents import make_policy
from smedirl.cli.common import add_world_args, load_world
from smedirl.errors import InputError
from smedirl.evaluation import evaluate, log_path
from smedirl.io_utils import staged_output


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `simulate` and `evaluate` sub-commands."""
    for name, helptext in (("simulate", "simulate policies on episodes; write metrics and logs"),
                           ("evaluate", "simulate, then draw the paper's figures")):
        p = sub.add_parser(name, help=helptext)
        add_world_args(p)
        p.add_argument("--policy", action="append", required=True,
                       help="policy spec (repeatable): orca, orca-backoff, expert, irl:RUN, ...")
        p.add_argument("--out", required=True, type=Path)
        p.set_defaults(func=run, figures=name == "evaluate")


def run(args: argparse.Namespace) -> int:
    """Validate every input first, then simulate into a staged folder."""
    if args.runs < 1:
        raise InputError(None, "--runs", "must be at least 1")
    scene, episodes, config = load_world(args)
    for spec in args.policy:
        make_policy(spec)
    with staged_output(args.out) as tmp:
        metrics = evaluate(scene, episodes, args.policy, args.runs, args.seed, tmp, config, args.workers)
        if args.figures:
            draw_figures(tmp, scene, episodes, args.policy, metrics, config.timeout)
    print((args.out / "summary.md").read_text(), end="")
    print(f"wrote {args.out}/metrics.csv, summary.json, summary.md and logs/")
    return 0


def draw_figures(out: Path, scene, episodes, policies, metrics, timeout: float) -> list[Path]:
    """The evaluation figures into out/figures; returns their paths."""
    from smedirl.sim import load_log
    from smedirl.viz.animate import plot_timelapse, render_log
    from smedirl.viz.figures import plot_conflict_times, plot_success_per_episode, short_name

    figures = out / "figures"
    figures.mkdir(exist_ok=True)
    made = [figures / "success_per_episode.png", figures / "conflict_times.png",
            figures / "timelapse.png"]
    plot_success_per_episode(metrics, made[0])
    conflicts = {e.id for e in episodes if e.conflict}
    plot_conflict_times(metrics, conflicts, timeout, made[1])
    shown = next((e for e in episodes if e.conflict), episodes[0])
    logs = {short_name(p): load_log(log_path(out, p, shown.id, 0)) for p in policies}
    ended = [float(log.time[-1]) for log in logs.values() if log.status == "success"]
    duration = max(ended or [float(log.time[-1]) for log in logs.values()])
    times = [round(duration * f, 1) for f in (0.0, 0.25, 0.5, 0.75, 1.0)]
    plot_timelapse(logs, scene, times, made[2])
    for policy, log in zip(policies, logs.values()):
        path = figures / f"{log_path(out, policy, shown.id, 0).parent.name}_{shown.id}.gif"
        render_log(log, scene, path, stride=max(1, len(log.time) // 300))
        made.append(path)
    return made
