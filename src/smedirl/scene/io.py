"""Loading scenes from the documented YAML format (see docs/formats.md, "Scene file").

format: smedirl-scene
version: 1
name: doorway
resolution: 0.1                 # m per grid cell (the IRL grid's cell size)
bounds: [xmin, xmax, ymin, ymax] # m; omitted when `ros_map` gives the extent
floor_color: [r, g, b]          # in [0, 1]
robot_radius: 0.3               # m
human_radius: 0.3               # m
door: {center: [x, y], width: 1.0, wall_direction: [0, 1]}
obstacles:                      # omitted when `ros_map` is given
  - {name: wall_w, kind: wall, color: [r, g, b], polygon: [[x, y], ...]}
ros_map: map.yaml               # optional: a ROS map_server map (relative to this file)
rgb_image: top.png              # optional with ros_map: top-down RGB of the same extent
"""

from __future__ import annotations

import math
from importlib import resources
from pathlib import Path

import numpy as np

from smedirl.errors import InputError
from smedirl.fields import Fields, is_file, read_yaml
from smedirl.scene.grid import Grid
from smedirl.scene.model import (
    FINE_RESOLUTION,
    MAX_COORDINATE,
    MAX_FINE_CELLS,
    MAX_GRID_CELLS,
    MAX_POLYGON_VERTICES,
    MAX_SCENE_VERTICES,
    Door,
    Obstacle,
    Scene,
    polygon_problem,
)
from smedirl.scene.rosmap import load_ros_map, read_rgb_image

SCENE_FORMAT = "smedirl-scene"
#: Largest IRL window side (cells): every training sample holds channels x this squared floats.
MAX_WINDOW_CELLS = 256


def builtin_scene_path(name: str) -> Path:
    """Path of a scene shipped in the package (e.g. "doorway")."""
    return Path(str(resources.files("smedirl") / "data" / "scenes" / f"{name}.yaml"))


def load_scene(name_or_path: str | Path) -> Scene:
    """Load a shipped scene by name, or a scene file by path; validates every field."""
    path = Path(name_or_path)
    if not path.suffix and not is_file(path):
        path = builtin_scene_path(str(name_or_path))
        if not is_file(path):
            raise InputError(name_or_path, None, "no such scene file or shipped scene")
    doc = Fields(read_yaml(path), path)
    doc.check_format(SCENE_FORMAT, (1,))
    resolution = doc.number("resolution", positive=True)
    name = doc.identifier("name")
    floor = _color(doc, "floor_color", (0.86, 0.83, 0.76))
    robot_radius = doc.number("robot_radius", positive=True)
    human_radius = doc.number("human_radius", positive=True)
    window_cells = doc.integer("window_cells", 60, minimum=8, maximum=MAX_WINDOW_CELLS)
    door = _door(doc.sub("door"))
    bounds, obstacles, raster, image = _geometry(doc, path, resolution)
    scene = Scene(
        name=name,
        bounds=bounds,
        resolution=resolution,
        obstacles=obstacles,
        door=door,
        robot_radius=robot_radius,
        human_radius=human_radius,
        floor_color=(floor[0], floor[1], floor[2]),
        window_cells=window_cells,
        image_override=image,
        raster=raster,
        source=str(path),
    )
    doc.done()
    _check_door(scene, doc)
    return scene


