"""Time-lapse figures: a grid of snapshots, one row per policy's run, one column per moment.

Each row's moments are fractions of its own run, so a run that ended early is not shown
ended several times over. A legend above the panels says which disc is the robot and which
each human (in the animations' colours, `smedirl.viz.animate.HUMAN_COLORS`; the most humans of
any row's run are named). matplotlib's Figure and Agg canvas only, never pyplot.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from smedirl.errors import InputError, SmedirlError
from smedirl.io_utils import save_figure
from smedirl.scene import Scene
from smedirl.sim.log import TrajectoryLog
from smedirl.viz.animate import HUMAN_COLORS, ROBOT_COLOR, agent_radii, draw_background, draw_goals, legend_handles


def _fading_path(ax, positions: np.ndarray, color, zorder: int) -> None:
    """A path whose segments fade from nearly transparent (oldest) to opaque (newest)."""
    if len(positions) < 2:
        return
    segments = list(np.stack([positions[:-1], positions[1:]], axis=1))  # [2, 2] each
    rgba = np.tile(np.array([*color, 1.0]), (len(segments), 1))
    rgba[:, 3] = np.linspace(0.05, 1.0, len(segments)) ** 1.5
    ax.add_collection(LineCollection(segments, colors=rgba, linewidths=1.8, zorder=zorder))


def _draw_snapshot(ax, log: TrajectoryLog, i: int) -> None:
    """The robot and every human at log row `i`, their paths so far fading into the past, the waypoint."""
    radii = agent_radii(log)
    agents = [(log.robot_position, ROBOT_COLOR, radii[0])]
    agents += [(log.human_position[:, k], HUMAN_COLORS[k], radii[1]) for k in range(log.humans)]
    for positions, color, radius in agents:
        _fading_path(ax, positions[: i + 1], color, zorder=3)
        ax.add_patch(Circle(tuple(positions[i]), radius, facecolor=color, edgecolor="black", lw=0.8, zorder=6))
    ax.plot(
        [log.waypoint[i, 0]],
        [log.waypoint[i, 1]],
        marker="X",
        markersize=6,
        color=ROBOT_COLOR,
        markeredgecolor="white",
        ls="none",
        zorder=5,
    )


def snapshot_rows(n_rows: int, fractions) -> np.ndarray:
    """The distinct log rows a time-lapse row shows: `fractions` (in [0, 1]) of its own run,
    rounded to rows (1.0 is the last row), sorted and without repeats."""
    f = np.asarray(fractions, dtype=float)
    if f.size == 0 or not np.all((f >= 0) & (f <= 1)):
        raise SmedirlError(f"time-lapse fractions must lie in [0, 1] (of each run), got {f.tolist()}")
    return np.unique(np.rint(f * (n_rows - 1)).astype(int))


def _panel_title(log: TrajectoryLog, i: int) -> str:
    """The panel's own time; the run's last row is marked as its end, with the outcome."""
    end = f" (end: {log.status})" if i == len(log.time) - 1 else ""
    return f"t = {float(log.time[i]):.1f} s{end}"


def _wrapped(name: str, width: int = 14) -> str:
    """A long policy label broken after ':' and before '?' ("irl:" / "run" / "?sample")."""
    if len(name) <= width:
        return name
    head, colon, rest = name.partition(":")
    body, query, tail = (rest if colon else head).partition("?")
    lines = [head + colon, body, query + tail] if colon else [body, query + tail]
    return "\n".join(line for line in lines if line)


#: Time-lapse layout, in inches: the gap between panels, the room above each row for its
#: panels' titles, the outer margin, the gap between a row's label and its first panel, and
#: the room for each line of the legend above the first row (of `_LEGEND_COLUMNS` entries).
_GAP, _TITLE_ROOM, _MARGIN, _LABEL_PAD, _LEGEND_ROOM = 0.06, 0.32, 0.08, 0.12, 0.3
_LABEL_SIZE, _TITLE_SIZE = 9, 8
_LEGEND_COLUMNS = 4


def _label_width(fig: Figure, canvas: FigureCanvasAgg, labels: list[str]) -> float:
    """Width in inches of the widest row label, as the figure's renderer (`canvas`'s) sets it."""
    renderer = canvas.get_renderer()
    widths = []
    for label in labels:
        text = fig.text(0, 0, label, fontsize=_LABEL_SIZE)
        widths.append(text.get_window_extent(renderer).width / fig.dpi)
        text.remove()
    return max(widths)


def _grid_axes(fig: Figure, rows: int, cols: int, left: float, panel: tuple[float, float], legend_lines: int):
    """Size `fig` for rows x cols panels of `panel` (w, h) inches with a `left` margin for
    the row labels, room above every row for titles and above them for `legend_lines` lines
    of legend; returns the [rows, cols] axes."""
    pw, ph = panel
    width = left + cols * pw + (cols - 1) * _GAP + _MARGIN
    legend = _LEGEND_ROOM * legend_lines
    height = legend + rows * (ph + _TITLE_ROOM) + _MARGIN
    fig.set_size_inches(width, height)
    return fig.subplots(
        rows,
        cols,
        squeeze=False,
        gridspec_kw=dict(
            left=left / width,
            right=1 - _MARGIN / width,
            bottom=_MARGIN / height,
            top=1 - (legend + _TITLE_ROOM) / height,
            wspace=_GAP / pw,
            hspace=_TITLE_ROOM / ph,
        ),
    )


def _draw_row(axes, log: TrajectoryLog, scene: Scene, rows: np.ndarray, view) -> None:
    """One policy's panels, one per log row in `rows`; columns left over are blanked."""
    for ax in axes[len(rows) :]:
        ax.set_axis_off()  # a short run has fewer distinct moments than there are columns
    for ax, i in zip(axes, rows):
        draw_background(ax, scene, view)
        draw_goals(ax, log, size=9)
        _draw_snapshot(ax, log, int(i))
        ax.set_title(_panel_title(log, int(i)), fontsize=_TITLE_SIZE, pad=3)


