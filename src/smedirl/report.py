"""The study's report: tables of the test results per policy and per learned method.

Conflict-episode times follow the paper's figure: a run that fails counts with the timeout
(120 s) as its time, so a policy that deadlocks cannot look fast by succeeding rarely.
"""

from __future__ import annotations

import numpy as np

from smedirl.metrics import EpisodeMetrics


def _median(values) -> float:
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    return float(np.median(v)) if len(v) else float("nan")


def conflict_runs(metrics: list[EpisodeMetrics], policies: set[str], conflicts: set[str],
                  timeout: float) -> tuple[list[float], list[float]]:
    """Robot and human time (s) of every run of `policies` on a conflict episode, failures = timeout."""
    ms = [m for m in metrics if m.policy in policies and m.episode in conflicts]
    return ([m.robot_time if m.success else timeout for m in ms],
            [m.human_time if m.success else timeout for m in ms])


def conflict_times(metrics: list[EpisodeMetrics], policies: set[str], conflicts: set[str],
                   timeout: float) -> tuple[float, float]:
    """Median robot and human time (s) of `policies`' runs on conflict episodes, failures = timeout."""
    robot, human = conflict_runs(metrics, policies, conflicts, timeout)
    return _median(robot), _median(human)


def time_vs_expert(metrics: list[EpisodeMetrics], policy: str, expert: str = "expert") -> float:
    """Median ratio of the robot's time to the expert's on the same (episode, run), both successful."""
    ref = {(m.episode, m.run): m.robot_time for m in metrics if m.policy == expert and m.success}
    ratios = [m.robot_time / ref[(m.episode, m.run)] for m in metrics
              if m.policy == policy and m.success and (m.episode, m.run) in ref]
    return _median(ratios)


def policy_table(metrics: list[EpisodeMetrics], conflicts: set[str], timeout: float) -> str:
    """Markdown: per policy success, collisions, conflict times, delay, intrusion, plan deviation."""
    head = ("| policy | success | collisions | deadlock ever | conflict robot time (s) | "
            "conflict human time (s) | human delay (s) | min distance (m) | intrusion | "
            "plan deviation (m) | time vs expert |")
    lines = [head, "|" + "|".join(["---"] * 11) + "|"]
    for policy in dict.fromkeys(m.policy for m in metrics):
        ms = [m for m in metrics if m.policy == policy]
        rt, ht = conflict_times(metrics, {policy}, conflicts, timeout)
        cells = [policy, f"{100 * np.mean([m.success for m in ms]):.0f} %",
                 str(sum(m.collision for m in ms)), f"{100 * np.mean([m.deadlock_ever for m in ms]):.0f} %",
                 f"{rt:.1f}", f"{ht:.1f}", f"{_median(m.human_delay for m in ms if m.success):.2f}",
                 f"{_median(m.min_distance for m in ms):.2f}", f"{100 * _median(m.intrusion for m in ms):.0f} %",
                 f"{_median(m.plan_deviation for m in ms):.3f}", f"{time_vs_expert(metrics, policy):.2f}"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def method_table(metrics: list[EpisodeMetrics], models: dict[str, list[str]], conflicts: set[str],
                 timeout: float) -> str:
    """Markdown: per learned method, success pooled over its seeds and the per-seed spread."""
    lines = ["| method | seeds | success (pooled) | success per seed | collisions | "
             "conflict robot time (s) | conflict human time (s) |", "|" + "|".join(["---"] * 7) + "|"]
    for method, policies in models.items():
        ms = [m for m in metrics if m.policy in policies]
        per_seed = [np.mean([m.success for m in metrics if m.policy == p]) for p in policies]
        rt, ht = conflict_times(metrics, set(policies), conflicts, timeout)
        lines.append(f"| {method} | {len(policies)} | {100 * np.mean([m.success for m in ms]):.0f} % | "
                     + ", ".join(f"{100 * s:.0f} %" for s in per_seed)
                     + f" | {sum(m.collision for m in ms)} | {rt:.1f} | {ht:.1f} |")
    return "\n".join(lines) + "\n"
