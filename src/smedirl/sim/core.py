"""The simulator: RVO2 agents, the human models, termination and logging.

One `Simulation` is one episode run, with a robot and 1 to 4 humans. The robot is a
holonomic ORCA agent whose preferred velocity points at its policy's waypoint; each human
walks its shortest path at its preferred speed, moved by its own model (the episode's, or
`SimConfig.human_model` for all). Human model "orca": an ORCA agent with right of way that
never gives ground: after each step the part of its velocity pointing back against its
preferred direction is removed (sideways sliding stays). Nor does it walk into a robot that
blocks it: within `human_stop_gap` of the robot the part of its velocity towards the robot
is removed too, so it stands and waits. (With the first rule alone ORCA's reciprocity lets the
human push the robot back out of the door, and face-to-face deadlocks almost never form.) A
correction that would put the human into a wall keeps it in place instead. Among themselves
orca humans avoid each other as ORCA agents do. The same rule can guard the robot, as a safety
layer below any policy (`robot_stop_gap`, off by default): the robot closes in on a human no
faster than ends the step at that gap (humans standing still; one walking in may still come
nearer). Human model "invisible": the human ignores the
robot and the other humans. Human model "social-force": Helbing & Molnár's social force
walker (`smedirl.sim.socialforce`) on the same route, seeing the robot and the other humans as
walkers; it stays in the RVO2 world only so that the others' ORCA sees it.

The run ends in success when the robot and every human are at their goals, in collision when
the robot touches a human or a wall or a human a wall (humans brushing each other is theirs to
sort out), else at the timeout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from smedirl.configs import check_settings, setting
from smedirl.episodes import HUMAN_MODELS, Episode, Human
from smedirl.scene import PathField, Scene, path_field
from smedirl.sim import socialforce
from smedirl.sim.interface import Observation, Privileged, Task
from smedirl.sim.log import HEADING_MIN_SPEED, direction
from smedirl.sim.rvo import AgentParams, RVOWorld

#: The "social-force" human's constants (Helbing & Molnar's, see `smedirl.sim.socialforce`).
SOCIAL_FORCE = socialforce.SocialForceParams()
#: The last axis of the state buffers `Simulation.robot_states` [S, 4] and
#: `Simulation.human_states` [S, N, 4]: position (m), then velocity (m/s).
POSITION, VELOCITY = slice(0, 2), slice(2, 4)


@dataclass(frozen=True)
class SimConfig:
    """Simulator settings (SI units). Defaults follow the paper where it is explicit."""

    dt: float = setting(0.1, "s, simulator step", within="[0.01, 1]", flag=False)
    policy_period: float = setting(0.2, "s, how often the robot's policy is asked", within="[0.01, 10]", flag=False)
    timeout: float = setting(120.0, "s per run", within="(0, 3600]")
    goal_tolerance: float = setting(
        0.2, "m, success when every agent is this close to its goal", within="(0, 10]", flag=False
    )
    collision_tolerance: float = setting(
        0.05, "m, overlap tolerated (a non-yielding human pushes ~4.5 cm)", within="[0, 1]", flag=False
    )
    neighbor_dist: float = setting(2.5, "m, ORCA's neighbour distance, centre to centre", within="(0, 100]", flag=False)
    robot_max_speed: float = setting(1.3, "m/s", within="(0, 10]", flag=False)
    robot_time_horizon: float = setting(4.0, "s, ORCA's horizon for the robot", within="(0, 100]", flag=False)
    human_time_horizon: float = setting(4.0, "s, ORCA's horizon for the human", within="(0, 100]", flag=False)
    time_horizon_obst: float = setting(1.0, "s, ORCA's horizon for walls", within="(0, 100]", flag=False)
    human_model: str | None = setting(
        None, "how every human moves (default: each its episode's model, else orca)", choices=HUMAN_MODELS
    )
    human_stop_gap: float = setting(
        0.15, "m; the orca human stops closing in on a robot this near (0: it pushes)", within="[0, 5]"
    )
    robot_stop_gap: float = setting(
        0.0, "m; safety layer: the robot closes in on no human nearer than this (0: none, the default)", within="[0, 5]"
    )

    def __post_init__(self) -> None:
        check_settings(self)
        ratio = self.policy_period / self.dt
        if abs(ratio - round(ratio)) > 1e-9 or ratio < 1:
            raise ValueError("policy_period must be a whole number of steps")

    @property
    def policy_every(self) -> int:
        """Steps between two policy calls."""
        return int(round(self.policy_period / self.dt))

    @property
    def max_steps(self) -> int:
        """Steps before the timeout."""
        return int(round(self.timeout / self.dt))


@dataclass(frozen=True)
class _Walker:
    """One human as the simulator moves it: its RVO2 index, route, model and timing."""

    index: int
    field: PathField
    model: str
    speed: float
    delay: float


def human_preferred_velocity(field, x: float, y: float, speed: float, dt: float) -> tuple[float, float]:
    """Towards the human's next waypoint at its preferred speed, slowing to land on the goal."""
    wx, wy = field.waypoint(x, y)
    dx, dy = wx - x, wy - y
    d = math.hypot(dx, dy)
    if d < 1e-9:
        return 0.0, 0.0
    remaining = math.hypot(field.goal[0] - x, field.goal[1] - y)
    s = min(speed, remaining / dt) / d
    return dx * s, dy * s


