"""Hostile scene files (structure, numbers, polygons, bytes) and ROS maps: one error or a valid scene."""

from __future__ import annotations

import io
from fractions import Fraction

import numpy as np
import pytest
import yaml
from fuzzkit import assert_one_error, byte_mutations, fuzz, junk, numbers, only_touching
from hypothesis import event, given
from hypothesis import strategies as st
from PIL import Image

from smedirl.errors import InputError
from smedirl.fields import is_identifier
from smedirl.scene import load_scene
from smedirl.scene.model import (
    FINE_RESOLUTION,
    MAX_COORDINATE,
    MAX_FINE_CELLS,
    MAX_GRID_CELLS,
    MAX_POLYGON_VERTICES,
    MAX_SCENE_VERTICES,
    Scene,
    polygon_problem,
    signed_area,
)

BASE = {
    "format": "smedirl-scene",
    "version": 1,
    "name": "fuzz",
    "resolution": 0.1,
    "bounds": [0, 6, 0, 5],
    "robot_radius": 0.3,
    "human_radius": 0.3,
    "door": {"center": [3, 2.5], "width": 1.0, "wall_direction": [0, 1]},
    "obstacles": [{"name": "wall", "kind": "wall", "polygon": [[2.8, 0], [3.2, 0], [3.2, 2], [2.8, 2]]}],
}
coordinate = st.one_of(st.integers(-1, 7), st.floats(-1, 7, allow_nan=False), st.sampled_from([0.5, 2.5, 1e7]))
polygon = st.one_of(
    st.lists(st.lists(coordinate, min_size=2, max_size=2), max_size=8),  # bow-ties, slivers, out of bounds
    st.lists(st.lists(junk, min_size=1, max_size=3), max_size=4),
    st.builds(
        lambda n: [[1 + float(np.cos(a)), 1 + float(np.sin(a))] for a in np.linspace(0, 6.28, n)], st.integers(3, 400)
    ),
    junk,
)
obstacle = st.fixed_dictionaries(
    {"name": st.one_of(st.just("o"), junk), "polygon": polygon},
    optional={"kind": st.sampled_from(["wall", "furniture"]), "color": st.one_of(st.just([0.5, 0.5, 0.5]), junk)},
)
FIELDS = {
    "resolution": st.one_of(numbers, st.sampled_from([0.05, 0.1, 0.2]), junk),
    "bounds": st.one_of(st.lists(numbers, min_size=4, max_size=4), st.just([-1, 7, -0.5, 6]), junk),
    "name": st.one_of(st.text(max_size=70), st.from_regex(r"[a-z0-9][a-z0-9_.-]{0,70}", fullmatch=True), junk),
    "robot_radius": st.one_of(numbers, st.floats(0.05, 1.0), junk),
    "window_cells": st.one_of(st.integers(-5, 400), junk),
    "door": st.one_of(
        st.fixed_dictionaries(
            {
                "center": st.lists(st.one_of(st.floats(0, 6), numbers), min_size=2, max_size=2),
                "width": st.one_of(st.floats(0.1, 8), numbers),
                "wall_direction": st.lists(st.one_of(st.floats(-1, 1), numbers), min_size=2, max_size=2),
            }
        ),
        junk,
    ),
    "obstacles": st.one_of(st.lists(obstacle, max_size=4), junk),
    "version": st.one_of(st.just(1), junk),
    "extra": junk,
}


@st.composite
def scene_docs(draw) -> dict:
    """The base scene with some fields replaced by hostile values or removed."""
    doc = dict(BASE)
    keys = sorted(FIELDS) + ["bounds", "door", "obstacles"] * 3  # mostly the geometry
    for key in draw(st.lists(st.sampled_from(keys), max_size=3, unique=True)):
        if draw(st.integers(0, 5)) == 0 and key in doc:
            del doc[key]
        else:
            doc[key] = draw(FIELDS[key])
    return doc


