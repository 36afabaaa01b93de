"""Trajectory logs: one run's per-step states plus what produced them (see docs/formats.md).

On disk a log is a NumPy `.npz` (no pickle) holding `format` / `version` strings, one array per
column below and `meta`, a JSON document. Version 2 arrays, S = steps + 1 rows at dt spacing,
N humans:

    time [S] s; robot_position [S, 2] m, robot_velocity [S, 2] m/s, robot_heading [S] rad;
    human_position [S, N, 2] m, human_velocity [S, N, 2] m/s, human_heading [S, N] rad;
    waypoint [S, 2] m (the robot's waypoint in force during the step that ended at that row;
    row 0: the start).

`meta` holds: episode (the run's jittered episode, as in a version 2 suite), seed, run, scene
(name, source), policy, human_model (each human's), config (the SimConfig), radii, outcome
(status, steps, duration), robot_goal_time, human_goal_time (each human's first arrival, null
if never) and human_solo_time (each human's, with no robot in the scene).

Version 1 logs (one human: [S, 2] and [S] human arrays, scalar human_model, human_goal_time and
human_solo_time, an episode with `human:`) load as version 2 logs of one human.

Optional (a planning policy's replans, `Plans`; written only when the policy logged them, all
four or none), P replans of K-cell paths on an H x W reward grid:

    plan_time [P] s; plan_path [P, K, 2] m (world); plan_reward [P, H, W] float32;
    plan_grid [3] (x0, y0, resolution) m: the reward maps' grid (row i covers y0 + i*res ...),
    or [P, 3]: each replan's own (a policy that planned in several IRL windows).
"""

from __future__ import annotations

import dataclasses
import io
import json
import math
import zipfile
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from smedirl.episodes import Episode, Human, episode_from_dict
from smedirl.errors import InputError
from smedirl.io_utils import write_atomic
from smedirl.scene.grid import Grid

LOG_FORMAT = "smedirl-trajectory"
LOG_VERSION = 2
#: Each array's shape: None is the number of rows, "N" the number of humans.
ARRAYS: dict[str, tuple[int | str | None, ...]] = {
    "time": (None,),
    "robot_position": (None, 2),
    "robot_velocity": (None, 2),
    "robot_heading": (None,),
    "human_position": (None, "N", 2),
    "human_velocity": (None, "N", 2),
    "human_heading": (None, "N"),
    "waypoint": (None, 2),
}
HUMAN_ARRAYS = ("human_position", "human_velocity", "human_heading")
#: Meta fields that hold one entry per human (a scalar in version 1 logs).
HUMAN_META = ("human_model", "human_goal_time", "human_solo_time")
PLAN_ARRAYS = ("plan_time", "plan_path", "plan_reward", "plan_grid")
META_KEYS = (
    "episode",
    "seed",
    "run",
    "scene",
    "policy",
    "human_model",
    "config",
    "radii",
    "outcome",
    "robot_goal_time",
    "human_goal_time",
    "human_solo_time",
)


@dataclass(frozen=True)
class Plans:
    """A planning policy's replans (P of them): when, the path it chose, the reward it planned on.

    `time` [P] s (the observation time of each replan, non-decreasing); `path` [P, K, 2] world
    metres, the K = T + 1 cell centres of the plan from the robot's cell; `reward` [P, H, W]
    float32, the reward map of the plan's first step on `grid` (rows grow with y), or, with
    `origin` [P, 2] (x0, y0 m), replan k's on `grid` moved to `origin[k]` (`grid_at`).
    """

    time: np.ndarray
    path: np.ndarray
    reward: np.ndarray
    grid: Grid
    origin: np.ndarray | None = None

    def __post_init__(self) -> None:
        why = plans_problem(self.time, self.path, self.reward, self.grid, self.origin)
        if why:
            raise ValueError(f"{why[0]}: {why[1]}")

    def grid_at(self, k: int) -> Grid:
        """The grid of replan k's reward map."""
        if self.origin is None:
            return self.grid
        return dataclasses.replace(self.grid, x0=float(self.origin[k, 0]), y0=float(self.origin[k, 1]))


def plans_problem(
    time: np.ndarray, path: np.ndarray, reward: np.ndarray, grid: Grid, origin: np.ndarray | None = None
) -> tuple[str, str] | None:
    """(array name, why) for the first bad plan array, or None when they form a `Plans`."""
    arrays = {"plan_time": time, "plan_path": path, "plan_reward": reward}
    if time.ndim != 1:
        return "plan_time", f"expected shape [P], got {list(time.shape)}"
    p = len(time)
    shapes = {
        "plan_path": (f"[{p}, K, 2]", path.ndim == 3 and path.shape[0] == p and path.shape[2] == 2),
        "plan_reward": (f"[{p}, {grid.rows}, {grid.cols}]", reward.shape == (p, grid.rows, grid.cols)),
    }
    if origin is not None:
        arrays["plan_grid"] = origin
        shapes["plan_grid"] = (f"[{p}, 2] origins", origin.shape == (p, 2))
    for name, (expected, ok) in shapes.items():
        if not ok:
            return name, f"expected shape {expected}, got {list(arrays[name].shape)}"
    for name, arr in arrays.items():
        if not np.all(np.isfinite(arr)):
            return name, "holds NaN or inf"
    if np.any(np.diff(time) < 0):
        return "plan_time", "must not decrease"
    return None


