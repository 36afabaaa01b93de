"""Passages, regions and routes: the shipped scenes and the scene file's new fields."""

import numpy as np
import pytest

from smedirl.episodes import load_suite
from smedirl.errors import InputError
from smedirl.scene import load_scene

SHIPPED = ["doorway", "hallway", "corner", "junction"]

ROOMS = """format: smedirl-scene
version: 1
name: rooms
resolution: 0.1
bounds: [0, 8, 0, 4]
robot_radius: 0.3
human_radius: 0.3
passages:
  - {name: gap, center: [4, 2], width: 1.0, wall_direction: [0, 1]}
regions:
  - {name: west, polygon: [[0.5, 0.5], [3, 0.5], [3, 3.5], [0.5, 3.5]]}
  - {name: east, polygon: [[5, 0.5], [7.5, 0.5], [7.5, 3.5], [5, 3.5]]}
obstacles:
  - {name: south, kind: wall, polygon: [[3.8, 0], [4.2, 0], [4.2, 1.5], [3.8, 1.5]]}
  - {name: north, kind: wall, polygon: [[3.8, 2.5], [4.2, 2.5], [4.2, 4], [3.8, 4]]}
"""


def _write(tmp_path, text):
    p = tmp_path / "scene.yaml"
    p.write_text(text)
    return p


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_scene_and_its_suites_load(name):
    scene = load_scene(name)
    assert scene.passages and scene.point_clearance(*scene.door.center) > 0
    regions = {r.name: r for r in scene.regions}
    for suite in ("train", "val", "test"):
        episodes = load_suite(suite, scene)
        assert len(episodes) == {"train": 7, "val": 10, "test": 13}[suite]
        for ep in episodes:
            if not regions:  # the doorway: both sides of its door
                assert scene.door.side(ep.robot_start) != scene.door.side(ep.robot_goal)
                continue
            route = [(a, b) for a, b in scene.routes if regions[a].contains(ep.robot_start[None])[0]]
            assert any(regions[b].contains(ep.robot_goal[None])[0] for _, b in route)
            assert any(regions[b].contains(ep.humans[0].start[None])[0] for _, b in route)


def test_regions_routes_and_passages_load(tmp_path):
    scene = load_scene(_write(tmp_path, ROOMS))
    assert [p.name for p in scene.passages] == ["gap"] and scene.door.width == 1.0
    assert scene.routes == (("west", "east"), ("east", "west"))
    assert scene.regions[0].contains(np.array([[1.0, 1.0], [5.0, 1.0]])).tolist() == [True, False]
    one_way = load_scene(_write(tmp_path, ROOMS + "routes: [[west, east]]\n"))
    assert one_way.routes == (("west", "east"),)


def test_lookouts_alone_give_the_windows_of_a_scene_without_passages(tmp_path):
    text = ROOMS.replace("passages:\n  - {name: gap, center: [4, 2], width: 1.0, wall_direction: [0, 1]}\n", "")
    scene = load_scene(_write(tmp_path, text + "lookouts: [{name: hall, center: [2, 2]}]\n"))
    assert scene.passages == () and [k.name for k in scene.lookouts] == ["hall"]
    assert len(scene.windows) == 1 and scene.window_at(np.array([2.0, 2.0])) == scene.windows[0]


def test_a_scene_without_passages_has_no_door(tmp_path):
    text = ROOMS.replace("passages:\n  - {name: gap, center: [4, 2], width: 1.0, wall_direction: [0, 1]}\n", "")
    scene = load_scene(_write(tmp_path, text))
    assert scene.passages == ()
    with pytest.raises(InputError, match="declares no passage") as err:
        print(scene.door)
    assert err.value.field == "passages"


@pytest.mark.parametrize(
    "change, field",
    [
        (("passages:", "door: {center: [4, 2], width: 1.0, wall_direction: [0, 1]}\npassages:"), "passages"),
        (("center: [4, 2]", "center: [4, 0.5]"), "passages[0].center"),  # inside the wall
        (("name: gap", "name: ../gap"), "passages[0].name"),
        (("[[5, 0.5], [7.5, 0.5]", "[[5, 0.5], [9.5, 0.5]"), "regions[1].polygon"),  # off the world
        (("name: east", "name: west"), "regions"),  # names repeat
        (("[[5, 0.5], [7.5, 0.5], [7.5, 3.5], [5, 3.5]]", "[[3.8, 0.2], [4.2, 0.2], [4.2, 1.2], [3.8, 1.2]]"),
         "regions[1].polygon"),  # inside a wall: no room for an agent
        (("regions:", "routes: [[west, nowhere]]\nregions:"), "routes[0]"),
        (("regions:", "routes: west\nregions:"), "routes"),
        (("  - {name: west", "  - {nam: west"), "regions[0].name"),
        (("regions:", "lookouts: [{name: hall, center: [4, 0.5]}]\nregions:"), "lookouts[0].center"),  # in a wall
        (("regions:", "lookouts: [{name: hall, center: [9, 2]}]\nregions:"), "lookouts[0].center"),  # off the world
        (("regions:", "lookouts: [{name: gap, center: [2, 2]}]\nregions:"), "lookouts"),  # a passage's name
        (("regions:", "lookouts: [{name: hall}]\nregions:"), "lookouts[0].center"),
        (("regions:", "lookouts: {name: hall}\nregions:"), "lookouts"),
    ],
)  # fmt: skip
def test_bad_regions_and_passages_name_file_and_field(tmp_path, change, field):
    path = _write(tmp_path, ROOMS.replace(*change))
    with pytest.raises(InputError) as err:
        load_scene(path)
    assert err.value.field == field and str(path) in str(err.value)
