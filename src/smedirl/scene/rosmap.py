"""ROS map_server maps (yaml + pgm) as scenes; obstacle polygons from the grid's contours.

The map yaml's fields follow map_server: image, resolution, origin [x, y, yaw], negate,
occupied_thresh, free_thresh, mode. In modes "trinary" (the default) and "scale" a pixel's
occupancy probability is p = (255 - v) / 255 (p = v / 255 with negate: 1), and p <
free_thresh is free; anything else (occupied, unknown, or scale's partly occupied) blocks. In
mode "raw" the pixel value is the occupancy in percent (0 free, 100 occupied, above that
unknown): v / 100 < free_thresh is free. The image's top row is the map's top edge and
`origin` is the pose of the lower-left pixel's corner: the map is rotated by `yaw` about it,
then resampled (nearest pixel, at the map's resolution) onto a world-aligned grid over its
extent, everything outside the map blocking.
"""

from __future__ import annotations

import io
import math
import struct
import warnings
import zlib
from pathlib import Path
from typing import cast

import contourpy
import numpy as np
from PIL import Image

from smedirl.errors import InputError
from smedirl.fields import Fields, read_bytes, read_yaml
from smedirl.scene.grid import Grid
from smedirl.scene.model import MAX_COORDINATE, MAX_SCENE_VERTICES, Obstacle, points_in_polygon, signed_area

WALL_COLOR = (0.3, 0.3, 0.3)
#: map_server's image modes (see the module docstring).
MAP_MODES = ("trinary", "scale", "raw")
#: Relative mismatch tolerated between the RGB image's aspect ratio and the map's.
ASPECT_TOLERANCE = 0.02
#: Most pixels of a map or RGB image (4096 x 4096), read from its header before it is decoded.
MAX_IMAGE_PIXELS = 2**24
#: Largest image file (bytes): an uncompressed 4096 x 4096 RGB image is 48 MiB.
MAX_IMAGE_BYTES = 64 * 2**20
#: Most occupied/free boundary crossings a map may have before its contours are traced.
MAX_MAP_CROSSINGS = 2**22
#: Image modes read as they are: 8 bits a channel (16-bit or float pixels would be clipped).
IMAGE_MODES = ("1", "L", "LA", "P", "PA", "RGB", "RGBA")
#: What PIL's decoders raise on a corrupt or hostile file.
IMAGE_ERRORS = (OSError, ValueError, SyntaxError, EOFError, struct.error, zlib.error)
Image.MAX_IMAGE_PIXELS = MAX_IMAGE_PIXELS  # PIL's own bomb guard, at the same size


def load_ros_map(
    path: Path,
) -> tuple[tuple[float, float, float, float], tuple[Obstacle, ...], tuple[Grid, np.ndarray]]:
    """Read a map_server yaml + image: (bounds, contour obstacles, (grid, occupied [rows, cols]))."""
    f = Fields(read_yaml(path), path)
    resolution = f.number("resolution", positive=True, maximum=MAX_COORDINATE)
    origin = f.array("origin", (3,))
    if np.abs(origin[:2]).max() > MAX_COORDINATE:
        raise f.error("origin", f"must lie within +-{MAX_COORDINATE:g} m, got {origin.tolist()}")
    negate = f.integer("negate", 0)
    if negate not in (0, 1):
        raise f.error("negate", f"must be 0 or 1, got {negate}")
    occ_t = _threshold(f, "occupied_thresh")
    free_t = _threshold(f, "free_thresh")
    if not free_t < occ_t:
        raise f.error("free_thresh", f"must be below occupied_thresh ({free_t} >= {occ_t})")
    mode = f.text("mode", "trinary")
    if mode not in MAP_MODES:
        raise f.error("mode", f"expected one of {', '.join(MAP_MODES)}, got {mode!r}")
    image_path = path.parent / f.text("image")
    f.done()
    try:
        pixels = read_image(image_path, "L").astype(np.float64)
    except InputError as err:
        raise f.error("image", f"cannot read the map image {image_path} ({err.reason})") from None
    if mode == "raw":
        free = pixels / 100.0 < free_t
    else:
        p = pixels / 255.0 if negate else (255.0 - pixels) / 255.0
        free = p < free_t
    occupied = np.ascontiguousarray(~free[::-1])  # image row 0 is the map's top edge
    try:
        grid, occupied = _world_aligned(occupied, float(origin[0]), float(origin[1]), float(origin[2]), resolution)
    except ValueError as err:
        raise f.error("origin", str(err)) from None
    bounds = (grid.x0, grid.x0 + grid.cols * resolution, grid.y0, grid.y0 + grid.rows * resolution)
    if max(abs(b) for b in bounds) > MAX_COORDINATE:
        raise f.error("origin", f"the map reaches beyond +-{MAX_COORDINATE:g} m")
    try:
        obstacles = contour_obstacles(grid, occupied, MAX_SCENE_VERTICES)
    except ValueError as err:
        raise f.error("image", f"{err}: simplify the map") from None
    return bounds, obstacles, (grid, occupied)


