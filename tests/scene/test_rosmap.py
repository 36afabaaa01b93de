"""ROS map_server maps as scenes: the doorway scene rasterised to yaml + PGM loads back as itself."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml
from PIL import Image

from smedirl.errors import InputError
from smedirl.scene import load_scene
from smedirl.sim.rvo import AgentParams, RVOWorld

SCENE_DOC = {
    "format": "smedirl-scene",
    "version": 1,
    "name": "doorway-ros",
    "resolution": 0.1,
    "robot_radius": 0.3,
    "human_radius": 0.3,
    "door": {"center": [0.0, 0.0], "width": 1.0, "wall_direction": [0.0, 1.0]},
    "ros_map": "map.yaml",
}
MAP_DOC = {"image": "map.pgm", "origin": [-5.0, -4.0, 0.0], "negate": 0, "occupied_thresh": 0.65, "free_thresh": 0.196}


@pytest.fixture(scope="module")
def doorway():
    """The shipped polygon scene."""
    return load_scene("doorway")


def write_map(
    folder: Path, scene, resolution: float, negate: int = 0, rgb: bool = False, overrides: dict | None = None
) -> Path:
    """Write `scene`'s occupancy at `resolution` as a map_server map and a scene file using it."""
    occupied = dataclasses.replace(scene, resolution=resolution).occupancy  # rows grow with y
    occupied_value, free_value = (254, 0) if negate else (0, 254)
    pixels = np.where(occupied, occupied_value, free_value).astype(np.uint8)[::-1]  # top row first
    Image.fromarray(pixels).save(folder / "map.pgm")
    map_doc = {**MAP_DOC, "resolution": resolution, "negate": negate, **(overrides or {})}
    (folder / "map.yaml").write_text(yaml.safe_dump(map_doc))
    scene_doc = dict(SCENE_DOC)
    if rgb:
        image = np.round(scene.image[::-1] * 255).astype(np.uint8)
        Image.fromarray(image).save(folder / "top.png")
        scene_doc["rgb_image"] = "top.png"
    path = folder / "scene.yaml"
    path.write_text(yaml.safe_dump(scene_doc))
    return path


def drive(scene, start, velocity, steps: int = 50) -> np.ndarray:
    """Positions [steps, 2] of one ORCA agent pushed at constant preferred velocity."""
    world = RVOWorld(0.1, [o.vertices for o in scene.obstacles])
    agent = world.add_agent(start, AgentParams(radius=0.3, max_speed=1.3))
    positions = []
    for _ in range(steps):
        world.set_pref_velocity(agent, *velocity)
        world.step()
        positions.append(world.state(agent)[:2])
    return np.array(positions)


@pytest.mark.parametrize("resolution", [0.05, 0.1])
def test_ros_map_matches_polygon_scene(tmp_path, doorway, resolution):
    path = write_map(tmp_path, doorway, resolution)
    assert (tmp_path / "map.pgm").read_bytes()[:2] == b"P5"
    scene = load_scene(path)
    assert scene.bounds == pytest.approx(doorway.bounds)
    assert scene.occupancy.shape == doorway.occupancy.shape
    assert np.mean(scene.occupancy == doorway.occupancy) >= 0.97
    centers = scene.grid.cell_centers()
    door = (np.abs(centers[..., 0]) < 0.2) & (np.abs(centers[..., 1]) < 0.45)
    assert door.sum() >= 8 and not scene.occupancy[door].any()
    assert scene.point_clearance(0.0, 0.0) == pytest.approx(0.5, abs=resolution)


def test_contours_have_occupied_on_their_left(tmp_path, doorway):
    scene = load_scene(write_map(tmp_path, doorway, 0.05))
    assert len(scene.obstacles) >= 2  # the enclosing boundary and the free-standing furniture
    grid, occupied = scene.raster
    checked = 0
    for obstacle in scene.obstacles:
        v = obstacle.vertices
        for a, b in zip(v, np.roll(v, -1, axis=0)):
            d = b - a
            if min(abs(d[0]), abs(d[1])) > 1e-9:
                continue  # diagonal corner cuts run through a single cell: no side to read
            left = (a + b) / 2 + 0.25 * grid.resolution * np.array([-d[1], d[0]]) / np.linalg.norm(d)
            i, j = grid.to_cell(left)
            inside = 0 <= i < grid.rows and 0 <= j < grid.cols
            assert not inside or occupied[i, j], f"{obstacle.name}: free on the left of {a}->{b}"
            checked += 1
    assert checked > 20


