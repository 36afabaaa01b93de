"""Using a trained reward net online: load it, predict reward maps, plan on them.

    net = load_reward_model(run_dir)                    # eval mode, BatchNorm folded
    reward = predict_reward(net, features)              # [B, H, W]
    policy = soft_policy(reward, free, horizon=10)      # per-step soft policy
    path = most_likely_path(reward, free, start, 10)    # or sample_path(policy, start, gen)
"""

from __future__ import annotations

from pathlib import Path

import torch

from smedirl.irl.checkpoint import load_checkpoint
from smedirl.irl.mdp import SoftPolicy, soft_value_iteration
from smedirl.irl.net import RewardNet, fuse_for_inference


def load_reward_model(run_dir: str | Path, device: str | torch.device = "cpu", *,
                      fuse: bool = True) -> RewardNet:
    """The reward net of the checkpoint in `run_dir`, in eval mode on `device`.

    With `fuse` (default) BatchNorm is folded into the convs: same output, faster on CPU.
    """
    net = load_checkpoint(run_dir, device).net
    return fuse_for_inference(net) if fuse else net


@torch.inference_mode()
def predict_reward(net: RewardNet, features: torch.Tensor) -> torch.Tensor:
    """Reward maps [B, H, W] for features [B, C, H, W] (moved to the net's device).

    The net must be in eval mode: BatchNorm in training mode at inference is a known bug of
    the authors' code, so it is refused here rather than silently repeated.
    """
    if net.training:
        raise ValueError("predict_reward needs the net in eval mode (call net.eval())")
    device = next(net.parameters()).device
    return net(features.to(device))


@torch.no_grad()
def soft_policy(reward: torch.Tensor, free: torch.Tensor, horizon: int) -> SoftPolicy:
    """The per-step MaxEnt policy on reward maps [B, H, W] with free cells [B, H, W]."""
    return soft_value_iteration(reward, free, horizon)
