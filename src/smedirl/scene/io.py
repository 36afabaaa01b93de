"""Loading scenes from the documented YAML format (see docs/formats.md, "Scene file").

format: smedirl-scene
version: 1
name: doorway
resolution: 0.1                 # m per grid cell (the IRL grid's cell size)
bounds: [xmin, xmax, ymin, ymax] # m; omitted when `ros_map` gives the extent
floor_color: [r, g, b]          # in [0, 1]
robot_radius: 0.3               # m
human_radius: 0.3               # m
door: {center: [x, y], width: 1.0, wall_direction: [0, 1]}   # one passage, or:
passages:                       # zero or more (not with `door`); the first is "the door"
  - {name: waist, center: [x, y], width: 1.4, wall_direction: [0, 1]}
lookouts:                       # optional: more IRL windows' centres (no passage there)
  - {name: west_mouth, center: [x, y]}
regions:                        # optional: where episodes start and end
  - {name: west, polygon: [[x, y], ...]}
routes: [[west, east], ...]     # optional: (from, to) regions; default every ordered pair of two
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
from smedirl.fields import Fields, brief, is_file, read_yaml
from smedirl.scene.grid import Grid
from smedirl.scene.model import (
    FINE_RESOLUTION,
    MAX_COORDINATE,
    MAX_FINE_CELLS,
    MAX_GRID_CELLS,
    MAX_POLYGON_VERTICES,
    MAX_SCENE_VERTICES,
    Door,
    Lookout,
    Obstacle,
    Region,
    Scene,
    polygon_mask,
    polygon_problem,
)
from smedirl.scene.rosmap import load_ros_map, read_rgb_image

SCENE_FORMAT = "smedirl-scene"
#: Largest IRL window side (cells): every training sample holds channels x this squared floats.
MAX_WINDOW_CELLS = 256
#: A plain map_server yaml loaded as a scene: its grid's cell (m) and both agents' radius (m).
MAP_RESOLUTION = 0.1
MAP_RADIUS = 0.3
#: Most passages and regions a scene may declare.
MAX_PASSAGES = 64
MAX_REGIONS = 64


def builtin_scene_path(name: str) -> Path:
    """Path of a scene shipped in the package (e.g. "doorway")."""
    return Path(str(resources.files("smedirl") / "data" / "scenes" / f"{name}.yaml"))


def _scene_file(name_or_path: str | Path) -> Path:
    """The file of a shipped scene's name, or the path itself."""
    path = Path(name_or_path)
    if not path.suffix and not is_file(path):
        path = builtin_scene_path(str(name_or_path))
        if not is_file(path):
            raise InputError(name_or_path, None, "no such scene file or shipped scene")
    return path


_SHARED: dict[tuple, Scene] = {}  # (file, its stamp) -> scene


def shared_scene(name_or_path: str | Path) -> Scene:
    """`load_scene`, once per process while the file is unchanged: for worker jobs that name
    their scene by its source. The scene is shared (its cache of derived maps with it): never
    modify it."""
    path = _scene_file(name_or_path)
    stat = path.stat()
    key = (str(path.resolve()), stat.st_mtime_ns, stat.st_size)
    if key not in _SHARED:
        _SHARED[key] = load_scene(path)
    return _SHARED[key]


