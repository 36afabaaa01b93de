"""S-MEDIRL's demonstration augmentations: counter-stops and extrapolated demonstrations.

Pure functions. Trajectories are positions [S, 2] in metres, one per tick of dt seconds.
Cell paths are int64 [..., T + 1, 2] (row, col) on the window grid of `smedirl.irl.data`;
consecutive cells are equal (stay) or 4-adjacent.

- Counter-stops (paper, "Smooth MEDIRL"): where the demonstrated robot stays still for at
  least a threshold (3 s), the targets of the frames before and at the stop are cut at the
  stop cell and padded with stay, so the model learns to pause. `detect_stops` finds stops
  from translation alone (turning in place neither hides nor fakes one), `next_stops` turns
  them into the per-frame tensors a dataset stores, `counter_stop_paths` cuts targets.
- Extrapolated demonstrations: extra targets from random free cells near the robot that
  follow a static shortest path towards the robot's next stopping point (as the authors'
  code does), sharing their frame's input. `extrapolated_paths` (one frame) and
  `extrapolate` (a batch of frames). Human-aware (our addition, off by default): cells
  within a clearance of where the human is over the frame's window (`near_human`) are taken
  out of the map they start in and walk on, so that they show the reward the way the expert
  goes, around the human, and not straight through it.

`augment_samples` applies both to a dataset's frames, as the trainer does once per run.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import torch
import torch.nn.functional as F
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import shortest_path

from smedirl.irl.data import Samples
from smedirl.irl.mdp import MOVES

#: Translation (metres) within which an agent counts as standing still.
STOP_RADIUS = 0.05


def detect_stops(
    positions: np.ndarray, dt: float, min_duration: float, radius: float = STOP_RADIUS
) -> list[tuple[int, int]]:
    """Stops of a trajectory: [(start_step, end_step)], inclusive, in time order.

    A stop is a maximal run of ticks start..end whose positions all lie within `radius`
    metres of the position at `start`, lasting (end - start) * dt >= `min_duration` seconds.
    Only translation is looked at, so turning in place (the tracked point may wobble by a
    centimetre or two) is a stop, and a slow crawl is not unless it stays inside `radius`
    for the whole duration, i.e. is slower than radius / min_duration (1.7 cm/s for 3 s
    stops). The default radius, half a 0.1 m cell, tolerates the simulator's jitter.
    """
    pos = np.asarray(positions, dtype=float)
    if pos.ndim != 2 or pos.shape[1] != 2 or not np.isfinite(pos).all():
        raise ValueError(f"positions must be a finite [S, 2] array, got shape {pos.shape}")
    if not (dt > 0 and min_duration > 0 and radius > 0):
        raise ValueError(f"dt, min_duration and radius must be > 0, got {dt}, {min_duration}, {radius}")
    need = int(np.ceil(min_duration / dt - 1e-9))  # ticks a stop must span
    stops, start = [], 0
    while start + need < len(pos):
        far = np.linalg.norm(pos[start:] - pos[start], axis=1) > radius
        end = start + (int(far.argmax()) if far.any() else len(far)) - 1
        if end - start >= need:
            stops.append((start, end))
            start = end + 1
        else:
            start += 1
    return stops


def next_stops(stops: list[tuple[int, int]], n_steps: int, dt: float) -> tuple[np.ndarray, ...]:
    """Per tick, the stop that is under way or comes next: (ticks, start, duration), each [S].

    ticks: int64, ticks until that stop begins (0 inside a stop, -1 when none follows);
    start: int64, its start step (-1 when none); duration: float64 seconds (0 when none).
    A dataset's `stop_step` is `ticks` and its `stop_cell` the window cell of
    positions[start] (see `smedirl.irl.data`).
    """
    ticks = np.full(n_steps, -1, dtype=np.int64)
    start = np.full(n_steps, -1, dtype=np.int64)
    duration = np.zeros(n_steps)
    previous_end = -1
    for first, last in stops:
        span = slice(previous_end + 1, min(last, n_steps - 1) + 1)
        steps = np.arange(span.start, span.stop)
        ticks[span] = np.maximum(first - steps, 0)
        start[span], duration[span] = first, (last - first) * dt
        previous_end = last
    return ticks, start, duration


def counter_stop_paths(paths: torch.Tensor, stop_cell: torch.Tensor, stop_step: torch.Tensor) -> torch.Tensor:
    """Targets [N, T + 1, 2] cut at the stop cell and padded with stay.

    Frames with 0 <= stop_step [N] <= T (the stop begins within the window) are cut at the
    first step their path is in stop_cell [N, 2], or, if it never is (a diagonal split into
    two moves may shift a step), at step stop_step; every later step stays there. Other
    frames come back unchanged. A cut path is a prefix of the original plus stays, so it is
    as connected and free as the original.
    """
    n, steps, _ = paths.shape
    horizon = steps - 1
    active = (stop_step >= 0) & (stop_step <= horizon)
    at_stop = (paths == stop_cell.unsqueeze(1)).all(dim=-1)  # [N, T + 1]
    cut = torch.where(at_stop.any(dim=1), at_stop.int().argmax(dim=1), stop_step.clamp(0, horizon))
    cut = torch.where(active, cut, horizon)
    keep = torch.minimum(torch.arange(steps, device=paths.device).expand(n, steps), cut.unsqueeze(1))
    return paths.gather(1, keep.unsqueeze(-1).expand(n, steps, 2))


def _grid_graph(free: np.ndarray) -> coo_matrix:
    """The 4-connected graph [H*W, H*W] between free cells of one mask [H, W] (cell r*W + c)."""
    h, w = free.shape
    index = np.arange(h * w).reshape(h, w)
    across, down = free[:, :-1] & free[:, 1:], free[:-1] & free[1:]
    src = np.concatenate((index[:, :-1][across], index[:-1][down]))
    dst = np.concatenate((index[:, 1:][across], index[1:][down]))
    return coo_matrix((np.ones(len(src)), (src, dst)), shape=(h * w, h * w))


def geodesic_distance(free: torch.Tensor, goal: torch.Tensor) -> torch.Tensor:
    """4-connected step counts int64 [M, H, W] from every cell of free [M, H, W] to goal [M, 2]
    (a free cell); -1 where the goal cannot be reached (walls included).

    Breadth-first search (scipy's csgraph, in C), once per distinct free mask and goal: the
    frames of a demonstration share their map and often their goal.
    """
    m, h, w = free.shape
    masks, mask_id = torch.unique(free.reshape(m, -1).cpu(), dim=0, return_inverse=True)
    masks, mask_id = masks.numpy(), mask_id.numpy()
    flat_goal = (goal[:, 0] * w + goal[:, 1]).cpu().numpy()
    out = np.full((m, h * w), -1, dtype=np.int64)
    for i, mask in enumerate(masks):
        rows = np.flatnonzero(mask_id == i)
        sources, which = np.unique(flat_goal[rows], return_inverse=True)
        dist = shortest_path(_grid_graph(mask.reshape(h, w)), directed=False, unweighted=True, indices=sources)
        out[rows] = np.where(np.isfinite(dist), dist, -1).astype(np.int64)[which.reshape(-1)]
    return torch.from_numpy(out).view(m, h, w)


def _nearest_free(free: torch.Tensor, cells: torch.Tensor) -> torch.Tensor:
    """The free cell [M, 2] nearest (Euclidean) to each of cells [M, 2]."""
    m, h, w = free.shape
    rows = torch.arange(h, device=free.device).view(1, h, 1)
    cols = torch.arange(w, device=free.device).view(1, 1, w)
    d2 = (rows - cells[:, 0].view(m, 1, 1)) ** 2 + (cols - cells[:, 1].view(m, 1, 1)) ** 2
    flat = d2.masked_fill(~free, h * h + w * w).view(m, -1).argmin(dim=1)
    return torch.stack((flat // w, flat % w), dim=1)


def _descend(dist: torch.Tensor, start: torch.Tensor, horizon: int, generator: torch.Generator) -> torch.Tensor:
    """Paths [M, n, T + 1, 2] from start [M, n, 2] down the distance fields [M, H, W]: each
    step moves to a 4-neighbour one step closer (ties broken at random), staying at the goal."""
    m, h, w = dist.shape
    n = start.shape[1]
    moves = torch.tensor(MOVES[1:], device=dist.device)  # the four moves, stay left out
    padded = F.pad(dist, (1, 1, 1, 1), value=-1).view(m, 1, -1)
    frames = torch.arange(m, device=dist.device).view(m, 1)
    cells = [start]
    for _ in range(horizon):
        here = dist[frames, cells[-1][..., 0], cells[-1][..., 1]]  # [M, n]
        nxt = cells[-1].unsqueeze(2) + moves  # [M, n, 4, 2]
        flat = ((nxt[..., 0] + 1) * (w + 2) + nxt[..., 1] + 1).view(m, 1, -1)
        around = padded.gather(2, flat).view(m, n, 4)
        closer = (around == (here - 1).unsqueeze(-1)) & (here > 0).unsqueeze(-1)
        keys = torch.rand((m, n, 4), generator=generator, device=dist.device).masked_fill(~closer, -1)
        choice = keys.argmax(dim=-1)
        step = moves[choice] * closer.any(dim=-1, keepdim=True)
        cells.append(cells[-1] + step)
    return torch.stack(cells, dim=2)


def near_human(human_path: torch.Tensor, grid: tuple[int, int], clearance: float) -> torch.Tensor:
    """bool [M, H, W]: cells whose centre lies within `clearance` cells of any human's position
    at any tick, human_path [M, T + 1, P, 2] (window cell coordinates; a NaN slot, padding, is
    near no cell: NaN compares False)."""
    h, w = grid
    rows = torch.arange(h, dtype=torch.float32).view(1, h, 1)
    cols = torch.arange(w, dtype=torch.float32).view(1, 1, w)
    out = torch.zeros((human_path.shape[0], h, w), dtype=torch.bool)
    for k in range(human_path.shape[1]):  # one [M, H, W] test per tick and human keeps memory small
        for p in range(human_path.shape[2]):
            r, c = human_path[:, k, p, 0].view(-1, 1, 1), human_path[:, k, p, 1].view(-1, 1, 1)
            out |= (rows - r) ** 2 + (cols - c) ** 2 < clearance**2
    return out


def extrapolate(
    free: torch.Tensor,
    start: torch.Tensor,
    goal: torch.Tensor,
    *,
    generator: torch.Generator,
    n: int,
    radius_cells: float,
    horizon: int,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Extrapolated demonstrations of M frames: (paths [M, n, T + 1, 2], valid [M, n] bool).

    Per frame, n distinct random free cells within `radius_cells` (Euclidean, cells; 5 = the
    paper's 0.5 m at 0.1 m cells) of the robot's cell start [M, 2], itself excluded, from
    which goal [M, 2] can be reached, each followed T moves down a static 4-connected shortest
    path on free [M, H, W] towards the goal (the robot's next stopping point, or another
    fallback the caller picks), then staying there. A goal on a non-free cell is moved to the
    nearest free one. Where fewer than n starts qualify the rest are invalid (any in-grid
    cells; weight them 0). CPU tensors; deterministic given `generator`.
    """
    m, h, w = free.shape
    if start.shape != (m, 2) or goal.shape != (m, 2) or not 1 <= n <= h * w or horizon < 1:
        raise ValueError(f"start and goal must be [{m}, 2], 1 <= n <= {h * w} and horizon >= 1")
    if ((start < 0) | (goal < 0) | (start >= torch.tensor([h, w])) | (goal >= torch.tensor([h, w]))).any():
        raise ValueError(f"start and goal cells must lie inside the {h}x{w} grid")
    dist = geodesic_distance(free, _nearest_free(free, goal))
    rows = torch.arange(h).view(1, h, 1) - start[:, 0].view(m, 1, 1)
    cols = torch.arange(w).view(1, 1, w) - start[:, 1].view(m, 1, 1)
    near = rows**2 + cols**2 <= radius_cells**2
    candidate = near & free & (dist >= 0) & ((rows != 0) | (cols != 0))
    keys = torch.rand((m, h * w), generator=generator).masked_fill(~candidate.view(m, -1), -1)
    top, pick = keys.topk(n, dim=1)
    cells = torch.stack((pick // w, pick % w), dim=-1)
    return _descend(dist, cells, horizon, generator), top >= 0


def augment_samples(
    samples: Samples,
    *,
    counter_stops: bool,
    extrapolate_n: int,
    radius_cells: float,
    stop_threshold: float,
    generator: torch.Generator,
    human_clearance: float = 0.0,
) -> Samples:
    """S-MEDIRL's training targets for `samples`: a copy with new paths and path_weight.

    A stop counts when it lasts at least `stop_threshold` seconds (samples.stop_duration).
    With `counter_stops`, target 0 of every frame whose counted stop begins within the window
    is cut there (`counter_stop_paths`). With `extrapolate_n` > 0, that many extrapolated
    demonstrations (`extrapolate`, towards the counted stop's cell, else towards goal_cell)
    are appended with weight 1 (0 where invalid), so K grows by `extrapolate_n`. With
    `human_clearance` > 0 (cells) they are human-aware: they start and walk only on free cells
    outside `near_human` of every human of the frame's human_path. Needs the optional stop tensors, goal_cell
    for extrapolation and human_path for human-aware extrapolation (`smedirl.irl.data`).
    """
    paths, weight = samples.paths, samples.path_weight
    stop_cell = _required(samples.stop_cell, "stop_cell")
    stop_step = _required(samples.stop_step, "stop_step")
    counted = (stop_step >= 0) & (_required(samples.stop_duration, "stop_duration") >= stop_threshold)
    if counter_stops:
        step = stop_step.masked_fill(~counted, -1)
        paths = paths.clone()
        paths[:, 0] = counter_stop_paths(paths[:, 0], stop_cell, step)
    if extrapolate_n > 0:
        goal = torch.where(counted.unsqueeze(1), stop_cell, _required(samples.goal_cell, "goal_cell"))
        free = samples.free
        if human_clearance > 0:
            human_path = _required(samples.human_path, "human_path")
            free = free & ~near_human(human_path, samples.grid, human_clearance)
        extra, valid = extrapolate(
            free,
            samples.paths[:, 0, 0],
            goal,
            generator=generator,
            n=extrapolate_n,
            radius_cells=radius_cells,
            horizon=samples.horizon,
        )
        paths = torch.cat((paths, extra), dim=1)
        weight = torch.cat((weight, valid.to(weight.dtype)), dim=1)
    return replace(samples, paths=paths, path_weight=weight)


def _required(tensor: torch.Tensor | None, name: str) -> torch.Tensor:
    """An optional tensor of `Samples` that `augment_samples` needs; a clear error if absent."""
    if tensor is None:
        raise ValueError(f"augment_samples needs the optional tensor {name} (see smedirl.irl.data)")
    return tensor
