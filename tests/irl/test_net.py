"""The reward U-Net: shapes, bounds, fusion, deterministic init."""

from __future__ import annotations

import pytest
import torch

from smedirl.irl.net import RewardNet, RewardNetConfig, count_parameters, fuse_for_inference

TINY = RewardNetConfig(in_channels=8, channels=(4, 8, 8), convs_per_block=2, reward_scale=2.0)


@pytest.mark.parametrize("size", [(60, 60), (13, 17), (8, 8)])
def test_output_shape_and_bound(size):
    net = RewardNet(TINY, generator=torch.Generator().manual_seed(0))
    x = 50 * torch.randn(3, 8, *size)  # large inputs saturate the tanh, never exceed it
    reward = net(x)
    assert reward.shape == (3, *size)
    assert reward.abs().max() <= 2.0


def test_fused_net_matches_eval_net():
    net = RewardNet(TINY, generator=torch.Generator().manual_seed(1))
    net.train()
    for _ in range(3):  # move BatchNorm running stats away from their initial values
        net(torch.randn(4, 8, 20, 20))
    net.eval()
    fused = fuse_for_inference(net)
    x = torch.randn(2, 8, 20, 20)
    with torch.no_grad():
        torch.testing.assert_close(fused(x), net(x), rtol=1e-4, atol=1e-5)
    assert not any(isinstance(m, torch.nn.BatchNorm2d) for m in fused.modules())
    assert not fused.training and net.training is False


def test_generator_decides_initial_weights():
    a = RewardNet(TINY, generator=torch.Generator().manual_seed(3))
    b = RewardNet(TINY, generator=torch.Generator().manual_seed(3))
    c = RewardNet(TINY, generator=torch.Generator().manual_seed(4))
    sa, sb, sc = a.state_dict(), b.state_dict(), c.state_dict()
    assert all(torch.equal(sa[k], sb[k]) for k in sa)
    assert not all(torch.equal(sa[k], sc[k]) for k in sa)


def test_parameter_count_and_config_round_trip():
    net = RewardNet()
    assert count_parameters(net) == sum(p.numel() for p in net.parameters())
    assert 50_000 < count_parameters(net) < 1_000_000  # real-time sized, not the authors' 17 M
    assert RewardNetConfig.from_dict(net.config.to_dict()) == net.config
    with pytest.raises(ValueError, match="features must be"):
        net(torch.randn(1, 3, 60, 60))
    with pytest.raises(ValueError):
        RewardNetConfig(channels=())
