"""Counter-stops and extrapolated demonstrations (smedirl.irl.augment)."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest
import torch

from smedirl.irl.augment import (
    augment_samples,
    counter_stop_paths,
    detect_stops,
    extrapolate,
    geodesic_distance,
    near_human,
    next_stops,
)
from smedirl.irl.data import Samples

from .conftest import with_stops

DT = 0.1


def _trajectory(segments, rng):
    """Positions [S, 2] from (seconds, speed m/s along x) segments, with 5 mm jitter."""
    pos, x = [], 0.0
    for seconds, speed in segments:
        for _ in range(round(seconds / DT)):
            x += speed * DT
            pos.append((x, 1.0))
    return np.asarray(pos) + rng.normal(0, 0.005, (len(pos), 2))


def test_a_stop_of_3_5_s_is_found_and_one_of_2_s_is_not(rng):
    pos = _trajectory([(2, 1.0), (3.5, 0.0), (2, 1.0), (2, 0.0), (2, 1.0)], rng)
    stops = detect_stops(pos, DT, 3.0)
    assert len(stops) == 1
    start, end = stops[0]
    assert abs(start - 19) <= 1 and abs(end - 54) <= 1  # ticks 19..54 stand at x = 2 m
    assert (end - start) * DT >= 3.0
    shorter = detect_stops(pos, DT, min_duration=1.5)  # a lower threshold finds the 2 s one too
    assert len(shorter) == 2 and shorter[0] == stops[0]
    assert abs(shorter[1][0] - 74) <= 1 and abs(shorter[1][1] - 94) <= 1


def test_turning_in_place_is_a_stop_and_a_slow_crawl_is_not(rng):
    spin = np.linspace(0, 6 * np.pi, 40)  # heading spins 3 turns; the tracked point wobbles 1 cm
    spinning = np.stack((2 + 0.01 * np.cos(spin), 1 + 0.01 * np.sin(spin)), axis=1)
    pos = np.concatenate((_trajectory([(1, 1.0)], rng), spinning, _trajectory([(1, 1.0)], rng) + [2, 0]))
    assert [(s, e) for s, e in detect_stops(pos, DT, 3.0)] == [(10, 49)]
    crawl = _trajectory([(6, 0.05)], rng)  # 5 cm/s, steady, for 6 s
    assert detect_stops(crawl, DT, 3.0) == []
    assert len(detect_stops(_trajectory([(6, 0.005)], rng), DT, 3.0)) == 1  # 5 mm/s: still
    with pytest.raises(ValueError, match="positions"):
        detect_stops(np.zeros((5, 3)), DT, 3.0)


def test_next_stops_gives_ticks_until_each_stop():
    ticks, start, duration = next_stops([(3, 6), (9, 12)], 15, DT)
    assert ticks.tolist() == [3, 2, 1, 0, 0, 0, 0, 2, 1, 0, 0, 0, 0, -1, -1]
    assert start.tolist() == [3] * 7 + [9] * 6 + [-1] * 2
    assert duration[:7] == pytest.approx(0.3) and duration[7:13] == pytest.approx(0.3)
    assert (duration[13:] == 0).all()


def test_counter_stop_paths_cut_at_the_stop_cell_and_stay():
    path = torch.tensor([[0, 0], [0, 1], [0, 2], [1, 2], [2, 2], [2, 3]])  # T = 5
    paths = path.expand(4, 6, 2)
    cells = torch.tensor([[0, 2], [5, 5], [0, 2], [0, 2]])
    steps = torch.tensor([2, 3, -1, 6])  # reached at 2; cell never on the path; none; too late
    cut = counter_stop_paths(paths, cells, steps)
    assert cut[0].tolist() == [[0, 0], [0, 1], [0, 2], [0, 2], [0, 2], [0, 2]]
    assert cut[1].tolist() == [[0, 0], [0, 1], [0, 2], [1, 2], [1, 2], [1, 2]]  # falls back on step 3
    assert torch.equal(cut[2:], paths[2:])


def _bfs(free, goal):
    """Plain Python breadth-first search: step counts to `goal`, -1 unreachable."""
    h, w = free.shape
    dist = -np.ones((h, w), dtype=int)
    dist[goal] = 0
    todo = deque([goal])
    while todo:
        r, c = todo.popleft()
        for nr, nc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
            if 0 <= nr < h and 0 <= nc < w and free[nr, nc] and dist[nr, nc] < 0:
                dist[nr, nc] = dist[r, c] + 1
                todo.append((nr, nc))
    return dist


def _door_map(h=16, w=20):
    free = torch.ones((h, w), dtype=torch.bool)
    free[:, w // 2] = False
    free[h // 2 - 1 : h // 2 + 1, w // 2] = True  # a two-cell door
    free[2:5, 3:6] = False  # an obstacle
    return free


def test_geodesic_distance_matches_a_plain_bfs(rng):
    free = torch.from_numpy(rng.random((3, 9, 11)) > 0.3)
    goal = torch.tensor([[0, 0], [4, 5], [8, 10]])
    free[torch.arange(3), goal[:, 0], goal[:, 1]] = True
    dist = geodesic_distance(free, goal)
    for i in range(3):
        assert dist[i].tolist() == _bfs(free[i].numpy(), tuple(goal[i].tolist())).tolist()


def extrapolated_paths(free, start_cell, goal_cell, **options):
    """One frame's valid extrapolated demonstrations [m, T + 1, 2]."""
    start = torch.as_tensor(start_cell).view(1, 2)
    goal = torch.as_tensor(goal_cell).view(1, 2)
    paths, valid = extrapolate(free.unsqueeze(0), start, goal, **options)
    return paths[0][valid[0]]


