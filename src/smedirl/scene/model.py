"""The `Scene`: static geometry of a world, and everything derived from it.

A scene holds obstacle polygons (walls, furniture) with a colour each, its passages (the
narrow cross-sections agents pass through: doors, a corridor's waist), the regions where
episodes may start and end and the routes between them, the agents' radii and the grid
resolution. From those it derives, lazily and once: the occupancy grid,
the clearance field, the inflated costmap, the rendered top-down RGB image and the IRL windows
(one per passage and one per lookout: a point where the robot decides without a passage).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from smedirl.errors import InputError
from smedirl.scene.grid import Grid

#: Width of the fine raster used for exact-enough collision checks against obstacles (m).
FINE_RESOLUTION = 0.02
#: Inflation beyond the robot radius over which the costmap decays to zero (m).
INFLATION_DECAY = 0.5
#: Most cells of the scene grid: its 8-connected shortest-path graph takes about 200 B a cell.
MAX_GRID_CELLS = 2**22
#: Most cells of the fine raster (FINE_RESOLUTION): its clearance field takes about 40 B a cell.
MAX_FINE_CELLS = 2**25
#: Most vertices of one obstacle, and of all a scene's obstacles: RVO2 builds its obstacle tree
#: for every run, in time that grows with the cube of a convex polygon's vertex count (256: 0.2 s).
MAX_POLYGON_VERTICES = 256
MAX_SCENE_VERTICES = 4096
#: Largest coordinate (m) a scene may use: float64 keeps sub-nanometre precision below it.
MAX_COORDINATE = 1e6
#: Elements of the temporary arrays `polygon_mask` builds at once.
_CHUNK = 2**22


@dataclass(frozen=True)
class Obstacle:
    """One solid polygon: a wall or a piece of furniture."""

    name: str
    kind: str  # "wall" or "furniture" (free text; only used for rendering and docs)
    color: tuple[float, float, float]  # RGB in [0, 1]
    vertices: np.ndarray  # [V, 2] metres, world frame, V >= 3, solid side on the left

    def __post_init__(self) -> None:
        v = np.asarray(self.vertices, dtype=np.float64)
        if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 3:
            raise ValueError(f"obstacle {self.name}: vertices must be [V>=3, 2], got {v.shape}")
        object.__setattr__(self, "vertices", v)

    @classmethod
    def solid(cls, name: str, kind: str, color, vertices) -> Obstacle:
        """A solid polygon, reordered counter-clockwise (RVO2's convention for solids)."""
        v = np.asarray(vertices, dtype=np.float64)
        if signed_area(v) < 0:
            v = v[::-1].copy()
        return cls(name, kind, tuple(color), v)


def points_in_polygon(points: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """[N] bool: which points [N, 2] lie inside the polygon [V, 2] (even-odd rule, vectorised)."""
    x, y = points[:, 0:1], points[:, 1:2]
    a, b = vertices, np.roll(vertices, -1, axis=0)
    crosses = (a[:, 1] > y) != (b[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_at = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return np.count_nonzero(crosses & (x < x_at), axis=1) % 2 == 1


def polygon_mask(grid: Grid, vertices: np.ndarray) -> np.ndarray:
    """[rows, cols] bool: the cells whose centre lies inside the polygon [V, 2].

    The even-odd test of `points_in_polygon`, with the same arithmetic, done a row at a time:
    only the rows the polygon spans are visited, each in O(V + cols), so large grids stay cheap.
    """
    mask = np.zeros(grid.shape, dtype=bool)
    xs = grid.x0 + (np.arange(grid.cols) + 0.5) * grid.resolution
    ys = grid.y0 + (np.arange(grid.rows) + 0.5) * grid.resolution
    rows = np.flatnonzero((ys >= vertices[:, 1].min()) & (ys < vertices[:, 1].max()))
    a, b = vertices, np.roll(vertices, -1, axis=0)
    for chunk in np.array_split(rows, 1 + len(rows) * (len(a) + grid.cols) // _CHUNK):
        y = ys[chunk][:, None]
        crosses = (a[:, 1] > y) != (b[:, 1] > y)  # [R, V]: edges that cross the row's line
        with np.errstate(divide="ignore", invalid="ignore"):
            x_at = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        row, _ = np.nonzero(crosses)
        left = np.searchsorted(xs, x_at[crosses], side="left")  # cells j < left lie left of it
        counts = np.bincount(row * (grid.cols + 1) + left, minlength=len(chunk) * (grid.cols + 1))
        right = np.cumsum(counts.reshape(len(chunk), grid.cols + 1)[:, ::-1], axis=1)[:, ::-1]
        mask[chunk] = right[:, 1:] % 2 == 1  # an odd number of crossings right of the centre
    return mask


def polygon_problem(vertices: np.ndarray) -> str | None:
    """Why `vertices` [V, 2] is not a simple polygon with area (None when it is one).

    Rejected: a vertex that repeats the one before it, edges that cross, touch or overlap
    (the even-odd rasteriser and RVO2 read a bow-tie differently, and neither as its author
    meant), and zero area.
    """
    n = len(vertices)
    same = np.flatnonzero(np.all(vertices == np.roll(vertices, -1, axis=0), axis=1))
    if len(same):
        k = int(same[0])
        hint = " (the ring closes by itself: do not repeat the first vertex)" if k == n - 1 else ""
        return f"vertices {k} and {(k + 1) % n} coincide{hint}"
    crossing = _crossing_edges(vertices)
    if crossing is not None:
        return f"is not simple: edges {crossing[0]} and {crossing[1]} cross or touch (edge k joins vertices k, k + 1)"
    if abs(signed_area(vertices)) < 1e-9:
        return "has zero area"
    return None


def _crossing_edges(vertices: np.ndarray) -> tuple[int, int] | None:
    """The first pair of edges (i, j), i < j, of the ring (edge k runs from vertex k to k + 1)
    that meet where they should not: neighbours folding back onto each other, or
    non-neighbours sharing any point."""
    n = len(vertices)
    back, ahead = np.roll(vertices, 1, axis=0) - vertices, np.roll(vertices, -1, axis=0) - vertices
    fold = (_cross(back, ahead) == 0) & (np.sum(back * ahead, axis=1) > 0)
    if fold.any():
        k = int(np.argmax(fold))
        return (k - 1, k) if k else (0, n - 1)
    i, j = np.triu_indices(n, 2)
    keep = ~((i == 0) & (j == n - 1))
    i, j = i[keep], j[keep]
    a, b = vertices[i], vertices[(i + 1) % n]
    c, d = vertices[j], vertices[(j + 1) % n]
    o1, o2 = np.sign(_cross(b - a, c - a)), np.sign(_cross(b - a, d - a))
    o3, o4 = np.sign(_cross(d - c, a - c)), np.sign(_cross(d - c, b - c))
    meet = ((o1 * o2 < 0) & (o3 * o4 < 0)) | (
        ((o1 == 0) & _within(a, b, c))
        | ((o2 == 0) & _within(a, b, d))
        | ((o3 == 0) & _within(c, d, a))
        | ((o4 == 0) & _within(c, d, b))
    )
    bad = np.flatnonzero(meet)
    return (int(i[bad[0]]), int(j[bad[0]])) if len(bad) else None


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """z of the cross product of rows of 2-d vectors [N, 2]."""
    return u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]


def _within(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Whether each point c (collinear with its a-b) lies within the bounding box of a-b."""
    return np.all((np.minimum(a, b) <= c) & (c <= np.maximum(a, b)), axis=1)


def signed_area(vertices: np.ndarray) -> float:
    """Shoelace area of a polygon [V, 2]: positive when counter-clockwise."""
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


@dataclass(frozen=True)
class Door:
    """A passage: a narrow cross-section that agents pass through (a door, a corridor's waist),
    given by its centre, clear width and the direction of the wall it cuts through."""

    center: np.ndarray  # [2] metres
    width: float  # metres
    wall_direction: np.ndarray  # [2] unit vector along the wall
    name: str = "door"

    @property
    def normal(self) -> np.ndarray:
        """Unit vector across the door (from side -1 to side +1)."""
        d = self.wall_direction
        return np.array([d[1], -d[0]])

    def side(self, point: np.ndarray) -> int:
        """Which side of the door's wall line `point` lies on: -1 or +1."""
        return 1 if float(np.dot(np.asarray(point) - self.center, self.normal)) >= 0 else -1


@dataclass(frozen=True)
class Lookout:
    """A point an IRL window centres on besides the passages: where the robot decides whether
    to wait although no passage is there (a corridor's mouth, where it lets the human out)."""

    name: str
    center: np.ndarray  # [2] metres


@dataclass(frozen=True)
class Region:
    """A named polygon where episodes may start and end (a room, a corridor's end)."""

    name: str
    vertices: np.ndarray  # [V, 2] metres

    def contains(self, points: np.ndarray) -> np.ndarray:
        """[N] bool: which points [N, 2] lie inside."""
        return points_in_polygon(np.asarray(points, dtype=np.float64), self.vertices)

    def sample(self, rng: np.random.Generator) -> np.ndarray | None:
        """A point drawn uniformly from the polygon (rejection from its bounding box; None after
        a few misses of a sliver)."""
        low, high = self.vertices.min(axis=0), self.vertices.max(axis=0)
        for _ in range(32):
            p = rng.uniform(low, high)
            if self.contains(p[None])[0]:
                return p
        return None


@dataclass(frozen=True)
class Scene:
    """Static world: bounds, obstacles, passages, regions and routes, agent radii, grid resolution."""

    name: str
    bounds: tuple[float, float, float, float]  # xmin, xmax, ymin, ymax in metres
    resolution: float  # metres per grid cell
    obstacles: tuple[Obstacle, ...]
    passages: tuple[Door, ...]  # zero or more; the first is "the door" (`door`)
    robot_radius: float  # metres
    human_radius: float  # metres
    regions: tuple[Region, ...] = ()  # where episodes start and end (none: the door's two sides)
    routes: tuple[tuple[str, str], ...] = ()  # (from, to) region names the robot may travel
    floor_color: tuple[float, float, float] = (0.86, 0.83, 0.76)
    window_cells: int = 60  # side of the square IRL window, in cells
    lookouts: tuple[Lookout, ...] = ()  # more IRL windows' centres, after the passages'
    image_override: np.ndarray | None = field(default=None, repr=False)  # [H, W, 3] in [0, 1]
    # An occupancy raster that overrides the polygons for occupancy (ROS maps): its grid and
    # [rows, cols] bool map. The polygons (its contours) still feed RVO2.
    raster: tuple[Grid, np.ndarray] | None = field(default=None, repr=False)
    source: str = "<memory>"

    @property
    def door(self) -> Door:
        """The scene's first passage: what the IRL window centres on and ORCA-backoff watches."""
        if not self.passages:
            raise InputError(self.source, "passages", "the scene declares no passage, and this needs one")
        return self.passages[0]

    @cached_property
    def cache(self) -> dict:
        """Memo of derived data keyed by its inputs (shortest-path graphs and fields)."""
        return {}

    @cached_property
    def grid(self) -> Grid:
        """The world grid at the scene's resolution."""
        return Grid.covering(self.bounds, self.resolution)

    @cached_property
    def fine_grid(self) -> Grid:
        """A finer grid, used only for the clearance field that collision checks read."""
        return Grid.covering(self.bounds, FINE_RESOLUTION)

    def _rasterize(self, grid: Grid) -> np.ndarray:
        if self.raster is not None:
            src_grid, src_occ = self.raster
            return src_grid.resample_to(grid, src_occ, fill=True)
        occ = np.zeros(grid.shape, dtype=bool)
        for obstacle in self.obstacles:
            occ |= polygon_mask(grid, obstacle.vertices)
        return occ

    @cached_property
    def occupancy(self) -> np.ndarray:
        """[H, W] bool: True where a cell centre lies inside an obstacle."""
        return self._rasterize(self.grid)

    @cached_property
    def clearance(self) -> np.ndarray:
        """[H, W] float metres: distance from each cell centre to the nearest obstacle."""
        return _clearance(self.occupancy, self.resolution)

    @cached_property
    def fine_clearance(self) -> np.ndarray:
        """Clearance on the fine grid (0.02 m), for collision checks of agents vs. obstacles."""
        return _clearance(self._rasterize(self.fine_grid), FINE_RESOLUTION)

    def free(self, radius: float) -> np.ndarray:
        """[H, W] bool: cells where a disk of `radius` fits (the inflated occupancy's complement)."""
        return self.clearance >= radius

    @cached_property
    def costmap(self) -> np.ndarray:
        """[H, W] float in [0, 1]: 1 inside the robot-inflated obstacles, decaying outside.

        Like ROS's inflation layer: lethal where the robot's disk would touch an obstacle,
        then exp(-3 (d - r) / INFLATION_DECAY) down to zero past the decay distance.
        """
        d = self.clearance - self.robot_radius
        cost = np.exp(-3.0 * np.clip(d, 0.0, None) / INFLATION_DECAY)
        cost[d < 0] = 1.0
        cost[d > INFLATION_DECAY] = 0.0
        return cost

    @cached_property
    def image(self) -> np.ndarray:
        """[H, W, 3] float RGB in [0, 1]: the top-down view (floor, walls, furniture)."""
        if self.image_override is not None:
            return self.image_override
        img = np.empty(self.grid.shape + (3,), dtype=np.float32)
        img[:] = self.floor_color
        if self.raster is not None:
            img[self.occupancy] = self.obstacles[0].color if self.obstacles else (0.3, 0.3, 0.3)
            return img
        for obstacle in self.obstacles:
            img[polygon_mask(self.grid, obstacle.vertices)] = obstacle.color
        return img

    @property
    def window_side(self) -> float:
        """The side (m) of every IRL window."""
        return self.window_cells * self.resolution

    @cached_property
    def window_centers(self) -> tuple[np.ndarray, ...]:
        """Where the IRL windows centre: each passage's centre, then each lookout's (at least one)."""
        centers = tuple(p.center for p in self.passages) + tuple(k.center for k in self.lookouts)
        return centers or (self.door.center,)  # `door` raises the error of a scene with neither

    @cached_property
    def windows(self) -> tuple[Grid, ...]:
        """The IRL windows: `window_cells` x `window_cells` cells centred on each of
        `window_centers`, in their order (see `window_at`)."""
        half, n = self.window_side / 2, self.window_cells
        return tuple(Grid(c[0] - half, c[1] - half, self.resolution, n, n) for c in self.window_centers)

    @property
    def window(self) -> Grid:
        """The door's IRL window (the first passage's): a one-passage scene's only one."""
        return self.windows[0]

    def window_at(self, position: np.ndarray) -> Grid | None:
        """The window a robot at `position` plans in: of the windows that hold it, the one whose
        centre (a passage or a lookout) is nearest to it (the first on a tie); None outside
        every window.

        Interactions happen at passages and lookouts, so each frame sees the one the robot is
        at; a one-passage scene always gets its one window, as the paper's doorway did."""
        best, nearest = None, np.inf
        for center, w in zip(self.window_centers, self.windows):
            if not w.contains(w.to_cell(position)):
                continue
            d = float(np.hypot(*(np.asarray(position, dtype=np.float64) - center)))
            if d < nearest:
                best, nearest = w, d
        return best

    def window_view(self, world_map: np.ndarray, fill: float = 0.0, window: Grid | None = None) -> np.ndarray:
        """Crop a world-grid map ([H, W, ...]) to an IRL window (default the door's), padding
        outside with `fill`."""
        return self.grid.resample_to(window or self.window, world_map, fill)

    def point_clearance(self, x: float, y: float) -> float:
        """Distance (m) from a point to the nearest obstacle, read off the fine raster."""
        g = self.fine_grid
        j = int((x - g.x0) / g.resolution)
        i = int((y - g.y0) / g.resolution)
        if not (0 <= i < g.rows and 0 <= j < g.cols):
            return -1.0
        return float(self.fine_clearance[i, j])

    def clearance_at(self, points: np.ndarray) -> np.ndarray:
        """`point_clearance` of many points [N, 2] at once ([N] metres, -1 off the world)."""
        g = self.fine_grid
        p = np.asarray(points, dtype=np.float64)
        j = np.trunc((p[:, 0] - g.x0) / g.resolution).astype(np.int64)
        i = np.trunc((p[:, 1] - g.y0) / g.resolution).astype(np.int64)
        on = (0 <= i) & (i < g.rows) & (0 <= j) & (j < g.cols)
        out = np.full(len(p), -1.0)
        out[on] = self.fine_clearance[i[on], j[on]]
        return out


def _clearance(occupied: np.ndarray, resolution: float) -> np.ndarray:
    """Distance from each free cell centre to the nearest occupied cell's edge (m).

    The Euclidean distance transform measures centre to centre; an obstacle's surface lies
    about half a cell nearer, so half a cell is taken off. Occupied cells get 0.
    """
    from scipy import ndimage  # here: importing the scene module stays quick (the CLI's --help)

    if not occupied.any():
        return np.full(occupied.shape, np.inf)
    d = ndimage.distance_transform_edt(~occupied) * resolution - resolution / 2
    d[occupied] = 0.0
    return d
