"""The per-run terms behind `smedirl.metrics` that read motion and the scene: kinematics,
time to collision, clearing distance and the yielding terms (who went through the passage
where the robot met a human first, the robot's wait before it). Definitions: docs/metrics.md."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from smedirl.scene import Door, Scene, path_field

STILL_SPEED = 0.05  # m/s: below this the robot stands (stalled, waiting)
PROGRESS_DISTANCE = 0.1  # m: the least progress towards the goal over PROGRESS_SECONDS
PROGRESS_SECONDS = 5.0  # s
COMPLIANCE_DISTANCE = 0.5  # m, surface to surface (Francis et al. 2023's space compliance)


def speeds(p: np.ndarray, dt: float) -> np.ndarray:
    """[S-1] speed over each step (m/s)."""
    return np.linalg.norm(np.diff(p, axis=0), axis=1) / dt


def derivative_norms(p: np.ndarray, dt: float, order: int) -> np.ndarray:
    """Magnitudes of the `order`-th finite difference of positions / dt^order (speed, acceleration,
    jerk for 1, 2, 3); empty when the run is too short."""
    if len(p) <= order:
        return np.zeros(0)
    return np.linalg.norm(np.diff(p, n=order, axis=0) / dt**order, axis=1)


def mean_and_max(values: np.ndarray) -> tuple[float, float]:
    """(mean, max) of `values`, (0, 0) when there are none."""
    return (float(values.mean()), float(values.max())) if len(values) else (0.0, 0.0)


def time_to_collision(
    rp: np.ndarray, rv: np.ndarray, hp: np.ndarray, hv: np.ndarray, reach: float, pad: float = 0.0
) -> np.ndarray:
    """[S] seconds until the two disks (centre distance `reach` at touch) would touch if both
    kept their velocity, +inf when they would not; 0 where they already touch. The collision
    threshold can be loosened by `pad` m."""
    dp, dv = hp - rp, hv - rv
    touch = reach - pad
    a = np.einsum("ij,ij->i", dv, dv)
    b = np.einsum("ij,ij->i", dp, dv)
    c = np.einsum("ij,ij->i", dp, dp) - touch * touch
    disc = b * b - a * c
    out = np.full(len(dp), math.inf)
    closing = (b < 0) & (disc >= 0) & (a > 1e-12)
    out[closing] = (-b[closing] - np.sqrt(disc[closing])) / a[closing]
    out[c <= 0] = 0.0
    return np.maximum(out, 0.0)


def failure_to_progress(robot: np.ndarray, goal: np.ndarray, success: bool, dt: float) -> bool:
    """No success, and over the last PROGRESS_SECONDS the robot's straight-line distance to its
    goal shrank by less than PROGRESS_DISTANCE."""
    if success:
        return False
    n = min(len(robot) - 1, int(round(PROGRESS_SECONDS / dt)))
    to_goal = np.linalg.norm(robot - goal, axis=1)
    return bool(to_goal[-1 - n] - to_goal[-1] < PROGRESS_DISTANCE)


def stalled(robot: np.ndarray, goal: np.ndarray, tolerance: float, dt: float) -> np.ndarray:
    """[S-1] bool per step: the robot moved slower than STILL_SPEED away from its goal."""
    away = np.linalg.norm(robot[1:] - goal, axis=1) > tolerance
    return (speeds(robot, dt) < STILL_SPEED) & away


def shortest_path(scene: Scene, radius: float, start, goal) -> float:
    """Length (m) of the shortest collision-free path from start to goal on the scene's grid."""
    return float(path_field(scene, radius, np.asarray(goal, dtype=float)).distance_at(start))


def spl(success: bool, path: float, shortest: float) -> float:
    """Success weighted by path length: success x L* / max(L, L*)."""
    if not success or not math.isfinite(shortest):
        return 0.0
    return float(shortest / max(path, shortest, 1e-12))


def clearing_distances(scene: Scene, robot: np.ndarray, radius: float) -> tuple[float, float]:
    """(min, mean) over the run of the robot body's distance to the nearest obstacle (m)."""
    surface = scene.clearance_at(robot) - radius
    return float(surface.min()), float(surface.mean())


