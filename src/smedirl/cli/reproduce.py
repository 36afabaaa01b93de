"""`smedirl reproduce`: the whole study from nothing, stage by stage, into one folder.

Stages so far: simulate the `test` episodes with the `orca` and `orca-backoff` baselines
(5 runs each), then animate one conflict episode per policy and write `report.md`.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from smedirl.episodes import load_suite
from smedirl.evaluation import evaluate, log_path, safe_name
from smedirl.io_utils import staged_output
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, load_log
from smedirl.viz.animate import render_log

BASELINES = ["orca", "orca-backoff"]


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `reproduce` sub-command."""
    p = sub.add_parser("reproduce", help="run the whole study and write report.md")
    p.add_argument("--out", required=True, type=Path)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--episodes", default="test", help="suite to evaluate on")
    p.add_argument("--workers", type=int, default=None)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run every stage, printing how long each took."""
    timings: dict[str, float] = {}
    scene = load_scene("doorway")
    episodes = load_suite(args.episodes, scene)
    with staged_output(args.out) as tmp:
        t0 = time.perf_counter()
        evaluate(scene, episodes, BASELINES, args.runs, args.seed, tmp / "evaluation",
                 SimConfig(), args.workers)
        timings["evaluate baselines"] = _done("evaluate baselines", t0)
        t0 = time.perf_counter()
        shown = next((e for e in episodes if e.conflict), episodes[0])
        figures = tmp / "figures"
        figures.mkdir()
        for spec in BASELINES:
            log = load_log(log_path(tmp / "evaluation", spec, shown.id, 0))
            render_log(log, scene, figures / f"{safe_name(spec)}_{safe_name(shown.id)}.gif", stride=2)
        timings["animations"] = _done("animations", t0)
        _write_report(tmp, args, shown.id, timings)
    print(f"wrote {args.out}/report.md")
    return 0


def _done(stage: str, t0: float) -> float:
    seconds = time.perf_counter() - t0
    print(f"[reproduce] {stage}: {seconds:.1f} s", flush=True)
    return seconds


def _write_report(out: Path, args: argparse.Namespace, shown: str, timings: dict[str, float]) -> None:
    table = (out / "evaluation" / "summary.md").read_text()
    lines = [
        "# smedirl reproduce", "",
        f"Suite `{args.episodes}` on scene `doorway`, {args.runs} runs per episode, seed {args.seed}.",
        "", "## Results", "", table,
        "Times are medians over successful runs; see evaluation/metrics.csv for every run.", "",
        "## Animations", "",
        *[f"- `{spec}` on {shown}: figures/{safe_name(spec)}_{safe_name(shown)}.gif" for spec in BASELINES],
        "", "## Stage timings", "",
        *[f"- {stage}: {seconds:.1f} s" for stage, seconds in timings.items()],
        f"- total: {sum(timings.values()):.1f} s", "",
    ]
    (out / "report.md").write_text("\n".join(lines))
