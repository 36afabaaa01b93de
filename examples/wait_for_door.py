"""A hand-written rule as an smedirl policy: wait until the door is free, then go.

    smedirl evaluate --episodes test --runs 1 --policy 'wait_for_door:wait_for_door?clearance=1.2' --out out

(run from this folder, or put it on PYTHONPATH). The robot stands still while a human has
not yet crossed the door (humans have right of way) and goes its shortest way once every human
is through (or was never coming) and `clearance` m past the door, or after `patience` s of
waiting. See docs/policies.md.
"""

from __future__ import annotations

import math

from smedirl.scene import path_field
from smedirl.sim import Observation, Task


class WaitForDoor:
    """Hold still until every human is through the door, then follow the shortest path."""

    name = "wait-for-door"  # smedirl replaces it with the spec's label
    privileged = False  # it sees what every policy sees, not the human's goal or speed

    def __init__(self, clearance: float = 1.0, patience: float = 30.0):
        self.clearance = clearance
        self.patience = patience

    def reset(self, task: Task) -> None:
        """Remember the door and the robot's side of it; precompute the way to the goal."""
        self.task = task
        self.door = task.scene.door
        self.my_side = self.door.side(task.robot_start)
        self.to_goal = path_field(task.scene, task.robot_radius, task.robot_goal)
        self.going = False

    def door_free(self, obs: Observation) -> bool:
        """Every human (`obs.human_position` is [N, 2]) is on the robot's side and `clearance` m
        from the door, or patience ran out."""
        clear = all(
            self.door.side(human) == self.my_side and math.dist(human, self.door.center) >= self.clearance
            for human in obs.human_position
        )
        return clear or obs.time >= self.patience

    def act(self, obs: Observation) -> tuple[float, float]:
        """Stand still until the door is free; from then on, head for the goal."""
        self.going = self.going or self.door_free(obs)
        if not self.going:
            x, y = obs.robot_position
            return float(x), float(y)
        return self.to_goal.waypoint(*obs.robot_position)


def wait_for_door(clearance: str = "1.0", patience: str = "30") -> WaitForDoor:
    """The factory a spec names: `wait_for_door:wait_for_door?clearance=1.2&patience=20`
    (options arrive as text)."""
    return WaitForDoor(float(clearance), float(patience))
