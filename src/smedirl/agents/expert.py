"""The privileged `expert`: space-time planning against the humans' predicted occupancy.

Every policy period it predicts each human along its shortest path at its preferred speed
(standing at its start until its start time), prices each space-time cell with the sum of
the `PersonalSpace` costs of those predictions, and runs the backward dynamic program of
`smedirl.agents.spacetime` (cost = time + a little distance + a small price on motion +
personal space, terminal value = the static cost-to-go). The waypoint is the plan's point
one period ahead. Whether to move is the grid plan's first move: "stay" returns the robot's
own position, which holds it still. Where to move is chosen off-grid, from the robot's true
position, among points on rings up to max speed * period, each scored by its move cost +
personal-space cost + the interpolated cost-to-go of layer 1. Within one move of its goal it
heads straight for it, unless the plan would leave the goal (a human about to walk past it).
Going first, waiting aside and going once the door is clear all come out of the cost; nothing
in here knows about episodes or the doorway's layout.

Its spec's options set `ExpertConfig` (e.g. "expert?starts=now": a teacher that does not know
when a standing human will set off and expects each to start now)."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from smedirl.agents.spacetime import (
    PersonalSpace,
    SpaceTimeGrid,
    backward_values,
    best_move,
    cost_to_go,
    interpolate,
    make_moves,
)
from smedirl.agents.spec import PolicySpec, options_config
from smedirl.configs import check_settings, setting
from smedirl.errors import InputError
from smedirl.scene import Grid, PathField, Scene, path_field
from smedirl.scene.paths import shortest_route
from smedirl.sim import Observation, Task

#: m around the robot's shortest route that the planning grid covers (its radius and 2 cells).
ROUTE_PAD = 0.5


@dataclass(frozen=True)
class ExpertConfig:
    """The expert's planning grid and cost weights (generic: never set per episode); the
    options of its spec ("expert?starts=now&personal_sigma=0.5")."""

    cell: float = setting(0.1, "m, planning grid cell (a cell centre sits on the door's centre)", within="(0, 1]")
    horizon: float = setting(20.0, "s of look-ahead", within="(0, 120]")
    margin: float = setting(
        1.5, "m around the robot (when the expert first drives), its goal and the passages on its way", within="[0, 10]"
    )
    distance_weight: float = setting(0.1, "s per metre moved", within="[0, 100]")
    motion_weight: float = setting(0.05, "s per period spent moving", within="[0, 100]")
    personal_weight: float = setting(1.0, "s per period at contact (see PersonalSpace)", within="[0, 1000]")
    personal_sigma: float = setting(0.35, "m", within="(0, 10]")
    overlap: float = setting(0.75, "m, centre distance priced with overlap_penalty", within="[0, 10]")
    overlap_penalty: float = setting(50.0, "s per period", within="[0, 100000]")
    directions: int = setting(16, "headings of the first-move candidates", within="[1, 360]")
    rings: int = setting(3, "speeds of the first-move candidates (fractions of max speed)", within="[1, 100]")
    starts: str = setting(
        "known",
        "when a standing human sets off: known (its start time, privileged) or now (every standing human "
        "is expected to start at once: a teacher blind to start times)",
        choices=("known", "now"),
    )

    def __post_init__(self) -> None:
        check_settings(self)

    @classmethod
    def from_spec(cls, spec: str | PolicySpec) -> ExpertConfig:
        """The config of an expert spec's options; a target or a bad option names the spec."""
        parsed = PolicySpec.parse(spec)
        if parsed.target:
            raise InputError(None, "policy", f"expert takes no target, got {str(parsed)!r}")
        return options_config(cls, parsed.options, str(parsed))


def predict_human(
    field: PathField,
    position: np.ndarray,
    speed: float,
    start_time: float,
    now: float,
    dt: float,
    period: float,
    layers: int,
) -> np.ndarray:
    """The human's predicted positions [layers+1, 2] every `period` from `now`.

    It stands until `start_time`, then heads for its path's look-ahead waypoint at `speed`
    (slowing to land on its goal), integrated with step `dt`.
    """
    out = np.empty((layers + 1, 2))
    x, y = float(position[0]), float(position[1])
    out[0] = x, y
    steps = max(1, int(round(period / dt)))
    gx, gy = float(field.goal[0]), float(field.goal[1])
    t = now
    for k in range(1, layers + 1):
        for _ in range(steps):
            if t >= start_time - 1e-9:
                x, y = _walk(field, x, y, gx, gy, speed, dt)
            t += dt
        out[k] = x, y
    return out


