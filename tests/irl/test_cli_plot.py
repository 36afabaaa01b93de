"""`smedirl plot reward`: one model, two side by side, and refusals; no matplotlib in the library."""

from __future__ import annotations

import argparse
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
import torch

from smedirl.cli import COMMAND_MODULES
from smedirl.cli import plot as plot_cli
from smedirl.errors import InputError
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import read_dataset
from smedirl.irl.inference import load_reward_model, predict_reward
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import Trainer
from smedirl.viz.rewards import reward_figure

TINY = TrainConfig(epochs=1, batch_size=8, lr=1e-2, net=RewardNetConfig(channels=(4, 8)))


@pytest.fixture
def runs(stop_dataset_dir, tmp_path):
    ds = read_dataset(stop_dataset_dir)
    Trainer(ds, replace(TINY, method="s-medirl"), tmp_path / "smooth", progress=False).fit()
    Trainer(ds, TINY, tmp_path / "plain", progress=False).fit()
    return tmp_path / "smooth", tmp_path / "plain"


def _parse(argv):
    parser = argparse.ArgumentParser(prog="smedirl")
    plot_cli.register(parser.add_subparsers(dest="command", required=True))
    return parser.parse_args(argv)


def _png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def test_plot_one_and_two_checkpoints_through_the_cli(runs, stop_dataset_dir, tmp_path, capsys):
    smooth, plain = runs
    common = ["plot", "reward", "--data", str(stop_dataset_dir), "--index", "5"]
    one, two = tmp_path / "one.png", tmp_path / "figs" / "two.png"
    args = _parse([*common, "--checkpoint", str(smooth), "--out", str(one)])
    assert args.func(args) == 0
    args = _parse([*common, "--checkpoint", str(smooth), "--checkpoint", str(plain), "--out", str(two)])
    assert args.func(args) == 0
    (w1, h1), (w2, h2) = _png_size(one), _png_size(two)
    assert w2 > 1.3 * w1 and h2 == h1  # one more panel, side by side
    assert "wrote" in capsys.readouterr().out and "plot" in COMMAND_MODULES
    for bad, field in [(["--index", "99"], "--index"), (["--checkpoint", str(plain)] * 2, "--checkpoint")]:
        argv = [*common, "--checkpoint", str(smooth), "--out", str(one), *bad]
        args = _parse(argv)
        with pytest.raises(InputError) as err:
            args.func(args)
        assert err.value.field == field


def test_reward_panels_show_each_models_reward_on_free_cells(runs, stop_dataset_dir):
    ds = read_dataset(stop_dataset_dir)
    frame = ds.samples.select(torch.tensor([2]))
    rewards = [(run.name, predict_reward(load_reward_model(run).net, frame.features)[0]) for run in runs]
    fig = reward_figure(frame, ds.meta.channels, rewards)
    panels = [ax for ax in fig.axes if ax.images and ax.get_label() != "<colorbar>"]
    assert len(panels) == 3
    free = frame.free[0].numpy()
    for ax, (name, reward) in zip(panels[1:], rewards):
        shown = ax.images[0].get_array()
        assert (shown.mask == ~free).all() and np.allclose(shown.data[free], reward.numpy()[free])
        assert name in ax.get_title() and "local maxima" in ax.get_title()
    lo, hi = panels[1].images[0].get_clim()
    assert (lo, hi) == panels[2].images[0].get_clim()  # one colour scale for the comparison


def test_the_library_never_imports_matplotlib():
    code = (
        "import sys, smedirl.irl, smedirl.scene, smedirl.sim, smedirl.agents, smedirl.features, "
        "smedirl.dataset, smedirl.evaluation, smedirl.agents.irl; "
        "assert 'matplotlib' not in sys.modules, 'matplotlib imported'"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
