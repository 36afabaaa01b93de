"""Shared fixtures of the export tests: a simulate folder (orca and expert on two episodes), a
folder of a two-human and a one-human run, and an IRL run folder whose logs hold their plans
(a tiny net trained on synthetic samples)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from irl.conftest import synthetic_samples
from smedirl.agents import make_policy
from smedirl.episodes import Episode, Human, load_suite
from smedirl.evaluation import evaluate
from smedirl.features import FeatureSet
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import DatasetMeta, read_dataset, write_dataset
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import Trainer
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, run_episode, save_log


@pytest.fixture(scope="session")
def scene():
    """The shipped doorway."""
    return load_scene("doorway")


@pytest.fixture(scope="session")
def two_episodes(scene):
    """One conflict and one free episode of the shipped test suite."""
    eps = load_suite("test", scene)
    return [next(e for e in eps if e.conflict), next(e for e in eps if not e.conflict)]


@pytest.fixture(scope="session")
def sim_folder(tmp_path_factory, scene, two_episodes) -> Path:
    """`evaluate`'s folder for orca and expert on the conflict episode, one run each (12 s at
    most: orca stalls in the door)."""
    out = tmp_path_factory.mktemp("sim")
    evaluate(scene, two_episodes[:1], ["orca", "expert"], 1, 0, out, SimConfig(timeout=12.0), workers=1, progress=False)
    return out


@pytest.fixture(scope="session")
def irl_run(tmp_path_factory) -> Path:
    """A trained run folder whose channels are the paper's feature set (one epoch, tiny net)."""
    root = tmp_path_factory.mktemp("irl")
    samples = synthetic_samples(np.random.default_rng(0), demos=2, frames=3)
    channels = tuple(c.value for c in FeatureSet.PAPER.channels)
    data = write_dataset(root / "data", samples, DatasetMeta(channels, samples.horizon, "export-tests"))
    config = TrainConfig(epochs=1, net=RewardNetConfig(channels=(4, 8)))
    Trainer(read_dataset(data), config, root / "run", progress=False).fit()
    return root / "run"


@pytest.fixture(scope="session")
def irl_folder(tmp_path_factory, scene, two_episodes, irl_run) -> Path:
    """`evaluate`'s folder for the IRL policy logging its plans on the free episode (4 s at most)."""
    out = tmp_path_factory.mktemp("irl-eval")
    spec = f"irl:{irl_run}?log_plans=1"
    evaluate(scene, two_episodes[1:], [spec], 1, 0, out, SimConfig(timeout=4.0), workers=1, progress=False)
    return out


@pytest.fixture(scope="session")
def irl_log_path(irl_folder) -> Path:
    """The one log of `irl_folder`."""
    (path,) = sorted((irl_folder / "logs").glob("*/*.npz"))
    return path


#: Two humans against the robot: one through the door at once, one later from the north east.
PAIR = Episode(
    "pair",
    [-3.5, -0.8],
    [3.5, 0.8],
    (Human([3.5, -1.0], [-3.5, 0.8], 0.0, 1.0), Human([3.5, 2.5], [-3.0, -1.5], 1.0, 1.1)),
)


@pytest.fixture(scope="session")
def pair_folder(tmp_path_factory, scene, two_episodes) -> Path:
    """A simulate-like folder of two orca runs (4 s at most): `logs/orca/pair_run0.npz` with two
    humans and `logs/orca/test-02_run0.npz` with one."""
    out = tmp_path_factory.mktemp("pair")
    config = SimConfig(timeout=4.0)
    for episode in (PAIR, two_episodes[1]):
        log = run_episode(scene, episode, make_policy("orca"), config)
        save_log(log, out / "logs" / "orca" / f"{episode.id}_run0.npz")
    return out