def _geometry(doc: Fields, path: Path, resolution: float):
    """(bounds, obstacles, raster, image) from `ros_map` or from `bounds` and `obstacles`,
    checked to fit in memory (`_check_size`) and in RVO2's time (`MAX_SCENE_VERTICES`)."""
    raster: tuple[Grid, np.ndarray] | None = None
    image = None
    if "ros_map" in doc.data:
        map_path = path.parent / doc.text("ros_map")
        bounds, obstacles, raster = load_ros_map(map_path)
        _check_size(doc, "ros_map", bounds, resolution)
        if "rgb_image" in doc.data:
            image = read_rgb_image(path.parent / doc.text("rgb_image"), raster[0], bounds, resolution)
    else:
        xmin, xmax, ymin, ymax = (float(b) for b in doc.array("bounds", (4,)))
        if xmin >= xmax or ymin >= ymax:
            raise doc.error("bounds", "expected xmin < xmax and ymin < ymax")
        bounds = (xmin, xmax, ymin, ymax)
        _check_size(doc, "bounds", bounds, resolution)
        entries = doc.items("obstacles", max_length=MAX_SCENE_VERTICES // 3)
        obstacles = tuple(_obstacle(Fields(o, path, f"obstacles[{k}]"), bounds) for k, o in enumerate(entries))
    vertices = sum(len(o.vertices) for o in obstacles)
    if vertices > MAX_SCENE_VERTICES:
        key = "ros_map" if raster is not None else "obstacles"
        raise doc.error(key, f"the obstacles have {vertices} vertices in all, at most {MAX_SCENE_VERTICES}")
    return bounds, obstacles, raster, image


def _check_size(doc: Fields, key: str, bounds: tuple[float, float, float, float], resolution: float) -> None:
    """Reject a world whose coordinates lose precision or whose grids would not fit in memory."""
    if max(abs(b) for b in bounds) > MAX_COORDINATE:
        raise doc.error(key, f"coordinates must lie within +-{MAX_COORDINATE:g} m, got bounds {bounds}")
    width, height = bounds[1] - bounds[0], bounds[3] - bounds[2]
    for res, cap, what, field in (
        (resolution, MAX_GRID_CELLS, "grid", "resolution"),
        (FINE_RESOLUTION, MAX_FINE_CELLS, "collision raster", key),
    ):
        cells = math.ceil(width / res) * math.ceil(height / res) if res >= 1e-12 else math.inf
        if cells > cap:
            raise doc.error(
                field,
                f"a {width:g} m x {height:g} m world needs {cells:.3g} cells of the {res:g} m {what}, "
                f"at most {cap} fit in memory (use a smaller world or a coarser resolution)",
            )


def _color(doc: Fields, key: str, default=...) -> np.ndarray:
    color = doc.array(key, (3,), default)
    if np.any(color < 0) or np.any(color > 1):
        raise doc.error(key, "colour components must lie in [0, 1]")
    return color


def _door(f: Fields) -> Door:
    direction = f.array("wall_direction", (2,))
    norm = math.hypot(*direction)  # no overflow, unlike the sum of squares
    if norm == 0:
        raise f.error("wall_direction", "must be a non-zero vector")
    door = Door(center=f.array("center", (2,)), width=f.number("width", positive=True), wall_direction=direction / norm)
    f.done()
    return door


def _obstacle(f: Fields, bounds: tuple[float, float, float, float]) -> Obstacle:
    polygon = f.array("polygon", (None, 2), max_length=MAX_POLYGON_VERTICES)
    if len(polygon) < 3:
        raise f.error("polygon", "needs at least 3 vertices")
    xmin, xmax, ymin, ymax = bounds
    outside = (polygon[:, 0] < xmin) | (polygon[:, 0] > xmax) | (polygon[:, 1] < ymin) | (polygon[:, 1] > ymax)
    if outside.any():
        k = int(np.argmax(outside))
        raise f.error("polygon", f"vertex {k} {polygon[k].tolist()} lies outside the world bounds {list(bounds)}")
    problem = polygon_problem(polygon)
    if problem is not None:
        raise f.error("polygon", problem)
    obstacle = Obstacle.solid(
        f.text("name"), f.text("kind", "furniture"), _color(f, "color", (0.35, 0.35, 0.35)), polygon
    )
    f.done()
    return obstacle


def _check_door(scene: Scene, doc: Fields) -> None:
    xmin, xmax, ymin, ymax = scene.bounds
    door = scene.door
    cx, cy = door.center
    if not (xmin < cx < xmax and ymin < cy < ymax):
        raise doc.error("door.center", "lies outside the world bounds")
    if scene.point_clearance(cx, cy) <= 0:
        raise doc.error("door.center", "lies inside an obstacle")
    reach = min(
        min(hi - c, c - lo) / abs(d)
        for c, d, lo, hi in zip(door.center, door.wall_direction, (xmin, ymin), (xmax, ymax))
        if d != 0
    )  # how far the world reaches from door.center along the wall, the nearer way
    if door.width / 2 > reach:
        raise doc.error(
            "door.width", f"the door ({door.width:g} m) is wider than its wall: both jambs must lie inside the world"
        )
