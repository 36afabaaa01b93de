"""The `Scene`: static geometry of a world, and everything derived from it.

A scene holds obstacle polygons (walls, furniture) with a colour each, the door, the agents'
radii and the grid resolution. From those it derives, lazily and once: the occupancy grid,
the clearance field, the inflated costmap, the rendered top-down RGB image and the IRL window.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from scipy import ndimage

from smedirl.scene.grid import Grid

#: Width of the fine raster used for exact-enough collision checks against obstacles (m).
FINE_RESOLUTION = 0.02
#: Inflation beyond the robot radius over which the costmap decays to zero (m).
INFLATION_DECAY = 0.5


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


def signed_area(vertices: np.ndarray) -> float:
    """Shoelace area of a polygon [V, 2]: positive when counter-clockwise."""
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


@dataclass(frozen=True)
class Door:
    """The narrow crossing: its centre, clear width and the direction the wall runs in."""

    center: np.ndarray  # [2] metres
    width: float  # metres
    wall_direction: np.ndarray  # [2] unit vector along the wall

    @property
    def normal(self) -> np.ndarray:
        """Unit vector across the door (from side -1 to side +1)."""
        d = self.wall_direction
        return np.array([d[1], -d[0]])

    def side(self, point: np.ndarray) -> int:
        """Which side of the door's wall line `point` lies on: -1 or +1."""
        return 1 if float(np.dot(np.asarray(point) - self.center, self.normal)) >= 0 else -1


@dataclass(frozen=True)
class Scene:
    """Static world: bounds, obstacles, door, agent radii, grid resolution."""

    name: str
    bounds: tuple[float, float, float, float]  # xmin, xmax, ymin, ymax in metres
    resolution: float  # metres per grid cell
    obstacles: tuple[Obstacle, ...]
    door: Door
    robot_radius: float  # metres
    human_radius: float  # metres
    floor_color: tuple[float, float, float] = (0.86, 0.83, 0.76)
    window_cells: int = 60  # side of the square IRL window, in cells
    image_override: np.ndarray | None = field(default=None, repr=False)  # [H, W, 3] in [0, 1]
    # An occupancy raster that overrides the polygons for occupancy (ROS maps): its grid and
    # [rows, cols] bool map. The polygons (its contours) still feed RVO2.
    raster: tuple[Grid, np.ndarray] | None = field(default=None, repr=False)
    source: str = "<memory>"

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
        centers = grid.cell_centers().reshape(-1, 2)
        for obstacle in self.obstacles:
            occ |= points_in_polygon(centers, obstacle.vertices).reshape(grid.shape)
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
        centers = self.grid.cell_centers().reshape(-1, 2)
        for obstacle in self.obstacles:
            img[points_in_polygon(centers, obstacle.vertices).reshape(self.grid.shape)] = obstacle.color
        return img

    @cached_property
    def window(self) -> Grid:
        """The IRL window: `window_cells` x `window_cells` cells centred on the door."""
        half = self.window_cells * self.resolution / 2
        cx, cy = self.door.center
        return Grid(cx - half, cy - half, self.resolution, self.window_cells, self.window_cells)

    def window_view(self, world_map: np.ndarray, fill: float = 0.0) -> np.ndarray:
        """Crop a world-grid map ([H, W, ...]) to the IRL window, padding outside with `fill`."""
        return self.grid.resample_to(self.window, world_map, fill)

    def point_clearance(self, x: float, y: float) -> float:
        """Distance (m) from a point to the nearest obstacle, read off the fine raster."""
        g = self.fine_grid
        j = int((x - g.x0) / g.resolution)
        i = int((y - g.y0) / g.resolution)
        if not (0 <= i < g.rows and 0 <= j < g.cols):
            return -1.0
        return float(self.fine_clearance[i, j])


def _clearance(occupied: np.ndarray, resolution: float) -> np.ndarray:
    """Distance from each free cell centre to the nearest occupied cell's edge (m).

    The Euclidean distance transform measures centre to centre; an obstacle's surface lies
    about half a cell nearer, so half a cell is taken off. Occupied cells get 0.
    """
    if not occupied.any():
        return np.full(occupied.shape, np.inf)
    d = ndimage.distance_transform_edt(~occupied) * resolution - resolution / 2
    d[occupied] = 0.0
    return d
