"""Feature maps over the IRL window: one [C, H, W] stack per frame, for training and online.

`rasterize` is the single function that turns a moment of an episode (the scene, the robot's
and the N humans' position histories, where the humans face, the robot's goal) into the
network's input; the dataset builder and the online IRL policy both call it, so training and
deployment cannot drift apart.

Feature sets (channels in this order):

`paper` (8 channels, as the authors encoded them):
    R, G, B        the top-down image in the window, standardised per sample and channel
    ROBOT_PAST     1 on every window cell the robot has visited, else 0
    HUMAN_PAST     1 on every window cell a human has visited, else 0
    HUMAN_HEADING  the human's heading (rad / pi, in [-1, 1]) on a disk of radius 2 cells
                   around it, else 0
    HUMAN_SPEED    the human's speed (m/s) on the same disk, else 0
    ROBOT_GOAL     1 on a disk of radius 2 cells around the robot's goal, else 0; a goal
                   outside the window is shown at the window's exit toward it (`window_goal`)

`social` (9 channels): the `paper` channels, then HUMAN_FUTURE (below). The paper's encoding
    shows a standing human only as part of its past trail (heading and speed are 0 on its
    disk), and a walking one as a 2-cell disk; HUMAN_FUTURE shows its body where it is now
    and where it will be if it keeps its velocity.

`contact` (9 channels): the `paper` channels, then HUMAN_CONTACT: HUMAN_FUTURE's sweep drawn
    at the human's radius plus the robot's, so that it covers every cell where the robot's
    centre would touch the human (now, or later if it keeps its velocity), not only the cells
    of its body.

`facing` (10 channels): the `contact` channels, then HUMAN_FACING: HUMAN_CONTACT's sweep for a
    human walking at WALK_SPEED where it faces (`Observation.human_heading`: its direction of
    motion, held while it stands, and before it first moves toward its goal). A standing human
    shows in every other channel as a body and a trail; this one shows the way it will go when
    it sets off, which a teacher that expects every standing human to set off now waits for.

`guided` (10 channels): the `social` channels, then GOAL_PROGRESS, for scenes whose goals lie
    beyond the window (every suite scene but `doorway`): the goal disk at the window's exit is
    a few metres from the robot, and where the way runs past a human or a wall the net must
    paint its own slope toward it; GOAL_PROGRESS is that slope.
    GOAL_PROGRESS  how much nearer the goal each cell is than the robot's cell, along the
                   robot-free space (geodesic), divided by the window's side and clipped to
                   [-1, 1]; -1 off the free space

`improved` (10 channels): R, G, B as above, then
    ROBOT_RECENT / HUMAN_RECENT  past positions weighted by exp(-age / 2 s): recent ones stand out
    HUMAN_VX / HUMAN_VY          the human's velocity (m/s) on its disk (no angle wrap-around)
    HUMAN_FUTURE                 the human's constant-velocity prediction over the next 3 s,
                                 exp(-t / 1.5 s) along the swept disk
    GOAL_DISTANCE                geodesic distance to the robot's goal over the robot-free space,
                                 divided by the window's side, capped at 1 (1 also off the free space)
    FREE                         1 where the robot's disk fits

Every human channel shows every human. Trails (HUMAN_PAST, HUMAN_RECENT) and futures
(HUMAN_FUTURE, HUMAN_CONTACT) take the maximum where humans share a cell. The disk channels
(HUMAN_HEADING, HUMAN_SPEED, HUMAN_VX, HUMAN_VY) carry one human's value per cell: where disks
overlap, the human nearest the cell's centre wins (the lower index on a tie), so each human
keeps its own value around itself and no angle or velocity is mixed. One human gives exactly
the arrays of the one-human encoding.
"""

from __future__ import annotations

import enum
import math

import numpy as np

from smedirl.scene import Grid, Scene, path_field


