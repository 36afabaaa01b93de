"""Trajectory logs: one run's per-step states plus what produced them (see docs/formats.md).

On disk a log is a NumPy `.npz` (no pickle) holding `format` / `version` strings, one array per
column below and `meta`, a JSON document. Version 1 arrays, S = steps + 1 rows at dt spacing:

    time [S] s; robot_position, human_position [S, 2] m; robot_velocity, human_velocity
    [S, 2] m/s; robot_heading, human_heading [S] rad; waypoint [S, 2] m (the robot's waypoint
    in force during the step that ended at that row; row 0: the start).

`meta` holds: episode (the run's jittered episode), seed, run, scene (name, source), policy,
human_model, config (the SimConfig), radii, outcome (status, steps, duration), robot_goal_time
and human_goal_time (first arrival, null if never) and human_solo_time (the same human alone).
"""

from __future__ import annotations

import io
import json
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smedirl.errors import InputError
from smedirl.io_utils import write_atomic

LOG_FORMAT = "smedirl-trajectory"
LOG_VERSION = 1
ARRAYS = {
    "time": (None,),
    "robot_position": (None, 2),
    "robot_velocity": (None, 2),
    "robot_heading": (None,),
    "human_position": (None, 2),
    "human_velocity": (None, 2),
    "human_heading": (None,),
    "waypoint": (None, 2),
}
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
class TrajectoryLog:
    """A run's trajectory; arrays documented in the module docstring."""

    time: np.ndarray
    robot_position: np.ndarray
    robot_velocity: np.ndarray
    robot_heading: np.ndarray
    human_position: np.ndarray
    human_velocity: np.ndarray
    human_heading: np.ndarray
    waypoint: np.ndarray
    meta: dict

    def __post_init__(self) -> None:
        n = len(self.time)
        for name, shape in ARRAYS.items():
            arr = getattr(self, name)
            if arr.shape[0] != n or arr.shape[1:] != shape[1:]:
                raise ValueError(f"log array {name} has shape {arr.shape}, expected [{n}, ...]")

    @property
    def dt(self) -> float:
        """Seconds between rows."""
        return float(self.meta["config"]["dt"])

    @property
    def status(self) -> str:
        """success, collision or timeout."""
        return self.meta["outcome"]["status"]


def headings(velocity: np.ndarray, initial: float, min_speed: float = 0.05) -> np.ndarray:
    """Direction of motion per row (rad); held from the last moving row while nearly still."""
    speed = np.linalg.norm(velocity, axis=1)
    angle = np.arctan2(velocity[:, 1], velocity[:, 0])
    moving = speed > min_speed
    moving[0] = True
    angle[0] = initial if speed[0] <= min_speed else angle[0]
    idx = np.maximum.accumulate(np.where(moving, np.arange(len(angle)), 0))
    return angle[idx]


def save_log(log: TrajectoryLog, path: str | Path) -> None:
    """Write a log atomically (a temporary file renamed into place)."""
    arrays = {name: np.asarray(getattr(log, name)) for name in ARRAYS}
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


def load_log(path: str | Path) -> TrajectoryLog:
    """Read a log; a wrong format, version, missing array or bad meta names the field."""
    path = Path(path)
    try:
        with open(path, "rb") as fh, np.load(fh, allow_pickle=False) as data:
            meta, arrays = _read_npz(path, data)
    except (OSError, ValueError, EOFError, NotImplementedError, zipfile.BadZipFile, zlib.error):
        raise InputError(path, None, "not a readable trajectory log (.npz)") from None
    try:
        return TrajectoryLog(meta=meta, **arrays)
    except ValueError as err:
        raise InputError(path, None, str(err)) from None


def _read_npz(path: Path, data) -> tuple[dict, dict]:
    for key in ("format", "version", "meta", *ARRAYS):
        if key not in data.files:
            raise InputError(path, key, "missing")
    if str(data["format"]) != LOG_FORMAT:
        raise InputError(path, "format", f"expected {LOG_FORMAT!r}, got {str(data['format'])!r}")
    if int(data["version"]) != LOG_VERSION:
        raise InputError(path, "version", f"unsupported version {int(data['version'])}")
    try:
        meta = json.loads(str(data["meta"]))
    except json.JSONDecodeError:
        raise InputError(path, "meta", "not valid JSON") from None
    missing = [k for k in META_KEYS if k not in meta]
    if missing:
        raise InputError(path, f"meta.{missing[0]}", "missing")
    return meta, {name: data[name].astype(np.float64) for name in ARRAYS}
