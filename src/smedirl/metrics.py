"""Social navigation metrics from a trajectory log (plus the scene for the terms that need
walls or the door), so they also work on recorded data. Every column is defined, with its
formula, in docs/metrics.md; the motion and yielding terms are computed in
`smedirl.motion_metrics`.

A run has 1 to MAX_HUMANS humans. `episode_metrics` gives one row per run (metrics.csv): the
robot-human terms are taken against the nearest human at each step, the humans' times are the
last arrival and the largest delay, their path the total. `human_metrics` gives one row per
human of the run (humans.csv): its own arrival, delay, path, closest approach to the robot and
crossing."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields

import numpy as np

from smedirl import motion_metrics as mm
from smedirl.scene import Scene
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
    robot_speed_mean: float
    robot_speed_max: float
    robot_accel_mean: float
    robot_accel_max: float
    robot_jerk_max: float
    failure_to_progress: bool
    stalled_time: float
    spl: float
    clearing_min: float
    clearing_mean: float
    space_compliance: float
    min_ttc: float
    aggregated_time: float
    first_through: str
    robot_crossing: float
    human_crossing: float
    wait_time: float
    wait_x: float
    wait_y: float
    deadlocks: int

    def row(self) -> dict:
        """The metrics as a flat dict (one CSV row)."""
        return asdict(self)


METRIC_NAMES = [f.name for f in fields(EpisodeMetrics)]


@dataclass(frozen=True)
class HumanMetrics:
    """One human's metrics in one run (docs/metrics.md, "Per human"). With one human each
    column equals the `EpisodeMetrics` column of the same name."""

    policy: str
    episode: str
    run: int
    human: int  # its index in the episode's humans, from 0
    human_model: str
    human_time: float
    human_solo_time: float
    human_delay: float
    human_path: float
    min_distance: float
    first_through: str
    robot_crossing: float
    human_crossing: float

    def row(self) -> dict:
        """The metrics as a flat dict (one CSV row)."""
        return asdict(self)


HUMAN_METRIC_NAMES = [f.name for f in fields(HumanMetrics)]


def still_mask(log: TrajectoryLog) -> np.ndarray:
    """[S] bool: the deadlock condition at every step (docs/metrics.md): the robot and some
    human that has walked for STILL_SECONDS both stood, neither at its goal."""
    n = int(round(STILL_SECONDS / log.dt))
    s = len(log.time)
    mask = np.zeros(s, dtype=bool)
    if s <= n:
        return mask
    ep = log.episode
    tol = log.meta["config"]["goal_tolerance"]
    goals = np.array([h.goal for h in ep.humans])
    delays = np.array([h.delay for h in ep.humans])
    hp = log.human_position
    dr = np.linalg.norm(log.robot_position[n:] - log.robot_position[:-n], axis=1)
    dh = np.linalg.norm(hp[n:] - hp[:-n], axis=2)
    r_goal = np.linalg.norm(log.robot_position[n:] - ep.robot_goal, axis=1) <= tol
    h_goal = np.linalg.norm(hp[n:] - goals, axis=2) <= tol
    walking = log.time[:-n, None] >= delays
    mask[n:] = (dr < STILL_DISTANCE) & ~r_goal & np.any((dh < STILL_DISTANCE) & ~h_goal & walking, axis=1)
    return mask


def surface_gaps(log: TrajectoryLog) -> np.ndarray:
    """[S, N] surface distance between the robot and each human at every step (m): centre
    distance minus both radii."""
    radii = log.meta["radii"]
    centre = np.linalg.norm(log.robot_position[:, None] - log.human_position, axis=2)
    return centre - radii["robot"] - radii["human"]


def surface_gap(log: TrajectoryLog) -> np.ndarray:
    """[S] surface distance between the robot and the nearest human at every step (m)."""
    return surface_gaps(log).min(axis=1)


def episode_metrics(log: TrajectoryLog, scene: Scene | None = None) -> EpisodeMetrics:
    """All metrics of one run. The terms that need the scene (spl, clearing distance, door
    crossings, waits) are NaN without one (first_through "")."""
    meta = log.meta
    episode = log.episode
    gap = surface_gap(log)
    stuck = still_mask(log)
    goal = episode.robot_goal
    stalled = mm.stalled(log.robot_position, goal, meta["config"]["goal_tolerance"], log.dt)
    status = meta["outcome"]["status"]
    robot_time = _nan(meta["robot_goal_time"])
    human_time = last_arrival(meta["human_goal_time"])
    robot_path = _path_length(log.robot_position)
    return EpisodeMetrics(
        policy=meta["policy"],
        episode=episode.id,
        run=int(meta["run"]),
        status=status,
        success=status == "success",
        collision=status == "collision",
        timeout=status == "timeout",
        deadlock_ever=bool(stuck.any()),
        deadlock_end=bool(stuck[-1]),
        robot_time=robot_time,
        human_time=human_time,
        human_delay=_nan_max(human_delays(log)),
        robot_path=robot_path,
        human_path=sum(human_paths(log)),
        min_distance=float(gap.min()),
        contact=bool(gap.min() < CONTACT_DISTANCE),
        intrusion=float(np.mean(gap < INTIMATE_ZONE)),
        intimate_time=float(np.sum(gap < INTIMATE_ZONE) * log.dt),
        personal_time=float(np.sum(gap < PERSONAL_ZONE) * log.dt),
        plan_deviation=plan_deviation(log),
        **_motion_terms(log, goal, stalled),
        space_compliance=float(np.mean(gap >= mm.COMPLIANCE_DISTANCE)),
        aggregated_time=robot_time + human_time,
        deadlocks=mm.count_runs(stuck),
        **_scene_terms(log, scene, goal, stalled, robot_path),
    )


def human_metrics(log: TrajectoryLog, scene: Scene | None = None) -> list[HumanMetrics]:
    """One row per human of the run (`HumanMetrics`, docs/metrics.md); the crossings need the
    scene (NaN without one, first_through "")."""
    meta = log.meta
    episode = log.episode
    nearest = surface_gaps(log).min(axis=0)
    delays, paths = human_delays(log), human_paths(log)
    crossings = [_pair_crossing(log, scene, k) for k in range(log.humans)]
    return [
        HumanMetrics(
            policy=meta["policy"],
            episode=episode.id,
            run=int(meta["run"]),
            human=k,
            human_model=str(meta["human_model"][k]),
            human_time=_nan(meta["human_goal_time"][k]),
            human_solo_time=_nan(meta["human_solo_time"][k]),
            human_delay=delays[k],
            human_path=paths[k],
            min_distance=float(nearest[k]),
            first_through=mm.first_through(*crossings[k]),
            robot_crossing=crossings[k][0],
            human_crossing=crossings[k][1],
        )
        for k in range(log.humans)
    ]


def _pair_crossing(log: TrajectoryLog, scene: Scene | None, k: int) -> tuple[float, float]:
    """(robot, human k) crossing times at the passage where the two met (NaN without a scene)."""
    if scene is None:
        return math.nan, math.nan
    return mm.shared_crossing(scene, log.robot_position, log.human_position[:, k], log.time)


def last_arrival(times: list) -> float:
    """When the last human reached its goal (s; NaN if one never did), from the log's
    `human_goal_time` entries (null: never)."""
    return _nan_max([_nan(t) for t in times])


def human_delays(log: TrajectoryLog) -> list[float]:
    """Each human's delay (s): its arrival minus its time walking alone (NaN if either is missing)."""
    return [_nan(t) - _nan(solo) for t, solo in zip(log.meta["human_goal_time"], log.meta["human_solo_time"])]


