"""Reward maps of one dataset frame under one or two models (the paper's smoothing figure).

Panels: the frame's context (the scene's own top-down image in its real colours when the
caller passes the frame's scene, as `plot_reward_maps_from_log` does; else the rescaled R, G,
B feature channels when the dataset names them, else the free mask; the humans' and robot's
past trajectories when named), then each model's reward over the free cells on one shared
colour scale (walls grey), its number of strict local maxima and total variation
(`smedirl.irl.smoothing`) in the title. Every panel shows the frame's
demonstrated target (solid), its other weighted targets (thin), every human of the frame (a
dot where it is and its next T ticks, from the frame's `human_path` when it has one; NaN
padding slots are skipped) and, on the rewards, the most likely path under that reward
(dashed). matplotlib's Figure and Agg canvas only, never pyplot.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from smedirl.errors import InputError
from smedirl.io_utils import save_figure
from smedirl.irl.data import Samples
from smedirl.irl.inference import load_reward_model, predict_reward
from smedirl.irl.paths import most_likely_path
from smedirl.irl.smoothing import count_local_maxima, total_variation

#: Lower-case channel names taken for the red, green and blue of the top-down image.
_RGB_NAMES = ({"r", "red", "rgb_r", "image_r"}, {"g", "green", "rgb_g", "image_g"}, {"b", "blue", "rgb_b", "image_b"})


def _label(run: Path, config: dict) -> str:
    pieces = config.get("pieces", {})
    on = [name for name, used in pieces.items() if used]
    return f"{run.name}: {config.get('method', '?')}" + (f" ({', '.join(on)})" if on else "")


def window_image(scene, window=None) -> np.ndarray:
    """[H, W, 3] RGB in [0, 1]: the scene's own top-down image (`Scene.image`, the animation's
    background) cut to an IRL window (default the door's), the grid of a dataset frame."""
    return np.clip(scene.window_view(scene.image.astype(np.float32), 0.0, window), 0.0, 1.0)


def _top_down(ax, frame: Samples, lower: list[str], scene, window) -> None:
    """The scene's real colours in the frame's window when `scene` is given; else the frame's
    R, G, B feature channels (standardised, so only rescaled: not the real colours), else its
    free mask."""
    rgb = [next((i for i, c in enumerate(lower) if c in names), None) for names in _RGB_NAMES]
    if scene is not None:
        image = window_image(scene, window)
        if image.shape[:2] != tuple(frame.free.shape[1:]):
            raise ValueError(
                f"scene {scene.name}'s IRL window is {image.shape[:2]} cells, the frame "
                f"{tuple(frame.free.shape[1:])}: not the frame's scene"
            )
        ax.imshow(image, origin="lower", interpolation="nearest")
        ax.set_title(f"top-down view ({scene.name})")
    elif None in rgb:
        ax.imshow(frame.free[0].numpy(), cmap="gray", vmin=0, vmax=1.6, origin="lower")
        ax.set_title("free cells")
    else:
        image = frame.features[0, rgb].permute(1, 2, 0).numpy()
        span = image.max(axis=(0, 1)) - image.min(axis=(0, 1))
        ax.imshow((image - image.min(axis=(0, 1))) / np.where(span > 0, span, 1), origin="lower")
        ax.set_title("top-down features (rescaled)")


def _context(ax, frame: Samples, channels: tuple[str, ...], scene=None, window=None) -> None:
    """The top-down view (`_top_down`) with the past trajectories named in `channels`."""
    lower = [c.lower() for c in channels]
    _top_down(ax, frame, lower, scene, window)
    for who, colour in (("human", "tab:red"), ("robot", "tab:blue")):
        i = next((i for i, c in enumerate(lower) if who in c and any(k in c for k in ("past", "recent", "traj"))), None)
        if i is not None:
            rows, cols = np.nonzero(frame.features[0, i].numpy() > 0)
            ax.plot(cols, rows, "s", ms=2, color=colour, alpha=0.6, label=f"{who} past")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="lower left", fontsize=6)


def _humans(ax, frame: Samples) -> None:
    """Each human of the frame (`human_path`, where given): a dot where it is, a line over its
    next T ticks; padding (NaN) slots are skipped."""
    if frame.human_path is None:
        return
    paths = frame.human_path[0].numpy()  # [T + 1, M, 2] (row, col)
    real = [k for k in range(paths.shape[1]) if np.isfinite(paths[:, k]).all()]
    for n, k in enumerate(real):
        label = ("human" if len(real) == 1 else "humans") + ", next moves" if n == 0 else None
        ax.plot(paths[:, k, 1], paths[:, k, 0], "-", color="tab:red", lw=1.2, label=label)
        ax.plot(paths[0, k, 1], paths[0, k, 0], "o", color="tab:red", ms=5)


