"""`smedirl train`: learn a reward net from a dataset directory into a run directory.

    smedirl train --data DATA --method medirl|s-medirl --out RUN [--epochs N --batch-size B
                  --lr LR --weight-decay WD --seed S --device cpu|cuda --val-fraction F
                  --channels 16,32,48,64,96 --convs-per-block 1 --reward-scale 3]
                  [--[no-]extrapolate --extrapolate-n 6 --extrapolate-radius 5]
                  [--[no-]counter-stops --stop-threshold 3]
                  [--[no-]smoothing --smoothing-weight W --smoothing-radius 2 --sigma-s 1
                  --sigma-c 0.5] [--resume]

`--method s-medirl` turns on extrapolated demonstrations, counter-stops and the bilateral
smoothing loss, `--method medirl` none of them; the on/off flags override the method, one
piece at a time, for an ablation. RUN receives model.safetensors + config.json (a checkpoint
every epoch), epochs/epoch_XXX/ (the weights after each epoch, for model selection),
metrics.csv (held-out metrics, including the reward's local maxima and total variation) and
curves.png. `--resume` continues RUN's checkpoint with its own settings; only --epochs and
--device may be given anew.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import torch

from smedirl.errors import InputError
from smedirl.irl.data import read_dataset
from smedirl.irl.trainer import METHODS, TrainConfig, Trainer, resume_config

CURVES_FILE = "curves.png"

#: argparse dest -> TrainConfig field, for the options that map one to one.
_TRAIN_OPTIONS = {"epochs": "epochs", "batch_size": "batch_size", "lr": "lr",
                  "weight_decay": "weight_decay", "seed": "seed", "device": "device",
                  "val_fraction": "val_fraction", "method": "method", "extrapolate": "extrapolate",
                  "counter_stops": "counter_stops", "smoothing": "smoothing",
                  "extrapolate_n": "extrapolate_n", "extrapolate_radius": "extrapolate_radius",
                  "extrapolate_clearance": "extrapolate_clearance",
                  "stop_threshold": "stop_threshold", "smoothing_weight": "smoothing_weight",
                  "smoothing_radius": "smoothing_radius", "sigma_s": "sigma_s", "sigma_c": "sigma_c"}
_NET_OPTIONS = {"channels": "channels", "convs_per_block": "convs_per_block",
                "reward_scale": "reward_scale"}


def _channels(text: str) -> tuple[int, ...]:
    try:
        widths = tuple(int(c) for c in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated integers, got {text!r}") from None
    if not widths or min(widths) < 1:
        raise argparse.ArgumentTypeError(f"widths must be positive, got {text!r}")
    return widths


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `train` sub-command."""
    d = TrainConfig()
    p = sub.add_parser("train", help="learn a reward net with (S-)MEDIRL",
                       description=__doc__.splitlines()[0])
    p.add_argument("--data", required=True, type=Path, help="dataset directory")
    p.add_argument("--out", required=True, type=Path, help="run directory (created)")
    p.add_argument("--method", choices=sorted(METHODS), help=f"default {d.method}")
    p.add_argument("--epochs", type=int, help=f"total epochs, default {d.epochs}")
    p.add_argument("--batch-size", type=int, help=f"default {d.batch_size}")
    p.add_argument("--lr", type=float, help=f"Adam learning rate, default {d.lr}")
    p.add_argument("--weight-decay", type=float, help=f"default {d.weight_decay}")
    p.add_argument("--seed", type=int, help=f"default {d.seed}")
    p.add_argument("--device", help=f"torch device, default {d.device}")
    p.add_argument("--val-fraction", type=float, help=f"share of demos held out, default {d.val_fraction}")
    p.add_argument("--channels", type=_channels, help="U-Net widths per level, default "
                   + ",".join(map(str, d.net.channels)))
    p.add_argument("--convs-per-block", type=int, help=f"default {d.net.convs_per_block}")
    p.add_argument("--reward-scale", type=float, help=f"default {d.net.reward_scale}")
    _add_smedirl_options(p, d)
    p.add_argument("--resume", action="store_true", help="continue the checkpoint in --out")
    p.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    p.add_argument("--threads", type=int, default=1,
                   help="torch threads (default 1: two threads on shared cores can be 10x slower)")
    p.set_defaults(func=run)