def human_paths(log: TrajectoryLog) -> list[float]:
    """Each human's path length (m)."""
    return [_path_length(log.human_position[:, k]) for k in range(log.humans)]


def _motion_terms(log: TrajectoryLog, goal: np.ndarray, stalled: np.ndarray) -> dict:
    """Speed, acceleration and jerk statistics, progress, stalls (`stalled`: the per-step
    mask) and time to collision (the soonest over the humans at each step)."""
    p, dt, meta = log.robot_position, log.dt, log.meta
    speed = mm.mean_and_max(mm.derivative_norms(p, dt, 1))
    accel = mm.mean_and_max(mm.derivative_norms(p, dt, 2))
    jerk = mm.mean_and_max(mm.derivative_norms(p, dt, 3))
    reach = meta["radii"]["robot"] + meta["radii"]["human"]
    hp, hv = log.human_position, log.human_velocity
    ttc = [mm.time_to_collision(p, log.robot_velocity, hp[:, k], hv[:, k], reach) for k in range(log.humans)]
    return {
        "robot_jerk": jerk[0],
        "robot_speed_mean": speed[0],
        "robot_speed_max": speed[1],
        "robot_accel_mean": accel[0],
        "robot_accel_max": accel[1],
        "robot_jerk_max": jerk[1],
        "failure_to_progress": mm.failure_to_progress(p, goal, meta["outcome"]["status"] == "success", dt),
        "stalled_time": float(stalled.sum() * dt),
        "min_ttc": float(np.min(ttc)),
    }


