"""The trainer: a smoke run, bit-identical resume, refusals, and S-MEDIRL's pieces."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import replace

import pytest
import torch

from smedirl.errors import InputError
from smedirl.irl.checkpoint import load_checkpoint
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import DatasetMeta, read_dataset, write_dataset
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import EPOCHS_DIR, Trainer, resume_config, split_by_demo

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


def test_s_medirl_turns_on_all_three_pieces(stop_dataset_dir, tmp_path):
    ds = read_dataset(stop_dataset_dir)
    run = tmp_path / "run"
    trainer = Trainer(ds, replace(TINY, method="s-medirl", epochs=2), run, progress=False)
    assert trainer.targets.paths.shape[1] == 2 + 6  # K grows by extrapolate_n
    assert trainer.targets_summary["counter_stop_frames"] == 6  # the 3.5 s stops within T
    assert [t.name for t in trainer.terms] == ["bilateral"]
    batch = trainer._batch(trainer.train_index[:4])
    assert batch.paths.shape[1] == 8
    assert torch.equal(batch.paths, trainer.targets.paths[trainer.train_index[:4]])
    history = trainer.fit()
    assert all(row["train_bilateral"] > 0 for row in history)
    assert all(row["val_local_maxima"] >= 1 and row["val_total_variation"] > 0 for row in history)
    config = load_checkpoint(run).config
    assert config["pieces"] == {"extrapolate": True, "counter_stops": True, "smoothing": True}
    assert config["augment"]["targets"] == 8 and config["augment"]["extrapolated_targets"] > 0
    val = trainer.val_samples  # held-out metrics score the real demonstrations, uncut
    assert val.paths.shape[1] == 2 and torch.equal(val.paths, ds.samples.paths[trainer.val_index])


def test_every_epoch_is_kept_as_a_loadable_checkpoint(dataset_dir, tmp_path):
    run = tmp_path / "run"
    Trainer(read_dataset(dataset_dir), replace(TINY, epochs=2), run, progress=False).fit()
    assert sorted(p.name for p in (run / EPOCHS_DIR).iterdir()) == ["epoch_001", "epoch_002"]
    first = load_checkpoint(run / EPOCHS_DIR / "epoch_001")
    last = load_checkpoint(run / EPOCHS_DIR / "epoch_002")
    assert first.epoch == 1 and last.epoch == 2 and not first.optimizer_state
    final = _weights(run)
    assert all(torch.equal(final[k], v) for k, v in last.net.state_dict().items())
    assert not all(torch.equal(final[k], v) for k, v in first.net.state_dict().items())
    assert len(first.config["history"]) == 1


@pytest.mark.parametrize(
    "changes, k, cut, terms",
    [
        ({"method": "medirl"}, 2, 0, []),
        ({"method": "medirl", "extrapolate": True}, 8, 0, []),
        ({"method": "medirl", "counter_stops": True}, 2, 6, []),
        ({"method": "medirl", "counter_stops": True, "stop_threshold": 1.5}, 2, 12, []),
        ({"method": "s-medirl", "extrapolate": False, "counter_stops": False}, 2, 0, ["bilateral"]),
        ({"method": "s-medirl", "smoothing": False, "extrapolate_n": 3}, 5, 6, []),
    ],
)
def test_flags_toggle_each_piece(stop_dataset_dir, tmp_path, changes, k, cut, terms):
    ds = read_dataset(stop_dataset_dir)
    trainer = Trainer(ds, replace(TINY, **changes), tmp_path / "run", progress=False)
    assert trainer.targets.paths.shape[1] == k
    changed = (trainer.targets.paths[:, 0] != ds.samples.paths[:, 0]).flatten(1).any(1)
    assert int(changed.sum()) == cut
    if cut:  # only frames whose counted stop begins within the window: 3.5 s (and 2 s) ones
        kinds = {1} if changes.get("stop_threshold", 3.0) > 2.0 else {1, 3}
        assert set((changed.nonzero()[:, 0] % 4).tolist()) == kinds
    assert [t.name for t in trainer.terms] == terms
    assert torch.equal(trainer.targets.paths[:, 1:2], ds.samples.paths[:, 1:2])


def test_smoothing_lowers_the_rewards_total_variation(dataset_dir, tmp_path):
    ds = read_dataset(dataset_dir)
    plain = Trainer(ds, TINY, tmp_path / "plain", progress=False).fit()
    smooth = Trainer(ds, replace(TINY, smoothing=True), tmp_path / "smooth", progress=False).fit()
    assert "train_bilateral" not in plain[-1] and smooth[-1]["train_bilateral"] < smooth[0]["train_bilateral"]
    assert smooth[-1]["val_total_variation"] < 0.5 * plain[-1]["val_total_variation"]


def test_augmentations_need_their_tensors(dataset_dir, tmp_path):
    ds = read_dataset(dataset_dir)  # written without the optional tensors
    for changes, flag in [
        ({}, "--no-counter-stops --no-extrapolate"),
        ({"counter_stops": False}, "pass --no-extrapolate"),
        ({"extrapolate": False}, "pass --no-counter-stops"),
    ]:
        with pytest.raises(InputError, match=f"s-medirl with .* needs it .*{flag}") as err:
            Trainer(ds, replace(TINY, method="s-medirl", **changes), tmp_path / "x", progress=False)
        assert err.value.field == "stop_cell" and err.value.source == str(dataset_dir / "samples.safetensors")
    trainer = Trainer(
        ds, replace(TINY, method="s-medirl", counter_stops=False, extrapolate=False), tmp_path / "x", progress=False
    )
    assert [t.name for t in trainer.terms] == ["bilateral"]
    with pytest.raises(ValueError, match="extrapolate_n"):
        replace(TINY, extrapolate_n=0)


def test_s_medirl_resume_rebuilds_the_same_targets(stop_dataset_dir, tmp_path):
    ds = read_dataset(stop_dataset_dir)
    config = replace(TINY, method="s-medirl", epochs=2)
    Trainer(ds, config, tmp_path / "whole", progress=False).fit()
    Trainer(ds, replace(config, epochs=1), tmp_path / "cut", progress=False).fit()
    Trainer(ds, config, tmp_path / "cut", resume=True, progress=False).fit()
    a, b = _weights(tmp_path / "whole"), _weights(tmp_path / "cut")
    assert all(torch.equal(a[k], b[k]) for k in a)
    with pytest.raises(InputError, match="train.extrapolate_n"):
        Trainer(ds, replace(config, extrapolate_n=2), tmp_path / "cut", resume=True, progress=False)
