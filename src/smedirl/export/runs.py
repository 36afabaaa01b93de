"""The runs to export: logs found at a path, each with its scene and a topic namespace.

A path is one trajectory log (.npz), a simulate / evaluate folder (its ``logs/**.npz``) or a
demo folder (``manifest.json`` + its logs). The namespace of a run is its log's path below
``logs/`` (or the folder) without ``.npz``, each part made a ROS name token: characters other
than letters, digits and ``_`` become ``_``, and a token starting with a digit gets a ``_``
in front ("orca/test-01_run0.npz" -> "orca/test_01_run0"); two runs whose names collide get
``_2``, ``_3`` ... in the order found.

The agents of a run are named ``robot`` and ``human0``, ``human1``, ... (human k of the log and
its episode), in every run alike, one human or four: a run's topics and frames carry these
names (`Run.agents`).
"""

from __future__ import annotations

import heapq
import math
import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from smedirl.dataset import log_scene
from smedirl.demos import MANIFEST, check_log, read_demos
from smedirl.errors import InputError
from smedirl.fields import Fields, is_file
from smedirl.scene import Scene
from smedirl.sim import TrajectoryLog, load_log

#: The fixed frame every position is given in.
WORLD_FRAME = "map"
#: What the writers write: (topic, time in ns, message).
Message = tuple[str, int, Any]


#: What `Run.states` gives of each agent at a row: position [2] m, velocity [2] m/s, heading rad.
AgentState = tuple[np.ndarray, np.ndarray, float]


def human_name(k: int) -> str:
    """The export's name of human k ("human0"): its topics' and frame's part."""
    return f"human{k}"


@dataclass(frozen=True)
class Run:
    """One log to export: its namespace ("orca/test_01_run0", no slashes around), its file
    (relative to the exported path), the log and its scene (the episode is `log.episode`)."""

    namespace: str
    file: str
    log: TrajectoryLog
    scene: Scene

    def topic(self, name: str) -> str:
        """The run's topic `name` ("robot/pose" -> "/orca/test_01_run0/robot/pose")."""
        return f"/{self.namespace}/{name}"

    def frame(self, agent: str) -> str:
        """The frame id of `agent` ("robot", "human0", ...) in this run."""
        return f"{self.namespace}/{agent}"

    @property
    def agents(self) -> list[str]:
        """The run's agents: "robot", then "human0", "human1", ... one per human of the log."""
        return ["robot", *(human_name(k) for k in range(self.log.humans))]

    def goals(self) -> dict[str, np.ndarray]:
        """Each agent's goal (m), by agent name."""
        episode = self.log.episode
        return dict(zip(self.agents, [episode.robot_goal, *(h.goal for h in episode.humans)]))

    def states(self, i: int) -> dict[str, AgentState]:
        """Each agent's (position, velocity, heading) at row `i`, by agent name."""
        log = self.log
        out = {"robot": (log.robot_position[i], log.robot_velocity[i], float(log.robot_heading[i]))}
        for k in range(log.humans):
            out[human_name(k)] = (log.human_position[i, k], log.human_velocity[i, k], float(log.human_heading[i, k]))
        return out


def find_runs(path: Path) -> list[Run]:
    """The runs at `path` (a log, a simulate/evaluate folder or a demo folder), in a fixed order;
    every log is checked as a demo's is (`smedirl.demos.check_log`), and the meta the export
    reads (radii, policy, seed, run, outcome) too."""
    if is_file(path):
        found = [(path.stem, path.name, _checked(path))]
    elif is_file(path / MANIFEST):
        found = [(Path(d.file).stem, d.file, log) for d, log in read_demos(path)]
    elif _is_dir(path):
        files = sorted((path / "logs").glob("**/*.npz"))
        if not files:
            raise InputError(
                path, None, f"no logs/**/*.npz and no {MANIFEST}: not a simulate, evaluate or demos folder"
            )
        logs = path / "logs"
        found = [
            (f.relative_to(logs).with_suffix("").as_posix(), f.relative_to(path).as_posix(), _checked(f)) for f in files
        ]
    else:
        raise InputError(path, None, "no such trajectory log or folder")
    scenes: dict[tuple, Scene] = {}
    runs, taken = [], set[str]()
    for name, file, log in found:
        source = path / file if _is_dir(path) else path
        check_meta(source, log.meta)
        key = (log.meta["scene"]["source"], log.meta["scene"]["name"])
        if key not in scenes:
            scenes[key] = log_scene(log)
        namespace = _unique(ros_name(name), taken)
        taken.add(namespace)
        runs.append(Run(namespace, file, log, scenes[key]))
    return runs


