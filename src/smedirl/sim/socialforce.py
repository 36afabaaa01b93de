"""The social force human (Helbing & Molnár 1995, Phys. Rev. E 51:4282), with walls and the robot.

A pedestrian alpha relaxes towards its desired velocity and is pushed by the others and by the
walls; the total acceleration is

    f = (v_desired - v) / tau  +  sum_beta w(e, f_beta) f_beta  +  sum_walls w(e, f_B) f_B

- the driving term: `tau` = 0.5 s (H&M); the desired velocity is the orca human's (its
  shortest path at its preferred speed, slowing to land on its goal), so both models walk the
  same route;
- agent repulsion f_beta = -grad V(b), V(b) = V0 exp(-b / sigma), V0 = 2.1 m^2/s^2, sigma =
  0.3 m (H&M), where b is the semi-minor axis of the ellipse through alpha with foci at beta
  and at beta's next step y = v_beta dt_a:  2 b = sqrt((|r| + |r - y|)^2 - |y|^2), r = x_alpha -
  x_beta. H&M take dt_a = 2 s; like Kreiss's `socialforce` (which reproduces their figures) we
  take 0.4 s, since with 2 s the ellipse of a robot walking at 1.3 m/s reaches 2.6 m ahead and
  b -> 0 on its line (an unbounded force);
- wall repulsion f_B = A exp(-d / B) away from the nearest wall point, d the distance from the
  pedestrian's body (centre distance minus radius) to it (the scene's clearance field, its
  direction from the field's gradient), with Helbing, Farkas & Vicsek 2000 (Nature 407:487)'s
  A = 2000 N / 80 kg = 25 m/s^2 and B = 0.08 m. H&M's U0 = 10 m^2/s^2, R = 0.2 m on the
  centre distance push a walker back from the 1.0 m door's jambs (2.5 m/s^2 at its entrance,
  more than the 1.9 m/s^2 that drives it): with them 6 of the 30 train/val/test humans never
  arrive, alone;
- field of view: a force from outside 2 phi = 200 degrees around the desired direction e
  weighs c = 0.5 (H&M).

The speed is capped at 1.3 times the preferred speed (H&M's v_max), and a step that would end
inside a wall loses its velocity component into the wall. The robot is one of the betas: the
human sees it as another walker.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SocialForceParams:
    """The model's constants (SI units), defaults from Helbing & Molnár 1995 (see the module)."""

    tau: float = 0.5  # s, relaxation time
    agent_strength: float = 2.1  # V0, m^2/s^2
    agent_range: float = 0.3  # sigma, m
    anticipation: float = 0.4  # dt_a, s: how far ahead another walker's step reaches
    wall_strength: float = 25.0  # A, m/s^2 (HFV 2000)
    wall_range: float = 0.08  # B, m (HFV 2000)
    view_angle: float = 200.0  # 2 phi, degrees
    behind_weight: float = 0.5  # c
    max_speed_factor: float = 1.3  # v_max / v_preferred
    min_axis: float = 1e-3  # m, b is kept above this (the force is singular at b = 0)


def agent_force(r: np.ndarray, y: np.ndarray, p: SocialForceParams) -> np.ndarray:
    """-grad_r V(b(r, y)): the repulsion of a walker at offset -r (r = x_alpha - x_beta) whose
    next step is y (m), in m/s^2."""
    nr = float(np.hypot(*r))
    ry = r - y
    nry = float(np.hypot(*ry))
    ny = float(np.hypot(*y))
    if nr < 1e-12 or nry < 1e-12:
        return np.zeros(2)
    s = nr + nry
    b = max(0.5 * math.sqrt(max(s * s - ny * ny, 0.0)), p.min_axis)
    grad_b = s * (r / nr + ry / nry) / (4.0 * b)
    return (p.agent_strength / p.agent_range) * math.exp(-b / p.agent_range) * grad_b


def wall_force(distance: float, away: np.ndarray, p: SocialForceParams) -> np.ndarray:
    """The push of a wall `distance` m from the walker's body, along the unit vector `away`
    (pointing from the wall to the walker), in m/s^2."""
    return p.wall_strength * math.exp(-distance / p.wall_range) * away


def view_weight(desired: np.ndarray, force: np.ndarray, p: SocialForceParams) -> float:
    """1 for a force from within the field of view around `desired`, c from outside.

    The force f_beta points away from beta, so beta is in view when -f_beta lies within phi of
    the desired direction: e . (-f) >= |e| |f| cos(phi). A walker with no desired direction
    sees all around."""
    ne, nf = float(np.hypot(*desired)), float(np.hypot(*force))
    if ne < 1e-12 or nf < 1e-12:
        return 1.0
    cos_phi = math.cos(math.radians(p.view_angle / 2))
    return 1.0 if float(desired @ -force) >= ne * nf * cos_phi else p.behind_weight


def clearance_direction(clearance, x: float, y: float, h: float) -> np.ndarray:
    """The unit vector in which `clearance(x, y)` (distance to the nearest wall) grows fastest,
    by central differences over +-h metres; zero where the field is flat."""
    g = np.array([clearance(x + h, y) - clearance(x - h, y), clearance(x, y + h) - clearance(x, y - h)])
    n = float(np.hypot(*g))
    return g / n if n > 1e-12 else np.zeros(2)


def acceleration(
    position: np.ndarray,
    velocity: np.ndarray,
    desired_velocity: np.ndarray,
    others: list[tuple[np.ndarray, np.ndarray]],
    clearance,
    radius: float,
    p: SocialForceParams,
    h: float = 0.02,
) -> np.ndarray:
    """The total social force on one walker of `radius` m (m/s^2): the driving term, each
    (position, velocity) in `others`, and the nearest wall from the `clearance(x, y)` field
    (centre distance to the nearest wall, negative off the map) sampled `h` m apart."""
    f = (desired_velocity - velocity) / p.tau
    for other_position, other_velocity in others:
        push = agent_force(position - other_position, other_velocity * p.anticipation, p)
        f = f + view_weight(desired_velocity, push, p) * push
    x, y = float(position[0]), float(position[1])
    d = clearance(x, y)
    if d >= 0:
        push = wall_force(d - radius, clearance_direction(clearance, x, y, h), p)
        f = f + view_weight(desired_velocity, push, p) * push
    return f


def step(
    position: np.ndarray,
    velocity: np.ndarray,
    force: np.ndarray,
    max_speed: float,
    dt: float,
    clearance,
    radius: float,
) -> tuple[np.ndarray, np.ndarray]:
    """One semi-implicit Euler step: v += f dt (capped at `max_speed`), x += v dt. A step that
    would end closer than `radius` to a wall loses its velocity into the wall; if it still
    would, the walker stays."""
    v = velocity + force * dt
    speed = float(np.hypot(*v))
    if speed > max_speed:
        v = v * (max_speed / speed)
    x = position + v * dt
    if clearance(float(x[0]), float(x[1])) < radius:
        away = clearance_direction(clearance, float(position[0]), float(position[1]), 0.02)
        into = float(v @ away)
        if into < 0:
            v = v - into * away
        x = position + v * dt
        if clearance(float(x[0]), float(x[1])) < radius:
            return position.copy(), np.zeros(2)
    return x, v
