"""Shortest paths on a scene's inflated grid: geodesic distance fields and look-ahead waypoints.

A `PathField` is computed once per (scene, agent radius, goal): Dijkstra over the 8-connected
free cells from the goal, then for every cell the waypoint `lookahead` metres further along
its shortest path. Following a path is then one table lookup per query, which is what keeps
the simulator fast.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from smedirl.scene.grid import Grid
from smedirl.scene.model import Scene

#: Default distance (m) of the look-ahead waypoint along the shortest path.
LOOKAHEAD = 1.0
#: Grid cells of path fields a scene keeps cached (about 24 B a cell); the least recently used go.
PATH_CACHE_CELLS = 2**24
_OFFSETS = [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)]


@dataclass(frozen=True)
class PathField:
    """Shortest paths to one goal for agents of one radius."""

    grid: Grid
    goal: np.ndarray  # [2] metres
    distance: np.ndarray  # [rows, cols] metres along the path to the goal; inf if unreachable
    waypoints: np.ndarray  # [rows, cols, 2] metres: the look-ahead point for an agent in that cell
    lookahead: float  # metres

    def distance_at(self, point) -> float:
        """Geodesic distance (m) from a point to the goal (inf when unreachable or off the grid)."""
        i, j = self._cell(point)
        if i < 0:
            return math.inf
        return float(self.distance[i, j])

    def waypoint(self, x: float, y: float) -> tuple[float, float]:
        """The point to head for from (x, y): the goal itself when it is within look-ahead."""
        i, j = self._cell((x, y))
        if i < 0 or self.distance[i, j] <= self.lookahead:
            return float(self.goal[0]), float(self.goal[1])
        w = self.waypoints[i, j]
        return float(w[0]), float(w[1])

    def _cell(self, point) -> tuple[int, int]:
        g = self.grid
        j = int((point[0] - g.x0) // g.resolution)
        i = int((point[1] - g.y0) // g.resolution)
        if 0 <= i < g.rows and 0 <= j < g.cols:
            return i, j
        return -1, -1


def shortest_route(scene: Scene, radius: float, start, goal, max_points: int = 10_000) -> np.ndarray:
    """[M, 2] the shortest path from start to goal as its look-ahead waypoints (start first, the
    goal last when it is reached; M = 1 when it cannot be)."""
    field = path_field(scene, radius, goal)
    points = [np.asarray(start, dtype=np.float64)]
    for _ in range(max_points):
        x, y = points[-1]
        nxt = np.array(field.waypoint(x, y))
        if np.array_equal(nxt, points[-1]) or not np.isfinite(field.distance_at(points[-1])):
            break
        points.append(nxt)
        if np.array_equal(nxt, field.goal):
            break
    return np.array(points)


def path_field(scene: Scene, radius: float, goal, lookahead: float = LOOKAHEAD) -> PathField:
    """The (cached) shortest-path field to `goal` for agents of `radius` in `scene`."""
    goal = np.asarray(goal, dtype=np.float64)
    key = ("path", round(radius, 6), round(float(goal[0]), 6), round(float(goal[1]), 6), lookahead)
    cache = scene.cache
    if key in cache:
        cache[key] = cache.pop(key)  # now the most recently used
    else:
        cache[key] = _compute(scene, radius, goal, lookahead)
        _evict(cache, max(2, PATH_CACHE_CELLS // (scene.grid.rows * scene.grid.cols)))
    return cache[key]


def _evict(cache: dict, keep: int) -> None:
    """Drop the least recently used path fields beyond the newest `keep` (dicts keep order)."""
    paths = [key for key in cache if isinstance(key, tuple) and key[0] == "path"]
    for key in paths[: max(0, len(paths) - keep)]:
        del cache[key]


def reachable(scene: Scene, radius: float, start, goal) -> bool:
    """Whether an agent of `radius` can get from `start` to `goal`: the same answer as a finite
    `path_field(scene, radius, goal).distance_at(start)`, from one labelling of the free cells
    per radius instead of a field per goal. A diagonal move needs both cells it cuts past, so
    the 8-connected moves connect exactly the 4-connected cells."""
    from scipy import ndimage  # scipy in the functions: importing the scene module stays quick

    key = ("components", round(radius, 6))
    if key not in scene.cache:
        scene.cache[key] = ndimage.label(scene.free(radius))[0]
    labels = scene.cache[key]
    cells = scene.grid.to_cell(np.array([start, goal], dtype=np.float64))
    if not scene.grid.contains(cells).all():
        return False
    (a, b) = (labels[i, j] for i, j in cells)
    return bool(a != 0 and a == b)


def _moves(free: np.ndarray):
    """For each of the 8 moves: (di, dj, cost in cells, [rows, cols] bool: move allowed).

    A move is allowed between free cells; a diagonal one also needs both cells it cuts past.
    """
    padded = np.pad(free, 1, constant_values=False)
    rows, cols = free.shape

    def at(di: int, dj: int) -> np.ndarray:
        return padded[1 + di : 1 + di + rows, 1 + dj : 1 + dj + cols]

    for di, dj in _OFFSETS:
        ok = free & at(di, dj)
        if di and dj:
            ok = ok & at(di, 0) & at(0, dj)
        yield di, dj, math.hypot(di, dj), ok


def _graph(scene: Scene, radius: float):
    from scipy.sparse import coo_matrix

    key = ("graph", round(radius, 6))
    if key not in scene.cache:
        free = scene.free(radius)
        rows, cols = free.shape
        src, dst, w = [], [], []
        for di, dj, cost, ok in _moves(free):
            a = np.flatnonzero(ok)
            src.append(a)
            dst.append(a + di * cols + dj)
            w.append(np.full(a.size, cost * scene.resolution))
        n = rows * cols
        graph = coo_matrix((np.concatenate(w), (np.concatenate(src), np.concatenate(dst))), shape=(n, n)).tocsr()
        scene.cache[key] = (free, graph)
    return scene.cache[key]


def _compute(scene: Scene, radius: float, goal: np.ndarray, lookahead: float) -> PathField:
    from scipy import ndimage
    from scipy.sparse.csgraph import dijkstra

    grid = scene.grid
    free, graph = _graph(scene, radius)
    gi, gj = grid.to_cell(goal)
    if not (grid.contains(np.array([gi, gj])) and free[gi, gj]):
        dist = np.full(grid.shape, np.inf)
        return PathField(grid, goal, dist, np.broadcast_to(goal, grid.shape + (2,)).copy(), lookahead)
    flat = dijkstra(graph, indices=int(gi * grid.cols + gj))
    dist = flat.reshape(grid.shape)
    nxt = _descent(dist, free)
    steps = max(1, int(round(lookahead / scene.resolution)))
    ahead = _jump(nxt, steps)
    reachable = np.isfinite(dist)
    # cells off the free space borrow the waypoint of the nearest reachable cell
    _, (ni, nj) = ndimage.distance_transform_edt(~reachable, return_indices=True)
    nearest = ni * grid.cols + nj
    ahead = np.where(reachable.ravel(), ahead, ahead[nearest.ravel()])
    waypoints = grid.to_world(np.stack(np.divmod(ahead, grid.cols), axis=-1)).reshape(grid.shape + (2,))
    return PathField(grid, goal, dist, waypoints, lookahead)


def _descent(dist: np.ndarray, free: np.ndarray) -> np.ndarray:
    """Flat index of each cell's next cell along its shortest path (itself at the goal)."""
    rows, cols = dist.shape
    padded = np.pad(dist, 1, constant_values=np.inf)
    best = dist.copy()
    base = np.arange(rows * cols).reshape(rows, cols)
    nxt = base
    for di, dj, cost, ok in _moves(free):
        cand = padded[1 + di : 1 + di + rows, 1 + dj : 1 + dj + cols] + 1e-9 * cost
        better = ok & (cand < best)
        best = np.where(better, cand, best)
        nxt = np.where(better, base + di * cols + dj, nxt)
    return nxt.ravel()


def _jump(nxt: np.ndarray, steps: int) -> np.ndarray:
    """nxt applied `steps` times, by repeated squaring."""
    result = np.arange(nxt.size)
    power = nxt
    while steps:
        if steps & 1:
            result = power[result]
        power = power[power]
        steps >>= 1
    return result
