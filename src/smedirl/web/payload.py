"""What the pages are told as JSON: a scene's geometry and a log's arrays.

Every human is sent, in the log's order: `humans` [N][S][2] (human k's positions, row by row)
and `human_goals` [N][2], so that a page draws human k in its colour k (`HUMAN_COLORS` in
static/common.js) with its own trail and goal.
"""

from __future__ import annotations

import numpy as np

from smedirl.scene import Scene
from smedirl.sim import TrajectoryLog

#: Decimal places of positions sent to a page (0.1 mm).
DIGITS = 4


def rounded(values: np.ndarray) -> list:
    """An array as nested lists of floats rounded to `DIGITS` (NaN and inf become None)."""
    out = np.round(np.asarray(values, dtype=np.float64), DIGITS)
    if np.all(np.isfinite(out)):
        return out.tolist()
    shown = out.astype(object)
    shown[~np.isfinite(out)] = None
    return shown.tolist()


def scene_payload(scene: Scene) -> dict:
    """The scene as a page draws it from above: bounds, obstacle polygons, passages and radii."""
    return {
        "name": scene.name,
        "bounds": list(scene.bounds),
        "floor_color": list(scene.floor_color),
        "robot_radius": scene.robot_radius,
        "human_radius": scene.human_radius,
        "passages": [
            {"name": d.name, "center": rounded(d.center), "width": d.width, "wall_direction": rounded(d.wall_direction)}
            for d in scene.passages
        ],
        "obstacles": [
            {"name": o.name, "kind": o.kind, "color": list(o.color), "polygon": rounded(o.vertices)}
            for o in scene.obstacles
        ],
    }


def log_payload(log: TrajectoryLog) -> dict:
    """A log's rows (time, the robot's and each human's positions, the waypoint), every agent's
    goal (from `log.episode`) and its meta, for replay."""
    episode = log.episode
    return {
        "time": rounded(log.time),
        "robot": rounded(log.robot_position),
        "humans": [rounded(log.human_position[:, k]) for k in range(log.humans)],
        "robot_goal": rounded(episode.robot_goal),
        "human_goals": [rounded(h.goal) for h in episode.humans],
        "waypoint": rounded(log.waypoint),
        "meta": log.meta,
    }