def check_valid(scene: Scene) -> None:
    """What an accepted scene promises."""
    xmin, xmax, ymin, ymax = scene.bounds
    assert xmin < xmax and ymin < ymax and max(map(abs, scene.bounds)) <= MAX_COORDINATE
    assert scene.grid.rows * scene.grid.cols <= MAX_GRID_CELLS
    assert ((xmax - xmin) / FINE_RESOLUTION) * ((ymax - ymin) / FINE_RESOLUTION) <= MAX_FINE_CELLS * 1.01
    assert is_identifier(scene.name) and scene.robot_radius > 0 and 8 <= scene.window_cells <= 256
    assert sum(len(o.vertices) for o in scene.obstacles) <= MAX_SCENE_VERTICES
    for o in scene.obstacles:
        v = o.vertices
        assert (v[:, 0] >= xmin).all() and (v[:, 0] <= xmax).all() and (v[:, 1] >= ymin).all()
        assert (v[:, 1] <= ymax).all()
        if scene.raster is None:  # drawn polygons (a map's contours may run clockwise: rooms)
            assert 3 <= len(v) <= MAX_POLYGON_VERTICES and polygon_problem(v) is None and signed_area(v) > 0
    for door in scene.passages:
        for jamb in (
            door.center + door.width / 2 * door.wall_direction,
            door.center - door.width / 2 * door.wall_direction,
        ):
            assert xmin - 1e-9 <= jamb[0] <= xmax + 1e-9 and ymin - 1e-9 <= jamb[1] <= ymax + 1e-9
        assert scene.point_clearance(*door.center) > 0
    for region in scene.regions:
        assert polygon_problem(region.vertices) is None and region.name in {n for route in scene.routes for n in route}
    assert scene.occupancy.shape == scene.grid.shape


def load_or_error(path, *sources):
    """load_scene(path): a valid scene, or one InputError naming one of `sources` (default: path)."""
    try:
        scene = load_scene(path)
    except InputError as err:
        assert_one_error(err, *(sources or (path,)))
        event(f"rejected: {err.field}")
        return None
    check_valid(scene)
    event("accepted")
    return scene


@fuzz(200)
@given(doc=scene_docs())
def test_structured_scene(tmp_path, doc):
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(doc))
    with only_touching(tmp_path):
        load_or_error(path)


@fuzz(150)
@given(data=byte_mutations(yaml.safe_dump(BASE, default_flow_style=None).encode()))
def test_mutated_scene_bytes(tmp_path, data):
    path = tmp_path / "scene.yaml"
    path.write_bytes(data)
    with only_touching(tmp_path):
        load_or_error(path)


def test_a_bow_tie_or_a_duplicate_key_is_never_accepted(tmp_path):
    doc = dict(BASE, obstacles=[{"name": "bow", "polygon": [[1, 1], [2, 2], [2, 1], [1, 2]]}])
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(InputError, match="not simple"):
        load_scene(path)
    path.write_text(yaml.safe_dump(BASE) + "resolution: 0.2\n")
    with pytest.raises(InputError, match="duplicate key"):
        load_scene(path)


half = st.integers(-1, 13).map(lambda k: k / 2)  # exact in binary: the oracle below is exact too


def _meet(p, q, r, s) -> bool:
    """Whether segments p-q and r-s share a point, in exact rational arithmetic (Fraction)."""
    p, q, r, s = ([Fraction(c) for c in v] for v in (p, q, r, s))
    d1, d2 = (q[0] - p[0], q[1] - p[1]), (s[0] - r[0], s[1] - r[1])
    denom = d1[0] * d2[1] - d1[1] * d2[0]
    w = (r[0] - p[0], r[1] - p[1])
    if denom != 0:  # not parallel: solve p + t d1 = r + u d2
        t = (w[0] * d2[1] - w[1] * d2[0]) / denom
        u = (w[0] * d1[1] - w[1] * d1[0]) / denom
        return 0 <= t <= 1 and 0 <= u <= 1
    if w[0] * d1[1] - w[1] * d1[0] != 0:
        return False  # parallel, on different lines
    along = (lambda v: v[0]) if d1[0] != 0 or d2[0] != 0 else (lambda v: v[1])
    lo1, hi1 = sorted((along(p), along(q)))
    lo2, hi2 = sorted((along(r), along(s)))
    return max(lo1, lo2) <= min(hi1, hi2)