class Channel(enum.Enum):
    """Every feature channel any set uses; the value is the channel's name on disk."""

    R = "rgb_r"
    G = "rgb_g"
    B = "rgb_b"
    ROBOT_PAST = "robot_past"
    HUMAN_PAST = "human_past"
    HUMAN_HEADING = "human_heading"
    HUMAN_SPEED = "human_speed"
    ROBOT_GOAL = "robot_goal"
    ROBOT_RECENT = "robot_recent"
    HUMAN_RECENT = "human_recent"
    HUMAN_VX = "human_vx"
    HUMAN_VY = "human_vy"
    HUMAN_FUTURE = "human_future"
    HUMAN_CONTACT = "human_contact"
    HUMAN_FACING = "human_facing"
    GOAL_DISTANCE = "goal_distance"
    GOAL_PROGRESS = "goal_progress"
    FREE = "free"


class FeatureSet(enum.Enum):
    """Named feature sets; `channels` fixes their order."""

    PAPER = "paper"
    SOCIAL = "social"
    CONTACT = "contact"
    FACING = "facing"
    GUIDED = "guided"
    IMPROVED = "improved"

    @property
    def channels(self) -> tuple[Channel, ...]:
        """The set's channels, in order."""
        C = Channel
        paper = (C.R, C.G, C.B, C.ROBOT_PAST, C.HUMAN_PAST, C.HUMAN_HEADING, C.HUMAN_SPEED, C.ROBOT_GOAL)
        if self is FeatureSet.PAPER:
            return paper
        if self is FeatureSet.SOCIAL:
            return (*paper, C.HUMAN_FUTURE)
        if self is FeatureSet.CONTACT:
            return (*paper, C.HUMAN_CONTACT)
        if self is FeatureSet.FACING:
            return (*paper, C.HUMAN_CONTACT, C.HUMAN_FACING)
        if self is FeatureSet.GUIDED:
            return (*paper, C.HUMAN_FUTURE, C.GOAL_PROGRESS)
        return (
            C.R,
            C.G,
            C.B,
            C.ROBOT_RECENT,
            C.HUMAN_RECENT,
            C.HUMAN_VX,
            C.HUMAN_VY,
            C.HUMAN_FUTURE,
            C.GOAL_DISTANCE,
            C.FREE,
        )


DISK_CELLS = 2  # radius of the human / goal disks, in cells
RECENT_TAU = 2.0  # s
FUTURE_SECONDS = 3.0  # s
FUTURE_TAU = 1.5  # s
FUTURE_STEP = 0.25  # s between the future's samples
WALK_SPEED = 1.0  # m/s, HUMAN_FACING's walk (the suites' humans walk at 0.8-1.4 m/s)
IRL_FREE_TOLERANCE = 0.05  # m: a cell is free for the IRL grid if clearance >= radius - this


def irl_free(scene: Scene, window: Grid | None = None) -> np.ndarray:
    """[H, W] bool in an IRL window (default the door's): cells the robot may be in on the IRL grid.

    A robot that ORCA keeps exactly one radius from a wall has its centre within half a cell
    of a cell centre whose clearance is radius - res/2, so that tolerance is allowed here.
    """
    window = window or scene.window
    key = ("irl_free", window)
    if key not in scene.cache:
        free = scene.clearance >= scene.robot_radius - IRL_FREE_TOLERANCE
        scene.cache[key] = scene.window_view(free, fill=False, window=window)
    return scene.cache[key]


def _static(scene: Scene, w: Grid) -> dict:
    """Per-window maps that do not change within an episode (cached on the scene)."""
    key = ("features_static", w)
    if key not in scene.cache:
        rgb = scene.window_view(scene.image.astype(np.float32), fill=0.0, window=w)  # [H, W, 3]
        mean = rgb.reshape(-1, 3).mean(0)
        std = rgb.reshape(-1, 3).std(0) + 1e-6
        scene.cache[key] = {
            "rgb": np.moveaxis((rgb - mean) / std, -1, 0).astype(np.float32),
            "centers": w.cell_centers(),  # [H, W, 2]
        }
    return scene.cache[key]


