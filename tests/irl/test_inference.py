"""The inference API the online policy uses."""

from __future__ import annotations

import pytest
import torch

from smedirl.irl.checkpoint import load_checkpoint
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import read_dataset
from smedirl.irl.inference import load_reward_model, predict_reward, soft_policy
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.paths import most_likely_path, path_actions, sample_path
from smedirl.irl.trainer import Trainer


def test_load_predict_and_plan(dataset_dir, tmp_path):
    ds = read_dataset(dataset_dir)
    run = tmp_path / "run"
    Trainer(ds, TrainConfig(epochs=1, net=RewardNetConfig(channels=(4, 8))), run, progress=False).fit()
    model = load_reward_model(run)
    net = model.net
    assert not net.training and model.horizon == ds.samples.horizon and model.feature_set is None  # synthetic channels
    assert load_reward_model(run) is model  # once per process while the weights are unchanged
    assert load_reward_model(run, fuse=False) is not load_reward_model(run, fuse=False)
    features, free = ds.samples.features[:3], ds.samples.free[:3]
    reward = predict_reward(net, features)
    with torch.no_grad():
        torch.testing.assert_close(reward, load_checkpoint(run).net(features), rtol=1e-4, atol=1e-5)
    assert reward.shape == (3, 10, 12)
    policy = soft_policy(reward, free, 4)
    start = ds.samples.paths[:3, 0, 0]
    for path in (
        most_likely_path(reward, free, start, 4),
        sample_path(policy, start, torch.Generator().manual_seed(0)),
    ):
        assert path.shape == (3, 5, 2) and torch.equal(path[:, 0], start)
        path_actions(path)
        assert free[torch.arange(3)[:, None], path[..., 0], path[..., 1]].all()
    train_mode = load_reward_model(run, fuse=False).net.train()
    with pytest.raises(ValueError, match="eval mode"):
        predict_reward(train_mode, features)
