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

from importlib import resources
from pathlib import Path

import numpy as np

from smedirl.errors import InputError
from smedirl.fields import Fields, read_yaml
from smedirl.scene.grid import Grid
from smedirl.scene.model import Door, Obstacle, Scene
from smedirl.scene.rosmap import load_ros_map, read_rgb_image

SCENE_FORMAT = "smedirl-scene"


def builtin_scene_path(name: str) -> Path:
    """Path of a scene shipped in the package (e.g. "doorway")."""
    return Path(str(resources.files("smedirl") / "data" / "scenes" / f"{name}.yaml"))


def load_scene(name_or_path: str | Path) -> Scene:
    """Load a shipped scene by name, or a scene file by path; validates every field."""
    path = Path(name_or_path)
    if not path.suffix and not path.exists():
        path = builtin_scene_path(str(name_or_path))
        if not path.exists():
            raise InputError(name_or_path, None, "no such scene file or shipped scene")
    doc = Fields(read_yaml(path), path)
    doc.check_format(SCENE_FORMAT, (1,))
    resolution = doc.number("resolution", positive=True)
    name = doc.text("name")
    floor = _color(doc, "floor_color", (0.86, 0.83, 0.76))
    robot_radius = doc.number("robot_radius", positive=True)
    human_radius = doc.number("human_radius", positive=True)
    window_cells = doc.integer("window_cells", 60, minimum=8)
    door = _door(doc.sub("door"))
    raster: tuple[Grid, np.ndarray] | None = None
    image = None
    if "ros_map" in doc.data:
        map_path = path.parent / doc.text("ros_map")
        bounds, obstacles, raster = load_ros_map(map_path)
        if "rgb_image" in doc.data:
            image = read_rgb_image(path.parent / doc.text("rgb_image"), raster[0], bounds, resolution)
    else:
        xmin, xmax, ymin, ymax = (float(b) for b in doc.array("bounds", (4,)))
        if xmin >= xmax or ymin >= ymax:
            raise doc.error("bounds", "expected xmin < xmax and ymin < ymax")
        bounds = (xmin, xmax, ymin, ymax)
        obstacles = tuple(_obstacle(Fields(o, path, f"obstacles[{k}]")) for k, o in enumerate(doc.items("obstacles")))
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


def _color(doc: Fields, key: str, default=...) -> np.ndarray:
    color = doc.array(key, (3,), default)
    if np.any(color < 0) or np.any(color > 1):
        raise doc.error(key, "colour components must lie in [0, 1]")
    return color


def _door(f: Fields) -> Door:
    direction = f.array("wall_direction", (2,))
    norm = float(np.linalg.norm(direction))
    if norm == 0:
        raise f.error("wall_direction", "must be a non-zero vector")
    door = Door(center=f.array("center", (2,)), width=f.number("width", positive=True), wall_direction=direction / norm)
    f.done()
    return door


def _obstacle(f: Fields) -> Obstacle:
    polygon = f.array("polygon", (None, 2))
    if len(polygon) < 3:
        raise f.error("polygon", "needs at least 3 vertices")
    obstacle = Obstacle.solid(
        f.text("name"), f.text("kind", "furniture"), _color(f, "color", (0.35, 0.35, 0.35)), polygon
    )
    f.done()
    return obstacle


def _check_door(scene: Scene, doc: Fields) -> None:
    xmin, xmax, ymin, ymax = scene.bounds
    cx, cy = scene.door.center
    if not (xmin < cx < xmax and ymin < cy < ymax):
        raise doc.error("door.center", "lies outside the world bounds")
    if scene.point_clearance(cx, cy) <= 0:
        raise doc.error("door.center", "lies inside an obstacle")
