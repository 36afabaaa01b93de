"""A person's teleoperation session, without the web: episodes to demonstrate, the running
simulation, the person's command, and accepted demonstrations written to a demo folder.

Demonstration i drives episode i mod E as run i div E (as `smedirl demos` counts them), with
the run's jitter from (seed, run, episode id). The person's command becomes the robot's
waypoint once a policy period, exactly where a policy's `act` would: a direction (keys,
gamepad) puts it `max_speed * policy_period` ahead, scaled by the stick; clicked waypoints are
followed in turn. Every human of the episode (1 to `MAX_HUMANS`) walks by its model in the
same `Simulation` that `simulate` runs; the page is told each one's position and goal, in the
episode's order (`humans`, `human_goals`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from smedirl.demos import MANIFEST, Demo, read_demos, write_manifest
from smedirl.episodes import Episode, jittered, run_rng
from smedirl.errors import InputError, SmedirlError
from smedirl.fields import Fields, read_json
from smedirl.io_utils import staged_output
from smedirl.scene import Scene
from smedirl.sim import SimConfig, Simulation, make_log, save_log
from smedirl.sim.core import POSITION
from smedirl.web.server import MessageError

#: The name a person's demonstrations carry as their policy.
PERSON = "person"
#: Clicked waypoints a person may queue, and how near (m) the robot must come to one to go on.
MAX_WAYPOINTS = 32
WAYPOINT_REACHED = 0.1
#: Messages a page may send: type -> its numeric fields.
KINDS: dict[str, tuple[str, ...]] = {
    "start": (),
    "pause": (),
    "redo": (),
    "accept": (),
    "next": (),
    "drive": ("x", "y"),
    "waypoint": ("x", "y"),
}


@dataclass
class Command:
    """What the person asks for: a direction in the unit disk, or waypoints to visit."""

    direction: tuple[float, float] = (0.0, 0.0)
    waypoints: list[tuple[float, float]] = field(default_factory=list)


class DemoFolder:
    """The output demo folder: its accepted demonstrations, rewritten atomically on each accept."""

    def __init__(self, out: Path, scene: Scene, resume: bool, overwrite: bool = False):
        self.out, self.scene, self.overwrite = Path(out), scene, overwrite
        self.demos: list[Demo] = []
        if (self.out / MANIFEST).exists():
            if not resume:
                raise InputError(self.out, None, "already holds demonstrations: pass --resume to continue them")
            self.demos = [d for d, _ in read_demos(self.out)]
            name = Fields(read_json(self.out / MANIFEST), self.out / MANIFEST).sub("scene").identifier("name")
            if name != scene.name:
                raise InputError(self.out / MANIFEST, "scene", f"demonstrations of {name!r}, not {scene.name!r}")
        with staged_output(self.out, "teleop", overwrite=overwrite, merge=True):
            pass  # refuse a folder smedirl did not write now, not at the first accept

    def add(self, sim: Simulation, seed: int, run: int) -> Demo:
        """Write the finished run as the next demonstration, then the manifest naming it."""
        used = {d.file for d in self.demos}
        k = len(self.demos)
        while f"demo_{k:03d}.npz" in used:
            k += 1
        name = f"demo_{k:03d}.npz"
        demo = Demo(name, sim.episode.id, run, seed, PERSON, sim.status)
        with staged_output(self.out, "teleop", overwrite=self.overwrite, merge=True) as tmp:
            save_log(make_log(sim, PERSON, seed, run), tmp / name)  # "demo_*" moves in before the manifest
            write_manifest(tmp, self.scene, [*self.demos, demo])
        self.demos.append(demo)
        return demo


class TeleopSession:
    """The episodes to demonstrate and the one being driven; `handle` takes a page's messages,
    `tick` advances the simulation one policy period while running."""

    def __init__(
        self, scene: Scene, episodes: list[Episode], folder: DemoFolder, count: int, seed: int, config: SimConfig
    ):
        self.scene, self.episodes, self.folder = scene, episodes, folder
        self.count, self.seed, self.config = count, seed, config
        self.slot = -1
        self.accepted = 0  # of the `count` demonstrations
        self.phase = "ready"
        self.command = Command()
        self.sim: Simulation | None = None
        self.next_slot()

    def slot_of(self, i: int) -> tuple[Episode, int]:
        """Demonstration i's episode and run."""
        return self.episodes[i % len(self.episodes)], i // len(self.episodes)

    def next_slot(self) -> None:
        """Move to the next demonstration not yet accepted with this seed (after the current one,
        cyclically)."""
        accepted = {(d.episode, d.run) for d in self.folder.demos if d.seed == self.seed}
        todo = [i for i in range(self.count) if (self.slot_of(i)[0].id, self.slot_of(i)[1]) not in accepted]
        self.accepted = self.count - len(todo)
        if not todo:
            self.phase, self.sim = "done", None
            return
        self.slot = next((i for i in todo if i > self.slot), todo[0])
        self.restart()

    def restart(self) -> None:
        """Start the current demonstration over, from its first step."""
        ep, run = self.slot_of(self.slot)
        self.sim = Simulation(self.scene, jittered(ep, self.scene, run_rng(self.seed, run, ep.id)), self.config)
        self.phase, self.command = "ready", Command()

    def handle(self, msg: dict) -> Demo | None:
        """Act on one decoded message; the demonstration written on "accept". A message that
        does not fit the phase raises a MessageError."""
        kind = msg["type"]
        if self.phase == "done":
            raise MessageError("every demonstration is recorded")
        if kind in ("drive", "waypoint"):
            self._steer(kind, float(msg["x"]), float(msg["y"]))
        elif kind == "start":
            if self.phase == "finished":
                raise MessageError("this run has ended: redo, accept or next")
            self.phase = "running"
        elif kind == "pause":
            if self.phase == "running":
                self.phase = "paused"
        elif kind == "redo":
            self.restart()
        elif kind == "next":
            self.next_slot()
        elif kind == "accept":
            return self._accept()
        return None

    def _steer(self, kind: str, x: float, y: float) -> None:
        if kind == "drive":
            norm = math.hypot(x, y)
            self.command = Command((x / norm, y / norm) if norm > 1 else (x, y))
            return
        xmin, xmax, ymin, ymax = self.scene.bounds
        if not (xmin <= x <= xmax and ymin <= y <= ymax):
            raise MessageError("waypoint outside the scene")
        if len(self.command.waypoints) >= MAX_WAYPOINTS:
            raise MessageError(f"at most {MAX_WAYPOINTS} waypoints")
        self.command = Command(waypoints=[*self.command.waypoints, (x, y)])

    def _accept(self) -> Demo:
        assert self.sim is not None
        if self.phase != "finished":
            raise MessageError("accept a run once it has ended")
        if self.sim.status != "success":
            raise MessageError(f"only a successful run is a demonstration (this one: {self.sim.status})")
        try:
            demo = self.folder.add(self.sim, self.seed, self.slot_of(self.slot)[1])
        except (SmedirlError, OSError) as err:  # the folder in use by another process, a full disk
            raise MessageError(f"could not write the demonstration ({err}); accept again") from None
        self.next_slot()
        return demo

    def waypoint(self) -> tuple[float, float]:
        """The robot's waypoint for the next policy period, from the person's command."""
        assert self.sim is not None
        x, y = self.sim.robot_states[self.sim.step_index, POSITION]
        points = self.command.waypoints
        while points and math.hypot(points[0][0] - x, points[0][1] - y) < WAYPOINT_REACHED:
            points.pop(0)
        if points:
            return points[0]
        reach = self.config.robot_max_speed * self.config.policy_period
        dx, dy = self.command.direction
        return x + dx * reach, y + dy * reach

    def tick(self) -> None:
        """One policy period of the simulation, while running; the run ends the phase."""
        if self.phase != "running" or self.sim is None:
            return
        self.sim.advance(self.waypoint())
        if self.sim.done:
            self.phase = "finished"

    def state(self) -> dict:
        """The page's view of the session now: the robot's position, each human's (`humans`,
        [N][2]), every goal and the queued waypoints."""
        out: dict = {"type": "state", "phase": self.phase, "accepted": self.accepted, "total": self.count}
        if self.sim is None:
            return out
        k = self.sim.step_index
        ep = self.sim.episode
        return out | {
            "slot": self.slot,
            "episode": ep.id,
            "run": self.slot_of(self.slot)[1],
            "time": round(self.sim.time, 3),
            "step": self.sim.step_index,
            "status": self.sim.status,
            "robot": np.round(self.sim.robot_states[k, POSITION], 4).tolist(),
            "humans": np.round(self.sim.human_states[k, :, POSITION], 4).tolist(),
            "robot_goal": np.round(ep.robot_goal, 4).tolist(),
            "human_goals": [np.round(h.goal, 4).tolist() for h in ep.humans],
            "waypoints": [list(p) for p in self.command.waypoints],
        }
