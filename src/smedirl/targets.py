"""Demonstration targets: the robot's next T grid actions from each frame.

Mode `actions` (default): the robot's future positions, one per 0.1 s tick, become a
4-connected cell path: a tick in which the robot stays in its cell is a "stay" action (so
waiting is in the target by construction), a move to a 4-neighbour is one action, and larger
moves (a diagonal, or two cells in one tick at 1.3 m/s) are split into single 4-connected
moves through free cells. Mode `distinct` is the authors' encoding: the next T distinct cells
(stays dropped), so a waiting frame's target points ahead; kept for the ablation. Paths are
clipped to the window and padded with "stay" (at the end of a demo or at the window's edge).
"""

from __future__ import annotations

import numpy as np

from smedirl.scene import Grid

TARGET_MODES = ("actions", "distinct")


def cell_steps(a: tuple[int, int], b: tuple[int, int], free: np.ndarray) -> list[tuple[int, int]] | None:
    """4-connected cells leading from a to b (b included, a excluded) through free cells.

    Moves the larger axis first where that stays free, else the other; None if neither does.
    """
    out: list[tuple[int, int]] = []
    cur = a
    while cur != b:
        dr, dc = b[0] - cur[0], b[1] - cur[1]
        options = []
        if dr:
            options.append((cur[0] + (1 if dr > 0 else -1), cur[1]))
        if dc:
            options.append((cur[0], cur[1] + (1 if dc > 0 else -1)))
        if abs(dc) > abs(dr):
            options.reverse()
        for nxt in options:
            if free[nxt]:
                break
        else:
            return None
        out.append(nxt)
        cur = nxt
    return out


def action_path(
    cells: np.ndarray, inside: np.ndarray, free: np.ndarray, horizon: int, mode: str = "actions"
) -> np.ndarray | None:
    """The target from `cells[0]`: [horizon + 1, 2] cells, or None if it would leave free space.

    `cells` [S, 2] are the robot's cells at every later tick (row 0 = now), `inside` [S] whether
    each lies in the window. The path stops at the window's edge and is padded with stays.
    """
    path = [(int(cells[0][0]), int(cells[0][1]))]
    for cell, ok in zip(cells[1:], inside[1:]):
        if len(path) > horizon or not ok:
            break
        target = (int(cell[0]), int(cell[1]))
        if target == path[-1]:
            if mode == "actions":
                path.append(target)
            continue
        steps = cell_steps(path[-1], target, free)
        if steps is None:
            return None
        path.extend(steps)
    path = path[: horizon + 1]
    path += [path[-1]] * (horizon + 1 - len(path))
    return np.asarray(path, dtype=np.int64)


def demo_targets(
    positions: np.ndarray, window: Grid, free: np.ndarray, horizon: int, mode: str
) -> tuple[np.ndarray, np.ndarray]:
    """Targets for every frame of a demo whose robot is in a free window cell.

    Returns (frames [N] int64 indices into `positions`, paths [N, horizon + 1, 2] int64).
    Frames whose target would cross an obstacle are dropped.
    """
    if mode not in TARGET_MODES:
        raise ValueError(f"target mode must be one of {TARGET_MODES}, got {mode!r}")
    cells = window.to_cell(positions)
    inside = window.contains(cells)
    ok_now = inside.copy()
    ok_now[inside] &= free[cells[inside, 0], cells[inside, 1]]
    frames, paths = [], []
    for t in np.flatnonzero(ok_now):
        path = action_path(cells[t:], inside[t:], free, horizon, mode)
        if path is not None:  # every cell of a path is free by construction
            frames.append(t)
            paths.append(path)
    if not paths:
        return np.zeros(0, np.int64), np.zeros((0, horizon + 1, 2), np.int64)
    return np.asarray(frames, np.int64), np.stack(paths)
