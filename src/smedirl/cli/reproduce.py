"""`smedirl reproduce`: the whole study from nothing into one folder, with `report.md`.

Stages (each timed): expert demonstrations on the `train` configurations, the dataset,
MEDIRL and S-MEDIRL trained with several seeds in parallel, a round of expert corrections of
each model and its retraining, each seed's checkpoint selected among all its epochs on the
val-like `sel` suite x 2 runs, then all policies (orca, orca-backoff, expert and every trained
model) on the `test` episodes x 5 runs, the figures and the report. Every `StudyConfig`
setting (and its nested dataset and training settings) is a flag: `smedirl reproduce --help`.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import asdict
from pathlib import Path

from smedirl.cli import example
from smedirl.cli.common import add_backend_args, add_out_args, backend, staged
from smedirl.cli.config_flags import add_config_flags, config_from_args
from smedirl.config_file import read_overrides
from smedirl.errors import InputError
from smedirl.io_utils import atomic_write_text
from smedirl.report import study_report
from smedirl.sim import SimConfig
from smedirl.study import STUDY_FLAGS_SKIP, StudyConfig, irl_spec, model_name, run_study


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `reproduce` sub-command."""
    p = sub.add_parser(
        "reproduce",
        help="run the whole study and write report.md",
        description=__doc__,
        epilog=example("smedirl reproduce --out study"),
    )
    add_out_args(p)
    add_backend_args(p)
    add_study_config_arg(p)
    add_config_flags(p, StudyConfig(), skip=STUDY_FLAGS_SKIP)
    p.set_defaults(func=run)


def add_study_config_arg(p: argparse.ArgumentParser) -> None:
    """--config FILE: a YAML of study settings that `study_config` reads under the flags."""
    p.add_argument(
        "--config",
        type=Path,
        default=None,
        metavar="FILE",
        help="YAML of study settings (e.g. smedirl tune's best.yaml); flags given beside it win",
    )


def study_config(args: argparse.Namespace, base: StudyConfig) -> StudyConfig:
    """The StudyConfig the flags ask for, over `base` with the --config file's settings."""
    if vars(args).get("config") is not None:
        base = read_overrides(args.config, base, STUDY_FLAGS_SKIP)
    try:
        return config_from_args(args, base)
    except ValueError as err:
        raise InputError(None, "arguments", str(err)) from None


def run(args: argparse.Namespace) -> int:
    """Run the study, then write the report."""
    cfg = study_config(args, StudyConfig())
    start = time.perf_counter()
    with staged(args, "reproduce") as tmp:
        result = run_study(tmp, cfg, backend=backend(args))
        t0 = time.perf_counter()
        figures = _figures(tmp, result, cfg)
        result["timings"]["figures"] = time.perf_counter() - t0
        print(f"[reproduce] figures: {result['timings']['figures']:.1f} s")
        atomic_write_text(
            tmp / "study.json",
            json.dumps(
                {"config": asdict(cfg), "timings": result["timings"], "selection": result["selection"]},
                indent=2,
                default=str,
            ),
        )
        report = study_report(result, cfg, [str(p.relative_to(tmp)) for p in figures], time.perf_counter() - start)
        atomic_write_text(tmp / "report.md", report)
    print(f"wrote {args.out}/report.md")
    return 0


def _figures(out: Path, result: dict, cfg: StudyConfig) -> list[Path]:
    from smedirl.viz.figures import draw_evaluation_figures

    first = cfg.seeds[0]
    pair = [
        irl_spec(result["models"][model_name(m, first)], cfg)
        for m in ("s-medirl", "medirl")
        if model_name(m, first) in result["models"]
    ]
    return draw_evaluation_figures(
        out / "evaluation",
        result["scene"],
        result["episodes"],
        result["policies"],
        result["metrics"],
        SimConfig().timeout,
        reward_pair=pair,
    )
