"""The runs a replay page shows: found in a simulate/evaluate folder, a demo folder or one log.

Every log is read once, when the server starts, and its episode (`meta.episode`, with one
human per human of its arrays) checked; nothing outside the given folder (or the one log) is
ever read: a log that resolves elsewhere (a symbolic link) is skipped. Metrics come from the
folder's `metrics.csv` where it has a row for the run, else from the log itself.
"""

from __future__ import annotations

import csv
import dataclasses
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smedirl.dataset import log_scene
from smedirl.demos import MANIFEST, read_demos
from smedirl.errors import InputError
from smedirl.fields import read_text
from smedirl.metrics import episode_metrics
from smedirl.scene import Scene
from smedirl.sim import TrajectoryLog, load_log

#: Most runs one page lists.
MAX_RUNS = 5000
#: Levels a reward map is quantised to for the page.
REWARD_LEVELS = 255


@dataclass(frozen=True)
class Run:
    """One log to replay: where it lies (relative to the served folder), the log and its
    metrics (the episode is `log.episode`)."""

    name: str
    log: TrajectoryLog
    metrics: dict

    def summary(self, index: int) -> dict:
        """The run as the page lists it."""
        meta = self.log.meta
        return {
            "index": index,
            "name": self.name,
            "policy": meta["policy"],
            "episode": self.log.episode.id,
            "run": meta["run"],
            "humans": self.log.humans,
            "status": self.log.status,
            "plans": plans_of(self.log) is not None,
        }


def plans_of(log: TrajectoryLog):
    """The log's replans (`smedirl.sim.log.Plans`) where it has them, else None."""
    return getattr(log, "plans", None)


def find_runs(target: Path) -> list[Run]:
    """The runs of `target`: a `.npz` log, a demo folder (manifest order) or a simulate /
    evaluate folder (its `logs/`, sorted); anything else is an InputError."""
    target = Path(target)
    if target.is_file():
        return [_run(target, target.name, load_log(target), {}, {})]
    pairs: list[tuple[Path, TrajectoryLog | None]]
    if (target / MANIFEST).is_file():
        pairs = [(target / d.file, log) for d, log in read_demos(target)]
    elif (target / "logs").is_dir():
        pairs = [(p, None) for p in sorted((target / "logs").rglob("*.npz"))]
    else:
        raise InputError(target, None, "not a trajectory log, a demo folder or a simulate/evaluate folder")
    root = target.resolve()
    inside = [(p, log) for p, log in pairs if p.resolve().is_relative_to(root) and p.is_file()]
    if not inside:
        raise InputError(target, None, "holds no trajectory log")
    if len(inside) > MAX_RUNS:
        raise InputError(target, None, f"holds {len(inside)} logs; a page shows at most {MAX_RUNS}")
    rows = _metric_rows(target / "metrics.csv")
    runs: list[Run] = []
    scenes: dict[tuple[str, str], Scene] = {}
    for path, log in inside:
        log = log or load_log(path)
        key = (str(log.meta["policy"]), str(log.meta["episode"]["id"]), str(log.meta["run"]))
        runs.append(_run(path, path.relative_to(target).as_posix(), log, rows.get(key, {}), scenes))
    return runs


def _run(path: Path, name: str, log: TrajectoryLog, row: dict, scenes: dict[tuple[str, str], Scene]) -> Run:
    """The log at `path` as run `name`, with its metrics.csv row, or, without one, its metrics
    computed from the log and its scene (so the scene's terms, SPL and the crossings, are there
    too); `scenes` holds the scenes loaded so far for this folder."""
    if row:
        return Run(name, log, row)
    key = (str(log.meta["scene"]["source"]), str(log.meta["scene"]["name"]))
    if key not in scenes:
        scenes[key] = log_scene(log)
    metrics = {k: _plain(v) for k, v in dataclasses.asdict(episode_metrics(log, scenes[key])).items()}
    return Run(name, log, metrics)


def _plain(value):
    """A metric as JSON can hold it (a NaN as None)."""
    if isinstance(value, (float, np.floating)):
        return float(value) if np.isfinite(value) else None
    return value.item() if isinstance(value, np.generic) else value


def _metric_rows(path: Path) -> dict[tuple[str, str, str], dict]:
    """metrics.csv's rows keyed by (policy, episode, run), or {} without one."""
    if not path.is_file():
        return {}
    rows = csv.DictReader(io.StringIO(read_text(path), newline=""))
    return {(r.get("policy", ""), r.get("episode", ""), r.get("run", "")): dict(r) for r in rows}


def plan_payload(log: TrajectoryLog) -> dict | None:
    """The replans' times and paths (m), and the reward grid (the first replan's: each reward
    map says where its own lies), or None without plans."""
    plans = plans_of(log)
    if plans is None:
        return None
    g = plans.grid
    return {
        "time": np.round(plans.time, 4).tolist(),
        "path": np.round(plans.path, 3).tolist(),
        "grid": {"x0": g.x0, "y0": g.y0, "resolution": g.resolution, "rows": g.rows, "cols": g.cols},
    }


def reward_payload(log: TrajectoryLog, k: int) -> dict:
    """Replan k's reward map, quantised to 0..`REWARD_LEVELS` between its min and max (row 0
    at y0), and where its grid lies (x0, y0: each replan's own window); a KeyError when the log
    has no replan k."""
    plans = plans_of(log)
    if plans is None or not 0 <= k < len(plans.time):
        raise KeyError(k)
    r = np.asarray(plans.reward[k], dtype=np.float64)
    finite = np.isfinite(r)
    lo, hi = (float(r[finite].min()), float(r[finite].max())) if finite.any() else (0.0, 0.0)
    scaled = np.where(finite, (r - lo) / (hi - lo if hi > lo else 1.0), 0.0)
    g = plans.grid_at(k)
    return {
        "min": lo,
        "max": hi,
        "values": np.round(scaled * REWARD_LEVELS).astype(int).ravel().tolist(),
        "x0": g.x0,
        "y0": g.y0,
    }
