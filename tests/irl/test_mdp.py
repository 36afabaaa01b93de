"""The MaxEnt math against a naive loop over states, autograd, and its invariants."""

from __future__ import annotations

import math

import pytest
import torch

from smedirl.irl.mdp import (
    MOVES,
    Action,
    SoftPolicy,
    expected_visitation,
    maxent_loss,
    soft_value_iteration,
    valid_moves,
)
from smedirl.irl.paths import demo_visitation, path_log_likelihood


def naive_soft_vi(reward: list[list[float]], free: list[list[bool]], horizon: int):
    """Eq. (1)-(4) one state at a time: policy[t][a][i][j], value[t][i][j]."""
    h, w = len(reward), len(reward[0])
    value = [[[0.0] * w for _ in range(h)] for _ in range(horizon + 1)]
    policy = [[[[0.0] * w for _ in range(h)] for _ in MOVES] for _ in range(horizon)]
    value[horizon] = [row[:] for row in reward]
    for t in reversed(range(horizon)):
        for i in range(h):
            for j in range(w):
                q = {}
                for a, (di, dj) in enumerate(MOVES):
                    ni, nj = i + di, j + dj
                    if a == Action.STAY:
                        q[a] = value[t + 1][i][j]
                    elif 0 <= ni < h and 0 <= nj < w and free[ni][nj]:
                        q[a] = value[t + 1][ni][nj]
                top = max(q.values())
                z = sum(math.exp(v - top) for v in q.values())
                value[t][i][j] = reward[i][j] + top + math.log(z)
                for a, v in q.items():
                    policy[t][a][i][j] = math.exp(v - top) / z
    return policy, value


def naive_visitation(policy, start, horizon):
    """Eq. (5)-(6) one state and action at a time."""
    h, w = len(policy[0][0]), len(policy[0][0][0])
    dist = [[0.0] * w for _ in range(h)]
    dist[start[0]][start[1]] = 1.0
    total = [row[:] for row in dist]
    for t in range(horizon):
        nxt = [[0.0] * w for _ in range(h)]
        for i in range(h):
            for j in range(w):
                for a, (di, dj) in enumerate(MOVES):
                    p = policy[t][a][i][j]
                    if p:
                        nxt[i + di][j + dj] += dist[i][j] * p
        dist = nxt
        total = [[total[i][j] + dist[i][j] for j in range(w)] for i in range(h)]
    return total


def random_problem(gen: torch.Generator, b=3, h=4, w=5, wall=0.25, scale=3.0, dtype=torch.float64):
    """Random bounded rewards, random walls, start cells on free cells."""
    reward = scale * torch.tanh(torch.randn((b, h, w), generator=gen, dtype=dtype))
    free = torch.rand((b, h, w), generator=gen) > wall
    start = torch.stack([torch.randint(0, h, (b,), generator=gen), torch.randint(0, w, (b,), generator=gen)], dim=1)
    free[torch.arange(b), start[:, 0], start[:, 1]] = True
    return reward, free, start


@pytest.fixture
def gen() -> torch.Generator:
    return torch.Generator().manual_seed(7)


@pytest.mark.parametrize("grad", [False, True], ids=["inplace", "autograd"])
def test_agrees_with_naive_loop(gen, grad):
    reward, free, start = random_problem(gen)
    horizon = 3
    r = reward.clone().requires_grad_(grad)
    result = soft_value_iteration(r, free, horizon)
    visits = expected_visitation(result, start)
    for b in range(reward.shape[0]):
        policy, value = naive_soft_vi(reward[b].tolist(), free[b].tolist(), horizon)
        torch.testing.assert_close(result.policy[b].detach(), torch.tensor(policy, dtype=reward.dtype))
        torch.testing.assert_close(result.value[b].detach(), torch.tensor(value, dtype=reward.dtype))
        expected = naive_visitation(policy, start[b].tolist(), horizon)
        torch.testing.assert_close(visits[b], torch.tensor(expected, dtype=reward.dtype))


def test_visitation_is_gradient_of_start_value(gen):
    """E[mu] = dV_0(s_0)/dr (eq. 6-7), through autograd over the soft backups."""
    reward, free, start = random_problem(gen, b=4, h=6, w=7)
    horizon = 5
    r = reward.clone().requires_grad_(True)
    result = soft_value_iteration(r, free, horizon)
    v0 = result.value[torch.arange(4), 0, start[:, 0], start[:, 1]]
    (grad,) = torch.autograd.grad(v0.sum(), r)
    torch.testing.assert_close(expected_visitation(result, start), grad)


