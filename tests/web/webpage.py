"""Reading a page's drawing back: its colours and the canvas's pixels at world points."""

from __future__ import annotations


def page_colors(page, name: str = "HUMAN_COLORS") -> list[list[int]]:
    """The page's colour list `name` (static/common.js) as RGB triples."""
    return [[int(c[i : i + 2], 16) for i in (1, 3, 5)] for c in page.evaluate(name)]


def canvas_pixel(page, scene: dict, world) -> list[int]:
    """The RGBA of the page's canvas at a world point, for a view of `scene` (a scene payload)."""
    return page.evaluate(
        """([scene, [x, y]]) => { const canvas = document.getElementById('scene');
           const [px, py] = makeView(canvas, scene).toPixel(x, y);
           return Array.from(canvas.getContext('2d').getImageData(px, py, 1, 1).data); }""",
        [scene, list(map(float, world))],
    )
