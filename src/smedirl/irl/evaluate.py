"""How well a reward net's soft policy explains held-out demonstration windows.

Scores target 0 of every frame (the frame's own demonstration window): its negative
log-likelihood per step under the per-step soft policy (eq. 7 of `smedirl.irl.mdp`), whether
its first action is the policy's strictly most likely one, and the same on frames whose
first action is stay (select models by that, not by NLL: memorising models have the lowest
NLL, and whether a seed learned to wait at all decides its closed-loop success). Also
numbers for the aberrations S-MEDIRL's smoothing is meant to remove: the strict local maxima
of the predicted reward in free space (4-neighbourhood: where a planner freezes) and its total
variation (`smedirl.irl.smoothing`), both averaged over the frames.
"""

from __future__ import annotations

import math

import torch

from smedirl.irl.data import Samples
from smedirl.irl.mdp import Action, soft_value_iteration
from smedirl.irl.net import RewardNet
from smedirl.irl.paths import first_action_correct, path_actions, path_log_likelihood
from smedirl.irl.smoothing import count_local_maxima, total_variation


@torch.no_grad()
def evaluate(
    net: RewardNet, samples: Samples, batch_size: int = 64, device: str | torch.device = "cpu"
) -> dict[str, float]:
    """Held-out metrics of `net` (put in eval mode, restored after) on `samples`.

    Returns nll (nats per step), accuracy, stay_accuracy (NaN without stay frames),
    local_maxima (per frame), total_variation (mean |r(p) - r(q)| over adjacent free cells),
    frames and stay_frames.
    """
    was_training = net.training
    net.eval()
    horizon = samples.horizon
    nll = correct = stay_correct = stays = maxima = variation = 0.0
    for i in range(0, len(samples), batch_size):
        rows = slice(i, i + batch_size)
        reward = net(samples.features[rows].to(device))
        paths = samples.paths[rows, :1].to(device)  # target 0 only: the real demonstration
        free = samples.free[rows].to(device)
        policy = soft_value_iteration(reward, free, horizon)
        maxima += count_local_maxima(reward, free).sum().item()
        variation += total_variation(reward, free).sum().item()
        nll -= path_log_likelihood(reward, policy.value, paths).sum().item() / horizon
        hit = first_action_correct(policy, paths)[:, 0]
        stay = path_actions(paths[:, 0, :2])[:, 0] == Action.STAY
        correct += hit.sum().item()
        stay_correct += (hit & stay).sum().item()
        stays += stay.sum().item()
    net.train(was_training)
    n = len(samples)
    return {
        "nll": nll / n,
        "accuracy": correct / n,
        "stay_accuracy": stay_correct / stays if stays else math.nan,
        "local_maxima": maxima / n,
        "total_variation": variation / n,
        "frames": float(n),
        "stay_frames": float(stays),
    }
