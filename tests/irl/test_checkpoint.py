"""Checkpoints: round trip, and clear errors for wrong shapes, missing tensors, corrupt files."""

from __future__ import annotations

import hashlib
import json

import pytest
import torch
from safetensors.torch import load_file, save_file

from smedirl.errors import InputError
from smedirl.irl.checkpoint import (
    CONFIG_FILE,
    MODEL_FILE,
    load_checkpoint,
    restore_optimizer,
    save_checkpoint,
)
from smedirl.irl.net import RewardNet, RewardNetConfig

TINY = RewardNetConfig(channels=(4, 8, 8))


@pytest.fixture
def run_dir(tmp_path):
    """A checkpoint of a net after one Adam step, with a used generator."""
    net = RewardNet(TINY, generator=torch.Generator().manual_seed(0))
    opt = torch.optim.Adam(net.parameters(), lr=1e-3, weight_decay=1e-4)
    net(torch.randn(2, 8, 12, 12)).sum().backward()
    opt.step()
    gen = torch.Generator().manual_seed(9)
    torch.randperm(10, generator=gen)
    save_checkpoint(tmp_path / "run", net, {"epoch": 3, "method": "medirl"}, opt, gen)
    return tmp_path / "run", net, opt, gen


def test_round_trip(run_dir):
    path, net, opt, gen = run_dir
    ckpt = load_checkpoint(path)
    assert ckpt.epoch == 3 and ckpt.config["method"] == "medirl"
    assert not ckpt.net.training and ckpt.net.config == TINY
    saved, loaded = net.state_dict(), ckpt.net.state_dict()
    assert saved.keys() == loaded.keys() and all(torch.equal(saved[k], loaded[k]) for k in saved)
    assert torch.equal(ckpt.generator_state, gen.get_state())
    fresh = torch.optim.Adam(ckpt.net.parameters(), lr=1e-3, weight_decay=1e-4)
    restore_optimizer(fresh, ckpt)
    a, b = opt.state_dict()["state"], fresh.state_dict()["state"]
    assert a.keys() == b.keys()
    assert all(torch.equal(a[i][k], b[i][k]) for i in a for k in a[i])
    assert sorted(p.name for p in path.iterdir()) == [CONFIG_FILE, MODEL_FILE]


def _resave(path, tensors):
    """Rewrite model.safetensors and record its new sha256, as a consistent pair."""
    save_file(tensors, path / MODEL_FILE)
    config = json.loads((path / CONFIG_FILE).read_text())
    config["model_sha256"] = hashlib.sha256((path / MODEL_FILE).read_bytes()).hexdigest()
    (path / CONFIG_FILE).write_text(json.dumps(config))


def _expect(path, file, field, match):
    with pytest.raises(InputError, match=match) as err:
        load_checkpoint(path)
    assert err.value.source == str(path / file) and err.value.field == field


def test_wrong_shapes(run_dir):
    path = run_dir[0]
    config = json.loads((path / CONFIG_FILE).read_text())
    config["net"]["channels"] = [6, 8, 8]  # a net the stored weights do not fit
    (path / CONFIG_FILE).write_text(json.dumps(config))
    _expect(path, MODEL_FILE, "model.stem.0.weight", r"\[4, 8, 3, 3\] but the net")


def test_missing_and_unexpected_tensors(run_dir):
    path = run_dir[0]
    tensors = load_file(path / MODEL_FILE)
    tensors.pop("model.head.bias")
    _resave(path, tensors)
    _expect(path, MODEL_FILE, "model.head.bias", "missing tensor")
    tensors["model.head.bias"] = torch.zeros(1)
    tensors["model.extra"] = torch.zeros(1)
    _resave(path, tensors)
    _expect(path, MODEL_FILE, "model.extra", "unexpected tensor")


def test_corrupt_files(run_dir):
    path = run_dir[0]
    data = (path / MODEL_FILE).read_bytes()
    (path / MODEL_FILE).write_bytes(data[: len(data) // 2])
    _expect(path, MODEL_FILE, None, "does not match the sha256")
    garbage = b"\x00" * 64
    (path / MODEL_FILE).write_bytes(garbage)
    config = json.loads((path / CONFIG_FILE).read_text())
    config["model_sha256"] = hashlib.sha256(garbage).hexdigest()
    (path / CONFIG_FILE).write_text(json.dumps(config))
    _expect(path, MODEL_FILE, None, "not a readable safetensors file")
    (path / CONFIG_FILE).write_text('{"format": "smedirl-irl-checkpoint"')
    _expect(path, CONFIG_FILE, None, "not valid JSON")
    (path / CONFIG_FILE).unlink()
    _expect(path, CONFIG_FILE, None, "file not found")


def test_config_fields(run_dir):
    path = run_dir[0]
    original = json.loads((path / CONFIG_FILE).read_text())
    for field, value, match in [
        ("version", 7, "not supported"),
        ("epoch", "3", "must be int"),
        ("net", {"channels": [4], "depth": 3}, "not a valid net config"),
        ("model_sha256", None, "missing"),
    ]:
        config = dict(original)
        if value is None:
            config.pop(field)
        else:
            config[field] = value
        (path / CONFIG_FILE).write_text(json.dumps(config))
        _expect(path, CONFIG_FILE, field, match)


def test_optimizer_state_must_fit_the_net(run_dir):
    path = run_dir[0]
    ckpt = load_checkpoint(path)
    other = RewardNet(RewardNetConfig(channels=(6, 8, 8)))
    with pytest.raises(InputError, match="does not match parameter shape") as err:
        restore_optimizer(torch.optim.Adam(other.parameters()), ckpt)
    assert err.value.field == "optim.0.exp_avg"