def _paths(ax, frame: Samples, plan: torch.Tensor | None) -> None:
    """Target 0 (solid, start dot), the other weighted targets (thin), the plan (dashed)."""
    for k in range(1, frame.paths.shape[1]):
        if frame.path_weight[0, k] > 0:
            ax.plot(frame.paths[0, k, :, 1], frame.paths[0, k, :, 0], "-", color="w", lw=0.7, alpha=0.6)
    demo = frame.paths[0, 0]
    ax.plot(demo[:, 1], demo[:, 0], "-", color="tab:orange", lw=2, label="robot's next moves")
    ax.plot(demo[0, 1], demo[0, 0], "o", color="tab:orange", ms=5)
    if plan is not None:
        ax.plot(plan[:, 1], plan[:, 0], "--", color="k", lw=1.2, label="most likely path")


def reward_figure(
    frame: Samples, channels: tuple[str, ...], rewards: list[tuple[str, torch.Tensor]], scene=None, window=None
):
    """A Figure: the context of `frame` (a one-frame Samples; in `scene`'s real colours in its
    `window`, default the door's, when the frame's scene is given), then one panel per (label,
    reward [H, W]) on a shared colour scale over the free cells."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    free = frame.free[0]
    values = torch.stack([r for _, r in rewards])
    vmin, vmax = values[:, free].min().item(), values[:, free].max().item()
    fig = Figure(figsize=(3.6 * (1 + len(rewards)) + 0.8, 3.8), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 1 + len(rewards), squeeze=False)[0]
    _context(axes[0], frame, channels, scene, window)
    _paths(axes[0], frame, None)
    _humans(axes[0], frame)
    for ax, (label, reward) in zip(axes[1:], rewards):
        ax.set_facecolor("0.55")  # walls show through the mask
        image = ax.imshow(
            np.ma.masked_array(reward.numpy(), ~free.numpy()), cmap="viridis", vmin=vmin, vmax=vmax, origin="lower"
        )
        plan = most_likely_path(reward[None], free[None], frame.paths[0, 0, 0][None], frame.horizon)[0]
        _paths(ax, frame, plan)
        _humans(ax, frame)
        maxima = count_local_maxima(reward[None], free[None]).item()
        tv = total_variation(reward[None], free[None]).item()
        ax.set_title(f"{label}\nlocal maxima {maxima}, total variation {tv:.3f}", fontsize=8)
    axes[-1].legend(loc="lower left", fontsize=6)
    fig.colorbar(image, ax=list(axes[1:]), shrink=0.8, label="reward")
    for ax in axes:
        ax.set_xticks([]), ax.set_yticks([])
    return fig


def plot_reward_maps(dataset, index: int, runs: list[Path], out: Path, scene=None, window=None) -> None:
    """Predict frame `index` of `dataset` with each run's checkpoint (one or two) and draw it
    (its top-down panel in `scene`'s real colours, in the frame's `window`, default the door's,
    when the frame's scene is given)."""
    if len(runs) > 2:
        raise InputError(None, "--checkpoint", f"at most two, got {len(runs)}")
    n = len(dataset.samples)
    if not 0 <= index < n:
        raise InputError(None, "--index", f"must be in [0, {n}), got {index}")
    frame = dataset.samples.select(torch.tensor([index]))
    rewards = []
    for run in runs:
        model = load_reward_model(run)
        if model.net.config.in_channels != frame.features.shape[1]:
            raise InputError(
                run / "config.json",
                "net.in_channels",
                f"{model.net.config.in_channels} but {dataset.path} has {frame.features.shape[1]} channels",
            )
        rewards.append((_label(run, model.config), predict_reward(model.net, frame.features)[0]))
    save_figure(reward_figure(frame, dataset.meta.channels, rewards, scene, window), out, dpi=110)


def plot_reward_maps_from_log(log, scene, runs: list[Path], out: Path, fraction: float = 1 / 3) -> bool:
    """The same as `plot_reward_maps` for the moment `fraction` of the way through a run's log.

    The frame is built with the dataset builder's own code (`smedirl.dataset.demo_samples`), in
    the feature set of the first run's checkpoint. Returns False (and draws nothing) when the
    robot never stood in a free cell of an IRL window.
    """
    from smedirl.dataset import DatasetOptions, demo_samples
    from smedirl.irl.data import Dataset, DatasetMeta

    feature_set = load_reward_model(runs[0]).feature_set
    if feature_set is None:
        raise InputError(Path(runs[0]) / "config.json", "channels", "none of the shipped feature sets")
    tensors = demo_samples(scene, log, 0, DatasetOptions(features=feature_set.value))
    if len(tensors["frame"]) == 0:
        return False
    target = fraction * (len(log.time) - 1)
    index = int((tensors["frame"] - target).abs().argmin())
    samples = Samples(**tensors)
    meta = DatasetMeta(tuple(c.value for c in feature_set.channels), samples.horizon, "log")
    window = scene.window_at(log.robot_position[int(tensors["frame"][index])])
    plot_reward_maps(Dataset(samples, meta, "", Path("<log>")), index, runs, out, scene, window)
    return True
