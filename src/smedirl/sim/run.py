"""Running a policy through one episode and turning the run into a `TrajectoryLog`."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from smedirl.episodes import Episode, jittered, run_rng, run_seed
from smedirl.scene import Scene
from smedirl.sim.core import POSITION, VELOCITY, SimConfig, Simulation, human_solo_times
from smedirl.sim.interface import Observation, Policy, Task
from smedirl.sim.log import Plans, TrajectoryLog, direction, headings, human_headings


@dataclass(frozen=True)
class Takeover:
    """Another policy drives from `time` (s) on: the expert correcting a learner, for instance."""

    policy: Policy
    time: float


class WaypointReplay:
    """A policy run's waypoints again, call by call, under its name: a `Takeover` run of the
    same (episode, seed, run) is that run up to the takeover, so its waypoints need no
    replanning (the same states bit for bit, at the cost of the simulation alone)."""

    privileged = False

    def __init__(self, name: str, waypoints: list[tuple[float, float]]) -> None:
        self.name = name
        self.waypoints = waypoints
        self.calls = 0

    def reset(self, task: Task) -> None:
        """Start again from the first waypoint."""
        self.calls = 0

    def act(self, obs: Observation) -> tuple[float, float]:
        """The recorded waypoint of this call."""
        self.calls += 1
        return self.waypoints[self.calls - 1]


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
    """Package a finished simulation's state buffers and outcome (and the policy's `plans`) as a log."""
    n = sim.step_index + 1
    robot, humans = sim.robot_states[:n], sim.human_states[:n]
    ep, scene = sim.episode, sim.scene
    dt = sim.config.dt
    meta = {
        "episode": ep.to_dict(),
        "seed": seed,
        "run": run,
        "scene": {"name": scene.name, "source": scene.source},
        "policy": policy_name,
        "human_model": list(sim.models),
        "config": dataclasses.asdict(sim.config),
        "radii": {"robot": scene.robot_radius, "human": scene.human_radius},
        "outcome": {"status": sim.status, "steps": sim.step_index, "duration": sim.time},
        "robot_goal_time": finite_or_none(sim.robot_goal_time),
        "human_goal_time": [finite_or_none(t) for t in sim.human_goal_times],
        "human_solo_time": [finite_or_none(t) for t in human_solo_times(scene, ep, sim.config)],
    }
    return TrajectoryLog(
        time=np.arange(n) * dt,
        robot_position=robot[:, POSITION].copy(),
        robot_velocity=robot[:, VELOCITY].copy(),
        robot_heading=headings(robot[:, VELOCITY], direction(ep.robot_start, ep.robot_goal)),
        human_position=humans[:, :, POSITION].copy(),
        human_velocity=humans[:, :, VELOCITY].copy(),
        human_heading=human_headings(humans[:, :, VELOCITY], ep.humans),
        waypoint=sim.waypoints[:n].copy(),
        meta=meta,
        plans=plans,
    )


def finite_or_none(x: float) -> float | None:
    """x as a float, or None where it is not finite (a time never reached)."""
    return float(x) if math.isfinite(x) else None
