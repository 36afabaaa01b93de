"""The paper's two baselines: `orca` (shortest path + ORCA) and `orca-backoff`."""

from __future__ import annotations

import math

import numpy as np

from smedirl.scene import path_field
from smedirl.sim import Observation, Task

#: Stillness detector of the paper: both agents moved less than this (m) over STILL_STEPS.
STILL_DISTANCE = 0.1
STILL_STEPS = 50
#: The human has cleared the door once it is this far (m) past it on the robot's start side.
CLEAR_DISTANCE = 1.0


class OrcaPolicy:
    """Shortest path on the inflated grid to the goal; a look-ahead waypoint on it (1 m)."""

    name = "orca"
    privileged = False

    def reset(self, task: Task) -> None:
        """Precompute the shortest-path field to the goal."""
        self.task = task
        self.to_goal = path_field(task.scene, task.robot_radius, task.robot_goal)

    def act(self, obs: Observation) -> tuple[float, float]:
        """The look-ahead point on the shortest path from the robot's position."""
        return self.to_goal.waypoint(*obs.robot_position)


def nearest_human(obs: Observation) -> int:
    """The index of the human nearest the robot now."""
    return int(np.argmin(np.linalg.norm(obs.human_position - obs.robot_position, axis=1)))


def both_still(obs: Observation, human: int, steps: int = STILL_STEPS, distance: float = STILL_DISTANCE) -> bool:
    """Whether the robot and human `human` moved less than `distance` over the last `steps` steps."""
    if obs.step < steps:
        return False
    r, h = obs.robot_history, obs.human_history[:, human]
    return math.dist(r[-1], r[-1 - steps]) < distance and math.dist(h[-1], h[-1 - steps]) < distance


class OrcaBackoffPolicy(OrcaPolicy):
    """`orca` plus the paper's rule: when the robot and the human nearest it are both stuck
    (less than 0.1 m in 50 steps), retreat towards the robot's start, wait there until that
    human has cleared the door, then go to the goal again."""

    name = "orca-backoff"

    def reset(self, task: Task) -> None:
        """Precompute both shortest-path fields; start in the "go" mode."""
        super().reset(task)
        self.to_start = path_field(task.scene, task.robot_radius, task.robot_start)
        self.door = task.scene.door
        self.start_side = self.door.side(task.robot_start)
        self.mode = "go"
        self.blocker = 0  # the human the robot backs off for

    def _human_cleared(self, obs: Observation) -> bool:
        h = obs.human_position[self.blocker]
        if self.door.side(h) != self.start_side:
            return False
        far = math.dist(h, self.door.center) >= CLEAR_DISTANCE
        settled = obs.step >= 10 and math.dist(h, obs.human_history[-11, self.blocker]) < STILL_DISTANCE
        return far or settled

    def act(self, obs: Observation) -> tuple[float, float]:
        """Go, or retreat and wait while the human passes."""
        at_goal = math.dist(obs.robot_position, self.task.robot_goal) < 0.2
        if self.mode == "go" and not at_goal:
            nearest = nearest_human(obs)
            if both_still(obs, nearest):
                self.mode, self.blocker = "back", nearest
        if self.mode == "back" and self._human_cleared(obs):
            self.mode = "go"
        if self.mode == "back":
            return self.to_start.waypoint(*obs.robot_position)
        return super().act(obs)
