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
from dataclasses import dataclass, fields, replace
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from smedirl.errors import InputError
from smedirl.fields import (
    Fields,
    brief,
    finite_number,
    identifier_rule,
    is_file,
    is_identifier,
    read_yaml,
    safe_name,
)
from smedirl.io_utils import atomic_write_text
from smedirl.scene import Scene, path_field, reachable

EPISODES_FORMAT = "smedirl-episodes"
#: Standard deviations / half-widths of the per-run jitter (scaled by `jitter`).
SPEED_JITTER = 0.05  # relative, Gaussian
DELAY_JITTER = 0.3  # s, uniform +-
POSITION_JITTER = 0.05  # m, uniform in a disk
#: Most episodes in a suite: each is checked against the scene when the suite is loaded.
MAX_EPISODES = 10_000
#: Most random draws `sample_episode` makes before it gives up on a scene that leaves no room.
MAX_DRAWS = 10_000
#: Largest human start delay (s, the longest run) and preferred speed (m/s, a sprint).
MAX_DELAY = 3600.0
MAX_HUMAN_SPEED = 10.0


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
        id=f.identifier("id"),
        robot_start=robot.array("start", (2,)),
        robot_goal=robot.array("goal", (2,)),
        human_start=human.array("start", (2,)),
        human_goal=human.array("goal", (2,)),
        human_delay=human.number("delay", 0.0, minimum=0.0, maximum=MAX_DELAY),
        human_speed=human.number("speed", positive=True, maximum=MAX_HUMAN_SPEED),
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
    if not path.suffix and not is_file(path):
        path = builtin_suite_path(scene.name, str(name_or_path))
        if not is_file(path):
            raise InputError(name_or_path, None, f"no such suite file or shipped suite for '{scene.name}'")
    doc = Fields(read_yaml(path), path)
    doc.check_format(EPISODES_FORMAT, (1,))
    if doc.text("scene") != scene.name:
        raise doc.error("scene", f"the suite is for scene {brief(doc.data['scene'])}, not {scene.name!r}")
    entries = doc.items("episodes", max_length=MAX_EPISODES)
    doc.done()
    episodes = [episode_from_dict(entry, path, f"episodes[{k}]") for k, entry in enumerate(entries)]
    check_ids([e.id for e in episodes], path)
    for k, ep in enumerate(episodes):
        validate_episode(ep, scene, path, f"episodes[{k}]")
    return episodes