def _world_aligned(occupied: np.ndarray, x0: float, y0: float, yaw: float, res: float) -> tuple[Grid, np.ndarray]:
    """The map's occupancy [rows, cols] (rows growing with its y), whose lower-left corner sits at
    (x0, y0) and which is rotated by `yaw` about it, on a world-aligned grid of the same
    resolution covering it (nearest pixel; cells off the map are occupied)."""
    rows, cols = occupied.shape
    if abs(math.remainder(yaw, 2 * math.pi)) < 1e-9:
        return Grid(x0, y0, res, rows, cols), occupied
    c, s = math.cos(yaw), math.sin(yaw)
    corners = np.array([[0, 0], [cols, 0], [0, rows], [cols, rows]], dtype=np.float64) * res
    world = corners @ np.array([[c, s], [-s, c]]) + (x0, y0)  # rows of R(yaw) @ corner
    low, high = world.min(axis=0), world.max(axis=0)
    shape = [int(math.ceil(v - 1e-9)) for v in (high - low)[::-1] / res]
    if shape[0] * shape[1] > MAX_IMAGE_PIXELS:
        raise ValueError(
            f"rotated by {yaw:g} rad the map covers {shape[0]} x {shape[1]} cells, at most {MAX_IMAGE_PIXELS}"
        )
    grid = Grid(float(low[0]), float(low[1]), res, *shape)
    xs = grid.x0 + (np.arange(grid.cols) + 0.5) * res - x0
    out = np.ones(grid.shape, dtype=bool)
    for r in range(grid.rows):  # a row at a time: no [rows, cols, 2] temporaries
        y = grid.y0 + (r + 0.5) * res - y0
        j = np.floor((c * xs + s * y) / res).astype(np.int64)  # R(-yaw): back into the map's frame
        i = np.floor((-s * xs + c * y) / res).astype(np.int64)
        on = (i >= 0) & (i < rows) & (j >= 0) & (j < cols)
        out[r, on] = occupied[i[on], j[on]]
    return grid, out


def _threshold(f: Fields, key: str) -> float:
    value = f.number(key)
    if not 0.0 <= value <= 1.0:
        raise f.error(key, f"must lie in [0, 1], got {value}")
    return value


def contour_obstacles(grid: Grid, occupied: np.ndarray, max_vertices: int | None = None) -> tuple[Obstacle, ...]:
    """Obstacle loops along the occupied/free boundary, each with the occupied side on its left.

    Loops around occupied blobs come out counter-clockwise (solids); loops around free pockets
    come out clockwise, which RVO2 reads as an enclosing boundary. Everything outside the grid
    counts as occupied, so the map's edge is always a wall. With `max_vertices`, a map whose
    loops have more vertices in all raises ValueError, as does one with more than
    `MAX_MAP_CROSSINGS` boundary crossings (checked before any tracing).
    """
    padded = np.pad(occupied.astype(np.float64), 1, constant_values=1.0)
    if max_vertices is not None:  # each crossing becomes a traced vertex before collinear ones go
        crossings = np.count_nonzero(padded[1:] != padded[:-1]) + np.count_nonzero(padded[:, 1:] != padded[:, :-1])
        if crossings > MAX_MAP_CROSSINGS:
            raise ValueError(f"its occupied/free boundary crosses {crossings} pixel edges, at most {MAX_MAP_CROSSINGS}")
    # The default line type, LineType.Separate: one [n, 2] array per line. The stubs type
    # `lines` as the union over every line type, so name the one this generator returns.
    lines = cast("list[np.ndarray]", contourpy.contour_generator(z=padded).lines(0.5))
    obstacles, vertices = [], 0
    for k, loop in enumerate(lines):
        loop = _drop_collinear(loop[:-1] if np.allclose(loop[0], loop[-1]) else loop)
        if len(loop) < 3 or abs(signed_area(loop)) < 0.5:
            continue
        if not _occupied_on_left(loop, padded):
            loop = loop[::-1]
        world = np.stack(
            [grid.x0 + (loop[:, 0] - 0.5) * grid.resolution, grid.y0 + (loop[:, 1] - 0.5) * grid.resolution], axis=1
        )
        obstacles.append(Obstacle(f"contour{k}", "wall", WALL_COLOR, world))
        vertices += len(world)
        if max_vertices is not None and vertices > max_vertices:
            raise ValueError(f"its obstacle contours have more than {max_vertices} vertices")
    return tuple(obstacles)


