"""Where the expert waits, against the IRL windows: how much of its waiting the learner can see.

The learner only sees, and only plans in, the IRL windows (`Scene.window_at`; outside every
window its policy follows the shortest path), and a demonstration's frames outside them are
never training samples. This script runs the privileged expert once (seed 0, run 0) on each
scene's `train` and `val` suites and prints, per scene and suite, the seconds it waits (the
steps of the `stalled_time` metric, `smedirl.motion_metrics.stalled`: slower than 0.05 m/s
away from its goal) and how many of them fall outside every window. Run from the repository root:

    .venv/bin/python scripts/expert_waits.py [SCENE ...]   # default: every shipped scene
"""

from __future__ import annotations

import sys

import numpy as np

from smedirl.agents import make_policy
from smedirl.episodes import load_suite
from smedirl.motion_metrics import stalled
from smedirl.scene import Scene, load_scene
from smedirl.sim import TrajectoryLog, run_episode

SCENES = ("doorway", "hallway", "corner", "junction", "office")
SUITES = ("train", "val")


def waiting(log: TrajectoryLog) -> np.ndarray:
    """[S-1] bool: the steps at which the robot waits, as the `stalled_time` metric counts them."""
    goal = np.asarray(log.meta["episode"]["robot"]["goal"], dtype=float)
    return stalled(log.robot_position, goal, log.meta["config"]["goal_tolerance"], log.dt)


def waits(scene: Scene, suite: str) -> tuple[float, float, int]:
    """(seconds waited, of them outside every window, runs waiting outside) over the suite."""
    total = outside = 0.0
    runs = 0
    for episode in load_suite(suite, scene):
        log = run_episode(scene, episode, make_policy("expert"), seed=0, run=0)
        wait = waiting(log)
        out = wait & np.array([scene.window_at(p) is None for p in log.robot_position[1:]])
        total, outside = total + wait.sum() * log.dt, outside + out.sum() * log.dt
        runs += bool(out.any())
    return total, outside, runs


def main(names: list[str]) -> None:
    """Print one table row per scene and suite."""
    print("| scene | suite | waiting (s) | outside every window (s) | share | runs waiting outside |")
    print("|---|---|---|---|---|---|")
    for name in names or SCENES:
        scene = load_scene(name)
        for suite in SUITES:
            total, outside, runs = waits(scene, suite)
            share = f"{outside / total:.0%}" if total else "-"
            print(f"| {name} | {suite} | {total:.1f} | {outside:.1f} | {share} | {runs} |")


if __name__ == "__main__":
    main(sys.argv[1:])