def window_goal(scene: Scene, window: Grid, goal: np.ndarray, robot: np.ndarray) -> np.ndarray:
    """Where `window` shows the robot's `goal` [2] to a robot at `robot` [2]: the goal itself
    when its cell is in the window, else the window's exit toward it: of the window's free cells
    (`irl_free`) that the robot's cell reaches by the planner's moves without leaving the window
    (all of them when its own cell is not free), the centre of the one nearest to the goal along
    the robot-free space (the goal itself if none reaches it)."""
    goal = np.asarray(goal, dtype=np.float64)
    if window.contains(window.to_cell(goal)):
        return goal
    regions = _free_regions(scene, window)
    cell = window.to_cell(np.asarray(robot, dtype=np.float64))
    region = int(regions[cell[0], cell[1]]) if window.contains(cell) else 0
    key = ("window_goal", window, round(float(goal[0]), 4), round(float(goal[1]), 4), region)
    if key not in scene.cache:
        field = np.where(regions == region if region else regions > 0, _goal_field(scene, window, goal), np.inf)
        best = np.array(np.unravel_index(np.argmin(field), field.shape))
        scene.cache[key] = window.to_world(best) if np.isfinite(field.min()) else goal
    return scene.cache[key]


def _free_regions(scene: Scene, window: Grid) -> np.ndarray:
    """[H, W] int: the window's free cells labelled by their 4-connected region (1, 2, ...), 0 elsewhere."""
    from scipy import ndimage  # here: importing the features module stays quick

    key = ("free_regions", window)
    if key not in scene.cache:
        scene.cache[key] = ndimage.label(irl_free(scene, window))[0]
    return scene.cache[key]


def _goal_field(scene: Scene, w: Grid, goal: np.ndarray) -> np.ndarray:
    """[H, W] geodesic distance (m) to `goal` over the robot-free space in window `w`; inf off it
    (cached on the scene: the goal channels and the window's exit share it)."""
    key = ("goal_field", w, round(float(goal[0]), 4), round(float(goal[1]), 4))
    if key not in scene.cache:
        field = path_field(scene, scene.robot_radius, goal).distance
        scene.cache[key] = scene.window_view(field, fill=np.inf, window=w)
    return scene.cache[key]


def _goal_distance(scene: Scene, w: Grid, goal: np.ndarray) -> np.ndarray:
    return np.minimum(_goal_field(scene, w, goal) / scene.window_side, 1.0).astype(np.float32)


def _goal_progress(scene: Scene, w: Grid, goal: np.ndarray, robot: np.ndarray) -> np.ndarray:
    """GOAL_PROGRESS of a robot at `robot` [2] toward `goal` [2] on window `w` (see the module
    docstring); where the robot's own cell is off the free space, the progress is measured
    from the window's free cell farthest from the goal."""
    d = _goal_field(scene, w, goal)
    field = path_field(scene, scene.robot_radius, goal).distance
    i, j = scene.grid.to_cell(np.asarray(robot, dtype=np.float64))
    inside = 0 <= i < scene.grid.rows and 0 <= j < scene.grid.cols
    own = field[i, j] if inside else np.inf
    finite = np.isfinite(d)
    if not np.isfinite(own):
        own = d[finite].max() if finite.any() else 0.0
    return np.where(finite, np.clip((own - d) / scene.window_side, -1.0, 1.0), -1.0).astype(np.float32)


def _mark(w: Grid, points: np.ndarray, values: np.ndarray | None = None) -> np.ndarray:
    """A window map with `values` (default 1) at the cells of `points` ([N, 2]); max where shared."""
    out = np.zeros(w.shape, dtype=np.float32)
    if len(points) == 0:
        return out
    cells = w.to_cell(points)
    ok = w.contains(cells)
    vals = np.ones(len(points), np.float32) if values is None else values.astype(np.float32)
    np.maximum.at(out, (cells[ok, 0], cells[ok, 1]), vals[ok])
    return out


def _disk(w: Grid, point: np.ndarray) -> np.ndarray:
    """Cells within DISK_CELLS (+ half a cell) of the cell holding `point` (21 cells inside)."""
    out = np.zeros(w.shape, dtype=bool)
    rows, cols, inside = _disk_patch(w, point)
    out[rows, cols] = inside
    return out