def test_extrapolated_paths_are_connected_free_shortest_and_seeded():
    free = _door_map()
    start, goal = (6, 3), (9, 16)
    paths = extrapolated_paths(
        free, start, goal, generator=torch.Generator().manual_seed(4), n=6, radius_cells=3.0, horizon=12
    )
    assert paths.shape == (6, 13, 2)
    assert len({tuple(p[0].tolist()) for p in paths}) == 6  # distinct starts
    assert not any(p[0].tolist() == list(start) for p in paths)
    steps = (paths[:, 1:] - paths[:, :-1]).abs().sum(-1)
    assert (steps <= 1).all()  # 4-connected or stay
    assert free[paths[..., 0], paths[..., 1]].all()
    assert (((paths[:, 0] - torch.tensor(start)) ** 2).sum(-1) <= 9).all()
    dist = torch.from_numpy(_bfs(free.numpy(), goal))
    along = dist[paths[..., 0], paths[..., 1]]  # [6, 13]
    assert ((along[:, 1:] == along[:, :-1] - 1) | ((along[:, 1:] == 0) & (along[:, :-1] == 0))).all()
    again = extrapolated_paths(
        free, start, goal, generator=torch.Generator().manual_seed(4), n=6, radius_cells=3.0, horizon=12
    )
    other = extrapolated_paths(
        free, start, goal, generator=torch.Generator().manual_seed(5), n=6, radius_cells=3.0, horizon=12
    )
    assert torch.equal(paths, again) and not torch.equal(paths, other)


def test_extrapolation_reaches_the_goal_then_stays_and_handles_odd_goals():
    free = _door_map()
    paths = extrapolated_paths(
        free, (8, 12), (8, 13), generator=torch.Generator().manual_seed(0), n=4, radius_cells=1.5, horizon=10
    )
    assert (paths[:, -1] == torch.tensor([8, 13])).all()  # 1-3 moves, then stays
    walled = extrapolated_paths(
        free, (8, 12), (0, 10), generator=torch.Generator().manual_seed(0), n=3, radius_cells=2.0, horizon=40
    )  # (0, 10) is in the wall
    assert free[walled[:, -1, 0], walled[:, -1, 1]].all()
    assert (walled[:, -1] != torch.tensor([0, 10])).any(-1).all()
    cramped = torch.zeros((6, 6), dtype=torch.bool)
    cramped[2, 1:4] = True  # 3 free cells: only 2 starts besides the robot's own
    few = extrapolated_paths(
        cramped, (2, 2), (2, 3), generator=torch.Generator().manual_seed(0), n=6, radius_cells=5.0, horizon=10
    )
    assert len(few) == 2 and cramped[few[..., 0], few[..., 1]].all()


