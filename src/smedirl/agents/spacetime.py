"""Backward dynamic programming over a space-time grid: the expert's planner, as pure functions.

The state is (cell, layer); layer k is `period` * k seconds from now. One layer's move goes
from a cell to any cell within `reach` (max speed * period), staying included. Cost-to-go:

    V_L(a) = terminal(a)
    V_k(a) = period + min_m [ move_cost_m + C_{k+1}(a + off_m) + V_{k+1}(a + off_m) ]
    V_k(goal) = min_m [ move_cost_m + C_{k+1}(goal + off_m) + V_{k+1}(goal + off_m) ]
                                       (time stops at the goal, the occupancy cost does not)

with move_cost = distance_weight * |off| + motion_weight * [off != 0] (a little distance, a
small price on moving, so that waiting is a clean stop), C_k the occupancy cost of layer k
(`PersonalSpace.cost`) and only free cells as destinations. The static cost-to-go (`cost_to_go`)
is the fixed point of the same backup with C = 0: the time to the goal along the grid's
shortest path, the natural terminal value. The run goes on after the robot's arrival until the
humans have arrived too, so a robot standing at its goal still pays for a human walking past
it, and the plan may step aside and come back. A move checks only its destination: obstacles must
be at least as thick as the longest move, which inflated ones are (2 radii = 0.6 m > 0.26 m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from smedirl.scene.grid import Grid

#: Value of a forbidden destination (a cell the robot's disk does not fit); finite so that
#: sums and minima stay well defined.
BLOCKED = 1e6


@dataclass(frozen=True)
class SpaceTimeGrid:
    """The static part of a space-time planning problem."""

    grid: Grid
    free: np.ndarray  # [rows, cols] bool, destinations the robot's disk fits in
    goal: tuple[int, int]  # (row, col) of the goal cell, where time stops
    period: float  # s per layer
    offsets: np.ndarray  # [M, 2] int, (d_row, d_col) of each move, (0, 0) included
    move_cost: np.ndarray  # [M] s, distance_weight * length (m) + motion_weight if it moves

    def __post_init__(self) -> None:
        if self.free.shape != self.grid.shape:
            raise ValueError(f"free must be {self.grid.shape}, got {self.free.shape}")
        if self.offsets.ndim != 2 or self.offsets.shape[1] != 2 or len(self.move_cost) != len(self.offsets):
            raise ValueError("offsets must be [M, 2] with one move_cost each")

    @cached_property
    def move_groups(self) -> list[tuple[float, np.ndarray]]:
        """The moves grouped by cost: (move cost, [G, 2] offsets), so each cost is added once."""
        return [(float(c), self.offsets[self.move_cost == c]) for c in np.unique(self.move_cost)]

    @property
    def reach(self) -> int:
        """The longest move along an axis, in cells (the padding a backup needs)."""
        return int(np.abs(self.offsets).max())


def make_moves(
    cell: float, reach: float, distance_weight: float, motion_weight: float
) -> tuple[np.ndarray, np.ndarray]:
    """All cell offsets no longer than `reach` metres, and their move costs (see module doc)."""
    n = int(math.floor(reach / cell + 1e-9))
    di, dj = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij")
    length = np.hypot(di, dj) * cell
    keep = length <= reach + 1e-9
    offsets = np.stack([di[keep], dj[keep]], axis=-1)
    cost = distance_weight * length[keep] + motion_weight * (length[keep] > 0)
    return offsets, cost


def backup(st: SpaceTimeGrid, next_total: np.ndarray) -> np.ndarray:
    """One Bellman backup: V_k from next_total = C_{k+1} + V_{k+1} ([rows, cols]).

    Non-free destinations count as BLOCKED. Every cell gets a value, non-free ones too (a
    robot pushed off the free space can step back onto it).
    """
    return _backup(st, next_total, _padding(st))


def _padding(st: SpaceTimeGrid) -> np.ndarray:
    r = st.reach
    return np.full((st.grid.rows + 2 * r, st.grid.cols + 2 * r), BLOCKED)


def _backup(st: SpaceTimeGrid, next_total: np.ndarray, padded: np.ndarray) -> np.ndarray:
    """`backup` into a reusable BLOCKED-bordered buffer (only its interior is overwritten)."""
    r = st.reach
    rows, cols = st.grid.shape
    inner = padded[r : r + rows, r : r + cols]
    inner[...] = next_total
    np.copyto(inner, BLOCKED, where=~st.free)
    best = np.full((rows, cols), np.inf)
    nearest = np.empty((rows, cols))
    for cost, group in st.move_groups:
        (di, dj), rest = group[0], group[1:]
        nearest[...] = padded[r + di : r + di + rows, r + dj : r + dj + cols]
        for di, dj in rest:
            np.minimum(nearest, padded[r + di : r + di + rows, r + dj : r + dj + cols], out=nearest)
        nearest += cost
        np.minimum(best, nearest, out=best)
    at_goal = best[st.goal]  # waiting at the goal costs no time, only its occupancy cost
    best += st.period
    best[st.goal] = at_goal
    return np.minimum(best, BLOCKED, out=best)


def cost_to_go(st: SpaceTimeGrid, max_iterations: int = 10_000) -> np.ndarray:
    """The static cost-to-go [rows, cols]: the fixed point of `backup` with no occupancy cost.

    Cells that cannot reach the goal keep BLOCKED.
    """
    values = np.full(st.grid.shape, BLOCKED)
    values[st.goal] = 0.0
    for _ in range(max_iterations):
        new = backup(st, values)
        if np.array_equal(new, values):
            return values
        values = new
    raise RuntimeError("static cost-to-go did not converge")


def backward_values(st: SpaceTimeGrid, terminal: np.ndarray, costs: np.ndarray) -> np.ndarray:
    """Cost-to-go of every layer, [L+1, rows, cols], from occupancy costs of layers 1..L.

    `costs` is [L, rows, cols] (costs[k-1] is C_k), `terminal` is V_L.

    A layer whose costs equal the next one's, below two layers of equal values, takes their
    values without a backup: the backup is a function of C + V alone, so it would give them
    again, bit for bit. Humans who stand or have left the grid make most layers such.
    """
    layers = len(costs)
    values = np.empty((layers + 1,) + st.grid.shape)
    values[layers] = terminal
    padded = _padding(st)
    settled = False  # values[k + 1] equals values[k + 2]
    for k in range(layers - 1, -1, -1):
        if settled and np.array_equal(costs[k], costs[k + 1]):
            values[k] = values[k + 1]
            continue
        values[k] = _backup(st, costs[k] + values[k + 1], padded)
        settled = np.array_equal(values[k], values[k + 1])
    return values


def best_move(st: SpaceTimeGrid, cell, next_total: np.ndarray) -> int:
    """Index into st.offsets of the cheapest move from `cell` (row, col) on the grid.

    The backup's minimand, move_cost + next_total at the destination, for one cell; non-free
    and off-grid destinations count as BLOCKED.
    """
    dest = np.asarray(cell) + st.offsets
    ok = st.grid.contains(dest)
    i, j = np.where(ok, dest[:, 0], 0), np.where(ok, dest[:, 1], 0)
    value = np.where(ok & st.free[i, j], next_total[i, j], BLOCKED)
    return int(np.argmin(st.move_cost + value))


def interpolate(grid: Grid, values: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Bilinear interpolation of a cell-centred map [rows, cols] at world points [N, 2].

    Points beyond the outermost cell centres take the edge values.
    """
    u = np.clip((points[:, 0] - grid.x0) / grid.resolution - 0.5, 0, grid.cols - 1)
    v = np.clip((points[:, 1] - grid.y0) / grid.resolution - 0.5, 0, grid.rows - 1)
    j = np.minimum(u.astype(np.int64), grid.cols - 2)
    i = np.minimum(v.astype(np.int64), grid.rows - 2)
    fu, fv = u - j, v - i
    return (1 - fv) * ((1 - fu) * values[i, j] + fu * values[i, j + 1]) + fv * (
        (1 - fu) * values[i + 1, j] + fu * values[i + 1, j + 1]
    )


