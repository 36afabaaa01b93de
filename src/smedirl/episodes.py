"""Episodes: who starts where, goes where, when and how fast; suites of them; run jitter.

Episode file format (see docs/formats.md, "Episode suite"):

    format: smedirl-episodes
    version: 1
    scene: doorway                     # the scene the episodes are meant for
    episodes:
      - id: test-01
        conflict: true                 # optional label: both reach the door at about once
        robot: {start: [x, y], goal: [x, y]}
        human: {start: [x, y], goal: [x, y], delay: 0.8, speed: 1.1}   # s, m/s
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from smedirl.errors import InputError
from smedirl.fields import Fields, read_yaml
from smedirl.io_utils import atomic_write_text
from smedirl.scene import Scene, path_field

EPISODES_FORMAT = "smedirl-episodes"
#: Standard deviations / half-widths of the per-run jitter (scaled by `jitter`).
SPEED_JITTER = 0.05  # relative, Gaussian
DELAY_JITTER = 0.3  # s, uniform +-
POSITION_JITTER = 0.05  # m, uniform in a disk


@dataclass(frozen=True)
class Episode:
    """One crossing: starts, goals, the human's start delay and preferred speed."""

    id: str
    robot_start: np.ndarray  # [2] metres
    robot_goal: np.ndarray  # [2] metres
    human_start: np.ndarray  # [2] metres
    human_goal: np.ndarray  # [2] metres
    human_delay: float  # seconds before the human starts walking
    human_speed: float  # m/s, the human's preferred speed
    conflict: bool | None = None  # designed to meet in the door (a label, not used by agents)

    def __post_init__(self) -> None:
        for name in ("robot_start", "robot_goal", "human_start", "human_goal"):
            value = np.asarray(getattr(self, name), dtype=np.float64)
            if value.shape != (2,):
                raise ValueError(f"episode {self.id}: {name} must have shape [2]")
            object.__setattr__(self, name, value)

    def to_dict(self) -> dict:
        """The episode as plain YAML/JSON-ready data (the suite file's entry)."""
        d: dict[str, Any] = {
            "id": self.id,
            "robot": {"start": _pt(self.robot_start), "goal": _pt(self.robot_goal)},
            "human": {
                "start": _pt(self.human_start),
                "goal": _pt(self.human_goal),
                "delay": round(float(self.human_delay), 4),
                "speed": round(float(self.human_speed), 4),
            },
        }
        if self.conflict is not None:
            d["conflict"] = bool(self.conflict)
        return d


def _pt(p: np.ndarray) -> list[float]:
    return [round(float(v), 4) for v in p]


def episode_from_dict(data, source, prefix: str = "") -> Episode:
    """Parse one episode mapping (fields as in the suite format); errors name the field."""
    f = Fields(data, source, prefix)
    robot, human = f.sub("robot"), f.sub("human")
    ep = Episode(
        id=str(f.raw("id")),
        robot_start=robot.array("start", (2,)),
        robot_goal=robot.array("goal", (2,)),
        human_start=human.array("start", (2,)),
        human_goal=human.array("goal", (2,)),
        human_delay=human.number("delay", 0.0, minimum=0.0),
        human_speed=human.number("speed", positive=True),
        conflict=f.boolean("conflict", None) if f.data.get("conflict") is not None else None,
    )
    robot.done()
    human.done()
    f.done()
    return ep


def builtin_suite_path(scene_name: str, suite: str) -> Path:
    """Path of a suite shipped in the package, e.g. ("doorway", "test")."""
    return Path(str(resources.files("smedirl") / "data" / "episodes" / scene_name / f"{suite}.yaml"))


def load_suite(name_or_path: str | Path, scene: Scene) -> list[Episode]:
    """Load a shipped suite by name (train/val/test) or a suite file; validates against `scene`."""
    path = Path(name_or_path)
    if not path.suffix and not path.exists():
        path = builtin_suite_path(scene.name, str(name_or_path))
        if not path.exists():
            raise InputError(name_or_path, None, f"no such suite file or shipped suite for '{scene.name}'")
    doc = Fields(read_yaml(path), path)
    doc.check_format(EPISODES_FORMAT, (1,))
    doc.text("scene")
    entries = doc.items("episodes")
    doc.done()
    episodes = []
    for k, entry in enumerate(entries):
        ep = episode_from_dict(entry, path, f"episodes[{k}]")
        validate_episode(ep, scene, path, f"episodes[{k}]")
        episodes.append(ep)
    ids = [e.id for e in episodes]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise InputError(path, "episodes.id", f"duplicate episode id {dup[0]!r}")
    return episodes


def validate_episode(ep: Episode, scene: Scene, source=None, prefix: str = "") -> None:
    """Reject starts/goals off the world or in obstacles, unreachable goals, overlapping starts."""
    pre = f"{prefix}." if prefix else ""
    checks = [
        ("robot.start", ep.robot_start, scene.robot_radius),
        ("robot.goal", ep.robot_goal, scene.robot_radius),
        ("human.start", ep.human_start, scene.human_radius),
        ("human.goal", ep.human_goal, scene.human_radius),
    ]
    xmin, xmax, ymin, ymax = scene.bounds
    for name, p, radius in checks:
        if not (xmin <= p[0] <= xmax and ymin <= p[1] <= ymax):
            raise InputError(source, pre + name, f"{_pt(p)} lies outside the world {scene.bounds}")
        if scene.point_clearance(*p) < radius:
            raise InputError(source, pre + name, f"{_pt(p)} lies inside or too close to an obstacle")
    gap = float(np.linalg.norm(ep.robot_start - ep.human_start))
    if gap < scene.robot_radius + scene.human_radius:
        raise InputError(source, pre + "human.start", f"the agents overlap at start ({gap:.2f} m apart)")
    for who, start, goal, radius in (
        ("robot", ep.robot_start, ep.robot_goal, scene.robot_radius),
        ("human", ep.human_start, ep.human_goal, scene.human_radius),
    ):
        if not np.isfinite(path_field(scene, radius, goal).distance_at(start)):
            raise InputError(source, f"{pre}{who}.goal", f"unreachable from {who}.start")


