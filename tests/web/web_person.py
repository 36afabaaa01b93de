"""A scripted person: wait for the humans to pass the door, then drive through it to the goal."""

from __future__ import annotations

#: Where the robot of the easy suite goes once the human is through: before, through and past
#: the door, then its goal.
ROUTE = [(0.8, 0.0), (-0.8, 0.0), (-2.0, 0.0)]
#: A human counts as through once it is this far east (m).
HUMAN_THROUGH = 1.0


def humans_through(state: dict) -> bool:
    """Whether every human of a page state (`humans`, [N][2]) is through the door."""
    return all(x > HUMAN_THROUGH for x, _ in state["humans"])


def wanted_keys(robot, target, deadband: float = 0.08) -> set[str]:
    """The arrow keys that move the robot towards `target` (none on an axis within `deadband`)."""
    keys = set()
    dx, dy = target[0] - robot[0], target[1] - robot[1]
    if dx > deadband:
        keys.add("ArrowRight")
    elif dx < -deadband:
        keys.add("ArrowLeft")
    if dy > deadband:
        keys.add("ArrowUp")
    elif dy < -deadband:
        keys.add("ArrowDown")
    return keys


def next_target(robot, route: list, reached: float = 0.2):
    """The first point of `route` not yet reached (the last one stays until the run ends)."""
    while len(route) > 1 and abs(route[0][0] - robot[0]) < reached and abs(route[0][1] - robot[1]) < reached:
        route.pop(0)
    return route[0]
