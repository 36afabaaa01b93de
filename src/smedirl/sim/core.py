"""The doorway simulator: RVO2 agents, the human model, termination and logging.

One `Simulation` is one episode run. The robot is a holonomic ORCA agent whose preferred
velocity points at its policy's waypoint; the human walks its shortest path at its preferred
speed. Human model "orca": an ORCA agent with right of way that never gives ground: after
each step the part of its velocity pointing back against its preferred direction is removed
(sideways sliding stays). Nor does it walk into a robot that blocks it: within
`human_stop_gap` of the robot the part of its velocity towards the robot is removed too, so
it stands and waits. (With the first rule alone ORCA's reciprocity lets the human push the
robot back out of the door, and face-to-face deadlocks almost never form.) A correction that
would put the human into a wall keeps it in place instead. Human model "invisible": the
human ignores the robot altogether. Human model "social-force": Helbing & Molnár's social
force walker (`smedirl.sim.socialforce`) on the same route, seeing the robot as another
walker; it stays in the RVO2 world only so that the robot's ORCA sees it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from smedirl.configs import check_settings, setting
from smedirl.episodes import Episode
from smedirl.scene import Scene, path_field
from smedirl.sim import socialforce
from smedirl.sim.interface import Observation, Privileged, Task
from smedirl.sim.rvo import AgentParams, RVOWorld

HUMAN_MODELS = ("orca", "invisible", "social-force")
#: The "social-force" human's constants (Helbing & Molnar's, see `smedirl.sim.socialforce`).
SOCIAL_FORCE = socialforce.SocialForceParams()
#: Columns of the per-step state buffer `Simulation.states`, and the named ranges of them that
#: the simulator, its logs and the Gymnasium env read: positions (m), velocities (m/s) and the
#: waypoint the robot headed for during the step.
COLUMNS = ("rx", "ry", "rvx", "rvy", "hx", "hy", "hvx", "hvy", "wx", "wy")
ROBOT_POSITION, ROBOT_VELOCITY, ROBOT_STATE = slice(0, 2), slice(2, 4), slice(0, 4)
HUMAN_POSITION, HUMAN_VELOCITY, WAYPOINT = slice(4, 6), slice(6, 8), slice(8, 10)


@dataclass(frozen=True)
class SimConfig:
    """Simulator settings (SI units). Defaults follow the paper where it is explicit."""

    dt: float = setting(0.1, "s, simulator step", within="[0.01, 1]", flag=False)
    policy_period: float = setting(0.2, "s, how often the robot's policy is asked", within="[0.01, 10]", flag=False)
    timeout: float = setting(120.0, "s per run", within="(0, 3600]")
    goal_tolerance: float = setting(
        0.2, "m, success when both agents are this close to their goals", within="(0, 10]", flag=False
    )
    collision_tolerance: float = setting(
        0.05, "m, overlap tolerated (a non-yielding human pushes ~4.5 cm)", within="[0, 1]", flag=False
    )
    neighbor_dist: float = setting(2.5, "m, ORCA's neighbour distance, centre to centre", within="(0, 100]", flag=False)
    robot_max_speed: float = setting(1.3, "m/s", within="(0, 10]", flag=False)
    robot_time_horizon: float = setting(4.0, "s, ORCA's horizon for the robot", within="(0, 100]", flag=False)
    human_time_horizon: float = setting(4.0, "s, ORCA's horizon for the human", within="(0, 100]", flag=False)
    time_horizon_obst: float = setting(1.0, "s, ORCA's horizon for walls", within="(0, 100]", flag=False)
    human_model: str = setting("orca", "how the human moves", choices=HUMAN_MODELS)
    human_stop_gap: float = setting(
        0.15, "m; the orca human stops closing in on a robot this near (0: it pushes)", within="[0, 5]"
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
        self.human = self.world.add_agent(
            episode.human_start,
            AgentParams(
                scene.human_radius, episode.human_speed, c.neighbor_dist, 5, c.human_time_horizon, c.time_horizon_obst
            ),
        )
        if c.human_model == "invisible":
            self.world.set_max_neighbors(self.human, 0)
        self.human_field = path_field(scene, scene.human_radius, episode.human_goal)
        self.states = np.zeros((c.max_steps + 1, len(COLUMNS)))
        self.states[0, ROBOT_POSITION] = episode.robot_start
        self.states[0, HUMAN_POSITION] = episode.human_start
        self.states[0, WAYPOINT] = episode.robot_start
        self.step_index = 0
        self.status = "running"
        self.robot_goal_time = math.nan
        self.human_goal_time = math.nan
        self._contact = scene.robot_radius + scene.human_radius + c.human_stop_gap
        self._min_gap = scene.robot_radius + scene.human_radius - c.collision_tolerance
        self._fine = scene.fine_grid
        self._fine_clear = scene.fine_clearance

    @property
    def time(self) -> float:
        """Seconds since the start."""
        return self.step_index * self.config.dt

    @property
    def done(self) -> bool:
        """Whether the episode has ended (success, collision or timeout)."""
        return self.status != "running"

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
        """The current observation (histories are views of the state buffer, not copies)."""
        s = self.states[: self.step_index + 1]
        now = s[-1]
        extra = None
        if privileged:
            ep = self.episode
            extra = Privileged(ep.human_goal, ep.human_speed, ep.human_delay, self.scene.human_radius)
        return Observation(
            self.time,
            self.step_index,
            now[ROBOT_POSITION].copy(),
            now[ROBOT_VELOCITY].copy(),
            now[HUMAN_POSITION].copy(),
            now[HUMAN_VELOCITY].copy(),
            s[:, ROBOT_POSITION],
            s[:, HUMAN_POSITION],
            extra,
        )

    def advance(self, waypoint: tuple[float, float]) -> None:
        """Run one policy period with the robot heading for `waypoint` (or until the end).

        The robot's preferred velocity is set once, at the start of the period: towards the
        waypoint at the speed that reaches it by the period's end, capped at the max speed.
        """
        c = self.config
        row = self.states[self.step_index]
        wx, wy = float(waypoint[0]), float(waypoint[1])
        rx, ry = row[ROBOT_POSITION]
        dx, dy = wx - rx, wy - ry
        d = math.hypot(dx, dy)
        s = min(c.robot_max_speed, d / c.policy_period) / d if d > 1e-9 else 0.0
        for _ in range(c.policy_every):
            if self.done:
                return
            self._step(dx * s, dy * s, wx, wy)

    def _step(self, vx: float, vy: float, wx: float, wy: float) -> None:
        c, ep, w = self.config, self.episode, self.world
        prev = self.states[self.step_index]
        (rx, ry), (hx, hy) = prev[ROBOT_POSITION], prev[HUMAN_POSITION]
        if self.robot >= 0:
            w.set_pref_velocity(self.robot, vx, vy)
        walking = self.time >= ep.human_delay - 1e-9
        px, py = human_preferred_velocity(self.human_field, hx, hy, ep.human_speed, c.dt) if walking else (0.0, 0.0)
        w.set_pref_velocity(self.human, px, py)
        if c.human_model == "social-force":
            (hx2, hy2), (hvx, hvy) = self._social_force(prev, px, py)
            w.step()
            w.set_state(self.human, hx2, hy2, hvx, hvy)
        else:
            w.step()
            hx2, hy2, hvx, hvy = self._orca_human(rx, ry, hx, hy, px, py)
        self.step_index += 1
        row = self.states[self.step_index]
        if self.robot >= 0:
            row[ROBOT_STATE] = w.state(self.robot)
        row[HUMAN_POSITION], row[HUMAN_VELOCITY], row[WAYPOINT] = (hx2, hy2), (hvx, hvy), (wx, wy)
        self._check_end(row)

    def _orca_human(self, rx: float, ry: float, hx: float, hy: float, px: float, py: float) -> tuple[float, ...]:
        """The human's RVO2 step with the "orca" model's corrections (see the module); returns
        its new (x, y, vx, vy)."""
        c, w = self.config, self.world
        hx2, hy2, hvx, hvy = w.state(self.human)
        back = hvx * px + hvy * py
        changed = False
        if back < 0:  # never give ground: drop the component against the preferred direction
            k = back / (px * px + py * py)
            hvx, hvy = hvx - k * px, hvy - k * py
            changed = True
        if self.robot >= 0 and c.human_model == "orca" and c.human_stop_gap > 0:
            ex, ey = rx - hx, ry - hy
            gap = math.hypot(ex, ey)
            toward = (hvx * ex + hvy * ey) / gap if gap > 0 else 0.0
            if gap < self._contact and toward > 0:
                hvx, hvy = hvx - toward * ex / gap, hvy - toward * ey / gap
                changed = True
        if changed:
            hx2, hy2 = hx + hvx * c.dt, hy + hvy * c.dt
            if self._clear(hx2, hy2) < self.scene.human_radius:  # the correction met a wall
                hx2, hy2, hvx, hvy = hx, hy, 0.0, 0.0
            w.set_state(self.human, hx2, hy2, hvx, hvy)
        return hx2, hy2, hvx, hvy

    def _social_force(self, prev: np.ndarray, px: float, py: float) -> tuple[np.ndarray, np.ndarray]:
        """The "social-force" human's next position and velocity from the state `prev`, with
        desired velocity (px, py) and the robot (if any) as the other walker."""
        others = [(prev[ROBOT_POSITION], prev[ROBOT_VELOCITY])] if self.robot >= 0 else []
        position, velocity = prev[HUMAN_POSITION], prev[HUMAN_VELOCITY]
        p = SOCIAL_FORCE
        radius = self.scene.human_radius
        f = socialforce.acceleration(position, velocity, np.array([px, py]), others, self._clear, radius, p)
        top = p.max_speed_factor * self.episode.human_speed
        return socialforce.step(position, velocity, f, top, self.config.dt, self._clear, radius)

    def _check_end(self, row: np.ndarray) -> None:
        c, ep, t = self.config, self.episode, self.time
        hx, hy = row[HUMAN_POSITION]
        at_goals = math.hypot(hx - ep.human_goal[0], hy - ep.human_goal[1]) <= c.goal_tolerance
        if at_goals and math.isnan(self.human_goal_time):
            self.human_goal_time = t
        if self.robot >= 0:
            rx, ry = row[ROBOT_POSITION]
            robot_ok = math.hypot(rx - ep.robot_goal[0], ry - ep.robot_goal[1]) <= c.goal_tolerance
            if robot_ok and math.isnan(self.robot_goal_time):
                self.robot_goal_time = t
            at_goals = at_goals and robot_ok
            if (
                math.hypot(rx - hx, ry - hy) < self._min_gap
                or self._clear(rx, ry) < self.scene.robot_radius - c.collision_tolerance
                or self._clear(hx, hy) < self.scene.human_radius - c.collision_tolerance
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


def human_solo_time(scene: Scene, episode: Episode, config: SimConfig = SimConfig()) -> float:
    """Time the same human needs to reach its goal with no robot in the scene (s)."""
    sim = Simulation(scene, episode, config, with_robot=False)
    while not sim.done:
        sim.advance((0.0, 0.0))
    return sim.human_goal_time
