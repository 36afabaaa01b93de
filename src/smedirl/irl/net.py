"""The reward network: a small U-Net from feature maps [B, C, H, W] to a bounded reward [B, H, W].

An encoder of conv blocks with 2x max-pooling, a decoder that upsamples, concatenates the
encoder's skip connection and convolves again, and a 1x1 head squashed to
reward_scale * tanh(.) so the reward's scale, which acts as the MaxEnt temperature, stays
bounded. The default is sized for real-time use on one CPU thread (about 2 ms per 8x60x60
frame after `fuse_for_inference`); the authors' 17 M-parameter net takes 360 ms.
"""

from __future__ import annotations

import copy
import math

import torch
import torch.nn.functional as F
from torch import nn

from smedirl.irl.config import RewardNetConfig


def _block(c_in: int, c_out: int, convs: int) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i in range(convs):
        layers += [
            nn.Conv2d(c_in if i == 0 else c_out, c_out, 3, padding=1, bias=False),
            nn.BatchNorm2d(c_out),
            nn.ReLU(inplace=True),
        ]
    return nn.Sequential(*layers)


class RewardNet(nn.Module):
    """U-Net reward model; `forward(features [B, C, H, W]) -> reward [B, H, W]`.

    Any H, W work (odd sizes are matched by interpolating to the skip's size). The decoder
    first shrinks channels with a 1x1 conv at the coarse level, which keeps the
    full-resolution convs cheap.
    """

    def __init__(self, config: RewardNetConfig | None = None, generator: torch.Generator | None = None):
        super().__init__()
        config = config or RewardNetConfig()
        self.config = config
        ch, n = config.channels, config.convs_per_block
        # Layers draw default weights from the global RNG when built; with a generator that
        # draw is undone (fork_rng) and the weights re-drawn from the generator alone.
        with torch.random.fork_rng(devices=[], enabled=generator is not None):
            self.stem = _block(config.in_channels, ch[0], n)
            self.down = nn.ModuleList(_block(ch[i], ch[i + 1], n) for i in range(len(ch) - 1))
            self.reduce = nn.ModuleList(nn.Conv2d(ch[i + 1], ch[i], 1) for i in range(len(ch) - 1))
            self.up = nn.ModuleList(_block(2 * ch[i], ch[i], n) for i in range(len(ch) - 1))
            self.head = nn.Conv2d(ch[0], 1, 1)
        if generator is not None:
            self.reset_parameters(generator)

    def reset_parameters(self, generator: torch.Generator) -> None:
        """Re-draw every conv's weights with PyTorch's default scheme, from `generator` only
        (no global random state), and reset the BatchNorms."""
        for module in self.modules():
            if isinstance(module, nn.Conv2d):
                nn.init.kaiming_uniform_(module.weight, a=math.sqrt(5), generator=generator)
                if module.bias is not None:
                    bound = 1 / math.sqrt(module.weight[0].numel())
                    nn.init.uniform_(module.bias, -bound, bound, generator=generator)
            elif isinstance(module, nn.BatchNorm2d):
                module.reset_parameters()

    def forward(self, features: torch.Tensor) -> torch.Tensor:
        """Reward maps [B, H, W] in (-reward_scale, reward_scale) for features [B, C, H, W]."""
        if features.dim() != 4 or features.shape[1] != self.config.in_channels:
            raise ValueError(f"features must be [B, {self.config.in_channels}, H, W], got {list(features.shape)}")
        x = self.stem(features.contiguous(memory_format=torch.channels_last))
        skips = []
        for down in self.down:
            skips.append(x)
            x = down(F.max_pool2d(x, 2))
        for level in reversed(range(len(self.up))):
            skip = skips[level]
            x = F.interpolate(self.reduce[level](x), size=skip.shape[-2:], mode="nearest")
            x = self.up[level](torch.cat((x, skip), dim=1))
        return self.config.reward_scale * torch.tanh(self.head(x)[:, 0])


def count_parameters(net: nn.Module) -> int:
    """The number of trainable parameters."""
    return sum(p.numel() for p in net.parameters() if p.requires_grad)


def fuse_for_inference(net: RewardNet) -> RewardNet:
    """A copy of `net` in eval mode with each BatchNorm folded into its conv, for deployment.

    Same outputs as `net.eval()` up to float rounding, about a third faster on CPU. The copy
    has no gradients and must not be trained.
    """
    fused = copy.deepcopy(net).eval()
    for block in [fused.stem, *fused.down, *fused.up]:
        for i in range(0, len(block), 3):
            conv, bn = block[i], block[i + 1]
            block[i] = torch.nn.utils.fusion.fuse_conv_bn_eval(conv, bn)
            block[i + 1] = nn.Identity()
    fused.requires_grad_(False)
    # Module.to takes memory_format (documented), but torch's stubs for Module.to lack it.
    return fused.to(memory_format=torch.channels_last)  # type: ignore[call-overload]
