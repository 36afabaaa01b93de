"""Paths on the grid: demonstrated visitation, path likelihood, and planning on a reward map.

A path is an int64 tensor [..., T + 1, 2] of (row, col) cells at steps 0..T; consecutive
cells are equal (stay) or 4-adjacent. Equations are numbered as in `smedirl.irl.mdp`.
"""

from __future__ import annotations

import torch

from smedirl.irl.mdp import MOVES, SoftPolicy, _successors

#: [5, 2] (d_row, d_col) per action.
_MOVES = torch.tensor(MOVES, dtype=torch.int64)


def path_actions(paths: torch.Tensor) -> torch.Tensor:
    """Actions [..., T] (Action values) taken along paths [..., T + 1, 2].

    Raises ValueError if two consecutive cells are neither equal nor 4-adjacent.
    """
    step = paths[..., 1:, :] - paths[..., :-1, :]
    code = (step[..., 0] + 1) * 3 + (step[..., 1] + 1)  # 3x3 code of (d_row, d_col)
    table = torch.full((9,), -1, dtype=torch.int64, device=paths.device)
    for action, (dr, dc) in enumerate(MOVES):
        table[(dr + 1) * 3 + (dc + 1)] = action
    bad = (step.abs() > 1).any(dim=-1)
    actions = table[code.clamp(0, 8)].masked_fill(bad, -1)
    if (actions < 0).any():
        raise ValueError("path steps must stay in place or move to a 4-adjacent cell")
    return actions


def demo_visitation(paths: torch.Tensor, grid: tuple[int, int]) -> torch.Tensor:
    """Demonstrated visitation mu_D [..., H, W]: how often each cell is visited at steps 0..T.

    `paths` int64 [..., T + 1, 2]; each map has mass T + 1, the counterpart of E[mu] (eq. 6).
    """
    h, w = grid
    lead = paths.shape[:-2]
    flat = (paths[..., 0] * w + paths[..., 1]).reshape(-1, paths.shape[-2])
    counts = torch.zeros((flat.shape[0], h * w), dtype=torch.float32, device=paths.device)
    counts.scatter_add_(1, flat, torch.ones_like(flat, dtype=torch.float32))
    return counts.view(*lead, h, w)


def path_log_likelihood(reward: torch.Tensor, value: torch.Tensor, paths: torch.Tensor) -> torch.Tensor:
    """log P(path) under the soft policy, eq. (7): sum_t r(s_t) - V_0(s_0).

    `reward` [B, H, W]; `value` [B, T + 1, H, W] (SoftPolicy.value); `paths` [B, K, T + 1, 2]
    -> [B, K]. Equal to the sum of log pi_t(a_t | s_t) along the path, without taking a log
    of a probability that may have underflowed.
    """
    b, k, steps, _ = paths.shape
    if value.shape[1] != steps:
        raise ValueError(f"paths have {steps} cells but the policy covers {value.shape[1]} steps")
    w = reward.shape[-1]
    flat = (paths[..., 0] * w + paths[..., 1]).reshape(b, k * steps)
    rewards = reward.reshape(b, -1).gather(1, flat).view(b, k, steps).sum(dim=-1)
    start = flat.view(b, k, steps)[..., 0]
    return rewards - value[:, 0].reshape(b, -1).gather(1, start)


def step_policy(policy: SoftPolicy | torch.Tensor, t: int, cells: torch.Tensor) -> torch.Tensor:
    """Action probabilities [B, K, 5] of step t at cells [B, K, 2] (row, col)."""
    probs = policy.policy if isinstance(policy, SoftPolicy) else policy
    b, _, actions, h, w = probs.shape
    flat = (cells[..., 0] * w + cells[..., 1]).view(b, 1, -1).expand(b, actions, -1)
    return probs[:, t].reshape(b, actions, h * w).gather(2, flat).transpose(1, 2)


@torch.no_grad()
def most_likely_path(reward: torch.Tensor, free: torch.Tensor, start: torch.Tensor, horizon: int) -> torch.Tensor:
    """The single most probable T-step path from each start cell, [B, T + 1, 2].

    By eq. (7) the most probable path maximises sum_t r(s_t), so hard (max) backups on the
    same grid MDP find it exactly. Ties prefer the lower Action value, i.e. staying.
    `reward` [B, H, W], `free` [B, H, W] bool, `start` int64 [B, 2].
    """
    b, h, w = reward.shape
    best = reward.new_empty((horizon, b, h, w), dtype=torch.int64)
    value = reward
    for t in reversed(range(horizon)):
        top, best[t] = _successors(value, free).max(dim=1)
        value = reward + top
    moves = _MOVES.to(reward.device)
    cells = [start.to(reward.device)]
    rows = torch.arange(b, device=reward.device)
    for t in range(horizon):
        action = best[t, rows, cells[-1][:, 0], cells[-1][:, 1]]
        cells.append(cells[-1] + moves[action])
    return torch.stack(cells, dim=1)


@torch.no_grad()
def sample_path(policy: SoftPolicy | torch.Tensor, start: torch.Tensor, generator: torch.Generator) -> torch.Tensor:
    """A path [B, T + 1, 2] drawn from the per-step soft policy, starting at cells [B, 2].

    Each step draws a_t ~ pi_t(. | s_t) (eq. 4) with `generator`, which must live on the
    policy's device; masked moves have probability zero and are never drawn. One gather of the
    5 action probabilities per step (the replan's hot loop: a few torch calls per step).
    """
    probs = policy.policy if isinstance(policy, SoftPolicy) else policy
    b, steps, actions, h, w = probs.shape
    by_cell = probs.reshape(b, steps, actions, h * w)
    offsets = (_MOVES[:, 0] * w + _MOVES[:, 1]).to(probs.device)  # each action's step in flat cells
    rows = torch.arange(b, device=probs.device)
    start = start.to(probs.device)
    flat = [start[:, 0] * w + start[:, 1]]
    for t in range(steps):
        action = torch.multinomial(by_cell[rows, t, :, flat[-1]], 1, generator=generator)[:, 0]
        flat.append(flat[-1] + offsets[action])
    cells = torch.stack(flat, dim=1)
    return torch.stack((cells // w, cells % w), dim=-1)


def first_action_correct(policy: SoftPolicy | torch.Tensor, paths: torch.Tensor) -> torch.Tensor:
    """bool [B, K]: is each path's first action the policy's strictly most likely one at s_0?

    Ties count as wrong, so a flat reward (every action equally likely) scores zero rather
    than "always stay".
    """
    actions = path_actions(paths[..., :2, :])[..., 0]  # [B, K]
    probs = step_policy(policy, 0, paths[..., 0, :])  # [B, K, 5]
    chosen = probs.gather(2, actions.unsqueeze(-1))[..., 0]
    others = probs.scatter(2, actions.unsqueeze(-1), -1.0).amax(dim=2)
    return chosen > others
