"""Tiny synthetic IRL datasets: a robot walking to a goal marked in feature channel 0."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from smedirl.irl.data import DatasetMeta, Samples, write_dataset
from smedirl.irl.mdp import MOVES

CHANNELS = tuple(f"ch{i}" for i in range(8))


def _walk(start, goal, free, steps, rng, wait_first=False):
    """A T-step path that moves greedily towards `goal` on free cells, sometimes staying."""
    cells = [tuple(start)]
    for step in range(steps):
        r, c = cells[-1]
        options = [
            (r + dr, c + dc)
            for dr, dc in MOVES[1:]
            if 0 <= r + dr < free.shape[0] and 0 <= c + dc < free.shape[1] and free[r + dr, c + dc]
        ]
        closer = [o for o in options if abs(o[0] - goal[0]) + abs(o[1] - goal[1]) < abs(r - goal[0]) + abs(c - goal[1])]
        if not closer or rng.random() < 0.15 or (wait_first and step == 0):
            cells.append((r, c))
        else:
            cells.append(closer[rng.integers(len(closer))])
    return cells


def synthetic_samples(
    rng: np.random.Generator, demos: int = 4, frames: int = 6, grid=(10, 12), horizon: int = 4, targets: int = 2
) -> Samples:
    """`demos` demonstrations of `frames` frames: channel 0 marks the goal, channel 1 the robot,
    a wall column with a gap splits the grid; target 0 walks to the goal (every third frame
    waits first), target 1 (weight 0.5)
    starts one cell off, and every third frame's extra target is padding (weight 0)."""
    h, w = grid
    free = np.ones(grid, dtype=bool)
    free[:, w // 2] = False
    free[h // 2 - 1 : h // 2 + 1, w // 2] = True
    n = demos * frames
    feats = rng.normal(0, 0.1, (n, len(CHANNELS), h, w)).astype(np.float32)
    paths = np.zeros((n, targets, horizon + 1, 2), dtype=np.int64)
    weight = np.ones((n, targets), dtype=np.float32)
    demo_ids, frame_ids = np.repeat(np.arange(demos), frames), np.tile(np.arange(frames), demos)
    for i in range(n):
        goal = (int(rng.integers(h)), w - 1 - int(rng.integers(2)))
        start = (int(rng.integers(h)), int(rng.integers(w // 2)))
        feats[i, 0, goal[0], goal[1]] = 1.0
        feats[i, 1, start[0], start[1]] = 1.0
        paths[i, 0] = _walk(start, goal, free, horizon, rng, wait_first=i % 3 == 1)
        near = (start[0], min(start[1] + 1, w // 2 - 1))
        paths[i, 1 % targets] = _walk(near, goal, free, horizon, rng) if targets > 1 else paths[i, 0]
        if targets > 1:
            weight[i, 1] = 0.0 if i % 3 == 0 else 0.5
    return Samples(
        features=torch.from_numpy(feats),
        paths=torch.from_numpy(paths),
        path_weight=torch.from_numpy(weight),
        free=torch.from_numpy(np.broadcast_to(free, (n, h, w)).copy()),
        demo=torch.from_numpy(demo_ids),
        frame=torch.from_numpy(frame_ids),
    )


def with_stops(samples: Samples) -> Samples:
    """`samples` plus the optional stop and goal tensors, in a pattern over the frames: frame
    i % 4 == 0 has no stop; 1: a 3.5 s stop begins at step 2 of target 0, in its cell; 2: a
    4 s stop begins beyond the horizon, in target 0's last cell; 3: a 2 s stop (below the
    default threshold) begins at step 1. goal_cell is target 0's last cell."""
    n, horizon = len(samples), samples.horizon
    last = samples.paths[:, 0, -1]
    kind = torch.arange(n) % 4
    stop_cell = torch.full((n, 2), -1, dtype=torch.int64)
    stop_cell[kind == 1] = samples.paths[kind == 1, 0, 2]
    stop_cell[kind == 2] = last[kind == 2]
    stop_cell[kind == 3] = samples.paths[kind == 3, 0, 1]
    stop_step = torch.tensor([-1, 2, horizon + 3, 1])[kind]
    stop_duration = torch.tensor([0.0, 3.5, 4.0, 2.0])[kind]
    return Samples(
        **samples.tensors(),
        stop_cell=stop_cell,
        stop_step=stop_step,
        stop_duration=stop_duration,
        goal_cell=last.clone(),
    )


@pytest.fixture
def samples(rng) -> Samples:
    """A 24-frame synthetic dataset (4 demos, T = 4, K = 2)."""
    return synthetic_samples(rng)


@pytest.fixture
def dataset_dir(tmp_path: Path, samples: Samples) -> Path:
    """The synthetic samples written to disk."""
    meta = DatasetMeta(
        channels=CHANNELS,
        horizon=samples.horizon,
        input_hash="test-hash",
        provenance={"made_by": "tests/irl/conftest.py"},
    )
    return write_dataset(tmp_path / "data", samples, meta)


@pytest.fixture
def stop_dataset_dir(tmp_path: Path, samples: Samples) -> Path:
    """The synthetic samples with the stop and goal tensors (`with_stops`) written to disk."""
    meta = DatasetMeta(channels=CHANNELS, horizon=samples.horizon, input_hash="test-hash-stops")
    return write_dataset(tmp_path / "data-stops", with_stops(samples), meta)