def _disk_patch(w: Grid, point: np.ndarray) -> tuple[slice, slice, np.ndarray]:
    """`_disk(w, point)` on the only window cells it can cover: rows, cols and the bool patch."""
    i, j = w.to_cell(np.asarray(point))
    rows, cols = _clip(w.rows, i - DISK_CELLS, i + DISK_CELLS), _clip(w.cols, j - DISK_CELLS, j + DISK_CELLS)
    ii, jj = np.ogrid[rows, cols]
    return rows, cols, (ii - i) ** 2 + (jj - j) ** 2 <= (DISK_CELLS + 0.5) ** 2


def _clip(n: int, first: int, last: int) -> slice:
    """Indices first..last (inclusive) of an axis of length n, clipped to it (maybe empty)."""
    return slice(min(max(first, 0), n), max(min(last + 1, n), 0))


def _disk_owner(scene: Scene, w: Grid, humans: np.ndarray) -> np.ndarray:
    """[H, W] int: the index of the human (of `humans` [N, 2]) whose disk covers each cell, -1
    off every disk; where disks overlap, the human nearest the cell's centre (lower index on a tie)."""
    centers = _static(scene, w)["centers"]
    dist = np.full((len(humans),) + centers.shape[:2], np.inf)
    for k, p in enumerate(humans):
        rows, cols, inside = _disk_patch(w, p)
        dist[k, rows, cols][inside] = np.sum((centers[rows, cols][inside] - p) ** 2, axis=-1)
    return np.where(np.isfinite(dist.min(axis=0)), np.argmin(dist, axis=0), -1)


def _on_disks(owner: np.ndarray, values: np.ndarray) -> np.ndarray:
    """A window map with each human's value (`values` [N]) on the cells it owns (`owner`), else 0."""
    return np.where(owner >= 0, values[owner], 0.0).astype(np.float32)  # -1 cells are masked out


def _future(scene: Scene, w: Grid, position: np.ndarray, velocity: np.ndarray, r: float) -> np.ndarray:
    """exp(-t / tau) over the disk of radius `r` (m) that the human sweeps at constant velocity
    for FUTURE_SECONDS (sampled every FUTURE_STEP s; every sample at once, on the cells around
    the sweep only)."""
    t = np.arange(0.0, FUTURE_SECONDS + 1e-9, FUTURE_STEP)
    p = position + velocity * t[:, None]  # [K, 2]
    out = np.zeros(w.shape, dtype=np.float32)
    (i0, j0), (i1, j1) = w.to_cell(p.min(axis=0) - r), w.to_cell(p.max(axis=0) + r)
    rows, cols = _clip(w.rows, i0 - 1, i1 + 1), _clip(w.cols, j0 - 1, j1 + 1)  # a cell's margin
    c = _static(scene, w)["centers"][rows, cols]
    dx, dy = c[..., 0] - p[:, 0, None, None], c[..., 1] - p[:, 1, None, None]  # [K, h, w]
    inside = dx**2 + dy**2 <= r**2
    weight = np.array([math.exp(-s / FUTURE_TAU) for s in t], dtype=np.float32)
    if inside.size:
        out[rows, cols] = np.where(inside, weight[:, None, None], np.float32(0.0)).max(axis=0)
    return out


def _futures(scene: Scene, w: Grid, humans: np.ndarray, velocities: np.ndarray, r: float) -> np.ndarray:
    """Every human's `_future` (`humans` [N, 2] at `velocities` [N, 2], disks of radius `r`),
    the maximum where they share a cell."""
    return np.max([_future(scene, w, p, v, r) for p, v in zip(humans, velocities)], axis=0)


