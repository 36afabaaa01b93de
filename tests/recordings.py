"""A hand-made demonstration shared by the CSV-import tests: the episode FREE and a physical
recording of it."""

from __future__ import annotations

import numpy as np

from smedirl.episodes import Episode, Human

FREE = Episode("free", [-2.5, 1.0], [2.5, 0.5], (Human([2.5, -0.6], [-2.5, -0.6], 6.0, 1.0),), False)


def free_recording(step: float = 0.5) -> np.ndarray:
    """A physical recording of FREE every `step` s (time, robot x, y, human x, y): the robot
    crosses the door first (0-5 s), the human waits 6 s and follows it the other way (6-11 s)."""
    t = np.arange(0.0, 11.0 + 1e-9, step)

    def along(times, points):
        return np.stack([np.interp(t, times, [p[i] for p in points]) for i in range(2)], 1)

    robot = along([0, 2, 3, 5], [(-2.5, 1.0), (-0.5, 0.0), (0.5, 0.0), (2.5, 0.5)])
    human = along([6, 8, 9, 11], [(2.5, -0.6), (0.5, 0.0), (-0.5, 0.0), (-2.5, -0.6)])
    return np.column_stack([t, robot, human])
