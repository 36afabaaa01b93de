"""Path helpers: actions, demo visitation, likelihood, most likely and sampled paths."""

from __future__ import annotations

import itertools

import pytest
import torch

from smedirl.irl.mdp import MOVES, Action, soft_value_iteration
from smedirl.irl.paths import (
    demo_visitation,
    first_action_correct,
    most_likely_path,
    path_actions,
    path_log_likelihood,
    sample_path,
    step_policy,
)


def test_path_actions_and_jumps():
    path = torch.tensor([[2, 2], [1, 2], [1, 2], [2, 2], [2, 1], [2, 2]])
    assert path_actions(path).tolist() == [Action.UP, Action.STAY, Action.DOWN, Action.LEFT, Action.RIGHT]
    with pytest.raises(ValueError, match="4-adjacent"):
        path_actions(torch.tensor([[0, 0], [1, 1]]))
    with pytest.raises(ValueError, match="4-adjacent"):
        path_actions(torch.tensor([[0, 0], [0, 2]]))


def test_demo_visitation_counts_every_step():
    paths = torch.tensor([[[[0, 0], [0, 1], [0, 1], [1, 1]]]])  # [1, 1, 4, 2]
    mu = demo_visitation(paths, (2, 3))
    assert mu.shape == (1, 1, 2, 3)
    assert mu[0, 0].tolist() == [[1, 2, 0], [0, 1, 0]]


def test_log_likelihood_is_sum_of_log_policy():
    gen = torch.Generator().manual_seed(3)
    reward = 2 * torch.randn((2, 5, 5), generator=gen, dtype=torch.float64)
    free = torch.ones(2, 5, 5, dtype=torch.bool)
    free[:, 1, 3] = False
    soft = soft_value_iteration(reward, free, 4)
    paths = torch.tensor([[[[2, 2], [2, 3], [3, 3], [3, 3], [3, 4]]], [[[0, 0], [0, 0], [1, 0], [1, 1], [2, 1]]]])
    actions = path_actions(paths)
    direct = torch.zeros(2, 1, dtype=torch.float64)
    for t in range(4):
        probs = step_policy(soft, t, paths[:, :, t])  # [B, K, 5]
        direct += probs.gather(2, actions[:, :, t : t + 1])[..., 0].log()
    torch.testing.assert_close(path_log_likelihood(reward, soft.value, paths), direct)


def test_most_likely_path_is_the_best_path_by_brute_force():
    gen = torch.Generator().manual_seed(5)
    h, w, horizon = 4, 4, 3
    reward = torch.randn((3, h, w), generator=gen)
    free = torch.rand((3, h, w), generator=gen) > 0.25
    start = torch.tensor([[1, 1], [0, 3], [2, 0]])
    free[torch.arange(3), start[:, 0], start[:, 1]] = True
    found = most_likely_path(reward, free, start, horizon)
    for b in range(3):
        best = -float("inf")
        for actions in itertools.product(range(5), repeat=horizon):
            cells, ok = [tuple(start[b].tolist())], True
            for a in actions:
                r, c = cells[-1][0] + MOVES[a][0], cells[-1][1] + MOVES[a][1]
                if a != Action.STAY and not (0 <= r < h and 0 <= c < w and free[b, r, c]):
                    ok = False
                    break
                cells.append((r, c) if a != Action.STAY else cells[-1])
            if ok:
                best = max(best, sum(reward[b, r, c].item() for r, c in cells))
        got = sum(reward[b, r, c].item() for r, c in found[b].tolist())
        assert got == pytest.approx(best, abs=1e-5)
        path_actions(found[b])  # 4-connected
        assert free[b, found[b][:, 0], found[b][:, 1]].all()


def test_sampled_paths_follow_the_policy_and_the_generator():
    reward = torch.zeros(1, 3, 3)
    reward[0, 0, 2] = 3.0
    free = torch.ones(1, 3, 3, dtype=torch.bool)
    free[0, 1, 1] = False
    soft = soft_value_iteration(reward, free, 4)
    start = torch.tensor([[1, 0]])
    first = [sample_path(soft, start, torch.Generator().manual_seed(s)) for s in range(400)]
    again = sample_path(soft, start, torch.Generator().manual_seed(0))
    assert torch.equal(first[0], again)
    for path in first:
        path_actions(path[0])
        assert free[0, path[0, :, 0], path[0, :, 1]].all()
    # The first action's empirical frequencies match pi_0(. | start).
    counts = torch.bincount(torch.stack([path_actions(p[0])[0] for p in first]), minlength=5)
    probs = step_policy(soft, 0, start.view(1, 1, 2))[0, 0]
    assert probs[Action.RIGHT] == 0  # (1, 1) is a wall
    torch.testing.assert_close(counts / 400.0, probs, atol=0.08, rtol=0)


def test_first_action_correct_counts_ties_as_wrong():
    free = torch.ones(2, 3, 3, dtype=torch.bool)
    reward = torch.zeros(2, 3, 3)
    reward[1, 0, 1] = 2.0  # frame 1: up from the centre is best
    soft = soft_value_iteration(reward, free, 1)  # one step: a flat reward ties all actions
    up = torch.tensor([[1, 1], [0, 1]])
    stay = torch.tensor([[1, 1], [1, 1]])
    paths = torch.stack([torch.stack([up, stay]), torch.stack([up, stay])])  # [2, 2, 2, 2]
    hit = first_action_correct(soft, paths)
    assert hit.tolist() == [[False, False], [True, False]]
