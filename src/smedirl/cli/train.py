"""`smedirl train`: learn a reward net from a dataset directory into a run directory.

    smedirl train --data DATA --out RUN [--method medirl|s-medirl] [--resume] [--threads N]
                  [one flag per `TrainConfig` setting: --epochs, --lr, --channels, ...]

The defaults are the study's recipe, what `smedirl reproduce` trains its S-MEDIRL models with
(`TRAIN_DEFAULTS`): s-medirl, 8 epochs, a 1 s counter-stop threshold, extrapolated
demonstrations starting within 1.5 m (15 cells) and kept 1.05 m (10.5 cells) from the human's
path; `--extrapolate-radius 5 --extrapolate-clearance 0 --stop-threshold 3` is the paper's.

`--method s-medirl` turns on extrapolated demonstrations, counter-stops and the bilateral
smoothing loss, `--method medirl` none of them; the on/off flags override the method, one
piece at a time, for an ablation. RUN receives model.safetensors + config.json (a checkpoint
every epoch), epochs/epoch_XXX/ (the weights after each epoch, for model selection),
metrics.csv (held-out metrics, including the reward's local maxima and total variation) and
curves.png. `--resume` continues RUN's checkpoint with its own settings; only --epochs and
--device may be given anew. RUN is locked for the whole run: a second `train` on it is refused.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

from smedirl.cli import example
from smedirl.cli.config_flags import add_config_flags, bounded, config_from_args
from smedirl.configs import updated
from smedirl.errors import InputError
from smedirl.io_utils import folder_lock
from smedirl.irl.config import TrainConfig
from smedirl.study import STUDY_TRAINING

CURVES_FILE = "curves.png"
#: The flags' defaults: the study's training recipe, with its S-MEDIRL method.
TRAIN_DEFAULTS = replace(STUDY_TRAINING, method="s-medirl")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `train` sub-command: --data, --out, --resume and one flag per TrainConfig setting."""
    p = sub.add_parser(
        "train",
        help="learn a reward net with (S-)MEDIRL",
        description=__doc__,
        epilog=example("smedirl train --data data --out runs/s-medirl"),
    )
    p.add_argument("--data", required=True, type=Path, help="dataset directory")
    p.add_argument("--out", required=True, type=Path, help="run directory (created)")
    add_config_flags(p, TRAIN_DEFAULTS)
    p.add_argument("--resume", action="store_true", help="continue the checkpoint in --out")
    p.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    p.add_argument(
        "--threads",
        type=bounded(int, "[1, 256]"),
        default=1,
        metavar="N",
        help="torch threads (two threads on shared cores can be 10x slower)",
    )
    p.set_defaults(func=run)


def build_config(args: argparse.Namespace, in_channels: int) -> TrainConfig:
    """The TrainConfig the arguments ask for (given options over defaults, or over the
    checkpoint's settings with --resume); the net reads the dataset's `in_channels`."""
    from smedirl.irl.trainer import resume_config

    base = resume_config(args.out) if args.resume else TRAIN_DEFAULTS
    try:
        return updated(config_from_args(args, base), {"net": {"in_channels": in_channels}})
    except ValueError as err:
        raise InputError(None, "arguments", str(err)) from None


def run(args: argparse.Namespace) -> int:
    """Train, writing the checkpoint, metrics.csv and curves.png into --out (locked meanwhile)."""
    import torch

    torch.set_num_threads(args.threads)
    with folder_lock(args.out):
        return _train(args)


def _train(args: argparse.Namespace) -> int:
    import torch

    from smedirl.irl.data import read_dataset
    from smedirl.irl.trainer import Trainer
    from smedirl.viz.curves import plot_curves

    dataset = read_dataset(args.data)
    config = build_config(args, dataset.samples.features.shape[1])
    if config.device.startswith("cuda") and not torch.cuda.is_available():
        raise InputError(None, "--device", f"{config.device} asked for but CUDA is not available")
    trainer = Trainer(dataset, config, args.out, resume=args.resume, progress=not args.no_progress)
    history = trainer.fit(on_epoch=lambda h: plot_curves(h, args.out / CURVES_FILE))
    if history and not (args.out / CURVES_FILE).exists():
        plot_curves(history, args.out / CURVES_FILE)  # a resumed run that was already done
    last = history[-1] if history else {}
    print(
        f"trained {trainer.epoch} epochs into {args.out}: "
        + ", ".join(f"{k}={v:.4g}" for k, v in last.items() if isinstance(v, float) and k != "seconds")
    )
    return 0