def run_rng(seed: int, run: int, episode_id: str) -> np.random.Generator:
    """The generator of one (seed, run, episode): independent streams, stable across processes."""
    return np.random.default_rng([seed, run, zlib.crc32(episode_id.encode())])


def run_seed(seed: int, run: int, episode_id: str) -> int:
    """An integer seed for a policy's own generator in one (seed, run, episode)."""
    return int(np.random.SeedSequence([seed, run, zlib.crc32(episode_id.encode()), 1]).generate_state(1)[0])


def jittered(ep: Episode, scene: Scene, rng: np.random.Generator, scale: float = 1.0) -> Episode:
    """The episode as one run sees it: the human's speed, delay and both starts jittered.

    The jitter is small enough to keep the episode's character; a start that would land in an
    obstacle is redrawn. `scale` = 0 returns the episode unchanged.
    """
    if scale == 0:
        return ep
    speed = ep.human_speed * float(np.clip(1 + scale * SPEED_JITTER * rng.standard_normal(), 0.8, 1.2))
    delay = max(0.0, ep.human_delay + scale * DELAY_JITTER * rng.uniform(-1, 1))
    starts = []
    for start, radius in ((ep.robot_start, scene.robot_radius), (ep.human_start, scene.human_radius)):
        for _ in range(20):
            r = scale * POSITION_JITTER * np.sqrt(rng.uniform())
            a = rng.uniform(0, 2 * np.pi)
            p = start + r * np.array([np.cos(a), np.sin(a)])
            if scene.point_clearance(*p) >= radius:
                break
        else:
            p = start
        starts.append(p)
    return replace(ep, robot_start=starts[0], human_start=starts[1], human_delay=delay, human_speed=speed)


@dataclass(frozen=True)
class EpisodeDistribution:
    """Where random crossings start and end, and how their timing is drawn.

    Positions are drawn in the door's frame: `along` is the distance from the door across
    the wall (m), `lateral` the offset along the wall (m). Conflicts are near head-on with
    the human reaching the door `conflict_lag` seconds after the robot would (the robot is
    faster and otherwise wins the race); non-conflicts let the robot through well before.
    """

    start_along: tuple[float, float] = (1.4, 2.8)
    start_lateral: float = 0.7
    goal_along: tuple[float, float] = (1.6, 2.8)
    goal_lateral: float = 1.6
    human_speed: tuple[float, float] = (0.9, 1.2)
    conflict_lag: tuple[float, float] = (-0.2, 0.5)  # s, human arrival minus robot arrival
    free_lag: tuple[float, float] = (4.0, 6.0)  # s, for non-conflict episodes
    margin: float = 0.1  # m of clearance beyond the agent's radius at starts and goals


def sample_episode(
    scene: Scene,
    rng: np.random.Generator,
    episode_id: str,
    conflict: bool,
    robot_speed: float = 1.3,
    dist: EpisodeDistribution = EpisodeDistribution(),
) -> Episode:
    """Draw one valid crossing: robot and human on opposite sides, each going to the other side."""
    door = scene.door
    while True:
        side = 1 if rng.uniform() < 0.5 else -1

        def draw(sign: int, along: tuple[float, float], lateral: float) -> np.ndarray:
            return (
                door.center
                + sign * rng.uniform(*along) * door.normal
                + rng.uniform(-lateral, lateral) * door.wall_direction
            )

        rs, hs = draw(side, dist.start_along, dist.start_lateral), draw(-side, dist.start_along, dist.start_lateral)
        rg, hg = draw(-side, dist.goal_along, dist.goal_lateral), draw(side, dist.goal_along, dist.goal_lateral)
        radii = (scene.robot_radius, scene.human_radius, scene.robot_radius, scene.human_radius)
        if any(scene.point_clearance(*p) < r + dist.margin for p, r in zip((rs, hs, rg, hg), radii)):
            continue
        speed = float(rng.uniform(*dist.human_speed))
        to_door_r = path_field(scene, scene.robot_radius, door.center).distance_at(rs)
        to_door_h = path_field(scene, scene.human_radius, door.center).distance_at(hs)
        lag = float(rng.uniform(*(dist.conflict_lag if conflict else dist.free_lag)))
        delay = to_door_r / robot_speed + lag - to_door_h / speed
        if delay < 0:  # the human is too close to arrive that late: draw again
            continue
        ep = Episode(episode_id, rs, rg, hs, hg, round(delay, 2), round(speed, 3), conflict)
        try:
            validate_episode(ep, scene)
        except InputError:
            continue
        return ep


def write_suite(path: str | Path, scene: Scene, episodes: list[Episode]) -> None:
    """Write episodes as a suite file (atomically)."""
    doc = {"format": EPISODES_FORMAT, "version": 1, "scene": scene.name, "episodes": [e.to_dict() for e in episodes]}
    atomic_write_text(path, yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))
