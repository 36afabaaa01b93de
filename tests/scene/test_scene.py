"""The doorway scene: grids, door, costmap, image, window transforms, shortest paths."""

import os

import numpy as np
import pytest

from smedirl.errors import InputError
from smedirl.scene import Grid, load_scene, path_field, shared_scene
from smedirl.scene.io import builtin_scene_path


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def test_door_admits_one_agent_not_two(scene):
    free = scene.free(scene.robot_radius)
    door_col = scene.grid.to_cell(np.array([0.0, 0.0]))[1]
    column = free[:, door_col]
    # cells in the door's column that a robot fits in: 4 cells (0.4 m) around y = 0
    ys = scene.grid.to_world(np.stack([np.nonzero(column)[0], np.full(column.sum(), door_col)], 1))[:, 1]
    assert len(ys) == 4 and np.all(np.abs(ys) < 0.2)
    assert scene.door.width < 2 * scene.robot_radius + 2 * scene.human_radius


def test_grid_round_trip_and_window():
    g = Grid(-3.0, -3.0, 0.1, 60, 60)
    p = np.array([[0.05, -2.95], [1.23, 0.47]])
    cells = g.to_cell(p)
    assert cells.tolist() == [[0, 30], [34, 42]]
    assert np.allclose(g.to_world(cells), [[0.05, -2.95], [1.25, 0.45]])


def test_window_is_centred_on_door(scene):
    w = scene.window
    assert w.shape == (60, 60)
    assert np.allclose(w.to_world(np.array([[30, 30]])), [[0.05, 0.05]])
    free_w = scene.window_view(scene.free(0.3))
    assert free_w.shape == (60, 60) and free_w[30, 30]
    # the wall splits the window: the wall's columns are blocked away from the door
    assert not free_w[5, 30] and not free_w[55, 30]


def test_costmap_and_image(scene):
    cost = scene.costmap
    assert cost.max() == 1.0 and cost.min() == 0.0
    wall_cell = scene.grid.to_cell(np.array([0.0, 2.0]))
    assert cost[tuple(wall_cell)] == 1.0
    img = scene.image
    shelf = scene.grid.to_cell(np.array([-0.35, 1.5]))
    floor = scene.grid.to_cell(np.array([-3.0, 3.0]))
    assert np.allclose(img[tuple(shelf)], [0.55, 0.35, 0.18])
    assert np.allclose(img[tuple(floor)], scene.floor_color)


def test_path_field_goes_through_the_door(scene):
    field = path_field(scene, 0.3, (2.5, 0.0))
    d = field.distance_at((-2.5, 0.0))
    assert 5.0 <= d <= 5.6
    # follow waypoints from the west room: they must reach the east room through the door
    x, y = -2.5, 1.5
    for _ in range(20):
        x, y = field.waypoint(x, y)
    assert (x, y) == (2.5, 0.0)
    assert path_field(scene, 0.3, (2.5, 0.0)) is field  # cached


def test_point_clearance(scene):
    assert scene.point_clearance(0.0, 0.0) == pytest.approx(0.5, abs=0.02)
    assert scene.point_clearance(0.0, 2.0) == 0.0
    assert scene.point_clearance(99.0, 0.0) < 0


def _write(tmp_path, text):
    p = tmp_path / "scene.yaml"
    p.write_text(text)
    return p


GOOD = """format: smedirl-scene
version: 1
name: box
resolution: 0.1
bounds: [0, 4, 0, 4]
robot_radius: 0.3
human_radius: 0.3
door: {center: [2, 2], width: 1.0, wall_direction: [0, 1]}
obstacles:
  - {name: block, kind: furniture, color: [0.5, 0.5, 0.5], polygon: [[0, 0], [1, 0], [1, 1]]}
"""


