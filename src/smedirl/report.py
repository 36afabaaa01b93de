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


def expert_ratios(metrics: list[EpisodeMetrics], policy: str, expert: str = "expert") -> list[float]:
    """The robot's time over the expert's on each (episode, run) where both succeeded."""
    ref = {(m.episode, m.run): m.robot_time for m in metrics if m.policy == expert and m.success}
    return [m.robot_time / ref[(m.episode, m.run)] for m in metrics
            if m.policy == policy and m.success and (m.episode, m.run) in ref]


MANNERS_HEAD = ("success | collisions | contact | min distance (m) | intrusion | intimate time (s) | "
                "personal time (s) | human delay (s) | time vs expert")


def manners_cells(metrics: list[EpisodeMetrics], policies: set[str]) -> list[str]:
    """Table cells of `policies`' runs pooled: success and contact rate, collisions, median min
    distance, mean intrusion and zone times, median human delay and time against the expert.

    Intrusion and zone times are means over runs (a median would hide rare close passes)."""
    ms = [m for m in metrics if m.policy in policies]
    ratio = _median(r for p in policies for r in expert_ratios(metrics, p))
    return [f"{100 * np.mean([m.success for m in ms]):.0f} %", str(sum(m.collision for m in ms)),
            f"{100 * np.mean([m.contact for m in ms]):.0f} %", f"{_median(m.min_distance for m in ms):.2f}",
            f"{100 * np.mean([m.intrusion for m in ms]):.1f} %",
            f"{np.mean([m.intimate_time for m in ms]):.2f}", f"{np.mean([m.personal_time for m in ms]):.2f}",
            f"{_median(m.human_delay for m in ms if m.success):.2f}", f"{ratio:.2f}"]


def policy_table(metrics: list[EpisodeMetrics], conflicts: set[str], timeout: float) -> str:
    """Markdown: per policy its manners (`manners_cells`), deadlocks, conflict times, plan deviation."""
    head = (f"| policy | {MANNERS_HEAD} | deadlock ever | conflict robot time (s) | "
            "conflict human time (s) | plan deviation (m) |")
    lines = [head, _rule(head)]
    for policy in dict.fromkeys(m.policy for m in metrics):
        ms = [m for m in metrics if m.policy == policy]
        rt, ht = conflict_times(metrics, {policy}, conflicts, timeout)
        cells = [policy, *manners_cells(metrics, {policy}),
                 f"{100 * np.mean([m.deadlock_ever for m in ms]):.0f} %", f"{rt:.1f}", f"{ht:.1f}",
                 f"{_median(m.plan_deviation for m in ms):.3f}"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def method_table(metrics: list[EpisodeMetrics], models: dict[str, list[str]]) -> str:
    """Markdown: per learned method one row per seed (its manners), then the seeds pooled."""
    head = f"| method | seed | {MANNERS_HEAD} |"
    lines = [head, _rule(head)]
    for method, policies in models.items():
        for k, policy in enumerate(policies):
            lines.append(f"| {method} | {k} | " + " | ".join(manners_cells(metrics, {policy})) + " |")
        lines.append(f"| {method} | pooled | " + " | ".join(manners_cells(metrics, set(policies))) + " |")
    return "\n".join(lines) + "\n"


def _rule(head: str) -> str:
    return "|" + "|".join(["---"] * (head.count("|") - 1)) + "|"
