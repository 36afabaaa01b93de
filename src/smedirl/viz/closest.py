"""The closest-approach figure: one row per diagnosed run (`smedirl.diagnose.Diagnosis`).

Panels, left to right: the learner's reward map and plan at the point of no return, and at the
closest approach (walls grey, world orientation), each with the robot's and every human's next
2 s as they happened and, at the point of no return, the expert's correction from the same
state; the scene with the learner's run, the expert's own run of the same (episode, seed, run)
and every human's path, disks where each agent was at the closest approach; the surface
distance to the nearest human over time of all three runs. The human of the closest approach
(`Diagnosis.human`) is drawn bold, the others thin. matplotlib's Figure and Agg canvas only,
never pyplot.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from smedirl.diagnose import Diagnosis
from smedirl.io_utils import save_figure
from smedirl.metrics import CONTACT_DISTANCE, INTIMATE_ZONE, surface_gap
from smedirl.scene import Grid, Scene
from smedirl.sim import TrajectoryLog
from smedirl.viz.animate import draw_background

AHEAD = 2.0  # s of the future drawn on the reward panels
COLOURS = {"robot": "tab:blue", "human": "tab:red", "expert": "tab:green"}


def _window_extent(w: Grid) -> tuple[float, float, float, float]:
    return (w.x0, w.x0 + w.cols * w.resolution, w.y0, w.y0 + w.rows * w.resolution)


def _segment(log: TrajectoryLog, who: str, t0: float, t1: float) -> np.ndarray:
    """The robot's ([R, 2]) or the humans' ([R, N, 2]) positions from `t0` to `t1`."""
    rows = (log.time >= t0 - 1e-9) & (log.time <= t1 + 1e-9)
    return getattr(log, f"{who}_position")[rows]


def _human_width(d: Diagnosis, k: int, width: float) -> float:
    """Line width of human k: `width` for the human of the closest approach, half for the others."""
    return width if k == d.human else width / 2


def _human_label(d: Diagnosis, k: int, suffix: str = "") -> str | None:
    """Legend entry of human k: "human" in a one-human run; else "human k (closest)" for the
    human of the closest approach and "other humans" once for the rest."""
    if d.log.humans == 1:
        return "human" + suffix
    if k == d.human:
        return f"human {k} (closest){suffix}"
    others = [j for j in range(d.log.humans) if j != d.human]
    return "other humans" + suffix if k == others[0] else None


def _reward_panel(ax, scene: Scene, d: Diagnosis, t: float, title: str, vlim) -> None:
    from smedirl.features import irl_free

    m = d.moment_at(t)
    window = m.window or scene.window
    ax.set_facecolor("0.55")
    if m.reward is not None:
        ax.imshow(
            np.ma.masked_array(m.reward, ~irl_free(scene, window)),
            origin="lower",
            cmap="viridis",
            extent=_window_extent(window),
            vmin=vlim[0],
            vmax=vlim[1],
            interpolation="nearest",
        )
    if m.plan is not None:
        plan = window.to_world(m.plan)
        ax.plot(plan[:, 0], plan[:, 1], "--", color="k", lw=1.4, label="learner's plan")
    radii = d.log.meta["radii"]
    seg = _segment(d.log, "robot", m.time, m.time + AHEAD)
    ax.plot(seg[:, 0], seg[:, 1], "-", color=COLOURS["robot"], lw=1.5, label=f"robot, next {AHEAD:g} s")
    ax.add_patch(_disk(m.robot, radii["robot"], COLOURS["robot"]))
    humans = _segment(d.log, "human", m.time, m.time + AHEAD)
    for k, position in enumerate(m.humans):
        label = _human_label(d, k, f", next {AHEAD:g} s")
        ax.plot(humans[:, k, 0], humans[:, k, 1], "-", color=COLOURS["human"], lw=_human_width(d, k, 1.5), label=label)
        ax.add_patch(_disk(position, radii["human"], COLOURS["human"]))
    if d.correction is not None and d.no_return is not None and abs(t - d.no_return) < 1e-9:
        seg = _segment(d.correction, "robot", m.time, m.time + AHEAD)
        ax.plot(seg[:, 0], seg[:, 1], "-", color=COLOURS["expert"], lw=1.5, label="expert from here")
    ax.set_xlim(*_window_extent(window)[:2])
    ax.set_ylim(*_window_extent(window)[2:])
    ax.set_aspect("equal")
    ax.set_xticks([]), ax.set_yticks([])
    ax.set_title(f"{title} (t = {m.time:.1f} s)", fontsize=8)


def _disk(centre: np.ndarray, radius: float, colour: str):
    from matplotlib.patches import Circle

    return Circle(tuple(centre), radius, fill=False, color=colour, lw=1.2)


def _scene_panel(ax, scene: Scene, d: Diagnosis) -> None:
    closest = d.moment_at(d.closest).window or scene.window
    draw_background(ax, scene, _window_extent(closest))
    at = lambda log: int(np.argmin(np.abs(log.time - d.closest)))  # noqa: E731
    radii = d.log.meta["radii"]
    for log, colour, label in ((d.log, COLOURS["robot"], "learner"), (d.expert, COLOURS["expert"], "expert's own run")):
        p = log.robot_position
        ax.plot(p[:, 0], p[:, 1], "-", color=colour, lw=1.2, label=label)
        ax.add_patch(_disk(p[at(log)], radii["robot"], colour))
    for k in range(d.log.humans):
        p = d.log.human_position[:, k]
        ax.plot(p[:, 0], p[:, 1], "-", color=COLOURS["human"], lw=_human_width(d, k, 1.2), label=_human_label(d, k))
        ax.add_patch(_disk(p[at(d.log)], radii["human"], COLOURS["human"]))
    ax.set_title(f"runs; disks at the closest approach ({d.closest:.1f} s)", fontsize=8)
    ax.legend(loc="lower left", fontsize=6)


def _distance_panel(ax, d: Diagnosis) -> None:
    runs = [(d.log, COLOURS["robot"], "learner"), (d.expert, COLOURS["expert"], "expert's own run")]
    if d.correction is not None:
        runs.append((d.correction, "tab:olive", "expert from the point of no return"))
    for log, colour, label in runs:
        ax.plot(log.time, surface_gap(log), color=colour, lw=1.2, label=label)
    for y, text in ((CONTACT_DISTANCE, "contact"), (INTIMATE_ZONE, "intimate zone")):
        ax.axhline(y, color="0.5", lw=0.8, ls=":")
        ax.text(0.0, y, text, fontsize=6, va="bottom", color="0.4")
    ax.axvline(d.closest, color=COLOURS["human"], lw=0.8)
    if d.no_return is not None:
        ax.axvline(d.no_return, color="k", lw=0.8, ls="--")
    ax.set_ylim(-0.1, 3.0)
    ax.set_xlabel("time (s)", fontsize=7)
    ax.set_ylabel("surface distance to the nearest human (m)", fontsize=7)
    ax.tick_params(labelsize=6)
    ax.legend(fontsize=6, loc="upper right")
    closest = f", closest to human {d.human}" if d.log.humans > 1 else ""
    ax.set_title(f"cause: {d.cause}{closest}", fontsize=8)


def plot_closest_approaches(scene: Scene, diagnoses: list[tuple[str, Diagnosis]], out: Path) -> None:
    """One row per (label, diagnosis): reward at the point of no return and at the closest
    approach, the runs on the scene, the distances over time (see the module docstring)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(15, 3.6 * len(diagnoses)), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(diagnoses), 4, squeeze=False)
    for row, (label, d) in zip(axes, diagnoses):
        rewards = [m.reward for m in d.moments if m.reward is not None]
        vlim = (min(r.min() for r in rewards), max(r.max() for r in rewards)) if rewards else (0, 1)
        before = d.no_return if d.no_return is not None else max(0.0, d.closest - 1.0)
        _reward_panel(
            row[0],
            scene,
            d,
            before,
            f"{label}\npoint of no return" if d.no_return is not None else f"{label}\n1 s before (no expert rescue)",
            vlim,
        )
        _reward_panel(row[1], scene, d, d.closest, "closest approach", vlim)
        row[0].legend(loc="lower left", fontsize=5)
        _scene_panel(row[2], scene, d)
        _distance_panel(row[3], d)
    save_figure(fig, out, dpi=100)