def _walk(field: PathField, x: float, y: float, gx: float, gy: float, speed: float, dt: float) -> tuple[float, float]:
    wx, wy = field.waypoint(x, y)
    d = math.hypot(wx - x, wy - y)
    if d < 1e-9:
        return x, y
    s = min(speed * dt, math.hypot(gx - x, gy - y)) / d
    return x + (wx - x) * s, y + (wy - y) * s


def planning_grid(scene: Scene, points: np.ndarray, cell: float, margin: float, route: np.ndarray) -> Grid:
    """The grid covering `points` [N, 2] and the passages the robot's `route` [M, 2] goes
    through, plus `margin`, and the route itself plus ROUTE_PAD, inside the scene's bounds.

    It is aligned so that a cell centre sits on the first of those passages' centres: after
    inflation by the robot's radius a door is only a few cells wide, and a misaligned grid can
    lose it.
    """
    doors = [d.center for d in scene.passages if _distance_to_route(d.center, route) <= d.width / 2]
    pts = np.vstack([points, *doors])
    xmin, xmax, ymin, ymax = scene.bounds
    lo = np.maximum(np.minimum(pts.min(axis=0) - margin, route.min(axis=0) - ROUTE_PAD), (xmin, ymin))
    hi = np.minimum(np.maximum(pts.max(axis=0) + margin, route.max(axis=0) + ROUTE_PAD), (xmax, ymax))
    anchor = (doors[0] if doors else lo + cell / 2) - cell / 2
    origin = anchor - cell * np.ceil((anchor - lo) / cell - 1e-9)
    cols, rows = np.ceil((hi - origin) / cell - 1e-9).astype(int)
    return Grid(float(origin[0]), float(origin[1]), cell, int(rows), int(cols))


