"""The "network inputs" figure: one sample's channels side by side, the target path on each."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from smedirl.errors import InputError
from smedirl.io_utils import save_figure


def plot_sample(dataset, index: int, out: Path) -> None:
    """Draw sample `index` of a `smedirl.irl.data.Dataset` into an image file."""
    samples = dataset.samples
    if not 0 <= index < len(samples):
        raise InputError(
            dataset.path if hasattr(dataset, "path") else None, "--index", f"must lie in [0, {len(samples)})"
        )
    feats = samples.features[index].numpy()
    path = samples.paths[index, 0].numpy()
    names = dataset.meta.channels
    cols = 4
    rows = int(np.ceil(len(names) / cols))
    fig = Figure(figsize=(3 * cols, 3 * rows))
    FigureCanvasAgg(fig)
    for k, name in enumerate(names):
        ax = fig.add_subplot(rows, cols, k + 1)
        ax.imshow(feats[k], origin="lower", cmap="viridis", interpolation="nearest")
        ax.plot(path[:, 1], path[:, 0], color="red", lw=1.5, marker=".", ms=3)
        ax.plot(path[0, 1], path[0, 0], "o", color="white", mec="red", ms=5)
        ax.set_title(name, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    demo, frame = int(samples.demo[index]), int(samples.frame[index])
    fig.suptitle(f"sample {index}: demo {demo}, frame {frame} (target path in red)")
    fig.tight_layout()
    save_figure(fig, out, dpi=100)