@pytest.mark.parametrize(
    "change, field",
    [
        (("resolution: 0.1", "resolution: -1"), "resolution"),
        (("bounds: [0, 4, 0, 4]", "bounds: [4, 0, 0, 4]"), "bounds"),
        (("version: 1", "version: 7"), "version"),
        (("robot_radius: 0.3", "robot_radius: fast"), "robot_radius"),
        (("[[0, 0], [1, 0], [1, 1]]", "[[0, 0], [1, 0]]"), "obstacles[0].polygon"),
        (("color: [0.5, 0.5, 0.5]", "color: [2, 0, 0]"), "obstacles[0].color"),
        (("door: {center: [2, 2]", "door: {center: [9, 9]"), "door.center"),
        (("name: box", "name: box\nwindoww: 3"), "windoww"),
        (("wall_direction: [0, 1]", "wall_direction: [0, 0]"), "door.wall_direction"),
        (("[[0, 0], [1, 0], [1, 1]]", "[[0, 0], [1, 1], [1, 0], [0, 1]]"), "obstacles[0].polygon"),  # bow-tie
        (("[[0, 0], [1, 0], [1, 1]]", "[[0, 0], [1, 0], [2, 0]]"), "obstacles[0].polygon"),  # no area
        (("[[0, 0], [1, 0], [1, 1]]", "[[0, 0], [1, 0], [1, 1], [0, 0]]"), "obstacles[0].polygon"),  # closed
        (("[[0, 0], [1, 0], [1, 1]]", "[[0, 0], [9, 0], [1, 1]]"), "obstacles[0].polygon"),  # out of bounds
        (("[[0, 0], [1, 0], [1, 1]]", str([[i % 2, i] for i in range(300)])), "obstacles[0].polygon"),
        (("width: 1.0", "width: 5.0"), "door.width"),  # wider than its wall
        (("resolution: 0.1", "resolution: 0.0001"), "resolution"),  # 1.6e9 cells
        (("bounds: [0, 4, 0, 4]", "bounds: [0, 200, 0, 200]"), "bounds"),  # 1e8 cells of 2 cm
        (("bounds: [0, 4, 0, 4]", "bounds: [1e7, 10000004, 0, 4]"), "bounds"),  # beyond +-1e6 m
        (("resolution: 0.1", "resolution: " + "9" * 400), "resolution"),  # beyond float range
        (("name: box", "name: ../box"), "name"),
        (("name: box", "name: box\nwindow_cells: 100000"), "window_cells"),
    ],
)
def test_bad_scene_names_file_and_field(tmp_path, change, field):
    path = _write(tmp_path, GOOD.replace(*change))
    with pytest.raises(InputError) as err:
        load_scene(path)
    assert err.value.field == field and str(path) in str(err.value)


def test_malformed_yaml_names_the_line(tmp_path):
    path = _write(tmp_path, GOOD + "  - {name: [unclosed\n")
    with pytest.raises(InputError, match="malformed YAML at line"):
        load_scene(path)


def test_good_scene_loads(tmp_path):
    s = load_scene(_write(tmp_path, GOOD))
    assert s.name == "box" and s.grid.shape == (40, 40) and s.occupancy.sum() > 0


@pytest.mark.parametrize(
    "data, match",
    [
        (GOOD.encode() + b"\xff\xfe", "not UTF-8"),
        (bytes(range(256)), "not UTF-8"),
        (b"\x00" * 64, "NUL byte"),
        ((GOOD + "resolution: 0.2\n").encode(), "duplicate key 'resolution'"),
        (GOOD.replace("0.1", "9" * 5000, 1).encode(), "cannot be read"),
        (GOOD.replace("[0, 4, 0, 4]", "[" * 3000 + "]" * 3000).encode(), "malformed YAML"),
    ],
)
def test_unreadable_scene_file_is_one_error_naming_it(tmp_path, data, match):
    path = tmp_path / "scene.yaml"
    path.write_bytes(data)
    with pytest.raises(InputError, match=match) as err:
        load_scene(path)
    assert str(err.value).startswith(str(path)) and "\n" not in str(err.value)


def test_oversized_scene_file_is_refused_unread(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_bytes(GOOD.encode() + b"#" * (5 * 2**20))
    with pytest.raises(InputError, match="larger than 4 MiB"):
        load_scene(path)


def test_polygon_rasteriser_matches_the_point_test(rng):
    from smedirl.scene.model import points_in_polygon, polygon_mask

    for _ in range(50):
        g = Grid(rng.uniform(-3, 0), rng.uniform(-3, 0), 0.1, int(rng.integers(1, 40)), int(rng.integers(1, 40)))
        v = np.round(rng.uniform(-4, 4, (int(rng.integers(3, 9)), 2)) * 2) / 2  # on cell edges too
        expected = points_in_polygon(g.cell_centers().reshape(-1, 2), v).reshape(g.shape)
        assert np.array_equal(polygon_mask(g, v), expected)


def test_reachable_agrees_with_path_fields(scene, rng):
    from smedirl.scene import reachable

    for _ in range(30):
        a, b = rng.uniform([-5, -4], [5, 4], (2, 2))
        assert reachable(scene, 0.3, a, b) == np.isfinite(path_field(scene, 0.3, b).distance_at(a))


def test_path_field_cache_is_bounded(scene, monkeypatch):
    import smedirl.scene.paths as paths

    monkeypatch.setattr(paths, "PATH_CACHE_CELLS", 3 * scene.grid.rows * scene.grid.cols)
    fields = [path_field(scene, 0.3, (2.0 + 0.1 * k, 0.0)) for k in range(6)]
    cached = [key for key in scene.cache if key[0] == "path"]
    assert len(cached) == 3 and path_field(scene, 0.3, (2.5, 0.0)) is fields[-1]


def test_a_shared_scene_is_loaded_once_per_process_until_its_file_changes(tmp_path):
    assert shared_scene("doorway") is shared_scene(builtin_scene_path("doorway"))
    path = tmp_path / "mine.yaml"
    path.write_text(builtin_scene_path("doorway").read_text())
    first = shared_scene(path)
    assert shared_scene(path) is first
    path.write_text(path.read_text().replace("robot_radius: 0.3", "robot_radius: 0.25"))
    os.utime(path, ns=(1, 1))  # a new stamp even within the clock's resolution
    again = shared_scene(path)
    assert again is not first and again.robot_radius == 0.25 and first.robot_radius == 0.3