def load_scene(name_or_path: str | Path) -> Scene:
    """Load a shipped scene by name, or a scene file by path; validates every field."""
    path = _scene_file(name_or_path)
    data = read_yaml(path)
    if isinstance(data, dict) and "format" not in data and "image" in data:
        return _map_scene(path, data)
    doc = Fields(data, path)
    doc.check_format(SCENE_FORMAT, (1,))
    resolution = doc.number("resolution", positive=True)
    name = doc.identifier("name")
    floor = _color(doc, "floor_color", (0.86, 0.83, 0.76))
    robot_radius = doc.number("robot_radius", positive=True)
    human_radius = doc.number("human_radius", positive=True)
    window_cells = doc.integer("window_cells", 60, minimum=8, maximum=MAX_WINDOW_CELLS)
    passages = _passages(doc)
    lookouts = _lookouts(doc, passages)
    bounds, obstacles, raster, image = _geometry(doc, path, resolution)
    regions = _regions(doc, bounds)
    routes = _routes(doc, regions)
    scene = Scene(
        name=name,
        bounds=bounds,
        resolution=resolution,
        obstacles=obstacles,
        passages=passages,
        robot_radius=robot_radius,
        human_radius=human_radius,
        regions=regions,
        routes=routes,
        floor_color=(floor[0], floor[1], floor[2]),
        window_cells=window_cells,
        lookouts=lookouts,
        image_override=image,
        raster=raster,
        source=str(path),
    )
    doc.done()
    for k, passage in enumerate(scene.passages):
        _check_door(scene, passage, doc, "door" if "door" in doc.data else f"passages[{k}]")
    for k, lookout in enumerate(scene.lookouts):
        _check_center(scene, lookout.center, doc, f"lookouts[{k}]")
    for k, region in enumerate(scene.regions):
        if not _has_room(scene, region):
            raise doc.error(f"regions[{k}].polygon", "holds no free space for an agent")
    return scene


def _map_scene(path: Path, data: dict) -> Scene:
    """A plain ROS map_server yaml as a scene: named after the file, agents of MAP_RADIUS, the
    grid at MAP_RESOLUTION, no passages or regions (episodes are then drawn anywhere free; a
    scene file with `ros_map:` adds them)."""
    bounds, obstacles, raster = load_ros_map(path)
    _check_size(Fields(data, path), "image", bounds, MAP_RESOLUTION)
    stem = "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in path.stem) or "map"
    return Scene(
        name=stem,
        bounds=bounds,
        resolution=MAP_RESOLUTION,
        obstacles=obstacles,
        passages=(),
        robot_radius=MAP_RADIUS,
        human_radius=MAP_RADIUS,
        raster=raster,
        source=str(path),
    )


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


def _passages(doc: Fields) -> tuple[Door, ...]:
    """`door` (one passage) or `passages` (a list, maybe empty), not both."""
    if "door" in doc.data and "passages" in doc.data:
        raise doc.error("passages", "give either `door` or `passages`, not both")
    if "door" in doc.data:
        return (_door(doc.sub("door"), "door"),)
    passages = tuple(_door(f, f"passage{k + 1}") for k, f in enumerate(_entries(doc, "passages", MAX_PASSAGES)))
    _distinct(doc, "passages", [p.name for p in passages], "passage names")
    return passages


def _entries(doc: Fields, key: str, limit: int) -> list[Fields]:
    """The optional list `key` (at most `limit` entries): each entry's fields."""
    entries = doc.raw(key, [])
    if not isinstance(entries, list) or len(entries) > limit:
        raise doc.error(key, f"expected a list of at most {limit} {key}")
    return [Fields(e, doc.source, f"{key}[{k}]") for k, e in enumerate(entries)]


def _distinct(doc: Fields, key: str, names: list[str], what: str) -> None:
    """One error at `key` when `names` repeat."""
    if len(set(names)) < len(names):
        raise doc.error(key, f"{what} repeat: {names}")


def _door(f: Fields, default_name: str) -> Door:
    direction = f.array("wall_direction", (2,))
    norm = math.hypot(*direction)  # no overflow, unlike the sum of squares
    if norm == 0:
        raise f.error("wall_direction", "must be a non-zero vector")
    door = Door(
        center=f.array("center", (2,)),
        width=f.number("width", positive=True),
        wall_direction=direction / norm,
        name=f.identifier("name", default_name),
    )
    f.done()
    return door


