"""The paper's result figures, from evaluation metrics: success per episode, conflict times."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from smedirl.metrics import EpisodeMetrics


def _figure(width: float, height: float) -> Figure:
    fig = Figure(figsize=(width, height))
    FigureCanvasAgg(fig)
    return fig


def _policies(metrics: list[EpisodeMetrics]) -> list[str]:
    return list(dict.fromkeys(m.policy for m in metrics))


def short_name(policy: str) -> str:
    """A policy spec shortened for legends (irl:runs/smedirl_s0 -> irl:smedirl_s0)."""
    name, _, arg = policy.partition(":")
    return f"{name}:{Path(arg).name}" if arg else name


def plot_success_per_episode(metrics: list[EpisodeMetrics], out: Path) -> None:
    """Grouped bars: success rate of every policy on every episode (the paper's Fig. success)."""
    policies = _policies(metrics)
    episodes = list(dict.fromkeys(m.episode for m in metrics))
    fig = _figure(max(6.0, 0.7 * len(episodes) + 2), 3.2)
    ax = fig.add_subplot(1, 1, 1)
    width = 0.8 / len(policies)
    for k, policy in enumerate(policies):
        rates = [np.mean([m.success for m in metrics if m.policy == policy and m.episode == e] or [0])
                 for e in episodes]
        ax.bar(np.arange(len(episodes)) + (k - (len(policies) - 1) / 2) * width, rates, width,
               label=short_name(policy))
    ax.set_xticks(np.arange(len(episodes)), episodes, rotation=45, ha="right", fontsize=8)
    ax.set_ylabel("success rate")
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=7, ncol=min(len(policies), 5), loc="lower left")
    fig.tight_layout()
    fig.savefig(out, dpi=130)


def plot_conflict_times(metrics: list[EpisodeMetrics], conflicts: set[str], timeout: float,
                        out: Path) -> None:
    """Robot and human time on the conflict episodes, per policy; a failed run counts as the timeout."""
    policies = _policies(metrics)
    fig = _figure(max(6.0, 1.3 * len(policies) + 2), 3.4)
    for panel, (field, label) in enumerate((("robot_time", "robot time (s)"), ("human_time", "human time (s)"))):
        ax = fig.add_subplot(1, 2, panel + 1)
        data = []
        for policy in policies:
            values = [getattr(m, field) if m.success else timeout
                      for m in metrics if m.policy == policy and m.episode in conflicts]
            data.append(values or [np.nan])
        ax.boxplot(data, showfliers=True)
        ax.set_xticks(np.arange(1, len(policies) + 1), [short_name(p) for p in policies],
                      rotation=30, ha="right", fontsize=7)
        ax.set_ylabel(label)
        ax.set_title(f"{label.split(' (')[0]} on conflict episodes", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