def _trails(history: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Every agent's past positions of `history` [S, N, 2] as points [S * N, 2], with each
    point's weight exp(-age / RECENT_TAU) [S * N]."""
    age = (len(history) - 1 - np.arange(len(history))) * dt
    return history.reshape(-1, 2), np.repeat(np.exp(-age / RECENT_TAU), history.shape[1])


def _human_motion(human_history: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each human's velocity [N, 2] (m/s, over the last step; 0 at the start), speed [N] (m/s)
    and heading [N] (rad / pi; 0 below 0.05 m/s)."""
    n = human_history.shape[1]
    vel = (human_history[-1] - human_history[-2]) / dt if len(human_history) > 1 else np.zeros((n, 2))
    speed = np.array([float(np.hypot(*v)) for v in vel])
    heading = np.array([math.atan2(v[1], v[0]) / math.pi if s > 0.05 else 0.0 for v, s in zip(vel, speed)])
    return vel, speed, heading


def rasterize(
    scene: Scene,
    robot_history: np.ndarray,
    human_history: np.ndarray,
    robot_goal: np.ndarray,
    dt: float,
    feature_set: FeatureSet = FeatureSet.PAPER,
    window: Grid | None = None,
    human_heading: np.ndarray | None = None,
) -> np.ndarray:
    """The [C, H, W] float32 feature stack of one moment on an IRL window (default the door's;
    the policy and the dataset pass the frame's `Scene.window_at`).

    `robot_history` [S, 2] and `human_history` [S, N, 2] (N >= 1 humans): positions at every
    simulator step so far (the last row is now), `dt` seconds apart; `robot_goal`: [2];
    `human_heading` [N] (rad, where each human faces now): needed by HUMAN_FACING only.
    Channels as documented above.
    """
    if human_history.ndim != 3 or human_history.shape[1] < 1 or human_history.shape[2] != 2:
        raise ValueError(f"human_history must be [S, N >= 1, 2], got {list(human_history.shape)}")
    if Channel.HUMAN_FACING in feature_set.channels and (
        human_heading is None or np.shape(human_heading) != human_history.shape[1:2]
    ):
        raise ValueError(f"the {feature_set.value!r} features need human_heading [N={human_history.shape[1]}]")
    w = window or scene.window
    st = _static(scene, w)
    humans = human_history[-1]
    vel, speed, heading = _human_motion(human_history, dt)
    owner = _disk_owner(scene, w, humans)
    maps: dict[Channel, np.ndarray] = {Channel.R: st["rgb"][0], Channel.G: st["rgb"][1], Channel.B: st["rgb"][2]}
    for ch in feature_set.channels:
        if ch in maps:
            continue
        if ch is Channel.ROBOT_PAST:
            maps[ch] = _mark(w, robot_history)
        elif ch is Channel.HUMAN_PAST:
            maps[ch] = _mark(w, human_history.reshape(-1, 2))
        elif ch is Channel.HUMAN_HEADING:
            maps[ch] = _on_disks(owner, heading)
        elif ch is Channel.HUMAN_SPEED:
            maps[ch] = _on_disks(owner, speed)
        elif ch is Channel.ROBOT_GOAL:
            maps[ch] = _disk(w, window_goal(scene, w, robot_goal, robot_history[-1])).astype(np.float32)
        elif ch is Channel.ROBOT_RECENT:
            maps[ch] = _mark(w, *_trails(robot_history[:, None], dt))
        elif ch is Channel.HUMAN_RECENT:
            maps[ch] = _mark(w, *_trails(human_history, dt))
        elif ch in (Channel.HUMAN_VX, Channel.HUMAN_VY):
            maps[ch] = _on_disks(owner, vel[:, 0 if ch is Channel.HUMAN_VX else 1])
        elif ch in (Channel.HUMAN_FUTURE, Channel.HUMAN_CONTACT):
            r = scene.human_radius + (scene.robot_radius if ch is Channel.HUMAN_CONTACT else 0.0)
            maps[ch] = _futures(scene, w, humans, vel, r)
        elif ch is Channel.HUMAN_FACING:
            heading = np.asarray(human_heading, dtype=np.float64)
            ahead = WALK_SPEED * np.stack([np.cos(heading), np.sin(heading)], axis=-1)
            maps[ch] = _futures(scene, w, humans, ahead, scene.human_radius + scene.robot_radius)
        elif ch is Channel.GOAL_PROGRESS:
            maps[ch] = _goal_progress(scene, w, np.asarray(robot_goal, dtype=np.float64), robot_history[-1])
        elif ch is Channel.GOAL_DISTANCE:
            maps[ch] = _goal_distance(scene, w, np.asarray(robot_goal, dtype=np.float64))
        elif ch is Channel.FREE:
            maps[ch] = irl_free(scene, w).astype(np.float32)
    return np.stack([maps[ch] for ch in feature_set.channels])
