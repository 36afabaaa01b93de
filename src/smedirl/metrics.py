"""Social navigation metrics from a trajectory log alone (so they also work on recorded data).

Definitions (d_t = surface distance robot-human at step t: centre distance minus both radii):

| metric | definition |
|---|---|
| success | both agents reached their goals before the time limit, no collision |
| collision | some step with d_t < -tolerance, or an agent inside an obstacle (the run's status) |
| timeout | the time limit was reached |
| deadlock_ever | at some step both agents moved < 0.1 m over the last 5 s (50 steps) while neither was at its goal and the human had started walking 5 s before |
| deadlock_end | that holds at the last step (stuck at the end) |
| robot_time / human_time | first time each reached its goal (s; NaN if never) |
| human_delay | human_time minus the same human's time walking alone (s) |
| robot_path / human_path | sum of step lengths (m) |
| min_distance | min over t of d_t (m) |
| contact | min_distance < 0.10 m: the robot came close enough to touch |
| intrusion | share of steps with d_t < 0.45 m (Hall's intimate zone) |
| intimate_time / personal_time | seconds with d_t < 0.45 m / d_t < 1.2 m (Hall's intimate and personal zones) |
| robot_jerk | mean magnitude of the third finite difference of the robot's position / dt^3 (m/s^3) |
| plan_deviation | mean over policy periods of the distance between where the robot's plan would have put it (its waypoint, approached at up to its max speed for one period) and where ORCA actually took it (m): how much the safety layer had to step in |
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields

import numpy as np

from smedirl.sim.log import TrajectoryLog

STILL_DISTANCE = 0.1  # m
STILL_SECONDS = 5.0  # s
CONTACT_DISTANCE = 0.10  # m, surface to surface
INTIMATE_ZONE = 0.45  # m, Hall's intimate zone
PERSONAL_ZONE = 1.2  # m, Hall's personal zone


@dataclass(frozen=True)
class EpisodeMetrics:
    """Metrics of one run (see the module docstring for the definitions)."""

    policy: str
    episode: str
    run: int
    status: str
    success: bool
    collision: bool
    timeout: bool
    deadlock_ever: bool
    deadlock_end: bool
    robot_time: float
    human_time: float
    human_delay: float
    robot_path: float
    human_path: float
    min_distance: float
    contact: bool
    intrusion: float
    intimate_time: float
    personal_time: float
    robot_jerk: float
    plan_deviation: float

    def row(self) -> dict:
        """The metrics as a flat dict (one CSV row)."""
        return asdict(self)


METRIC_NAMES = [f.name for f in fields(EpisodeMetrics)]


def still_mask(log: TrajectoryLog) -> np.ndarray:
    """[S] bool: the deadlock condition at every step (see the module docstring)."""
    n = int(round(STILL_SECONDS / log.dt))
    s = len(log.time)
    mask = np.zeros(s, dtype=bool)
    if s <= n:
        return mask
    ep = log.meta["episode"]
    tol = log.meta["config"]["goal_tolerance"]
    dr = np.linalg.norm(log.robot_position[n:] - log.robot_position[:-n], axis=1)
    dh = np.linalg.norm(log.human_position[n:] - log.human_position[:-n], axis=1)
    r_goal = np.linalg.norm(log.robot_position[n:] - ep["robot"]["goal"], axis=1) <= tol
    h_goal = np.linalg.norm(log.human_position[n:] - ep["human"]["goal"], axis=1) <= tol
    walking = log.time[:-n] >= ep["human"]["delay"]
    mask[n:] = (dr < STILL_DISTANCE) & (dh < STILL_DISTANCE) & ~r_goal & ~h_goal & walking
    return mask


def surface_gap(log: TrajectoryLog) -> np.ndarray:
    """[S] surface distance robot-human at every step (m): centre distance minus both radii."""
    radii = log.meta["radii"]
    return np.linalg.norm(log.robot_position - log.human_position, axis=1) - radii["robot"] - radii["human"]


def episode_metrics(log: TrajectoryLog) -> EpisodeMetrics:
    """All metrics of one run."""
    meta = log.meta
    gap = surface_gap(log)
    stuck = still_mask(log)
    status = meta["outcome"]["status"]
    robot_time = _nan(meta["robot_goal_time"])
    human_time = _nan(meta["human_goal_time"])
    return EpisodeMetrics(
        policy=meta["policy"],
        episode=meta["episode"]["id"],
        run=int(meta["run"]),
        status=status,
        success=status == "success",
        collision=status == "collision",
        timeout=status == "timeout",
        deadlock_ever=bool(stuck.any()),
        deadlock_end=bool(stuck[-1]),
        robot_time=robot_time,
        human_time=human_time,
        human_delay=human_time - _nan(meta["human_solo_time"]),
        robot_path=_path_length(log.robot_position),
        human_path=_path_length(log.human_position),
        min_distance=float(gap.min()),
        contact=bool(gap.min() < CONTACT_DISTANCE),
        intrusion=float(np.mean(gap < INTIMATE_ZONE)),
        intimate_time=float(np.sum(gap < INTIMATE_ZONE) * log.dt),
        personal_time=float(np.sum(gap < PERSONAL_ZONE) * log.dt),
        robot_jerk=_jerk(log.robot_position, log.dt),
        plan_deviation=plan_deviation(log),
    )


def plan_deviation(log: TrajectoryLog) -> float:
    """Mean distance (m) between the planned and the executed position after each policy period."""
    deviation = plan_deviations(log)[1]
    return float(deviation.mean()) if len(deviation) else 0.0


def plan_deviations(log: TrajectoryLog) -> tuple[np.ndarray, np.ndarray]:
    """Per policy period: its start time (s) and how far (m) the executed position after it
    departed from the planned one (the waypoint approached at up to max speed for a period)."""
    cfg = log.meta["config"]
    k = int(round(cfg["policy_period"] / cfg["dt"]))
    reach = cfg["robot_max_speed"] * cfg["policy_period"]
    ticks = np.arange(0, len(log.time) - k, k)
    p = log.robot_position[ticks]
    step = log.waypoint[ticks + 1] - p
    d = np.linalg.norm(step, axis=1, keepdims=True)
    intended = p + step * np.minimum(1.0, reach / np.maximum(d, 1e-12))
    return log.time[ticks], np.linalg.norm(log.robot_position[ticks + k] - intended, axis=1)


def _nan(x) -> float:
    return math.nan if x is None else float(x)


def _path_length(p: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


def _jerk(p: np.ndarray, dt: float) -> float:
    if len(p) < 4:
        return 0.0
    third = np.diff(p, n=3, axis=0) / dt**3
    return float(np.linalg.norm(third, axis=1).mean())


SUMMARY_MEDIANS = (
    "robot_time",
    "human_time",
    "human_delay",
    "min_distance",
    "intrusion",
    "intimate_time",
    "personal_time",
    "robot_jerk",
    "plan_deviation",
)
SUMMARY_RATES = ("success", "collision", "contact", "timeout", "deadlock_ever", "deadlock_end")


def summarize(metrics: list[EpisodeMetrics]) -> dict[str, dict]:
    """Per policy: run count, rates of success/collision/contact/timeout/deadlocks and medians.

    Times are medians over successful runs only (a failed run has no arrival time); the
    other medians are over all runs. Quartiles and the mean are given beside each median.
    """
    out: dict[str, dict] = {}
    for policy in dict.fromkeys(m.policy for m in metrics):
        ms = [m for m in metrics if m.policy == policy]
        s: dict = {"runs": len(ms)}
        for flag in SUMMARY_RATES:
            s[f"{flag}_rate"] = float(np.mean([getattr(m, flag) for m in ms]))
        ok = [m for m in ms if m.success]
        for name in SUMMARY_MEDIANS:
            pool = ok if name in ("robot_time", "human_time", "human_delay") else ms
            values = np.array([getattr(m, name) for m in pool], dtype=float)
            values = values[np.isfinite(values)]
            if len(values):
                q1, med, q3 = np.percentile(values, [25, 50, 75])
                s[name] = {"median": float(med), "q1": float(q1), "q3": float(q3), "mean": float(values.mean())}
            else:
                s[name] = {"median": None, "q1": None, "q3": None, "mean": None}
        out[policy] = s
    return out