def check_ids(ids: list[str], source=None) -> None:
    """Reject ids that are not identifiers, repeat, or name the same log file: `evaluate` writes
    `safe_name(id)`, and macOS and Windows file names ignore case."""
    seen: dict[str, str] = {}
    for k, episode_id in enumerate(ids):
        if not is_identifier(episode_id):
            raise InputError(source, f"episodes[{k}].id", f"{identifier_rule()}, got {brief(episode_id)}")
        name = safe_name(episode_id).lower()
        if name in seen:
            other = seen[name]
            same = other == episode_id
            why = f"duplicate episode id {other!r}" if same else f"ids {other!r} and {episode_id!r} name the same log"
            raise InputError(source, "episodes.id", why)
        seen[name] = episode_id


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
        if not reachable(scene, radius, start, goal):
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

    In a scene with regions, the robot travels one of the scene's routes (from a point of one
    region to a point of another, at least `min_travel` apart) and the human the same route the
    other way. In a scene without regions but with a passage, positions are drawn in the
    door's frame: `along` is the distance from the door across the wall (m), `lateral` the
    offset along the wall (m). In a scene with neither, the robot goes from a free point to
    another `min_travel` or more away and the human from within `goal_lateral` of the robot's
    goal to within `goal_lateral` of its start. Conflicts have the human reaching the meeting
    point (`meeting_point`: a passage on the robot's way, else its path's midpoint) `conflict_lag`
    seconds after the robot would (the robot is faster and otherwise wins the race);
    non-conflicts let the robot through well before.
    """

    start_along: tuple[float, float] = (1.4, 2.8)
    start_lateral: float = 0.7
    goal_along: tuple[float, float] = (1.6, 2.8)
    goal_lateral: float = 1.6
    human_speed: tuple[float, float] = (0.9, 1.2)
    conflict_lag: tuple[float, float] = (-0.2, 0.5)  # s, human arrival minus robot arrival
    free_lag: tuple[float, float] = (4.0, 6.0)  # s, for non-conflict episodes
    margin: float = 0.1  # m of clearance beyond the agent's radius at starts and goals
    min_travel: float = 3.0  # m between the robot's start and goal (scenes with regions, or none)

    def __post_init__(self) -> None:
        for f in fields(self):
            pair = isinstance(f.default, tuple)
            value = _check_range(f.name, getattr(self, f.name), pair, f.name.endswith("_lag"))
            object.__setattr__(self, f.name, value if pair else value[0])
        if not 0 < self.human_speed[0] <= self.human_speed[1] <= MAX_HUMAN_SPEED:
            raise InputError(None, "human_speed", f"must lie in (0, {MAX_HUMAN_SPEED:g}] m/s, got {self.human_speed}")


def _check_range(name: str, value: Any, pair: bool, signed: bool) -> tuple[float, ...]:
    """One field of an `EpisodeDistribution`: a finite number, or a (MIN, MAX) pair with
    MIN <= MAX; not negative unless `signed`. Returns its floats (-0.0 made 0.0, so that
    +-lateral is an interval numpy accepts)."""
    parts = value if pair and isinstance(value, tuple) and len(value) == 2 else None if pair else (value,)
    numbers = [finite_number(v) for v in parts or (None,)]
    if None in numbers:
        raise InputError(None, name, f"expected {'MIN,MAX' if pair else 'a finite number'}, got {brief(value)}")
    if numbers[0] > numbers[-1]:  # type: ignore[operator]
        raise InputError(None, name, f"MIN must not exceed MAX, got {brief(value)}")
    if not signed and numbers[0] < 0:  # type: ignore[operator]
        raise InputError(None, name, f"must not be negative, got {brief(value)}")
    return tuple(x + 0.0 for x in numbers)  # type: ignore[operator]


def sample_episode(
    scene: Scene,
    rng: np.random.Generator,
    episode_id: str,
    conflict: bool,
    robot_speed: float = 1.3,
    dist: EpisodeDistribution = EpisodeDistribution(),
) -> Episode:
    """Draw one valid crossing: robot and human on opposite sides, each going to the other side.

    Gives up with an `InputError` after `MAX_DRAWS` draws, when the scene leaves no room for
    the distribution's starts and goals (or the human cannot arrive as late as asked).
    """
    for _ in range(MAX_DRAWS):
        ep = _draw(scene, rng, episode_id, conflict, robot_speed, dist)
        if ep is not None:
            return ep
    raise InputError(
        scene.source,
        None,
        f"no valid {'conflict' if conflict else 'free'} crossing in {MAX_DRAWS} random draws: the scene leaves no "
        "room around its door for the episode distribution's starts and goals",
    )


def _draw(
    scene: Scene,
    rng: np.random.Generator,
    episode_id: str,
    conflict: bool,
    robot_speed: float,
    dist: EpisodeDistribution,
) -> Episode | None:
    """One random crossing (`sample_episode`), or None when this draw does not give a valid one."""
    if scene.regions:
        ends = _route_ends(scene, rng, dist)
    elif scene.passages:
        ends = _door_ends(scene, rng, dist)
    else:
        ends = _free_ends(scene, rng, dist)
    if ends is None:
        return None
    rs, hs, rg, hg = ends
    radii = (scene.robot_radius, scene.human_radius, scene.robot_radius, scene.human_radius)
    if any(scene.point_clearance(*p) < r + dist.margin for p, r in zip((rs, hs, rg, hg), radii)):
        return None
    speed = float(rng.uniform(*dist.human_speed))
    meet = scene.door.center if not scene.regions and scene.passages else meeting_point(scene, rs, rg)
    if meet is None:
        return None
    to_door_r = path_field(scene, scene.robot_radius, meet).distance_at(rs)
    to_door_h = path_field(scene, scene.human_radius, meet).distance_at(hs)
    lag = float(rng.uniform(*(dist.conflict_lag if conflict else dist.free_lag)))
    delay = to_door_r / robot_speed + lag - to_door_h / speed
    if not 0 <= delay <= MAX_DELAY:  # too close to arrive that late, or cut off from the door
        return None
    ep = Episode(episode_id, rs, rg, hs, hg, round(delay, 2), round(speed, 3), conflict)
    try:
        validate_episode(ep, scene)
    except InputError:
        return None
    return ep


Ends = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]  # robot start, human start, robot goal, human goal


def _door_ends(scene: Scene, rng: np.random.Generator, dist: EpisodeDistribution) -> Ends:
    """Starts and goals in the door's frame, on opposite sides (see `EpisodeDistribution`)."""
    door = scene.door
    side = 1 if rng.uniform() < 0.5 else -1

    def draw(sign: int, along: tuple[float, float], lateral: float) -> np.ndarray:
        return (
            door.center
            + sign * rng.uniform(*along) * door.normal
            + rng.uniform(-lateral, lateral) * door.wall_direction
        )

    rs, hs = draw(side, dist.start_along, dist.start_lateral), draw(-side, dist.start_along, dist.start_lateral)
    rg, hg = draw(-side, dist.goal_along, dist.goal_lateral), draw(side, dist.goal_along, dist.goal_lateral)
    return rs, hs, rg, hg