def _lookouts(doc: Fields, passages: tuple[Door, ...]) -> tuple[Lookout, ...]:
    """The optional `lookouts`: named points, their names unique among the passages' too."""
    lookouts = []
    for f in _entries(doc, "lookouts", MAX_PASSAGES):
        lookouts.append(Lookout(f.identifier("name"), f.array("center", (2,))))
        f.done()
    names = [p.name for p in passages] + [k.name for k in lookouts]
    _distinct(doc, "lookouts", names, "names of passages and lookouts")
    return tuple(lookouts)


def _regions(doc: Fields, bounds: tuple[float, float, float, float]) -> tuple[Region, ...]:
    """The optional `regions`: named simple polygons inside the bounds, names unique."""
    regions = []
    for f in _entries(doc, "regions", MAX_REGIONS):
        polygon = _polygon(f, bounds)
        regions.append(Region(f.identifier("name"), polygon))
        f.done()
    _distinct(doc, "regions", [r.name for r in regions], "region names")
    return tuple(regions)


def _routes(doc: Fields, regions: tuple[Region, ...]) -> tuple[tuple[str, str], ...]:
    """`routes`: (from, to) pairs of region names (the same twice: within one region); default
    every ordered pair of different regions, or the one region to itself."""
    names = [r.name for r in regions]
    if "routes" not in doc.data:
        return tuple((a, b) for a in names for b in names if a != b or len(names) == 1)
    entries = doc.raw("routes")
    if not regions:
        raise doc.error("routes", "routes need `regions`")
    if not isinstance(entries, list) or not entries:
        raise doc.error("routes", "expected a non-empty list of [from, to] region names")
    routes = []
    for k, entry in enumerate(entries):
        if not (isinstance(entry, list) and len(entry) == 2 and all(e in names for e in entry)):
            raise doc.error(f"routes[{k}]", f"expected [from, to] with names from {names}, got {brief(entry)}")
        routes.append((entry[0], entry[1]))
    return tuple(routes)


def _has_room(scene: Scene, region: Region) -> bool:
    """Whether some grid cell inside the region leaves room for the larger agent."""
    inside = polygon_mask(scene.grid, region.vertices)
    return bool(np.any(inside & (scene.clearance >= max(scene.robot_radius, scene.human_radius))))


def _polygon(f: Fields, bounds: tuple[float, float, float, float]) -> np.ndarray:
    """A simple polygon with area whose vertices lie inside the bounds."""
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
    return polygon


def _obstacle(f: Fields, bounds: tuple[float, float, float, float]) -> Obstacle:
    polygon = _polygon(f, bounds)
    obstacle = Obstacle.solid(
        f.text("name"), f.text("kind", "furniture"), _color(f, "color", (0.35, 0.35, 0.35)), polygon
    )
    f.done()
    return obstacle


def _check_center(scene: Scene, center: np.ndarray, doc: Fields, key: str) -> None:
    """A passage's or lookout's centre lies in free space inside the world."""
    xmin, xmax, ymin, ymax = scene.bounds
    cx, cy = center
    if not (xmin < cx < xmax and ymin < cy < ymax):
        raise doc.error(f"{key}.center", "lies outside the world bounds")
    if scene.point_clearance(cx, cy) <= 0:
        raise doc.error(f"{key}.center", "lies inside an obstacle")


def _check_door(scene: Scene, door: Door, doc: Fields, key: str) -> None:
    """A passage's centre lies in free space inside the world, and its jambs inside it too."""
    _check_center(scene, door.center, doc, key)
    xmin, xmax, ymin, ymax = scene.bounds
    reach = min(
        min(hi - c, c - lo) / abs(d)
        for c, d, lo, hi in zip(door.center, door.wall_direction, (xmin, ymin), (xmax, ymax))
        if d != 0
    )  # how far the world reaches from door.center along the wall, the nearer way
    if door.width / 2 > reach:
        raise doc.error(
            f"{key}.width", f"the door ({door.width:g} m) is wider than its wall: both jambs must lie inside the world"
        )