def crossing_time(door: Door, p: np.ndarray, times: np.ndarray) -> float:
    """First time (s) the agent's centre crosses the door's wall line within the door (the
    first row on the other side; the line itself counts as the +1 side, as in `Door.side`);
    NaN if never."""
    offset = p - door.center
    across = offset @ door.normal
    along = np.abs(offset @ door.wall_direction)
    side = across >= 0
    changed = np.nonzero((side[1:] != side[:-1]) & (along[1:] <= door.width / 2))[0]
    return float(times[changed[0] + 1]) if len(changed) else math.nan


def passage_crossings(scene: Scene, p: np.ndarray, times: np.ndarray) -> list[float]:
    """The agent's first crossing time of each of the scene's passages (`crossing_time`)."""
    return [crossing_time(d, p, times) for d in scene.passages]


def shared_crossing(scene: Scene, robot: np.ndarray, human: np.ndarray, times: np.ndarray) -> tuple[float, float]:
    """(robot, human) crossing times of the passage where the two met: of the passages both
    crossed, the one where their crossings were closest in time; else the first passage either
    crossed (the other's time NaN); (NaN, NaN) if neither crossed any."""
    return met_crossing(scene, robot, human[:, None], times)


def met_crossing(scene: Scene, robot: np.ndarray, humans: np.ndarray, times: np.ndarray) -> tuple[float, float]:
    """(robot, human) crossing times where the robot met a human (`humans` [S, N, 2]): of the
    (passage, human) pairs where both crossed it, the one whose crossings were closest in time;
    else the first passage the robot or a human crossed, with the earliest human's time there
    (NaN where none); (NaN, NaN) if nobody crossed any."""
    robot_times = passage_crossings(scene, robot, times)
    human_times = [passage_crossings(scene, humans[:, k], times) for k in range(humans.shape[1])]
    both = [(r, h) for hs in human_times for r, h in zip(robot_times, hs) if math.isfinite(r) and math.isfinite(h)]
    if both:
        return min(both, key=lambda rh: abs(rh[0] - rh[1]))
    for i, r in enumerate(robot_times):
        crossed = [hs[i] for hs in human_times if math.isfinite(hs[i])]
        if math.isfinite(r) or crossed:
            return r, min(crossed, default=math.nan)
    return math.nan, math.nan


def first_through(robot_crossing: float, human_crossing: float) -> str:
    """Whichever crossed first, "robot" or "human" (a NaN time: never); "" if neither did."""
    if not (math.isfinite(robot_crossing) or math.isfinite(human_crossing)):
        return ""
    robot_first = not math.isfinite(human_crossing) or (
        math.isfinite(robot_crossing) and robot_crossing < human_crossing
    )
    return "robot" if robot_first else "human"


@dataclass(frozen=True)
class Yielding:
    """Who went through the door first and how the robot waited before its own crossing."""

    first_through: str  # "robot", "human" or "" (neither crossed)
    robot_crossing: float  # s, NaN if never
    human_crossing: float  # s, NaN if never
    wait_time: float  # s the robot stood still before its crossing (or the end)
    wait_x: float  # m, the robot's position during its longest stand before the crossing
    wait_y: float  # (NaN if it never stood still)


def yielding(scene: Scene, robot: np.ndarray, humans: np.ndarray, times: np.ndarray, still: np.ndarray) -> Yielding:
    """The yielding terms of one run at the passage where the robot met a human (`met_crossing`,
    `humans` [S, N, 2]); `still` is the per-step stalled mask (`stalled`)."""
    rc, hc = met_crossing(scene, robot, humans, times)
    before = still[: int(np.searchsorted(times[1:], rc))] if math.isfinite(rc) else still
    dt = float(times[1] - times[0]) if len(times) > 1 else 0.0
    start, length = longest_run(before)
    x = y = math.nan
    if length:
        x, y = (float(v) for v in robot[start + 1 : start + 1 + length].mean(axis=0))
    return Yielding(first_through(rc, hc), rc, hc, float(before.sum() * dt), x, y)


def longest_run(mask: np.ndarray) -> tuple[int, int]:
    """(start, length) of the longest stretch of True in `mask`; (0, 0) if none."""
    best, start = (0, 0), None
    for i, v in enumerate(np.append(mask, False)):
        if v and start is None:
            start = i
        elif not v and start is not None:
            if i - start > best[1]:
                best = (start, i - start)
            start = None
    return best


def count_runs(mask: np.ndarray) -> int:
    """How many separate stretches of True `mask` holds."""
    m = np.asarray(mask, dtype=bool)
    return int(m[0] + np.count_nonzero(m[1:] & ~m[:-1])) if len(m) else 0
