"""S-MEDIRL's bilateral smoothing loss on reward maps, and numbers for the aberrations it removes.

The paper's equation `new_loss` ("Smooth MEDIRL"), for a reward map r over cells p:

    (B)  L_bilateral(r) = sum_p sum_{q in N(p)} |r(p) - r(q)|^2 exp(-|p - q|^2 / 2 sigma_s^2)
                                                             exp(-|r(p) - r(q)|^2 / 2 sigma_c^2)

with N(p) the (2 radius + 1)^2 window around p (p itself adds zero), |p - q| in cells.
`bilateral_loss` sums (B) over the ordered pairs whose two cells are both free (walls and cells
off the grid take no part), divides by the number of those pairs (a mean over free pairs) and
averages the maps of a batch. With the mean, the loss's total pull on the network does not
grow with the free area, as the MEDIRL loss's does not (its gradient lives on the ~T + 1
cells a demonstration and its expectation visit): on synthetic data the same weight was best
on 30 x 36 and 60 x 60 grids (10-30, against MEDIRL's loss per step: best held-out NLL and
local maxima cut 2-4x; 100 flattens too much), where dividing by a per-cell constant needed a
weight 3.4 times smaller on the larger grid.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F

from smedirl.irl.mdp import _check_maps


def _pair_views(x: torch.Tensor, dy: int, dx: int) -> tuple[torch.Tensor, torch.Tensor]:
    """(x at p, x at p + (dy, dx)) for every p whose partner lies on the grid; dy >= 0."""
    h, w = x.shape[-2:]
    lo, hi = max(0, -dx), max(0, dx)
    return x[..., : h - dy, lo : w - hi], x[..., dy:, hi : w - lo]


def _half_window(radius: int) -> list[tuple[int, int]]:
    """One offset of every {q - p, p - q} pair in the window: each unordered pair once."""
    return [(dy, dx) for dy in range(radius + 1) for dx in range(-radius, radius + 1) if dy > 0 or dx > 0]


def bilateral_loss(
    reward: torch.Tensor,
    free: torch.Tensor,
    radius: int,
    sigma_s: float,
    sigma_c: float,
    *,
    differentiate_range: bool = False,
) -> torch.Tensor:
    """Eq. (B) on reward maps [B, H, W] over pairs of free cells ([B, H, W] bool), divided by
    the number of those pairs and averaged over the batch: a scalar (module docstring).

    The value is eq. (B) either way; `differentiate_range` decides its gradient. By default
    the range kernel exp(-|r(p) - r(q)|^2 / 2 sigma_c^2) is detached: it only weights each
    pair, and every pair is pulled together with force 2 w (r(p) - r(q)), weaker across strong
    edges. That is one step towards the bilateral-filtered map (the filter is the fixed point
    of these weighted least squares), so it removes spikes. Differentiating it instead makes
    eq. (B) a redescending (Welsch) penalty whose gradient d exp(-d^2 / 2 sigma_c^2)
    (2 - d^2 / sigma_c^2) changes sign at |d| = sqrt(2) sigma_c: a spike higher than that
    above its neighbours (0.7 at the default sigma_c, a quarter of the reward's range) would
    be sharpened, the opposite of what the loss is for.
    """
    _check_maps(reward, free)
    if radius < 1 or not (sigma_s > 0 and sigma_c > 0):
        raise ValueError(f"radius >= 1 and sigma_s, sigma_c > 0 required, got {radius}, {sigma_s}, {sigma_c}")
    total = reward.new_zeros(reward.shape[0])
    pairs = reward.new_zeros(reward.shape[0])
    for dy, dx in _half_window(radius):
        r_p, r_q = _pair_views(reward, dy, dx)
        if r_p.numel() == 0:
            continue  # the offset reaches past the grid
        f_p, f_q = _pair_views(free, dy, dx)
        both = f_p & f_q
        sq = (r_p - r_q).pow(2)
        range_sq = sq if differentiate_range else sq.detach()
        w_s = math.exp(-(dy * dy + dx * dx) / (2 * sigma_s**2))
        term = sq * torch.exp(-range_sq / (2 * sigma_c**2)) * both
        total = total + w_s * term.sum(dim=(-2, -1))
        pairs = pairs + both.sum(dim=(-2, -1))
    return (total / pairs.clamp(min=1)).mean()  # each unordered pair once in both sums


#: (d_row, d_col) of a cell's neighbours for connectivity 4 and 8.
_NEIGHBOURS = {
    4: ((-1, 0), (1, 0), (0, -1), (0, 1)),
    8: ((-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1)),
}


def _shifted(padded: torch.Tensor, dr: int, dc: int) -> torch.Tensor:
    """The value at each cell's (dr, dc) neighbour, from a map padded by one cell."""
    h, w = padded.shape[-2] - 2, padded.shape[-1] - 2
    return padded[..., 1 + dr : 1 + dr + h, 1 + dc : 1 + dc + w]


@torch.no_grad()
def count_local_maxima(reward: torch.Tensor, free: torch.Tensor, connectivity: int = 4) -> torch.Tensor:
    """Strict local maxima of reward maps [B, H, W] in free space: int64 [B].

    A free cell counts when its reward is strictly above that of every free neighbour and it
    has at least one. Neighbours are the 4 cells a move reaches (default: where a planner on
    the 4-connected grid MDP freezes: a most likely path that reaches one stays there) or the 8
    around it. Walls and cells off the grid are ignored; plateaus do not count. The map's
    global maximum is one of them, so a perfectly smooth map with one peak scores 1.
    """
    _check_maps(reward, free)
    if connectivity not in _NEIGHBOURS:
        raise ValueError(f"connectivity must be 4 or 8, got {connectivity}")
    r = F.pad(reward, (1, 1, 1, 1))
    f = F.pad(free, (1, 1, 1, 1), value=False)
    is_max, has_neighbour = free.clone(), torch.zeros_like(free)
    for dr, dc in _NEIGHBOURS[connectivity]:
        other_free = _shifted(f, dr, dc)
        is_max &= ~other_free | (reward > _shifted(r, dr, dc))
        has_neighbour |= other_free
    return (is_max & has_neighbour).sum(dim=(-2, -1))


@torch.no_grad()
def total_variation(reward: torch.Tensor, free: torch.Tensor) -> torch.Tensor:
    """Mean |r(p) - r(q)| over 4-adjacent pairs of free cells of maps [B, H, W]: float [B].

    Anisotropic total variation divided by the number of such pairs, so maps with different
    free areas compare (0 for a map without any pair).
    """
    _check_maps(reward, free)
    total = reward.new_zeros(reward.shape[0])
    pairs = reward.new_zeros(reward.shape[0])
    for dy, dx in ((1, 0), (0, 1)):
        r_p, r_q = _pair_views(reward, dy, dx)
        f_p, f_q = _pair_views(free, dy, dx)
        both = f_p & f_q
        total += ((r_p - r_q).abs() * both).sum(dim=(-2, -1))
        pairs += both.sum(dim=(-2, -1))
    return total / pairs.clamp(min=1)