def test_rvo_agents_stay_out_of_contour_walls(tmp_path, doorway):
    scene = load_scene(write_map(tmp_path, doorway, 0.05))
    # at the wall north of the door (part of the enclosing loop), from the west room
    east = drive(scene, (-1.0, 3.0), (1.0, 0.0))
    assert east[:, 0].max() < -0.2 - 0.3 + 0.05
    assert east[-1, 0] > -0.7  # it did walk up to the wall
    # at the free-standing table (its own loop), from above
    south = drive(scene, (-1.9, -0.4), (0.0, -1.0))
    assert south[:, 1].min() > -1.1 + 0.3 - 0.05
    assert south[-1, 1] < -0.7


def test_rgb_image_is_used_the_right_way_up(tmp_path, doorway):
    scene = load_scene(write_map(tmp_path, doorway, 0.05, rgb=True))
    assert not np.allclose(doorway.image, doorway.image[::-1])  # the check below can tell
    assert scene.image.shape == doorway.image.shape
    np.testing.assert_allclose(scene.image, doorway.image, atol=1.01 / 255)


def test_negate_reads_inverted_pixels(tmp_path, doorway):
    plain = load_scene(write_map(tmp_path, doorway, 0.1)).occupancy
    negated = load_scene(write_map(tmp_path, doorway, 0.1, negate=1)).occupancy
    np.testing.assert_array_equal(negated, plain)
    assert 0.05 < plain.mean() < 0.5


def test_a_rotated_map_turns_about_its_origin(tmp_path, doorway):
    """yaw = 90 degrees: a map point p lands at origin + R(yaw) (p - origin)."""
    write_map(tmp_path, doorway, 0.1, overrides={"origin": [-5.0, -4.0, np.pi / 2]})
    scene = load_scene(tmp_path / "map.yaml")
    origin = np.array([-5.0, -4.0])
    assert scene.bounds == pytest.approx((-13.0, -5.0, -4.0, 6.0))

    def turned(p):
        d = np.asarray(p) - origin
        return origin + [-d[1], d[0]]

    for p in ([0.0, 0.0], [-2.5, 1.5], [3.0, -2.0]):  # the door's centre and two room points: free
        assert scene.point_clearance(*turned(p)) == pytest.approx(doorway.point_clearance(*p), abs=0.1)
    for p in ([0.0, 2.0], [0.0, -2.0]):  # inside the wall
        assert scene.point_clearance(*turned(p)) == 0.0


@pytest.mark.parametrize("mode", ["scale", "raw"])
def test_scale_and_raw_modes_read_the_same_walls(tmp_path, doorway, mode):
    plain = load_scene(write_map(tmp_path, doorway, 0.1)).occupancy
    path = write_map(tmp_path, doorway, 0.1, overrides={"mode": mode})
    if mode == "raw":  # occupancy in percent: 0 free, 100 occupied
        pixels = np.asarray(Image.open(tmp_path / "map.pgm"))
        Image.fromarray(np.where(pixels == 0, 100, 0).astype(np.uint8)).save(tmp_path / "map.pgm")
    np.testing.assert_array_equal(load_scene(path).occupancy, plain)


def test_a_plain_map_server_yaml_is_a_scene(tmp_path, doorway):
    write_map(tmp_path, doorway, 0.1)
    scene = load_scene(tmp_path / "map.yaml")
    assert scene.name == "map" and scene.passages == () and scene.regions == ()
    assert scene.robot_radius == 0.3 and scene.bounds == pytest.approx(doorway.bounds)
    assert np.mean(scene.occupancy == doorway.occupancy) >= 0.97


def test_unknown_pixels_block(tmp_path, doorway):
    path = write_map(tmp_path, doorway, 0.1)
    pixels = np.asarray(Image.open(tmp_path / "map.pgm")).copy()
    pixels[:10, :10] = 205  # map_server's "unknown" grey, in the top-left corner
    Image.fromarray(pixels).save(tmp_path / "map.pgm")
    scene = load_scene(path)
    assert scene.occupancy[-10:, :10].all()


