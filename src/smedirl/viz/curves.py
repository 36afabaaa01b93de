"""A training run's learning curves: NLL and held-out accuracies per epoch (`smedirl train`)."""

from __future__ import annotations

from pathlib import Path

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from smedirl.io_utils import save_figure


def plot_curves(history: list[dict], path: Path) -> None:
    """Plot NLL (train and held-out) and held-out accuracies per epoch into `path` (PNG)."""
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
    save_figure(fig, path, dpi=100)
