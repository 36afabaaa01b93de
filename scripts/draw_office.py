"""Draw the shipped `office` scene: a ROS map_server map (yaml + pgm) of a 20 m x 15 m floor and
the scene file that names its doors and rooms.

A 1.5 m corridor runs east-west through the floor; four rooms open south of it and three north
of it, each through a 1.0 m door; desks and cabinets stand in some rooms. Run from the
repository root:

    .venv/bin/python scripts/draw_office.py   # writes src/smedirl/data/scenes/office{.yaml,_map.yaml,_map.pgm}
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from PIL import Image

SCENES = Path(__file__).resolve().parent.parent / "src" / "smedirl" / "data" / "scenes"
RESOLUTION = 0.05  # m per pixel
WIDTH, HEIGHT = 20.0, 15.0  # m
WALL = 0.2  # m
CORRIDOR = (6.5, 8.0)  # y extent, m
SOUTH_SPLITS, NORTH_SPLITS = (5.0, 10.0, 15.0), (7.0, 13.0)  # x of the walls between rooms
DOOR = 1.0  # m
FURNITURE = [  # (xmin, xmax, ymin, ymax) m: desks and cabinets
    (1.0, 2.4, 2.0, 2.7),
    (6.0, 7.6, 1.0, 1.6),
    (11.5, 12.2, 3.0, 4.6),
    (16.2, 18.0, 2.2, 2.9),
    (1.2, 2.0, 11.0, 12.6),
    (9.2, 10.8, 12.4, 13.1),
    (15.0, 16.4, 10.6, 11.3),
]


def rooms() -> list[dict]:
    """Every room: its name, interior (xmin, xmax, ymin, ymax) and its door's centre."""
    out = []
    for side, splits, (y0, y1), door_y in (
        ("south", SOUTH_SPLITS, (WALL, CORRIDOR[0] - WALL), CORRIDOR[0] - WALL / 2),
        ("north", NORTH_SPLITS, (CORRIDOR[1] + WALL, HEIGHT - WALL), CORRIDOR[1] + WALL / 2),
    ):
        edges = [0.0, *splits, WIDTH]
        for k, (a, b) in enumerate(zip(edges, edges[1:])):
            x0, x1 = a + (WALL if k == 0 else WALL / 2), b - (WALL if k == len(edges) - 2 else WALL / 2)
            out.append({"name": f"{side}{k + 1}", "box": (x0, x1, y0, y1), "door": ((x0 + x1) / 2, door_y)})
    return out


def occupancy() -> np.ndarray:
    """[rows, cols] bool, rows growing with y: everything solid except rooms, doors and the corridor."""
    ys, xs = (
        np.arange(n) * RESOLUTION + RESOLUTION / 2 for n in (round(HEIGHT / RESOLUTION), round(WIDTH / RESOLUTION))
    )
    gx, gy = np.meshgrid(xs, ys)

    def inside(x0, x1, y0, y1):
        return (gx >= x0) & (gx < x1) & (gy >= y0) & (gy < y1)

    free = inside(WALL, WIDTH - WALL, *CORRIDOR)
    for room in rooms():
        free |= inside(*room["box"])
        dx, dy = room["door"]
        free |= inside(dx - DOOR / 2, dx + DOOR / 2, dy - WALL, dy + WALL)
    for box in FURNITURE:
        free &= ~inside(*box)
    return ~free


def far_half(room: dict) -> list[list[float]]:
    """The half of a room away from its door, 0.5 m in from its walls: where episodes start and
    end, so that an agent standing at its goal never blocks the door."""
    x0, x1, y0, y1 = room["box"]
    if room["name"].startswith("south"):
        y0, y1 = y0 + 0.5, (y0 + y1) / 2
    else:
        y0, y1 = (y0 + y1) / 2, y1 - 0.5
    x0, x1 = x0 + 0.5, x1 - 0.5
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def main() -> None:
    """Write the map image, its map_server yaml and the scene file."""
    pixels = np.where(occupancy(), 0, 254).astype(np.uint8)[::-1]  # top row first
    Image.fromarray(pixels).save(SCENES / "office_map.pgm")
    map_doc = {
        "image": "office_map.pgm",
        "resolution": RESOLUTION,
        "origin": [0.0, 0.0, 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
        "mode": "trinary",
    }
    (SCENES / "office_map.yaml").write_text(yaml.safe_dump(map_doc, sort_keys=False))
    scene = {
        "format": "smedirl-scene",
        "version": 1,
        "name": "office",
        "resolution": 0.1,
        "robot_radius": 0.3,
        "human_radius": 0.3,
        "ros_map": "office_map.yaml",
        "passages": [
            {
                "name": f"{r['name']}_door",
                "center": [round(v, 3) for v in r["door"]],
                "width": DOOR,
                "wall_direction": [1.0, 0.0],
            }
            for r in rooms()
        ],
        "regions": [{"name": r["name"], "polygon": [[round(v, 3) for v in p] for p in far_half(r)]} for r in rooms()],
    }
    header = (
        "# An office floor, 20 m x 15 m: a 1.5 m corridor, four rooms south of it and three north, each\n"
        "# with a 1.0 m door. The map is a plain ROS map_server map (office_map.yaml + .pgm); this file\n"
        "# adds its doors (passages) and the rooms' far halves (regions). Drawn by scripts/draw_office.py.\n"
    )
    (SCENES / "office.yaml").write_text(
        header + yaml.safe_dump(scene, sort_keys=False, default_flow_style=None, width=120)
    )
    print(f"wrote {SCENES}/office.yaml, office_map.yaml and office_map.pgm")


if __name__ == "__main__":
    main()
