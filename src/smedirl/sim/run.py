"""Running a policy through one episode and turning the run into a `TrajectoryLog`."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from smedirl.episodes import Episode, jittered, run_rng, run_seed
from smedirl.scene import Scene
from smedirl.sim.core import (
    HUMAN_POSITION,
    HUMAN_VELOCITY,
    ROBOT_POSITION,
    ROBOT_VELOCITY,
    WAYPOINT,
    SimConfig,
    Simulation,
    human_solo_time,
)
from smedirl.sim.interface import Observation, Policy
from smedirl.sim.log import Plans, TrajectoryLog, headings


@dataclass(frozen=True)
class Takeover:
    """Another policy drives from `time` (s) on: the expert correcting a learner, for instance."""

    policy: Policy
    time: float


#: Called at every policy call with what the driving policy saw, the policy and its waypoint.
Watcher = Callable[[Observation, Policy, tuple[float, float]], None]


def run_episode(
    scene: Scene,
    episode: Episode,
    policy: Policy,
    config: SimConfig = SimConfig(),
    seed: int = 0,
    run: int = 0,
    jitter: float = 1.0,
    takeover: Takeover | None = None,
    watch: Watcher | None = None,
) -> TrajectoryLog:
    """Simulate `policy` on `episode` as run `run` of seed `seed`; deterministic in both.

    With `takeover`, its policy (reset with the same task) drives from its time on, and the
    log's meta records it; `watch` sees every policy call. A policy with a `logged_plans()`
    method (the IRL policy) gives the log its replans (`TrajectoryLog.plans`) when that is not None.
    """
    ep = jittered(episode, scene, run_rng(seed, run, episode.id), jitter)
    sim = Simulation(scene, ep, config)
    task = sim.task(run_seed(seed, run, episode.id))
    policy.reset(task)
    if takeover is not None:
        takeover.policy.reset(task)
    driver = policy
    while not sim.done:
        if takeover is not None and sim.time >= takeover.time - 1e-9:
            driver = takeover.policy
        obs = sim.observation(driver.privileged)
        waypoint = driver.act(obs)
        if watch is not None:
            watch(obs, driver, waypoint)
        sim.advance(waypoint)
    logged = getattr(policy, "logged_plans", None)
    log = make_log(sim, policy.name, seed, run, logged() if logged is not None else None)
    if takeover is not None:
        log.meta["takeover"] = {"policy": takeover.policy.name, "time": takeover.time}
    return log


def make_log(sim: Simulation, policy_name: str, seed: int, run: int, plans: Plans | None = None) -> TrajectoryLog:
    """Package a finished simulation's state buffer and outcome (and the policy's `plans`) as a log."""
    s = sim.states[: sim.step_index + 1]
    ep, scene = sim.episode, sim.scene
    dt = sim.config.dt
    goal_dir = lambda a, b: math.atan2(b[1] - a[1], b[0] - a[0])  # noqa: E731
    meta = {
        "episode": ep.to_dict(),
        "seed": seed,
        "run": run,
        "scene": {"name": scene.name, "source": scene.source},
        "policy": policy_name,
        "human_model": sim.config.human_model,
        "config": dataclasses.asdict(sim.config),
        "radii": {"robot": scene.robot_radius, "human": scene.human_radius},
        "outcome": {"status": sim.status, "steps": sim.step_index, "duration": sim.time},
        "robot_goal_time": finite_or_none(sim.robot_goal_time),
        "human_goal_time": finite_or_none(sim.human_goal_time),
        "human_solo_time": finite_or_none(human_solo_time(scene, ep, sim.config)),
    }
    return TrajectoryLog(
        time=np.arange(len(s)) * dt,
        robot_position=s[:, ROBOT_POSITION].copy(),
        robot_velocity=s[:, ROBOT_VELOCITY].copy(),
        robot_heading=headings(s[:, ROBOT_VELOCITY], goal_dir(ep.robot_start, ep.robot_goal)),
        human_position=s[:, HUMAN_POSITION].copy(),
        human_velocity=s[:, HUMAN_VELOCITY].copy(),
        human_heading=headings(s[:, HUMAN_VELOCITY], goal_dir(ep.human_start, ep.human_goal)),
        waypoint=s[:, WAYPOINT].copy(),
        meta=meta,
        plans=plans,
    )


def finite_or_none(x: float) -> float | None:
    """x as a float, or None where it is not finite (a time never reached)."""
    return float(x) if math.isfinite(x) else None
