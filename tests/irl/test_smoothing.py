"""The bilateral smoothing loss (paper eq. new_loss) and the aberration metrics."""

from __future__ import annotations

import math

import pytest
import torch

from smedirl.irl.smoothing import bilateral_loss, count_local_maxima, total_variation


def _naive_bilateral(reward, free, radius, sigma_s, sigma_c, differentiate_range=False):
    """Eq. new_loss by a double loop over cells p and window neighbours q, per free pair."""
    b, h, w = reward.shape
    per_map = []
    for k in range(b):
        total, pairs = reward.new_zeros(()), 0
        for i in range(h):
            for j in range(w):
                for dy in range(-radius, radius + 1):
                    for dx in range(-radius, radius + 1):
                        y, x = i + dy, j + dx
                        if not (0 <= y < h and 0 <= x < w and free[k, i, j] and free[k, y, x]):
                            continue
                        pairs += (dy, dx) != (0, 0)
                        d2 = (reward[k, i, j] - reward[k, y, x]) ** 2
                        kernel = d2 if differentiate_range else d2.detach()
                        total = total + d2 * math.exp(-(dy * dy + dx * dx) / (2 * sigma_s**2)) * torch.exp(
                            -kernel / (2 * sigma_c**2)
                        )
        per_map.append(total / pairs)
    return torch.stack(per_map).mean()


@pytest.mark.parametrize("differentiate_range", [False, True])
def test_equals_naive_double_loop_value_and_gradient(differentiate_range):
    gen = torch.Generator().manual_seed(0)
    reward = torch.randn((2, 5, 6), generator=gen, dtype=torch.float64)
    free = torch.rand((2, 5, 6), generator=gen) > 0.25
    for radius, sigma_s, sigma_c in [(2, 1.0, 0.5), (1, 0.7, 2.0)]:
        fast_r = reward.clone().requires_grad_()
        slow_r = reward.clone().requires_grad_()
        fast = bilateral_loss(fast_r, free, radius, sigma_s, sigma_c, differentiate_range=differentiate_range)
        slow = _naive_bilateral(slow_r, free, radius, sigma_s, sigma_c, differentiate_range)
        fast.backward(), slow.backward()
        assert fast.item() == pytest.approx(slow.item(), rel=1e-10)
        assert torch.allclose(fast_r.grad, slow_r.grad, rtol=1e-9, atol=1e-12)


def test_zero_on_a_constant_map_and_walls_take_no_part():
    free = torch.ones((1, 8, 8), dtype=torch.bool)
    free[0, :, 4] = False
    reward = torch.full((1, 8, 8), 1.7, requires_grad=True)
    loss = bilateral_loss(reward, free, 2, 1.0, 0.5)
    loss.backward()
    assert loss.item() == 0.0 and (reward.grad == 0).all()
    walls = torch.full((1, 8, 8), 1.7)
    walls[0, :, 4] = -3.0  # whatever the reward in walls, no pair touches it
    assert bilateral_loss(walls, free, 2, 1.0, 0.5).item() == 0.0
    assert bilateral_loss(walls, torch.ones_like(free), 2, 1.0, 0.5).item() > 0


def test_gradient_steps_lower_total_variation_of_a_noisy_map():
    gen = torch.Generator().manual_seed(1)
    free = torch.ones((2, 20, 20), dtype=torch.bool)
    free[:, 5:15, 10] = False
    clean = torch.linspace(-1, 1, 20).expand(2, 20, 20)
    reward = (clean + 0.3 * torch.randn((2, 20, 20), generator=gen)).requires_grad_()
    before = total_variation(reward.detach(), free)
    maxima_before = count_local_maxima(reward.detach(), free)
    opt = torch.optim.SGD([reward], lr=100.0)  # the mean over ~4000 pairs makes each pull small
    for _ in range(10):
        opt.zero_grad()
        bilateral_loss(reward, free, 2, 1.0, 0.5).backward()
        opt.step()
    after = total_variation(reward.detach(), free)
    assert (after < 0.7 * before).all()
    assert (count_local_maxima(reward.detach(), free) < maxima_before).all()


def test_differentiated_range_kernel_would_sharpen_a_strong_spike():
    """Why the range kernel is detached by default: a spike above sqrt(2) sigma_c grows."""
    free = torch.ones((1, 7, 7), dtype=torch.bool)
    for differentiate, sign in [(False, -1), (True, 1)]:
        reward = torch.zeros((1, 7, 7))
        reward[0, 3, 3] = 1.0  # 2 sigma_c above its neighbours
        reward.requires_grad_()
        bilateral_loss(reward, free, 2, 1.0, 0.5, differentiate_range=differentiate).backward()
        # gradient descent moves the spike by -grad: down when detached, up when not
        assert torch.sign(-reward.grad[0, 3, 3]).item() == sign


def test_local_maxima_counts_strict_maxima_in_free_space():
    reward = torch.tensor(
        [[[0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 2.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0, 3.0], [0.0, 0.0, 0.0, 0.0, 0.0]]]
    )
    free = torch.ones_like(reward, dtype=torch.bool)
    # 4-neighbourhood: 2.0, the diagonal 1.0 and 3.0; 8-neighbourhood: 1.0 touches 2.0
    assert count_local_maxima(reward, free).tolist() == [3]
    assert count_local_maxima(reward, free, connectivity=8).tolist() == [2]
    walled = free.clone()
    walled[0, 1, 1] = False  # the 2.0 peak is now a wall: it neither counts nor hides 1.0
    assert count_local_maxima(reward, walled, connectivity=8).tolist() == [2]
    plateau = torch.zeros((1, 3, 3))
    assert count_local_maxima(plateau, torch.ones_like(plateau, dtype=torch.bool)).tolist() == [0]
    lone = torch.zeros((1, 3, 3), dtype=torch.bool)
    lone[0, 1, 1] = True  # a free cell without free neighbours is not a maximum
    assert count_local_maxima(plateau, lone).tolist() == [0]
    with pytest.raises(ValueError, match="connectivity"):
        count_local_maxima(reward, free, connectivity=6)


def test_total_variation_is_the_mean_over_adjacent_free_pairs():
    reward = torch.tensor([[[0.0, 1.0, 3.0], [0.0, 0.0, 0.0]]])
    free = torch.ones_like(reward, dtype=torch.bool)
    # horizontal |0-1| |1-3| |0-0| |0-0|, vertical |0-0| |1-0| |3-0| -> 7 / 7
    assert total_variation(reward, free).tolist() == [1.0]
    free[0, 0, 2] = False  # drops the pairs (0,1)-(0,2) and (0,2)-(1,2): 2 / 5
    assert total_variation(reward, free).item() == pytest.approx(0.4)
    assert total_variation(reward, torch.zeros_like(free)).tolist() == [0.0]