def _route_ends(scene: Scene, rng: np.random.Generator, dist: EpisodeDistribution) -> Ends | None:
    """The robot on one of the scene's routes, the human on it the other way."""
    source, target = scene.routes[int(rng.integers(len(scene.routes)))]
    regions = {r.name: r for r in scene.regions}
    rs, hg = regions[source].sample(rng), regions[source].sample(rng)
    rg, hs = regions[target].sample(rng), regions[target].sample(rng)
    if rs is None or hg is None or rg is None or hs is None or np.linalg.norm(rg - rs) < dist.min_travel:
        return None
    return rs, hs, rg, hg


def _free_ends(scene: Scene, rng: np.random.Generator, dist: EpisodeDistribution) -> Ends | None:
    """Anywhere free: the robot min_travel or more, the human from near its goal to near its start."""
    xmin, xmax, ymin, ymax = scene.bounds
    rs, rg = rng.uniform((xmin, ymin), (xmax, ymax)), rng.uniform((xmin, ymin), (xmax, ymax))
    if np.linalg.norm(rg - rs) < dist.min_travel:
        return None

    def near(p: np.ndarray) -> np.ndarray:
        r, a = dist.goal_lateral * np.sqrt(rng.uniform()), rng.uniform(0, 2 * np.pi)
        return p + r * np.array([np.cos(a), np.sin(a)])

    return rs, near(rg), rg, near(rs)


def meeting_point(scene: Scene, start: np.ndarray, goal: np.ndarray) -> np.ndarray | None:
    """Where a crossing is timed to meet: of the passages on the robot's way from start to goal
    (going through its centre is at most the passage's width longer than the shortest path),
    the one nearest the goal, which the human (walking the route the other way) reaches first;
    else the shortest path's midpoint. None if the goal cannot be reached."""
    r = scene.robot_radius
    to_goal, to_start = path_field(scene, r, goal).distance, path_field(scene, r, start).distance
    total = float(path_field(scene, r, goal).distance_at(start))
    if not np.isfinite(total):
        return None
    detour = to_goal + to_start - total  # inf off the reachable cells
    passing = []
    for door in scene.passages:
        cell = scene.grid.to_cell(door.center)
        i, j = int(cell[0]), int(cell[1])
        if scene.grid.contains(cell) and detour[i, j] <= door.width:
            passing.append((to_goal[i, j], door.center))
    if passing:
        return min(passing, key=lambda pair: pair[0])[1]
    on_path = detour <= 1.5 * scene.grid.resolution
    score = np.full(on_path.shape, np.inf)
    score[on_path] = np.abs(to_goal[on_path] - to_start[on_path]) + 2 * detour[on_path]
    best = np.array(np.unravel_index(int(np.argmin(score)), score.shape))
    return scene.grid.to_world(best)


def write_suite(path: str | Path, scene: Scene, episodes: list[Episode]) -> None:
    """Write episodes as a suite file (atomically); refuses what `load_suite` would reject."""
    if not 0 < len(episodes) <= MAX_EPISODES:
        raise InputError(path, "episodes", f"a suite holds 1 to {MAX_EPISODES} episodes, got {len(episodes)}")
    check_ids([e.id for e in episodes], path)
    doc = {"format": EPISODES_FORMAT, "version": 1, "scene": scene.name, "episodes": [e.to_dict() for e in episodes]}
    atomic_write_text(path, yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))