def test_extrapolate_runs_batched_over_frames():
    free = _door_map().expand(3, 16, 20)
    start = torch.tensor([[6, 3], [8, 12], [0, 0]])
    goal = torch.tensor([[9, 16], [8, 13], [15, 19]])
    paths, valid = extrapolate(
        free, start, goal, generator=torch.Generator().manual_seed(2), n=5, radius_cells=5.0, horizon=10
    )
    assert paths.shape == (3, 5, 11, 2) and valid.all()
    assert free[0][paths[valid][..., 0], paths[valid][..., 1]].all()
    with pytest.raises(ValueError, match="inside"):
        extrapolate(free, start + 20, goal, generator=torch.Generator(), n=6, radius_cells=5.0, horizon=10)


def test_augment_samples_cuts_only_counted_stops_and_appends_targets(samples):
    s = with_stops(samples)
    gen = torch.Generator().manual_seed(0)
    cut = augment_samples(s, counter_stops=True, extrapolate_n=0, radius_cells=3.0, stop_threshold=3.0, generator=gen)
    horizon = samples.horizon
    for i in range(len(s)):
        path = s.paths[i, 0].tolist()
        expected = path
        if i % 4 == 1:  # the 3.5 s stop at step 2; frames 2 (beyond T) and 3 (2 s) stay as they are
            c = path.index(s.stop_cell[i].tolist())
            expected = path[: c + 1] + [path[c]] * (horizon - c)
        assert cut.paths[i, 0].tolist() == expected, i
    assert torch.equal(cut.paths[:, 1:], s.paths[:, 1:]) and torch.equal(cut.path_weight, s.path_weight)
    grown = augment_samples(
        s, counter_stops=False, extrapolate_n=3, radius_cells=3.0, stop_threshold=3.0, generator=gen
    )
    assert grown.paths.shape[1] == s.paths.shape[1] + 3 and torch.equal(grown.paths[:, :2], s.paths)
    extra_weight = grown.path_weight[:, 2:]
    assert extra_weight.sum() > 0 and set(extra_weight.unique().tolist()) <= {0.0, 1.0}
    ends = grown.paths[:, 2:, -1]  # towards the counted stop's cell, else goal_cell
    goal = torch.where(((s.stop_step >= 0) & (s.stop_duration >= 3.0)).unsqueeze(1), s.stop_cell, s.goal_cell)
    dist = geodesic_distance(s.free, goal)
    n = torch.arange(len(s)).unsqueeze(1)
    start_d = dist[n, grown.paths[:, 2:, 0, 0], grown.paths[:, 2:, 0, 1]]
    end_d = dist[n, ends[..., 0], ends[..., 1]]
    used = grown.path_weight[:, 2:] > 0
    assert torch.equal(end_d[used], (start_d[used] - horizon).clamp(min=0))


def test_near_human_marks_the_cells_within_the_clearance_of_its_path():
    path = torch.tensor([[[[5.0, 5.0]], [[5.0, 8.0]]]])  # [M = 1, T + 1 = 2, 1 human, 2]: 3 cells along a row
    m = near_human(path, (12, 14), 2.0)[0]
    rows, cols = torch.meshgrid(torch.arange(12), torch.arange(14), indexing="ij")
    d = torch.minimum(torch.hypot(rows - 5.0, cols - 5.0), torch.hypot(rows - 5.0, cols - 8.0))
    assert torch.equal(m, d < 2.0)
    assert m[5, 5] and m[5, 8] and not m[5, 7 + 3] and not m[2, 6]