@dataclass(frozen=True)
class PersonalSpace:
    """The occupancy cost of being near the human, per layer (s).

    With d the centre distance and s = d - contact the surface distance:
    weight * exp(-s^2 / (2 sigma^2)) for s >= 0 (`weight` inside contact), zero beyond
    s = cutoff * sigma, plus `penalty` where d < overlap (the disks would touch, with a margin).
    """

    contact: float  # m, robot radius + human radius
    weight: float = 1.0  # s per layer at contact
    sigma: float = 0.35  # m
    overlap: float = 0.75  # m, centre distance
    penalty: float = 50.0  # s per layer
    cutoff: float = 3.0  # sigmas

    def cost(self, points: np.ndarray, humans: np.ndarray) -> np.ndarray:
        """Cost [L, ...] of each point ([..., 2]) for each human position ([L, 2]); a
        position the same as the layer before's (a human standing) is priced once."""
        moved = np.ones(len(humans), dtype=bool)
        moved[1:] = np.any(humans[1:] != humans[:-1], axis=1)
        if not moved.all():
            return self.cost(points, humans[moved])[np.cumsum(moved) - 1]
        shape = (len(humans),) + (1,) * (points.ndim - 1)
        dx = points[..., 0][None] - humans[:, 0].reshape(shape)
        dy = points[..., 1][None] - humans[:, 1].reshape(shape)
        d = np.sqrt(dx * dx + dy * dy)
        s = np.clip(d - self.contact, 0.0, None) / self.sigma
        cost = np.where(s < self.cutoff, self.weight * np.exp(-0.5 * s * s), 0.0)
        return cost + np.where(d < self.overlap, self.penalty, 0.0)