def _distance_to_route(point: np.ndarray, route: np.ndarray) -> float:
    """Distance (m) from a point to the polyline `route` [M, 2]."""
    if len(route) == 1:
        return float(np.linalg.norm(route[0] - point))
    a, b = route[:-1], route[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", point - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12), 0, 1)
    return float(np.linalg.norm(a + t[:, None] * ab - point, axis=1).min())


def clearance_at(scene: Scene, points: np.ndarray) -> np.ndarray:
    """Distance (m) from each point [..., 2] to the nearest obstacle (fine raster; -1 off it)."""
    fine = scene.fine_grid
    cells = fine.to_cell(points)
    ok = fine.contains(cells)
    out = np.full(points.shape[:-1], -1.0)
    out[ok] = scene.fine_clearance[cells[ok][:, 0], cells[ok][:, 1]]
    return out


def sum_over_humans(personal: PersonalSpace, points: np.ndarray, humans: np.ndarray) -> np.ndarray:
    """The personal-space cost [L, ...] of `points` [..., 2] summed over the humans, whose
    positions per layer are `humans` [N, L, 2]."""
    total = personal.cost(points, humans[0])
    for layers in humans[1:]:
        total = total + personal.cost(points, layers)
    return total


class ExpertPolicy:
    """Privileged space-time planner (see the module docstring); replans at every `act`."""

    privileged = True

    def __init__(self, config: ExpertConfig = ExpertConfig()):
        self.config = config
        changed = [
            (f.name, str(getattr(config, f.name))) for f in fields(config) if getattr(config, f.name) != f.default
        ]
        self.name = str(PolicySpec("expert", options=tuple(changed)))  # "expert", or its spec with the options set

    def reset(self, task: Task) -> None:
        """Take this episode's task; the planning grid waits for the first `act` (see `_plan_grid`)."""
        self.task = task
        self.reach = task.max_speed * task.policy_period
        self.layers = int(round(self.config.horizon / task.policy_period))
        self.candidates = self._candidate_offsets()
        self.st: SpaceTimeGrid | None = None
        self.human_fields: list[PathField] | None = None
        self.personal: PersonalSpace | None = None

    def _plan_grid(self, here: np.ndarray) -> SpaceTimeGrid:
        """The planning grid, its moves and the static cost-to-go, around `here` (where the robot
        is when the expert first drives: its start in its own runs, the learner's position in a
        takeover) and its goal. A grid around the episode's start would cut off the room a
        takeover away from it needs to step aside, since moves stay on the grid."""
        c, task = self.config, self.task
        route = shortest_route(task.scene, task.robot_radius, here, task.robot_goal)
        grid = planning_grid(task.scene, np.stack([here, task.robot_goal]), c.cell, c.margin, route)
        self.centres = grid.cell_centers()
        free = clearance_at(task.scene, self.centres) >= task.robot_radius
        gap = np.linalg.norm(self.centres - task.robot_goal, axis=-1)
        goal = np.unravel_index(np.argmin(np.where(free, gap, np.inf)), grid.shape)
        offsets, move_cost = make_moves(c.cell, self.reach, c.distance_weight, c.motion_weight)
        st = SpaceTimeGrid(grid, free, (int(goal[0]), int(goal[1])), task.policy_period, offsets, move_cost)
        self.terminal = cost_to_go(st)
        return st

    def _candidate_offsets(self) -> np.ndarray:
        """[rings * directions, 2] offsets (m) of the moving first-move candidates."""
        c = self.config
        angles = 2 * np.pi * np.arange(c.directions) / c.directions
        speeds = self.reach * np.arange(1, c.rings + 1) / c.rings
        ring = speeds[:, None, None] * np.stack([np.cos(angles), np.sin(angles)], -1)[None]
        return ring.reshape(-1, 2)

    def act(self, obs: Observation) -> tuple[float, float]:
        """The plan's point one period ahead; the goal itself once it is within one move and
        the plan would stay there."""
        goal, here = self.task.robot_goal, obs.robot_position
        if self.st is None:
            self.st = self._plan_grid(here)
        st = self.st
        humans = self._predict(obs)  # [N, L + 1, 2]
        personal = self.personal
        assert personal is not None  # _predict builds it with the humans' path fields
        near_goal = math.dist(here, goal) <= self.reach
        if near_goal and not sum_over_humans(personal, self.centres[st.goal], humans[:, 1:]).any():
            return float(goal[0]), float(goal[1])  # no human comes near the goal: the plan stays there
        costs = sum_over_humans(personal, self.centres, humans[:, 1:])  # layers 1..L
        values = backward_values(st, self.terminal, costs[1:])  # values[0] is V_1
        ahead = costs[0] + values[0]
        if near_goal and not st.offsets[best_move(st, st.goal, ahead)].any():
            return float(goal[0]), float(goal[1])
        cell = np.clip(st.grid.to_cell(here), 0, np.array(st.grid.shape) - 1)
        if not st.offsets[best_move(st, cell, ahead)].any():
            return float(here[0]), float(here[1])  # the plan waits: stand still
        return self._first_move(st.grid, here, values[0], humans[:, 1:2], personal)

    def _predict(self, obs: Observation) -> np.ndarray:
        """Each human's predicted positions [N, layers + 1, 2]."""
        infos = obs.privileged
        if infos is None:
            raise ValueError("the expert is privileged: it needs obs.privileged")
        task = self.task
        if self.human_fields is None:
            c = self.config
            self.human_fields = [path_field(task.scene, info.radius, info.goal) for info in infos]
            self.personal = PersonalSpace(
                task.robot_radius + infos[0].radius, c.personal_weight, c.personal_sigma, c.overlap, c.overlap_penalty
            )
        known = self.config.starts == "known"
        return np.stack(
            [
                predict_human(
                    field,
                    position,
                    info.speed,
                    info.start_time if known else obs.time,
                    obs.time,
                    task.dt,
                    task.policy_period,
                    self.layers,
                )
                for field, position, info in zip(self.human_fields, obs.human_position, infos)
            ]
        )

    def _first_move(
        self, grid: Grid, here: np.ndarray, next_values: np.ndarray, humans: np.ndarray, personal: PersonalSpace
    ) -> tuple[float, float]:
        """The plan moves: the best point on the rings, by move cost + personal space + V_1.

        V_1 is interpolated between cell centres, so the move is not tied to the grid's
        headings and speeds. Whether to move at all is the grid's decision: V_1 is a staircase
        (a step per period), and comparing it with staying put off-grid could freeze the robot.
        """
        c = self.config
        points = here + self.candidates
        length = np.linalg.norm(self.candidates, axis=1)
        score = (
            c.distance_weight * length
            + sum_over_humans(personal, points, humans)[0]
            + interpolate(grid, next_values, points)
        )
        off_grid = ~grid.contains(grid.to_cell(points))  # where the plan has no values
        blocked = (clearance_at(self.task.scene, points) < self.task.robot_radius) | off_grid
        if blocked.all():
            return float(here[0]), float(here[1])
        best = int(np.argmin(np.where(blocked, np.inf, score)))
        return float(points[best, 0]), float(points[best, 1])
