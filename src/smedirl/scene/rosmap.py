"""ROS map_server maps (yaml + pgm) as scenes; obstacle polygons from the grid's contours.

The map yaml's fields follow map_server: image, resolution, origin [x, y, yaw], negate,
occupied_thresh, free_thresh (mode "trinary"). Unknown cells count as occupied.
"""

from __future__ import annotations

from pathlib import Path

import contourpy
import numpy as np
from PIL import Image, UnidentifiedImageError

from smedirl.errors import InputError
from smedirl.fields import Fields, read_yaml
from smedirl.scene.grid import Grid
from smedirl.scene.model import Obstacle, signed_area

WALL_COLOR = (0.3, 0.3, 0.3)


def load_ros_map(path: Path) -> tuple[tuple[float, ...], tuple[Obstacle, ...], tuple[Grid, np.ndarray]]:
    """Read a map_server yaml + image: (bounds, contour obstacles, (grid, occupied [rows, cols]))."""
    f = Fields(read_yaml(path), path)
    resolution = f.number("resolution", positive=True)
    origin = f.array("origin", (3,))
    if abs(origin[2]) > 1e-9:
        raise f.error("origin", "a rotated map (yaw != 0) is not supported")
    negate = f.integer("negate", 0)
    if negate not in (0, 1):
        raise f.error("negate", f"must be 0 or 1, got {negate}")
    occ_t = f.number("occupied_thresh")
    free_t = f.number("free_thresh")
    if not 0 <= free_t < occ_t <= 1:
        raise f.error("free_thresh", "need 0 <= free_thresh < occupied_thresh <= 1")
    mode = f.text("mode", "trinary")
    if mode != "trinary":
        raise f.error("mode", f"only 'trinary' maps are supported, got {mode!r}")
    image_path = path.parent / f.text("image")
    f.done()
    pixels = _read_gray(image_path)
    p = pixels / 255.0 if negate else (255.0 - pixels) / 255.0
    occupied = ~(p < free_t)  # occupied and unknown both block
    occupied = occupied[::-1]  # image row 0 is the top of the map; grid rows grow with y
    grid = Grid(float(origin[0]), float(origin[1]), resolution, *occupied.shape)
    bounds = (grid.x0, grid.x0 + grid.cols * resolution, grid.y0, grid.y0 + grid.rows * resolution)
    return bounds, contour_obstacles(grid, occupied), (grid, occupied)


def contour_obstacles(grid: Grid, occupied: np.ndarray) -> tuple[Obstacle, ...]:
    """Obstacle loops along the occupied/free boundary, each with the occupied side on its left.

    Loops around occupied blobs come out counter-clockwise (solids); loops around free pockets
    come out clockwise, which RVO2 reads as an enclosing boundary.
    """
    padded = np.pad(occupied.astype(np.float64), 1, constant_values=1.0)
    lines = contourpy.contour_generator(z=padded).lines(0.5)
    obstacles = []
    for k, loop in enumerate(lines):
        loop = _drop_collinear(loop[:-1] if np.allclose(loop[0], loop[-1]) else loop)
        if len(loop) < 3 or abs(signed_area(loop)) < 0.5:
            continue
        if not _occupied_on_left(loop, padded):
            loop = loop[::-1]
        world = np.stack([grid.x0 + (loop[:, 0] - 0.5) * grid.resolution,
                          grid.y0 + (loop[:, 1] - 0.5) * grid.resolution], axis=1)
        obstacles.append(Obstacle(f"contour{k}", "wall", WALL_COLOR, world))
    return tuple(obstacles)


def _drop_collinear(loop: np.ndarray) -> np.ndarray:
    prev, nxt = np.roll(loop, 1, axis=0), np.roll(loop, -1, axis=0)
    cross = (loop[:, 0] - prev[:, 0]) * (nxt[:, 1] - loop[:, 1]) - \
            (loop[:, 1] - prev[:, 1]) * (nxt[:, 0] - loop[:, 0])
    return loop[np.abs(cross) > 1e-9]


def _occupied_on_left(loop: np.ndarray, padded: np.ndarray) -> bool:
    a, b = loop[0], loop[1]
    mid = (a + b) / 2
    d = (b - a) / np.linalg.norm(b - a)
    left = mid + 0.3 * np.array([-d[1], d[0]])
    col, row = int(round(left[0])), int(round(left[1]))
    return padded[row, col] > 0.5


def _read_gray(path: Path) -> np.ndarray:
    try:
        with Image.open(path) as img:
            return np.asarray(img.convert("L"), dtype=np.float64)
    except (OSError, UnidentifiedImageError):
        raise InputError(path, None, "cannot read the map image (expected a PGM or PNG)") from None


def read_rgb_image(path: Path, grid: Grid, bounds, resolution: float) -> np.ndarray:
    """A top-down RGB image of the map's extent, resampled to the scene grid ([H, W, 3] in [0, 1])."""
    try:
        with Image.open(path) as img:
            rgb = np.asarray(img.convert("RGB"), dtype=np.float32)[::-1] / 255.0
    except (OSError, UnidentifiedImageError):
        raise InputError(path, None, "cannot read the RGB image") from None
    src = Grid(grid.x0, grid.y0, (bounds[1] - bounds[0]) / rgb.shape[1], rgb.shape[0], rgb.shape[1])
    return src.resample_to(Grid.covering(bounds, resolution), rgb)
