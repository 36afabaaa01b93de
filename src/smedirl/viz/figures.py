"""The paper's result figures from an evaluation folder: success per episode, conflict times,
a time-lapse of one conflict episode for every policy, and one animation per policy."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from smedirl.agents.registry import LEARNED
from smedirl.agents.spec import PolicySpec
from smedirl.evaluation import log_path, policy_label
from smedirl.fields import safe_name
from smedirl.io_utils import save_figure
from smedirl.metrics import EpisodeMetrics
from smedirl.report import conflict_runs
from smedirl.sim import load_log
from smedirl.viz.animate import render_log
from smedirl.viz.timelapse import plot_timelapse


def _figure(width: float, height: float) -> Figure:
    fig = Figure(figsize=(width, height))
    FigureCanvasAgg(fig)
    return fig


def _policies(metrics: list[EpisodeMetrics]) -> list[str]:
    return list(dict.fromkeys(m.policy for m in metrics))


def plot_success_per_episode(metrics: list[EpisodeMetrics], out: Path) -> None:
    """Grouped bars: success rate of every policy on every episode (the paper's Fig. success)."""
    policies = _policies(metrics)
    episodes = list(dict.fromkeys(m.episode for m in metrics))
    fig = _figure(max(6.0, 0.7 * len(episodes) + 2), 3.2)
    ax = fig.add_subplot(1, 1, 1)
    width = 0.8 / len(policies)
    for k, policy in enumerate(policies):
        rates = [
            np.mean([m.success for m in metrics if m.policy == policy and m.episode == e] or [False]) for e in episodes
        ]
        ax.bar(
            np.arange(len(episodes)) + (k - (len(policies) - 1) / 2) * width, rates, width, label=policy_label(policy)
        )
    ax.set_xticks(np.arange(len(episodes)), episodes, rotation=45, ha="right", fontsize=8)
    ax.set_ylabel("success rate")
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=7, ncol=min(len(policies), 5), loc="lower left")
    fig.tight_layout()
    save_figure(fig, out, dpi=130)


def plot_conflict_times(metrics: list[EpisodeMetrics], conflicts: set[str], timeout: float, out: Path) -> None:
    """Robot and human time on the conflict episodes, per policy; a failed run counts as the timeout."""
    policies = _policies(metrics)
    runs = [conflict_runs(metrics, {p}, conflicts, timeout) for p in policies]
    fig = _figure(max(6.0, 1.3 * len(policies) + 2), 3.4)
    for panel, label in enumerate(("robot time (s)", "human time (s)")):
        ax = fig.add_subplot(1, 2, panel + 1)
        ax.boxplot([r[panel] or [np.nan] for r in runs], showfliers=True)
        ax.set_xticks(
            np.arange(1, len(policies) + 1), [policy_label(p) for p in policies], rotation=30, ha="right", fontsize=7
        )
        ax.set_ylabel(label)
        ax.set_title(f"{label.split(' (')[0]} on conflict episodes", fontsize=9)
    fig.tight_layout()
    save_figure(fig, out, dpi=130)


def draw_evaluation_figures(
    out: Path, scene, episodes, policies, metrics, timeout: float, reward_pair: list[str] | None = None
) -> list[Path]:
    """The evaluation figures into out/figures; returns their paths.

    With two learned policies (`reward_pair`, by default the first two `irl` specs) it also
    draws both reward maps at the same moment of the first one's run of the shown episode.
    """
    figures = out / "figures"
    figures.mkdir(exist_ok=True)
    made = [figures / "success_per_episode.png", figures / "conflict_times.png", figures / "timelapse.png"]
    plot_success_per_episode(metrics, made[0])
    conflicts = {e.id for e in episodes if e.conflict}
    plot_conflict_times(metrics, conflicts, timeout, made[1])
    shown = next((e for e in episodes if e.conflict), episodes[0])
    logs = {policy_label(p): load_log(log_path(out, p, shown.id, 0)) for p in policies}
    plot_timelapse(logs, scene, (0.0, 0.25, 0.5, 0.75, 1.0), made[2])  # of each policy's own run
    for policy, log in zip(policies, logs.values()):
        path = figures / f"{safe_name(policy_label(policy))}_{safe_name(shown.id)}.gif"
        render_log(log, scene, path, stride=max(1, len(log.time) // 300))
        made.append(path)
    learned = reward_pair or [p for p in policies if PolicySpec.parse(p).name in LEARNED]
    if len(learned) >= 2:
        from smedirl.viz.rewards import plot_reward_maps_from_log

        runs = [Path(PolicySpec.parse(p).target) for p in learned[:2]]
        if plot_reward_maps_from_log(logs[policy_label(learned[0])], scene, runs, figures / "reward_maps.png"):
            made.append(figures / "reward_maps.png")
    return made


def plot_scaling(rows: list[dict], out: Path) -> None:
    """Success on the selection suite and test against the number of demonstrations, one dot per model."""
    fig = _figure(5.0, 3.2)
    ax = fig.add_subplot(1, 1, 1)
    sizes = sorted({r["demos"] for r in rows})
    for key, color in (("selection_success", "tab:blue"), ("test_success", "tab:orange")):
        ax.scatter([r["demos"] for r in rows], [r[key] for r in rows], color=color, alpha=0.5, s=18)
        ax.plot(
            sizes,
            [np.mean([r[key] for r in rows if r["demos"] == n]) for n in sizes],
            color=color,
            label=key.split("_")[0],
        )
    ax.set_xscale("log")
    ax.set_xticks(sizes, [str(n) for n in sizes])
    ax.set_xticks([], minor=True)  # no log-scale minor labels between the sizes
    ax.set_xlabel("expert demonstrations")
    ax.set_ylabel("success rate")
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, out, dpi=130)