def timelapse_figure(
    logs: dict[str, TrajectoryLog], scene: Scene, fractions, view=None, panel_width: float = 2.6, dpi: int = 150
) -> Figure:
    """The time-lapse as a Figure: one row per policy (the dict's keys, as labels in a left
    margin sized to fit them), one panel per row of `snapshot_rows(len(log.time), fractions)`,
    each titled with its own time; the run's last row is titled as its end."""
    if not logs:
        raise SmedirlError("plot_timelapse needs at least one log")
    view = view or scene.bounds
    shown = {name: snapshot_rows(len(log.time), fractions) for name, log in logs.items()}
    fig = Figure(dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    labels = [_wrapped(name) for name in logs]
    left = _MARGIN + _label_width(fig, canvas, labels) + _LABEL_PAD
    panel = (panel_width, panel_width * (view[3] - view[2]) / (view[1] - view[0]))
    handles = legend_handles(max(log.humans for log in logs.values()))
    lines = math.ceil(len(handles) / _LEGEND_COLUMNS)
    axes = _grid_axes(fig, len(logs), max(len(r) for r in shown.values()), left, panel, lines)
    for r, ((name, log), label) in enumerate(zip(logs.items(), labels)):
        axes[r, 0].annotate(
            label,
            xy=(0, 0.5),
            xycoords="axes fraction",
            ha="right",
            va="center",
            xytext=(-_LABEL_PAD * 72, 0),
            textcoords="offset points",
            fontsize=_LABEL_SIZE,
            gid="row-label",
        )
        _draw_row(axes[r], log, scene, shown[name], view)
    fig.legend(handles=handles, loc="upper center", ncol=_LEGEND_COLUMNS, fontsize=_TITLE_SIZE, frameon=False)
    return fig


def plot_timelapse(
    logs: dict[str, TrajectoryLog],
    scene: Scene,
    fractions,
    out: Path,
    view: tuple[float, float, float, float] | None = None,
    panel_width: float = 2.6,
    dpi: int = 150,
) -> Path:
    """A grid of snapshots: one row per policy (the dict's keys), one column per fraction.

    `fractions` (in [0, 1], e.g. (0, 0.25, 0.5, 0.75, 1)) are taken of each row's own run, so
    a run that ended early is not shown ended several times over; each panel is titled with
    its own time, a run's last moment with "(end: <status>)". Each panel shows the robot and
    every human with their paths so far fading into the past, the robot's waypoint and every
    agent's goal. `view`
    = (xmin, xmax, ymin, ymax) crops every panel (default: the whole scene). The format
    follows `out`'s suffix (.png, .pdf, .svg); written atomically. Returns `out`.
    """
    out = Path(out)
    fmt = out.suffix.lower().lstrip(".")
    if fmt not in ("png", "pdf", "svg"):
        raise InputError(out, None, f"unsupported figure type {out.suffix!r}: use .png, .pdf or .svg")
    fig = timelapse_figure(logs, scene, fractions, view, panel_width, dpi)
    save_figure(fig, out, dpi)
    return out