def test_near_human_marks_every_human_and_skips_padding():
    path = torch.tensor([[[[2.0, 2.0], [9.0, 10.0], [float("nan")] * 2]]])  # two humans, one padding slot
    m = near_human(path, (12, 14), 1.5)[0]
    rows, cols = torch.meshgrid(torch.arange(12), torch.arange(14), indexing="ij")
    d = torch.minimum(torch.hypot(rows - 2.0, cols - 2.0), torch.hypot(rows - 9.0, cols - 10.0))
    assert torch.equal(m, d < 1.5) and m[2, 2] and m[9, 10]
    assert torch.equal(near_human(path[:, :, :1], (12, 14), 1.5)[0], torch.hypot(rows - 2.0, cols - 2.0) < 1.5)


def test_human_aware_extrapolation_keeps_clear_of_every_human(samples):
    """Human 0 in the wall's gap; human 1, per frame, where the walks aware of human 0 alone
    start: aware of both, they avoid both. A NaN padding slot changes nothing."""
    s = with_stops(samples)
    h, w = s.grid
    first = torch.tensor([h / 2 - 0.5, w // 2], dtype=torch.float32).expand(len(s), s.horizon + 1, 1, 2)
    kwargs = dict(counter_stops=False, extrapolate_n=4, radius_cells=4.0, stop_threshold=3.0, human_clearance=2.0)
    alone = augment_samples(
        Samples(**s.tensors(), human_path=first.clone()), generator=torch.Generator().manual_seed(1), **kwargs
    )
    valid = alone.path_weight[:, 2] > 0
    assert valid.any()
    second = torch.where(valid.view(-1, 1), alone.paths[:, 2, 0].float(), torch.tensor([-100.0, -100.0]))
    human = torch.cat([first, second.view(-1, 1, 1, 2).expand(len(s), s.horizon + 1, 1, 2)], dim=2)
    both = augment_samples(
        Samples(**s.tensors(), human_path=human.clone()), generator=torch.Generator().manual_seed(1), **kwargs
    )
    n = torch.arange(len(s)).view(-1, 1, 1)
    used, cells = both.path_weight[:, 2:] > 0, both.paths[:, 2:]
    assert used.any()
    for k in range(2):
        blocked = near_human(human[:, :, k : k + 1], s.grid, 2.0)
        assert not blocked[n, cells[..., 0], cells[..., 1]][used].any()  # clear of human k
    padded = torch.cat([first, torch.full_like(first, torch.nan)], dim=2)
    again = augment_samples(
        Samples(**s.tensors(), human_path=padded), generator=torch.Generator().manual_seed(1), **kwargs
    )
    assert torch.equal(again.paths, alone.paths) and torch.equal(again.path_weight, alone.path_weight)


def test_human_aware_extrapolation_keeps_clear_of_the_human(samples):
    s = with_stops(samples)
    h, w = s.grid
    # the human stands in the wall's gap (the only way across) for the whole window
    gap = torch.tensor([h / 2 - 0.5, w // 2], dtype=torch.float32)
    human = gap.expand(len(s), s.horizon + 1, 1, 2).clone()
    s = Samples(**s.tensors(), human_path=human)
    kwargs = dict(counter_stops=False, extrapolate_n=4, radius_cells=4.0, stop_threshold=3.0)
    blind = augment_samples(s, generator=torch.Generator().manual_seed(1), **kwargs)
    aware = augment_samples(s, generator=torch.Generator().manual_seed(1), human_clearance=2.0, **kwargs)
    blocked = near_human(human, s.grid, 2.0)
    n = torch.arange(len(s)).view(-1, 1, 1)
    used = aware.path_weight[:, 2:] > 0
    cells = aware.paths[:, 2:]
    on_blocked = blocked[n, cells[..., 0], cells[..., 1]]  # [N, 4, T + 1]
    assert used.any() and not on_blocked[used].any()
    blind_on = blocked[n, blind.paths[:, 2:, :, 0], blind.paths[:, 2:, :, 1]]
    assert blind_on[blind.path_weight[:, 2:] > 0].any()  # the paper's walk straight through it
