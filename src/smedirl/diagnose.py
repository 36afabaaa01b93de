"""Where a learned robot loses its distance to the humans: closest approaches replayed.

A run is deterministic in (episode, seed, run), so it can be replayed with a watcher that keeps
what the policy saw and chose at every policy period (for an IRL policy: its reward map and its
plan). The robot's distance at each moment is its surface distance to the nearest human
(`smedirl.metrics.surface_gap`; `surface_gaps` has one column per human). For a run that came
too close, `diagnose_run` finds:

- the moment of closest approach (minimum surface distance to the nearest human) and which
  human that was;
- the point of no return: the latest policy period, searched backwards from the closest
  approach in steps of `SEARCH_STEP` over at most `SEARCH_SPAN`, from which the privileged
  expert, taking over the learner's state (`smedirl.sim.Takeover`), still keeps every human
  out of the intimate zone (`KEEP` m). The learner's choices after it lost the distance;
- the expert's own run of the same (episode, seed, run), to show where it was at that moment;
- a cause, from the replay alone, over the interval from the point of no return to the closest
  approach:
  "orca": the executed motion departed from the plan by more than `ORCA_PUSH` m per period on
  average (the controller, or a human pushing through it, moved the robot);
  "waiting spot": the robot moved less than `STILL` m: it waited where a human had to pass;
  "timing": it kept moving into a human's way where the expert would have yielded.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smedirl.agents import make_policy
from smedirl.episodes import Episode
from smedirl.metrics import INTIMATE_ZONE, plan_deviations, surface_gap, surface_gaps
from smedirl.scene import Grid, Scene
from smedirl.sim import Observation, Policy, SimConfig, Takeover, TrajectoryLog, WaypointReplay, run_episode

KEEP = INTIMATE_ZONE  # m, the distance the expert must keep from the point of no return on
SEARCH_STEP = 0.4  # s between the takeover times tried
SEARCH_SPAN = 6.0  # s before the closest approach searched at most
ORCA_PUSH = 0.1  # m per period
STILL = 0.1  # m


@dataclass(frozen=True)
class Moment:
    """What the driving policy saw and chose at one policy call."""

    time: float
    robot: np.ndarray  # [2] m
    humans: np.ndarray  # [N, 2] m, every human's position
    waypoint: np.ndarray  # [2] m
    reward: np.ndarray | None  # [H, W] on `window` (IRL policies only)
    plan: np.ndarray | None  # [T + 1, 2] cells of `window` (IRL policies only)
    window: Grid | None = None  # the IRL window of `reward` and `plan`


@dataclass(frozen=True)
class Diagnosis:
    """One run's closest approach, explained (see the module docstring)."""

    log: TrajectoryLog  # the learner's run
    moments: list[Moment]  # one per policy call of the learner's run
    expert: TrajectoryLog  # the expert's own run of the same (episode, seed, run)
    closest: float  # s, time of the minimum surface distance (to the nearest human)
    human: int  # index of the human nearest the robot at the closest approach
    no_return: float | None  # s, the point of no return (None: none within the search span)
    correction: TrajectoryLog | None  # the expert's takeover at the point of no return
    cause: str

    def moment_at(self, t: float) -> Moment:
        """The last policy call at or before `t`."""
        return [m for m in self.moments if m.time <= t + 1e-9][-1]


def closest_approach(log: TrajectoryLog) -> tuple[int, int]:
    """(step, human) of the run's closest approach: the step of the minimum surface distance to
    the nearest human (the first such step), and that human's index (the lower on a tie)."""
    gaps = surface_gaps(log)
    step = int(np.argmin(gaps.min(axis=1)))
    return step, int(np.argmin(gaps[step]))


def replay(
    scene: Scene, episode: Episode, policy: Policy, seed: int, run: int, config: SimConfig = SimConfig()
) -> tuple[TrajectoryLog, list[Moment]]:
    """Run `policy` again on (episode, seed, run), keeping every policy call as a `Moment`."""
    moments: list[Moment] = []

    def watch(obs: Observation, driver: Policy, waypoint: tuple[float, float]) -> None:
        reward, plan, window = (getattr(driver, k, None) for k in ("reward", "plan", "window"))
        moments.append(
            Moment(
                obs.time,
                obs.robot_position.copy(),
                obs.human_position.copy(),
                np.asarray(waypoint, float),
                None if reward is None else reward.copy(),
                None if plan is None else plan.copy(),
                window,
            )
        )

    log = run_episode(scene, episode, policy, config, seed=seed, run=run, watch=watch)
    return log, moments


def diagnose_run(
    scene: Scene, episode: Episode, spec: str, seed: int, run: int, config: SimConfig = SimConfig()
) -> Diagnosis:
    """Replay one run of policy `spec` and explain its closest approach."""
    log, moments = replay(scene, episode, make_policy(spec), seed, run, config)
    expert = run_episode(scene, episode, make_policy("expert"), config, seed=seed, run=run)
    step, human = closest_approach(log)
    closest = float(log.time[step])
    no_return, correction = None, None
    period = config.policy_period
    t = np.floor(closest / period + 1e-9) * period
    waypoints = [(float(m.waypoint[0]), float(m.waypoint[1])) for m in moments]
    while t >= max(0.0, closest - SEARCH_SPAN) - 1e-9:
        fixed = run_episode(
            scene,
            episode,
            WaypointReplay(log.meta["policy"], waypoints),
            config,
            seed=seed,
            run=run,
            takeover=Takeover(make_policy("expert"), float(t)),
        )
        if surface_gap(fixed).min() >= KEEP:
            no_return, correction = float(t), fixed
            break
        t -= SEARCH_STEP
    return Diagnosis(
        log,
        moments,
        expert,
        closest,
        human,
        no_return,
        correction,
        _cause(log, no_return if no_return is not None else 0.0, closest),
    )


def _cause(log: TrajectoryLog, start: float, end: float) -> str:
    """What lost the distance between `start` and `end` (see the module docstring)."""
    rows = (log.time >= start - 1e-9) & (log.time <= end + 1e-9)
    times, deviation = plan_deviations(log)
    inside = (times >= start - 1e-9) & (times <= end + 1e-9)
    if inside.any() and deviation[inside].mean() > ORCA_PUSH:
        return "orca"
    p = log.robot_position[rows]
    if len(p) < 2 or np.linalg.norm(p[-1] - p[0]) < STILL:
        return "waiting spot"
    return "timing"


def worst_runs(metrics, policy: str, count: int) -> list[tuple[str, int, float]]:
    """(episode, run, min distance) of `policy`'s `count` runs with the smallest min distance."""
    ms = sorted((m for m in metrics if m.policy == policy), key=lambda m: m.min_distance)
    return [(m.episode, m.run, m.min_distance) for m in ms[:count]]
