"""Demonstrations: expert runs recorded as trajectory logs, plus a manifest; CSV import.

A demo folder holds `manifest.json` and one trajectory log per demonstration:

    {"format": "smedirl-demos", "version": 1, "scene": {"name", "source"},
     "demos": [{"file": "demo_000.npz", "episode": "train-01", "run": 0, "seed": 0,
                "policy": "expert", "status": "success"}, ...]}

A demo may also give `label_from` and `label_until` (seconds): only its frames in that span are
demonstrations (a correction: the learner drove before `label_from`, the expert after it; see
`smedirl.corrections`). Without them every frame counts.

Imported demonstrations come from a CSV with a header and the columns
`time, robot_x, robot_y, human_x, human_y` (seconds, metres, world frame), resampled to 0.1 s.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smedirl.agents import make_policy
from smedirl.episodes import Episode, load_suite, sample_episode
from smedirl.errors import InputError
from smedirl.fields import Fields
from smedirl.io_utils import atomic_write_text
from smedirl.scene import Scene
from smedirl.sim import SimConfig, TrajectoryLog, human_solo_time, load_log, run_episode, save_log
from smedirl.sim.log import headings
from smedirl.sim.run import finite_or_none

MANIFEST = "manifest.json"
DEMOS_FORMAT = "smedirl-demos"
CSV_COLUMNS = ("time", "robot_x", "robot_y", "human_x", "human_y")
CONFLICT_SHARE = 0.8  # share of conflicts among random demo episodes, as in the shipped suites


@dataclass(frozen=True)
class Demo:
    """One demonstration: its log file name and where it came from."""

    file: str
    episode: str
    run: int
    seed: int
    policy: str
    status: str
    label_from: float = 0.0  # s: frames before this are not demonstrations
    label_until: float | None = None  # s: nor frames after this (None: to the end)

    def labelled(self, time: np.ndarray) -> np.ndarray:
        """Bool mask over a log's `time` [S]: the frames that are demonstrations."""
        upper = np.inf if self.label_until is None else self.label_until
        return (time >= self.label_from - 1e-9) & (time <= upper + 1e-9)


def random_episodes(scene: Scene, count: int, seed: int) -> list[Episode]:
    """`count` distinct random episodes from the suites' distribution, none equal to val/test."""
    rng = np.random.default_rng(seed)
    held_out = [e for suite in ("val", "test") for e in load_suite(suite, scene)]
    out: list[Episode] = []
    while len(out) < count:
        conflict = bool(rng.uniform() < CONFLICT_SHARE)
        ep = sample_episode(scene, rng, f"random-{seed}-{len(out) + 1:03d}", conflict)
        if not any(_same_configuration(ep, h) for h in held_out + out):
            out.append(ep)
    return out


def demo_episodes(scene: Scene, suite: str, count: int, seed: int) -> list[Episode]:
    """The episodes to demonstrate: `count` random ones for "random", else the named suite."""
    return random_episodes(scene, count, seed) if suite == "random" else load_suite(suite, scene)


def _same_configuration(a: Episode, b: Episode, tol: float = 0.05) -> bool:
    return all(
        np.linalg.norm(getattr(a, k) - getattr(b, k)) < tol
        for k in ("robot_start", "robot_goal", "human_start", "human_goal")
    )


def record_demos(
    scene: Scene,
    episodes: list[Episode],
    count: int,
    seed: int,
    out: Path,
    policy: str = "expert",
    config: SimConfig = SimConfig(),
    progress=None,
) -> list[Demo]:
    """Record `count` demos spread over `episodes` (demo i: episode i mod E, run i div E).

    Only successful runs are kept; a failed run is replaced by the next run of the same episode.
    """
    demos: list[Demo] = []
    runs_used = {e.id: 0 for e in episodes}
    k = 0
    while len(demos) < count:
        ep = episodes[k % len(episodes)]
        k += 1
        for _ in range(5):
            run = runs_used[ep.id]
            runs_used[ep.id] += 1
            log = run_episode(scene, ep, make_policy(policy), config, seed=seed, run=run)
            if log.status == "success":
                break
        else:
            raise InputError(None, "episodes", f"the {policy} failed 5 runs of {ep.id}")
        name = f"demo_{len(demos):03d}.npz"
        save_log(log, out / name)
        demos.append(Demo(name, ep.id, run, seed, policy, log.status))
        if progress is not None:
            progress.update()
    return demos


def write_manifest(out: Path, scene: Scene, demos: list[Demo]) -> None:
    """Write the folder's manifest.json."""
    doc = {
        "format": DEMOS_FORMAT,
        "version": 1,
        "scene": {"name": scene.name, "source": scene.source},
        "demos": [d.__dict__ for d in demos],
    }
    atomic_write_text(out / MANIFEST, json.dumps(doc, indent=2) + "\n")


