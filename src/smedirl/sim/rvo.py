"""A thin guard around `pyrvo` (RVO2): one fresh simulator per episode, checked indices.

RVO2's pitfalls handled here: its default time step is 0 (agents never move), `add_agent`
before `set_agent_defaults` silently returns an error sentinel, an out-of-range agent index
crashes the interpreter, and `clear_agents()` leaves ghost neighbours. So this wrapper always
passes a time step and defaults to the constructor, checks every index in Python, and offers
no way to clear agents: build a new `RVOWorld` for every episode.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pyrvo

from smedirl.errors import SmedirlError


@dataclass(frozen=True)
class AgentParams:
    """ORCA parameters of one agent (RVO2's names, SI units)."""

    radius: float  # m
    max_speed: float  # m/s
    neighbor_dist: float = 2.5  # m, centre to centre: must exceed the sum of both radii
    max_neighbors: int = 5
    time_horizon: float = 4.0  # s, against other agents
    time_horizon_obst: float = 1.0  # s, against obstacles


class RVOWorld:
    """One RVO2 simulation: obstacles fixed at construction, agents added once."""

    def __init__(self, dt: float, obstacles: list[np.ndarray]):
        if not dt > 0:
            raise SmedirlError(f"RVO2 time step must be positive, got {dt}")
        defaults = AgentParams(radius=0.3, max_speed=1.0)
        self._sim = pyrvo.RVOSimulator(
            dt,
            defaults.neighbor_dist,
            defaults.max_neighbors,
            defaults.time_horizon,
            defaults.time_horizon_obst,
            defaults.radius,
            defaults.max_speed,
        )
        for vertices in obstacles:
            self._sim.add_obstacle([(float(x), float(y)) for x, y in vertices])
        self._sim.process_obstacles()
        self._n = 0

    def add_agent(self, position, params: AgentParams) -> int:
        """Add an agent at `position`; returns its index."""
        if params.neighbor_dist <= 0 or params.radius <= 0 or params.max_speed < 0:
            raise SmedirlError(f"invalid ORCA agent parameters {params}")
        index = self._sim.add_agent(
            (float(position[0]), float(position[1])),
            params.neighbor_dist,
            params.max_neighbors,
            params.time_horizon,
            params.time_horizon_obst,
            params.radius,
            params.max_speed,
        )
        if index != self._n:
            raise SmedirlError(f"RVO2 refused the agent (returned {index})")
        self._n += 1
        return index

    def _check(self, i: int) -> None:
        if not 0 <= i < self._n:
            raise SmedirlError(f"agent index {i} out of range (have {self._n})")

    def set_pref_velocity(self, i: int, vx: float, vy: float) -> None:
        """Set agent i's preferred velocity (m/s)."""
        self._check(i)
        self._sim.set_agent_pref_velocity(i, (vx, vy))

    def set_state(self, i: int, x: float, y: float, vx: float, vy: float) -> None:
        """Overwrite agent i's position and velocity."""
        self._check(i)
        self._sim.set_agent_position(i, (x, y))
        self._sim.set_agent_velocity(i, (vx, vy))

    def set_max_neighbors(self, i: int, n: int) -> None:
        """How many other agents agent i reacts to (0: it ignores them, not the walls)."""
        self._check(i)
        self._sim.set_agent_max_neighbors(i, n)

    def step(self) -> None:
        """Advance every agent by one time step."""
        self._sim.do_step()

    def state(self, i: int) -> tuple[float, float, float, float]:
        """Agent i's (x, y, vx, vy)."""
        self._check(i)
        p = self._sim.get_agent_position(i)
        v = self._sim.get_agent_velocity(i)
        return p.x, p.y, v.x, v.y
