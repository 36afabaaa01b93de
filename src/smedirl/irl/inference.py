"""Using a trained reward net online: load it, predict reward maps, plan on them.

model = load_reward_model(run_dir)                  # net in eval mode, BatchNorm folded
reward = predict_reward(model.net, features)        # [B, H, W]
policy = soft_policy(reward, free, horizon=10)      # per-step soft policy
path = most_likely_path(reward, free, start, 10)    # or sample_path(policy, start, gen)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import torch

from smedirl.errors import InputError
from smedirl.features import FeatureSet
from smedirl.irl.checkpoint import CONFIG_FILE, MODEL_FILE, load_checkpoint
from smedirl.irl.mdp import SoftPolicy, soft_value_iteration
from smedirl.irl.net import RewardNet, fuse_for_inference


@dataclass(frozen=True)
class RewardModel:
    """A trained reward net and what deploying it needs: the features it reads, its horizon."""

    net: RewardNet  # [B, C, H, W] features -> [B, H, W] reward, in eval mode
    feature_set: FeatureSet | None  # None: the run's channels are none of the shipped feature sets
    horizon: int  # actions per training window
    config: dict = field(default_factory=dict)  # the run's config.json (method, settings, history)


_CACHE: dict[tuple, RewardModel] = {}  # (run, weights file stamp, device) -> fused model


def load_reward_model(run_dir: str | Path, device: str | torch.device = "cpu", *, fuse: bool = True) -> RewardModel:
    """The reward model of the training run `run_dir`, its net in eval mode on `device`.

    With `fuse` (default) BatchNorm is folded into the convs (same output, faster on CPU) and
    the model is loaded once per process while the run's weights file is unchanged: it is
    shared, never modify it. Without, a fresh unfused copy comes back each call.
    """
    run_dir = Path(run_dir)
    try:
        stat = (run_dir / MODEL_FILE).stat()
        key = (str(run_dir.resolve()), stat.st_mtime_ns, stat.st_size, str(device))
    except OSError:
        key = None  # load_checkpoint names what is missing
    if fuse and key is not None and key in _CACHE:
        return _CACHE[key]
    checkpoint = load_checkpoint(run_dir, device)
    config = checkpoint.config
    channels = tuple(config.get("channels", ()))
    feature_set = next((fs for fs in FeatureSet if tuple(c.value for c in fs.channels) == channels), None)
    horizon = config.get("horizon")
    if not isinstance(horizon, int) or horizon < 1:
        raise InputError(run_dir / CONFIG_FILE, "horizon", f"must be a positive integer, got {horizon!r}")
    if not fuse:
        return RewardModel(checkpoint.net, feature_set, horizon, config)
    model = RewardModel(fuse_for_inference(checkpoint.net), feature_set, horizon, config)
    if key is not None:  # None: the stat failed yet the load worked (a file written meanwhile)
        _CACHE[key] = model
    return model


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