def test_inplace_kernel_equals_autograd_path(gen):
    reward, free, _ = random_problem(gen, b=20, h=7, w=9, dtype=torch.float32)  # > one chunk
    fast = soft_value_iteration(reward, free, 6)
    slow = soft_value_iteration(reward.clone().requires_grad_(True), free, 6)
    torch.testing.assert_close(fast.policy, slow.policy.detach(), rtol=0, atol=1e-6)
    torch.testing.assert_close(fast.value, slow.value.detach(), rtol=0, atol=1e-5)


def test_policies_sum_to_one_and_respect_walls(gen):
    reward, free, _ = random_problem(gen, b=5, h=8, w=8, wall=0.4, dtype=torch.float32)
    policy = soft_value_iteration(reward, free, 6).policy
    torch.testing.assert_close(policy.sum(dim=2), torch.ones(5, 6, 8, 8))
    allowed = valid_moves(free).unsqueeze(1).expand_as(policy)
    assert (policy[~allowed] == 0).all()  # masked moves are exactly impossible
    assert (policy[:, :, Action.STAY] > 0).all()  # staying is always possible


def test_valid_moves_masks_walls_and_border():
    free = torch.ones(1, 3, 3, dtype=torch.bool)
    free[0, 0, 1] = False
    valid = valid_moves(free)[0]
    assert valid[Action.STAY].all()
    assert not valid[Action.UP, 0].any() and not valid[Action.LEFT, :, 0].any()
    assert not valid[Action.DOWN, 2].any() and not valid[Action.RIGHT, :, 2].any()
    assert not valid[Action.RIGHT, 0, 0] and not valid[Action.LEFT, 0, 2]
    assert not valid[Action.UP, 1, 1]  # into the wall at (0, 1)
    assert valid[Action.DOWN, 0, 1]  # out of a wall cell is not masked


def test_visitation_mass_is_horizon_plus_one(gen):
    reward, free, start = random_problem(gen, b=6, h=9, w=9, dtype=torch.float32)
    policy = soft_value_iteration(reward, free, 7)
    visits = expected_visitation(policy, start)
    torch.testing.assert_close(visits.sum(dim=(-2, -1)), torch.full((6,), 8.0))
    assert (visits[~free] == 0).all()  # the robot never enters a wall
    assert expected_visitation(policy, start, horizon=3).sum(dim=(-2, -1)).allclose(torch.tensor(4.0))


def test_batched_equals_one_by_one(gen):
    reward, free, start = random_problem(gen, b=18, h=6, w=8, dtype=torch.float32)
    batched = soft_value_iteration(reward, free, 5)
    visits = expected_visitation(batched, start)
    for b in range(18):
        single = soft_value_iteration(reward[b : b + 1], free[b : b + 1], 5)
        assert torch.equal(batched.policy[b], single.policy[0])
        assert torch.equal(batched.value[b], single.value[0])
        torch.testing.assert_close(visits[b], expected_visitation(single, start[b : b + 1])[0])


def test_several_starts_share_one_policy(gen):
    reward, free, _ = random_problem(gen, b=2, h=6, w=6, wall=0.0, dtype=torch.float32)
    policy = soft_value_iteration(reward, free, 4)
    starts = torch.tensor([[[0, 0], [5, 5], [2, 3]], [[1, 1], [1, 1], [4, 0]]])
    together = expected_visitation(policy, starts)
    assert together.shape == (2, 3, 6, 6)
    for k in range(3):
        torch.testing.assert_close(together[:, k], expected_visitation(policy, starts[:, k]))