def oracle_simple(v: list) -> bool:
    """A ring is simple when neighbouring edges share only their common vertex and others
    share nothing (repeated vertices and zero area included)."""
    n = len(v)
    edges = [(v[k], v[(k + 1) % n]) for k in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                a, b = edges[i] if j == i + 1 else edges[j]
                c = edges[j][1] if j == i + 1 else edges[i][1]  # the far end of the other edge
                if a == b or b == c or (_meet(a, b, b, c) and _collinear_back(a, b, c)):
                    return False
            elif _meet(*edges[i], *edges[j]):
                return False
    area = sum(
        Fraction(v[k][0]) * Fraction(v[(k + 1) % n][1]) - Fraction(v[(k + 1) % n][0]) * Fraction(v[k][1])
        for k in range(n)
    )
    return area != 0


def _collinear_back(a, b, c) -> bool:
    """a -> b -> c turns back on itself (c on the ray from b through a)."""
    u = (Fraction(a[0]) - Fraction(b[0]), Fraction(a[1]) - Fraction(b[1]))
    w = (Fraction(c[0]) - Fraction(b[0]), Fraction(c[1]) - Fraction(b[1]))
    return u[0] * w[1] - u[1] * w[0] == 0 and u[0] * w[0] + u[1] * w[1] > 0


def _star(points: list) -> list:
    """The points in angular order about their mean: mostly a simple (star-shaped) ring."""
    cx, cy = (sum(p[i] for p in points) / len(points) for i in (0, 1))
    return sorted(points, key=lambda p: np.arctan2(p[1] - cy, p[0] - cx))


rings = st.lists(st.tuples(half, half.filter(lambda y: y <= 6.5)), min_size=3, max_size=7)


@fuzz(300)
@given(vertices=st.one_of(rings, rings.map(_star)))
def test_polygons_are_accepted_exactly_when_simple_and_inside(tmp_path, vertices):
    doc = dict(BASE, door={"center": [6.75, 5.75], "width": 0.2, "wall_direction": [0, 1]}, bounds=[0, 7, 0, 6])
    doc["obstacles"] = [{"name": "p", "polygon": [list(v) for v in vertices]}]
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(doc))
    inside = all(0 <= x <= 7 and 0 <= y <= 6 for x, y in vertices)
    expected = inside and oracle_simple(vertices)
    scene = load_or_error(path)
    if scene is None and expected:  # the door may only be blocked by the polygon itself
        assert not polygon_clear_of_door(vertices), vertices
    assert scene is None or expected, vertices


def polygon_clear_of_door(vertices) -> bool:
    """Whether the test's door centre (6.75, 5.75) is far from the polygon (>= 0.25 m off its box)."""
    return max(x for x, _ in vertices) < 6.5 or max(y for _, y in vertices) < 5.5


MAP = {"image": "map.pgm", "resolution": 0.1, "origin": [0.0, 0.0, 0.0], "occupied_thresh": 0.65, "free_thresh": 0.2}
MAP_FIELDS = {
    "resolution": st.one_of(numbers, junk),
    "origin": st.one_of(st.lists(numbers, min_size=3, max_size=3), junk),
    "negate": st.one_of(st.integers(-1, 2), junk),
    "occupied_thresh": st.one_of(numbers, junk),
    "image": st.one_of(st.sampled_from(["map.pgm", ".", "../../nothere.pgm", "map.yaml"]), junk),
    "mode": st.one_of(st.just("trinary"), junk),
}


def _pgm(occupied: np.ndarray) -> bytes:
    buffer = io.BytesIO()
    Image.fromarray(np.where(occupied, 0, 254).astype(np.uint8)).save(buffer, format="PPM")
    return buffer.getvalue()


@st.composite
def map_images(draw) -> bytes:
    """A valid small map, its bytes mutated, a bomb header, or noise."""
    occupied = np.zeros((50, 60), bool)
    occupied[:, 28:32] = True
    occupied[22:28, 28:32] = False  # the door
    good = _pgm(occupied)
    return draw(
        st.one_of(
            st.just(good),
            byte_mutations(good),
            st.builds(
                lambda w, h: f"P5\n{w} {h}\n255\n".encode() + b"\0" * 64, st.integers(1, 10**6), st.integers(1, 10**6)
            ),
            st.binary(max_size=200),
        )
    )


@fuzz(120)
@given(
    fields=st.dictionaries(st.sampled_from(sorted(MAP_FIELDS)), st.none(), max_size=3),
    image=map_images(),
    data=st.data(),
)
def test_ros_map(tmp_path, fields, image, data):
    doc = dict(MAP)
    for key in fields:
        doc[key] = data.draw(MAP_FIELDS[key])
    (tmp_path / "map.yaml").write_text(yaml.safe_dump(doc))
    (tmp_path / "map.pgm").write_bytes(image)
    scene_doc = {k: v for k, v in BASE.items() if k not in ("bounds", "obstacles")} | {"ros_map": "map.yaml"}
    (tmp_path / "scene.yaml").write_text(yaml.safe_dump(scene_doc))
    with only_touching(tmp_path):
        load_or_error(tmp_path / "scene.yaml", tmp_path / "scene.yaml", tmp_path / "map.yaml")