@dataclass(frozen=True)
class TrajectoryLog:
    """A run's trajectory; arrays documented in the module docstring. `plans`: the policy's
    replans where it logged them (`Plans`), else None."""

    time: np.ndarray
    robot_position: np.ndarray
    robot_velocity: np.ndarray
    robot_heading: np.ndarray
    human_position: np.ndarray
    human_velocity: np.ndarray
    human_heading: np.ndarray
    waypoint: np.ndarray
    meta: dict
    plans: Plans | None = None

    def __post_init__(self) -> None:
        n, humans = len(self.time), self.human_position.shape[1] if self.human_position.ndim == 3 else 0
        for name, shape in ARRAYS.items():
            arr = getattr(self, name)
            expected = tuple(n if s is None else humans if s == "N" else s for s in shape)
            if arr.shape != expected or (name == "human_position" and humans < 1):
                raise ValueError(f"log array {name} has shape {list(arr.shape)}, expected {list(expected)}")

    @property
    def humans(self) -> int:
        """How many humans the run had."""
        return int(self.human_position.shape[1])

    @cached_property
    def episode(self) -> Episode:
        """The run's (jittered) episode, read from `meta.episode` (either episode version); an
        InputError where it is malformed or holds other humans than the arrays."""
        episode = episode_from_dict(self.meta["episode"], None, "meta.episode")
        if len(episode.humans) != self.humans:
            raise InputError(
                None, "meta.episode.humans", f"{len(episode.humans)} humans, but the log's arrays have {self.humans}"
            )
        return episode

    @property
    def dt(self) -> float:
        """Seconds between rows."""
        return float(self.meta["config"]["dt"])

    @property
    def status(self) -> str:
        """success, collision or timeout."""
        return self.meta["outcome"]["status"]


#: m/s: below this an agent stands, and keeps the heading it had (`headings`).
HEADING_MIN_SPEED = 0.05


def headings(velocity: np.ndarray, initial: float, min_speed: float = HEADING_MIN_SPEED) -> np.ndarray:
    """Direction of motion per row (rad); held from the last moving row while nearly still."""
    speed = np.linalg.norm(velocity, axis=1)
    angle = np.arctan2(velocity[:, 1], velocity[:, 0])
    moving = speed > min_speed
    moving[0] = True
    angle[0] = initial if speed[0] <= min_speed else angle[0]
    idx = np.maximum.accumulate(np.where(moving, np.arange(len(angle)), 0))
    return angle[idx]


def direction(start: np.ndarray, goal: np.ndarray) -> float:
    """The heading (rad) from `start` to `goal`."""
    return math.atan2(goal[1] - start[1], goal[0] - start[0])


def human_headings(velocity: np.ndarray, humans: Sequence[Human]) -> np.ndarray:
    """[S, N] rad: where each of an episode's `humans` faces at each row of their velocities
    [S, N, 2] (`headings`): its direction of motion, held while it stands, and before it first
    moves the straight line from its start to its goal (a waiting human faces where it will go)."""
    return np.stack([headings(velocity[:, k], direction(h.start, h.goal)) for k, h in enumerate(humans)], axis=1)


def save_log(log: TrajectoryLog, path: str | Path) -> None:
    """Write a log atomically (a temporary file renamed into place)."""
    arrays = {name: np.asarray(getattr(log, name)) for name in ARRAYS}
    if log.plans is not None:
        arrays |= plan_arrays(log.plans)
    buffer = io.BytesIO()
    np.savez_compressed(
        buffer,
        format=np.array(LOG_FORMAT),
        version=np.array(LOG_VERSION),
        meta=np.array(json.dumps(log.meta)),
        allow_pickle=False,  # numbers and text only: load_log reads without pickle too
        **arrays,
    )
    write_atomic(path, buffer.getvalue())


def plan_arrays(plans: Plans) -> dict[str, np.ndarray]:
    """The on-disk arrays of `plans` (names in PLAN_ARRAYS)."""
    g = plans.grid
    if plans.origin is None:
        grid = np.array([g.x0, g.y0, g.resolution], dtype=np.float64)
    else:
        grid = np.column_stack([plans.origin, np.full(len(plans.origin), g.resolution)]).astype(np.float64)
    return {
        "plan_time": np.asarray(plans.time, dtype=np.float64),
        "plan_path": np.asarray(plans.path, dtype=np.float64),
        "plan_reward": np.asarray(plans.reward, dtype=np.float32),
        "plan_grid": grid,
    }