@pytest.mark.parametrize("scale", [1e4, 1e6])
def test_extreme_rewards_and_walled_cells_stay_finite(gen, scale):
    reward, free, start = random_problem(gen, b=3, h=7, w=7, wall=0.3, scale=1.0, dtype=torch.float32)
    reward = reward.sign() * scale  # saturated, far outside the net's range
    free[:, 3, 2:5] = False
    free[:, 2:5, 3] = False
    free[:, 3, 3] = True  # (3, 3) is free but walled in on all four sides
    free[0] = False
    free[0, 3, 3] = True  # a grid that is all wall but one cell
    start[:, 0], start[:, 1] = 3, 3
    r = reward.clone().requires_grad_(True)
    result = soft_value_iteration(r, free, 10)
    assert torch.isfinite(result.value).all() and torch.isfinite(result.policy).all()
    visits = expected_visitation(result, start)
    torch.testing.assert_close(visits[:, 3, 3], torch.full((3,), 11.0))  # walled in: stays put
    (grad,) = torch.autograd.grad(result.value[:, 0, 3, 3].sum(), r)
    assert torch.isfinite(grad).all()
    fast = soft_value_iteration(reward, free, 10)
    assert torch.isfinite(fast.value).all() and torch.isfinite(fast.policy).all()
    loss = maxent_loss(r, visits.unsqueeze(1), visits.unsqueeze(1))
    (g,) = torch.autograd.grad(loss, r)
    assert torch.isfinite(g).all()


def test_maxent_loss_gradient_is_visitation_difference(gen):
    """d loss / d r = weighted (E[mu] - mu_D) / (T + 1), averaged over frames (eq. 8), and it
    equals the gradient of the normalised NLL -log P(tau) / (T + 1) through the backups."""
    reward, free, start = random_problem(gen, b=3, h=5, w=6, wall=0.0)
    horizon = 4
    right = torch.stack([start[:, 0], (start[:, 1] + 1).clamp(max=5)], dim=1)
    paths = torch.stack([start, right], dim=1)  # K = 2 targets per frame
    paths = paths.unsqueeze(2).repeat(1, 1, horizon + 1, 1)
    paths[:, :, 2:, 0] = (paths[:, :, 2:, 0] + 1).clamp(max=4)  # step down once, then wait
    weight = torch.tensor([[1.0, 0.5], [1.0, 0.0], [2.0, 1.0]], dtype=reward.dtype)
    r = reward.clone().requires_grad_(True)
    with torch.no_grad():
        policy = soft_value_iteration(r, free, horizon)
    expected = expected_visitation(policy, paths[:, :, 0])
    demo = demo_visitation(paths, (5, 6)).to(reward.dtype)
    (grad,) = torch.autograd.grad(maxent_loss(r, expected, demo, weight), r)
    diff = (expected - demo) / (horizon + 1)
    manual = (weight[..., None, None] * diff).sum(1) / weight.sum(1)[:, None, None] / 3
    torch.testing.assert_close(grad, manual)
    soft = soft_value_iteration(r, free, horizon)
    nll = -path_log_likelihood(r, soft.value, paths) / (horizon + 1)
    (grad_nll,) = torch.autograd.grad(((weight * nll).sum(1) / weight.sum(1)).mean(), r)
    torch.testing.assert_close(grad, grad_nll)


def test_shape_errors_are_clear():
    reward = torch.zeros(2, 4, 4)
    with pytest.raises(ValueError, match="free must be a bool"):
        soft_value_iteration(reward, torch.ones(2, 4, 5, dtype=torch.bool), 3)
    with pytest.raises(ValueError, match="reward must be a float"):
        soft_value_iteration(torch.zeros(4, 4), torch.ones(4, 4, dtype=torch.bool), 3)
    with pytest.raises(ValueError, match="horizon"):
        soft_value_iteration(reward, torch.ones(2, 4, 4, dtype=torch.bool), 0)
    policy = soft_value_iteration(reward, torch.ones(2, 4, 4, dtype=torch.bool), 3)
    with pytest.raises(ValueError, match="start"):
        expected_visitation(policy, torch.zeros(3, 2, dtype=torch.int64))
    with pytest.raises(ValueError, match="inside"):
        expected_visitation(policy, torch.tensor([[0, 4], [0, 0]]))
    with pytest.raises(ValueError, match="value must be"):
        SoftPolicy(policy=policy.policy, value=policy.value[:, :2])


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device")
def test_cuda_matches_cpu(gen):
    reward, free, start = random_problem(gen, b=4, h=20, w=20, dtype=torch.float32)
    cpu = expected_visitation(soft_value_iteration(reward, free, 10), start)
    gpu = expected_visitation(soft_value_iteration(reward.cuda(), free.cuda(), 10), start.cuda())
    torch.testing.assert_close(gpu.cpu(), cpu, rtol=1e-4, atol=1e-5)