def read_demos(folder: Path) -> list[tuple[Demo, TrajectoryLog]]:
    """The demonstrations of a folder (manifest order), logs loaded and checked."""
    path = Path(folder) / MANIFEST
    try:
        doc = json.loads(path.read_text())
    except OSError:
        raise InputError(path, None, "no demo manifest here") from None
    except json.JSONDecodeError:
        raise InputError(path, None, "not valid JSON") from None
    f = Fields(doc, path)
    f.check_format(DEMOS_FORMAT, (1,))
    out = []
    for k, entry in enumerate(f.items("demos")):
        e = Fields(entry, path, f"demos[{k}]")
        demo = Demo(
            e.text("file"),
            e.text("episode"),
            e.integer("run"),
            e.integer("seed"),
            e.text("policy"),
            e.text("status"),
            e.number("label_from", 0.0, minimum=0.0),
            None if e.raw("label_until", None) is None else e.number("label_until"),
        )
        out.append((demo, load_log(Path(folder) / demo.file)))
    return out


def import_csv(path: Path, scene: Scene, episode: Episode, dt: float = 0.1) -> TrajectoryLog:
    """A demonstration recorded elsewhere (CSV, see the module docstring) as a trajectory log."""
    t, robot, human = _read_csv(path)
    grid = np.arange(0.0, t[-1] - t[0] + 1e-9, dt)
    robot = np.stack([np.interp(grid + t[0], t, robot[:, i]) for i in range(2)], 1)
    human = np.stack([np.interp(grid + t[0], t, human[:, i]) for i in range(2)], 1)
    for who, pos, radius in (("robot", robot, scene.robot_radius), ("human", human, scene.human_radius)):
        for k, p in enumerate(pos):
            if scene.point_clearance(*p) < radius - SimConfig.collision_tolerance:
                raise InputError(
                    path,
                    f"{who}_x/{who}_y",
                    f"position {p.round(2).tolist()} at t = {grid[k]:.1f} s lies inside an obstacle",
                )
    return _log_from_positions(path, scene, episode, grid, robot, human, dt)


def _read_csv(path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as err:
        raise InputError(path, None, f"cannot read file ({err.strerror})") from None
    header = set(rows[0]) if rows else set()
    missing = [c for c in CSV_COLUMNS if c not in header]
    if missing:
        raise InputError(path, missing[0], "missing column")
    try:
        data = np.array([[float(r[c]) for c in CSV_COLUMNS] for r in rows])
    except (TypeError, ValueError):
        raise InputError(path, None, "a value is not a number") from None
    if len(data) < 2 or not np.all(np.isfinite(data)):
        raise InputError(path, None, "need at least two rows of finite numbers")
    if np.any(np.diff(data[:, 0]) <= 0):
        row = int(np.argmax(np.diff(data[:, 0]) <= 0)) + 2
        raise InputError(path, "time", f"not strictly increasing at row {row}")
    return data[:, 0], data[:, 1:3], data[:, 3:5]


def _log_from_positions(path, scene, episode, time, robot, human, dt) -> TrajectoryLog:
    config = SimConfig()
    rv = np.gradient(robot, dt, axis=0)
    hv = np.gradient(human, dt, axis=0)
    tol = config.goal_tolerance

    def arrival(pos, goal):
        hit = np.flatnonzero(np.linalg.norm(pos - goal, axis=1) <= tol)
        return float(time[hit[0]]) if len(hit) else None

    rt, ht = arrival(robot, episode.robot_goal), arrival(human, episode.human_goal)
    gap = np.linalg.norm(robot - human, axis=1) - scene.robot_radius - scene.human_radius
    status = (
        "collision"
        if gap.min() < -config.collision_tolerance
        else ("success" if rt is not None and ht is not None else "timeout")
    )
    meta = {
        "episode": episode.to_dict(),
        "seed": 0,
        "run": 0,
        "scene": {"name": scene.name, "source": scene.source},
        "policy": f"import:{Path(path).name}",
        "human_model": "recorded",
        "config": dataclasses.asdict(config) | {"dt": dt},
        "radii": {"robot": scene.robot_radius, "human": scene.human_radius},
        "outcome": {"status": status, "steps": len(time) - 1, "duration": float(time[-1])},
        "robot_goal_time": rt,
        "human_goal_time": ht,
        "human_solo_time": finite_or_none(human_solo_time(scene, episode, config)),
    }
    start_heading = lambda a, b: math.atan2(b[1] - a[1], b[0] - a[0])  # noqa: E731
    return TrajectoryLog(
        time,
        robot,
        rv,
        headings(rv, start_heading(episode.robot_start, episode.robot_goal)),
        human,
        hv,
        headings(hv, start_heading(episode.human_start, episode.human_goal)),
        np.vstack([robot[1:], robot[-1:]]),
        meta,
    )
