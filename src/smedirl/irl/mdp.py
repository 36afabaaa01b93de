"""The grid MDP of the paper and the MaxEnt (MEDIRL) math on it, batched over reward maps.

States are the cells of an H x W grid, actions are stay, up (row - 1), down (row + 1), left
(col - 1) and right (col + 1), and transitions are deterministic. The names follow array
printing (row 0 on top); in smedirl's window grids rows grow with world y, so "up" is -y.
A move into a non-free cell or off the grid is masked out (never turned into a stay); stay
is always allowed. Each function below cites the
equation it implements, numbered as follows (finite horizon T, undiscounted, reward r(s)):

    (1)  V_T(s)      = r(s)
    (2)  Q_t(s, a)   = r(s) + V_{t+1}(s + a)                      for valid a, else -inf
    (3)  V_t(s)      = log sum_a exp Q_t(s, a)                    (soft backup, t = T-1 .. 0)
    (4)  pi_t(a | s) = exp(Q_t(s, a) - V_t(s))                    (a policy per step)
    (5)  D_0 = delta(s_0),  D_{t+1}(s') = sum_{s, a: s + a = s'} D_t(s) pi_t(a | s)
    (6)  E[mu](s)    = sum_{t=0..T} D_t(s)                        (mass T + 1)
    (7)  log P(tau)  = sum_{t=0..T} r(s_t) - V_0(s_0)             (Ziebart 2008; telescoped 4)
    (8)  dL/dr       = (E[mu] - mu_D) / (T + 1),  L = -log P(tau) / (T + 1)   (paper eq. gradient)

(6) and (7) give the test oracle E[mu] = dV_0(s_0)/dr. Backups run in log space, visitation in
probabilities and without gradient (exp-space partition functions over- and underflow on a
60 x 60 grid; the gradient is taken analytically as E[mu] - mu_D). Masked moves use the finite
MASKED = -1e9 (no all -inf row, so no NaN), which holds while (T + 1) * |r| stays far below
1e9; the reward net's output is bounded by a few units.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import torch
import torch.nn.functional as F

#: Stand-in for -inf in masked moves: finite, so no all -inf row can make a NaN.
MASKED = -1e9
#: exp() below this is negligible in float32, and the vectorised exp is slow out of range.
_EXP_FLOOR = -80.0
#: Batch rows per chunk of the CPU kernel: a chunk's [c, 5, 60, 60] buffers stay in cache.
_CPU_CHUNK = 16


class Action(IntEnum):
    """The five actions, in the order of the action axis of every policy tensor."""

    STAY = 0
    UP = 1  # row - 1
    DOWN = 2  # row + 1
    LEFT = 3  # col - 1
    RIGHT = 4  # col + 1


#: (d_row, d_col) of each action, indexed by Action.
MOVES: tuple[tuple[int, int], ...] = ((0, 0), (-1, 0), (1, 0), (0, -1), (0, 1))


@dataclass(frozen=True)
class SoftPolicy:
    """The result of finite-horizon soft value iteration on a batch of reward maps."""

    policy: torch.Tensor  # [B, T, 5, H, W] probabilities pi_t(a | s), eq. (4); sums to 1 over a
    value: torch.Tensor  # [B, T + 1, H, W] soft values V_t(s), eq. (1)-(3)

    def __post_init__(self) -> None:
        p, v = self.policy, self.value
        if p.dim() != 5 or p.shape[2] != len(Action):
            raise ValueError(f"policy must be [B, T, {len(Action)}, H, W], got {list(p.shape)}")
        b, t, _, h, w = p.shape
        if tuple(v.shape) != (b, t + 1, h, w):
            raise ValueError(f"value must be {[b, t + 1, h, w]}, got {list(v.shape)}")

    @property
    def horizon(self) -> int:
        """The number of steps T."""
        return self.policy.shape[1]


def _check_maps(reward: torch.Tensor, free: torch.Tensor) -> None:
    if reward.dim() != 3 or not reward.is_floating_point():
        raise ValueError(f"reward must be a float [B, H, W] tensor, got {reward.dtype} {list(reward.shape)}")
    if free.shape != reward.shape or free.dtype != torch.bool:
        raise ValueError(f"free must be a bool {list(reward.shape)} tensor, got {free.dtype} {list(free.shape)}")


def _neighbours(padded: torch.Tensor) -> tuple[torch.Tensor, ...]:
    """Views of a map padded by one cell: the value at each cell's up, down, left and right
    neighbour, in Action order."""
    h, w = padded.shape[-2] - 2, padded.shape[-1] - 2
    return (
        padded[..., 0:h, 1 : w + 1],
        padded[..., 2 : h + 2, 1 : w + 1],
        padded[..., 1 : h + 1, 0:w],
        padded[..., 1 : h + 1, 2 : w + 2],
    )


def _successors(value: torch.Tensor, free: torch.Tensor) -> torch.Tensor:
    """[B, 5, H, W]: the value of the cell each action leads to, MASKED where it is invalid.

    A move is valid when its destination is on the grid and free, so masking the destination
    map once (and padding the border) masks all four moves; stay reads the unmasked value.
    """
    dest = F.pad(value.masked_fill(~free, MASKED), (1, 1, 1, 1), value=MASKED)
    return torch.stack((value, *_neighbours(dest)), dim=1)


def valid_moves(free: torch.Tensor) -> torch.Tensor:
    """[B, 5, H, W] bool: which actions are allowed in each cell of free maps [B, H, W].

    A move is valid when it stays on the grid and ends in a free cell; stay is always valid.
    """
    if free.dim() != 3 or free.dtype != torch.bool:
        raise ValueError(f"free must be a bool [B, H, W] tensor, got {free.dtype} {list(free.shape)}")
    dest = F.pad(free, (1, 1, 1, 1), value=False)
    return torch.stack((torch.ones_like(free), *_neighbours(dest)), dim=1)


def soft_value_iteration(
    reward: torch.Tensor, free: torch.Tensor, horizon: int, *, out: SoftPolicy | None = None
) -> SoftPolicy:
    """Finite-horizon soft value iteration, eq. (1)-(4), on reward maps [B, H, W].

    `free` [B, H, W] bool marks the cells a move may end in. Returns the policy of every step
    and the soft values. Differentiable w.r.t. `reward` when it requires grad
    (d V_0(s_0) / d r = E[mu], eq. 6-7). Otherwise a faster in-place kernel runs, writing into
    `out` when given (a SoftPolicy of matching shape, reused to spare fresh allocations).
    """
    _check_maps(reward, free)
    if horizon < 1:
        raise ValueError(f"horizon must be >= 1, got {horizon}")
    if reward.requires_grad and torch.is_grad_enabled():
        if out is not None:
            raise ValueError("out= cannot be used when the reward requires grad")
        return _soft_vi_autograd(reward, free, horizon)
    b, h, w = reward.shape
    if out is None:
        out = SoftPolicy(
            policy=reward.new_empty((b, horizon, len(Action), h, w)),
            value=reward.new_empty((b, horizon + 1, h, w)),
        )
    elif out.policy.shape != (b, horizon, len(Action), h, w) or out.policy.dtype != reward.dtype:
        raise ValueError(f"out must hold a {[b, horizon, len(Action), h, w]} {reward.dtype} policy")
    chunk = b if reward.is_cuda else _CPU_CHUNK
    with torch.no_grad():
        for i in range(0, b, chunk):
            j = slice(i, i + chunk)
            _soft_vi_inplace(reward[j], free[j], out.policy[j], out.value[j])
    return out


def _soft_vi_autograd(reward: torch.Tensor, free: torch.Tensor, horizon: int) -> SoftPolicy:
    """Eq. (1)-(4) with out-of-place ops, so autograd can run through the backups."""
    valid = valid_moves(free).to(reward.dtype)
    b, h, w = reward.shape
    policy = reward.new_empty((b, horizon, len(Action), h, w))
    values = [reward]
    for t in reversed(range(horizon)):
        q = _successors(values[-1], free)  # Q_t - r(s): r(s) cancels in the policy
        top = q.amax(dim=1, keepdim=True).detach()
        # Clamping keeps exp in range; masked moves are then zeroed exactly by `valid`.
        expq = (q - top).clamp(min=_EXP_FLOOR).exp() * valid
        total = expq.sum(dim=1, keepdim=True)  # >= 1: the top action contributes exp(0)
        policy[:, t] = expq / total
        values.append(reward + (top + total.log()).squeeze(1))
    return SoftPolicy(policy=policy, value=torch.stack(values[::-1], dim=1))


def _soft_vi_inplace(reward: torch.Tensor, free: torch.Tensor, policy: torch.Tensor, value: torch.Tensor) -> None:
    """Eq. (1)-(4) for one chunk of the batch, written into `policy` and `value` in place.

    The same arithmetic as `_soft_vi_autograd`, but on small preallocated buffers (a chunk's
    [c, 5, H, W] stays in cache) and on shifted views of one padded map instead of a stack.
    """
    c, horizon, _, h, w = policy.shape
    valid = valid_moves(free).to(reward.dtype)
    penalty = torch.zeros_like(reward).masked_fill_(~free, MASKED)  # an add beats torch.where
    dest = reward.new_full((c, h + 2, w + 2), MASKED)
    inner = dest[:, 1 : h + 1, 1 : w + 1]
    moves = _neighbours(dest)  # up, down, left, right
    top = reward.new_empty((c, h, w))
    total = reward.new_empty((c, 1, h, w))
    value[:, horizon] = reward
    for t in reversed(range(horizon)):
        nxt = value[:, t + 1]
        torch.add(nxt, penalty, out=inner)
        torch.maximum(nxt, moves[0], out=top)
        for move in moves[1:]:
            torch.maximum(top, move, out=top)
        step = policy[:, t]
        for a, succ in enumerate((nxt, *moves)):
            torch.sub(succ, top, out=step[:, a])
        step.clamp_(min=_EXP_FLOOR).exp_().mul_(valid)
        torch.sum(step, dim=1, keepdim=True, out=total)
        step.div_(total)
        torch.add(reward, top.add_(total[:, 0].log_()), out=value[:, t])


def _start_map(start: torch.Tensor, shape: tuple[int, ...], like: torch.Tensor) -> torch.Tensor:
    """One-hot [B, K, H, W] maps of start cells [B, K, 2]."""
    b, k = start.shape[:2]
    h, w = shape
    if (start < 0).any() or (start[..., 0] >= h).any() or (start[..., 1] >= w).any():
        raise ValueError(f"start cells must lie inside the {h}x{w} grid")
    flat = like.new_zeros((b * k, h * w))
    flat[torch.arange(b * k, device=like.device), (start[..., 0] * w + start[..., 1]).reshape(-1)] = 1
    return flat.view(b, k, h, w)


@torch.no_grad()
def expected_visitation(
    policy: torch.Tensor | SoftPolicy, start: torch.Tensor, horizon: int | None = None
) -> torch.Tensor:
    """Expected state visitation E[mu], eq. (5)-(6), pushed forward in probabilities.

    `policy` [B, T, 5, H, W] (or a SoftPolicy); `start` int64 [B, 2] or [B, K, 2] (row, col):
    K start cells scored against the same policy. Runs the first `horizon` steps (default T)
    and returns [B, H, W] or [B, K, H, W], each map of mass horizon + 1. No gradient.
    """
    if isinstance(policy, SoftPolicy):
        policy = policy.policy
    if policy.dim() != 5 or policy.shape[2] != len(Action):
        raise ValueError(f"policy must be [B, T, 5, H, W], got {list(policy.shape)}")
    b, steps, _, h, w = policy.shape
    horizon = steps if horizon is None else horizon
    if not 0 <= horizon <= steps:
        raise ValueError(f"horizon must be in [0, {steps}], got {horizon}")
    single = start.dim() == 2
    start = start.unsqueeze(1) if single else start
    if start.dim() != 3 or start.shape[0] != b or start.shape[2] != 2:
        raise ValueError(f"start must be [B, 2] or [B, K, 2] with B = {b}, got {list(start.shape)}")
    dist = _start_map(start.to(policy.device), (h, w), policy)
    total = dist.clone()
    nxt = torch.empty_like(dist)
    for t in range(horizon):
        step = policy[:, t].unsqueeze(1)  # [B, 1, 5, H, W], broadcast over the K starts
        torch.mul(step[:, :, Action.STAY], dist, out=nxt)
        # Probability that leaves (r, c) by a move lands on its neighbour (eq. 5).
        nxt[..., :-1, :].addcmul_(step[:, :, Action.UP, 1:, :], dist[..., 1:, :])
        nxt[..., 1:, :].addcmul_(step[:, :, Action.DOWN, :-1, :], dist[..., :-1, :])
        nxt[..., :, :-1].addcmul_(step[:, :, Action.LEFT, :, 1:], dist[..., :, 1:])
        nxt[..., :, 1:].addcmul_(step[:, :, Action.RIGHT, :, :-1], dist[..., :, :-1])
        dist, nxt = nxt, dist
        total += dist
    return total.squeeze(1) if single else total


def maxent_loss(
    reward: torch.Tensor,
    expected: torch.Tensor,
    demo: torch.Tensor,
    weight: torch.Tensor | None = None,
) -> torch.Tensor:
    """The MEDIRL surrogate loss whose gradient w.r.t. `reward` is eq. (8).

    `reward` [B, H, W]; `expected` and `demo` visitations [B, K, H, W] (or [B, H, W] for K = 1),
    each of mass T + 1; `weight` [B, K] >= 0 (None: all 1). Per frame the targets' terms
    ((E[mu] - mu_D).detach() * r).sum() / (T + 1) are averaged with their weights, then the
    frames are averaged. Its value is not the NLL (see `paths.path_log_likelihood`).
    """
    if expected.dim() == 3:
        expected, demo = expected.unsqueeze(1), demo.unsqueeze(1)
    if expected.shape != demo.shape or expected.dim() != 4 or expected.shape[0] != reward.shape[0]:
        raise ValueError(
            f"expected {list(expected.shape)} and demo {list(demo.shape)} must be "
            f"[B, K, H, W] matching reward {list(reward.shape)}"
        )
    b, k = expected.shape[:2]
    weight = reward.new_ones((b, k)) if weight is None else weight.to(reward.dtype)
    if weight.shape != (b, k):
        raise ValueError(f"weight must be {[b, k]}, got {list(weight.shape)}")
    window = demo.sum(dim=(-2, -1)).clamp(min=1)  # T + 1 for every real target
    signal = ((expected - demo).detach() * reward.unsqueeze(1)).sum(dim=(-2, -1)) / window
    per_frame = (weight * signal).sum(dim=1) / weight.sum(dim=1).clamp(min=1e-12)
    return per_frame.mean()