def _add_smedirl_options(p: argparse.ArgumentParser, d: TrainConfig) -> None:
    """The S-MEDIRL pieces' on/off flags (default: as --method says) and their settings."""
    on_off = argparse.BooleanOptionalAction
    p.add_argument("--extrapolate", action=on_off, help="extrapolated demonstrations as extra targets")
    p.add_argument("--extrapolate-n", type=int,
                   help=f"extrapolated targets per frame, default {d.extrapolate_n}")
    p.add_argument("--extrapolate-radius", type=float, help="cells around the robot where they "
                   f"start, default {d.extrapolate_radius}")
    p.add_argument("--extrapolate-clearance", type=float, help="cells; > 0 makes them human-aware: "
                   "they keep this far from the human's path over the frame's window, default "
                   f"{d.extrapolate_clearance} (off, the paper's)")
    p.add_argument("--counter-stops", action=on_off, help="cut targets at the robot's next stop")
    p.add_argument("--stop-threshold", type=float,
                   help=f"seconds a stop must last, default {d.stop_threshold}")
    p.add_argument("--smoothing", action=on_off, help="add the bilateral loss on the reward map")
    p.add_argument("--smoothing-weight", type=float, help=f"default {d.smoothing_weight}")
    p.add_argument("--smoothing-radius", type=int, help=f"window (2r+1)^2, default {d.smoothing_radius}")
    p.add_argument("--sigma-s", type=float, help=f"spatial kernel, cells, default {d.sigma_s}")
    p.add_argument("--sigma-c", type=float, help=f"range kernel, reward units, default {d.sigma_c}")


def build_config(args: argparse.Namespace, in_channels: int) -> TrainConfig:
    """The TrainConfig the arguments ask for (given options over defaults, or over the
    checkpoint's settings with --resume); the net reads the dataset's `in_channels`."""
    given = {f: getattr(args, a) for a, f in _TRAIN_OPTIONS.items() if getattr(args, a) is not None}
    net = {f: getattr(args, a) for a, f in _NET_OPTIONS.items() if getattr(args, a) is not None}
    net["in_channels"] = in_channels
    if args.resume:
        base = resume_config(args.out)
    else:
        base = TrainConfig()
    try:
        return replace(base, **given, net=replace(base.net, **net) if net else base.net)
    except ValueError as err:
        raise InputError(None, "arguments", str(err)) from None


def plot_curves(history: list[dict], path: Path) -> None:
    """Plot NLL (train and held-out) and held-out accuracies per epoch into `path` (PNG)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    epochs = [row["epoch"] for row in history]

    def series(key: str) -> list[float]:
        return [float("nan") if row.get(key) is None else row[key] for row in history]

    fig = Figure(figsize=(9, 3.5), layout="constrained")
    FigureCanvasAgg(fig)
    ax_nll, ax_acc = fig.subplots(1, 2)
    ax_nll.plot(epochs, series("train_nll"), "o-", label="train")
    ax_nll.plot(epochs, series("val_nll"), "s-", label="held-out")
    ax_nll.set(xlabel="epoch", ylabel="NLL per step (nats)", title="negative log-likelihood")
    ax_acc.plot(epochs, series("val_accuracy"), "o-", label="next step")
    ax_acc.plot(epochs, series("val_stay_accuracy"), "s-", label="stay frames")
    ax_acc.set(xlabel="epoch", ylabel="accuracy", ylim=(-0.02, 1.02), title="held-out accuracy")
    for ax in (ax_nll, ax_acc):
        ax.legend()
        ax.grid(alpha=0.3)
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp, dpi=100)
    tmp.replace(path)


def run(args: argparse.Namespace) -> int:
    """Train, writing the checkpoint, metrics.csv and curves.png into --out."""
    torch.set_num_threads(args.threads)
    dataset = read_dataset(args.data)
    config = build_config(args, dataset.samples.features.shape[1])
    if config.device.startswith("cuda") and not torch.cuda.is_available():
        raise InputError(None, "--device", f"{config.device} asked for but CUDA is not available")
    trainer = Trainer(dataset, config, args.out, resume=args.resume, progress=not args.no_progress)
    history = trainer.fit(on_epoch=lambda h: plot_curves(h, args.out / CURVES_FILE))
    if history and not (args.out / CURVES_FILE).exists():
        plot_curves(history, args.out / CURVES_FILE)  # a resumed run that was already done
    last = history[-1] if history else {}
    print(f"trained {trainer.epoch} epochs into {args.out}: "
          + ", ".join(f"{k}={v:.4g}" for k, v in last.items()
                      if isinstance(v, float) and k != "seconds"))
    return 0
