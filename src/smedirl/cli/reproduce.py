"""`smedirl reproduce`: the whole study from nothing into one folder, with `report.md`.

Stages (each timed): expert demonstrations on the `train` configurations, the dataset,
MEDIRL and S-MEDIRL trained with several seeds in parallel, a round of expert corrections of
each model and its retraining, each seed's checkpoint selected on `val`, then all policies
(orca, orca-backoff, expert and every trained model) on the `test` episodes x 5 runs, the
figures and the report.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import asdict, replace
from pathlib import Path

from smedirl.cli.common import add_recipe_args, recipe
from smedirl.errors import InputError
from smedirl.evaluation import policy_label
from smedirl.io_utils import staged_output
from smedirl.sim import SimConfig
from smedirl.study import StudyConfig, irl_spec, model_name, run_study


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `reproduce` sub-command."""
    d = StudyConfig()
    p = sub.add_parser("reproduce", help="run the whole study and write report.md")
    p.add_argument("--out", required=True, type=Path)
    p.add_argument("--seed", type=int, default=d.seed)
    p.add_argument("--demos", type=int, default=d.demos, help=f"expert demos (default {d.demos})")
    p.add_argument("--demo-episodes", default=d.demo_episodes, help="suite of the demos, or 'random'")
    p.add_argument("--epochs", type=int, default=d.epochs)
    add_recipe_args(p)
    p.add_argument("--train-seeds", type=int, default=len(d.train_seeds), help="seeds per method")
    p.add_argument("--runs", type=int, default=d.runs, help="test runs per episode")
    p.add_argument("--episodes", default=d.episodes, help="the suite reported on")
    p.add_argument("--val-episodes", default=d.val_episodes, help="the suite models are selected on")
    p.add_argument("--workers", type=int, default=None)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the study, then write the report."""
    if min(args.demos, args.epochs, args.train_seeds, args.runs) < 1:
        raise InputError(None, "arguments", "--demos, --epochs, --train-seeds and --runs must be >= 1")
    cfg = replace(StudyConfig(), seed=args.seed, demos=args.demos, demo_episodes=args.demo_episodes,
                  epochs=args.epochs, **recipe(args),
                  train_seeds=tuple(range(args.train_seeds)), runs=args.runs, episodes=args.episodes,
                  val_episodes=args.val_episodes, workers=args.workers)
    start = time.perf_counter()
    with staged_output(args.out) as tmp:
        result = run_study(tmp, cfg)
        t0 = time.perf_counter()
        figures = _figures(tmp, result, cfg)
        result["timings"]["figures"] = time.perf_counter() - t0
        print(f"[reproduce] figures: {result['timings']['figures']:.1f} s")
        _write_report(tmp, result, cfg, figures, time.perf_counter() - start)
    print(f"wrote {args.out}/report.md")
    return 0


def _figures(out: Path, result: dict, cfg: StudyConfig) -> list[Path]:
    from smedirl.viz.figures import draw_evaluation_figures

    pair = [irl_spec(result["models"][model_name(m, cfg.train_seeds[0])], cfg) for m in ("s-medirl", "medirl")
            if model_name(m, cfg.train_seeds[0]) in result["models"]]
    return draw_evaluation_figures(out / "evaluation", result["scene"], result["episodes"],
                                   result["policies"], result["metrics"], SimConfig().timeout,
                                   reward_pair=pair)


def _recipe(cfg: StudyConfig, resolution: float) -> str:
    """One paragraph: how the study's models were made, selected and reported."""
    aware = (f"human-aware: kept {cfg.extrapolate_clearance * resolution:g} m from the human's path"
             if cfg.extrapolate_clearance > 0 else "human-blind as the paper's")
    fixes = f"{cfg.corrections} round(s) of expert corrections; " if cfg.corrections else ""
    return (f"Seed {cfg.seed}; {cfg.demos} expert demonstrations on `{cfg.demo_episodes}`; features "
            f"`{cfg.features}`; {len(cfg.train_seeds)} training seeds per method, {cfg.epochs} epochs, "
            f"counter-stop threshold {cfg.stop_threshold} s, extrapolated demonstrations within "
            f"{cfg.extrapolate_radius * resolution:g} m (S-MEDIRL), {aware}; {fixes}"
            f"{'sampled' if cfg.sample_plan else 'most likely'} plans of {cfg.plan_horizon} steps at "
            f"deployment; checkpoints selected on `{cfg.val_episodes}` ({cfg.val_runs} run per episode); "
            f"reported on `{cfg.episodes}` x {cfg.runs} runs.")


def _write_report(out: Path, result: dict, cfg: StudyConfig, figures: list[Path], total: float) -> None:
    from smedirl.report import method_table, policy_table

    metrics = result["metrics"]
    conflicts = {e.id for e in result["episodes"] if e.conflict}
    models = {m: [policy_label(irl_spec(result["models"][model_name(m, s)], cfg)) for s in cfg.train_seeds]
              for m in cfg.methods}
    (out / "study.json").write_text(json.dumps({"config": asdict(cfg), "timings": result["timings"],
                                                "selection": result["selection"]}, indent=2, default=str))
    lines = [
        "# smedirl reproduce", "",
        _recipe(cfg, result["scene"].window.resolution), "",
        "## Learned methods (every seed counts)", "",
        "Contact: runs whose min surface distance to the human fell below 0.10 m; intrusion: mean",
        "share of the run inside 0.45 m (Hall's intimate zone); intimate / personal time: mean",
        "seconds inside 0.45 m / 1.2 m; time vs expert: the median of the robot's time over the",
        "expert's on the same runs.", "",
        method_table(metrics, models),
        "## Every policy", "",
        "Conflict times count a failed run as 120 s, as the paper's figure does; human delay is the",
        "median over successful runs; plan deviation is how far ORCA had to depart from the plan.", "",
        policy_table(metrics, conflicts, SimConfig().timeout),
        "## Checkpoint selection on val", "",
        "Polite: runs that succeed without contact; the most polite candidate is selected.", "",
        "| model | checkpoint | val polite | val success | val contact | held-out stay accuracy | selected |",
        "|---|---|---|---|---|---|---|",
        *[f"| {r['model']} | {r['checkpoint']} | {100 * r['val_polite']:.0f} % | {100 * r['val_success']:.0f} % | "
          f"{100 * r['val_contact']:.0f} % | {r['val_stay_accuracy']:.2f} | {'yes' if r.get('selected') else ''} |"
          for r in result["selection"]],
        "", "## Figures", "",
        *[f"- {p.relative_to(out)}" for p in figures],
        "", "## Stage timings", "",
        *[f"- {stage}: {seconds:.1f} s" for stage, seconds in result["timings"].items()],
        f"- total: {total:.1f} s", "",
    ]
    (out / "report.md").write_text("\n".join(lines))
