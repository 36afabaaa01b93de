"""The trainer: a smoke run, bit-identical resume, refusals, and extra loss terms."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import replace

import pytest
import torch

from smedirl.errors import InputError
from smedirl.irl import trainer as trainer_module
from smedirl.irl.checkpoint import load_checkpoint
from smedirl.irl.data import DatasetMeta, read_dataset, write_dataset
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import LossTerm, TrainConfig, Trainer, resume_config, split_by_demo

TINY = TrainConfig(epochs=3, batch_size=4, lr=1e-2, seed=5, net=RewardNetConfig(channels=(4, 8, 8)))


def test_smoke_run_learns_and_writes_its_files(dataset_dir, tmp_path):
    ds = read_dataset(dataset_dir)
    run = tmp_path / "run"
    seen = []
    global_rng = torch.get_rng_state()
    history = Trainer(ds, TINY, run, progress=False).fit(on_epoch=lambda h: seen.append(len(h)))
    assert torch.equal(torch.get_rng_state(), global_rng)  # seeded only through Generators
    assert seen == [1, 2, 3] and [row["epoch"] for row in history] == [1, 2, 3]
    assert history[-1]["train_nll"] < 0.8 * history[0]["train_nll"]  # it learns
    assert history[0]["train_nll"] < math.log(5) + 0.3  # per-step nats, near uniform at first
    for row in history:
        assert 0 <= row["val_accuracy"] <= 1 and row["val_frames"] == 6 and row["val_stay_frames"] >= 1
        assert math.isfinite(row["val_nll"])
    with open(run / "metrics.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 3 and {"train_nll", "val_nll", "val_accuracy", "val_stay_accuracy"} <= rows[0].keys()
    config = json.loads((run / "config.json").read_text())
    assert config["epoch"] == 3 and config["method"] == "medirl"
    assert config["data_sha256"] == ds.sha256 and config["train"]["lr"] == 1e-2
    assert len(config["split"]["val_demos"]) == 1
    assert config["parameters"] == sum(p.numel() for p in load_checkpoint(run).net.parameters())


def _weights(run):
    return load_checkpoint(run).net.state_dict()


def test_resume_is_bit_identical(dataset_dir, tmp_path):
    ds = read_dataset(dataset_dir)
    Trainer(ds, TINY, tmp_path / "whole", progress=False).fit()
    Trainer(ds, replace(TINY, epochs=1), tmp_path / "cut", progress=False).fit()
    resumed = Trainer(ds, TINY, tmp_path / "cut", resume=True, progress=False)
    assert resumed.epoch == 1
    history = resumed.fit()
    a, b = _weights(tmp_path / "whole"), _weights(tmp_path / "cut")
    assert all(torch.equal(a[k], b[k]) for k in a)
    ca, cb = load_checkpoint(tmp_path / "whole"), load_checkpoint(tmp_path / "cut")
    assert torch.equal(ca.generator_state, cb.generator_state)
    sa, sb = ca.optimizer_state, cb.optimizer_state
    assert all(torch.equal(sa[i][k], sb[i][k]) for i in sa for k in sa[i])
    whole = ca.config["history"]
    assert [r["train_nll"] for r in history] == [r["train_nll"] for r in whole]


def test_resume_refuses_other_settings_or_data(dataset_dir, tmp_path, samples):
    ds = read_dataset(dataset_dir)
    run = tmp_path / "run"
    Trainer(ds, replace(TINY, epochs=1), run, progress=False).fit()
    with pytest.raises(InputError, match="already there"):
        Trainer(ds, TINY, run, progress=False)
    with pytest.raises(InputError, match="train.lr") as err:
        Trainer(ds, replace(TINY, lr=0.5), run, resume=True, progress=False)
    assert err.value.source == str(run / "config.json")
    other = samples.select(samples.demo < 3)
    ds2 = read_dataset(write_dataset(tmp_path / "other", other, DatasetMeta(ds.meta.channels, 4, "x")))
    with pytest.raises(InputError, match="other data"):
        Trainer(ds2, TINY, run, resume=True, progress=False)
    assert resume_config(run, epochs=4).epochs == 4 and resume_config(run).lr == TINY.lr


def test_split_holds_out_whole_demos(samples):
    train, val = split_by_demo(samples.demo, TINY)
    assert len(train) + len(val) == len(samples)
    assert not set(samples.demo[train].tolist()) & set(samples.demo[val].tolist())
    train, val = split_by_demo(samples.demo, TrainConfig(val_demos=(0, 3)))
    assert set(samples.demo[val].tolist()) == {0, 3}
    train, val = split_by_demo(samples.demo, TrainConfig(val_fraction=0.0))
    assert len(val) == 0
    with pytest.raises(ValueError, match="val_demos"):
        split_by_demo(samples.demo, TrainConfig(val_demos=(9,)))


def test_extra_loss_terms_are_added(dataset_dir, tmp_path, monkeypatch):
    """The hook S-MEDIRL uses: a method adds named, weighted terms to the MEDIRL loss."""
    def shrink(reward, batch):
        assert batch.paths.shape[1] == 2  # all K targets reach the terms too
        return reward.pow(2).mean()

    methods = {**trainer_module.METHODS, "shrink": lambda c: (LossTerm("l2", 50.0, shrink),)}
    monkeypatch.setattr(trainer_module, "METHODS", methods)
    ds = read_dataset(dataset_dir)
    plain = Trainer(ds, TINY, tmp_path / "plain", progress=False)
    plain.fit()
    shrunk = Trainer(ds, replace(TINY, method="shrink"), tmp_path / "l2",
                     progress=False)
    history = shrunk.fit()
    assert history[-1]["train_l2"] < history[0]["train_l2"]
    x = ds.samples.features[:4]
    plain.net.eval(), shrunk.net.eval()
    with torch.no_grad():
        assert shrunk.net(x).abs().mean() < 0.5 * plain.net(x).abs().mean()
    with pytest.raises(ValueError, match="unknown method"):
        Trainer(ds, TrainConfig(method="nope"), tmp_path / "x", progress=False)
