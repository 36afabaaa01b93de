"""Animations of trajectory logs, drawn with Matplotlib's Agg backend (time-lapses: `timelapse`).

An animation frame shows the scene's top-down image, the robot and every human as discs of
their true radii with a heading tick, their past paths, the robot's current waypoint, every
agent's goal as a star in its colour, the time and a legend saying which disc is whose. Human
k is drawn in `HUMAN_COLORS[k]` (human 0 in `HUMAN_COLOR`, so that a one-human run looks as
it always did); with several humans the legend names them "human 0", "human 1", ... (their
index in the log and the episode), with one just "human". The axes fill the whole frame, so
world point (x, y) lands on pixel column (x - xmin) / (xmax - xmin) * width and row
(ymax - y) / (ymax - ymin) * height.

Only `matplotlib.figure.Figure` with `FigureCanvasAgg` is used, never pyplot: no global state,
no display. The static layer is drawn once per animation; each frame restores it and draws
the moving artists on top (blitting). Files are written into a temporary folder beside the
target and renamed into place, so an error never leaves a half-written file.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import imageio.v2 as imageio_v2
import numpy as np
from matplotlib.artist import Artist
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle
from PIL import Image

from smedirl.errors import InputError, SmedirlError
from smedirl.io_utils import atomic_path
from smedirl.scene import Scene
from smedirl.sim.log import TrajectoryLog

ROBOT_COLOR = (0.00, 0.60, 0.90)
#: Human k's colour (one per human an episode may have, `MAX_HUMANS`): orange, magenta, violet, gold.
HUMAN_COLORS = ((0.95, 0.50, 0.05), (0.85, 0.10, 0.55), (0.55, 0.25, 0.85), (0.90, 0.75, 0.00))
HUMAN_COLOR = HUMAN_COLORS[0]
#: Width of an animation frame in pixels (the height follows the scene's aspect, kept even).
FRAME_WIDTH = 640
_DPI = 100
#: GIF palette entries kept exactly as drawn (the rest come from median cut).
_EXACT_COLORS = 64
_TEXT_BOX = dict(boxstyle="round,pad=0.25", facecolor="white", alpha=0.75, edgecolor="none")


def frame_rows(n_rows: int, stride: int = 1) -> np.ndarray:
    """Log rows an animation shows: every `stride`-th row from 0, always ending on the last."""
    if stride < 1:
        raise ValueError(f"stride must be >= 1, got {stride}")
    rows = np.arange(0, n_rows, stride)
    if rows.size and rows[-1] != n_rows - 1:
        rows = np.append(rows, n_rows - 1)
    return rows


def _extent(scene: Scene) -> tuple[float, float, float, float]:
    """World extent of `scene.image` (its grid may overhang the bounds by part of a cell)."""
    g = scene.grid
    return (g.x0, g.x0 + g.cols * g.resolution, g.y0, g.y0 + g.rows * g.resolution)


def draw_background(ax, scene: Scene, view=None) -> None:
    """The scene's top-down image on `ax`, cropped to `view` (xmin, xmax, ymin, ymax) or its bounds."""
    ax.imshow(scene.image, origin="lower", extent=_extent(scene), interpolation="nearest")
    xmin, xmax, ymin, ymax = view or scene.bounds
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("auto" if view is None else "equal")
    ax.set_xticks([])
    ax.set_yticks([])


def draw_goals(ax, log: TrajectoryLog, size: float) -> None:
    """The robot's goal, then every human's, as stars in their agent's colour."""
    episode = log.episode
    goals = [episode.robot_goal, *(h.goal for h in episode.humans)]
    for goal, color in zip(goals, (ROBOT_COLOR, *HUMAN_COLORS)):
        ax.plot(
            [goal[0]],
            [goal[1]],
            marker="*",
            markersize=size,
            color=color,
            markeredgecolor="black",
            markeredgewidth=0.8,
            linestyle="none",
            zorder=2,
        )


def human_labels(humans: int) -> list[str]:
    """The legend's names of `humans` humans: "human" for one, else "human 0", "human 1", ..."""
    return ["human"] if humans == 1 else [f"human {k}" for k in range(humans)]


def legend_handles(humans: int = 1) -> list[Line2D]:
    """Legend entries of the drawn marks: the robot's and each human's discs, the goals' stars
    (in their agent's colour) and the robot's waypoint."""

    def mark(label: str, marker: str, color, edge: str = "black") -> Line2D:
        return Line2D([], [], marker=marker, markersize=8, color=color, markeredgecolor=edge, ls="none", label=label)

    return [
        mark("robot", "o", ROBOT_COLOR),
        *(mark(label, "o", color) for label, color in zip(human_labels(humans), HUMAN_COLORS)),
        mark("goals", "*", "white"),
        mark("robot's waypoint", "X", ROBOT_COLOR, edge="white"),
    ]