def _drop_collinear(loop: np.ndarray) -> np.ndarray:
    prev, nxt = np.roll(loop, 1, axis=0), np.roll(loop, -1, axis=0)
    cross = (loop[:, 0] - prev[:, 0]) * (nxt[:, 1] - loop[:, 1]) - (loop[:, 1] - prev[:, 1]) * (nxt[:, 0] - loop[:, 0])
    return loop[np.abs(cross) > 1e-9]


def _occupied_on_left(loop: np.ndarray, padded: np.ndarray) -> bool:
    """Whether the loop (in padded cell coordinates: x = col, y = row) has occupied on its left.

    Every vertex of a 0.5-level contour sits halfway between two cell centres of different
    occupancy, and the segment between those centres crosses no other contour. So exactly one
    of the two lies inside the loop, and its occupancy tells whether the loop's interior is
    occupied. A counter-clockwise loop has its interior on the left.
    """
    x, y = loop[0]
    if abs(x - round(x)) > 0.25:  # halfway along a row: the cells left and right of it
        a, b = (int(np.floor(x)), int(round(y))), (int(np.ceil(x)), int(round(y)))
    else:  # halfway along a column: the cells below and above it
        a, b = (int(round(x)), int(np.floor(y))), (int(round(x)), int(np.ceil(y)))
    inside = a if points_in_polygon(np.array([a], dtype=float), loop)[0] else b
    interior_occupied = padded[inside[1], inside[0]] > 0.5
    counter_clockwise = signed_area(loop) > 0
    return interior_occupied == counter_clockwise


def read_image(path: Path, mode: str) -> np.ndarray:
    """An 8-bit image file's pixels converted to PIL `mode` ("L" or "RGB"), top row first.

    The file's size and the header's pixel count are checked before anything is decoded (a
    decompression bomb stops there); any problem raises an `InputError` naming the file.
    """
    data = read_bytes(path, MAX_IMAGE_BYTES)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(io.BytesIO(data)) as img:
                width, height = img.size
                if width * height > MAX_IMAGE_PIXELS:
                    raise InputError(path, None, f"{width}x{height} pixels, at most {MAX_IMAGE_PIXELS}")
                if img.mode not in IMAGE_MODES:
                    raise InputError(path, None, f"{img.mode} pixels: expected an 8-bit image (PGM or PNG)")
                return np.asarray(img.convert(mode))
    except (Image.DecompressionBombError, Image.DecompressionBombWarning):  # PIL's header check
        raise InputError(path, None, f"more than {MAX_IMAGE_PIXELS} pixels") from None
    except IMAGE_ERRORS as err:
        raise InputError(path, None, f"not a readable PGM or PNG image ({type(err).__name__})") from None


def read_rgb_image(path: Path, grid: Grid, bounds, resolution: float) -> np.ndarray:
    """A top-down RGB image of the map's extent, resampled to the scene grid ([H, W, 3] in [0, 1]).

    Image row 0 is the top edge (largest y), as in the map's own image; the image must have
    the map's aspect ratio (any pixel size).
    """
    try:
        rgb = read_image(path, "RGB").astype(np.float32)[::-1] / 255.0
    except InputError as err:
        raise InputError(path, "rgb_image", f"cannot read the RGB image ({err.reason})") from None
    width, height = bounds[1] - bounds[0], bounds[3] - bounds[2]
    aspect_map, aspect_img = height / width, rgb.shape[0] / rgb.shape[1]
    if abs(aspect_img / aspect_map - 1) > ASPECT_TOLERANCE:
        raise InputError(
            path,
            "rgb_image",
            f"image is {rgb.shape[1]}x{rgb.shape[0]} px, but the map "
            f"is {width:g} m x {height:g} m: the aspect ratios differ",
        )
    src = Grid(grid.x0, grid.y0, width / rgb.shape[1], rgb.shape[0], rgb.shape[1])
    return src.resample_to(Grid.covering(bounds, resolution), np.ascontiguousarray(rgb))
