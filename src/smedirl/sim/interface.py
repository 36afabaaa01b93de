"""The simulator's interface to robot policies: what a policy is told (`Task`, `Observation`,
`Privileged`) and the `Policy` protocol every agent implements (ORCA, backoff, expert, IRL).

The simulator asks a policy for a waypoint every `policy_period` (0.2 s). The robot's ORCA
controller then heads for that waypoint at the speed that reaches it within one period,
capped at the robot's maximum speed: a waypoint at the robot's own position holds it still.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from smedirl.scene import Scene


@dataclass(frozen=True)
class Task:
    """What every policy is told at the start of an episode."""

    scene: Scene
    robot_start: np.ndarray  # [2] metres
    robot_goal: np.ndarray  # [2] metres
    robot_radius: float  # metres
    max_speed: float  # m/s
    dt: float  # s, simulator step
    policy_period: float  # s, time between two `act` calls
    seed: int = 0  # for policies that draw random numbers: derived from (seed, run, episode)


@dataclass(frozen=True)
class Privileged:
    """What only privileged policies (the expert) may know about one human."""

    goal: np.ndarray  # [2] metres
    speed: float  # m/s, preferred
    start_time: float  # s, when the human starts walking
    radius: float  # metres


@dataclass(frozen=True)
class Observation:
    """The robot's and the N humans' states, their histories so far and the elapsed time."""

    time: float  # s since the episode started
    step: int  # simulator steps since the start
    robot_position: np.ndarray  # [2] metres
    robot_velocity: np.ndarray  # [2] m/s
    human_position: np.ndarray  # [N, 2] metres, each human's
    human_velocity: np.ndarray  # [N, 2] m/s
    human_heading: np.ndarray  # [N] rad, where each human faces (`smedirl.sim.log.human_headings`)
    robot_history: np.ndarray  # [step+1, 2] metres, robot position at every step so far
    human_history: np.ndarray  # [step+1, N, 2] metres, each human's position at every step so far
    privileged: tuple[Privileged, ...] | None = None  # per human; only for policies with `privileged = True`


@runtime_checkable
class Policy(Protocol):
    """A robot policy: told the task once, then asked for a waypoint every period."""

    name: str
    privileged: bool

    def reset(self, task: Task) -> None:
        """Start a new episode."""

    def act(self, obs: Observation) -> tuple[float, float]:
        """The waypoint (x, y) in metres that the robot's ORCA controller should head for."""