def agent_radii(log: TrajectoryLog) -> tuple[float, float]:
    """The robot's and the humans' radius (m) recorded in the log (every human has the scene's)."""
    radii = log.meta["radii"]
    return float(radii["robot"]), float(radii["human"])


@dataclass
class _AgentArtists:
    """An agent's moving artists: its path so far, its disc and its heading tick."""

    path: Line2D
    disc: Circle
    tick: Line2D


class _FramePainter:
    """One figure for a whole animation: a static layer drawn once, moving artists per frame."""

    def __init__(self, log: TrajectoryLog, scene: Scene, width: int = FRAME_WIDTH):
        xmin, xmax, ymin, ymax = scene.bounds
        height = 2 * max(1, round(width * (ymax - ymin) / (xmax - xmin) / 2))
        self.log = log
        self.fig = Figure(figsize=(width / _DPI, height / _DPI), dpi=_DPI)
        self.canvas = FigureCanvasAgg(self.fig)
        ax = self.ax = self.fig.add_axes((0, 0, 1, 1))
        ax.set_axis_off()
        draw_background(ax, scene)
        draw_goals(ax, log, size=16)
        title = f"{log.meta.get('policy', '?')}  |  {log.meta['episode'].get('id', '?')}  |  {log.status}"
        ax.text(0.99, 0.98, title, transform=ax.transAxes, ha="right", va="top", fontsize=9, bbox=_TEXT_BOX, zorder=8)
        legend = ax.legend(handles=legend_handles(log.humans), loc="lower left", fontsize=8, framealpha=0.75)
        legend.set_zorder(8)
        self._add_moving_artists(agent_radii(log))
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(self.fig.bbox)

    def _agent_artists(self, color, radius: float) -> _AgentArtists:
        """An agent's path, disc and heading tick, added to the axes."""
        ax = self.ax
        path = ax.add_line(Line2D([], [], color=color, lw=1.6, alpha=0.8, zorder=3, animated=True))
        disc = Circle((0, 0), radius, facecolor=color, edgecolor="black", lw=1.0, zorder=6, animated=True)
        ax.add_patch(disc)
        tick = ax.add_line(Line2D([], [], color="white", lw=1.5, zorder=7, animated=True))
        return _AgentArtists(path, disc, tick)

    def _add_moving_artists(self, radii: tuple[float, float]) -> None:
        """The animated artists, each frame drawn in the order of `self.moving`: every agent's
        path, then each agent's disc and heading tick (the robot's, then each human's), then
        the robot's waypoint and the clock on top."""
        ax = self.ax
        self.robot = self._agent_artists(ROBOT_COLOR, radii[0])
        self.humans = [self._agent_artists(color, radii[1]) for color in HUMAN_COLORS[: self.log.humans]]
        self.waypoint_link = ax.add_line(Line2D([], [], color=ROBOT_COLOR, lw=0.8, ls="--", zorder=4, animated=True))
        self.waypoint = ax.add_line(
            Line2D(
                [],
                [],
                marker="X",
                markersize=8,
                color=ROBOT_COLOR,
                markeredgecolor="white",
                ls="none",
                zorder=5,
                animated=True,
            )
        )
        self.clock = ax.text(
            0.01,
            0.98,
            "",
            transform=ax.transAxes,
            ha="left",
            va="top",
            fontsize=10,
            family="monospace",
            bbox=_TEXT_BOX,
            zorder=8,
            animated=True,
        )
        agents = (self.robot, *self.humans)
        self.moving: list[Artist] = [
            *(a.path for a in agents),
            *(artist for a in agents for artist in (a.disc, a.tick)),
            self.waypoint_link,
            self.waypoint,
            self.clock,
        ]

    @staticmethod
    def _place_agent(a: _AgentArtists, positions: np.ndarray, heading: float, i: int) -> None:
        """Put agent `a` at row `i` of its `positions` [S, 2], its path up to there."""
        x, y = positions[i]
        a.path.set_data(positions[: i + 1, 0], positions[: i + 1, 1])
        a.disc.set_center((x, y))
        r = a.disc.get_radius()
        c, s = np.cos(heading), np.sin(heading)
        a.tick.set_data([x + 0.4 * r * c, x + r * c], [y + 0.4 * r * s, y + r * s])

    def frame(self, i: int) -> np.ndarray:
        """[H, W, 3] uint8 RGB of log row `i`."""
        log = self.log
        self._place_agent(self.robot, log.robot_position, log.robot_heading[i], i)
        for k, human in enumerate(self.humans):
            self._place_agent(human, log.human_position[:, k], log.human_heading[i, k], i)
        (rx, ry), (wx, wy) = log.robot_position[i], log.waypoint[i]
        self.waypoint.set_data([wx], [wy])
        self.waypoint_link.set_data([rx, wx], [ry, wy])
        self.clock.set_text(f"t = {log.time[i]:5.1f} s")
        self.canvas.restore_region(self.background)
        for artist in self.moving:
            self.ax.draw_artist(artist)
        return np.asarray(self.canvas.buffer_rgba())[..., :3].copy()


