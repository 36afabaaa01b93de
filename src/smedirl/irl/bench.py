"""Speed figures of the IRL core on one thread: `smedirl bench irl` prints them.

Each figure is the median of repeated timings after warm-up, on synthetic inputs of the
paper's size (60 x 60 grid, 8 channels, T = 10). Targets: <= 1 ms per sample for the
gradient signal at batch 64, <= 3 ms for one reward-net forward at batch 1.
"""

from __future__ import annotations

import statistics
import time
from typing import Callable

import torch

from smedirl.irl.mdp import SoftPolicy, expected_visitation, maxent_loss, soft_value_iteration
from smedirl.irl.net import RewardNet, count_parameters, fuse_for_inference
from smedirl.irl.paths import demo_visitation

GRID, CHANNELS, HORIZON = (60, 60), 8, 10


def _median_seconds(fn: Callable[[], object], repeats: int, warmup: int = 3) -> float:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _synthetic(batch: int, generator: torch.Generator) -> dict[str, torch.Tensor]:
    """Bounded rewards, ~10 % walls, starts on free cells and a a stay-in-place target path."""
    h, w = GRID
    free = torch.rand((batch, h, w), generator=generator) > 0.1
    start = torch.stack([torch.randint(0, h, (batch,), generator=generator),
                         torch.randint(0, w, (batch,), generator=generator)], dim=1)
    free[torch.arange(batch), start[:, 0], start[:, 1]] = True
    return {
        "reward": 3 * torch.tanh(torch.randn((batch, h, w), generator=generator)),
        "features": torch.randn((batch, CHANNELS, h, w), generator=generator),
        "free": free,
        "start": start,
        "paths": start.view(batch, 1, 1, 2).expand(batch, 1, HORIZON + 1, 2).clone(),
    }


def _signal_ms_per_sample(batch: int, generator: torch.Generator) -> float:
    d = _synthetic(batch, generator)
    h, w = GRID
    out = SoftPolicy(policy=torch.empty(batch, HORIZON, 5, h, w),
                     value=torch.empty(batch, HORIZON + 1, h, w))

    def run() -> None:
        with torch.inference_mode():
            policy = soft_value_iteration(d["reward"], d["free"], HORIZON, out=out)
            expected_visitation(policy, d["start"])

    return 1e3 * _median_seconds(run, repeats=15) / batch


def _forward_ms(generator: torch.Generator) -> tuple[float, int]:
    net = RewardNet(generator=generator)
    fused = fuse_for_inference(net)
    x = torch.randn((1, CHANNELS, *GRID), generator=generator)

    def run() -> None:
        with torch.inference_mode():
            fused(x)

    return 1e3 * _median_seconds(run, repeats=200, warmup=20), count_parameters(net)


def _train_samples_per_s(batch: int, generator: torch.Generator) -> float:
    d = _synthetic(batch, generator)
    net = RewardNet(generator=generator).train()
    opt = torch.optim.Adam(net.parameters(), lr=5e-4, weight_decay=1e-4)
    h, w = GRID
    out = SoftPolicy(policy=torch.empty(batch, HORIZON, 5, h, w),
                     value=torch.empty(batch, HORIZON + 1, h, w))

    def step() -> None:
        reward = net(d["features"])
        with torch.no_grad():
            policy = soft_value_iteration(reward.detach(), d["free"], HORIZON, out=out)
            expected = expected_visitation(policy, d["paths"][:, :, 0])
            demo = demo_visitation(d["paths"], GRID)
        loss = maxent_loss(reward, expected, demo)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()

    return batch / _median_seconds(step, repeats=15)


def bench_irl() -> dict[str, float]:
    """Median timings on one thread: signal ms/sample (batch 64, T = 10, 60 x 60), U-Net
    forward ms (batch 1, BatchNorm folded), training samples/s (batch 8), and the net's
    parameter count."""
    torch.set_num_threads(1)
    g = torch.Generator().manual_seed(0)
    forward_ms, params = _forward_ms(g)
    return {
        "signal_ms_per_sample_b64": _signal_ms_per_sample(64, g),
        "unet_forward_ms_b1": forward_ms,
        "train_samples_per_s_b8": _train_samples_per_s(8, g),
        "unet_parameters": params,
    }