def _is_dir(path: Path) -> bool:
    """Whether `path` names a folder; False for a name the system cannot look up."""
    try:
        return path.is_dir()
    except (OSError, ValueError):
        return False


def _checked(path: Path) -> TrajectoryLog:
    log = load_log(path)
    check_log(path, log)
    return log


def check_meta(path: Path, meta: dict) -> None:
    """Check the meta fields the export reads beyond `check_log`'s; a bad one names its field."""
    f = Fields(meta, path, "meta")
    radii = f.sub("radii")
    radii.number("robot", positive=True)
    radii.number("human", positive=True)
    f.text("policy")
    f.integer("seed")
    f.integer("run")
    outcome = f.sub("outcome")
    outcome.text("status")
    outcome.number("duration", minimum=0.0)
    outcome.integer("steps", minimum=0)


def ros_name(name: str) -> str:
    """`name` ("a/b-1") as a relative ROS name: each part a token of letters, digits and `_`."""
    tokens = [re.sub(r"[^A-Za-z0-9_]", "_", part) for part in name.split("/") if part]
    return "/".join(f"_{t}" if t[0].isdigit() else t for t in tokens)


def _unique(name: str, taken: set[str]) -> str:
    candidate, k = name, 1
    while candidate in taken:
        k += 1
        candidate = f"{name}_{k}"
    return candidate


def stamp(t: float) -> int:
    """A log time (s from the episode's start) as integer nanoseconds: the export's clock."""
    return int(round(t * 1e9))


def yaw_quaternion(yaw: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation by `yaw` rad about z."""
    return 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)


def occupancy_cells(scene: Scene) -> np.ndarray:
    """The scene grid's occupancy as ROS map values [rows, cols] int8: 100 occupied, 0 free."""
    return np.where(scene.occupancy, 100, 0).astype(np.int8)


def episode_info(run: Run) -> dict:
    """The episode metadata of a run: namespace, log file, episode id, its number of humans,
    policy, seed, run and outcome (and takeover, if any)."""
    meta = run.log.meta
    head = {
        "namespace": run.namespace,
        "log": run.file,
        "episode": run.log.episode.id,
        "humans": run.log.humans,
        "policy": meta["policy"],
        "seed": meta["seed"],
        "run": meta["run"],
        "outcome": meta["outcome"],
    }
    if "takeover" in meta:
        head["takeover"] = meta["takeover"]
    return head


def timeline(run: Run) -> Iterator[tuple[str, int]]:
    """The run's rows and replans in time order: ("row", i) for each row, ("plan", k) for each
    replan, a replan right after the row of its time."""
    plan_times = [] if run.log.plans is None else list(run.log.plans.time)
    k = 0
    for i, t in enumerate(run.log.time):
        yield "row", i
        while k < len(plan_times) and plan_times[k] <= t:
            yield "plan", k
            k += 1
    for rest in range(k, len(plan_times)):
        yield "plan", rest


def merged(runs: list[Run], messages: Callable[[Run], Iterator[Message]]) -> Iterator[Message]:
    """The `messages` of every run in one time order (ties in run order), one run's at a time
    in memory."""
    return heapq.merge(*(messages(run) for run in runs), key=lambda item: item[1])