def render_frame(log: TrajectoryLog, scene: Scene, row: int = -1, width: int = FRAME_WIDTH) -> np.ndarray:
    """One animation frame ([H, W, 3] uint8) of log row `row` (default: the last)."""
    return _FramePainter(log, scene, width).frame(range(len(log.time))[row])


def render_frames(log: TrajectoryLog, scene: Scene, stride: int = 1, width: int = FRAME_WIDTH) -> Iterator[np.ndarray]:
    """Yield the animation's frames ([H, W, 3] uint8), one per row of `frame_rows`."""
    painter = _FramePainter(log, scene, width)
    for i in frame_rows(len(log.time), stride):
        yield painter.frame(int(i))


def _gif_palette(samples: list[np.ndarray]) -> Image.Image:
    """One 256-colour palette for every frame: the sample frames' most common colours exactly
    (floor, furniture, agents), the rest by median cut. A shared palette is ~20x faster than
    Pillow's per-frame adaptive one and keeps colours steady from frame to frame."""
    pixels = np.concatenate([f.reshape(-1, 3) for f in samples])
    packed = (pixels[:, 0].astype(np.uint32) << 16) | (pixels[:, 1].astype(np.uint32) << 8) | pixels[:, 2]
    values, counts = np.unique(packed, return_counts=True)
    common = values[np.argsort(counts)[::-1][:_EXACT_COLORS]]
    exact = np.stack([(common >> 16) & 255, (common >> 8) & 255, common & 255], axis=1)
    sample = Image.fromarray(np.ascontiguousarray(pixels[None]))
    rest = sample.quantize(256 - len(exact), method=Image.Quantize.MEDIANCUT).getpalette() or []
    entries = (exact.astype(np.uint8).ravel().tolist() + rest)[:768]
    palette = Image.new("P", (1, 1))
    palette.putpalette(entries + [0] * (768 - len(entries)))
    return palette


def _write_gif(path: Path, painter: _FramePainter, rows: np.ndarray, fps: int) -> None:
    """Write with Pillow itself, the writer imageio's pillow plugin wraps: through imageio a
    shared palette costs a Python loop over 256x256 entries per frame (5x slower overall)."""
    palette = _gif_palette([painter.frame(int(rows[0])), painter.frame(int(rows[-1]))])

    def indexed(i: int) -> Image.Image:
        return Image.fromarray(painter.frame(int(i))).quantize(palette=palette, dither=Image.Dither.NONE)

    first = indexed(rows[0])
    first.save(
        path, format="GIF", save_all=True, append_images=(indexed(i) for i in rows[1:]), duration=1000.0 / fps, loop=0
    )


def _write_mp4(path: Path, painter: _FramePainter, rows: np.ndarray, fps: int) -> None:
    # macro_block_size=2: frames already have even sides, so ffmpeg must not resize them
    writer = imageio_v2.get_writer(path, format="FFMPEG", mode="I", fps=fps, codec="libx264", macro_block_size=2)
    try:
        for i in rows:
            writer.append_data(painter.frame(int(i)))
    finally:
        writer.close()


def _check_writer(out: Path):
    suffix = out.suffix.lower()
    if suffix == ".gif":
        return _write_gif
    if suffix == ".mp4":
        if importlib.util.find_spec("imageio_ffmpeg") is None:
            raise SmedirlError(
                f"{out}: writing .mp4 needs the optional package imageio-ffmpeg, the extra smedirl[mp4] "
                "(pip install 'smedirl[mp4]'); write a .gif instead"
            )
        return _write_mp4
    raise InputError(out, None, f"unsupported animation type {out.suffix!r}: use .gif or .mp4")


def render_log(log: TrajectoryLog, scene: Scene, out: Path, fps: int = 10, stride: int = 1) -> Path:
    """Animate a run into `out` (.gif; .mp4 where imageio-ffmpeg is installed); returns `out`.

    `stride` shows every stride-th log row (the log's dt is 0.1 s, so fps=10, stride=1 plays
    in real time and stride=k plays k times faster). The file appears only when complete.
    """
    out = Path(out)
    if fps < 1:
        raise InputError(out, "fps", f"must be >= 1, got {fps}")
    if stride < 1:
        raise InputError(out, "stride", f"must be >= 1, got {stride}")
    write = _check_writer(out)
    rows = frame_rows(len(log.time), stride)
    painter = _FramePainter(log, scene)
    with atomic_path(out) as tmp:
        write(tmp, painter, rows, fps)
    return out