def _scene_terms(
    log: TrajectoryLog, scene: Scene | None, goal: np.ndarray, stalled: np.ndarray, robot_path: float
) -> dict:
    """SPL, clearing distance, door crossings and the robot's wait (NaN without a scene); `goal`
    is the robot's."""
    if scene is None:
        names = ("spl", "clearing_min", "clearing_mean", "robot_crossing", "human_crossing", "wait_time", "wait_x")
        return {"first_through": "", "wait_y": math.nan, **dict.fromkeys(names, math.nan)}
    meta, p = log.meta, log.robot_position
    radius = meta["radii"]["robot"]
    shortest = mm.shortest_path(scene, radius, p[0], goal)
    clearing = mm.clearing_distances(scene, p, radius)
    y = mm.yielding(scene, p, log.human_position, log.time, stalled)
    return {
        "spl": mm.spl(meta["outcome"]["status"] == "success", robot_path, shortest),
        "clearing_min": clearing[0],
        "clearing_mean": clearing[1],
        "first_through": y.first_through,
        "robot_crossing": y.robot_crossing,
        "human_crossing": y.human_crossing,
        "wait_time": y.wait_time,
        "wait_x": y.wait_x,
        "wait_y": y.wait_y,
    }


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
    """A logged time as a float, NaN for null (never)."""
    return math.nan if x is None else float(x)


def _nan_max(values: list[float]) -> float:
    """The largest of `values`, NaN if any is NaN."""
    return math.nan if any(math.isnan(v) for v in values) else max(values)


def _path_length(p: np.ndarray) -> float:
    """Length (m) of the polyline through the rows of `p` [S, 2]."""
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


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
    "spl",
    "stalled_time",
    "wait_time",
    "min_ttc",
    "space_compliance",
    "clearing_min",
    "robot_speed_mean",
)
SUMMARY_RATES = ("success", "collision", "contact", "timeout", "deadlock_ever", "deadlock_end")
#: rates in the summary beside SUMMARY_RATES (the second, motion and yielding, table)
MOTION_RATES = ("failure_to_progress", "robot_first")


def summarize(metrics: list[EpisodeMetrics]) -> dict[str, dict]:
    """Per policy: run count, rates of success/collision/contact/timeout/deadlocks, failure to
    progress and of runs where the robot went through the door first, and medians.

    Times are medians over successful runs only (a failed run has no arrival time); the
    other medians are over all runs. Quartiles and the mean are given beside each median.
    """
    out: dict[str, dict] = {}
    for policy in dict.fromkeys(m.policy for m in metrics):
        ms = [m for m in metrics if m.policy == policy]
        s: dict = {"runs": len(ms)}
        for flag in SUMMARY_RATES + ("failure_to_progress",):
            s[f"{flag}_rate"] = float(np.mean([getattr(m, flag) for m in ms]))
        s["robot_first_rate"] = float(np.mean([m.first_through == "robot" for m in ms]))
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
