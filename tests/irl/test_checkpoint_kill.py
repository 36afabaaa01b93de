"""Checkpoints survive a kill at every write: resume gives the uninterrupted run's bits, loading
never meets a hash mismatch, and a lost checkpoint is reported with what is left."""

from __future__ import annotations

import hashlib
import json
import shutil
from dataclasses import replace

import pytest
import torch

from smedirl import io_utils
from smedirl.errors import InputError
from smedirl.irl.checkpoint import CONFIG_FILE, MODEL_FILE, load_checkpoint
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import read_dataset
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import EPOCHS_DIR, Trainer

TINY = TrainConfig(epochs=2, batch_size=8, lr=1e-2, seed=5, net=RewardNetConfig(channels=(4, 8)))


class Killed(BaseException):
    """A simulated SIGKILL, raised by the n-th rename."""


def _state(run) -> dict[str, torch.Tensor]:
    """Everything a resumed run continues from: weights, Adam state and the generator."""
    ckpt = load_checkpoint(run)
    state = {f"model.{k}": v for k, v in ckpt.net.state_dict().items()}
    state.update({f"optim.{i}.{k}": v for i, s in ckpt.optimizer_state.items() for k, v in s.items()})
    state["rng"] = ckpt.generator_state
    return state


def _snapshot(run, to) -> None:
    """What a SIGKILL at this instant leaves on disk; a temporary being written may be cut short."""
    if run.exists():
        shutil.copytree(run, to)
    else:
        to.mkdir()
    for tmp in to.rglob("*.tmp"):
        tmp.write_bytes(tmp.read_bytes()[: tmp.stat().st_size // 2])


def _train_killed_at(dataset, run, snapshot, n, monkeypatch) -> bool:
    """Train into `run`, killed just before its n-th rename (the disk then copied to `snapshot`);
    False if the run had fewer renames."""
    real, calls = io_utils.move_into_place, []

    def rename(src, dst):
        calls.append(dst)
        if len(calls) == n:
            _snapshot(run, snapshot)
            raise Killed
        real(src, dst)

    monkeypatch.setattr(io_utils, "move_into_place", rename)
    try:
        Trainer(dataset, TINY, run, progress=False).fit()
        return False
    except Killed:
        return True
    finally:
        monkeypatch.setattr(io_utils, "move_into_place", real)


def _loads_or_has_none(folder) -> int | None:
    """The epoch of the checkpoint in `folder`, None if it has none yet: never a mismatch."""
    try:
        return load_checkpoint(folder).epoch
    except InputError as err:
        assert err.reason == "file not found" and err.source == str(folder / CONFIG_FILE), err
        return None


def _weights_ahead_of_config(run) -> bool:
    """The moment the journal exists for: the new weights renamed, config.json not yet."""
    try:
        recorded = json.loads((run / CONFIG_FILE).read_text())["model_sha256"]
        return hashlib.sha256((run / MODEL_FILE).read_bytes()).hexdigest() != recorded
    except FileNotFoundError:
        return False


def test_a_kill_at_every_write_resumes_bit_identically(dataset_dir, tmp_path, monkeypatch):
    dataset = read_dataset(dataset_dir)
    Trainer(dataset, TINY, tmp_path / "whole", progress=False).fit()
    reference = _state(tmp_path / "whole")
    epochs_seen, ahead, pending, n = set(), 0, 0, 0
    while True:
        n += 1
        snap = tmp_path / f"snap{n}"
        if not _train_killed_at(dataset, tmp_path / f"cut{n}", snap, n, monkeypatch):
            break
        ahead += _weights_ahead_of_config(snap)
        pending += len(list(snap.rglob(".config.json.pending")))
        for copy in sorted((snap / EPOCHS_DIR).glob("epoch_*")):
            _loads_or_has_none(copy)
        epoch = _loads_or_has_none(snap)
        epochs_seen.add(epoch)
        if epoch is not None:
            with pytest.raises(InputError, match="already there"):  # a fresh run never overwrites it
                Trainer(dataset, TINY, snap, progress=False)
        Trainer(dataset, TINY, snap, resume=epoch is not None, progress=False).fit()
        assert load_checkpoint(snap).epoch == TINY.epochs
        state = _state(snap)
        assert state.keys() == reference.keys() and all(torch.equal(state[k], reference[k]) for k in state), n
        assert not list(snap.rglob("*.pending")) and not list(snap.rglob("*.tmp"))
    assert n > 2 * 8  # both epochs' renames (metrics, epoch copy, checkpoint) were kill points
    assert epochs_seen == {None, 1, 2}
    assert ahead >= 1 and pending >= 8  # states that only the journal makes readable


def test_a_lost_checkpoint_is_reported_with_what_is_left(dataset_dir, tmp_path):
    dataset = read_dataset(dataset_dir)
    run = tmp_path / "run"
    Trainer(dataset, replace(TINY, epochs=3), run, progress=False).fit()
    (run / MODEL_FILE).write_bytes(b"bad")
    with pytest.raises(InputError, match="cannot be resumed exactly") as err:
        Trainer(dataset, replace(TINY, epochs=4), run, resume=True, progress=False)
    assert str(run / EPOCHS_DIR / "epoch_003") in str(err.value) and "sha256" in str(err.value)
    (run / EPOCHS_DIR / "epoch_003" / MODEL_FILE).write_bytes(b"bad")
    with pytest.raises(InputError, match="epoch_002 .epoch 2."):
        Trainer(dataset, replace(TINY, epochs=4), run, resume=True, progress=False)
    for copy in (run / EPOCHS_DIR).iterdir():
        (copy / CONFIG_FILE).unlink()
    with pytest.raises(InputError, match="no intact epoch copy"):
        Trainer(dataset, replace(TINY, epochs=4), run, resume=True, progress=False)
