"""Episodes: who starts where, goes where, when and how fast; suites of them; run jitter.

Episode file format (see docs/formats.md, "Episode suite"):

    format: smedirl-episodes
    version: 2
    scene: doorway                     # the scene the episodes are meant for
    episodes:
      - id: test-01
        conflict: true                 # optional label: both reach the door at about once
        robot: {start: [x, y], goal: [x, y]}
        humans:                        # 1 to MAX_HUMANS, each with its own model (optional)
          - {start: [x, y], goal: [x, y], delay: 0.8, speed: 1.1, model: social-force}   # s, m/s

Version 1 files (one `human:` mapping in place of the `humans:` list) still load.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable, Iterator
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
#: Most random draws `sample_episode` makes per human before it gives up on a scene that leaves
#: no room, and of one more human beside the humans drawn so far before it draws the episode again.
MAX_DRAWS = 10_000
OTHER_DRAWS = 200
#: Largest human start delay (s, the longest run) and preferred speed (m/s, a sprint).
MAX_DELAY = 3600.0
MAX_HUMAN_SPEED = 10.0
#: Most humans in one episode.
MAX_HUMANS = 4
#: How a human moves (see `smedirl.sim.core`): the right-of-way ORCA walker, one that ignores
#: the robot, and Helbing & Molnar's social force walker. An episode's human without a model
#: is "orca" unless the run names one for all (`SimConfig.human_model`).
HUMAN_MODELS = ("orca", "invisible", "social-force")
DEFAULT_HUMAN_MODEL = "orca"


def _as_points(obj: Any, names: tuple[str, ...], what: str) -> None:
    """Make the fields `names` of the frozen dataclass `obj` float64 arrays of shape [2]."""
    for name in names:
        value = np.asarray(getattr(obj, name), dtype=np.float64)
        if value.shape != (2,):
            raise ValueError(f"{what}: {name} must have shape [2]")
        object.__setattr__(obj, name, value)


@dataclass(frozen=True)
class Human:
    """One human of an episode: where it starts and goes, when and how fast, and how it moves."""

    start: np.ndarray  # [2] metres
    goal: np.ndarray  # [2] metres
    delay: float = 0.0  # seconds before it starts walking
    speed: float = 1.0  # m/s, its preferred speed
    model: str | None = None  # one of HUMAN_MODELS; None: the run's choice (DEFAULT_HUMAN_MODEL)

    def __post_init__(self) -> None:
        _as_points(self, ("start", "goal"), "human")
        if self.model is not None and self.model not in HUMAN_MODELS:
            raise ValueError(f"unknown human model {self.model!r} (choose from {', '.join(HUMAN_MODELS)})")

    def to_dict(self) -> dict:
        """The human as plain YAML/JSON-ready data (an entry of the episode's `humans`)."""
        d: dict[str, Any] = {
            "start": _pt(self.start),
            "goal": _pt(self.goal),
            "delay": round(float(self.delay), 4),
            "speed": round(float(self.speed), 4),
        }
        if self.model is not None:
            d["model"] = self.model
        return d


@dataclass(frozen=True)
class Episode:
    """One crossing: the robot's start and goal, and 1 to MAX_HUMANS humans."""

    id: str
    robot_start: np.ndarray  # [2] metres
    robot_goal: np.ndarray  # [2] metres
    humans: tuple[Human, ...]
    conflict: bool | None = None  # designed to meet in the door (a label, not used by agents)

    def __post_init__(self) -> None:
        _as_points(self, ("robot_start", "robot_goal"), f"episode {self.id}")
        object.__setattr__(self, "humans", tuple(self.humans))
        if not 1 <= len(self.humans) <= MAX_HUMANS:
            raise ValueError(f"episode {self.id}: 1 to {MAX_HUMANS} humans, got {len(self.humans)}")

    def to_dict(self) -> dict:
        """The episode as plain YAML/JSON-ready data (the suite file's entry, version 2)."""
        d: dict[str, Any] = {
            "id": self.id,
            "robot": {"start": _pt(self.robot_start), "goal": _pt(self.robot_goal)},
            "humans": [h.to_dict() for h in self.humans],
        }
        if self.conflict is not None:
            d["conflict"] = bool(self.conflict)
        return d

    def human_models(self, override: str | None = None) -> tuple[str, ...]:
        """Each human's model: `override` for all where given, else its own or the default."""
        return tuple(override or h.model or DEFAULT_HUMAN_MODEL for h in self.humans)


def _pt(p: np.ndarray) -> list[float]:
    return [round(float(v), 4) for v in p]


def episode_from_dict(data, source, prefix: str = "", version: int | None = None) -> Episode:
    """Parse one episode mapping (fields as in the suite format); errors name the field.

    Version 1 holds one `human:` mapping, version 2 a `humans:` list; with `version` None
    (a log's meta) either is read."""
    f = Fields(data, source, prefix)
    robot = f.sub("robot")
    single = version == 1 or (version is None and "human" in f.data)
    if single:
        humans = [_human(f.sub("human"))]
    else:
        entries = f.items("humans", max_length=MAX_HUMANS)
        humans = [_human(Fields(entry, source, f.name(f"humans[{k}]"))) for k, entry in enumerate(entries)]
    ep = Episode(
        id=f.identifier("id"),
        robot_start=robot.array("start", (2,)),
        robot_goal=robot.array("goal", (2,)),
        humans=tuple(humans),
        conflict=f.boolean("conflict", None) if f.data.get("conflict") is not None else None,
    )
    robot.done()
    f.done()
    return ep


def _human(h: Fields) -> Human:
    """One human's mapping (start, goal, delay, speed, model), every field checked."""
    model = h.text("model") if h.raw("model", None) is not None else None
    if model is not None and model not in HUMAN_MODELS:
        raise h.error("model", f"unknown human model {brief(model)} (choose from {', '.join(HUMAN_MODELS)})")
    human = Human(
        start=h.array("start", (2,)),
        goal=h.array("goal", (2,)),
        delay=h.number("delay", 0.0, minimum=0.0, maximum=MAX_DELAY),
        speed=h.number("speed", positive=True, maximum=MAX_HUMAN_SPEED),
        model=model,
    )
    h.done()
    return human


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
    version = doc.check_format(EPISODES_FORMAT, (1, 2))
    if doc.text("scene") != scene.name:
        raise doc.error("scene", f"the suite is for scene {brief(doc.data['scene'])}, not {scene.name!r}")
    entries = doc.items("episodes", max_length=MAX_EPISODES)
    doc.done()
    episodes = [episode_from_dict(entry, path, f"episodes[{k}]", version) for k, entry in enumerate(entries)]
    check_ids([e.id for e in episodes], path)
    for k, ep in enumerate(episodes):
        validate_episode(ep, scene, path, f"episodes[{k}]", version)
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


def validate_episode(ep: Episode, scene: Scene, source=None, prefix: str = "", version: int = 2) -> None:
    """Reject starts/goals off the world or in obstacles, unreachable goals, overlapping starts.

    Errors name the field as a suite file of `version` spells it (`human.start` in version 1,
    `humans[k].start` in version 2)."""
    pre = f"{prefix}." if prefix else ""
    agents = [("robot", ep.robot_start, ep.robot_goal, scene.robot_radius)]
    names = ["human"] if version == 1 else [f"humans[{k}]" for k in range(len(ep.humans))]
    agents += [(name, h.start, h.goal, scene.human_radius) for name, h in zip(names, ep.humans)]
    xmin, xmax, ymin, ymax = scene.bounds
    for who, start, goal, radius in agents:
        for name, p in ((f"{who}.start", start), (f"{who}.goal", goal)):
            if not (xmin <= p[0] <= xmax and ymin <= p[1] <= ymax):
                raise InputError(source, pre + name, f"{_pt(p)} lies outside the world {scene.bounds}")
            if scene.point_clearance(*p) < radius:
                raise InputError(source, pre + name, f"{_pt(p)} lies inside or too close to an obstacle")
    for k, (who, start, _, radius) in enumerate(agents):
        for other, other_start, _, other_radius in agents[:k]:
            gap = float(np.linalg.norm(start - other_start))
            if gap < radius + other_radius:
                raise InputError(source, f"{pre}{who}.start", f"overlaps {other} at start ({gap:.2f} m apart)")
    for who, start, goal, radius in agents:
        if not reachable(scene, radius, start, goal):
            raise InputError(source, f"{pre}{who}.goal", f"unreachable from {who}.start")


def run_rng(seed: int, run: int, episode_id: str) -> np.random.Generator:
    """The generator of one (seed, run, episode): independent streams, stable across processes."""
    return np.random.default_rng([seed, run, zlib.crc32(episode_id.encode())])


def run_seed(seed: int, run: int, episode_id: str) -> int:
    """An integer seed for a policy's own generator in one (seed, run, episode)."""
    return int(np.random.SeedSequence([seed, run, zlib.crc32(episode_id.encode()), 1]).generate_state(1)[0])


def jittered(ep: Episode, scene: Scene, rng: np.random.Generator, scale: float = 1.0) -> Episode:
    """The episode as one run sees it: each human's speed and delay, and every start, jittered.

    The jitter is small enough to keep the episode's character; a start that would land in an
    obstacle is redrawn. `scale` = 0 returns the episode unchanged. The draws come in a fixed
    order (each human's speed and delay, then the robot's start, then each human's).
    """
    if scale == 0:
        return ep
    timing = []
    for h in ep.humans:
        speed = h.speed * float(np.clip(1 + scale * SPEED_JITTER * rng.standard_normal(), 0.8, 1.2))
        timing.append((speed, max(0.0, h.delay + scale * DELAY_JITTER * rng.uniform(-1, 1))))
    robot_start = _jittered_start(ep.robot_start, scene.robot_radius, scene, rng, scale)
    humans = tuple(
        replace(h, start=_jittered_start(h.start, scene.human_radius, scene, rng, scale), speed=speed, delay=delay)
        for h, (speed, delay) in zip(ep.humans, timing)
    )
    return replace(ep, robot_start=robot_start, humans=humans)


def _jittered_start(
    start: np.ndarray, radius: float, scene: Scene, rng: np.random.Generator, scale: float
) -> np.ndarray:
    """`start` moved within POSITION_JITTER * scale, redrawn (20 tries) off the obstacles."""
    for _ in range(20):
        r = scale * POSITION_JITTER * np.sqrt(rng.uniform())
        a = rng.uniform(0, 2 * np.pi)
        p = start + r * np.array([np.cos(a), np.sin(a)])
        if scene.point_clearance(*p) >= radius:
            return p
    return start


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
    non-conflicts let the robot through well before. That timing is the first human's; an
    episode has `humans` (MIN, MAX) humans, and each one after the first walks the first human's
    way (a group coming towards the robot: the human's ends of another draw), starting
    `other_delay` s late, its goal `goal_gap` m or more from every other goal. (Humans walking
    against each other can lock in a door for good: the `orca` human never gives ground. And a
    human that ends its walk on another's goal keeps it from arriving.)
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
    other_delay: tuple[float, float] = (0.0, 3.0)  # s, start delay of each human after the first
    goal_gap: float = 1.0  # m between the goal of each human after the first and every other goal
    humans: tuple[int, int] = (1, 1)  # humans per episode, MIN and MAX

    def __post_init__(self) -> None:
        lo, hi = self.humans if isinstance(self.humans, tuple) and len(self.humans) == 2 else (None, None)
        if not (isinstance(lo, int) and isinstance(hi, int) and 1 <= lo <= hi <= MAX_HUMANS):
            raise InputError(
                None, "humans", f"expected MIN,MAX with 1 <= MIN <= MAX <= {MAX_HUMANS}, got {brief(self.humans)}"
            )
        for f in fields(self):
            if f.name == "humans":
                continue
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


Ends = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]  # robot start, human start, robot goal, human goal


def _side(scene: Scene, point: np.ndarray) -> str:
    """Where `point` lies, to tell which way a draw runs: the name of the scene's region that
    holds it, else its side of the door, else "" (a scene with neither)."""
    for region in scene.regions:
        if region.contains(point[None])[0]:
            return region.name
    return str(scene.door.side(point)) if scene.passages else ""


def sample_episode(
    scene: Scene,
    rng: np.random.Generator,
    episode_id: str,
    conflict: bool,
    robot_speed: float = 1.3,
    dist: EpisodeDistribution = EpisodeDistribution(),
    accept: Callable[[Episode], bool] | None = None,
) -> Episode:
    """Draw one valid crossing: robot and (first) human on opposite sides, each going to the
    other side, then the distribution's other humans one at a time (each redrawn until it fits).
    With `accept`, a drawn episode it refuses is drawn again (`smedirl episodes` refuses crowds
    whose humans cannot all arrive with no robot in the way: the simulator is its judge).

    Gives up with an `InputError` after `MAX_DRAWS` draws, when the scene leaves no room for
    the distribution's starts and goals (or the human cannot arrive as late as asked).
    """
    low, high = dist.humans
    count = low if low == high else int(rng.integers(low, high + 1))
    draws = iter(range(MAX_DRAWS * count))  # one budget for every draw, the other humans' included
    for _ in draws:
        ep = _draw(scene, rng, episode_id, conflict, robot_speed, dist)
        while ep is not None and len(ep.humans) < count:
            ep = _add_other_human(scene, rng, ep, dist, draws)
        if ep is not None and (accept is None or accept(ep)):
            return ep
    raise InputError(
        scene.source,
        None,
        f"no valid {'conflict' if conflict else 'free'} crossing of {count} human(s) in {MAX_DRAWS * count} random draws: "
        "the scene leaves no room for the episode distribution's starts and goals",
    )


def _draw(
    scene: Scene,
    rng: np.random.Generator,
    episode_id: str,
    conflict: bool,
    robot_speed: float,
    dist: EpisodeDistribution,
) -> Episode | None:
    """One random crossing of the robot and one human (`sample_episode`), or None when this
    draw does not give a valid one."""
    ends = _ends(scene, rng, dist)
    if ends is None:
        return None
    rs, hs, rg, hg = ends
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
    ep = Episode(episode_id, rs, rg, (Human(hs, hg, round(delay, 2), round(speed, 3)),), conflict)
    try:
        validate_episode(ep, scene)
    except InputError:
        return None
    return ep


def _ends(scene: Scene, rng: np.random.Generator, dist: EpisodeDistribution) -> Ends | None:
    """The robot's and a human's start and goal (see `EpisodeDistribution`), each with
    `margin` of clearance; None when this draw gives none."""
    if scene.regions:
        ends = _route_ends(scene, rng, dist)
    elif scene.passages:
        ends = _door_ends(scene, rng, dist)
    else:
        ends = _free_ends(scene, rng, dist)
    if ends is None:
        return None
    radii = (scene.robot_radius, scene.human_radius, scene.robot_radius, scene.human_radius)
    if any(scene.point_clearance(*p) < r + dist.margin for p, r in zip(ends, radii)):
        return None
    return ends


def _add_other_human(
    scene: Scene, rng: np.random.Generator, ep: Episode, dist: EpisodeDistribution, draws: Iterator[int]
) -> Episode | None:
    """`ep` with one more human: the human's ends of another draw that runs the way the first
    human walks, `other_delay` late, its goal `goal_gap` from the others; redrawn until the
    episode stays valid, None after OTHER_DRAWS draws (no room left beside these humans) or
    when the `draws` budget runs out."""
    first = ep.humans[0]
    goals = [ep.robot_goal, *(h.goal for h in ep.humans)]
    for _ in zip(range(OTHER_DRAWS), draws):
        ends = _ends(scene, rng, dist)
        if ends is None:
            continue
        _, start, _, goal = ends
        if _side(scene, start) != _side(scene, first.start) or _side(scene, goal) != _side(scene, first.goal):
            continue
        if min(float(np.linalg.norm(goal - g)) for g in goals) < dist.goal_gap:
            continue
        speed, delay = float(rng.uniform(*dist.human_speed)), float(rng.uniform(*dist.other_delay))
        grown = replace(ep, humans=(*ep.humans, Human(start, goal, round(delay, 2), round(speed, 3))))
        try:
            validate_episode(grown, scene)
        except InputError:
            continue
        return grown
    return None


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
    doc = {"format": EPISODES_FORMAT, "version": 2, "scene": scene.name, "episodes": [e.to_dict() for e in episodes]}
    atomic_write_text(path, yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))