def load_log(path: str | Path) -> TrajectoryLog:
    """Read a log; a wrong format, version, missing array or bad meta names the field."""
    path = Path(path)
    try:
        with open(path, "rb") as fh, np.load(fh, allow_pickle=False) as data:
            meta, arrays = _read_npz(path, data)
    except (OSError, ValueError, EOFError, NotImplementedError, zipfile.BadZipFile, zlib.error):
        raise InputError(path, None, "not a readable trajectory log (.npz)") from None
    try:
        log = TrajectoryLog(meta=meta, **arrays)
    except ValueError as err:
        raise InputError(path, None, str(err)) from None
    try:
        log.episode  # noqa: B018 (parsed and checked once, here, where the file is known)
    except InputError as err:
        raise InputError(path, err.field, err.reason) from None
    return log


def _read_npz(path: Path, data) -> tuple[dict, dict]:
    for key in ("format", "version", "meta", *ARRAYS):
        if key not in data.files:
            raise InputError(path, key, "missing")
    if str(data["format"]) != LOG_FORMAT:
        raise InputError(path, "format", f"expected {LOG_FORMAT!r}, got {str(data['format'])!r}")
    version = int(data["version"])
    if version not in (1, LOG_VERSION):
        raise InputError(path, "version", f"unsupported version {version}")
    try:
        meta = json.loads(str(data["meta"]))
    except json.JSONDecodeError:
        raise InputError(path, "meta", "not valid JSON") from None
    if not isinstance(meta, dict):
        raise InputError(path, "meta", "expected a JSON object")
    missing = [k for k in META_KEYS if k not in meta]
    if missing:
        raise InputError(path, f"meta.{missing[0]}", "missing")
    arrays = {name: data[name].astype(np.float64) for name in ARRAYS}
    if version == 1:
        _upgrade_version_1(path, meta, arrays)
    humans = arrays["human_position"].shape[1] if arrays["human_position"].ndim == 3 else None
    for key in HUMAN_META if humans is not None else ():  # (a bad shape is TrajectoryLog's error)
        if not isinstance(meta[key], list) or len(meta[key]) != humans:
            raise InputError(path, f"meta.{key}", f"expected one entry per human ({humans})")
    arrays["plans"] = _read_plans(path, data)
    return meta, arrays


def _upgrade_version_1(path: Path, meta: dict, arrays: dict) -> None:
    """A version 1 log's one human as a version 2 log's (in place): an axis of one human on
    its arrays, one-entry lists in its meta, and the episode's `human` as `humans`."""
    for name in HUMAN_ARRAYS:
        if arrays[name].ndim != len(ARRAYS[name]) - 1:
            raise InputError(path, name, f"expected {len(ARRAYS[name]) - 1} axes in a version 1 log")
    arrays |= {name: arrays[name][:, None] for name in HUMAN_ARRAYS}
    meta |= {key: [meta[key]] for key in HUMAN_META}
    episode = meta["episode"]
    if not isinstance(episode, dict) or "human" not in episode:
        raise InputError(path, "meta.episode.human", "missing")
    meta["episode"] = {("humans" if k == "human" else k): ([v] if k == "human" else v) for k, v in episode.items()}


def _read_plans(path: Path, data) -> Plans | None:
    """The optional plan arrays (all four or none); a bad one is an InputError naming it."""
    present = [k for k in PLAN_ARRAYS if k in data.files]
    if not present:
        return None
    missing = [k for k in PLAN_ARRAYS if k not in present]
    if missing:
        raise InputError(path, missing[0], f"missing (the log has {present[0]}: the plan arrays come together)")
    raw = {k: data[k] for k in PLAN_ARRAYS}
    for k, arr in raw.items():
        if arr.dtype.kind not in "fiu":
            raise InputError(path, k, f"expected numbers, got dtype {arr.dtype}")
    g = raw["plan_grid"].astype(np.float64)
    time, plan, reward = (raw[k] for k in ("plan_time", "plan_path", "plan_reward"))
    each = g.ndim == 2 and g.shape == (len(time), 3) and len(g) > 0
    if not (g.shape == (3,) or each) or not np.all(np.isfinite(g)) or np.any(g[..., 2] <= 0):
        raise InputError(
            path, "plan_grid", "expected [x0, y0, resolution] or one per replan, finite with resolution > 0"
        )
    if each and np.any(g[:, 2] != g[0, 2]):
        raise InputError(path, "plan_grid", "every replan's grid must have the same resolution")
    first = g[0] if each else g
    rows, cols = reward.shape[1:3] if reward.ndim == 3 else (0, 0)
    grid = Grid(float(first[0]), float(first[1]), float(first[2]), int(rows), int(cols))
    origin = g[:, :2].copy() if each else None
    time, plan, reward = time.astype(np.float64), plan.astype(np.float64), reward.astype(np.float32)
    why = plans_problem(time, plan, reward, grid, origin)
    if why:
        raise InputError(path, *why)
    return Plans(time, plan, reward, grid, origin)
