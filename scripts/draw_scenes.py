"""Draw the shipped corridor scenes (hallway, corner, junction) as scene files.

Each scene is given by its free space, a union of axis-aligned rectangles, plus its passages,
its lookouts (the corridors' mouths, where the expert waits for the human to come out: each
gets an IRL window) and the regions episodes start and end in; the walls are the rest of the
world's bounds, cut into horizontal bands and merged into as few rectangles as the bands allow.
Run from the repository root:

    .venv/bin/python scripts/draw_scenes.py      # writes src/smedirl/data/scenes/{hallway,corner,junction}.yaml
"""

from __future__ import annotations

from pathlib import Path

import yaml

SCENES = Path(__file__).resolve().parent.parent / "src" / "smedirl" / "data" / "scenes"
WALL = [0.30, 0.30, 0.32]
Rect = tuple[float, float, float, float]  # xmin, xmax, ymin, ymax

HALLWAY = {
    "comment": "A 1.4 m corridor, 8 m long, between two rooms: two agents of radius 0.3 m pass only if both keep\n"
    "to their side. A 1.2 m x 0.8 m niche on its north side, 0.6 m east of its middle, leaves room to step aside.\n"
    "Episodes start and end at least 1.2 m inside a room.",
    "bounds": (-7.0, 7.0, -3.0, 3.0),
    "free": [(-6.8, -4.0, -2.8, 2.8), (4.0, 6.8, -2.8, 2.8), (-4.0, 4.0, -0.7, 0.7), (0.6, 1.8, 0.7, 1.5)],
    "passages": [{"name": "waist", "center": [0.0, 0.0], "width": 1.4, "wall_direction": [0.0, 1.0]}],
    "lookouts": [{"name": "west_mouth", "center": [-4.0, 0.0]}, {"name": "east_mouth", "center": [4.0, 0.0]}],
    "regions": {"west": (-6.6, -5.2, -2.6, 2.6), "east": (5.2, 6.6, -2.6, 2.6)},
}
CORNER = {
    "comment": "An L-shaped blind corner: a 1.2 m leg east from the west room turns north into a 1.2 m leg to the\n"
    "north room. Two agents cannot pass in a leg; the walls hide one from the other until the corner.",
    "bounds": (-6.0, 3.0, -3.0, 6.0),
    "free": [(-5.8, -3.0, -2.0, 2.0), (-3.0, 0.6, -0.6, 0.6), (-0.6, 0.6, 0.6, 3.0), (-2.5, 2.5, 3.0, 5.8)],
    "passages": [{"name": "corner", "center": [0.0, 0.0], "width": 1.697, "wall_direction": [0.7071, -0.7071]}],
    "lookouts": [{"name": "west_mouth", "center": [-3.0, 0.0]}, {"name": "north_mouth", "center": [0.0, 3.0]}],
    "regions": {"west": (-5.6, -4.2, -1.8, 1.8), "north": (-2.3, 2.3, 4.2, 5.6)},
}
JUNCTION = {
    "comment": "A T-intersection: a 1.4 m corridor from the west room to the east room, with a 1.4 m stem south\n"
    "from its middle to the south room. Episodes start and end at least 1.2 m inside a room.",
    "bounds": (-7.0, 7.0, -6.5, 3.0),
    "free": [
        (-6.8, -4.0, -2.3, 2.3),
        (4.0, 6.8, -2.3, 2.3),
        (-4.0, 4.0, -0.7, 0.7),
        (-0.7, 0.7, -3.5, -0.7),
        (-2.2, 2.2, -6.3, -3.5),
    ],
    "passages": [{"name": "junction", "center": [0.0, 0.0], "width": 1.4, "wall_direction": [0.0, 1.0]}],
    "lookouts": [
        {"name": "west_mouth", "center": [-4.0, 0.0]},
        {"name": "east_mouth", "center": [4.0, 0.0]},
        {"name": "south_mouth", "center": [0.0, -3.5]},
    ],
    "regions": {"west": (-6.6, -5.2, -2.1, 2.1), "east": (5.2, 6.6, -2.1, 2.1), "south": (-2.0, 2.0, -6.1, -4.7)},
}


def free_intervals(free: list[Rect], ya: float, yb: float) -> list[tuple[float, float]]:
    """The union of the x-extents of the free rectangles that span the band [ya, yb]."""
    spans = sorted((x0, x1) for x0, x1, y0, y1 in free if y0 <= ya and yb <= y1)
    merged: list[tuple[float, float]] = []
    for x0, x1 in spans:
        if merged and x0 <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(merged[-1][1], x1))
        else:
            merged.append((x0, x1))
    return merged


def wall_rectangles(bounds: Rect, free: list[Rect]) -> list[Rect]:
    """The bounds minus the free rectangles, as rectangles: one band between each pair of
    consecutive y edges, solid intervals merged with the band below where they match."""
    xmin, xmax, ymin, ymax = bounds
    ys = sorted({ymin, ymax, *(y for r in free for y in r[2:])})
    walls: list[Rect] = []
    open_walls: dict[tuple[float, float], int] = {}  # x-interval -> index in walls, from the band below
    for ya, yb in zip(ys, ys[1:]):
        edges = [xmin] + [x for span in free_intervals(free, ya, yb) for x in span] + [xmax]
        solid = [(a, b) for a, b in zip(edges[::2], edges[1::2]) if b > a]
        now: dict[tuple[float, float], int] = {}
        for span in solid:
            if span in open_walls:
                k = open_walls[span]
                walls[k] = (*span, walls[k][2], yb)
            else:
                k = len(walls)
                walls.append((*span, ya, yb))
            now[span] = k
        open_walls = now
    return walls


def polygon(r: Rect) -> list[list[float]]:
    """The rectangle's corners, counter-clockwise."""
    x0, x1, y0, y1 = r
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def scene_document(name: str, spec: dict) -> str:
    """The scene file's text."""
    walls = wall_rectangles(spec["bounds"], spec["free"])
    doc = {
        "format": "smedirl-scene",
        "version": 1,
        "name": name,
        "resolution": 0.1,
        "bounds": list(spec["bounds"]),
        "floor_color": [0.86, 0.83, 0.76],
        "robot_radius": 0.3,
        "human_radius": 0.3,
        "passages": spec["passages"],
        "lookouts": spec["lookouts"],
        "regions": [{"name": k, "polygon": polygon(r)} for k, r in spec["regions"].items()],
        "obstacles": [
            {"name": f"wall{k + 1}", "kind": "wall", "color": WALL, "polygon": polygon(r)} for k, r in enumerate(walls)
        ],
    }
    header = "".join(f"# {line}\n" for line in spec["comment"].splitlines())
    header += "# Drawn by scripts/draw_scenes.py from its free-space rectangles; edit those, not this file.\n"
    return header + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=120)


def main() -> None:
    """Write every corridor scene."""
    for name, spec in (("hallway", HALLWAY), ("corner", CORNER), ("junction", JUNCTION)):
        path = SCENES / f"{name}.yaml"
        path.write_text(scene_document(name, spec))
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