class Simulation:
    """One episode: build the RVO2 world, then `advance` one policy period at a time."""

    def __init__(self, scene: Scene, episode: Episode, config: SimConfig = SimConfig(), with_robot: bool = True):
        self.scene, self.episode, self.config = scene, episode, config
        self.world = RVOWorld(config.dt, [o.vertices for o in scene.obstacles])
        c = config
        self.robot = -1
        if with_robot:
            self.robot = self.world.add_agent(
                episode.robot_start,
                AgentParams(
                    scene.robot_radius, c.robot_max_speed, c.neighbor_dist, 5, c.robot_time_horizon, c.time_horizon_obst
                ),
            )
        self.models = episode.human_models(c.human_model)
        self.walkers = tuple(self._add_human(h, m) for h, m in zip(episode.humans, self.models))
        n = len(self.walkers)
        self.robot_states = np.zeros((c.max_steps + 1, 4))
        self.human_states = np.zeros((c.max_steps + 1, n, 4))
        self.waypoints = np.zeros((c.max_steps + 1, 2))
        self.robot_states[0, POSITION] = episode.robot_start
        self.human_states[0, :, POSITION] = [h.start for h in episode.humans]
        self.waypoints[0] = episode.robot_start
        self.step_index = 0
        self.status = "running"
        self.robot_goal_time = math.nan
        self.human_goal_times = [math.nan] * n
        self._contact = scene.robot_radius + scene.human_radius + c.human_stop_gap
        self._guard = scene.robot_radius + scene.human_radius + c.robot_stop_gap
        self._min_gap = scene.robot_radius + scene.human_radius - c.collision_tolerance
        self._fine = scene.fine_grid
        self._fine_clear = scene.fine_clearance
        # The state of the current step as Python floats (the buffers above keep the history):
        # the per-step arithmetic on numpy scalars costs several times more.
        self._robot: tuple[float, ...] = tuple(float(v) for v in self.robot_states[0])
        self._humans: list[tuple[float, ...]] = [tuple(float(v) for v in row) for row in self.human_states[0]]
        self._pushed = [n for n, h in enumerate(self.walkers) if h.model == "social-force"]
        self._goals = [(float(h.goal[0]), float(h.goal[1])) for h in episode.humans]
        self._robot_goal = (float(episode.robot_goal[0]), float(episode.robot_goal[1]))
        # Where each human faces as of row `_headed` (`human_headings`, kept up as rows arrive).
        self._heading = np.array([direction(h.start, h.goal) for h in episode.humans])
        self._headed = -1

    def _add_human(self, human: Human, model: str) -> _Walker:
        c, scene = self.config, self.scene
        index = self.world.add_agent(
            human.start,
            AgentParams(scene.human_radius, human.speed, c.neighbor_dist, 5, c.human_time_horizon, c.time_horizon_obst),
        )
        if model == "invisible":
            self.world.set_max_neighbors(index, 0)
        return _Walker(index, path_field(scene, scene.human_radius, human.goal), model, human.speed, human.delay)

    @property
    def time(self) -> float:
        """Seconds since the start."""
        return self.step_index * self.config.dt

    @property
    def done(self) -> bool:
        """Whether the episode has ended (success, collision or timeout)."""
        return self.status != "running"

    @property
    def human_goal_time(self) -> float:
        """When the last human reached its goal (s; NaN until every one has)."""
        times = self.human_goal_times
        return math.nan if any(math.isnan(x) for x in times) else max(times)

    def task(self, seed: int = 0) -> Task:
        """What the robot's policy is told at the start (`seed` for its own generator)."""
        c = self.config
        return Task(
            self.scene,
            self.episode.robot_start,
            self.episode.robot_goal,
            self.scene.robot_radius,
            c.robot_max_speed,
            c.dt,
            c.policy_period,
            seed,
        )

    def observation(self, privileged: bool = False) -> Observation:
        """The current observation (histories are views of the state buffers, not copies)."""
        k = self.step_index
        robot, humans = self.robot_states[k], self.human_states[k]
        extra = None
        if privileged:
            radius = self.scene.human_radius
            extra = tuple(Privileged(h.goal, h.speed, h.delay, radius) for h in self.episode.humans)
        return Observation(
            self.time,
            k,
            robot[POSITION].copy(),
            robot[VELOCITY].copy(),
            humans[:, POSITION].copy(),
            humans[:, VELOCITY].copy(),
            self._human_heading(),
            self.robot_states[: k + 1, POSITION],
            self.human_states[: k + 1, :, POSITION],
            extra,
        )

    def _human_heading(self) -> np.ndarray:
        """[N] rad: `smedirl.sim.log.human_headings` of the rows so far, at the last one. Only
        the rows since the previous call are read: each human's last moving row among them sets
        its heading, else it keeps the one it had (a hot path: one policy period's rows)."""
        new = self.human_states[self._headed + 1 : self.step_index + 1, :, VELOCITY]
        self._headed = self.step_index
        moving = np.linalg.norm(new, axis=2) > HEADING_MIN_SPEED  # [R, N]
        turned = np.flatnonzero(moving.any(axis=0))
        if len(turned):
            last = len(new) - 1 - np.argmax(moving[::-1, turned], axis=0)
            v = new[last, turned]
            self._heading[turned] = np.arctan2(v[:, 1], v[:, 0])
        return self._heading.copy()

    def advance(self, waypoint: tuple[float, float]) -> None:
        """Run one policy period with the robot heading for `waypoint` (or until the end).

        The robot's preferred velocity is set once, at the start of the period: towards the
        waypoint at the speed that reaches it by the period's end, capped at the max speed.
        """
        c = self.config
        wx, wy = float(waypoint[0]), float(waypoint[1])
        rx, ry = self.robot_states[self.step_index, POSITION]
        dx, dy = wx - rx, wy - ry
        d = math.hypot(dx, dy)
        s = min(c.robot_max_speed, d / c.policy_period) / d if d > 1e-9 else 0.0
        for _ in range(c.policy_every):
            if self.done:
                return
            self._step(dx * s, dy * s, wx, wy)

    def _step(self, vx: float, vy: float, wx: float, wy: float) -> None:
        c, w = self.config, self.world
        k, robot, humans = self.step_index, self._robot, self._humans
        if self.robot >= 0:
            w.set_pref_velocity(self.robot, vx, vy)
        t = self.time
        preferred = []
        for h, (x, y, _, _) in zip(self.walkers, humans):
            p = human_preferred_velocity(h.field, x, y, h.speed, c.dt) if t >= h.delay - 1e-9 else (0.0, 0.0)
            w.set_pref_velocity(h.index, *p)
            preferred.append(p)
        pushed = {n: self._social_force(n, preferred[n]) for n in self._pushed}
        w.step()
        new: list[tuple[float, ...]] = []
        for n, (h, row, p) in enumerate(zip(self.walkers, humans, preferred)):
            if n in pushed:
                state = pushed[n]
                w.set_state(h.index, *state)
            else:
                state = self._orca_human(h, robot, row, p)
            new.append(state)
        self._humans = new
        self.step_index = k + 1
        self.human_states[k + 1] = new
        if self.robot >= 0:
            self._robot = self._guarded_robot(robot, humans) if c.robot_stop_gap > 0 else w.state(self.robot)
            self.robot_states[k + 1] = self._robot
        self.waypoints[k + 1] = wx, wy
        self._check_end()

    def _orca_human(
        self, h: _Walker, robot: tuple[float, ...], row: tuple[float, ...], preferred: tuple[float, float]
    ) -> tuple[float, float, float, float]:
        """Human `h`'s RVO2 step with the "orca" model's corrections (see the module), from its
        state `row` and the robot's `robot` before the step; returns its new (x, y, vx, vy)."""
        c, w = self.config, self.world
        px, py = preferred
        hx, hy = row[0], row[1]
        hx2, hy2, hvx, hvy = w.state(h.index)
        back = hvx * px + hvy * py
        changed = False
        if back < 0:  # never give ground: drop the component against the preferred direction
            k = back / (px * px + py * py)
            hvx, hvy = hvx - k * px, hvy - k * py
            changed = True
        if self.robot >= 0 and h.model == "orca" and c.human_stop_gap > 0:
            ex, ey = robot[0] - hx, robot[1] - hy
            kept = _capped_approach(hvx, hvy, ex, ey, 0.0) if math.hypot(ex, ey) < self._contact else None
            if kept is not None:
                (hvx, hvy), changed = kept, True
        if changed:
            return self._corrected(h.index, hx, hy, hvx, hvy, self.scene.human_radius)
        return hx2, hy2, hvx, hvy

    def _guarded_robot(self, robot: tuple[float, ...], humans: list[tuple[float, ...]]) -> tuple[float, ...]:
        """The robot's RVO2 step with the safety layer (`SimConfig.robot_stop_gap`), from its
        state `robot` and the humans' `humans` before the step: its speed towards each human, in
        turn, cut to what ends the step no nearer than the gap; returns its new (x, y, vx, vy)."""
        x, y = robot[0], robot[1]
        x2, y2, vx, vy = self.world.state(self.robot)
        changed = False
        for row in humans:
            ex, ey = row[0] - x, row[1] - y
            kept = _capped_approach(vx, vy, ex, ey, max(0.0, math.hypot(ex, ey) - self._guard) / self.config.dt)
            if kept is not None:
                (vx, vy), changed = kept, True
        if changed:
            return self._corrected(self.robot, x, y, vx, vy, self.scene.robot_radius)
        return x2, y2, vx, vy

    def _corrected(
        self, agent: int, x: float, y: float, vx: float, vy: float, radius: float
    ) -> tuple[float, float, float, float]:
        """Agent `agent` (of `radius`), at (x, y) before the step, moved one step with the
        corrected velocity (vx, vy) instead of RVO2's, or kept in place where that would put it
        into a wall; written back to RVO2 and returned as (x, y, vx, vy)."""
        x2, y2 = x + vx * self.config.dt, y + vy * self.config.dt
        if self._clear(x2, y2) < radius:  # the correction met a wall
            x2, y2, vx, vy = x, y, 0.0, 0.0
        self.world.set_state(agent, x2, y2, vx, vy)
        return x2, y2, vx, vy

    def _social_force(self, n: int, preferred: tuple[float, float]) -> tuple[float, float, float, float]:
        """Social-force human n's next (x, y, vx, vy) from the current states, with desired
        velocity `preferred`; the robot (if any) and the other humans are the walkers."""
        k = self.step_index
        humans = self.human_states[k]
        others = [(self.robot_states[k, POSITION], self.robot_states[k, VELOCITY])] if self.robot >= 0 else []
        others += [(row[POSITION], row[VELOCITY]) for m, row in enumerate(humans) if m != n]
        position, velocity = humans[n, POSITION], humans[n, VELOCITY]
        p, radius = SOCIAL_FORCE, self.scene.human_radius
        f = socialforce.acceleration(position, velocity, np.array(preferred), others, self._clear, radius, p)
        top = p.max_speed_factor * self.walkers[n].speed
        (x, y), (vx, vy) = socialforce.step(position, velocity, f, top, self.config.dt, self._clear, radius)
        return float(x), float(y), float(vx), float(vy)

    def _check_end(self) -> None:
        c, t = self.config, self.time
        at_goals = True
        times = self.human_goal_times
        for n, ((gx, gy), (x, y, _, _)) in enumerate(zip(self._goals, self._humans)):
            there = math.hypot(x - gx, y - gy) <= c.goal_tolerance
            if there and math.isnan(times[n]):
                times[n] = t
            at_goals = at_goals and there
        if self.robot >= 0:
            rx, ry = self._robot[0], self._robot[1]
            robot_ok = math.hypot(rx - self._robot_goal[0], ry - self._robot_goal[1]) <= c.goal_tolerance
            if robot_ok and math.isnan(self.robot_goal_time):
                self.robot_goal_time = t
            at_goals = at_goals and robot_ok
            human_wall = self.scene.human_radius - c.collision_tolerance
            if self._clear(rx, ry) < self.scene.robot_radius - c.collision_tolerance or any(
                math.hypot(rx - x, ry - y) < self._min_gap or self._clear(x, y) < human_wall
                for x, y, _, _ in self._humans
            ):
                self.status = "collision"
                return
        if at_goals:
            self.status = "success"
        elif self.step_index >= c.max_steps:
            self.status = "timeout"

    def _clear(self, x: float, y: float) -> float:
        g = self._fine
        j = int((x - g.x0) // g.resolution)
        i = int((y - g.y0) // g.resolution)
        if 0 <= i < g.rows and 0 <= j < g.cols:
            return self._fine_clear[i, j]
        return -1.0


def human_solo_times(scene: Scene, episode: Episode, config: SimConfig = SimConfig()) -> list[float]:
    """The time each human needs to reach its goal with no robot in the scene (s; NaN for
    one that never arrives), the other humans walking as in the episode."""
    sim = Simulation(scene, episode, config, with_robot=False)
    while not sim.done:
        sim.advance((0.0, 0.0))
    return list(sim.human_goal_times)


def _capped_approach(vx: float, vy: float, ex: float, ey: float, cap: float) -> tuple[float, float] | None:
    """The velocity (vx, vy) with its speed towards another agent at offset (ex, ey) (centre to
    centre) cut to `cap` (m/s); None where it closes in no faster than that."""
    gap = math.hypot(ex, ey)
    toward = (vx * ex + vy * ey) / gap if gap > 0 else 0.0
    if toward <= cap:
        return None
    return vx - (toward - cap) * ex / gap, vy - (toward - cap) * ey / gap