@pytest.mark.parametrize(
    "change, field",
    [
        ({"occupied_thresh": 1.5}, "occupied_thresh"),
        ({"free_thresh": -0.1}, "free_thresh"),
        ({"free_thresh": 0.7}, "free_thresh"),
        ({"negate": 2}, "negate"),
        ({"resolution": 0}, "resolution"),
        ({"mode": "fancy"}, "mode"),
        ({"image": "nothere.pgm"}, "image"),
    ],
)
def test_bad_map_field_names_file_and_field(tmp_path, doorway, change, field):
    path = write_map(tmp_path, doorway, 0.1, overrides=change)
    with pytest.raises(InputError) as err:
        load_scene(path)
    assert err.value.source == str(tmp_path / "map.yaml")
    assert err.value.field == field
    assert "map.yaml" in str(err.value) and field in str(err.value)


def test_malformed_map_yaml_names_file(tmp_path, doorway):
    path = write_map(tmp_path, doorway, 0.1)
    (tmp_path / "map.yaml").write_text("image: map.pgm\nresolution: [0.1\n")
    with pytest.raises(InputError, match="map.yaml.*malformed YAML"):
        load_scene(path)


def test_missing_map_field_is_named(tmp_path, doorway):
    path = write_map(tmp_path, doorway, 0.1)
    doc = yaml.safe_load((tmp_path / "map.yaml").read_text())
    del doc["resolution"]
    (tmp_path / "map.yaml").write_text(yaml.safe_dump(doc))
    with pytest.raises(InputError, match="field 'resolution': missing"):
        load_scene(path)


def test_corrupt_map_image_names_yaml_and_image(tmp_path, doorway):
    path = write_map(tmp_path, doorway, 0.1)
    (tmp_path / "map.pgm").write_bytes(b"P5 not really a pgm")
    with pytest.raises(InputError) as err:
        load_scene(path)
    assert err.value.field == "image" and "map.pgm" in str(err.value)


def test_rgb_image_with_wrong_aspect_is_rejected(tmp_path, doorway):
    path = write_map(tmp_path, doorway, 0.1, rgb=True)
    Image.fromarray(np.zeros((50, 50, 3), np.uint8)).save(tmp_path / "top.png")
    with pytest.raises(InputError, match="top.png.*rgb_image.*aspect"):
        load_scene(path)


def _bomb_png(width: int, height: int) -> bytes:
    """A valid PNG header claiming width x height pixels, with a tiny (truncated) body."""
    import struct
    import zlib

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(b"\0" * 1000))
        + chunk(b"IEND", b"")
    )


@pytest.mark.parametrize(
    "image, match",
    [
        (b"P5\n100000 100000\n255\n" + b"\0" * 100, "more than 16777216 pixels"),  # header checked first
        (_bomb_png(60000, 60000), "more than 16777216 pixels"),  # a decompression bomb
        (_bomb_png(5000, 5000), "more than 16777216 pixels"),  # past the cap, below PIL's default
        (b"P5\n10 10\n65535\n" + b"\0" * 200, "expected an 8-bit image"),  # 16-bit: would be clipped
        (b"\x89PNG\r\n\x1a\n" + b"\xff" * 50, "not a readable PGM or PNG"),
    ],
)
def test_hostile_map_images_are_rejected_before_decoding(tmp_path, doorway, image, match):
    path = write_map(tmp_path, doorway, 0.1)
    (tmp_path / "map.pgm").write_bytes(image)
    with pytest.raises(InputError, match=match) as err:
        load_scene(path)
    assert err.value.field == "image" and "\n" not in str(err.value)


def test_map_with_too_many_contour_vertices_is_rejected(tmp_path, doorway):
    path = write_map(tmp_path, doorway, 0.1)
    noise = np.random.default_rng(0).uniform(size=(80, 100)) < 0.3
    Image.fromarray(np.where(noise, 0, 254).astype(np.uint8)).save(tmp_path / "map.pgm")
    with pytest.raises(InputError, match="more than 4096 vertices") as err:
        load_scene(path)
    assert err.value.field == "image"


def test_map_image_that_is_a_folder_is_named(tmp_path, doorway):
    path = write_map(tmp_path, doorway, 0.1, overrides={"image": "."})
    with pytest.raises(InputError, match="not a regular file") as err:
        load_scene(path)
    assert err.value.field == "image"
